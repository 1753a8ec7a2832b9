"""taut's plugin contract suites for plugins written in Python.

    taut.testing.resolver_contract(MyResolver())   # raises AssertionError on the first failed check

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
