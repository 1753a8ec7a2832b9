"""A conflict resolver written in Python: taut.plan(..., resolver=obj)."""
import numpy as np
import pytest

import taut
from conftest import BERLIN, BERLIN_SCEN


@pytest.fixture(scope="module")
def berlin():
    grid = taut.load_map(BERLIN)
    starts, goals = taut.load_scenario(BERLIN_SCEN, agents=30)
    return grid, starts, goals


class Recorder:
    """Keeps what it was given and changes nothing."""

    def configure(self, params):
        self.params = params

    def resolve(self, problem, plan, deadline):
        self.problem, self.plan, self.deadline = problem, plan, deadline
        return None


class GridPlan:
    """Repairs by falling back to the grid plan (collision-free for the generator's radius)."""

    def resolve(self, problem, plan, deadline):
        return [np.column_stack([np.arange(len(plan.raw), dtype=float), plan.raw[:, i, :].astype(float)])
                for i in range(plan.raw.shape[1])]


def test_the_resolver_sees_the_problem_and_the_plan(berlin):
    grid, starts, goals = berlin
    r = Recorder()
    p = taut.plan(grid, starts, goals, config="raw", resolver=r, resolver_params={"budget": 2})
    assert r.params == {"budget": 2}
    assert np.array_equal(r.problem.starts, starts) and np.array_equal(r.problem.goals, goals)
    assert r.problem.grid.width == 256 and r.problem.radii.tolist() == [0.35] * 30
    assert r.plan.raw.shape[1:] == (30, 2) and np.array_equal(r.plan.raw[0], starts)
    assert len(r.plan.trajectories) == 30 and r.plan.trajectories[0].shape[1] == 3
    assert r.deadline > 0
    plain = taut.plan(grid, starts, goals, config="raw")
    assert p.solved and all(np.array_equal(a, b) for a, b in zip(p.trajectories, plain.trajectories))


def test_a_python_resolver_replaces_the_trajectories(berlin):
    grid, starts, goals = berlin
    p = taut.plan(grid, starts, goals, config="smooth", resolver=GridPlan())
    assert p.solved and taut.validate(p).ok
    assert np.array_equal(p.trajectories[3][:, 1:], p.raw[:, 3, :])  # what the resolver returned


def test_a_broken_resolver_fails_validation_and_errors_name_the_resolver(berlin):
    grid, starts, goals = berlin

    class Collide(GridPlan):
        def resolve(self, problem, plan, deadline):
            ts = super().resolve(problem, plan, deadline)
            k = len(ts[0]) // 2
            ts[1][k, 1:] = ts[0][k, 1:]  # agent 1 on top of agent 0 halfway; starts and goals kept
            return ts

    p = taut.plan(grid, starts, goals, config="raw", resolver=Collide())
    assert not p.solved and p.code == 11

    class Boom:
        def resolve(self, problem, plan, deadline):
            raise ValueError("boom")

    with pytest.raises(taut.PluginError, match="resolve\\(\\): ValueError: boom"):
        taut.plan(grid, starts, goals, config="raw", resolver=Boom())

    class Short:
        def resolve(self, problem, plan, deadline):
            return plan.trajectories[:1]

    with pytest.raises(taut.PluginError, match="returned 1 trajectories for 30 agents"):
        taut.plan(grid, starts, goals, config="raw", resolver=Short())
    with pytest.raises(taut.PluginError, match="no resolve\\(\\) method"):
        taut.plan(grid, starts, goals, config="raw", resolver=object())
    with pytest.raises(taut.ConfigError, match=r"<config dict>:\d+:\d+: generator.bogus: unknown key"):
        taut.plan(grid, starts, goals, resolver=Recorder(),
                  config={"pipeline": {"stages": ["generator"]}, "generator": {"type": "pibt8", "bogus": 1}})
