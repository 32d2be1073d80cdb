"""Builders of the time-dependent tables of Figures X1–X4 (beyond the paper).

They read the runs of :mod:`.unsteady_runs` (every case of a figure, at two resolutions, as netCDF) and
tabulate; X3's builder runs its own cases.  The analyses are in :mod:`chuteflow.studies.claims`.
Each run is made at two resolutions, the coarse one with half the cells in each direction, and every
measured number is given with the fine value, the coarse one and their difference as its
grid error estimate (which bounds the fine grid's error for any order ≥ 1 in the asymptotic
range).
"""

import math
from collections.abc import Mapping

import numpy as np
import pandas as pd

from chuteflow.physics.material import Material
from chuteflow.physics.walls import Wall
from chuteflow.pipeline import RESOLUTION_NAMES, RESOLUTIONS
from chuteflow.pipeline.unsteady_runs import _relaxation_channel, _runs_at_both_resolutions
from chuteflow.reproducibility.artefacts import read_dataset
from chuteflow.steady.channel import MM, Channel
from chuteflow.studies import claims
from chuteflow.unsteady.stability import UniformFlow, cutoff_wavenumber, growth_rate, long_wave_growth_coefficient


def _runs(inputs: Mapping, cases: Mapping):
    """(case name, settings, {resolution name: Dataset}) for the inputs of an aggregate rule."""
    paths = zip(*(inputs[level] for level in RESOLUTION_NAMES), strict=True)
    for (name, settings), files in zip(cases.items(), paths, strict=True):
        yield name, settings, {level: read_dataset(path) for level, path in zip(RESOLUTION_NAMES, files)}


def _grid_error(fine: float, coarse: float) -> float:
    return abs(fine - coarse)


def _walls(case: Mapping) -> dict:
    """The wall columns of a case: its name, and ζ_w of a Coulomb wall (NaN otherwise)."""
    wall = Wall.of(case["wall"])
    return {"wall": wall.name, "zeta_w_deg": wall.zeta_w_deg}


def x1_relaxation(settings: Mapping, material: Material, inputs: Mapping) -> dict:
    """X1 tables: e-folding time and final error per case, error history, profiles at chosen times."""
    rows, history, profiles = [], [], []
    for name, case, runs in _runs(inputs, settings["cases"]):
        fine = runs["fine"]
        channel = _relaxation_channel(case, material)
        time = fine["time"].values
        errors = {level: claims.profile_error(ds, channel) for level, ds in runs.items()}
        fits = {
            level: claims.efolding_time(
                time, error, settings["fit_above_final_factor"], settings["fit_below_initial_fraction"]
            )
            for level, error in errors.items()
        }
        final, final_coarse = errors["fine"][-1], errors["coarse"][-1]
        u_hat = fine["u"].isel(time=-1).values / channel.uniform_velocity_m_s
        rows.append(
            {
                "case": name,
                "W_mm": case["W_mm"],
                "h0_mm": case["h0_mm"],
                "slope_deg": case["slope_deg"],
                **_walls(case),
                "wall_condition": channel.solution.wall_condition,
                "cells_y": case["cells_y"],
                "end_time_s": float(time[-1]),
                "efolding_time_s": fits["fine"]["efolding_time_s"],
                "efolding_time_coarse_s": fits["coarse"]["efolding_time_s"],
                "efolding_time_error_s": _grid_error(
                    fits["fine"]["efolding_time_s"], fits["coarse"]["efolding_time_s"]
                ),
                "fit_start_s": fits["fine"]["fit_start_s"],
                "fit_end_s": fits["fine"]["fit_end_s"],
                "fit_rms_log_residual": fits["fine"]["fit_rms_log_residual"],
                "initial_error": errors["fine"][0],
                "final_error": final,
                "final_error_coarse": final_coarse,
                "observed_order": math.log2(final_coarse / final),
                "u_f_simulated": float(u_hat.mean()),
                "u_f_theory": channel.solution.u_f,
                "mass_relative_change": float(fine["mass"].values[-1] / fine["mass"].values[0] - 1.0),
            }
        )
        history.append(
            pd.DataFrame({"case": name, "time_s": time, "error": errors["fine"], "error_coarse": errors["coarse"]})
        )
        y_hat = fine["y"].values / channel.width_m
        theory = channel.solution.depth_averaged_velocity(y_hat)
        for t in [*settings["profile_times_s"], float(time[-1])]:
            frame = int(np.argmin(np.abs(time - t)))
            profiles.append(
                pd.DataFrame(
                    {
                        "case": name,
                        "time_s": float(time[frame]),
                        "y_hat": y_hat,
                        "u_hat": fine["u"].isel(time=frame).values[:, 0] / channel.uniform_velocity_m_s,
                        "u_hat_theory": theory,
                    }
                )
            )
    return {
        "relaxation": pd.DataFrame(rows),
        "history": pd.concat(history, ignore_index=True),
        "profiles": pd.concat(profiles, ignore_index=True),
    }


