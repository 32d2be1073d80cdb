"""Tests of the full μ(I)-rheology cross-channel solver (§6, eqs 6.13–6.30)."""

import dataclasses
import math

import numpy as np
import pytest

from chuteflow.physics.material import TABLE1
from chuteflow.physics.walls import NO_SLIP, Wall
from chuteflow.steady.full_rheology import (
    CaseSolver,
    NewtonConvergenceError,
    convergence_study,
    regularisation_error,
    scaled_section,
    solve_dimensional,
    solve_full_rheology,
    solve_with_error_estimate,
)
from chuteflow.steady.full_rheology.fem import SectionSolver, _Model

Y = np.array([0.0, 0.02, 0.1, 0.3, 0.5, 0.7, 0.95, 1.0])
Z = np.linspace(0.0, 1.0, 11)


def bagnold(z):
    """f(ẑ) = (5/3)(1 − (1 − ẑ)^{3/2}), the scaled Bagnold profile (5.3)."""
    return 5.0 / 3.0 * (1.0 - (1.0 - z) ** 1.5)


@pytest.fixture(scope="module")
def no_slip():
    """ε = 0.1, ζ = 26°, no-slip walls (the case of figure 6c,d) on a coarse mesh."""
    return solve_full_rheology(0.1, 26.0, NO_SLIP, resolution=4)


def test_frictionless_walls_give_bagnold_profile_everywhere():
    solution = solve_full_rheology(0.1, 26.0, Wall.frictionless(), resolution=4)
    yy, zz = np.meshgrid(Y, Z)
    np.testing.assert_allclose(solution.velocity(yy, zz), bagnold(zz), atol=5e-4)
    np.testing.assert_allclose(solution.depth_averaged_velocity(Y), 1.0, atol=1e-5)
    assert solution.u_f == pytest.approx(1.0, abs=1e-5)
    assert solution.u_wall_surface == pytest.approx(5.0 / 3.0, abs=5e-4)


def test_half_channel_matches_full_width_solve(no_slip):
    full = solve_full_rheology(0.1, 26.0, NO_SLIP, resolution=4, full_width=True)
    yy, zz = np.meshgrid(Y, Z)
    np.testing.assert_allclose(full.velocity(yy, zz), full.velocity(1.0 - yy, zz), atol=1e-7)
    np.testing.assert_allclose(full.velocity(yy, zz), no_slip.velocity(yy, zz), atol=1e-7)
    assert full.u_f == pytest.approx(no_slip.u_f, abs=1e-9)
    np.testing.assert_allclose(full.width_averaged_velocity(Z), no_slip.width_averaged_velocity(Z), atol=1e-8)


@pytest.mark.parametrize("wall", [pytest.param(NO_SLIP, id="no-slip"), pytest.param(Wall.coulomb(7.0), id="slip-7deg")])
def test_dimensional_problem_is_scale_invariant(wall):
    """(6.13)–(6.22) in metres at two sizes with ε = 0.1 reproduce the scaled û (6.23)."""
    scaled = solve_full_rheology(0.1, 26.0, wall, resolution=3)
    yy, zz = np.meshgrid(Y, Z)
    for width, h0 in [(0.05, 0.005), (2.0, 0.2)]:
        u0 = TABLE1.uniform_velocity_m_s(26.0, h0)
        physical = solve_dimensional(width, h0, 26.0, wall, resolution=3)
        u_hat = physical.velocity(yy * width, zz * h0) / u0
        np.testing.assert_allclose(u_hat, scaled.velocity(yy, zz), atol=1e-6)


def test_no_slip_solution_lies_below_frictionless_one(no_slip):
    yy, zz = np.meshgrid(np.linspace(0.0, 1.0, 41), np.linspace(0.0, 1.0, 41))
    u = no_slip.velocity(yy, zz)
    assert np.all(u <= bagnold(zz) + 1e-9)
    assert np.all(no_slip.velocity(0.0, Z) == 0.0)
    assert no_slip.u_f < 0.8


