"""Verification of the time-dependent solver against exact and analytic answers, tests (a)–(e) of issue 9.

Grids are small so that the file runs in a few seconds; the convergence studies on finer
grids are in benchmarks/bench_unsteady.py.
"""

import math

import numpy as np
import pytest

from chuteflow import TABLE1
from chuteflow.physics.walls import NO_SLIP, Wall
from chuteflow.steady.depth_averaged import solve_depth_averaged
from chuteflow.unsteady import kernels, simulate, summary
from chuteflow.unsteady.exact import CoulombDamBreak
from chuteflow.unsteady.output import front_position
from chuteflow.unsteady.stability import (
    UniformFlow,
    cutoff_wavenumber,
    eigenmode_velocity,
    growth_rate,
    long_wave_growth_coefficient,
)

DAM = CoulombDamBreak(thickness_m=0.01, dam_position_m=0.6, slope_deg=26.0, friction_deg=20.0)
DAM_TIME = 0.5
DAM_GRIDS = (200, 400, 800)
"""The finest grid carries the tolerances.  With sources coupled at second order (Strang) the
thin tip no longer gets the extra push of the earlier first-order coupling's O(Δt) error, so
the L1 error at 400 cells is 2.5e-3 of the mass in the window (it was 1.5e-3), 1.2e-3 at 800."""
WINDOW_START = 0.4
"""The back wall's rarefaction reaches x ≈ m t²/2 + c₀t = 0.29 m by t = 0.5 s: compare beyond."""


def dam_break(cells: int):
    return simulate(
        {
            "slope_deg": DAM.slope_deg,
            "basal_friction": {"coulomb_deg": DAM.friction_deg},
            "viscous": False,
            "domain": {"length_m": 1.2, "cells_x": cells, "x_boundary": "closed"},
            "initial": {"kind": "dam_break", "thickness_m": DAM.thickness_m, "dam_position_m": DAM.dam_position_m},
            "end_time_s": DAM_TIME,
            "output_interval_s": DAM_TIME / 5,
        }
    )


def periodic_uniform(thickness, cells, end, interval=None, viscous=True, perturbation=None, width=None, **extra):
    domain = {"length_m": extra.pop("length_m", 0.1), "cells_x": cells, "x_boundary": "periodic"}
    if width is not None:
        domain.update(width_m=width, cells_y=extra.pop("cells_y"), walls=extra.pop("walls"))
    initial = {"kind": "uniform", "thickness_m": thickness, "velocity_m_s": "steady"}
    if perturbation:
        initial["perturbation"] = perturbation
    return simulate(
        {
            "slope_deg": 26.0,
            "viscous": viscous,
            "domain": domain,
            "initial": initial,
            "end_time_s": end,
            "output_interval_s": interval or end,
            **extra,
        }
    )


# (a) dam break with Coulomb friction ------------------------------------------------------


@pytest.fixture(scope="module")
def dam_breaks():
    return {cells: dam_break(cells) for cells in DAM_GRIDS}


def test_dam_break_converges_to_the_exact_solution(dam_breaks):
    """L1 error of h beyond the back wall's reach, and the front as the h = 1 % h₀ contour.

    (The h > 1e-6 m front of the summary sits in the numerical smear of the thin tip and
    approaches the exact tip x₀ + 2c₀t + mt²/2 instead; the benchmark reports both.)
    """
    errors, front_errors = [], []
    threshold = 0.01 * DAM.thickness_m
    for cells, ds in dam_breaks.items():
        x = ds["x"].values
        h = ds["h"].isel(time=-1).values
        window = x > WINDOW_START
        errors.append(np.abs(h - DAM.thickness(x, DAM_TIME))[window].sum() * (1.2 / cells))
        front_errors.append(abs(front_position(ds, threshold_m=threshold) - DAM.front(DAM_TIME, threshold)))
    orders = np.log2(np.array(errors[:-1]) / np.array(errors[1:]))
    mass_in_window = DAM.thickness(x, DAM_TIME)[window].sum() * (1.2 / DAM_GRIDS[-1])
    assert errors[-1] / mass_in_window < 2e-3, errors
    assert np.all(orders > 0.8), f"observed L1 orders {orders}"
    # The finer grids' fronts lie within two of their cells of the exact one (0.3 and 2.6 mm with
    # 3 and 1.5 mm cells), where a front measured as the last cell centre above the threshold is
    # not resolved well enough to order them: each must beat the coarsest, the finest be within
    # two cells of the 400-cell grid.
    assert front_errors[0] > max(front_errors[1:]), front_errors
    assert front_errors[-1] < 2 * 1.2 / 400, front_errors


