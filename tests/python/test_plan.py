"""taut.plan, taut.Plan, taut.load_plan, taut.validate, and errors as exceptions."""
import json
import os

import numpy as np
import pytest

import taut
from conftest import BERLIN, BERLIN_SCEN, taut_cli


@pytest.fixture(scope="module")
def berlin():
    grid = taut.load_map(BERLIN)
    starts, goals = taut.load_scenario(BERLIN_SCEN, agents=60)
    return grid, starts, goals


@pytest.fixture(scope="module")
def berlin_plan(berlin):
    grid, starts, goals = berlin
    return taut.plan(grid, starts, goals, config="default", seed=4)


def test_plan_shapes_and_stats(berlin, berlin_plan):
    grid, starts, goals = berlin
    p = berlin_plan
    assert p.solved and p.status == "solved" and p.code == 0
    raw = p.raw
    assert raw.dtype == np.int64 and raw.ndim == 3 and raw.shape[1:] == (60, 2)
    assert np.array_equal(raw[0], starts) and np.array_equal(raw[-1], goals)
    assert len(p.trajectories) == 60
    for i, t in enumerate(p.trajectories):
        assert t.dtype == np.float64 and t.ndim == 2 and t.shape[1] == 3
        assert t[0].tolist() == [0.0, starts[i][0], starts[i][1]]
        assert t[-1, 1:].tolist() == [goals[i][0], goals[i][1]]
        assert np.all(np.diff(t[:, 0]) > 0)
    assert p.length == pytest.approx(p.stats["length"])
    assert p.stats["makespan"] == raw.shape[0] - 1
    assert "total" in p.stats["timings_ms"]
    assert 0 < p.lower_bound() <= p.length
    assert np.array_equal(p.starts, starts) and np.array_equal(p.goals, goals)
    assert p.grid.width == grid.width


def test_plan_equals_the_cli_for_the_same_seed(tmp_path, berlin, berlin_plan):
    mine = tmp_path / "py.json"
    berlin_plan.save(str(mine))
    cli = tmp_path / "cli.json"
    r = taut_cli("plan", "--map", BERLIN, "--scen", BERLIN_SCEN, "--agents", "60", "--seed", "4", "-q",
                 "--out", str(cli))
    assert r.returncode == 0, r.stderr
    a, b = json.loads(mine.read_text()), json.loads(cli.read_text())
    assert a["agents"] == b["agents"]
    for k in ("makespan", "sum_of_costs", "length", "solved"):
        assert a["stats"][k] == b["stats"][k]
    # the same map record: size and the grid's hash
    assert a["map_hash"].startswith("fnv1a64:")
    for k in ("width", "height", "map_hash", "map"):  # the map as given, as the CLI records --map
        assert a[k] == b[k]


def test_save_load_validate(tmp_path, berlin, berlin_plan):
    grid = berlin[0]
    path = str(tmp_path / "plan.json")
    berlin_plan.save(path)
    back = taut.load_plan(path)
    assert back.solved and back.agents == 60
    assert back.raw.shape == (0, 60, 2)  # the file holds no grid plan
    for a, b in zip(back.trajectories, berlin_plan.trajectories):
        assert np.array_equal(a, b)
    assert back.lower_bound(grid) == pytest.approx(berlin_plan.lower_bound())
    v = taut.validate(back, grid)
    assert v.ok and bool(v) and v.collisions == [] and v.obstacle_hits == []
    assert taut.validate(berlin_plan).ok  # the plan's own grid
    with pytest.raises(taut.UsageError, match="give its grid"):
        taut.validate(back)
    with pytest.raises(taut.InputError, match="plan is for a 256x256 map"):
        taut.validate(back, taut.Grid(np.zeros((4, 5), dtype=bool)))
    other = np.array(grid.blocked)  # the same size, one cell more blocked
    other[0, 0] = not other[0, 0]
    with pytest.raises(taut.InputError, match="differs from the one the plan was made on"):
        taut.validate(back, taut.Grid(other))
    assert r_cli_validates(path)


def r_cli_validates(path):
    return taut_cli("validate", path, "--map", BERLIN).returncode == 0


