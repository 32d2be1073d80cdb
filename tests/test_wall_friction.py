"""The rate-strengthening wall law (chuteflow.physics.walls) and its use in (4.20)–(4.21)."""

import csv
import json
import math
from pathlib import Path

import numpy as np
import pytest
from scipy.integrate import solve_bvp

from chuteflow.steady.depth_averaged import critical_wall_friction_deg, solve_depth_averaged
from chuteflow.physics.friction import scaled_basal_friction
from chuteflow.physics.walls import WallLaw, wall_of

QUOTED = Path(__file__).parents[1] / "data" / "paper" / "quoted_uf.csv"


def quoted_cases(theory):
    with QUOTED.open() as handle:
        rows = [row for row in csv.DictReader(handle) if row["theory"] == theory]
    return [
        pytest.param(float(row["eps"]), float(row["slope_deg"]),
                     float(row["zeta_w_deg"]) if row["zeta_w_deg"] else None, id=row["case"])
        for row in rows
    ]


@pytest.mark.parametrize(
    ("arguments", "message"),
    [
        pytest.param((10.0, 5.0, 1.0), "dynamic_deg = 5 is outside the valid range [10, 90)", id="weakening"),
        pytest.param((10.0, 20.0, 0.0), "scale = 0 is outside the valid range (0, inf)", id="zero-scale"),
        pytest.param((-1.0, 20.0, 1.0), "static_deg = -1 is outside the valid range [0, 90)", id="negative"),
        pytest.param((10.0, 90.0, 1.0), "dynamic_deg = 90 is outside the valid range [10, 90)", id="vertical"),
        pytest.param((10.0, math.nan, 1.0), "dynamic_deg = nan is not finite", id="nan"),
    ],
)
def test_bad_parameters_are_named(arguments, message):
    with pytest.raises(ValueError, match=message.replace("(", r"\(").replace(")", r"\)").replace("[", r"\[")):
        WallLaw(*arguments)


@pytest.mark.parametrize(
    ("text", "message"),
    [
        pytest.param("static=5,dynamic=10", "missing scale", id="no-scale"),
        pytest.param("static=5,scale=1", "missing dynamic", id="no-dynamic"),
        pytest.param("static=5,dynamic=x,scale=1", "dynamic = 'x' is not a number", id="not-a-number"),
        pytest.param("static=5,dynamic=10,speed=1", "'speed=1' is not one of static=", id="unknown-key"),
        pytest.param("static=5,static=6,dynamic=10", "static is given twice", id="twice"),
    ],
)
def test_bad_text_is_named(text, message):
    with pytest.raises(ValueError, match=message):
        WallLaw.parse(text)


def test_text_form_and_constant_law():
    assert WallLaw.parse("scale=0.5, dynamic=12,static=4") == WallLaw(4.0, 12.0, 0.5)
    assert WallLaw.parse("static=7,dynamic=7") == WallLaw.constant(7.0)
    assert WallLaw.constant(7.0).is_constant
    assert np.all(WallLaw.constant(7.0).coefficient([0.0, 0.3, 100.0]) == math.tan(math.radians(7.0)))


def test_energy_is_the_integral_of_the_law_and_convex():
    law = WallLaw(3.0, 20.0, 0.2)
    s = np.linspace(0.0, 3.0, 3001)
    # Φ' = μ_w and Φ'' = μ_w' by centred differences
    h = 1e-5
    inner = s[1:-1]
    np.testing.assert_allclose((law.energy(inner + h) - law.energy(inner - h)) / (2 * h),
                               law.coefficient(inner), rtol=1e-8)
    np.testing.assert_allclose((law.coefficient(inner + h) - law.coefficient(inner - h)) / (2 * h),
                               law.slope(inner), rtol=1e-6)
    assert law.energy(0.0) == 0.0 and np.all(law.slope(s) > 0.0)
    assert law.coefficient(0.0) == pytest.approx(law.mu_static)
    assert law.coefficient(1e12) == pytest.approx(law.mu_dynamic)
    # û ↦ Φ(|û|) is convex on the whole line: midpoint test on random pairs of both signs
    rng = np.random.default_rng(1)
    a, b = rng.uniform(-3.0, 3.0, (2, 10_000))
    energy = lambda u: law.energy(np.abs(u))  # noqa: E731
    assert np.all(energy((a + b) / 2) <= (energy(a) + energy(b)) / 2 + 1e-15)
    assert WallLaw.constant(10.0).energy(2.0) == pytest.approx(2.0 * math.tan(math.radians(10.0)))


