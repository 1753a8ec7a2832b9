"""Plans on ROS maps: the map's resolution and origin recorded, paths in metres (taut plan --units m,
Plan.save(units="m")) read back in cells by taut validate, taut render and taut.load_plan."""
import json
import re

import numpy as np
import pytest

import taut
from conftest import taut_cli, write_ros_map

RES, ORIGIN = 0.25, (-2.0, 1.5)


@pytest.fixture
def ros(tmp_path):
    """A 9 x 5 ROS map (PNG) with a wall, a scenario on it: (yaml path, scen path, grid)."""
    px = np.full((5, 9), 254)
    px[0:3, 4] = 0
    yaml = write_ros_map(str(tmp_path), px, origin=ORIGIN, resolution=RES, image="m.png")
    scen = tmp_path / "m.scen"
    pairs = [(0, 0, 8, 1), (8, 0, 0, 1), (0, 4, 8, 4), (3, 1, 6, 2)]
    scen.write_text("version 1\n" + "".join("0\tm.yaml\t9\t5\t%d\t%d\t%d\t%d\t1\n" % p for p in pairs))
    return yaml, str(scen), taut.load_map(yaml)


def metres(x, y):
    """Plan coordinates on the 9 x 5 map -> the map frame (y up from the bottom edge)."""
    return ORIGIN[0] + (x + 0.5) * RES, ORIGIN[1] + (5 - 0.5 - y) * RES


def cli_plan(tmp_path, yaml, scen, units):
    out = str(tmp_path / ("plan_%s.json" % units))
    r = taut_cli("plan", "--map", yaml, "--scen", scen, "--agents", "4", "--seed", "2", "--units", units, "-q",
                 "--out", out)
    assert r.returncode == 0, r.stderr
    return out


def test_units_m_writes_metres_in_the_map_frame(tmp_path, ros):
    yaml, scen, grid = ros
    cells, m = cli_plan(tmp_path, yaml, scen, "cells"), cli_plan(tmp_path, yaml, scen, "m")
    a, b = json.loads(open(cells).read()), json.loads(open(m).read())
    assert a["frame"] == {"resolution": RES, "origin": list(ORIGIN), "units": "cells"} and a["version"] == 2
    assert b["frame"] == {"resolution": RES, "origin": list(ORIGIN), "units": "m"} and b["version"] == 3
    for pa, pb in zip(a["agents"], b["agents"]):
        assert pa["start"] == pb["start"] and pa["goal"] == pb["goal"]  # cells
        assert len(pa["path"]) == len(pb["path"])
        for (t, x, y), (tm, xm, ym) in zip(pa["path"], pb["path"]):
            assert tm == t and (xm, ym) == pytest.approx(metres(x, y), abs=1e-12)
    # Agent 0 starts at cell (0, 0), the top-left: in metres the left edge's first cell, the top row.
    assert b["agents"][0]["path"][0][1:] == pytest.approx([-1.875, 2.625])


def test_a_plan_in_metres_reads_back_in_cells(tmp_path, ros):
    yaml, scen, grid = ros
    cells, m = cli_plan(tmp_path, yaml, scen, "cells"), cli_plan(tmp_path, yaml, scen, "m")
    back, ref = taut.load_plan(m), taut.load_plan(cells)
    assert back.frame == {"resolution": RES, "origin": ORIGIN, "units": "m"}
    for t, u in zip(back.trajectories, ref.trajectories):
        assert np.allclose(t, u, atol=1e-9)
        assert np.array_equal(t[0, 1:], u[0, 1:]) and np.array_equal(t[-1, 1:], u[-1, 1:])  # cell centres exact
    assert taut.validate(back, grid).ok
    r = taut_cli("validate", m)
    assert r.returncode == 0, r.stdout + r.stderr
    # taut render draws the same picture from either file.
    svgs = []
    for plan in (cells, m):
        out = str(tmp_path / "p.svg")
        r = taut_cli("render", plan, "--out", out, "-q")
        assert r.returncode == 0, r.stderr
        svgs.append(re.sub(r"plan_(cells|m)\.json", "", open(out).read()))
    assert svgs[0] == svgs[1]


def test_python_plans_record_the_frame_and_match_the_cli(tmp_path, ros):
    yaml, scen, grid = ros
    starts, goals = taut.load_scenario(scen)
    plan = taut.plan(grid, starts, goals, seed=2)
    assert plan.frame == {"resolution": RES, "origin": ORIGIN, "units": "cells"}
    assert plan.map == yaml  # the path as given, as taut plan records --map
    mine = str(tmp_path / "py_m.json")
    plan.save(mine, units="m")
    a, b = json.loads(open(mine).read()), json.loads(open(cli_plan(tmp_path, yaml, scen, "m")).read())
    assert a["map"] == b["map"] and a["frame"] == b["frame"] and a["agents"] == b["agents"]
    with pytest.raises(taut.UsageError, match="units must be"):
        plan.save(mine, units="feet")


def test_movingai_plans_record_no_frame(tmp_path, room):
    path, occ = room
    plan = taut.plan(taut.load_map(path), [[0, 0]], [[8, 0]])
    assert plan.frame is None
    out = str(tmp_path / "p.json")
    plan.save(out)
    assert "frame" not in json.loads(open(out).read())


def test_a_bad_frame_is_one_line_naming_the_place(tmp_path, ros):
    yaml, scen, grid = ros
    m = json.loads(open(cli_plan(tmp_path, yaml, scen, "m")).read())
    bad = tmp_path / "bad.json"
    m["frame"]["units"] = "feet"
    bad.write_text(json.dumps(m))
    with pytest.raises(taut.InputError, match=r"bad\.json:\d+:\d+: frame\.units: expected \"cells\" or \"m\""):
        taut.load_plan(str(bad))
    m["frame"]["units"], m["version"] = "m", 2
    bad.write_text(json.dumps(m))
    with pytest.raises(taut.InputError, match="paths in metres need version 3"):
        taut.load_plan(str(bad))


def test_units_flag_errors_are_usage_errors(tmp_path, ros):
    yaml, scen, grid = ros
    base = ["plan", "--map", yaml, "--scen", scen, "--agents", "4", "--out", str(tmp_path / "x")]
    r = taut_cli(*base, "--units", "m", "--format", "mapf-vis")
    assert r.returncode == 33 and "--units m is for the JSON plan file" in r.stderr
    r = taut_cli(*base, "--units", "feet")
    assert r.returncode == 33 and "--units" in r.stderr
