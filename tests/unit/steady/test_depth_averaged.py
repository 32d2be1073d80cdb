"""The depth-averaged boundary-value problem (4.17)–(4.21) and the critical wall friction ζ_w*."""

import math
import re

import numpy as np
import pytest
from scipy.integrate import solve_bvp
from scipy.optimize import brentq

from chuteflow.physics.friction import scaled_basal_friction
from chuteflow.physics.material import TABLE1
from chuteflow.physics.walls import NO_SLIP, Wall
from chuteflow.steady.depth_averaged import (
    critical_wall_friction_deg,
    quadrature_refinement,
    solve_depth_averaged,
)

Y = np.linspace(0.0, 1.0, 201)


def collocation_reference(eps, slope_deg, wall):
    """(4.17) on the half channel by scipy's solve_bvp: an independent discretisation."""
    tan_zeta = math.tan(math.radians(slope_deg))

    def rhs(y, state):
        friction = np.sign(state[0]) * scaled_basal_friction(state[0], slope_deg)
        return np.vstack([state[1], 9.0 / tan_zeta * (friction - tan_zeta) / eps**2])

    if wall.is_no_slip:

        def bc(wall, centre):
            return np.array([wall[0], centre[1]])
    else:
        shear = 9.0 * math.tan(math.radians(wall.zeta_w_deg)) / (2.0 * tan_zeta)

        def bc(wall, centre):
            return np.array([eps * wall[1] - shear, centre[1]])

    y = np.linspace(0.0, 0.5, 401)
    guess = np.vstack([np.full_like(y, 0.9), np.zeros_like(y)])
    result = solve_bvp(rhs, bc, y, guess, tol=1e-9, max_nodes=200_000)
    assert result.success, result.message
    return result


@pytest.mark.parametrize(
    ("eps", "slope_deg", "wall"),
    [
        pytest.param(0.1, 26.0, NO_SLIP, id="no-slip"),
        pytest.param(0.1, 26.0, Wall.coulomb(5.0), id="slip"),
        pytest.param(0.02, 20.0, Wall.coulomb(1.0), id="wide-low-slope"),
        pytest.param(1.0, 28.0, NO_SLIP, id="narrow-steep"),
    ],
)
def test_agrees_with_independent_collocation_solver(eps, slope_deg, wall):
    reference = collocation_reference(eps, slope_deg, wall)
    solution = solve_depth_averaged(eps, slope_deg, wall)
    half = Y[Y <= 0.5]
    np.testing.assert_allclose(solution.depth_averaged_velocity(half), reference.sol(half)[0], atol=1e-7)
    fine = np.linspace(0.0, 0.5, 4001)
    reference_mean = 2.0 * np.trapezoid(reference.sol(fine)[0], fine)
    assert solution.u_f == pytest.approx(reference_mean, abs=1e-7)


def test_frictionless_walls_give_the_inviscid_solution():
    solution = solve_depth_averaged(0.1, 26.0, Wall.frictionless())
    assert np.array_equal(solution.depth_averaged_velocity(Y), np.ones_like(Y))
    assert (solution.u_f, solution.u_wall, solution.wall_condition) == (1.0, 1.0, "slip")


@pytest.mark.parametrize("wall", [NO_SLIP, Wall.coulomb(3.0), Wall.coulomb(7.0)], ids=lambda wall: wall.name)
@pytest.mark.parametrize("eps", [0.003, 0.1, 2.0])
def test_profile_is_symmetric_and_concave(eps, wall):
    u = solve_depth_averaged(eps, 26.0, wall).depth_averaged_velocity(Y)
    np.testing.assert_allclose(u, u[::-1], atol=1e-13)
    assert np.all(np.diff(u, 2) <= 1e-13)
    assert np.all(u[1:-1] > 0) and np.all(u <= 1.0)


def _distance_to(level, solution):
    return brentq(lambda y: solution.depth_averaged_velocity(y) - level, 0.0, 0.5, xtol=1e-14)


