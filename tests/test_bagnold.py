"""The Bagnold reconstruction of §5: (5.1)–(5.5) and (5.9)."""

import numpy as np
import pytest
from scipy.integrate import quad

from chuteflow.bagnold import (
    bagnold_shape,
    reconstructed_velocity,
    surface_velocity,
    width_averaged_velocity,
)
from chuteflow.depth_averaged import solve_depth_averaged
from chuteflow.materials import TABLE1


def test_shape_is_normalised_and_matches_the_bagnold_profile():
    """∫₀¹ f = 1 (5.2), and f is (2.18) divided by (2.19)."""
    assert quad(bagnold_shape, 0, 1, epsabs=0, epsrel=1e-13)[0] == pytest.approx(1.0, rel=1e-12)
    h0, zeta = 2e-3, 24.0
    z = np.linspace(0, 1, 11)
    ratio = TABLE1.bagnold_velocity_m_s(zeta, h0, z * h0) / TABLE1.uniform_velocity_m_s(zeta, h0)
    np.testing.assert_allclose(bagnold_shape(z), ratio, rtol=1e-12)
    assert bagnold_shape(1.0) == pytest.approx(5.0 / 3.0)


def test_reconstruction_averages_back_to_the_depth_averaged_solution():
    solution = solve_depth_averaged(0.1, 26.0, None)
    y = np.linspace(0, 1, 41)
    z = np.polynomial.legendre.leggauss(12)[0] * 0.5 + 0.5
    weights = np.polynomial.legendre.leggauss(12)[1] * 0.5
    field = reconstructed_velocity(solution, y, z)
    depth_mean = weights @ field
    np.testing.assert_allclose(depth_mean, solution.velocity(y), rtol=1e-3)  # f is not polynomial
    fine_y = np.linspace(0, 1, 2001)
    mean = np.trapezoid(solution.velocity(fine_y), fine_y)
    assert mean == pytest.approx(solution.u_f, abs=1e-6)
    np.testing.assert_allclose(width_averaged_velocity(solution, z), solution.u_f * bagnold_shape(z))


def test_surface_velocity_is_five_thirds_of_the_depth_average():
    solution = solve_depth_averaged(0.0455, 26.0, 10.0)
    y = np.linspace(0, 1, 21)
    np.testing.assert_allclose(surface_velocity(solution, y), 5.0 / 3.0 * solution.velocity(y), rtol=1e-15)


@pytest.mark.parametrize("z", [-0.1, 1.1, np.nan])
def test_shape_outside_the_layer_raises(z):
    with pytest.raises(ValueError, match="z_hat"):
        bagnold_shape(z)
