"""A smoother written in Python: taut.plan(..., smoother=obj), taut.testing.smoother_contract(obj)."""
import numpy as np
import pytest

import taut
from conftest import BERLIN, BERLIN_SCEN


def drop_straight_waypoints(t):
    """The waypoints where the motion changes velocity: the same motion, fewer points."""
    keep = [0]
    for k in range(1, len(t) - 1):
        v0 = (t[k, 1:] - t[keep[-1], 1:]) / (t[k, 0] - t[keep[-1], 0])
        v1 = (t[k + 1, 1:] - t[k, 1:]) / (t[k + 1, 0] - t[k, 0])
        if not np.allclose(v0, v1, atol=1e-12):
            keep.append(k)
    keep.append(len(t) - 1)
    return t[keep] if len(t) > 1 else t


class DropStraightWaypoints:
    def configure(self, params):
        self.params = params

    def smooth(self, problem, plan, deadline):
        return [drop_straight_waypoints(t) for t in plan.trajectories]


class StraightToGoal:
    """Broken: a straight line from start to goal, through walls."""

    def smooth(self, problem, plan, deadline):
        return [np.array([t[0], [t[-1, 0], t[-1, 1], t[-1, 2]]]) for t in plan.trajectories]


class MovesTheGoal:
    def smooth(self, problem, plan, deadline):
        out = []
        for t in plan.trajectories:
            t = t.copy()
            t[-1, 1] += 0.25
            out.append(t)
        return out


def test_a_correct_python_smoother_passes_the_contract():
    s = DropStraightWaypoints()
    taut.testing.smoother_contract(s, params={"k": 2})
    assert s.params == {"k": 2}


def test_broken_smoothers_fail_the_contract():
    with pytest.raises(AssertionError, match=r"smoother contract, (never lengthens|keeps endpoints|stays clear)"):
        taut.testing.smoother_contract(MovesTheGoal())
    with pytest.raises(AssertionError, match=r"smoother contract, stays clear of walls"):
        taut.testing.smoother_contract(StraightToGoal())


@pytest.fixture(scope="module")
def berlin():
    grid = taut.load_map(BERLIN)
    starts, goals = taut.load_scenario(BERLIN_SCEN, agents=40)
    return grid, starts, goals


def test_a_python_smoother_takes_the_smoothers_place(berlin):
    grid, starts, goals = berlin
    raw = taut.plan(grid, starts, goals, config="raw", seed=1)
    # "raw" has no smoother: it runs after the generator.
    p = taut.plan(grid, starts, goals, config="raw", seed=1, smoother=DropStraightWaypoints())
    assert p.solved and taut.validate(p).ok
    assert "smoother" in p.stats["timings_ms"]
    assert sum(len(t) for t in p.trajectories) < sum(len(t) for t in raw.trajectories)
    assert p.length == pytest.approx(raw.length)  # the same motion
    # "default": in the place of its string puller, SIPP after it.
    d = taut.plan(grid, starts, goals, config="default", seed=1, smoother=DropStraightWaypoints())
    assert d.solved and taut.validate(d).ok and "resolver" in d.stats["timings_ms"]
    # Both at once.
    both = taut.plan(grid, starts, goals, config="raw", seed=1, smoother=DropStraightWaypoints(),
                     resolver=type("Keep", (), {"resolve": lambda self, *a: None})())
    assert both.solved and both.length == pytest.approx(raw.length)


def test_smoother_errors_name_the_smoother(berlin):
    grid, starts, goals = berlin

    class Boom:
        def smooth(self, problem, plan, deadline):
            raise ValueError("boom")

    with pytest.raises(taut.PluginError, match=r"smooth\(\): ValueError: boom"):
        taut.plan(grid, starts, goals, config="raw", smoother=Boom())
    with pytest.raises(taut.PluginError, match=r"the Python smoother has no smooth\(\) method"):
        taut.plan(grid, starts, goals, config="raw", smoother=object())
    # A smoother that cuts through walls: the pipeline's validator refuses the plan.
    p = taut.plan(grid, starts, goals, config="raw", smoother=StraightToGoal())
    assert not p.solved and p.code == 11
