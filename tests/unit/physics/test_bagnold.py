"""The Bagnold reconstruction of §5: (5.1)–(5.5) and (5.9)."""

import numpy as np
import pytest
from scipy.integrate import quad, simpson

from chuteflow.physics.bagnold import bagnold_shape
from chuteflow.physics.material import TABLE1
from chuteflow.physics.walls import NO_SLIP, Wall
from chuteflow.steady.depth_averaged import solve_depth_averaged


def test_shape_is_normalised_and_matches_the_bagnold_profile():
    """∫₀¹ f = 1 (5.2), and f is (2.18) divided by (2.19)."""
    assert quad(bagnold_shape, 0, 1, epsabs=0, epsrel=1e-13)[0] == pytest.approx(1.0, rel=1e-12)
    h0, zeta = 2e-3, 24.0
    z = np.linspace(0, 1, 11)
    ratio = TABLE1.bagnold_velocity_m_s(zeta, h0, z * h0) / TABLE1.uniform_velocity_m_s(zeta, h0)
    np.testing.assert_allclose(bagnold_shape(z), ratio, rtol=1e-12)
    assert bagnold_shape(1.0) == pytest.approx(5.0 / 3.0)


def test_reconstruction_averages_back_to_the_depth_averaged_solution():
    """Depth and width averages of û(ŷ)f(ẑ) (5.1) give û(ŷ) (2.1) and û_f f(ẑ) (5.4), by quadrature."""
    solution = solve_depth_averaged(0.1, 26.0, NO_SLIP)
    y = np.linspace(0, 1, 41)
    nodes, weights = np.polynomial.legendre.leggauss(40)
    z = 0.5 * nodes + 0.5
    depth_mean = 0.5 * weights @ solution.velocity(y[None, :], z[:, None])
    np.testing.assert_allclose(depth_mean, solution.depth_averaged_velocity(y), rtol=1e-6)  # f has a (1 − ẑ)^{3/2} term
    fine_y = np.linspace(0, 1, 1001)
    z_points = np.array([0.0, 0.3, 0.7, 1.0])
    width_mean = simpson(solution.velocity(fine_y[None, :], z_points[:, None]), x=fine_y, axis=1)
    np.testing.assert_allclose(solution.width_averaged_velocity(z_points), width_mean, rtol=1e-6, atol=1e-12)
    assert simpson(solution.depth_averaged_velocity(fine_y), x=fine_y) == pytest.approx(solution.u_f, abs=1e-9)


def test_surface_velocity_is_the_bagnold_surface_value():
    """û_s = (5/3)û (5.9): the Bagnold surface velocity (2.18) at z = h₀ over its mean (2.19)."""
    zeta, h0 = 26.0, 4.55e-3
    solution = solve_depth_averaged(0.0455, zeta, Wall.coulomb(10.0))
    y = np.linspace(0, 1, 21)
    ratio = TABLE1.bagnold_velocity_m_s(zeta, h0, h0) / TABLE1.uniform_velocity_m_s(zeta, h0)
    np.testing.assert_allclose(solution.surface_velocity(y), ratio * solution.depth_averaged_velocity(y), rtol=1e-12)
    assert ratio == pytest.approx(5.0 / 3.0, rel=1e-12)


@pytest.mark.parametrize("z", [-0.1, 1.1, np.nan])
def test_shape_outside_the_layer_raises(z):
    with pytest.raises(ValueError, match="z_hat"):
        bagnold_shape(z)
