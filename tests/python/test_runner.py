"""taut.Runner: the lifelong runner stepped from Python, tasks fed from Python."""
import json
import os
import signal
import subprocess
import sys
import textwrap
import threading
import time

import numpy as np
import pytest

import taut
from conftest import BERLIN, BERLIN_SCEN, ROOT, taut_cli


@pytest.fixture
def hall(tmp_path):
    """A 21 x 13 MovingAI map with two walls: (path, occupied array)."""
    occ = np.zeros((13, 21), dtype=bool)
    occ[2:10, 6] = True
    occ[6, 11:19] = True
    path = tmp_path / "hall.map"
    path.write_text("type octile\nheight 13\nwidth 21\nmap\n" +
                    "".join("".join("@" if b else "." for b in row) + "\n" for row in occ))
    return str(path), occ


STARTS = [(0, 0), (20, 0), (0, 12), (20, 12), (10, 7), (3, 5)]


def random_tasks(occ, seed):
    """Two-errand tasks on random free cells, for ever."""
    rng = np.random.default_rng(seed)
    free = np.argwhere(~occ)[:, ::-1]  # (x, y)
    while True:
        yield free[rng.integers(len(free), size=2)]


def test_a_thousand_step_loop_fed_from_python(hall, tmp_path):
    path, occ = hall
    grid = taut.load_map(path)
    runner = taut.Runner(grid, agents=STARTS, config="lifelong", seed=0, steps=1000)
    events = runner.run(1000, tasks=random_tasks(occ, 1))
    assert runner.time == 1000 and runner.stats["steps"] == 1000
    pos = runner.positions
    assert pos.shape == (6, 2) and pos.dtype == np.float64
    assert runner.tasks_finished > 50
    kinds = [e["kind"] for e in events]
    assert kinds.count("finished") == runner.tasks_finished == runner.stats["tasks_finished"]
    assert kinds.count("errand") == runner.stats["errands_finished"]
    # Every finished task was assigned to the agent that finished it, both errands reached in order.
    last_assigned = {}
    reached = {}
    for e in events:
        key = e["task_id"]
        if e["kind"] == "assigned":
            last_assigned[key] = e["agent"]
        elif e["kind"] == "errand":
            assert last_assigned[key] == e["agent"]
            reached.setdefault(key, []).append(e["errand"])
        else:
            assert last_assigned[key] == e["agent"] and reached[key] == [0, 1]
    assert all(a["step"] <= b["step"] for a, b in zip(events, events[1:]))
    # The executed motion: every step, collision-free, and `taut validate` agrees.
    plan = runner.executed()
    assert plan.agents == 6 and all(t[-1, 0] == 1000.0 for t in plan.trajectories)
    assert all(np.array_equal(t[0, 1:], s) for t, s in zip(plan.trajectories, STARTS))
    assert taut.validate(plan).ok
    out = tmp_path / "run.json"
    plan.save(str(out))
    assert json.loads(out.read_text())["map"] == path
    r = taut_cli("validate", str(out))
    assert r.returncode == 0, r.stdout + r.stderr
    with pytest.raises(taut.UsageError, match="1000 of the run's 1000 steps are done"):
        runner.step()


def test_events_say_where_agents_are(hall):
    path, occ = hall
    grid = taut.load_map(path)
    runner = taut.Runner(grid, agents=STARTS[:3], seed=2)
    ids = [runner.add_task([(18, 10), (2, 1)], task_id="crate-a"), runner.add_task((14, 3), task_id="crate-b")]
    assert ids == ["crate-a", "crate-b"]
    errands = {"crate-a": [(18, 10), (2, 1)], "crate-b": [(14, 3)]}
    seen = []
    for _ in range(200):
        for e in runner.step():
            seen.append(e)
            if e["kind"] == "errand":  # the agent stands on the errand after that step
                assert e["step"] == runner.time
                assert tuple(runner.positions[e["agent"]]) == errands[e["task_id"]][e["errand"]]
    finished = [e["task_id"] for e in seen if e["kind"] == "finished"]
    assert sorted(finished) == ["crate-a", "crate-b"]
    assert runner.open_tasks == 0 and runner.tasks_finished == 2
    runner.close()
    with pytest.raises(taut.Cancelled, match="stopped after 200 steps"):
        runner.step()
    assert taut.validate(runner.executed()).ok


def test_tasks_from_a_callable_arrive_while_running(hall):
    path, occ = hall
    grid = taut.load_map(path)
    given = []

    def arrivals(runner):
        if runner.time % 20 == 0:
            given.append(runner.time)
            return [[(20, 6)], [(0, 6)]]
        return None

    with taut.Runner(grid, agents=STARTS, seed=0) as runner:
        events = runner.run(100, tasks=arrivals)
        assert given == [0, 20, 40, 60, 80] and runner.stats["tasks_released"] == 10
        assert runner.tasks_finished >= 4
        assert {e["task_id"] for e in events} <= set(range(10))