@pytest.mark.parametrize(("eps", "slope_deg", "zeta_w_deg"), quoted_cases("depth-averaged"))
def test_equal_angles_reduce_to_the_constant_wall(eps, slope_deg, zeta_w_deg):
    """μ_w1 = μ_w2: the same ū_f as the constant law, for any velocity scale (no-slip: a wall
    angle above ζ_w*, which sticks)."""
    constant = solve_depth_averaged(eps, slope_deg, zeta_w_deg)
    angle = zeta_w_deg if zeta_w_deg is not None else constant.zeta_w_star_deg + 5.0
    for scale in (0.01, 0.3, 10.0):
        law = solve_depth_averaged(eps, slope_deg, wall_law=WallLaw(angle, angle, scale))
        assert abs(law.u_f - constant.u_f) <= max(law.error_estimate, constant.error_estimate)
        assert law.wall_condition == constant.wall_condition


def test_walls_stick_exactly_when_the_static_angle_reaches_the_critical_one():
    eps, zeta = 0.1, 26.0
    critical, _ = critical_wall_friction_deg(eps, zeta)
    at = solve_depth_averaged(eps, zeta, wall_law=WallLaw(critical, 25.0, 0.1))
    assert (at.wall_condition, at.u_wall) == ("no-slip", 0.0)
    assert at.u_f == solve_depth_averaged(eps, zeta).u_f
    below = solve_depth_averaged(eps, zeta, wall_law=WallLaw(critical * (1 - 1e-6), 25.0, 0.1))
    assert below.wall_condition == "slip" and 0.0 < below.u_wall < 1e-4
    # however strong the dynamic limit, a static angle below ζ_w* slips
    assert solve_depth_averaged(eps, zeta, wall_law=WallLaw(critical - 1.0, 80.0, 1e-3)).u_wall > 0.0


def test_a_larger_velocity_scale_means_less_friction_and_faster_flow():
    eps, zeta, static, dynamic = 0.1, 26.0, 2.0, 7.0
    scales = (0.01, 0.1, 0.3, 1.0, 10.0)
    u_f = [solve_depth_averaged(eps, zeta, wall_law=WallLaw(static, dynamic, s)).u_f for s in scales]
    assert np.all(np.diff(u_f) > 0.0)
    slowest, fastest = (solve_depth_averaged(eps, zeta, angle).u_f for angle in (dynamic, static))
    assert slowest < u_f[0] and u_f[-1] < fastest


def test_agrees_with_solve_bvp_and_the_nonlinear_robin_condition():
    """(4.17) with ε û'(0) = 9 μ_w(û(0))/(2 tan ζ) by scipy's collocation: an independent solve."""
    eps, zeta = 0.1, 26.0
    law = WallLaw(2.0, 9.0, 0.2)
    tan_zeta = math.tan(math.radians(zeta))

    def rhs(_y, state):
        friction = np.sign(state[0]) * scaled_basal_friction(state[0], zeta)
        return np.vstack([state[1], 9.0 / tan_zeta * (friction - tan_zeta) / eps**2])

    def bc(wall, centre):
        shear = 9.0 * float(law.coefficient(abs(wall[0]))) / (2.0 * tan_zeta)
        return np.array([eps * wall[1] - shear, centre[1]])

    y = np.linspace(0.0, 0.5, 401)
    reference = solve_bvp(rhs, bc, y, np.vstack([np.full_like(y, 0.9), np.zeros_like(y)]),
                          tol=1e-9, max_nodes=200_000)
    assert reference.success, reference.message
    solution = solve_depth_averaged(eps, zeta, wall_law=law)
    assert solution.wall_condition == "slip"
    half = np.linspace(0.0, 0.5, 101)
    np.testing.assert_allclose(solution.velocity(half), reference.sol(half)[0], atol=1e-7)
    fine = np.linspace(0.0, 0.5, 4001)
    assert solution.u_f == pytest.approx(2.0 * np.trapezoid(reference.sol(fine)[0], fine), abs=1e-7)


