"""Tests of the dimensional layer :mod:`chuteflow.steady.channel`: fluxes (5.6)–(5.8) and u_s (5.9)."""

import math

import numpy as np
import pytest

from chuteflow.physics.material import TABLE1
from chuteflow.physics.walls import NO_SLIP, Wall
from chuteflow.steady.channel import Channel
from chuteflow.studies.sweeps import mass_flux_table, surface_velocity_table


def relative_flux_deficit(channel: Channel) -> float:
    """1 − M/M₀: how far the viscous flux falls below the inviscid one."""
    return 1.0 - channel.mass_flux_kg_s / channel.inviscid_mass_flux_kg_s


@pytest.mark.parametrize(
    "wall",
    [pytest.param(NO_SLIP, id="no-slip"), pytest.param(Wall.coulomb(3.3), id="slip-3.3deg")],
)
def test_mass_flux_tends_to_inviscid_in_wide_channels(wall):
    """At fixed h₀ = 3 mm, M → M₀ (5.8) as W → ∞: the wall layers carry a vanishing share."""
    widths = [0.015, 0.1, 1.0, 10.0]
    deficits = [relative_flux_deficit(Channel(width, 3.0e-3, 26.0, wall)) for width in widths]
    assert all(d > 0.0 for d in deficits), deficits
    assert all(np.diff(deficits) < 0.0), f"1 - M/M0 does not decrease with W: {deficits}"
    assert deficits[-1] < 1e-3, f"1 - M/M0 = {deficits[-1]:g} at W = 10 m"


@pytest.mark.parametrize(
    ("slope_deg", "wall"),
    [
        pytest.param(26.0, NO_SLIP, id="26deg-no-slip"),
        pytest.param(26.0, Wall.coulomb(3.3), id="26deg-slip"),
        pytest.param(28.0, Wall.coulomb(10.0), id="28deg-zeta_w-10"),
    ],
)
def test_flux_ratio_falls_as_aspect_ratio_grows(slope_deg, wall):
    """M/M₀ = û_f decreases as ε = h₀/W grows, whether h₀ grows or W shrinks."""
    by_thickness = [Channel(0.015, h0, slope_deg, wall) for h0 in (1e-3, 2e-3, 4e-3, 8e-3)]
    by_width = [Channel(w, 3e-3, slope_deg, wall) for w in (0.6, 0.1, 0.03, 0.015)]
    for channels in (by_thickness, by_width):
        eps = [c.eps for c in channels]
        ratio = [c.mass_flux_kg_s / c.inviscid_mass_flux_kg_s for c in channels]
        assert all(np.diff(eps) > 0.0)
        assert all(np.diff(ratio) < 0.0), f"M/M0 = {ratio} at eps = {eps}"
        assert all(0.0 < r < 1.0 for r in ratio)


@pytest.mark.parametrize(
    ("width_m", "h0_m", "slope_deg", "wall"),
    [
        pytest.param(0.100, 4.55e-3, 26.0, Wall.coulomb(10.0), id="figure10"),
        pytest.param(0.015, 3.01e-3, 28.0, Wall.coulomb(3.3), id="figure11-slip"),
        pytest.param(0.050, 2.0e-3, 22.0, NO_SLIP, id="no-slip"),
    ],
)
def test_surface_velocity_is_five_thirds_of_depth_average(width_m, h0_m, slope_deg, wall):
    """u_s(y) = f(1) ū(y) = (5/3) ū(y) (5.9), and û_s = u_s/ū₀ is its scaled form."""
    channel = Channel(width_m, h0_m, slope_deg, wall)
    y_m = np.linspace(0.0, width_m, 9)
    u_bar = channel.depth_averaged_velocity_m_s(y_m)
    u_s = channel.surface_velocity_m_s(y_m)
    np.testing.assert_allclose(u_s, 5.0 / 3.0 * u_bar, rtol=1e-14, atol=1e-15)
    np.testing.assert_allclose(
        channel.surface_velocity_hat(y_m / width_m),
        u_s / channel.uniform_velocity_m_s,
        rtol=1e-14,
        atol=1e-15,
    )
    np.testing.assert_allclose(
        u_s,
        channel.uniform_velocity_m_s * channel.solution.surface_velocity(y_m / width_m),
        rtol=1e-14,
        atol=1e-15,
    )
    assert channel.inviscid_surface_velocity_m_s == pytest.approx(5.0 / 3.0 * channel.uniform_velocity_m_s, rel=1e-15)