def test_dam_break_keeps_h_non_negative_and_conserves_mass(dam_breaks):
    for ds in dam_breaks.values():
        result = summary(ds)
        assert result["min_h_m"] >= 0.0
        assert abs(result["mass_relative_change"]) < 1e-12
        assert np.all(np.isfinite(ds["u"].values))


# (b) steady uniform flow stays steady -----------------------------------------------------


@pytest.mark.parametrize("phase_deg", [-90.0, 90.0])
def test_a_film_almost_dry_in_its_troughs_keeps_h_non_negative_at_cfl_one_half(phase_deg):
    """A wet layer whose troughs are 1e-9 m thin, its flow converging on them or leaving them: MP5
    alone gave faces 10⁴ times thicker than such a cell, and the 90° run failed after ten halvings
    of its step; with the positivity budget of the reconstruction (:mod:`.flux`) both run through.
    """
    film = simulate(
        {
            "slope_deg": 26.0,
            "viscous": False,
            "basal_friction": {"coulomb_deg": 20.0},
            "cfl": 0.5,
            "domain": {"length_m": 0.1, "cells_x": 200, "x_boundary": "periodic"},
            "initial": {
                "kind": "uniform",
                "thickness_m": 1e-3,
                "velocity_m_s": 0.0,
                "perturbation": {
                    "amplitude": 0.999999,
                    "wavelength_m": 0.05,
                    "velocity_amplitude_m_s": 1.0,
                    "velocity_phase_deg": phase_deg,
                },
            },
            "end_time_s": 0.2,
            "output_interval_s": 0.1,
        }
    )
    h = film["h"].values
    assert np.isfinite(h).all() and h.min() >= 0.0
    assert abs(film["mass"].values[-1] / film["mass"].values[0] - 1.0) < 1e-13


def test_steady_uniform_flow_stays_uniform_in_one_dimension():
    ds = periodic_uniform(0.005, 32, 0.5)
    u0 = TABLE1.uniform_velocity_m_s(26.0, 0.005)
    assert np.abs(ds["u"].values - u0).max() <= 1e-14 * u0
    assert np.all(ds["h"].values == 0.005)


@pytest.mark.parametrize("viscous_stepping", ["explicit", "implicit"])
def test_steady_uniform_flow_stays_uniform_between_frictionless_walls(viscous_stepping):
    ds = periodic_uniform(0.005, 8, 0.5, width=0.05, cells_y=8, walls="frictionless", viscous_stepping=viscous_stepping)
    u0 = TABLE1.uniform_velocity_m_s(26.0, 0.005)
    assert np.abs(ds["u"].values - u0).max() <= 1e-14 * u0
    assert np.abs(ds["v"].values).max() == 0.0 and np.all(ds["h"].values == 0.005)


# (c) linear stability ---------------------------------------------------------------------


