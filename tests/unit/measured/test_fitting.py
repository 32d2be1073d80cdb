"""``chuteflow fit``: wall friction recovered from synthetic measurements made by the model itself."""

import json

import numpy as np
import pandas as pd
import pytest

from chuteflow.cli import main
from chuteflow.measured import fitting, synthetic
from chuteflow.measured.observations import observations
from chuteflow.measured.schemas import ROW_COLUMN, MeasurementFileError
from chuteflow.physics.material import TABLE1
from chuteflow.physics.walls import Wall
from chuteflow.steady.channel import Channel

NARROW = (15.0, 3.01, 28.0)
"""The channel of Figure 11 (W [mm], h₀ [mm], ζ [deg]); ζ_w* ≈ 7.1°."""


FULL_LEVEL = 2
"""Mesh level of the full-theory tests (coarse, for speed: the data are made on the same mesh)."""


def generated(zeta_w_deg, seed, points=10, noise=0.01, channels=(NARROW,), **theory):
    rng = np.random.default_rng(seed)
    return synthetic.surface_velocity(Wall.coulomb(zeta_w_deg), list(channels), points, noise, rng, **theory)


def test_constant_fit_covers_the_true_angle_over_20_seeds():
    """95 % intervals: the true ζ_w = 3.3° lies inside for at least 16 of 20 noisy data sets
    (binomial(20, 0.95) gives fewer than 16 with probability 0.3 %), and the estimates are unbiased.
    """
    true = 3.3
    estimates = [
        fitting.fit_wall_friction(observations(generated(true, seed))).parameters["zeta_w_deg"] for seed in range(20)
    ]
    assert all(e.identifiable for e in estimates)
    inside = sum(e.ci_low <= true <= e.ci_high for e in estimates)
    assert inside >= 16, f"coverage {inside}/20"
    values = np.array([e.value for e in estimates])
    standard_error = np.mean([(e.ci_high - e.ci_low) / 2 for e in estimates]) / 2.0
    assert abs(values.mean() - true) < 3 * standard_error / np.sqrt(len(values))


def test_surface_velocity_and_mass_flux_together():
    """Unweighted (no uncertainty columns): both files in one fit recover ζ_w."""
    true, rng = 4.0, np.random.default_rng(7)
    surface = generated(true, 3, points=15).drop(columns="us_err_m_s")
    rows = []
    for h0 in np.linspace(2.0, 6.0, 3):
        channel = Channel.from_mm(15.0, h0, 28.0, Wall.coulomb(true))
        rows.append(
            {
                "W_mm": 15.0,
                "slope_deg": 28.0,
                "h0_mm": h0,
                "M_kg_s": channel.mass_flux_kg_s * (1 + 0.005 * rng.standard_normal()),
            }
        )
    flux = pd.DataFrame(rows).assign(**{ROW_COLUMN: range(1, 4)})
    data = observations(surface, flux)
    assert (data.points, data.weighted, len(data.channels)) == (18, False, 4)
    estimate = fitting.fit_wall_friction(data).parameters["zeta_w_deg"]
    assert estimate.identifiable and estimate.ci_low <= true <= estimate.ci_high
    assert estimate.ci_high - estimate.ci_low < 0.5


def test_sticking_walls_only_bound_the_angle_from_below():
    result = fitting.fit_wall_friction(observations(generated(20.0, 0, points=12)))
    estimate = result.parameters["zeta_w_deg"]
    assert not estimate.identifiable and estimate.value is None and estimate.ci_high is None
    assert 5.0 < estimate.ci_low <= result.critical_deg
    assert "the data only bound zeta_w >=" in estimate.note


def test_law_from_one_channel_is_not_identifiable():
    """One channel has one slip velocity: μ_w is sampled at one point, so the three law
    parameters cannot all be determined.
    """
    rng = np.random.default_rng(2)
    table = synthetic.surface_velocity(Wall(2.0, 9.0, 0.3), [NARROW], 10, 0.005, rng)
    result = fitting.fit_wall_friction(observations(table), "law")
    assert not all(e.identifiable for e in result.parameters.values())
    assert set(result.parameters) == {"static_deg", "dynamic_deg", "scale"}


def test_law_with_sticking_walls_determines_nothing():
    """No-slip data: ζ_w1 is not bounded above, and a strong law with a small static angle
    nearly sticks too, so no parameter is determined.
    """
    result = fitting.fit_wall_friction(
        observations(synthetic.surface_velocity(Wall(20.0, 30.0, 1.0), [NARROW], 12, 0.01, np.random.default_rng(0))),
        "law",
    )
    assert not any(e.identifiable for e in result.parameters.values())
    static = result.parameters["static_deg"]
    assert static.value is None and static.ci_high is None and 0.0 <= static.ci_low <= result.critical_deg
    assert "the data only bound zeta_w1 >=" in static.note


def test_full_theory_recovers_the_angle_with_its_mesh_error():
    """Data made by the full rheology (level 2) with ζ_w = 12°: the fit on the same mesh covers
    it, and the mesh check at level 4 moves the estimate by less than the interval's half-width.
    """
    true = 12.0
    table = generated(true, 4, points=12, theory="full", resolution=FULL_LEVEL)
    result = fitting.fit_wall_friction(observations(table), theory="full", resolution=FULL_LEVEL)
    estimate = result.parameters["zeta_w_deg"]
    assert (result.theory.name, result.critical_deg) == ("full", TABLE1.zeta2_deg)
    assert estimate.identifiable and estimate.ci_low <= true <= estimate.ci_high
    assert 0.0 < estimate.mesh_error < (estimate.ci_high - estimate.ci_low) / 2
    assert result.residual_rms_refined > 0.0