def test_regularisation_converges_as_r_goes_to_zero():
    values = [
        solve_full_rheology(0.1, 26.0, Wall.coulomb(7.0), resolution=3, regularisation=r).u_f
        for r in (1e-2, 1e-3, 1e-4, 1e-5)
    ]
    changes = np.abs(np.diff(values))
    assert np.all(changes[1:] < 0.3 * changes[:-1]), values


def test_large_wall_friction_sticks(no_slip):
    """Tan ζ_w ≥ μ₂: the wall shear μ(I)p < μ₂p cannot reach μ_w p, so the walls stick exactly."""
    sticking = solve_full_rheology(0.1, 26.0, Wall.coulomb(60.0), resolution=4)
    assert sticking.u_wall_surface == 0.0
    assert sticking.u_f == no_slip.u_f


def test_coulomb_term_alone_makes_a_high_friction_wall_stick_up_to_the_regularisation():
    """Without the μ_w ≥ μ₂ shortcut the wall-friction term still sticks the wall: the
    remaining slip is a regularisation artefact that falls in proportion to r.
    """
    section = dataclasses.replace(scaled_section(0.1, 26.0, NO_SLIP, TABLE1), mu_w=math.tan(math.radians(60.0)))
    slips = []
    for r in (1e-3, 1e-4):
        slips.append(float(SectionSolver(section).solve(4, r).field(0.0, 1.0)))
    assert 0.0 <= slips[1] < 10 * 1e-4
    assert slips[1] < 0.2 * slips[0]


@pytest.mark.parametrize(
    ("kwargs", "name"),
    [
        pytest.param({"eps": 0.0}, "eps", id="eps-zero"),
        pytest.param({"eps": -0.1}, "eps", id="eps-negative"),
        pytest.param({"eps": math.nan}, "eps", id="eps-nan"),
        pytest.param({"slope_deg": 18.0}, "slope_deg", id="zeta-below-zeta1"),
        pytest.param({"slope_deg": 29.5}, "slope_deg", id="zeta-above-zeta2"),
        pytest.param({"wall": 7.0}, "wall = 7.0 is not a chuteflow.physics.walls.Wall", id="wall-float"),
        pytest.param({"wall": None}, "wall = None is not a chuteflow.physics.walls.Wall", id="wall-none"),
        pytest.param({"resolution": 0}, "resolution", id="resolution-zero"),
        pytest.param({"regularisation": 0.0}, "regularisation", id="regularisation-zero"),
    ],
)
def test_bad_input_names_the_parameter(kwargs, name):
    arguments = {"eps": 0.1, "slope_deg": 26.0, "wall": Wall.coulomb(7.0)} | kwargs
    with pytest.raises(ValueError, match=name):
        solve_full_rheology(**arguments)


@pytest.mark.parametrize("zeta_w_deg", [pytest.param(-1.0, id="zeta_w-negative"), pytest.param(90.0, id="zeta_w-90")])
def test_bad_wall_friction_names_the_parameter(zeta_w_deg):
    with pytest.raises(ValueError, match="zeta_w_deg"):
        Wall.coulomb(zeta_w_deg)
    with pytest.raises(ValueError, match=r"^wall = .* \(zeta_w_deg = "):
        Wall.of(zeta_w_deg)


def test_non_convergence_reports_residual_history():
    with pytest.raises(NewtonConvergenceError, match="history") as info:
        solve_full_rheology(0.1, 26.0, NO_SLIP, resolution=3, max_newton_iterations=1)
    assert isinstance(info.value, RuntimeError)
    history = info.value.residual_history
    assert len(history) >= 2
    assert f"{history[-1]:.3e}" in str(info.value)


def test_regularisation_error_is_the_change_to_the_next_smaller_r():
    values = {1e-3: 0.80, 1e-4: 0.76, 1e-5: 0.75, 1e-6: 0.7499}
    assert regularisation_error(values, 1e-4) == pytest.approx(0.01)
    assert regularisation_error({1e-4: 0.5, 1e-5: 0.7}, 1e-4) == pytest.approx(0.2)
    with pytest.raises(ValueError, match="must include regularisation = 1e-06 and a smaller value"):
        regularisation_error(values, 1e-6)