def measured_growth_rate(thickness, wavelength, cells, end, viscous=True):
    """Slope of ln |ĥ_k(t)| for a run started from the growing eigenmode of the dispersion relation."""
    flow = UniformFlow(thickness, 26.0, viscous)
    amplitude = 1e-4
    ratio = eigenmode_velocity(flow, 2 * math.pi / wavelength)  # û/ĥ
    ds = periodic_uniform(
        thickness,
        cells,
        end,
        interval=end / 5,
        viscous=viscous,
        length_m=wavelength,
        perturbation={
            "amplitude": amplitude,
            "wavelength_m": wavelength,
            "velocity_amplitude_m_s": abs(ratio) * amplitude * thickness,
            "velocity_phase_deg": math.degrees(np.angle(ratio)),
        },
    )
    mode = np.abs(np.fft.rfft(ds["h"].values, axis=1)[:, 1])
    return np.polyfit(ds["time"].values, np.log(mode), 1)[0]


@pytest.mark.parametrize(
    ("thickness", "end"),
    [pytest.param(0.005, 1.0, id="unstable-Fr1.64"), pytest.param(0.0015, 1.0, id="stable-Fr0.49")],
)
def test_small_perturbations_grow_at_the_rate_of_the_dispersion_relation(thickness, end):
    wavelength = 0.1
    theory = float(growth_rate(UniformFlow(thickness, 26.0), 2 * math.pi / wavelength).real)
    measured = measured_growth_rate(thickness, wavelength, 64, end)
    assert np.sign(measured) == np.sign(theory)
    assert measured == pytest.approx(theory, rel=0.05)


def test_the_long_wave_threshold_is_froude_two_thirds():
    critical = 2 * TABLE1.length_scale_m * TABLE1.gamma(26.0) / (3 * TABLE1.beta)  # Fr = βh/(𝓛γ) = 2/3
    assert UniformFlow(critical, 26.0).froude == pytest.approx(2 / 3, rel=1e-12)
    for thickness, sign in ((0.98 * critical, -1), (1.02 * critical, 1)):
        flow = UniformFlow(thickness, 26.0, viscous=False)
        assert np.sign(growth_rate(flow, 1e-2).real) == sign
        assert growth_rate(flow, 1e-2).real / 1e-4 == pytest.approx(long_wave_growth_coefficient(flow), rel=1e-3)
    assert abs(long_wave_growth_coefficient(UniformFlow(critical, 26.0))) < 1e-12


def test_viscous_term_damps_short_waves_that_grow_without_it():
    flow, inviscid = UniformFlow(0.005, 26.0), UniformFlow(0.005, 26.0, viscous=False)
    cutoff = cutoff_wavenumber(flow)
    short = np.array([1.2, 2.0, 10.0]) * cutoff
    assert np.all(growth_rate(flow, short).real < 0.0) and np.all(growth_rate(inviscid, short).real > 0.0)
    assert growth_rate(flow, 0.8 * cutoff).real > 0.0
    wavelength = 0.025  # k = 251 m⁻¹, above the viscous cut-off k_c ≈ 157 m⁻¹ at h = 5 mm
    assert measured_growth_rate(0.005, wavelength, 48, 0.3) < 0.0
    assert measured_growth_rate(0.005, wavelength, 48, 0.3, viscous=False) > 0.0


# (d) relaxation to the steady theory (4.17) -----------------------------------------------

EPS, H0 = 0.1, 0.001
"""ε of the paper's no-slip case; h₀ = 1 mm relaxes in 0.6 s (the friction relaxation time is ∝ h₀^{3/2})."""
STAR = solve_depth_averaged(EPS, 26.0, Wall.frictionless()).zeta_w_star_deg


