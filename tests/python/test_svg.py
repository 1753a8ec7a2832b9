"""Plan and Grid show as pictures in notebooks (_repr_svg_, taut render's SVG)."""
import json
import re

import numpy as np

import taut


def test_grid_svg_draws_the_blocked_cells():
    occ = np.zeros((3, 8), dtype=bool)
    occ[1, 2:5] = True
    svg = taut.Grid(occ)._repr_svg_()
    assert svg.startswith("<?xml") and "<svg" in svg and 'class="blocked"' in svg
    # taut render's picture: the 8 x 3 map in plan coordinates, row 1's cells 2 to 4 blocked
    assert '<rect class="free" x="-0.5" y="-0.5" width="8" height="3"' in svg
    assert 'd="M1.5 0.5h3v1h-3z"' in svg


def test_plan_svg_draws_raw_paths_trajectories_and_conflicts(tmp_path):
    occ = np.zeros((4, 9), dtype=bool)
    occ[0:3, 4] = True
    grid = taut.Grid(occ)
    plan = taut.plan(grid, np.array([[0, 0], [8, 0]]), np.array([[8, 1], [0, 1]]), config="default")
    svg = plan._repr_svg_()
    assert plan.solved and 'class="trajectory"' in svg and 'class="raw"' in svg
    assert set(re.findall(r'data-agent="(\d+)"', svg)) == {"0", "1"}
    assert 'class="conflict"' not in svg
    path = tmp_path / "p.json"
    plan.save(str(path))
    loaded = taut.load_plan(str(path))
    assert loaded._repr_svg_() is None  # no grid to draw on
    assert 'class="trajectory"' in loaded.svg(grid) and 'class="raw"' not in loaded.svg(grid)
    # Two agents swapping along one row collide: the picture marks it.
    bad = json.loads(path.read_text())
    bad["agents"][0]["path"] = [[0, 0, 3], [8, 8, 3]]
    bad["agents"][1]["path"] = [[0, 8, 3], [8, 0, 3]]
    path.write_text(json.dumps(bad))
    assert 'class="conflict"' in taut.load_plan(str(path)).svg(grid)