def test_runner_errors_are_exceptions(hall, tmp_path):
    path, occ = hall
    grid = taut.load_map(path)
    with pytest.raises(taut.InputError, match=r"agent 1 starts on an obstacle \(6, 3\)"):
        taut.Runner(grid, agents=[(0, 0), (6, 3)])
    with pytest.raises(taut.InputError, match=r"two agents start on \(0, 0\)"):
        taut.Runner(grid, agents=[(0, 0), (0, 0)])
    with pytest.raises(taut.InputError, match="agent 0 starts outside the map"):
        taut.Runner(grid, agents=[(21, 0)])
    with pytest.raises(taut.ConfigError, match="no such bundled config"):
        taut.Runner(grid, agents=[(0, 0)], config="nonesuch")
    bad = tmp_path / "bad.toml"
    bad.write_text("[runner]\nwindow = 0\n[pipeline]\nstages = [\"generator\"]\n[generator]\ntype = \"pibt8\"\n")
    with pytest.raises(taut.ConfigError, match=str(bad)):
        taut.Runner(grid, agents=[(0, 0)], config=str(bad))
    runner = taut.Runner(grid, agents=[(0, 0)], steps=10)
    with pytest.raises(taut.InputError, match=r"errand 1 \(6, 2\) is on an obstacle"):
        runner.add_task([(1, 1), (6, 2)])
    walled = occ.copy()
    walled[:, 10] = True  # two halves: robots in the left one only
    split = taut.Runner(taut.Grid(walled), agents=[(0, 0), (2, 2)])
    with pytest.raises(taut.InputError, match=r"errand 0 \(15, 3\) cannot be reached by any robot"):
        split.add_task([(15, 3)])
    with pytest.raises(taut.InputError, match=r"errand 1 \(15, 3\) cannot be reached from errand 0 \(1, 1\)"):
        split.add_task([(1, 1), (15, 3)])
    assert split.add_task([(1, 1), (3, 11)]) == 0
    with pytest.raises(taut.InputError, match="at least one errand"):
        runner.add_task(np.zeros((0, 2), dtype=int))
    with pytest.raises(taut.UsageError, match="11 more asked for"):
        runner.step(11)
    assert runner.step(10) == [] and runner.time == 10


def test_stepping_releases_the_gil():
    grid = taut.load_map(BERLIN)
    starts, goals = taut.load_scenario(BERLIN_SCEN, agents=300)  # one component
    runner = taut.Runner(grid, agents=starts[:100], seed=0)
    for k in range(200):
        runner.add_task([goals[k], starts[k + 100]])
    stamps, stop = [], threading.Event()

    def tick():
        while not stop.is_set():
            stamps.append(time.monotonic())
            time.sleep(0.001)

    th = threading.Thread(target=tick)
    th.start()
    try:
        begin = time.monotonic()
        runner.step(60)
        end = time.monotonic()
    finally:
        stop.set()
        th.join()
    inside = [s for s in stamps if begin + 0.1 * (end - begin) <= s <= end - 0.1 * (end - begin)]
    assert runner.time == 60 and len(inside) > 0


def test_ctrl_c_during_a_step_raises_keyboard_interrupt():
    script = textwrap.dedent("""
        import numpy as np, taut
        grid = taut.load_map(%r)
        starts, goals = taut.load_scenario(%r, agents=1000)  # one component
        runner = taut.Runner(grid, agents=starts[:200], seed=0)
        for k in range(800):
            runner.add_task([goals[k], starts[k + 200]])
        print("stepping", flush=True)
        try:
            runner.step(1000000)
            print("finished")
        except KeyboardInterrupt:
            try:
                runner.step()
            except taut.Cancelled as e:
                print("interrupted;", e)
        """ % (BERLIN, BERLIN_SCEN))
    p = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                         text=True, env=dict(os.environ), cwd=ROOT)
    try:
        assert p.stdout.readline().strip() == "stepping"
        time.sleep(1.0)
        p.send_signal(signal.SIGINT)
        out, err = p.communicate(timeout=200)  # a guard against a hang
    finally:
        p.kill()
        p.wait()
    assert out.startswith("interrupted; the run was stopped after"), err
    assert p.returncode == 0


def test_one_thread_steps_a_run_at_a_time(hall):
    path, occ = hall
    runner = taut.Runner(taut.load_map(path), agents=STARTS, seed=0)
    for t in random_tasks(occ, 4):
        runner.add_task(t)
        if runner.open_tasks == 500:
            break
    outcome = []

    def long_step():
        try:
            runner.step(10_000_000)
        except taut.Cancelled as e:
            outcome.append(str(e))

    th = threading.Thread(target=long_step)
    th.start()
    while runner.time == 0:
        time.sleep(0.01)
    with pytest.raises(taut.UsageError, match="another thread is stepping this run"):
        runner.step()
    runner.close()  # ends the long step at its next step boundary
    th.join()
    assert len(outcome) == 1 and outcome[0].startswith("the run was stopped after")