@pytest.mark.parametrize("viscous_stepping", ["explicit", "implicit"])
@pytest.mark.parametrize(
    ("wall", "end"),
    [
        pytest.param(NO_SLIP, 0.6, id="no-slip"),
        pytest.param(Wall.coulomb(STAR - 3.0), 0.7, id="coulomb-slip"),
        pytest.param(Wall.coulomb(STAR + 3.0), 0.6, id="coulomb-sticks"),
    ],
)
def test_channel_flow_relaxes_to_the_solution_of_4_17(wall, end, viscous_stepping):
    """On 0.16 mm cells across, where the explicit viscous limit binds: the implicit column
    operator takes the Courant step (at most a quarter of the explicit run's steps; 420 against
    1890 with no-slip walls) and meets the same tolerance, as the steady state is its fixed point.
    """
    walls = "no-slip" if wall.is_no_slip else wall.zeta_w_deg
    ds = periodic_uniform(
        H0,
        4,
        end,
        interval=0.1,
        width=H0 / EPS,
        cells_y=64,
        walls=walls,
        cfl=0.45,
        length_m=20 * H0,
        viscous_stepping=viscous_stepping,
    )
    wave_speed = math.sqrt(TABLE1.g_normal(26.0) * H0)  # the cross-channel Courant speed (v̄ = 0)
    courant_steps = end / (kernels.ssp_coefficient(kernels.SSP_RK43) * 0.45 * (H0 / EPS / 64) / wave_speed)
    assert (ds.attrs["steps"] <= 1.2 * courant_steps) == (viscous_stepping == "implicit"), ds.attrs["steps"]
    steady = solve_depth_averaged(EPS, 26.0, wall)
    u_hat = ds["u"].isel(time=-1).values[:, 0] / TABLE1.uniform_velocity_m_s(26.0, H0)
    error = np.abs(u_hat - steady.depth_averaged_velocity(ds["y"].values * EPS / H0)).max()
    assert error <= 1e-3
    change = np.abs(ds["u"].values[-1] - ds["u"].values[-2]).max() / TABLE1.uniform_velocity_m_s(26.0, H0)
    assert change < 1e-4, "not yet steady"
    assert (steady.wall_condition == "no-slip") == (wall.is_no_slip or wall.zeta_w_deg > STAR)


# (e) conservation and symmetry ------------------------------------------------------------


def test_mass_is_conserved_in_periodic_runs():
    ds = periodic_uniform(0.005, 32, 0.3, perturbation={"amplitude": 0.2, "wavelength_m": 0.05})
    mass = ds["mass"].values
    assert np.abs(mass / mass[0] - 1.0).max() < 1e-12


@pytest.mark.parametrize("viscous_stepping", ["explicit", "implicit"])
def test_a_problem_symmetric_in_y_stays_symmetric(viscous_stepping):
    ds = simulate(
        {
            "slope_deg": 26.0,
            "viscous": True,
            "domain": {
                "length_m": 0.2,
                "width_m": 0.1,
                "cells_x": 20,
                "cells_y": 10,
                "x_boundary": "closed",
                "walls": "no-slip",
            },
            "initial": {"kind": "box", "thickness_m": 0.01, "x0_m": 0.02, "x1_m": 0.08, "y0_m": 0.03, "y1_m": 0.07},
            "end_time_s": 0.2,
            "output_interval_s": 0.1,
            "viscous_stepping": viscous_stepping,
        }
    )
    h, u, v = (ds[name].values for name in ("h", "u", "v"))
    assert np.abs(h - h[:, ::-1]).max() <= 1e-12 * h.max()
    assert np.abs(u - u[:, ::-1]).max() <= 1e-12 * np.abs(u).max()
    assert np.abs(v + v[:, ::-1]).max() <= 1e-12 * np.abs(u).max()
    assert np.abs(v).max() > 1e-3 * np.abs(u).max(), "the test needs cross-slope motion"
    assert summary(ds)["min_h_m"] >= 0.0 and abs(summary(ds)["mass_relative_change"]) < 1e-12


# friction stops the flow and never reverses it ---------------------------------------------


