#!/usr/bin/env python3
"""An independent exact checker for taut plan files (shares no code with taut).

Usage: check_plan.py PLAN.json MAP.map [--require-goals] [--lanes ROWS COLUMNS]

Agents are open disks; two collide iff at some real time their centres are
closer than r_i + r_j - 1e-6; an agent hits the map iff its disk overlaps a
blocked cell or leaves the map. Trajectories are piecewise linear; an agent
sits at its first waypoint before it and at its last one forever after.
With --lanes, no agent may move along a one-wide corridor (a free cell whose
two neighbours across it are blocked) against its band: rows in bands of ROWS,
eastbound first then westbound; columns in bands of COLUMNS, southbound (y
growing) first then northbound. ROWS (COLUMNS) 0: the rows holding such a
corridor alternate in order from the top, eastbound first (columns from the
left, southbound first).
Exit 0 if the plan is valid, 1 if not (problems are printed), 2 on bad input.
"""
import json
import math
import sys
from collections import defaultdict

TOL = 1e-6


def read_map(path):
    with open(path, newline=None) as f:
        lines = [l.rstrip("\r\n") for l in f]
    h = int(lines[1].split()[1])
    w = int(lines[2].split()[1])
    rows = lines[4:4 + h]
    blocked = {(x, y) for y, row in enumerate(rows) for x, ch in enumerate(row[:w]) if ch not in ".GES"}
    return w, h, blocked


def seg_seg_dist(p, q, a, b):
    """Distance between segments pq and ab in the plane."""
    def orient(u, v, w):
        return (v[0] - u[0]) * (w[1] - u[1]) - (v[1] - u[1]) * (w[0] - u[0])

    d1, d2 = orient(a, b, p), orient(a, b, q)
    d3, d4 = orient(p, q, a), orient(p, q, b)
    if ((d1 > 0) != (d2 > 0)) and ((d3 > 0) != (d4 > 0)) and d1 * d2 < 0 and d3 * d4 < 0:
        return 0.0

    def pt_seg(c, u, v):
        dx, dy = v[0] - u[0], v[1] - u[1]
        l2 = dx * dx + dy * dy
        s = 0.0 if l2 == 0 else max(0.0, min(1.0, ((c[0] - u[0]) * dx + (c[1] - u[1]) * dy) / l2))
        return math.hypot(u[0] + s * dx - c[0], u[1] + s * dy - c[1])

    return min(pt_seg(p, a, b), pt_seg(q, a, b), pt_seg(a, p, q), pt_seg(b, p, q))


def seg_square_dist(p, q, cx, cy):
    def inside(c):
        return abs(c[0] - cx) <= 0.5 and abs(c[1] - cy) <= 0.5

    if inside(p) or inside(q):
        return 0.0
    corners = [(cx - .5, cy - .5), (cx + .5, cy - .5), (cx + .5, cy + .5), (cx - .5, cy + .5)]
    return min(seg_seg_dist(p, q, corners[i], corners[(i + 1) % 4]) for i in range(4))


def position(path, t):
    if t <= path[0][0]:
        return path[0][1], path[0][2]
    if t >= path[-1][0]:
        return path[-1][1], path[-1][2]
    lo, hi = 0, len(path) - 1
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if path[mid][0] <= t:
            lo = mid
        else:
            hi = mid
    (t0, x0, y0), (t1, x1, y1) = path[lo], path[hi]
    s = (t - t0) / (t1 - t0)
    return x0 + s * (x1 - x0), y0 + s * (y1 - y0)


def min_dist_on_piece(pa0, pa1, pb0, pb1, dt):
    """Min distance of two points moving linearly over a piece of length dt."""
    wx, wy = pb0[0] - pa0[0], pb0[1] - pa0[1]
    vx = (pb1[0] - pa1[0]) - wx
    vy = (pb1[1] - pa1[1]) - wy
    vv = vx * vx + vy * vy
    s = 0.0 if vv == 0 else max(0.0, min(1.0, -(wx * vx + wy * vy) / vv))
    return math.hypot(wx + s * vx, wy + s * vy), s * dt


def pair_min_distance(a, b, t0, t1):
    times = sorted({t0, t1} | {p[0] for p in a if t0 < p[0] < t1} | {p[0] for p in b if t0 < p[0] < t1})
    best = (math.inf, t0)
    for s, e in zip(times, times[1:]):
        d, off = min_dist_on_piece(position(a, s), position(a, e), position(b, s), position(b, e), e - s)
        if d < best[0]:
            best = (d, s + off)
    return best


