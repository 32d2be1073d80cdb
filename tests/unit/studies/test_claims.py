"""The analyses behind Figures X1–X4 (chuteflow.studies.claims) on cheap synthetic input, and the case plan."""

import math

import numpy as np
import pytest
import xarray as xr
import yaml

from chuteflow.physics.material import TABLE1
from chuteflow.physics.walls import NO_SLIP, Wall
from chuteflow.pipeline import unsteady_cases
from chuteflow.steady.channel import Channel
from chuteflow.studies import claims
from chuteflow.unsteady.output import front_position
from workflow_runs import REPOSITORY


def test_the_efolding_fit_recovers_the_decay_time_above_the_error_floor():
    t = np.arange(0.0, 6.0, 0.05)
    error = 0.6 * np.exp(-t / 0.4) + 1e-4 + 0.1 * np.exp(-t / 0.02)  # fast start, exponential, floor
    fit = claims.efolding_time(t, error, above_final_factor=10.0, below_initial_fraction=0.5)
    assert fit["efolding_time_s"] == pytest.approx(0.4, rel=0.02)
    assert fit["fit_start_s"] > 0.0 and fit["fit_end_s"] < 3.0  # the floor (1e-4) is left out
    assert fit["fit_rms_log_residual"] < 0.05


def test_the_efolding_fit_needs_an_exponential_phase():
    t = np.linspace(0.0, 1.0, 11)
    with pytest.raises(ValueError, match="e-folding fit"):
        claims.efolding_time(t, np.where(t < 0.05, 1.0, 1e-3), 10.0, 0.5)


def test_the_development_length_is_where_h_stays_within_one_percent():
    x = (np.arange(200) + 0.5) * 0.01
    h = 5e-3 * (1.0 + 0.05 * np.exp(-x / 0.1))  # within 1 % beyond x = 0.1 ln 5 = 0.161 m
    assert claims.development_length(x, h, 5e-3) == pytest.approx(0.1 * math.log(5.0), abs=0.01)
    assert claims.development_length(x, np.full_like(x, 5e-3), 5e-3) == 0.0
    with pytest.raises(ValueError, match="end of the chute"):
        claims.development_length(x, h * (1.0 + 0.1 * (x > 1.9)), 5e-3)


def _field(h, x, y=None, time=(0.0,)):
    dims = ("time", "y", "x") if y is not None else ("time", "x")
    coords = {"time": list(time), "x": x, **({"y": y} if y is not None else {})}
    return xr.Dataset({"h": (dims, h), "u": (dims, np.ones_like(h))}, coords=coords)


def test_the_far_field_thickness_averages_over_the_width_in_the_window():
    x = (np.arange(100) + 0.5) * 0.02  # L = 2 m: the window is 1.4–1.8 m
    y = np.array([0.25, 0.75]) * 0.1
    h = np.where((x > 1.4) & (x < 1.8), 4e-3, 9e-3)[None, None, :] * np.array([0.9, 1.1])[None, :, None]
    assert claims.far_field_thickness(_field(h, x, y)) == pytest.approx(4e-3, rel=1e-12)
    flux = claims.mass_flux_profile(_field(h, x, y), 1530.0)
    assert flux[75] == pytest.approx(1530.0 * 4e-3 * 0.1, rel=1e-12)


def test_the_growth_rate_fit_recovers_a_travelling_exponential_mode():
    wavelength, sigma, omega = 0.1, -0.7, 9.0
    x = (np.arange(64) + 0.5) * wavelength / 64
    t = np.linspace(0.0, 0.5, 21)
    h = 5e-3 * (
        1.0 + 1e-3 * np.exp(sigma * t[:, None]) * np.sin(2 * math.pi * x[None, :] / wavelength - omega * t[:, None])
    )
    assert claims.growth_rate_fit(_field(h, x, time=t), wavelength) == pytest.approx(sigma, rel=1e-9)


def test_the_thickness_inversions_give_back_the_mass_flux():
    width, zeta = 0.015, 26.0
    plug = claims.inviscid_thickness(0.02, width, zeta, TABLE1)
    assert Channel(width, plug, zeta).inviscid_mass_flux_kg_s == pytest.approx(0.02, rel=1e-12)
    steady = claims.steady_thickness(0.02, width, zeta, Wall.coulomb(10.0), TABLE1)
    assert Channel(width, steady, zeta, Wall.coulomb(10.0)).mass_flux_kg_s == pytest.approx(0.02, rel=1e-9)
    assert steady > plug  # the walls slow the flow, so it is thicker


def test_the_front_is_the_furthest_wet_cell_at_each_time():
    x = (np.arange(10) + 0.5) * 0.1
    h = np.zeros((2, 3, 10))
    h[0, 1, :3] = 1e-2
    h[1, 0, :7] = 1e-2
    assert claims.front_positions(_field(h, x, np.arange(3) * 0.01, time=(0.0, 1.0)), 1e-4).tolist() == [
        pytest.approx(0.25),
        pytest.approx(0.65),
    ]