def test_coulomb_friction_stops_the_flow_and_keeps_it_stopped():
    delta, zeta, u_start = 30.0, 26.0, 0.5
    ds = simulate(
        {
            "slope_deg": zeta,
            "basal_friction": {"coulomb_deg": delta},
            "viscous": False,
            "domain": {"length_m": 0.1, "cells_x": 8, "x_boundary": "periodic"},
            "initial": {"kind": "uniform", "thickness_m": 0.005, "velocity_m_s": u_start},
            "end_time_s": 1.0,
            "output_interval_s": 0.1,
        }
    )
    g = TABLE1.gravity_m_s2
    deceleration = g * math.cos(math.radians(zeta)) * (math.tan(math.radians(delta)) - math.tan(math.radians(zeta)))
    expected = np.maximum(u_start - deceleration * ds["time"].values, 0.0)
    assert np.abs(ds["u"].values - expected[:, None]).max() < 1e-12
    assert np.all(ds["u"].values[-3:] == 0.0)


def test_inviscid_coulomb_walls_slow_the_wall_cells_until_they_stick():
    """Basal friction tan δ = tan ζ balances gravity; only the wall traction (4.11) acts, on the wall rows."""
    zeta_w, width, cells_y, u_start, h = 10.0, 0.05, 5, 0.1, 0.005
    ds = simulate(
        {
            "slope_deg": 26.0,
            "basal_friction": {"coulomb_deg": 26.0},
            "viscous": False,
            "domain": {
                "length_m": 0.05,
                "width_m": width,
                "cells_x": 4,
                "cells_y": cells_y,
                "x_boundary": "periodic",
                "walls": zeta_w,
            },
            "initial": {"kind": "uniform", "thickness_m": h, "velocity_m_s": u_start},
            "end_time_s": 0.5,
            "output_interval_s": 0.05,
        }
    )
    g_normal = TABLE1.gravity_m_s2 * math.cos(math.radians(26.0))
    deceleration = 0.5 * math.tan(math.radians(zeta_w)) * g_normal * h / (width / cells_y)
    expected = np.maximum(u_start - deceleration * ds["time"].values, 0.0)
    u = ds["u"].values
    for row in (0, -1):
        assert np.abs(u[:, row, :] - expected[:, None]).max() < 1e-12
    assert np.all(u[:, 1:-1, :] == u_start) and np.all(u[-2:, 0, :] == 0.0)


def test_pouliquen_friction_holds_a_layer_at_rest_below_zeta1():
    ds = simulate(
        {
            "slope_deg": 15.0,
            "viscous": False,
            "domain": {"length_m": 0.1, "cells_x": 8, "x_boundary": "periodic"},
            "initial": {"kind": "uniform", "thickness_m": 0.005},
            "end_time_s": 0.2,
            "output_interval_s": 0.1,
        }
    )
    assert np.all(ds["u"].values == 0.0)


# inflow and outflow ------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("thickness", "inflow_thickness"),
    [
        pytest.param(0.005, 0.005, id="supercritical-imposes-h"),
        pytest.param(0.0015, 0.0012, id="subcritical-h-from-the-flow"),
    ],
)
def test_inflow_of_the_uniform_flux_keeps_the_uniform_flow(thickness, inflow_thickness):
    u0 = TABLE1.uniform_velocity_m_s(26.0, thickness)
    flux = TABLE1.bulk_density_kg_m3 * thickness * u0
    ds = simulate(
        {
            "slope_deg": 26.0,
            "viscous": True,
            "domain": {
                "length_m": 0.1,
                "cells_x": 16,
                "x_boundary": {"inflow": {"mass_flux_kg_s": flux, "thickness_m": inflow_thickness}},
            },
            "initial": {"kind": "uniform", "thickness_m": thickness, "velocity_m_s": "steady"},
            "end_time_s": 0.5,
            "output_interval_s": 0.5,
        }
    )
    assert np.abs(ds["h"].values / thickness - 1.0).max() < 1e-10
    assert np.abs(ds["u"].values / u0 - 1.0).max() < 1e-10
    assert abs(summary(ds)["mass_balance_relative_error"]) < 1e-12


