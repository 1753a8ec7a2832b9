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
