"""taut.Grid, taut.load_map (MovingAI and ROS), taut.load_scenario."""
import numpy as np
import pytest

import taut
from conftest import BERLIN, BERLIN_SCEN, write_ros_map


def test_grid_from_numpy_non_square():
    occ = np.zeros((3, 7), dtype=bool)
    occ[1, 5] = True
    g = taut.Grid(occ)
    assert (g.width, g.height) == (7, 3)
    assert g.blocked.shape == (3, 7) and g.blocked.dtype == np.bool_
    assert np.array_equal(g.blocked, occ)
    with pytest.raises(ValueError):
        g.blocked[0, 0] = True  # read-only


def test_grid_accepts_ints_and_refuses_other_shapes():
    g = taut.Grid(np.array([[0, 1, 0, 0]]))
    assert g.blocked.tolist() == [[False, True, False, False]]
    with pytest.raises(taut.InputError, match="2-D array"):
        taut.Grid(np.zeros((2, 2, 2), dtype=bool))


def test_load_movingai_map(room):
    path, occ = room
    g = taut.load_map(path)
    assert (g.width, g.height) == (9, 5)
    assert np.array_equal(g.blocked, occ)
    assert g.name == "room.map"


def test_load_map_error_is_the_cli_message(tmp_path):
    bad = tmp_path / "bad.map"
    bad.write_text("type octile\nheight 2\nwidth 3\nmap\n...\n")
    with pytest.raises(taut.InputError) as e:
        taut.load_map(str(bad))
    assert str(e.value) == str(bad) + ":6: expected row 2 of 2, file ends"
    assert isinstance(e.value, taut.Error) and e.value.code == 30
    with pytest.raises(taut.InputError, match="cannot open"):
        taut.load_map(str(tmp_path / "missing.map"))


def test_load_ros_map_modes_and_unknown(tmp_path):
    px = np.array([[0, 254, 205, 100, 254, 254], [254, 254, 254, 254, 0, 30]])
    g = taut.load_map(write_ros_map(str(tmp_path), px))
    assert (g.width, g.height) == (6, 2)
    assert g.blocked.tolist() == [[True, False, True, True, False, False], [False, False, False, False, True, True]]
    assert g.unknown.tolist() == [[False, False, True, True, False, False], [False] * 6]
    assert g.resolution == pytest.approx(0.1) and g.origin == (-2.0, 1.5)
    free = taut.load_map(write_ros_map(str(tmp_path), px), unknown="free")
    assert free.blocked.tolist()[0] == [True, False, False, False, False, False]
    neg = taut.load_map(write_ros_map(str(tmp_path), px, negate=1))
    assert neg.blocked.tolist()[0] == [False, True, True, True, True, True]
    scale = taut.load_map(write_ros_map(str(tmp_path), px, mode="scale"))
    assert scale.blocked.tolist()[0] == [True, False, False, False, False, False]
    raw = taut.load_map(write_ros_map(str(tmp_path), px, mode="raw"))  # 100 blocked, > 100 unknown
    assert raw.blocked.tolist() == [[False, True, True, True, True, True], [True, True, True, True, False, False]]
    # negate in the other modes: scale reads occ = shade (100 -> 0.39: between the thresholds, a free
    # value); raw reads the pixel value itself, so negate changes nothing.
    scale_neg = taut.load_map(write_ros_map(str(tmp_path), px, mode="scale", negate=1))
    assert scale_neg.blocked.tolist()[0] == [False, True, True, False, True, True]
    assert not scale_neg.unknown.any()
    raw_neg = taut.load_map(write_ros_map(str(tmp_path), px, mode="raw", negate=1))
    assert raw_neg.blocked.tolist() == raw.blocked.tolist() and raw_neg.unknown.tolist() == raw.unknown.tolist()
    with pytest.raises(taut.UsageError, match="unknown must be"):
        taut.load_map(write_ros_map(str(tmp_path), px), unknown="maybe")


def test_load_scenario_shapes():
    starts, goals = taut.load_scenario(BERLIN_SCEN, agents=25)
    assert starts.shape == (25, 2) and goals.shape == (25, 2)
    assert starts.dtype == np.int64 and goals.dtype == np.int64
    g = taut.load_map(BERLIN)
    assert not g.blocked[starts[:, 1], starts[:, 0]].any()  # (x, y): column, row
    everything, _ = taut.load_scenario(BERLIN_SCEN)
    assert len(everything) >= 1000 and np.array_equal(everything[:25], starts)
    with pytest.raises(taut.InputError, match="agents asked for"):
        taut.load_scenario(BERLIN_SCEN, agents=10 ** 6)