def test_inflow_fills_a_dry_chute_with_a_closed_mass_balance():
    ds = simulate(
        {
            "slope_deg": 26.0,
            "viscous": True,
            "domain": {
                "length_m": 0.2,
                "width_m": 0.05,
                "cells_x": 20,
                "cells_y": 5,
                "walls": "no-slip",
                "x_boundary": {"inflow": {"mass_flux_kg_s": 0.05, "thickness_m": 0.004}},
            },
            "initial": {"kind": "uniform", "thickness_m": 0.0},
            "end_time_s": 0.5,
            "output_interval_s": 0.25,
        }
    )
    result = summary(ds)
    assert result["mass_kg_final"] > 0.5 * 0.05 * 0.5 and result["min_h_m"] >= 0.0
    assert abs(result["mass_balance_relative_error"]) < 1e-12


def test_a_rate_dependent_wall_law_slows_the_wall_between_its_static_and_dynamic_coulomb_walls():
    """μ_w(û) lies between tan ζ_w1 and tan ζ_w2, so the wall cells' speed lies between the two Coulomb runs'."""

    def wall_speed(walls):
        ds = periodic_uniform(0.005, 4, 0.3, width=0.05, cells_y=10, walls=walls)
        return float(ds["u"].isel(time=-1).values[0].mean())

    slip, law, grip = (
        wall_speed(1.0),
        wall_speed({"static_deg": 1.0, "dynamic_deg": 8.0, "scale": 1.0}),
        wall_speed(8.0),
    )
    assert slip > law > grip, (slip, law, grip)


# (f) order in time ------------------------------------------------------------------------


@pytest.mark.parametrize(("time_stepping", "order"), [("ssp_rk43", 3.0), ("ssp_rk3", 3.0), ("ssp_rk2", 2.0)])
def test_each_time_stepping_has_its_order_in_time(time_stepping, order):
    """Solver module docstring: on a fixed grid, a smooth wave with no net source (Coulomb friction
    at the slope's angle cancels gravity while ū > 0) converges as cfl is halved at the order of
    its Runge–Kutta step: third for SSP-RK(4,3) and SSP-RK3, second for SSP-RK2 (the splitting
    adds nothing here).
    """

    def final_thickness(cfl):
        ds = simulate(
            {
                "slope_deg": 26.0,
                "basal_friction": {"coulomb_deg": 26.0},
                "viscous": False,
                "domain": {"length_m": 0.1, "cells_x": 64, "x_boundary": "periodic"},
                "initial": {
                    "kind": "uniform",
                    "thickness_m": 0.005,
                    "velocity_m_s": 0.5,
                    "perturbation": {"amplitude": 0.01, "wavelength_m": 0.1},
                },
                "end_time_s": 0.05,
                "output_interval_s": 0.05,
                "cfl": cfl,
                "time_stepping": time_stepping,
            }
        )
        return ds["h"].values[-1]

    reference = final_thickness(0.0125)
    errors = [np.abs(final_thickness(cfl) - reference).max() for cfl in (0.4, 0.2, 0.1)]
    orders = np.log2(np.array(errors[:-1]) / np.array(errors[1:]))
    assert np.all(np.abs(orders - order) < 0.1), (errors, orders)


# (g) the implicit column operator (viscous_stepping: implicit) ------------------------------


@pytest.mark.parametrize("walls", ["no-slip", 3.0])
def test_the_implicit_column_operator_is_second_order_in_time(walls):
    """The viscous module docstring: W (SDIRK2) in the Strang splitting W H W is second order. The
    relaxation of a plug flow between walls on 0.16 mm cells, where the step is the Courant step
    (the explicit viscous limit would be 4.5 times shorter): errors against cfl 0.0125 fall as cfl²
    (measured orders 2.00 and 2.02 for both walls).
    """

    def final_velocity(cfl):
        ds = periodic_uniform(
            H0, 4, 0.05, width=H0 / EPS, cells_y=64, walls=walls, cfl=cfl, length_m=20 * H0,
            viscous_stepping="implicit",
        )  # fmt: skip
        return ds["u"].values[-1]

    reference = final_velocity(0.0125)
    errors = [np.abs(final_velocity(cfl) - reference).max() for cfl in (0.4, 0.2, 0.1)]
    orders = np.log2(np.array(errors[:-1]) / np.array(errors[1:]))
    assert np.all(np.abs(orders - 2.0) < 0.1), (errors, orders)