def test_field_quadrature_is_exact_for_polynomials_of_the_element_degree():
    section = scaled_section(0.1, 26.0, NO_SLIP, TABLE1)
    fe = _Model(section, 2).fe
    y, z = fe.doflocs
    field = fe.field(y**2 * z + z**2)  # Q2 interpolates it exactly
    width = section.width
    assert field.integral() == pytest.approx(width**3 / 6 + width / 3, rel=1e-12)
    np.testing.assert_allclose(field.integral_over_y(Z), width**3 / 3 * Z + width * Z**2, rtol=1e-12)


def test_frictionless_width_average_is_the_bagnold_profile():
    frictionless = solve_full_rheology(0.1, 26.0, Wall.frictionless(), resolution=4)
    np.testing.assert_allclose(frictionless.width_averaged_velocity(Z), bagnold(Z), atol=5e-4)


def test_error_estimate_bounds_the_error_against_a_much_finer_solve():
    """No-slip walls, whose observed order drifts down under refinement: the estimate at level 4
    (levels 1, 2, 4 and r/10) covers the distance to the extrapolation of levels 4, 8, 16 at
    r = 10⁻⁵, whose own estimate is ten times smaller (benchmarks/bench_freefem.py checks the
    default level against levels 8, 16, 32).
    """
    case = (0.1, 26.0, NO_SLIP)
    coarse = solve_with_error_estimate(*case, resolution=4)
    fine = convergence_study(*case, levels=(4, 8, 16), regularisation=1e-5)
    assert fine.error_estimate < 0.1 * coarse.error_estimate
    assert abs(coarse.solution.u_f - fine.u_f_extrapolated) <= coarse.error_estimate


def test_each_level_and_regularisation_is_solved_once_and_reports_its_own_work():
    calls = []
    solver = CaseSolver(0.1, 26.0, NO_SLIP, progress=lambda *call: calls.append(call))
    study = convergence_study(0.1, 26.0, NO_SLIP, levels=(1, 2, 4), solver=solver)
    again = [solver.solve(4, r) for r in (1e-3, 1e-4, 1e-5, 1e-3)]
    solved = solver.solved
    assert [(s.resolution, s.regularisation) for s in solved] == [(1, 1e-4), (2, 1e-4), (4, 1e-4), (4, 1e-3), (4, 1e-5)]
    assert again[1] is study.finest and again[3] is again[0]
    # every Newton iterate is reported once, by the solve that made it
    assert len(calls) == sum(len(s.residual_history) for s in solved)
    assert [level for level, _, _ in calls] == [s.resolution for s in solved for _ in s.residual_history]
    assert [residual for _, _, residual in calls] == [h for s in solved for h in s.residual_history]
    assert all(s.newton_iterations < len(s.residual_history) for s in solved)
    assert [row.newton_iterations for row in study.rows] == [s.newton_iterations for s in solved[:3]]


def test_a_warm_start_from_a_nearby_wall_friction_gives_the_cold_solution_in_fewer_iterations():
    nearby = solve_full_rheology(0.2, 28.0, Wall.coulomb(5.0), resolution=4)
    cold = solve_full_rheology(0.2, 28.0, Wall.coulomb(5.3), resolution=4)
    warm = solve_full_rheology(0.2, 28.0, Wall.coulomb(5.3), resolution=4, start=nearby)
    assert abs(warm.u_f - cold.u_f) < 1e-8 and abs(warm.u_wall_surface - cold.u_wall_surface) < 1e-6
    assert warm.newton_iterations < cold.newton_iterations / 3
    with pytest.raises(ValueError, match="start = solution at eps = 0.2"):
        solve_full_rheology(0.1, 28.0, Wall.coulomb(5.3), resolution=4, start=nearby)