def test_load_ros_map_png_gray_rgb_and_alpha(tmp_path):
    # occ = 1 - mean/255 (negate 0); occupied above 0.65, free below 0.196, unknown between.
    gray = np.array([[0, 254, 205, 100, 254, 254], [254, 254, 254, 254, 0, 30]])
    from_pgm = taut.load_map(write_ros_map(str(tmp_path), gray))
    from_png = taut.load_map(write_ros_map(str(tmp_path), gray, image="m.png"))
    assert from_png.blocked.tolist() == from_pgm.blocked.tolist()
    assert from_png.unknown.tolist() == from_pgm.unknown.tolist()
    # RGB: the channels' mean. (0, 255, 255) -> mean 170, occ 0.33: unknown; (255, 255, 180) -> 230: free;
    # (60, 0, 0) -> 20: blocked.
    rgb = np.array([[[0, 255, 255], [255, 255, 180], [60, 0, 0]]])
    g = taut.load_map(write_ros_map(str(tmp_path), rgb, image="m.png"))
    assert g.unknown.tolist() == [[True, False, False]] and g.blocked.tolist() == [[True, False, True]]
    neg = taut.load_map(write_ros_map(str(tmp_path), rgb, image="m.png", negate=1))
    assert neg.blocked.tolist() == [[True, True, False]]  # occ = mean/255: 0.67, 0.90, 0.08
    # RGBA, trinary: alpha averaged in as a fourth channel. White at alpha 255 is free; white at
    # alpha 0 has mean 191, occ 0.25: unknown; black at alpha 255 has mean 64, occ 0.75: blocked.
    rgba = np.array([[[255, 255, 255, 255], [255, 255, 255, 0], [0, 0, 0, 255], [0, 0, 0, 0]]])
    t = taut.load_map(write_ros_map(str(tmp_path), rgba, image="m.png"), unknown="free")
    assert t.unknown.tolist() == [[False, True, False, False]] and t.blocked.tolist() == [[False, False, True, True]]
    # Scale: a pixel that is not fully opaque is unknown, whatever its colour.
    s = taut.load_map(write_ros_map(str(tmp_path), rgba, image="m.png", mode="scale"), unknown="free")
    assert s.unknown.tolist() == [[False, True, False, True]] and s.blocked.tolist() == [[False, False, True, False]]
    # Raw: the channels' mean (alpha left out) is the value; 100 blocked, above 100 unknown.
    raw = np.array([[[100, 100, 100, 255], [30, 30, 30, 0], [200, 200, 200, 255]]])
    r = taut.load_map(write_ros_map(str(tmp_path), raw, image="m.png", mode="raw"), unknown="free")
    assert r.blocked.tolist() == [[True, False, False]] and r.unknown.tolist() == [[False, False, True]]
    # Gray + alpha is read too.
    ga = np.array([[[254, 255], [0, 255]]])
    assert taut.load_map(write_ros_map(str(tmp_path), ga, image="m.png")).blocked.tolist() == [[False, True]]


def test_a_broken_png_is_one_line_naming_the_image(tmp_path):
    path = write_ros_map(str(tmp_path), np.zeros((2, 3)), image="m.png")
    (tmp_path / "m.png").write_bytes((tmp_path / "m.png").read_bytes()[:40])
    with pytest.raises(taut.InputError, match=r"m\.png:1: not a readable PNG image"):
        taut.load_map(path)


def test_random_query_draws_what_the_cli_draws(tmp_path):
    import json
    from conftest import taut_cli
    grid = taut.load_map(BERLIN)
    starts, goals = taut.random_query(grid, agents=30, seed=5)
    assert starts.shape == goals.shape == (30, 2) and starts.dtype == goals.dtype == np.int64
    out = tmp_path / "p.json"
    r = taut_cli("plan", "--map", BERLIN, "--random", "30", "--seed", "5", "--config", "raw", "-q", "--out", str(out))
    assert r.returncode == 0, r.stderr
    agents = json.loads(out.read_text())["agents"]
    assert starts.tolist() == [a["start"] for a in agents] and goals.tolist() == [a["goal"] for a in agents]
    comp = taut.largest_component(grid)
    assert comp.shape[1] == 2 and comp.dtype == np.int64 and len(comp) < (~grid.blocked).sum()
    inside = {tuple(c) for c in comp.tolist()}
    assert all(tuple(c) in inside for c in starts.tolist() + goals.tolist())
    assert not grid.blocked[comp[:, 1], comp[:, 0]].any()
    with pytest.raises(taut.UsageError, match="agents must be positive"):
        taut.random_query(grid, agents=0)