def test_both_wall_arguments_are_refused():
    with pytest.raises(ValueError, match="zeta_w_deg = 5 and wall_law = .* are both given"):
        solve_depth_averaged(0.1, 26.0, 5.0, wall_law=WallLaw(1.0, 2.0, 1.0))


def _json(capsys, argv):
    from chuteflow.cli import main

    assert main(argv) == 0
    return json.loads(capsys.readouterr().out)


def test_cli_wall_law_is_the_solver_law(capsys):
    case = ["depth-averaged", "--eps", "0.1", "--slope", "26", "--json"]
    result = _json(capsys, [*case, "--wall-law", "static=2,dynamic=9,scale=0.2"])
    assert result["wall_law"] == {"static_deg": 2.0, "dynamic_deg": 9.0, "scale": 0.2}
    assert result["u_f"] == solve_depth_averaged(0.1, 26.0, wall_law=WallLaw(2.0, 9.0, 0.2)).u_f
    equal = _json(capsys, [*case, "--wall-law", "static=7,dynamic=7"])
    assert equal["u_f"] == _json(capsys, [*case, "--zeta-w", "7"])["u_f"]


@pytest.mark.parametrize(
    ("arguments", "message"),
    [
        pytest.param(["--wall-law", "static=9,dynamic=2,scale=1"], "argument --wall-law: dynamic_deg = 2", id="weakening"),
        pytest.param(["--wall-law", "static=1,dynamic=2"], "argument --wall-law: missing scale", id="no-scale"),
        pytest.param(["--wall-law", "static=1,dynamic=2,scale=1", "--zeta-w", "3"], "not allowed with argument",
                     id="with-zeta-w"),
    ],
)
def test_cli_wall_law_errors_exit_2_naming_the_option(capsys, arguments, message):
    from chuteflow.cli import main

    with pytest.raises(SystemExit) as stop:
        main(["depth-averaged", "--eps", "0.1", "--slope", "26", *arguments])
    assert stop.value.code == 2
    assert message in capsys.readouterr().err


def test_cli_full_takes_the_wall_law(capsys):
    case = ["full", "--eps", "0.1", "--slope", "26", "--resolution", "4", "--json"]
    law = _json(capsys, [*case, "--wall-law", "static=7,dynamic=7"])
    assert law["wall_law"] == {"static_deg": 7.0, "dynamic_deg": 7.0, "scale": 1.0}
    assert law["u_f"] == _json(capsys, [*case, "--zeta-w", "7"])["u_f"]
    from chuteflow.steady.full_rheology import solve_with_error_estimate

    expected = solve_with_error_estimate(0.1, 26.0, resolution=4, wall_law=WallLaw(3.0, 12.0, 0.3))
    assert _json(capsys, [*case, "--wall-law", "static=3,dynamic=12,scale=0.3"])["u_f"] == expected.solution.u_f


def _law_model(law, level=1):
    from chuteflow.steady.full_rheology import scaled_section
    from chuteflow.steady.full_rheology.fem import _Model
    from chuteflow.physics.material import TABLE1

    return _Model(scaled_section(0.5, 26.0, None, TABLE1, wall_law=law), level)


