"""taut's plugin contract suites for plugins written in Python.

    taut.testing.resolver_contract(MyResolver())   # raises AssertionError on the first failed check
    taut.testing.smoother_contract(MySmoother())

runs the C++ resolver contract (taut/testing/resolver_contract.hpp: repairs every case, keeps starts,
goals and the agents in no conflict, keeps 60 % of the smoothing gain, returns on an expired deadline
or a raised cancel flag, deterministic, reusable) on an object with the methods taut.plan's resolver=
takes."""
from . import _taut


def resolver_contract(resolver, params=None):
    """Runs the resolver contract on `resolver` (configure(params) gets `params`, default {})."""
    if not hasattr(_taut, "_resolver_contract"):
        raise RuntimeError("this taut module was built without the contract suites (GoogleTest)")
    _taut._resolver_contract(resolver, {} if params is None else dict(params))


def smoother_contract(smoother, params=None):
    """Runs the smoother contract (taut/testing/smoother_contract.hpp: never lengthens a path, keeps
    starts, goals and arrival times, stays clear of walls and within the top speed, an expired
    deadline, deterministic) on an object with the methods taut.plan's smoother= takes."""
    if not hasattr(_taut, "_smoother_contract"):
        raise RuntimeError("this taut module was built without the contract suites (GoogleTest)")
    _taut._smoother_contract(smoother, {} if params is None else dict(params))
