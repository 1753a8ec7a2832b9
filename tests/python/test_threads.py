"""Planning releases the GIL, and Ctrl-C during a plan raises KeyboardInterrupt."""
import os
import signal
import subprocess
import sys
import textwrap
import threading
import time

import taut
from conftest import BERLIN, BERLIN_SCEN, ROOT


def anytime(seconds):
    """PiBT-8 improving its plan for `seconds` (a plan that takes that long, whatever the machine)."""
    return {"pipeline": {"stages": ["generator"], "time_limit": seconds + 600.0},
            "generator": {"type": "pibt8", "anytime": True, "refine": True, "anytime_seconds": seconds}}


def test_a_python_thread_runs_while_taut_plans():
    grid = taut.load_map(BERLIN)
    starts, goals = taut.load_scenario(BERLIN_SCEN, agents=100)
    stamps, stop = [], threading.Event()

    def tick():
        while not stop.is_set():
            stamps.append(time.monotonic())
            time.sleep(0.001)

    t = threading.Thread(target=tick)
    t.start()
    try:
        plan = taut.plan(grid, starts, goals, config=anytime(0.5))
        end = time.monotonic()
    finally:
        stop.set()
        t.join()
    # The pipeline ran during [end - total, end]; the thread ticked inside its middle part.
    total = plan.stats["timings_ms"]["total"] / 1000.0
    inside = [s for s in stamps if end - 0.9 * total <= s <= end - 0.1 * total]
    assert plan.solved and len(inside) > 0


def test_ctrl_c_raises_keyboard_interrupt():
    script = textwrap.dedent("""
        import sys, taut
        grid = taut.load_map(%r)
        starts, goals = taut.load_scenario(%r, agents=100)
        print("planning", flush=True)
        try:
            taut.plan(grid, starts, goals, config=%r)
            print("finished")
        except KeyboardInterrupt:
            print("interrupted")
        """ % (BERLIN, BERLIN_SCEN, anytime(300.0)))
    p = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                         text=True, env=dict(os.environ), cwd=ROOT)
    try:
        assert p.stdout.readline().strip() == "planning"
        time.sleep(0.5)
        p.send_signal(signal.SIGINT)
        out, err = p.communicate(timeout=200)  # a guard against a hang, far below the plan's 300 s
    finally:
        p.kill()
        p.wait()
    assert out.strip() == "interrupted", err
    assert p.returncode == 0