def x2_fed_chute(settings: Mapping, material: Material, inputs: Mapping) -> dict:
    """X2 tables: h∞ against the steady theory's h₀ of (5.6), development length; h(x); û(y) at stations."""
    rows, centrelines, stations = [], [], []
    density = material.bulk_density_kg_m3
    for name, case, runs in _runs(inputs, settings["cases"]):
        fine = runs["fine"]
        width = case["W_mm"] * MM
        h_inf = {level: claims.far_field_thickness(ds) for level, ds in runs.items()}
        centreline = {level: claims.centreline(ds) for level, ds in runs.items()}
        development = {
            level: claims.development_length(ds["x"].values, centreline[level], h_inf[level])
            for level, ds in runs.items()
        }
        wall = Wall.of(case["wall"])
        theory = claims.steady_thickness(case["M_kg_s"], width, case["slope_deg"], wall, material)
        error = _grid_error(h_inf["fine"], h_inf["coarse"])
        flux = claims.mass_flux_profile(fine, density)
        far = fine["x"].values >= claims.FAR_FIELD[0] * case["length_m"]
        channel = Channel(width, theory, case["slope_deg"], wall, material)
        rows.append(
            {
                "case": name,
                "W_mm": case["W_mm"],
                "slope_deg": case["slope_deg"],
                "zeta_w_deg": wall.zeta_w_deg,
                "M_kg_s": case["M_kg_s"],
                "length_m": case["length_m"],
                "cells_x": case["cells_x"],
                "cells_y": case["cells_y"],
                "h_inf_mm": h_inf["fine"] / MM,
                "h_inf_coarse_mm": h_inf["coarse"] / MM,
                "h_inf_error_mm": error / MM,
                "h0_theory_mm": theory / MM,
                "difference_mm": (h_inf["fine"] - theory) / MM,
                "agrees_within_error": bool(abs(h_inf["fine"] - theory) <= error),
                "development_length_m": development["fine"],
                "development_length_coarse_m": development["coarse"],
                "development_length_error_m": _grid_error(development["fine"], development["coarse"]),
                "inflow_thickness_mm": claims.inviscid_thickness(case["M_kg_s"], width, case["slope_deg"], material)
                / MM,
                "froude": channel.uniform_velocity_m_s / math.sqrt(material.g_normal(case["slope_deg"]) * theory),
                "far_flux_relative_error": float(np.abs(flux[far] / case["M_kg_s"] - 1.0).max()),
                "h_inf_last_interval_change_mm": (h_inf["fine"] - claims.far_field_thickness(fine, -2)) / MM,
                "wall_condition": channel.solution.wall_condition,
            }
        )
        x = fine["x"].values
        centrelines.append(
            pd.DataFrame(
                {
                    "case": name,
                    "W_mm": case["W_mm"],
                    "M_kg_s": case["M_kg_s"],
                    "x_m": x,
                    "h_mm": centreline["fine"] / MM,
                }
            )
        )
        y_hat = fine["y"].values / width
        for station in settings["stations_m"]:
            column = int(np.argmin(np.abs(x - station)))
            stations.append(
                pd.DataFrame(
                    {
                        "case": name,
                        "W_mm": case["W_mm"],
                        "M_kg_s": case["M_kg_s"],
                        "x_m": float(x[column]),
                        "y_hat": y_hat,
                        "u_m_s": fine["u"].isel(time=-1).values[:, column],
                        "u_theory_m_s": channel.depth_averaged_velocity_m_s(y_hat * width),
                    }
                )
            )
    return {
        "fed_chute": pd.DataFrame(rows),
        "centreline": pd.concat(centrelines, ignore_index=True),
        "stations": pd.concat(stations, ignore_index=True),
    }


