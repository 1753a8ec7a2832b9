#!/usr/bin/env python3
"""Fixed-density instances of growing size for the exact smoother's scaling
figures: a MovingAI map made of NX x NY mirrored copies of the top-left
SIZE x SIZE block of a map, and optionally a scenario with the same K random
start/goal pairs (seeded, in the block's largest 4-connected component) in
every copy, mirrored with it. The free area, the fleet and the traffic of
each copy stay the same while the copies grow; mirroring makes each copy's
border meet its own reflection, so free border cells stay connected.

  tile_map.py SRC.map SIZE NX NY OUT.map [K SEED OUT.scen]
  tile_map.py maps/Berlin_1_256.map 128 2 1 /tmp/b_2x1.map 250 1 /tmp/b_2x1.scen
"""
import random
import sys
from collections import deque


def largest_component(rows, size):
    seen, best = set(), []
    for y in range(size):
        for x in range(size):
            if rows[y][x] not in ".G" or (x, y) in seen:
                continue
            comp, todo = [], deque([(x, y)])
            seen.add((x, y))
            while todo:
                cx, cy = todo.popleft()
                comp.append((cx, cy))
                for nx, ny in ((cx + 1, cy), (cx - 1, cy), (cx, cy + 1), (cx, cy - 1)):
                    if 0 <= nx < size and 0 <= ny < size and (nx, ny) not in seen and rows[ny][nx] in ".G":
                        seen.add((nx, ny))
                        todo.append((nx, ny))
            if len(comp) > len(best):
                best = comp
    return sorted(best)


def main() -> int:
    if len(sys.argv) not in (6, 9):
        print(__doc__.strip(), file=sys.stderr)
        return 33
    src, size, nx, ny, out = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), int(sys.argv[4]), sys.argv[5]
    lines = open(src).read().split("\n")
    if len(lines) < 4 or not lines[3].startswith("map"):
        print(f"{src}:4: expected 'map'", file=sys.stderr)
        return 30
    rows = [r[:size] for r in lines[4:4 + size]]
    if len(rows) < size or any(len(r) < size for r in rows):
        print(f"{src}: smaller than {size} x {size}", file=sys.stderr)
        return 30
    band = ["".join(r if i % 2 == 0 else r[::-1] for i in range(nx)) for r in rows]
    tiled = [row for j in range(ny) for row in (band if j % 2 == 0 else band[::-1])]
    with open(out, "w") as f:
        f.write(f"type octile\nheight {size * ny}\nwidth {size * nx}\nmap\n" + "\n".join(tiled) + "\n")
    if len(sys.argv) == 9:
        k, seed, scen = int(sys.argv[6]), int(sys.argv[7]), sys.argv[8]
        comp = largest_component(rows, size)
        if len(comp) < k:
            print(f"{src}: the block's largest component has {len(comp)} cells, fewer than {k}", file=sys.stderr)
            return 30
        rng = random.Random(seed)
        pairs = list(zip(rng.sample(comp, k), rng.sample(comp, k)))
        name = out.rsplit("/", 1)[-1]
        with open(scen, "w") as f:
            f.write("version 1\n")
            for j in range(ny):
                for i in range(nx):
                    def at(p):
                        x = p[0] if i % 2 == 0 else size - 1 - p[0]
                        y = p[1] if j % 2 == 0 else size - 1 - p[1]
                        return i * size + x, j * size + y
                    for s, g in pairs:
                        (sx, sy), (gx, gy) = at(s), at(g)
                        f.write(f"0\t{name}\t{size * nx}\t{size * ny}\t{sx}\t{sy}\t{gx}\t{gy}\t0\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