def test_validate_reports_collisions_and_obstacle_hits(tmp_path):
    occ = np.zeros((3, 6), dtype=bool)
    occ[0, 3] = True
    grid = taut.Grid(occ)
    plan = {"format": "taut-plan", "version": 1, "map": "array", "width": 6, "height": 3,
            "agents": [{"id": 0, "radius": 0.35, "start": [0, 1], "goal": [5, 1],
                        "path": [[0, 0, 1], [5, 5, 1]]},
                       {"id": 1, "radius": 0.35, "start": [5, 1], "goal": [0, 1],
                        "path": [[0, 5, 1], [5, 0, 1]]},
                       {"id": 2, "radius": 0.35, "start": [0, 0], "goal": [5, 0],
                        "path": [[0, 0, 0], [5, 5, 0]]}],
            "stats": {"solved": True}}
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(plan))
    v = taut.validate(taut.load_plan(str(path)), grid)
    assert not v.ok
    assert [(i, j) for i, j, _ in v.collisions][:1] == [(0, 1)]
    assert all(isinstance(t, float) for _, _, t in v.collisions)
    assert {(a, cell) for a, _, cell in v.obstacle_hits} == {(2, (3, 0))}


def test_config_by_name_path_and_dict(berlin):
    grid, starts, goals = berlin
    by_name = taut.plan(grid, starts[:20], goals[:20], config="raw", seed=1)
    by_path = taut.plan(grid, starts[:20], goals[:20], config=os.path.join(taut.data_dir(), "configs", "raw.toml"),
                        seed=1)
    by_dict = taut.plan(grid, starts[:20], goals[:20], seed=1,
                        config={"pipeline": {"stages": ["generator"], "radius": 0.35},
                                "generator": {"type": "pibt8", "connectivity": 8}})
    for p in (by_path, by_dict):
        assert np.array_equal(p.raw, by_name.raw)
        assert all(np.array_equal(a, b) for a, b in zip(p.trajectories, by_name.trajectories))
    assert "default" in taut.configs() and "raw" in taut.configs()


def test_radius_and_time_limit_reach_the_pipeline(tmp_path, berlin):
    grid, starts, goals = berlin
    p = taut.plan(grid, starts[:5], goals[:5], config="raw", radius=0.2)
    path = str(tmp_path / "r.json")
    p.save(path)
    assert {a["radius"] for a in json.loads(open(path).read())["agents"]} == {0.2}
    with pytest.raises(taut.TimeLimit) as e:
        taut.plan(grid, starts, goals, time_limit=1e-9)
    assert e.value.code == 20 and "time limit" in str(e.value)


def test_errors_are_exceptions_with_the_cli_messages(tmp_path, room):
    path, occ = room
    grid = taut.load_map(path)
    s, g = np.array([[0, 0]]), np.array([[8, 0]])
    with pytest.raises(taut.InputError, match=r"agent 0: start \(4, 0\) is on an obstacle"):
        taut.plan(grid, np.array([[4, 0]]), g)
    with pytest.raises(taut.InputError, match="agent 0: goal is outside the map"):
        taut.plan(grid, s, np.array([[9, 0]]))
    with pytest.raises(taut.InputError, match=r"\(N, 2\) integer array"):
        taut.plan(grid, np.zeros((1, 3)), g)
    with pytest.raises(taut.ConfigError, match="no such bundled config"):
        taut.plan(grid, s, g, config="nonesuch")
    with pytest.raises(taut.ConfigError, match=r"<config dict>:\d+:\d+: generator.bogus: unknown key"):
        taut.plan(grid, s, g, config={"pipeline": {"stages": ["generator"]},
                                      "generator": {"type": "pibt8", "bogus": 1}})
    with pytest.raises(taut.PluginError, match="unknown plugin type 'nonesuch'"):
        taut.plan(grid, s, g, config={"pipeline": {"stages": ["generator"]}, "generator": {"type": "nonesuch"}})
    with pytest.raises(taut.UsageError, match="radius must be in"):
        taut.plan(grid, s, g, radius=0.7)
    with pytest.raises(taut.UsageError, match="seed"):
        taut.plan(grid, s, g, seed=-1)
    bad = tmp_path / "bad.toml"
    bad.write_text("[pipeline]\nstages = [\n")
    with pytest.raises(taut.ConfigError, match=str(bad) + r":\d+:\d+"):
        taut.plan(grid, s, g, config=str(bad))
    for cls in (taut.InputError, taut.ConfigError, taut.PluginError, taut.UsageError, taut.TimeLimit,
                taut.Cancelled, taut.OutOfMemory, taut.InternalError):
        assert issubclass(cls, taut.Error) and issubclass(cls, RuntimeError)
    assert (taut.InputError.code, taut.ConfigError.code, taut.PluginError.code) == (30, 31, 32)


def test_an_unreachable_goal_is_an_unsolved_plan(room):
    path, occ = room
    occ = occ.copy()
    occ[4, 4] = True  # the wall now cuts the room in two
    grid = taut.Grid(occ)
    p = taut.plan(grid, np.array([[0, 0]]), np.array([[8, 0]]), config="raw")
    assert not p.solved and p.code == 10 and p.status != "solved"
