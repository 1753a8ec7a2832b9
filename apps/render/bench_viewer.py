#!/usr/bin/env python3
"""How fast the HTML viewer opens and draws a plan, in headless Chromium.

  apps/render/bench_viewer.py PLAN.json --map M.map [--taut build/bin/taut] [--runs 5] [--frames 40]
  apps/render/bench_viewer.py --synthetic 10000x500 [...]

--synthetic NxS writes a collision-free plan of N agents moving for S steps, one
waypoint per step (the heaviest case for the viewer: every agent moves and no
waypoint is merged): agents stand 2 cells apart in rows 2 cells apart, and each
row steps right or waits, all of it in lockstep, on an empty map.

Renders PLAN to HTML with `taut render` (timed), then opens the page --runs times,
each in a fresh Chromium, and reports medians of: the page's own load time (from
navigation start to its first drawn frame, performance.now()), the time seen from
outside (navigate to ready), and one frame's draw time with trails on (--frames
frames spread over the plan). Also the HTML file's size. Figures only: nothing is
asserted.
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
DRIVER = os.path.join(HERE, '..', '..', 'tests', 'tools', 'headless_chromium.py')


def synthetic(n, steps, folder):
    import random
    per_row = 100
    rows = (n + per_row - 1) // per_row
    width, height = 2 * per_row + steps + 1, 2 * rows
    rnd = random.Random(1)
    with open(os.path.join(folder, 'empty.map'), 'w') as f:
        f.write('type octile\nheight %d\nwidth %d\nmap\n' % (height, width))
        f.write(('.' * width + '\n') * height)
    shifts = []  # per row, its x offset at each step
    for _ in range(rows):
        x, xs = 0, [0]
        for _ in range(steps):
            x += 1 if rnd.random() < 0.7 else 0
            xs.append(x)
        shifts.append(xs)
    path = os.path.join(folder, 'synthetic.json')
    with open(path, 'w') as f:
        f.write('{"format": "taut-plan", "version": 1, "map": "empty.map", "width": %d, "height": %d, "agents": [\n'
                % (width, height))
        for i in range(n):
            row, col = divmod(i, per_row)
            xs = shifts[row]
            pts = ','.join('[%d,%d,%d]' % (k, 2 * col + xs[k], 2 * row) for k in range(steps + 1))
            f.write('%s{"id":%d,"radius":0.35,"start":[%d,%d],"goal":[%d,%d],"path":[%s]}\n' % (
                ',' if i else '', i, 2 * col, 2 * row, 2 * col + xs[-1], 2 * row, pts))
        f.write('], "stats": {"solved": true}}\n')
    return path, os.path.join(folder, 'empty.map')


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('plan', nargs='?')
    ap.add_argument('--map')
    ap.add_argument('--synthetic', help='NxS: N agents, S steps (instead of PLAN and --map)')
    ap.add_argument('--taut', default=os.path.join(HERE, '..', '..', 'build', 'bin', 'taut'))
    ap.add_argument('--runs', type=int, default=5)
    ap.add_argument('--frames', type=int, default=40)
    ap.add_argument('--width', type=int, default=1280)
    ap.add_argument('--height', type=int, default=800)
    a = ap.parse_args()
    out = tempfile.mkdtemp(prefix='taut_viewer_bench_')
    if a.synthetic:
        n, steps = (int(v) for v in a.synthetic.split('x'))
        a.plan, a.map = synthetic(n, steps, out)
    elif not (a.plan and a.map):
        ap.error('give PLAN and --map, or --synthetic NxS')
    html = os.path.join(out, 'plan.html')
    start = time.time()
    subprocess.run([a.taut, 'render', a.plan, '--map', a.map, '--out', html, '-q'], check=True)
    render_s = time.time() - start
    frames = ('(() => { const s = tautViewer.state(); const end = s.t + 0; const ms = [];'
              ' const span = %s; for (let k = 0; k < %d; k++) ms.push(tautViewer.drawAt(span * (k + 0.5) / %d));'
              ' ms.sort((a, b) => a - b); return ms[ms.length >> 1]; })()')
    meta_span = None
    with open(html, encoding='utf-8') as f:
        text = f.read()
    meta = json.loads(text.split('<script id="taut-meta" type="application/json">', 1)[1].split('</script>', 1)[0])
    meta_span = meta['t0'] + meta['span']
    loads, walls, draws = [], [], []
    for run in range(a.runs):
        r = subprocess.run([sys.executable, DRIVER, 'file://' + html + '#trail=8', '--width', str(a.width),
                            '--height', str(a.height), '--timeout', '300',
                            '--eval', frames % (meta_span, a.frames, a.frames)],
                           capture_output=True, text=True)
        report = json.loads(r.stdout.strip().splitlines()[-1])
        if not report.get('ready'):
            print('run %d failed: %s' % (run, report.get('error')), file=sys.stderr)
            return 1
        loads.append(report['load_ms'])
        walls.append(report['wall_ms'])
        draws.append(report['eval'])
    print(json.dumps({
        'agents': meta['agents'], 'waypoints': meta['waypoints'], 'span': meta['span'],
        'map': '%dx%d' % (meta['width'], meta['height']),
        'html_bytes': os.path.getsize(html), 'render_s': round(render_s, 2), 'runs': a.runs,
        'load_ms_median': round(statistics.median(loads)), 'load_ms': [round(v) for v in loads],
        'wall_ms_median': round(statistics.median(walls)),
        'frame_ms_median': round(statistics.median(draws), 1),
    }, indent=1))
    import shutil
    shutil.rmtree(out, ignore_errors=True)
    return 0


if __name__ == '__main__':
    sys.exit(main())