def test_wide_channels_are_inviscid_with_wall_layers_of_width_eps():
    """As ε → 0, û → 1 away from the walls and the layer where û < 0.9 has width ∝ ε."""
    widths = []
    for eps in (0.001, 0.002, 0.004):
        solution = solve_depth_averaged(eps, 26.0, NO_SLIP)
        assert solution.depth_averaged_velocity(0.25) == pytest.approx(1.0, abs=1e-12)
        assert solution.u_f == pytest.approx(1.0, abs=5 * eps)
        widths.append(_distance_to(0.9, solution) / eps)
    assert widths == pytest.approx([widths[0]] * 3, rel=1e-9)


def test_narrow_channels_approach_the_parabola_4_22():
    zeta = 26.0
    tan_zeta = math.tan(math.radians(zeta))
    errors = []
    for eps in (5.0, 10.0, 20.0):
        parabola = 9.0 / (2.0 * eps**2 * tan_zeta) * (tan_zeta - TABLE1.mu1) * Y * (1.0 - Y)
        u = solve_depth_averaged(eps, zeta, NO_SLIP).depth_averaged_velocity(Y)
        errors.append(np.max(np.abs(u - parabola)) / np.max(parabola))
    assert errors[2] < errors[1] < errors[0] < 0.05
    assert errors[0] / errors[1] == pytest.approx(4.0, rel=0.1)  # relative error O(ε⁻²)


@pytest.mark.parametrize("eps", [0.005, 0.1, 1.0])
def test_walls_stick_exactly_at_and_above_the_critical_wall_friction(eps):
    critical, error = critical_wall_friction_deg(eps, 26.0)
    assert error < 1e-8
    no_slip = solve_depth_averaged(eps, 26.0, NO_SLIP)
    below = solve_depth_averaged(eps, 26.0, Wall.coulomb(critical - 1e-3))
    assert below.wall_condition == "slip" and 0.0 < below.u_wall < 1e-3
    within_round_off = solve_depth_averaged(eps, 26.0, Wall.coulomb(critical * (1.0 - 1e-13)))
    assert (within_round_off.wall_condition, within_round_off.u_wall) == ("no-slip", 0.0)
    for angle in (critical, critical + 1e-6, critical + 1.0, 45.0, 89.0):
        above = solve_depth_averaged(eps, 26.0, Wall.coulomb(angle))
        assert above.wall_condition == "no-slip"
        assert above.u_wall == 0.0
        assert above.u_f == no_slip.u_f


def test_slip_velocity_falls_monotonically_to_zero():
    angles = np.linspace(0.0, 20.0, 81)
    slip = [solve_depth_averaged(0.1, 26.0, Wall.coulomb(float(a))).u_wall for a in angles]
    assert slip[0] == 1.0 and slip[-1] == 0.0
    assert np.all(np.diff(slip) <= 0.0)
    assert min(slip) >= 0.0


def test_critical_friction_is_the_wall_shear_of_the_no_slip_solution():
    """Tan ζ_w* = (2 tan ζ / 9) ε û'(0) for the no-slip profile, by finite differences."""
    eps, zeta = 0.1, 26.0
    solution = solve_depth_averaged(eps, zeta, NO_SLIP)
    u = solution.depth_averaged_velocity
    h = 1e-5
    slope = (-3 * u(0.0) + 4 * u(h) - u(2 * h)) / (2 * h)
    expected = math.degrees(math.atan(2 * math.tan(math.radians(zeta)) / 9 * eps * slope))
    assert solution.zeta_w_star_deg == pytest.approx(expected, abs=1e-6)


ZETAS = [19.5, 22.0, 26.0, 28.5]
EPSILONS = [0.001, 0.01, 0.1, 1.0, 10.0]
WALLS = [NO_SLIP, *(Wall.coulomb(angle) for angle in (0.0, 0.5, 5.0, 20.0, 45.0))]


@pytest.mark.parametrize("slope_deg", ZETAS)
def test_converges_over_the_stated_parameter_range(slope_deg):
    for eps in EPSILONS:
        for wall in WALLS:
            solution = solve_depth_averaged(eps, slope_deg, wall)
            assert solution.error_estimate < 1e-9, (eps, wall.name)
            assert 0.0 <= solution.u_wall <= solution.u_f <= solution.u_centre <= 1.0
            u = solution.depth_averaged_velocity(np.array([0.0, 0.5]))
            assert u[0] == pytest.approx(solution.u_wall, abs=1e-12)
            assert u[1] == pytest.approx(solution.u_centre, abs=1e-12)


