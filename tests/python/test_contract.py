"""taut.testing.resolver_contract: the C++ resolver contract suite on a Python resolver."""
import pytest

import taut


class KeepsConflicts:
    def resolve(self, problem, plan, deadline):
        return None  # repairs nothing


class Raises:
    def configure(self, params):
        self.params = params

    def resolve(self, problem, plan, deadline):
        raise RuntimeError("not today")


def test_a_resolver_that_repairs_nothing_fails_the_contract():
    with pytest.raises(AssertionError, match=r"resolver contract, repairs: .*(conflict|collid|overlap)"):
        taut.testing.resolver_contract(KeepsConflicts())


def test_a_resolver_that_raises_fails_naming_its_exception():
    r = Raises()
    with pytest.raises(AssertionError, match=r"resolver contract, repairs: .*RuntimeError: not today"):
        taut.testing.resolver_contract(r, params={"k": 1})
    assert r.params == {"k": 1}