def test_full_theory_sticking_walls_only_bound_the_angle_from_below():
    """ζ_w = 40° ≥ ζ₂: sticking walls; the slipping branch just below ζ₂ differs from them (the
    walls slip near the surface), so only sticking walls fit and the bound is ζ₂.
    """
    table = generated(40.0, 0, points=12, theory="full", resolution=FULL_LEVEL)
    result = fitting.fit_wall_friction(observations(table), theory="full", resolution=FULL_LEVEL)
    estimate = result.parameters["zeta_w_deg"]
    assert not estimate.identifiable and estimate.value is None and estimate.mesh_error is None
    assert (estimate.ci_low, estimate.ci_high) == (result.critical_deg, None)
    assert "only sticking walls" in estimate.note
    assert result.law.static_deg == result.critical_deg


@pytest.mark.parametrize(
    ("options", "message"),
    [
        ({"theory": "ful"}, "theory = 'ful' is not one of"),
        ({"theory": "full", "resolution": 0}, "resolution = 0"),
        ({"theory": "full", "resolution": 2.5}, "resolution = 2.5 must be an integer"),
    ],
    ids=["theory", "resolution-zero", "resolution-fraction"],
)
def test_bad_theory_or_resolution_is_a_named_error(options, message):
    with pytest.raises(ValueError, match=message):
        fitting.fit_wall_friction(observations(generated(3.3, 0, points=3)), **options)


def test_too_few_points_is_a_named_error():
    with pytest.raises(ValueError, match="points = 1: a fit of 1 parameter"):
        fitting.fit_wall_friction(observations(generated(3.3, 0, points=1)))
    with pytest.raises(ValueError, match="points = 3: a fit of 3 parameter"):
        fitting.fit_wall_friction(observations(generated(3.3, 0, points=3)), "law")


def test_a_slope_outside_the_theory_names_the_row():
    table = generated(3.3, 0, points=3)
    table.loc[1, "slope_deg"] = 35.0
    with pytest.raises(MeasurementFileError, match="data row 2"):
        observations(table)


def _write(table, path):
    table.to_csv(path, index=False)
    return str(path)


def test_cli_json_is_one_object_with_the_issue_keys(tmp_path, capsys):
    path = _write(generated(3.3, 1), tmp_path / "surface.csv")
    assert main(["fit", "--surface-velocity", path, "--json", "--plot", str(tmp_path / "fit.png")]) == 0
    result = json.loads(capsys.readouterr().out)
    assert {"theory", "parameters", "residual_rms", "points"} <= set(result)
    assert (result["theory"], result["points"]) == ("depth-averaged", 10)
    assert set(result["parameters"]["zeta_w_deg"]) == {"value", "ci_low", "ci_high", "identifiable"}
    assert (tmp_path / "fit.png").stat().st_size > 0


def test_cli_full_theory_json_and_plot(tmp_path, capsys):
    path = _write(generated(8.0, 1, points=8, theory="full", resolution=FULL_LEVEL), tmp_path / "surface.csv")
    assert (
        main(
            [
                "fit",
                "--surface-velocity",
                path,
                "--theory",
                "full",
                "--resolution",
                str(FULL_LEVEL),
                "--json",
                "--plot",
                str(tmp_path / "fit.png"),
            ]
        )
        == 0
    )
    result = json.loads(capsys.readouterr().out)
    assert (result["theory"], result["resolution"], result["mesh_check_resolution"]) == ("full", FULL_LEVEL, 4)
    estimate = result["parameters"]["zeta_w_deg"]
    assert estimate["identifiable"] and estimate["ci_low"] <= 8.0 <= estimate["ci_high"]
    assert estimate["mesh_error"] >= 0.0 and result["zeta_w_sticking_deg"] == 29.0
    assert (tmp_path / "fit.png").stat().st_size > 0


@pytest.mark.parametrize(
    ("options", "message"),
    [
        (["--theory", "ful"], "argument --theory: invalid choice: 'ful'"),
        (["--theory", "full", "--resolution", "0"], "--resolution: resolution = 0 is outside the valid range"),
        (["--resolution", "4"], "--resolution is the mesh level of --theory full"),
    ],
    ids=["theory", "resolution-zero", "resolution-without-full"],
)
def test_cli_bad_theory_or_resolution_exits_2_with_a_named_error(tmp_path, capsys, options, message):
    path = _write(generated(3.3, 0), tmp_path / "surface.csv")
    try:
        status = main(["fit", "--surface-velocity", path, *options])
    except SystemExit as stop:  # argparse's own errors
        status = stop.code
    error = capsys.readouterr().err
    assert status == 2 and error.startswith("chuteflow fit: error:") and message in error


@pytest.mark.parametrize(
    ("edit", "message"),
    [
        pytest.param(lambda text: text.replace("us_m_s", "us_ms"), "unknown column(s) ['us_ms']", id="misspelt"),
        pytest.param(lambda text: text.replace("\n15.0,", "\n15.0,x", 1), "is not a number", id="not-a-number"),
        pytest.param(lambda text: "\n".join(text.splitlines()[:2]) + "\n", "points = 1", id="one-point"),
    ],
)
def test_cli_bad_files_exit_2_with_a_named_error(tmp_path, capsys, edit, message):
    path = tmp_path / "surface.csv"
    path.write_text(edit(generated(3.3, 0).to_csv(index=False)))
    assert main(["fit", "--surface-velocity", str(path)]) == 2
    error = capsys.readouterr().err
    assert error.startswith("chuteflow fit: error:") and message in error


def test_cli_needs_a_file(capsys):
    assert main(["fit"]) == 2
    assert "--surface-velocity" in capsys.readouterr().err
