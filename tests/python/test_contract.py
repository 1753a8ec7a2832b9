"""taut.testing.resolver_contract: the C++ resolver contract suite on a Python resolver."""
import numpy as np
import pytest

import taut


class RevertConflicting:
    """A correct resolver in a few lines: every agent in a collision goes back to its grid plan,
    which is collision-free (PiBT-8 plans are safe for disks), until the validator passes. The
    others keep their smoothed trajectories."""

    def configure(self, params):
        self.params = params

    def resolve(self, problem, plan, deadline):
        ts = list(plan.trajectories)
        reverted = set()
        while True:
            v = taut.validate(ts, problem.grid, radius=problem.radii)
            if v.ok:
                return ts
            culprits = [j if j not in reverted else i for i, j, _ in v.collisions]
            culprits += [a for a, _, _ in v.obstacle_hits]
            fresh = set(culprits) - reverted
            if not fresh:
                return ts  # grid plans collide: nothing left to try (the pipeline's validator says so)
            for k in fresh:
                t0 = ts[k][0, 0]
                raw = plan.raw[:, k, :].astype(float)
                ts[k] = np.column_stack([t0 + np.arange(len(raw), dtype=float), raw])
                reverted.add(k)


class KeepsConflicts:
    def resolve(self, problem, plan, deadline):
        return None  # repairs nothing


class RevertsEveryone(RevertConflicting):
    """Collision-free, but throws away all that smoothing gained."""

    def resolve(self, problem, plan, deadline):
        return [np.column_stack([ts[0, 0] + np.arange(plan.raw.shape[0], dtype=float),
                                 plan.raw[:, k, :].astype(float)])
                for k, ts in enumerate(plan.trajectories)]


class Raises:
    def configure(self, params):
        self.params = params

    def resolve(self, problem, plan, deadline):
        raise RuntimeError("not today")


def test_a_correct_python_resolver_passes_the_contract():
    r = RevertConflicting()
    taut.testing.resolver_contract(r, params={"k": 1})
    assert r.params == {"k": 1}


def test_a_resolver_that_repairs_nothing_fails_the_contract():
    with pytest.raises(AssertionError, match=r"resolver contract, repairs: .*(conflict|collid|overlap)"):
        taut.testing.resolver_contract(KeepsConflicts())


def test_a_resolver_that_reverts_every_agent_fails_the_contract():
    with pytest.raises(AssertionError, match=r"resolver contract, (keeps agents in no conflict|keeps smoothing gain)"):
        taut.testing.resolver_contract(RevertsEveryone())


def test_a_resolver_that_raises_fails_naming_its_exception():
    r = Raises()
    with pytest.raises(AssertionError, match=r"resolver contract, repairs: .*RuntimeError: not today"):
        taut.testing.resolver_contract(r, params={"k": 1})
    assert r.params == {"k": 1}


def test_validate_checks_bare_trajectories():
    grid = taut.Grid(np.zeros((3, 6), dtype=bool))
    a = np.array([[0.0, 0, 1], [5, 5, 1]])
    b = np.array([[0.0, 5, 1], [5, 0, 1]])
    c = np.array([[0.0, 0, 0], [5, 5, 0]])
    assert taut.validate([a, c], grid, radius=0.35).ok
    v = taut.validate([a, b, c], grid, radius=[0.35, 0.35, 0.35])
    assert not v.ok and [(i, j) for i, j, _ in v.collisions] == [(0, 1)]
    with pytest.raises(taut.InputError, match="one per trajectory"):
        taut.validate([a, b], grid, radius=[0.3, 0.3, 0.3])
    with pytest.raises(taut.UsageError, match="need grid= and radius="):
        taut.validate([a, b])


def test_the_contract_passing_resolver_plans_through_the_pipeline():
    from conftest import BERLIN, BERLIN_SCEN
    grid = taut.load_map(BERLIN)
    starts, goals = taut.load_scenario(BERLIN_SCEN, agents=60)
    p = taut.plan(grid, starts, goals, config="smooth", resolver=RevertConflicting())
    raw = taut.plan(grid, starts, goals, config="raw")
    assert p.solved and taut.validate(p).ok
    assert p.length < raw.length  # smoothing gain kept