def _uniform_flow(settings: Mapping, viscous: bool, material: Material) -> UniformFlow:
    return UniformFlow(settings["h0_mm"] * MM, settings["slope_deg"], viscous, material)


def _growth_rates(settings: Mapping, material: Material) -> dict:
    """X3(a): measured growth rates of linear eigenmodes against the dispersion relation; its curve; k_c."""
    from chuteflow.unsteady import simulate  # the compiled solver, as in _runs_at_both_resolutions

    rows = []
    for viscous in (True, False):
        flow = _uniform_flow(settings, viscous, material)
        for wavelength in settings["wavelengths_m"]:
            measured = {
                level: claims.growth_rate_fit(
                    simulate(
                        claims.growth_scenario(
                            flow,
                            wavelength,
                            settings["cells_per_wavelength"] // divisor,
                            settings["amplitude"],
                            settings["end_time_s"],
                            settings["output_interval_s"],
                        )
                    ),
                    wavelength,
                )
                for level, divisor in RESOLUTIONS
            }
            theory = float(growth_rate(flow, 2.0 * math.pi / wavelength).real)
            rows.append(
                {
                    "slope_deg": flow.slope_deg,
                    "h0_mm": settings["h0_mm"],
                    "froude": flow.froude,
                    "wavelength_m": wavelength,
                    "wavenumber_per_m": 2.0 * math.pi / wavelength,
                    "viscous": viscous,
                    "cells_per_wavelength": settings["cells_per_wavelength"],
                    "sigma_measured_s": measured["fine"],
                    "sigma_coarse_s": measured["coarse"],
                    "sigma_error_s": _grid_error(measured["fine"], measured["coarse"]),
                    "sigma_theory_s": theory,
                    "relative_difference": measured["fine"] / theory - 1.0,
                }
            )
    growth = pd.DataFrame(rows)
    growth["difference_s"] = growth["sigma_measured_s"] - growth["sigma_theory_s"]
    peaks = growth.groupby("viscous")["sigma_theory_s"].transform("max")
    growth["difference_relative_to_peak"] = growth["difference_s"] / peaks
    wavenumbers = np.geomspace(
        2.0 * math.pi / (4.0 * max(settings["wavelengths_m"])),
        2.0 * math.pi / (0.5 * min(settings["wavelengths_m"])),
        settings["dispersion_points"],
    )
    viscous_flow, inviscid_flow = (_uniform_flow(settings, viscous, material) for viscous in (True, False))
    dispersion = pd.DataFrame(
        {
            "wavenumber_per_m": wavenumbers,
            "sigma_viscous_s": growth_rate(viscous_flow, wavenumbers).real,
            "sigma_inviscid_s": growth_rate(inviscid_flow, wavenumbers).real,
        }
    )
    cutoff = cutoff_wavenumber(viscous_flow)
    measured_viscous = growth[growth["viscous"]]
    cut = pd.DataFrame(
        [
            {
                "slope_deg": viscous_flow.slope_deg,
                "h0_mm": settings["h0_mm"],
                "froude": viscous_flow.froude,
                "long_wave_coefficient_m2_s": long_wave_growth_coefficient(viscous_flow),
                "cutoff_wavenumber_per_m": cutoff,
                "cutoff_wavelength_m": 2.0 * math.pi / cutoff,
                "inviscid_sigma_at_cutoff_s": float(growth_rate(inviscid_flow, cutoff).real),
                "inviscid_sigma_large_k_s": float(growth_rate(inviscid_flow, 1e3 * cutoff).real),
                "measured_viscous_decay_beyond_cutoff": bool(
                    (measured_viscous[measured_viscous["wavenumber_per_m"] > cutoff]["sigma_measured_s"] < 0).all()
                ),
                "measured_inviscid_growth_all": bool((growth[~growth["viscous"]]["sigma_measured_s"] > 0).all()),
                "max_relative_difference": float(growth["relative_difference"].abs().max()),
                "max_difference_relative_to_peak": float(growth["difference_relative_to_peak"].abs().max()),
            }
        ]
    )
    return {"growth": growth, "dispersion": dispersion, "cutoff": cut}


