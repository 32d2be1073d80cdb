"""The rate-strengthening wall law (chuteflow.physics.walls) and its use in (4.20)–(4.21)."""

import csv
import json
import math
import re

import numpy as np
import pytest
from scipy.integrate import solve_bvp

from chuteflow.physics.friction import scaled_basal_friction
from chuteflow.physics.walls import NO_SLIP, Wall
from chuteflow.steady.channel import Channel
from chuteflow.steady.depth_averaged import critical_wall_friction_deg, solve_depth_averaged
from workflow_runs import REPOSITORY

QUOTED = REPOSITORY / "data" / "paper" / "quoted_uf.csv"


def quoted_cases(theory):
    with QUOTED.open() as handle:
        rows = [row for row in csv.DictReader(handle) if row["theory"] == theory]
    return [
        pytest.param(float(row["eps"]), float(row["slope_deg"]), Wall.of(row["wall"]), id=row["case"]) for row in rows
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
        Wall(*arguments)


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
        Wall.parse(text)


def test_text_form_and_constant_law():
    assert Wall.parse("scale=0.5, dynamic=12,static=4") == Wall(4.0, 12.0, 0.5)
    assert Wall.parse("static=7,dynamic=7") == Wall.coulomb(7.0)
    assert Wall.coulomb(7.0).is_constant
    assert np.all(Wall.coulomb(7.0).coefficient([0.0, 0.3, 100.0]) == math.tan(math.radians(7.0)))


def test_energy_is_the_integral_of_the_law_and_convex():
    law = Wall(3.0, 20.0, 0.2)
    s = np.linspace(0.0, 3.0, 3001)
    # Φ' = μ_w and Φ'' = μ_w' by centred differences
    h = 1e-5
    inner = s[1:-1]
    np.testing.assert_allclose(
        (law.energy(inner + h) - law.energy(inner - h)) / (2 * h), law.coefficient(inner), rtol=1e-8
    )
    np.testing.assert_allclose(
        (law.coefficient(inner + h) - law.coefficient(inner - h)) / (2 * h), law.slope(inner), rtol=1e-6
    )
    assert law.energy(0.0) == 0.0 and np.all(law.slope(s) > 0.0)
    assert law.coefficient(0.0) == pytest.approx(law.mu_static)
    assert law.coefficient(1e12) == pytest.approx(law.mu_dynamic)
    # û ↦ Φ(|û|) is convex on the whole line: midpoint test on random pairs of both signs
    rng = np.random.default_rng(1)
    a, b = rng.uniform(-3.0, 3.0, (2, 10_000))
    energy = lambda u: law.energy(np.abs(u))  # noqa: E731
    assert np.all(energy((a + b) / 2) <= (energy(a) + energy(b)) / 2 + 1e-15)
    assert Wall.coulomb(10.0).energy(2.0) == pytest.approx(2.0 * math.tan(math.radians(10.0)))


@pytest.mark.parametrize(("eps", "slope_deg", "wall"), quoted_cases("depth-averaged"))
def test_equal_angles_reduce_to_the_constant_wall(eps, slope_deg, wall):
    """μ_w1 = μ_w2: the same ū_f as the constant law, for any velocity scale (no-slip: a wall
    angle above ζ_w*, which sticks).
    """
    constant = solve_depth_averaged(eps, slope_deg, wall)
    angle = constant.zeta_w_star_deg + 5.0 if wall.is_no_slip else wall.zeta_w_deg
    for scale in (0.01, 0.3, 10.0):
        law = solve_depth_averaged(eps, slope_deg, Wall(angle, angle, scale))
        assert abs(law.u_f - constant.u_f) <= max(law.error_estimate, constant.error_estimate)
        assert law.wall_condition == constant.wall_condition


def test_walls_stick_exactly_when_the_static_angle_reaches_the_critical_one():
    eps, zeta = 0.1, 26.0
    critical, _ = critical_wall_friction_deg(eps, zeta)
    at = solve_depth_averaged(eps, zeta, Wall(critical, 25.0, 0.1))
    assert (at.wall_condition, at.u_wall) == ("no-slip", 0.0)
    assert at.u_f == solve_depth_averaged(eps, zeta).u_f
    below = solve_depth_averaged(eps, zeta, Wall(critical * (1 - 1e-6), 25.0, 0.1))
    assert below.wall_condition == "slip" and 0.0 < below.u_wall < 1e-4
    # however strong the dynamic limit, a static angle below ζ_w* slips
    assert solve_depth_averaged(eps, zeta, Wall(critical - 1.0, 80.0, 1e-3)).u_wall > 0.0


def test_a_larger_velocity_scale_means_less_friction_and_faster_flow():
    eps, zeta, static, dynamic = 0.1, 26.0, 2.0, 7.0
    scales = (0.01, 0.1, 0.3, 1.0, 10.0)
    u_f = [solve_depth_averaged(eps, zeta, Wall(static, dynamic, s)).u_f for s in scales]
    assert np.all(np.diff(u_f) > 0.0)
    slowest, fastest = (solve_depth_averaged(eps, zeta, Wall.coulomb(angle)).u_f for angle in (dynamic, static))
    assert slowest < u_f[0] and u_f[-1] < fastest


def test_agrees_with_solve_bvp_and_the_nonlinear_robin_condition():
    """(4.17) with ε û'(0) = 9 μ_w(û(0))/(2 tan ζ) by scipy's collocation: an independent solve."""
    eps, zeta = 0.1, 26.0
    law = Wall(2.0, 9.0, 0.2)
    tan_zeta = math.tan(math.radians(zeta))

    def rhs(_y, state):
        friction = np.sign(state[0]) * scaled_basal_friction(state[0], zeta)
        return np.vstack([state[1], 9.0 / tan_zeta * (friction - tan_zeta) / eps**2])

    def bc(wall, centre):
        shear = 9.0 * float(law.coefficient(abs(wall[0]))) / (2.0 * tan_zeta)
        return np.array([eps * wall[1] - shear, centre[1]])

    y = np.linspace(0.0, 0.5, 401)
    reference = solve_bvp(rhs, bc, y, np.vstack([np.full_like(y, 0.9), np.zeros_like(y)]), tol=1e-9, max_nodes=200_000)
    assert reference.success, reference.message
    solution = solve_depth_averaged(eps, zeta, law)
    assert solution.wall_condition == "slip"
    half = np.linspace(0.0, 0.5, 101)
    np.testing.assert_allclose(solution.depth_averaged_velocity(half), reference.sol(half)[0], atol=1e-7)
    fine = np.linspace(0.0, 0.5, 4001)
    assert solution.u_f == pytest.approx(2.0 * np.trapezoid(reference.sol(fine)[0], fine), abs=1e-7)


@pytest.mark.parametrize(
    "wall",
    [
        pytest.param(5.0, id="angle"),
        pytest.param(None, id="none"),
        pytest.param("no-slip", id="name"),
        pytest.param({"static_deg": 1.0, "dynamic_deg": 2.0, "scale": 1.0}, id="mapping"),
    ],
)
def test_a_wall_that_is_not_a_wall_is_refused(wall):
    """The solvers take a Wall, not the forms Wall.of reads, and say so naming the argument."""
    from chuteflow.steady.full_rheology import solve_full_rheology

    message = rf"^wall = {re.escape(repr(wall))} is not a chuteflow\.physics\.walls\.Wall \(Wall\.of reads"
    with pytest.raises(ValueError, match=message):
        solve_depth_averaged(0.1, 26.0, wall)
    with pytest.raises(ValueError, match=message):
        solve_full_rheology(0.1, 26.0, wall, resolution=1)
    with pytest.raises(TypeError, match="wall_law"):  # the old second wall argument is gone
        solve_depth_averaged(0.1, 26.0, wall_law=Wall(1.0, 2.0, 1.0))


def _json(capsys, argv):
    from chuteflow.cli import main

    assert main(argv) == 0
    return json.loads(capsys.readouterr().out)


def test_cli_wall_law_is_the_solver_law(capsys):
    case = ["depth-averaged", "--eps", "0.1", "--slope", "26", "--json"]
    result = _json(capsys, [*case, "--wall", "static=2,dynamic=9,scale=0.2"])
    assert result["wall"] == "static=2,dynamic=9,scale=0.2"
    assert result["u_f"] == solve_depth_averaged(0.1, 26.0, Wall(2.0, 9.0, 0.2)).u_f
    equal = _json(capsys, [*case, "--wall", "static=7,dynamic=7"])
    assert equal["wall"] == "7.0"
    assert equal["u_f"] == _json(capsys, [*case, "--wall", "7"])["u_f"]


@pytest.mark.parametrize(
    ("arguments", "message"),
    [
        pytest.param(
            ["--wall", "static=9,dynamic=2,scale=1"],
            "argument --wall: 'static=9,dynamic=2,scale=1' is not a wall (dynamic_deg = 2",
            id="weakening",
        ),
        pytest.param(
            ["--wall", "static=1,dynamic=2"],
            "argument --wall: 'static=1,dynamic=2' is not a wall (missing scale",
            id="no-scale",
        ),
        pytest.param(
            ["--wall", "static=1,dynamic=2,speed=1"],
            "argument --wall: 'static=1,dynamic=2,speed=1' is not a wall ('speed=1' is not one of",
            id="unknown-key",
        ),
        pytest.param(["--wall", "sticky"], "argument --wall: 'sticky' is not a wall", id="unknown-name"),
    ],
)
def test_cli_wall_law_errors_exit_2_naming_the_option(capsys, arguments, message):
    from chuteflow.cli import main

    with pytest.raises(SystemExit) as stop:
        main(["depth-averaged", "--eps", "0.1", "--slope", "26", *arguments])
    assert stop.value.code == 2
    error = capsys.readouterr().err
    assert message in error and error.count("\n") == 1


def test_cli_full_takes_the_wall_law(capsys):
    case = ["full", "--eps", "0.1", "--slope", "26", "--resolution", "4", "--json"]
    law = _json(capsys, [*case, "--wall", "static=7,dynamic=7"])
    assert law["wall"] == "7.0"
    assert law["u_f"] == _json(capsys, [*case, "--wall", "7"])["u_f"]
    from chuteflow.steady.full_rheology import solve_with_error_estimate

    expected = solve_with_error_estimate(0.1, 26.0, Wall(3.0, 12.0, 0.3), resolution=4)
    result = _json(capsys, [*case, "--wall", "static=3,dynamic=12,scale=0.3"])
    assert result["wall"] == "static=3,dynamic=12,scale=0.3"
    assert result["u_f"] == expected.solution.u_f


def _law_model(law, level=1):
    from chuteflow.physics.material import TABLE1
    from chuteflow.steady.full_rheology import scaled_section
    from chuteflow.steady.full_rheology.fem import _Model

    return _Model(scaled_section(0.5, 26.0, law, TABLE1), level)


def test_full_rheology_wall_energy_is_convex_with_a_consistent_hessian():
    """Along random lines through random fields E(u + t d) has non-negative second differences,
    the gradient is the derivative of E, and the Hessian (positive semi-definite) that of the gradient.
    """
    model = _law_model(Wall(2.0, 20.0, 0.1))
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
        np.testing.assert_allclose(
            dense @ d.ravel(), ((g_plus - g_minus) / (2 * h)).ravel(), rtol=1e-5, atol=1e-6 * np.abs(dense).max()
        )
        assert d.ravel() @ dense @ d.ravel() > 0.0


@pytest.mark.parametrize(("eps", "slope_deg", "wall"), quoted_cases("full"))
def test_full_rheology_equal_angles_reduce_to_the_constant_wall(eps, slope_deg, wall):
    """μ_w1 = μ_w2: the same ū_f as the constant wall in the quoted channels, for any velocity
    scale (the no-slip channel has no Coulomb equivalent: its ε with the other channel's 7°).
    """
    from chuteflow.steady.full_rheology import solve_full_rheology

    angle = 7.0 if wall.is_no_slip else wall.zeta_w_deg
    constant = solve_full_rheology(eps, slope_deg, Wall.coulomb(angle), resolution=2)
    for scale in (0.01, 10.0):
        law = solve_full_rheology(eps, slope_deg, Wall(angle, angle, scale), resolution=2)
        assert law.u_f == constant.u_f


def test_full_rheology_law_lies_between_its_limits():
    from chuteflow.steady.full_rheology import solve_full_rheology

    u_f = [solve_full_rheology(0.1, 26.0, Wall(3.0, 12.0, s), resolution=4).u_f for s in (0.05, 3.0)]
    weak, strong = (solve_full_rheology(0.1, 26.0, Wall.coulomb(angle), resolution=4).u_f for angle in (3.0, 12.0))
    assert strong < u_f[0] < u_f[1] < weak


@pytest.mark.parametrize(
    "value, wall",
    [
        pytest.param("no-slip", NO_SLIP, id="no-slip"),
        pytest.param("frictionless", Wall.frictionless(), id="frictionless"),
        pytest.param(10, Wall.coulomb(10.0), id="int-angle"),
        pytest.param(3.3, Wall.coulomb(3.3), id="float-angle"),
        pytest.param(np.float64(3.3), Wall.coulomb(3.3), id="numpy-angle"),
        pytest.param("7", Wall.coulomb(7.0), id="text-angle"),
        pytest.param("5e-1", Wall.coulomb(0.5), id="text-exponent"),
        pytest.param("7.0", Wall.coulomb(7.0), id="text-name-of-angle"),
        pytest.param({"static_deg": 2, "dynamic_deg": 9, "scale": 0.2}, Wall(2.0, 9.0, 0.2), id="law-mapping"),
        pytest.param("static=2,dynamic=9,scale=0.2", Wall(2.0, 9.0, 0.2), id="law-text"),
        pytest.param(" static=2, scale=0.2,dynamic=9", Wall(2.0, 9.0, 0.2), id="law-text-any-order"),
        pytest.param(Wall(2.0, 9.0, 0.2), Wall(2.0, 9.0, 0.2), id="wall"),
    ],
)
def test_a_config_wall_is_no_slip_an_angle_or_a_law(value, wall):
    assert Wall.of(value) == wall


def test_of_returns_a_wall_as_it_is():
    wall = Wall(2.0, 9.0, 0.2)
    assert Wall.of(wall) is wall and Wall.of(NO_SLIP) is NO_SLIP


def test_the_forms_are_the_walls_they_name():
    assert Wall.of("no-slip").is_no_slip and Wall.of("no-slip").mu_static == math.inf
    assert math.isnan(Wall.of("no-slip").zeta_w_deg) and not Wall.of("no-slip").is_constant
    frictionless = Wall.of("frictionless")
    assert frictionless.is_constant and frictionless.zeta_w_deg == 0.0 and frictionless.mu_static == 0.0
    assert Wall.of("5e-1").zeta_w_deg == 0.5
    law = Wall.of("static=2,dynamic=9,scale=0.2")
    assert not law.is_no_slip and not law.is_constant and math.isnan(law.zeta_w_deg)
    assert law.mu_static == pytest.approx(math.tan(math.radians(2.0)))


@pytest.mark.parametrize(
    "value, message",
    [
        pytest.param(
            "sticky", "wall = 'sticky' is not a wall (zeta_w_deg = 'sticky' is not a number)", id="unknown-name"
        ),
        pytest.param("No-Slip", "wall = 'No-Slip' is not a wall", id="case-matters"),
        pytest.param(True, "wall = True is not a wall", id="bool"),
        pytest.param(None, "wall = None is not a wall", id="none"),
        pytest.param(
            -1.0, "wall = -1.0 is not a wall (zeta_w_deg = -1 is outside the valid range [0, 90)", id="negative"
        ),
        pytest.param(90, "wall = 90 is not a wall (zeta_w_deg = 90 is outside the valid range [0, 90)", id="vertical"),
        pytest.param("nan", "wall = 'nan' is not a wall (zeta_w_deg = nan is not finite)", id="nan-text"),
        pytest.param(math.inf, "wall = inf is not a wall (zeta_w_deg = inf is not finite)", id="infinite"),
        pytest.param(
            {"static_deg": 2, "dynamic_deg": 9}, "is not a wall (a law has exactly the keys", id="law-no-scale"
        ),
        pytest.param(
            {"static_deg": 2, "dynamic_deg": 9, "scale": 0.2, "x": 1}, "a law has exactly the keys", id="law-extra-key"
        ),
        pytest.param({"static_deg": 9, "dynamic_deg": 2, "scale": 0.2}, "dynamic_deg = 2 is outside", id="weakening"),
        pytest.param(
            {"static_deg": "a", "dynamic_deg": 2, "scale": 0.2},
            "static_deg = 'a' is not a number",
            id="law-not-a-number",
        ),
        pytest.param("static=2,dynamic=9", "(missing scale", id="law-text-no-scale"),
        pytest.param(
            "static=2,dynamic=9,scale=0", "scale = 0 is outside the valid range (0, inf)", id="law-text-zero-scale"
        ),
        pytest.param([7.0], "wall = [7.0] is not a wall", id="list"),
    ],
)
def test_a_bad_config_wall_is_named(value, message):
    with pytest.raises(ValueError, match=re.escape(message)):
        Wall.of(value)


@pytest.mark.parametrize("key", ["wall", "fig10.walls[1]", "cases[0].wall", "--wall"])
def test_a_bad_wall_names_the_key_it_was_read_from(key):
    with pytest.raises(ValueError, match=rf"^{re.escape(key)} = 'sticky' is not a wall \(") as caught:
        Wall.of("sticky", key)
    message = str(caught.value)
    assert "'no-slip'" in message and "'frictionless'" in message and "static_deg" in message
    assert message.count("\n") == 0


@pytest.mark.parametrize(
    "wall",
    [
        pytest.param(NO_SLIP, id="no-slip"),
        pytest.param(Wall.frictionless(), id="frictionless"),
        pytest.param(Wall.coulomb(7.0), id="coulomb-7"),
        pytest.param(Wall.coulomb(0.5), id="coulomb-0.5"),
        pytest.param(Wall.coulomb(3.3), id="coulomb-3.3"),
        pytest.param(Wall(2.0, 9.0, 0.2), id="law"),
        pytest.param(Wall(2.5, 12.25, 0.125), id="law-fractions"),
        pytest.param(Wall(4.0, 4.0, 0.5), id="law-equal-angles"),
    ],
)
def test_the_name_reads_back_as_the_same_wall(wall):
    assert Wall.of(wall.name) == Wall.of(wall.name, "cases[0].wall")
    read = Wall.of(wall.name)
    assert read.name == wall.name
    assert (read.is_no_slip, read.is_constant) == (wall.is_no_slip, wall.is_constant)
    if wall.is_constant or wall.is_no_slip:
        # the scale of a constant wall plays no part and is not named
        assert read.static_deg == wall.static_deg and read.dynamic_deg == wall.dynamic_deg
    else:
        assert read == wall


def test_names_are_the_ones_in_tables_and_config():
    assert NO_SLIP.name == "no-slip" and Wall.no_slip() == NO_SLIP
    assert Wall.coulomb(7).name == "7.0" and Wall.frictionless().name == "0.0"
    assert Wall(2.0, 9.0, 0.2).name == "static=2,dynamic=9,scale=0.2"


@pytest.mark.parametrize(
    "wall",
    [
        pytest.param(7.0, id="angle"),
        pytest.param(None, id="none"),
        pytest.param("no-slip", id="name"),
        pytest.param("static=2,dynamic=9,scale=0.2", id="law-text"),
    ],
)
def test_a_channel_takes_only_a_wall(wall):
    message = rf"^wall = {re.escape(repr(wall))} is not a chuteflow\.physics\.walls\.Wall"
    with pytest.raises(ValueError, match=message):
        Channel(0.1, 3e-3, 26.0, wall)
    with pytest.raises(ValueError, match=message):
        Channel.scaled(0.1, 26.0, wall)
    with pytest.raises(ValueError, match=message):
        Channel.from_mm(100.0, 3.0, 26.0, wall)
    with pytest.raises(ValueError, match=message):
        Channel.scaled(0.1, 26.0).with_wall(wall)
    assert Channel.scaled(0.1, 26.0, Wall.of("7")).with_wall(Wall.of("no-slip")).wall == NO_SLIP
