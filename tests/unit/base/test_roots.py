"""The port of Brent's method gives scipy's roots to the last bit, and fails like it."""

import math

import pytest
from scipy.optimize import brentq as scipy_brentq

from chuteflow.base.roots import RootNotConverged, brentq

FUNCTIONS = [
    pytest.param(lambda x: x**3 - 2.0 * x - 5.0, 2.0, 3.0, id="wallis-cubic"),
    pytest.param(lambda x: math.cos(x) - x, 0.0, 1.0, id="cos-fixed-point"),
    pytest.param(lambda x: math.exp(x) - 1e-300 - 1.0, -5.0, 5.0, id="exp"),
    pytest.param(lambda x: (x - 0.3) ** 9, -1.0, 2.0, id="flat-ninth-power"),
    pytest.param(lambda x: math.atan(1e6 * (x - 0.7)), 0.0, 1.0, id="steep"),
    pytest.param(lambda x: x - 1.0, 1.0, 3.0, id="root-at-end"),
]


@pytest.mark.parametrize(("f", "a", "b"), FUNCTIONS)
@pytest.mark.parametrize(("xtol", "rtol"), [(2e-12, 8.881784197001252e-16), (1e-15, 1e-15), (1e-4, 1e-6)])
def test_the_same_root_as_scipy_to_the_last_bit(f, a, b, xtol, rtol):
    """Where scipy converges the roots are equal; where it does not, both give up at the same x."""
    expected, result = scipy_brentq(f, a, b, xtol=xtol, rtol=rtol, full_output=True, disp=False)
    if result.converged:
        assert brentq(f, a, b, xtol=xtol, rtol=rtol) == expected
    else:
        with pytest.raises(RootNotConverged, match=f"last x = {expected!r}"):
            brentq(f, a, b, xtol=xtol, rtol=rtol)


def test_no_bracket_and_no_convergence_are_errors():
    with pytest.raises(ValueError, match="must differ in sign"):
        brentq(lambda x: x * x + 1.0, -1.0, 1.0)
    with pytest.raises(RootNotConverged, match="no convergence in 3 iterations"):
        brentq(lambda x: math.atan(1e6 * (x - 0.7)), 0.0, 1.0, maxiter=3)