@pytest.mark.parametrize("slope_deg", [pytest.param(z, id=f"{z:g}deg") for z in (20.0, 26.0, 28.0)])
def test_inviscid_mass_flux_scales_as_five_halves_power(slope_deg):
    """M₀ ∝ h₀^{5/2} (5.8): the log–log slope over h₀ = 1–15 mm is 5/2."""
    h0 = np.geomspace(1e-3, 15e-3, 6)
    m0 = [Channel(0.1, h, slope_deg).inviscid_mass_flux_kg_s for h in h0]
    slope = np.polyfit(np.log(h0), np.log(m0), 1)[0]
    assert slope == pytest.approx(2.5, abs=1e-12), f"observed slope {slope}"


def test_narrow_channel_flux_curves_away_from_five_halves():
    """In a 15 mm channel M grows more slowly than h₀^{5/2}, as the paper notes for Figure 9(b)."""
    h0 = np.geomspace(1e-3, 8e-3, 5)
    m = [Channel(0.015, h, 26.0, Wall.coulomb(10.0)).mass_flux_kg_s for h in h0]
    local_slope = np.diff(np.log(m)) / np.diff(np.log(h0))
    assert all(local_slope < 2.5), local_slope
    assert all(np.diff(local_slope) < 0.0), local_slope


def test_fluxes_in_kg_per_second_by_hand():
    """M₀ and M of the Figure 10 channel (W = 0.1 m, h₀ = 4.55 mm, ζ = 26°), written out from Table 1."""
    beta, length_scale, g = 0.15, 1.0e-3, 9.81
    rho_star, phi = 2550.0, 0.6
    mu1, mu2 = math.tan(math.radians(18.9)), math.tan(math.radians(29.0))
    tan_zeta = math.tan(math.radians(26.0))
    width, h0 = 0.1, 4.55e-3
    gamma = (mu2 - tan_zeta) / (tan_zeta - mu1)  # (4.7)
    u0 = beta * math.sqrt(g * math.cos(math.radians(26.0))) * h0**1.5 / (length_scale * gamma)
    m0 = rho_star * phi * h0 * width * u0  # (5.8), first form
    assert gamma == pytest.approx(0.45802, rel=1e-4)
    assert u0 == pytest.approx(0.29846, rel=1e-4)  # m/s
    assert m0 == pytest.approx(0.20777, rel=1e-4)  # kg/s

    channel = Channel(width, h0, 26.0, Wall.coulomb(10.0))
    assert channel.uniform_velocity_m_s == pytest.approx(u0, rel=1e-13)
    assert channel.inviscid_mass_flux_kg_s == pytest.approx(m0, rel=1e-13)
    assert channel.volume_flux_m3_s == pytest.approx(h0 * width * u0 * channel.solution.u_f, rel=1e-13)
    assert channel.mass_flux_kg_s == pytest.approx(m0 * channel.solution.u_f, rel=1e-13)
    assert channel.mean_velocity_m_s == pytest.approx(u0 * channel.solution.u_f, rel=1e-13)
    assert 0.8 < channel.solution.u_f < 1.0


def test_from_mm_equals_metres():
    """``Channel.from_mm`` converts millimetres to metres and nothing else."""
    in_mm = Channel.from_mm(15.0, 3.01, 28.0, Wall.coulomb(10.0))
    in_m = Channel(0.015, 3.01e-3, 28.0, Wall.coulomb(10.0))
    assert in_mm.eps == pytest.approx(in_m.eps, rel=1e-15)
    assert in_mm.mass_flux_kg_s == pytest.approx(in_m.mass_flux_kg_s, rel=1e-13)


def test_solution_is_cached():
    """The depth-averaged solve runs once per channel."""
    channel = Channel(0.1, 4.55e-3, 26.0, Wall.coulomb(10.0))
    assert channel.solution is channel.solution
    assert channel.solution.eps == pytest.approx(0.0455, rel=1e-15)


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        pytest.param({"width_m": 0.0}, "width_m = 0 is outside", id="zero-width"),
        pytest.param({"width_m": -0.1}, "width_m = -0.1 is outside", id="negative-width"),
        pytest.param({"width_m": math.inf}, "width_m = inf is not finite", id="infinite-width"),
        pytest.param({"thickness_m": 0.0}, "thickness_m = 0 is outside", id="zero-thickness"),
        pytest.param({"thickness_m": math.nan}, "thickness_m = nan is not finite", id="nan-thickness"),
        pytest.param(
            {"slope_deg": 18.9}, r"slope_deg = 18.9 is outside the valid range \(18.9, 29\)", id="slope-at-zeta1"
        ),
        pytest.param({"slope_deg": 30.0}, "slope_deg = 30 is outside", id="slope-too-steep"),
        pytest.param({"wall": 10.0}, r"wall = 10.0 is not a chuteflow\.physics\.walls\.Wall", id="wall-friction-angle"),
        pytest.param({"wall": None}, r"wall = None is not a chuteflow\.physics\.walls\.Wall", id="no-wall"),
        pytest.param({"wall": "no-slip"}, r"wall = 'no-slip' is not a chuteflow\.physics\.walls\.Wall", id="wall-name"),
    ],
)
def test_channel_rejects_invalid_input(kwargs, message):
    """Each invalid field is named in the error, with its value and range."""
    arguments = {"width_m": 0.1, "thickness_m": 3e-3, "slope_deg": 26.0, "wall": Wall.coulomb(10.0)}
    arguments.update(kwargs)
    with pytest.raises(ValueError, match=message):
        Channel(**arguments)