def lane_directions(w, h, blocked, rows, columns):
    """Per row: eastbound?; per column: southbound?"""
    def free(x, y):
        return 0 <= x < w and 0 <= y < h and (x, y) not in blocked

    def alternate(count, corridor):
        """True for the lines before which an even number hold a corridor."""
        first, k = [], 0
        for line in range(count):
            first.append(k % 2 == 0)
            k += corridor(line)
        return first

    def row_corridor(y):
        return any(free(x, y) and (free(x - 1, y) or free(x + 1, y))
                   and not free(x, y - 1) and not free(x, y + 1) for x in range(w))

    def column_corridor(x):
        return any(free(x, y) and (free(x, y - 1) or free(x, y + 1))
                   and not free(x - 1, y) and not free(x + 1, y) for y in range(h))

    east = [(y // rows) % 2 == 0 for y in range(h)] if rows > 0 else alternate(h, row_corridor)
    south = [(x // columns) % 2 == 0 for x in range(w)] if columns > 0 else alternate(w, column_corridor)
    return east, south


def lane_problem(p, q, w, h, blocked, east, south):
    """The first corridor cell the segment p-q runs through against its lane."""
    def free(x, y):
        return 0 <= x < w and 0 <= y < h and (x, y) not in blocked

    dx, dy = q[0] - p[0], q[1] - p[1]
    if abs(dx) > TOL and abs(dy) < 0.5:  # along a row
        y = round((p[1] + q[1]) / 2)
        eastbound = east[y]
        if (dx > 0) != eastbound:
            for x in range(round(min(p[0], q[0])), round(max(p[0], q[0])) + 1):
                if free(x, y) and not free(x, y - 1) and not free(x, y + 1):
                    return (x, y)
    if abs(dy) > TOL and abs(dx) < 0.5:  # along a column
        x = round((p[0] + q[0]) / 2)
        southbound = south[x]
        if (dy > 0) != southbound:
            for y in range(round(min(p[1], q[1])), round(max(p[1], q[1])) + 1):
                if free(x, y) and not free(x - 1, y) and not free(x + 1, y):
                    return (x, y)
    return None


def main(argv):
    if len(argv) < 3:
        print(__doc__)
        return 2
    plan = json.load(open(argv[1]))
    w, h, blocked = read_map(argv[2])
    require_goals = "--require-goals" in argv
    lanes = None
    if "--lanes" in argv:
        k = argv.index("--lanes")
        try:
            rows, columns = int(argv[k + 1]), int(argv[k + 2])
        except (IndexError, ValueError):
            print("--lanes needs two integers, ROWS COLUMNS")
            return 2
        if rows < 0 or columns < 0:
            print("--lanes: ROWS and COLUMNS must be >= 0")
            return 2
        lanes = lane_directions(w, h, blocked, rows, columns)
    agents = plan["agents"]
    paths = [a["path"] for a in agents]
    radii = [a["radius"] for a in agents]
    problems = []
    for i, (path, r) in enumerate(zip(paths, radii)):
        if any(q[0] <= p[0] for p, q in zip(path, path[1:])):
            problems.append(f"agent {i}: times not increasing")
            continue
        if [path[0][1], path[0][2]] != agents[i]["start"]:
            problems.append(f"agent {i}: does not start at its start")
        if require_goals and [path[-1][1], path[-1][2]] != agents[i]["goal"]:
            problems.append(f"agent {i}: does not end at its goal")
        pts = [(p[1], p[2]) for p in path]
        for (x, y) in pts:
            if x < -0.5 + r - TOL or y < -0.5 + r - TOL or x > w - 0.5 - r + TOL or y > h - 0.5 - r + TOL:
                problems.append(f"agent {i}: leaves the map at ({x}, {y})")
                break
        for p, q in zip(pts, pts[1:] or pts):
            x0, x1 = sorted((p[0], q[0]))
            y0, y1 = sorted((p[1], q[1]))
            hit = next(((cx, cy) for cx in range(math.floor(x0 - r), math.ceil(x1 + r) + 1)
                        for cy in range(math.floor(y0 - r), math.ceil(y1 + r) + 1)
                        if (cx, cy) in blocked and seg_square_dist(p, q, cx, cy) < r - TOL), None)
            if hit:
                problems.append(f"agent {i}: disk hits blocked cell {hit}")
                break
            if lanes:
                against = lane_problem(p, q, w, h, blocked, *lanes)
                if against:
                    problems.append(f"agent {i}: moves against the lane in corridor cell {against}")
                    break
    # Candidate pairs per unit time window from a coarse spatial hash.
    t_lo = math.floor(min(p[0][0] for p in paths))
    t_hi = math.ceil(max(p[-1][0] for p in paths))
    cell = 2 * max(radii) + 2.0
    checked = {}
    for k in range(t_lo, t_hi + 1):
        buckets = defaultdict(list)
        for i, path in enumerate(paths):
            pts = [position(path, k), position(path, k + 1)] + [(p[1], p[2]) for p in path if k < p[0] < k + 1]
            xs, ys = [p[0] for p in pts], [p[1] for p in pts]
            r = radii[i]  # boxes grown by the radius: close agents share a bucket
            for bx in range(math.floor((min(xs) - r) / cell), math.floor((max(xs) + r) / cell) + 1):
                for by in range(math.floor((min(ys) - r) / cell), math.floor((max(ys) + r) / cell) + 1):
                    buckets[(bx, by)].append(i)
        for members in buckets.values():
            for u in range(len(members)):
                for v in range(u + 1, len(members)):
                    i, j = members[u], members[v]
                    d, t = pair_min_distance(paths[i], paths[j], k, k + 1)
                    if d < radii[i] + radii[j] - TOL and (i, j) not in checked:
                        checked[(i, j)] = (t, d)
    for (i, j), (t, d) in sorted(checked.items(), key=lambda kv: kv[1][0]):
        problems.append(f"agents {i} and {j}: {d:.4f} apart at t={t:.4f} (need {radii[i] + radii[j]:.4f})")
    if problems:
        print(f"invalid: {len(problems)} problem(s)")
        for p in problems[:20]:
            print("  " + p)
        return 1
    print(f"valid: {len(agents)} agents")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