def test_the_implicit_column_operator_stops_the_flow_exactly():
    """Coulomb friction above the slope decelerates a uniform layer at the analytic rate, through
    the Newton solve of every column, and stops it exactly (as test (friction) in one dimension).
    """
    delta, zeta, u_start = 30.0, 26.0, 0.5
    ds = simulate(
        {
            "slope_deg": zeta,
            "basal_friction": {"coulomb_deg": delta},
            "domain": {
                "length_m": 0.1, "cells_x": 4, "x_boundary": "periodic", "width_m": 0.02, "cells_y": 8,
                "walls": "frictionless",
            },
            "initial": {"kind": "uniform", "thickness_m": 0.005, "velocity_m_s": u_start},
            "end_time_s": 1.0,
            "output_interval_s": 0.1,
            "viscous_stepping": "implicit",
        }
    )  # fmt: skip
    g = TABLE1.gravity_m_s2
    deceleration = g * math.cos(math.radians(zeta)) * (math.tan(math.radians(delta)) - math.tan(math.radians(zeta)))
    expected = np.maximum(u_start - deceleration * ds["time"].values, 0.0)
    assert np.abs(ds["u"].values - expected[:, None, None]).max() < 1e-12
    assert np.all(ds["u"].values[-3:] == 0.0) and np.all(ds["v"].values == 0.0)


def test_the_column_operator_is_stable_where_the_explicit_mixed_terms_alone_amplify():
    """The viscous module docstring: on cells 8 times longer than wide (Δx = 5 mm, Δy = 0.16 mm)
    the explicit remainder of the stress amplifies modes with B > 2A; W H W damps them.  A
    perturbed channel flow between no-slip walls (v̄ ≠ 0, so the 2 × 2 blocks and the mixed terms
    act) under ``auto``: W from the first step (a quarter of the explicit run's steps), the
    cross-channel motion decays, and the two runs differ by their time-stepping errors (measured
    8.3e-5 of the largest ū and 8.6e-3 of the largest |v̄|; allowed 2.5 times that).
    """
    runs = {
        stepping: simulate(
            {
                "slope_deg": 26.0,
                "domain": {
                    "length_m": 0.1,
                    "width_m": 0.01,
                    "cells_x": 20,
                    "cells_y": 64,
                    "x_boundary": "periodic",
                    "walls": "no-slip",
                },
                "initial": {
                    "kind": "uniform",
                    "thickness_m": 0.003,
                    "velocity_m_s": "steady",
                    "perturbation": {"amplitude": 0.3, "wavelength_m": 0.05},
                },
                "end_time_s": 0.5,
                "output_interval_s": 0.25,
                "viscous_stepping": stepping,
            }
        )  # fmt: skip
        for stepping in ("explicit", "auto")
    }
    explicit, auto = runs["explicit"], runs["auto"]
    assert auto.attrs["steps"] <= explicit.attrs["steps"] / 3
    u, v = explicit["u"].values, explicit["v"].values
    assert np.abs(auto["u"].values - u).max() <= 2.1e-4 * np.abs(u).max()
    assert np.abs(auto["v"].values - v).max() <= 2.2e-2 * np.abs(v).max()
    largest_v = np.abs(auto["v"].values).max(axis=(1, 2))
    assert largest_v[1] > 1e-3 * np.abs(u).max() and largest_v[2] < largest_v[1] / 2