def test_quadrature_refinement_converges_at_high_order():
    rows = quadrature_refinement(0.01, 26.0, Wall.coulomb(7.0), panels=(1, 2, 4, 8, 16))
    errors = [abs(r["u_f"] - rows[-1]["u_f"]) for r in rows[:-1]]
    assert all(later < earlier for earlier, later in zip(errors, errors[1:]))
    assert math.log2(errors[1] / errors[2]) > 4.0


@pytest.mark.parametrize(
    ("arguments", "message"),
    [
        pytest.param((0.0, 26.0, NO_SLIP), "eps = 0 is outside the valid range (0, inf)", id="eps-zero"),
        pytest.param((-1.0, 26.0, NO_SLIP), "eps = -1", id="eps-negative"),
        pytest.param((float("nan"), 26.0, NO_SLIP), "eps = nan is not finite", id="eps-nan"),
        pytest.param((0.1, 18.0, NO_SLIP), "slope_deg = 18 is outside the valid range (18.9, 29)", id="zeta-low"),
        pytest.param((0.1, 29.5, NO_SLIP), "slope_deg = 29.5", id="zeta-high"),
        pytest.param((0.1, 26.0, 5.0), "wall = 5.0 is not a chuteflow.physics.walls.Wall", id="wall-float"),
        pytest.param((0.1, 26.0, None), "wall = None is not a chuteflow.physics.walls.Wall", id="wall-none"),
        pytest.param((0.1, 26.0, "7"), "wall = '7' is not a chuteflow.physics.walls.Wall", id="wall-text"),
    ],
)
def test_out_of_range_input_raises_a_named_error(arguments, message):
    with pytest.raises(ValueError, match=re.escape(message)):
        solve_depth_averaged(*arguments)


@pytest.mark.parametrize(
    ("value", "message"),
    [
        pytest.param(-1.0, "zeta_w_deg = -1 is outside the valid range [0, 90)", id="zeta-w-negative"),
        pytest.param(90.0, "zeta_w_deg = 90", id="zeta-w-90"),
        pytest.param("steep", "zeta_w_deg = 'steep' is not a number", id="zeta-w-text"),
    ],
)
def test_out_of_range_wall_friction_raises_a_named_error(value, message):
    with pytest.raises(ValueError, match=re.escape(f"wall = {value!r} is not a wall ({message}")):
        solve_depth_averaged(0.1, 26.0, Wall.of(value))
    if not isinstance(value, str):
        with pytest.raises(ValueError, match=re.escape(message)):
            Wall.coulomb(value)


def test_the_profile_inversion_gives_the_quadrature_back_and_names_its_residuals_if_it_fails():
    from chuteflow.steady.depth_averaged import (
        DepthAveragedConvergenceError,
        _invert_in_panels,
        _nodes_and_weights,
        _Slope,
    )

    slope = _Slope.at(26.0, TABLE1)
    lo, hi = np.array([0.0, 1.0, 2.0, 2.0]), np.array([1.0, 2.0, 3.0, 3.0])

    def integral(a, b):  # the half-width's panel rule, one panel [a_i, b_i] at a time
        rules = [_nodes_and_weights(np.array([start, end])) for start, end in zip(a, b)]
        return np.array([(slope.deficit_and_dy_dsigma(nodes, -5.0)[1] * weights).sum() for nodes, weights in rules])

    whole = integral(lo, hi)
    gap = np.array([0.3, 0.9, 0.0, 1.0]) * whole  # inside, inside, at the panel's start, at its end
    sigma = _invert_in_panels(slope, -5.0, lo, hi, gap, whole)
    np.testing.assert_allclose(integral(lo, sigma), gap, rtol=1e-13, atol=1e-15)
    assert sigma[2] == 2.0 and sigma[3] == 3.0
    with pytest.raises(DepthAveragedConvergenceError, match=r"largest residual by iteration: \[[0-9.e+-]+, "):
        _invert_in_panels(slope, -5.0, lo, hi, gap, whole, tolerance=-1.0)