def test_full_rheology_wall_energy_is_convex_with_a_consistent_hessian():
    """Along random lines through random fields E(u + t d) has non-negative second differences,
    the gradient is the derivative of E, and the Hessian (positive semi-definite) that of the gradient."""
    model = _law_model(WallLaw(2.0, 20.0, 0.1))
    assert model.section.mu_w_dynamic is not None and model.walls == [0]
    rng = np.random.default_rng(4)
    r, r_w, h = 1e-2, 1e-2, 1e-6
    for _ in range(3):
        u = np.where(model.free, rng.uniform(0.0, 2.0, model.fe.shape), 0.0)
        d = np.where(model.free, rng.standard_normal(model.fe.shape), 0.0)
        t = np.linspace(-1.0, 1.0, 41)
        energy = np.array([model.energy(u + tk * d, r, r_w) for tk in t])
        assert np.all(np.diff(energy, 2) >= -1e-12 * np.abs(energy).max())
        gradient, hessian = model.gradient_and_hessian(u, r, r_w)
        slope = (model.energy(u + h * d, r, r_w) - model.energy(u - h * d, r, r_w)) / (2 * h)
        assert np.sum(gradient * d) == pytest.approx(slope, rel=1e-6)
        g_plus, _ = model.gradient_and_hessian(u + h * d, r, r_w)
        g_minus, _ = model.gradient_and_hessian(u - h * d, r, r_w)
        dense = hessian.dense()
        np.testing.assert_allclose(dense @ d.ravel(), ((g_plus - g_minus) / (2 * h)).ravel(),
                                   rtol=1e-5, atol=1e-6 * np.abs(dense).max())
        assert d.ravel() @ dense @ d.ravel() > 0.0


@pytest.mark.parametrize(("eps", "slope_deg", "zeta_w_deg"), quoted_cases("full"))
def test_full_rheology_equal_angles_reduce_to_the_constant_wall(eps, slope_deg, zeta_w_deg):
    """μ_w1 = μ_w2: the same ū_f as the constant wall in the quoted channels, for any velocity
    scale (the no-slip channel has no Coulomb equivalent: its ε with the other channel's 7°)."""
    from chuteflow.steady.full_rheology import solve_full_rheology

    angle = 7.0 if zeta_w_deg is None else zeta_w_deg
    constant = solve_full_rheology(eps, slope_deg, angle, resolution=2)
    for scale in (0.01, 10.0):
        law = solve_full_rheology(eps, slope_deg, wall_law=WallLaw(angle, angle, scale), resolution=2)
        assert law.u_f == constant.u_f


def test_full_rheology_law_lies_between_its_limits():
    from chuteflow.steady.full_rheology import solve_full_rheology

    u_f = [solve_full_rheology(0.1, 26.0, wall_law=WallLaw(3.0, 12.0, s), resolution=4).u_f for s in (0.05, 3.0)]
    weak, strong = (solve_full_rheology(0.1, 26.0, angle, resolution=4).u_f for angle in (3.0, 12.0))
    assert strong < u_f[0] < u_f[1] < weak


@pytest.mark.parametrize("value, wall", [
    ("no-slip", None), (10, WallLaw.constant(10.0)), (3.3, WallLaw.constant(3.3)),
    ({"static_deg": 2, "dynamic_deg": 9, "scale": 0.2}, WallLaw(2.0, 9.0, 0.2)),
])
def test_a_config_wall_is_no_slip_an_angle_or_a_law(value, wall):
    assert wall_of(value) == wall


@pytest.mark.parametrize("value, message", [
    ("sticky", "wall = 'sticky' is neither"), (True, "wall = True is neither"),
    ({"static_deg": 2, "dynamic_deg": 9}, "is neither"),
    ({"static_deg": 9, "dynamic_deg": 2, "scale": 0.2}, "dynamic_deg = 2 is outside"),
])
def test_a_bad_config_wall_is_named(value, message):
    with pytest.raises(ValueError, match=message):
        wall_of(value)