def test_the_case_plan_has_one_case_per_channel_wall_flux_and_release():
    config = yaml.safe_load((REPOSITORY / "config" / "config.yaml").read_text())
    cases = unsteady_cases(config)
    assert len(cases["x1_runs"]) == 2 * len(config["x1"]["channels"])
    assert Wall.of(cases["x1_runs"]["w15_no_slip"]["wall"]) == NO_SLIP
    coulomb = Wall.of(cases["x1_runs"]["w15_coulomb"]["wall"])
    assert coulomb == Wall.of(config["x1"]["wall"]) and coulomb.is_constant
    assert len(cases["x2_runs"]) == sum(len(series["M_kg_s"]) for series in config["x2"]["series"])
    assert cases["x2_runs"]["w100_m2"]["M_kg_s"] == config["x2"]["series"][1]["M_kg_s"][1]
    assert not any(Wall.of(case["wall"]).is_no_slip and not case["viscous"] for case in cases["x4_runs"].values())


def travelling_train(speed_m_s: float, wavelength_m: float, interval_s: float = 0.1) -> xr.Dataset:
    """A wave train h = h₀ + a sin k(x − ct), crests growing along the chute, ū = 0.3 m/s, 4 m in 1000 cells."""
    x = (np.arange(1000) + 0.5) * 4e-3
    t = np.arange(0.0, 2.0 + 1e-9, interval_s)
    amplitude = 1e-3 * (0.2 + 0.8 * x / 4.0)
    h = 5e-3 + amplitude * np.sin(2.0 * math.pi / wavelength_m * (x - speed_m_s * t[:, None]))
    return xr.Dataset({"h": (("time", "x"), h), "u": (("time", "x"), np.full_like(h, 0.3))}, coords={"time": t, "x": x})


@pytest.mark.parametrize("speed", [0.3, 0.417, 0.52])
def test_the_wave_speed_is_the_speed_of_a_travelling_train(speed):
    """A shift of a fraction of a cell per frame is resolved (0.417 m/s moves 10.4 cells), and a speed
    close to the fastest characteristic (0.3 + √(g'h) = 0.51 m/s) is not taken for one a wavelength off.
    """
    g_normal = 9.81 * math.cos(math.radians(26.0))
    measured = claims.wave_speed(travelling_train(speed, 0.2), 1.0, g_normal)
    assert measured == pytest.approx(speed, abs=0.01 * 4e-3 / 0.1)  # a hundredth of a cell per frame


def test_the_wave_speed_needs_room_downstream():
    with pytest.raises(ValueError, match="too short"):
        claims.wave_speed(travelling_train(0.4, 0.2).isel(x=slice(None, 30)), 1.0, 9.0)


def test_the_wave_heights_are_the_troughs_and_crests_of_each_stretch():
    """Crests and troughs reach h₀ ± the amplitude at the end of each stretch, up to the sampling: the
    crest nearest the end may lie one frame's travel (8 mm) or half a cell before it and be
    sampled off its peak by half a cell, together under 4e-6 m here.
    """
    train = travelling_train(0.4, 0.2, interval_s=0.02)
    rows = claims.wave_heights(train, 1.0, 4, 4.0)
    assert [(row["x_start_m"], row["x_end_m"]) for row in rows] == [(0.0, 1.0), (1.0, 2.0), (2.0, 3.0), (3.0, 4.0)]
    for row in rows:
        top = 1e-3 * (0.2 + 0.8 * row["x_end_m"] / 4.0)  # the largest amplitude of the stretch, at its end
        assert row["h_max_m"] == pytest.approx(5e-3 + top, abs=4e-6)
        assert row["h_min_m"] == pytest.approx(5e-3 - top, abs=4e-6)
        assert row["h_max_m"] <= 5e-3 + top and row["h_min_m"] >= 5e-3 - top


def test_the_front_speed_is_fitted_after_the_initial_collapse():
    t = np.linspace(0.0, 2.0, 41)
    front = np.where(t < 0.6, 0.1 + 2.0 * t**2, 0.1 + 0.72 + 2.4 * (t - 0.6))  # accelerating, then 2.4 m/s
    speed, start = claims.front_speed(t, front)
    assert start == pytest.approx(claims.FRONT_SPEED_FROM * 2.0)
    assert speed == pytest.approx(2.4, rel=1e-12)


def test_the_centreline_is_the_middle_row_or_the_mean_of_the_two():
    h = np.arange(12.0).reshape(1, 4, 3)
    odd = xr.Dataset({"h": (("time", "y", "x"), h[:, :3])})
    even = xr.Dataset({"h": (("time", "y", "x"), h)})
    assert claims.centreline(odd).tolist() == [3.0, 4.0, 5.0]
    assert claims.centreline(even).tolist() == [4.5, 5.5, 6.5]


def test_there_is_no_front_where_the_material_reaches_the_end_of_the_chute():
    x = (np.arange(10) + 0.5) * 0.1
    h = np.zeros((2, 3, 10))
    h[0, 1, :3] = 1e-2
    h[1, :, :] = 1e-2  # the chute full to its end
    field = _field(h, x, np.arange(3) * 0.01, time=(0.0, 1.0))
    assert front_position(field, 0, 1e-4) == pytest.approx(0.25)
    assert front_position(field, 1, 1e-4) is None
    with pytest.raises(ValueError, match=r"no front inside the chute at t = 1 s.*end of the chute \(x = 0.95 m\)"):
        claims.front_positions(field, 1e-4)