@pytest.mark.parametrize(
    "y_m",
    [
        pytest.param(-1e-4, id="left-of-wall"),
        pytest.param(0.1001, id="right-of-wall"),
        pytest.param(math.nan, id="nan"),
    ],
)
def test_positions_outside_channel_are_rejected(y_m):
    channel = Channel(0.1, 3e-3, 26.0, Wall.coulomb(10.0))
    with pytest.raises(ValueError, match=r"y_m = .* is outside the channel \[0, W = 0.1 m\]"):
        channel.surface_velocity_m_s([0.05, y_m])


def test_mass_flux_table_columns_and_values():
    """Figure 9 table: one row per (W, ζ) and h₀; M/M₀ = û_f; ε = h₀/W."""
    table = mass_flux_table([(15.0, 26.0), (100.0, 28.0)], [2.0, 4.0, 6.0], Wall.coulomb(10.0))
    assert list(table.columns) == [
        "W_mm",
        "slope_deg",
        "zeta_w_deg",
        "h0_mm",
        "eps",
        "u_f",
        "u_f_error",
        "wall_condition",
        "M_kg_s",
        "M0_kg_s",
    ]
    assert len(table) == 6
    np.testing.assert_allclose(table["eps"], table["h0_mm"] / table["W_mm"], rtol=1e-15)
    np.testing.assert_allclose(table["M_kg_s"] / table["M0_kg_s"], table["u_f"], rtol=1e-13)
    assert (table["u_f_error"] < 1e-8).all()
    first = Channel.from_mm(100.0, 6.0, 28.0, Wall.coulomb(10.0))
    assert table["M_kg_s"].iloc[-1] == pytest.approx(first.mass_flux_kg_s, rel=1e-13)


def test_mass_flux_table_no_slip_has_nan_wall_angle():
    table = mass_flux_table([(50.0, 26.0)], [3.0], NO_SLIP)
    assert math.isnan(table["zeta_w_deg"].iloc[0])
    assert (table["wall_condition"] == "no-slip").all()


@pytest.mark.parametrize(
    ("width_mm", "h0_mm", "slope_deg"),
    [pytest.param(100.0, 4.55, 26.0, id="figure10"), pytest.param(15.0, 3.01, 28.0, id="figure11")],
)
def test_surface_velocity_table(width_mm, h0_mm, slope_deg):
    """Figures 10–11 table: û_s = u_s/ū₀, symmetric in ŷ, larger with less wall friction."""
    table = surface_velocity_table(width_mm, h0_mm, slope_deg, [Wall.coulomb(10.0), Wall.coulomb(3.3)], 21, TABLE1)
    assert list(table.columns) == [
        "W_mm",
        "h0_mm",
        "slope_deg",
        "eps",
        "model",
        "zeta_w_deg",
        "wall_condition",
        "y_hat",
        "y_mm",
        "us_hat",
        "us_m_s",
        "u_f_error",
    ]
    assert (table["model"] == "depth-averaged").all()
    assert table["eps"].iloc[0] == pytest.approx(h0_mm / width_mm, rel=1e-15)
    u0 = TABLE1.uniform_velocity_m_s(slope_deg, h0_mm * 1e-3)
    np.testing.assert_allclose(table["us_m_s"], table["us_hat"] * u0, rtol=1e-14)
    np.testing.assert_allclose(table["y_mm"], table["y_hat"] * width_mm, rtol=1e-14)
    high, low = (table[table["zeta_w_deg"] == a]["us_hat"].to_numpy() for a in (10.0, 3.3))
    np.testing.assert_allclose(high, high[::-1], atol=1e-12)
    assert np.all(low >= high - 1e-12)
    assert max(high.max(), low.max()) < 5.0 / 3.0  # below the inviscid (5/3) ū₀


def test_surface_velocity_table_needs_two_points():
    with pytest.raises(ValueError, match="points = 1 is outside"):
        surface_velocity_table(15.0, 3.01, 28.0, [Wall.coulomb(10.0)], 1)