def x3_roll_waves(settings: Mapping, material: Material, inputs: Mapping) -> dict:
    """X3: (a) the growth rates of linear eigenmodes against the dispersion relation
    (:func:`_growth_rates`); (b) the roll-wave train from a periodically forced inflow (viscous),
    at two resolutions, its wave heights along the chute and its speed over the last two forcing
    periods, with grid errors.  One job runs all of X3's cases, as one runs each of X1's, X2's and
    X4's (:mod:`.unsteady_runs`): a case costs less than a job's start-up.
    """
    waves = settings["roll_waves"]
    flow = _uniform_flow(settings, True, material)
    runs = _runs_at_both_resolutions(
        lambda divisor: claims.roll_wave_scenario(
            flow,
            waves["length_m"],
            waves["cells_x"] // divisor,
            waves["amplitude"],
            waves["period_s"],
            waves["end_time_s"],
            waves["output_interval_s"],
        )
    )
    trains = {level: frames.dataset() for level, frames in runs.items()}
    window = 2.0 * waves["period_s"]
    heights = {
        level: claims.wave_heights(train, window, waves["stretches"], waves["length_m"])
        for level, train in trains.items()
    }
    rows = []
    for fine, coarse in zip(heights["fine"], heights["coarse"], strict=True):
        row = {"x_start_m": fine["x_start_m"], "x_end_m": fine["x_end_m"]}
        for key in ("h_min", "h_max"):
            row |= {
                f"{key}_mm": fine[f"{key}_m"] / MM,
                f"{key}_coarse_mm": coarse[f"{key}_m"] / MM,
                f"{key}_error_mm": _grid_error(fine[f"{key}_m"], coarse[f"{key}_m"]) / MM,
            }
        rows.append(row)
    speed = {level: claims.wave_speed(train, window, flow.g_normal) for level, train in trains.items()}
    train = pd.DataFrame(
        [
            {
                "period_s": waves["period_s"],
                "speed_m_s": speed["fine"],
                "speed_coarse_m_s": speed["coarse"],
                "speed_error_m_s": _grid_error(speed["fine"], speed["coarse"]),
                "wavelength_m": speed["fine"] * waves["period_s"],
                "uniform_velocity_m_s": flow.velocity,
                "characteristic_speed_m_s": flow.velocity + math.sqrt(flow.g_normal * flow.thickness_m),
            }
        ]
    )
    return {**_growth_rates(settings, material), "train": runs["fine"], "heights": pd.DataFrame(rows), "speed": train}


def x4_fronts(settings: Mapping, material: Material, inputs: Mapping) -> dict:
    """X4 tables: front position against time per case, and front speed and reach with their grid errors."""
    fronts, speeds = [], []
    threshold = settings["front_threshold_mm"] * MM
    for name, case, runs in _runs(inputs, settings["cases"]):
        fine = runs["fine"]
        time = fine["time"].values
        front = {level: claims.front_positions(ds, threshold) for level, ds in runs.items()}
        fronts.append(
            pd.DataFrame({"case": name, "time_s": time, "front_m": front["fine"], "front_coarse_m": front["coarse"]})
        )
        fits = {level: claims.front_speed(time, values) for level, values in front.items()}
        speed = {level: fit[0] for level, fit in fits.items()}
        mass = fine["mass"].values
        speeds.append(
            {
                "case": name,
                "viscous": case["viscous"],
                **_walls(case),
                "front_final_m": front["fine"][-1],
                "front_final_coarse_m": front["coarse"][-1],
                "front_final_error_m": _grid_error(front["fine"][-1], front["coarse"][-1]),
                "front_speed_m_s": speed["fine"],
                "front_speed_coarse_m_s": speed["coarse"],
                "front_speed_error_m_s": _grid_error(speed["fine"], speed["coarse"]),
                "speed_fit_start_s": fits["fine"][1],
                "mass_relative_change": float(mass[-1] / mass[0] - 1.0),
            }
        )
    return {"fronts": pd.concat(fronts, ignore_index=True), "speeds": pd.DataFrame(speeds)}
