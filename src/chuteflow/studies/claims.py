"""The paper's claims tested with the time-dependent solver (Figures X1–X4, beyond the paper).

The scenarios of :mod:`chuteflow.unsteady` that put the claims to the test, and the analyses
of their output; the pipeline runs them (:mod:`chuteflow.pipeline.unsteady_runs`) and tabulates
(:mod:`chuteflow.pipeline.unsteady`).

* X1, relaxation (§3 ↔ §4): plug flow in a channel periodic in x relaxes towards the steady
  cross-channel profile û(ŷ) of (4.17); :func:`profile_error` and :func:`efolding_time`.
* X2, the fed chute (Figure 1's "a steady uniform thickness flow rapidly develops", Figure 9):
  inflow of mass flux M at x = 0 (:func:`fed_chute_scenario`); the far-downstream thickness
  (:func:`far_field_thickness`) against the h₀ of M(h₀) (5.6)–(5.7) (:func:`steady_thickness`),
  and the distance over which h settles (:func:`development_length`) along the
  :func:`centreline`.
* X3, roll waves (§2.2): the growth rate of a linear eigenmode (:func:`growth_rate_fit`)
  against the dispersion relation of :mod:`chuteflow.unsteady.stability`, and a nonlinear
  roll-wave train from a periodically forced inflow (:func:`roll_wave_scenario`): its wave
  heights along the chute (:func:`wave_heights`) and its speed (:func:`wave_speed`).
* X4, a released box (§8): :func:`front_positions` and the late :func:`front_speed`.
"""

from __future__ import annotations

import cmath
import math
from dataclasses import asdict
from typing import TYPE_CHECKING

import numpy as np

from chuteflow.base.roots import brentq
from chuteflow.physics.material import Material
from chuteflow.physics.walls import Wall
from chuteflow.steady.channel import Channel
from chuteflow.unsteady.output import front_position
from chuteflow.unsteady.stability import UniformFlow, eigenmode_velocity

if TYPE_CHECKING:
    import xarray as xr  # the runs' Datasets: the run jobs, which only build scenarios, need no xarray

DEVELOPMENT_TOLERANCE = 0.01
"""The development length is where h stays within this fraction of its far-downstream value."""

FAR_FIELD = (0.7, 0.9)
"""The far-downstream window of a fed chute, as fractions of its length: clear of the outflow."""


def _walls(wall: Wall):
    """The scenario's ``domain.walls`` of ``wall`` (chuteflow.unsteady.scenario)."""
    if wall.is_no_slip:
        return "no-slip"
    if wall.is_constant:
        return wall.static_deg
    return {"static_deg": wall.static_deg, "dynamic_deg": wall.dynamic_deg, "scale": wall.scale}


def _material(material: Material) -> dict:
    return asdict(material)


def relaxation_scenario(
    channel: Channel, cells_y: int, cells_x: int, length_m: float, end_time_s: float, output_interval_s: float
) -> dict:
    """X1: the steady uniform thickness h₀ at the plug velocity ū₀ (4.8), periodic in x."""
    return {
        "slope_deg": channel.slope_deg,
        "material": _material(channel.material),
        "viscous": True,
        "domain": {
            "length_m": length_m,
            "width_m": channel.width_m,
            "cells_x": cells_x,
            "cells_y": cells_y,
            "x_boundary": "periodic",
            "walls": _walls(channel.wall),
        },
        "initial": {"kind": "uniform", "thickness_m": channel.thickness_m, "velocity_m_s": "steady"},
        "end_time_s": end_time_s,
        "output_interval_s": output_interval_s,
    }


def profile_error(dataset: xr.Dataset, channel: Channel) -> np.ndarray:
    """Max over the cells of |û − û_(4.17)| at each output time, û = ū/ū₀ (4.16)."""
    u_hat = dataset["u"].values / channel.uniform_velocity_m_s
    theory = channel.solution.depth_averaged_velocity(dataset["y"].values / channel.width_m)
    return np.abs(u_hat - theory[None, :, None]).max(axis=(1, 2))


def efolding_time(time_s, error, above_final_factor: float, below_initial_fraction: float) -> dict:
    """The e-folding time τ of ``error`` from a least-squares fit of ln error = a − t/τ.

    The fit takes the exponential phase: the times after the error first falls below
    ``below_initial_fraction`` of its initial value (past the first adjustment) while it is
    still above ``above_final_factor`` times its final value (the grid error it levels off at).
    Returns τ [s], the fitted window and the rms residual of ln error (how exponential it is).
    """
    t = np.asarray(time_s, dtype=float)
    e = np.asarray(error, dtype=float)
    start = int(np.argmax(e < below_initial_fraction * e[0]))
    above = e > above_final_factor * e[-1]
    end = start + int(np.argmin(above[start:])) if not above[start:].all() else len(e)
    if end - start < 3:
        raise ValueError(
            f"error: only {end - start} output times between {below_initial_fraction:g} of the initial "
            f"error ({e[0]:.3g}) and {above_final_factor:g} times the final one ({e[-1]:.3g}); "
            "a longer run or more frequent output is needed for an e-folding fit"
        )
    slope, intercept = np.polyfit(t[start:end], np.log(e[start:end]), 1)
    if slope >= 0.0:
        raise ValueError(f"error: does not decay in the fit window (slope {slope:.3g} s⁻¹)")
    residual = np.log(e[start:end]) - (intercept + slope * t[start:end])
    return {
        "efolding_time_s": -1.0 / slope,
        "fit_start_s": float(t[start]),
        "fit_end_s": float(t[end - 1]),
        "fit_rms_log_residual": float(np.sqrt(np.mean(residual**2))),
    }


def inviscid_thickness(mass_flux_kg_s: float, width_m: float, slope_deg: float, material: Material) -> float:
    """H with M₀(h) = M: the thickness of plug flow carrying M (5.8), in closed form."""
    speed = material.uniform_velocity_m_s(slope_deg, 1.0)  # ū₀ (4.8) per h^{3/2}
    return (mass_flux_kg_s / (material.bulk_density_kg_m3 * width_m * speed)) ** 0.4


def steady_thickness(mass_flux_kg_s: float, width_m: float, slope_deg: float, wall: Wall, material: Material) -> float:
    """h₀ with M(h₀) = M of the depth-averaged theory (5.6)–(5.7), to 1e-12 m (Brent's method).

    M(h₀) ≤ M₀(h₀) and both increase with h₀, so the root lies above the plug thickness.
    """

    def excess(h):
        return Channel(width_m, h, slope_deg, wall, material).mass_flux_kg_s - mass_flux_kg_s

    low = inviscid_thickness(mass_flux_kg_s, width_m, slope_deg, material)
    high = 2.0 * low
    while excess(high) < 0.0:
        high *= 2.0
    return brentq(excess, low, high, xtol=1e-12)


def fed_chute_scenario(
    width_m: float,
    mass_flux_kg_s: float,
    slope_deg: float,
    wall: Wall,
    length_m: float,
    cells_x: int,
    cells_y: int,
    end_time_s: float,
    output_interval_s: float,
    material: Material,
) -> dict:
    """X2: inflow of M at x = 0 as plug flow at its inviscid thickness (5.8), free outflow.

    The chute starts covered with that plug flow, so the run need not wait for a front to
    cross it; the walls then slow the flow and it thickens towards the steady state, which
    does not depend on the start.
    """
    plug = inviscid_thickness(mass_flux_kg_s, width_m, slope_deg, material)
    return {
        "slope_deg": slope_deg,
        "material": _material(material),
        "viscous": True,
        "domain": {
            "length_m": length_m,
            "width_m": width_m,
            "cells_x": cells_x,
            "cells_y": cells_y,
            "x_boundary": {"inflow": {"mass_flux_kg_s": mass_flux_kg_s, "thickness_m": plug}},
            "walls": _walls(wall),
        },
        "initial": {"kind": "uniform", "thickness_m": plug, "velocity_m_s": "steady"},
        "end_time_s": end_time_s,
        "output_interval_s": output_interval_s,
    }


def far_field_thickness(dataset: xr.Dataset, frame: int = -1) -> float:
    """The width-averaged h over the far-downstream window :data:`FAR_FIELD` of a frame [m]."""
    x = dataset["x"].values
    length = x[-1] + x[0]
    window = (x >= FAR_FIELD[0] * length) & (x <= FAR_FIELD[1] * length)
    return float(dataset["h"].isel(time=frame).values[:, window].mean())


def development_length(x_m, h_m, h_inf_m: float, tolerance: float = DEVELOPMENT_TOLERANCE) -> float:
    """The smallest x beyond which |h/h∞ − 1| ≤ ``tolerance`` everywhere up to the end of ``x_m``.

    Measured on cell centres, so it is known to one cell; 0 if h is within the band everywhere.
    """
    x = np.asarray(x_m, dtype=float)
    outside = np.abs(np.asarray(h_m, dtype=float) / h_inf_m - 1.0) > tolerance
    if not outside.any():
        return 0.0
    last = int(np.nonzero(outside)[0].max())
    if last == len(x) - 1:
        raise ValueError(f"h_m: not within {tolerance:g} of h_inf_m = {h_inf_m:.6g} m at the end of the chute")
    return float(x[last + 1])


def centreline(dataset: xr.Dataset, frame: int = -1) -> np.ndarray:
    """H along the centreline y = W/2 of a frame (the mean of the two middle rows for an even count) [m]."""
    h = dataset["h"].isel(time=frame).values
    rows = h.shape[0]
    return h[(rows - 1) // 2 : rows // 2 + 1].mean(axis=0)


def mass_flux_profile(dataset: xr.Dataset, density_kg_m3: float, frame: int = -1) -> np.ndarray:
    """ρ ∫ h ū dy [kg s⁻¹] through each cross-section x of a two-dimensional frame."""
    h = dataset["h"].isel(time=frame).values
    u = dataset["u"].isel(time=frame).values
    dy = float(dataset["y"].values[1] - dataset["y"].values[0])
    return density_kg_m3 * (h * u).sum(axis=0) * dy


def growth_scenario(
    flow: UniformFlow, wavelength_m: float, cells: int, amplitude: float, end_time_s: float, output_interval_s: float
) -> dict:
    """X3(a): one wavelength of the growing linear eigenmode on steady uniform flow, periodic.

    h = h₀(1 + a sin kx) with the velocity of the eigenmode (:func:`eigenmode_velocity`),
    ū = ū₀ + a h₀ |û/ĥ| sin(kx + arg û/ĥ), so the perturbation grows as e^{Re σ t} from the start.
    """
    ratio = eigenmode_velocity(flow, 2.0 * math.pi / wavelength_m)
    return {
        "slope_deg": flow.slope_deg,
        "material": _material(flow.material),
        "viscous": flow.viscous,
        "domain": {"length_m": wavelength_m, "cells_x": cells, "x_boundary": "periodic"},
        "initial": {
            "kind": "uniform",
            "thickness_m": flow.thickness_m,
            "velocity_m_s": "steady",
            "perturbation": {
                "amplitude": amplitude,
                "wavelength_m": wavelength_m,
                "velocity_amplitude_m_s": amplitude * flow.thickness_m * abs(ratio),
                "velocity_phase_deg": math.degrees(cmath.phase(ratio)),
            },
        },
        "end_time_s": end_time_s,
        "output_interval_s": output_interval_s,
    }


def growth_rate_fit(dataset: xr.Dataset, wavelength_m: float) -> float:
    """Re σ [s⁻¹]: the least-squares slope of ln |ĥ(k, t)|, the Fourier amplitude of h at k = 2π/λ."""
    x = dataset["x"].values
    h = dataset["h"].values
    amplitude = np.abs(((h - h.mean(axis=1, keepdims=True)) * np.exp(-2j * math.pi * x / wavelength_m)).sum(axis=1))
    return float(np.polyfit(dataset["time"].values, np.log(amplitude), 1)[0])


def roll_wave_scenario(
    flow: UniformFlow,
    length_m: float,
    cells: int,
    amplitude: float,
    period_s: float,
    end_time_s: float,
    output_interval_s: float,
) -> dict:
    """X3(b): steady uniform flow fed at x = 0 with the flux M(1 + a sin 2πt/T), free outflow."""
    flux = flow.material.bulk_density_kg_m3 * flow.thickness_m * flow.velocity
    return {
        "slope_deg": flow.slope_deg,
        "material": _material(flow.material),
        "viscous": flow.viscous,
        "domain": {
            "length_m": length_m,
            "cells_x": cells,
            "x_boundary": {
                "inflow": {
                    "mass_flux_kg_s": flux,
                    "thickness_m": flow.thickness_m,
                    "perturbation": {"amplitude": amplitude, "period_s": period_s},
                }
            },
        },
        "initial": {"kind": "uniform", "thickness_m": flow.thickness_m, "velocity_m_s": "steady"},
        "end_time_s": end_time_s,
        "output_interval_s": output_interval_s,
    }


def _late(dataset: xr.Dataset, window_s: float) -> np.ndarray:
    """Which frames of a run lie in its last ``window_s``."""
    time = dataset["time"].values
    return time >= time[-1] - window_s * (1.0 + 1e-12)


def wave_heights(dataset: xr.Dataset, window_s: float, stretches: int, length_m: float) -> list[dict]:
    """The trough and crest heights h_min, h_max [m] of a one-dimensional wave train over the frames
    of its last ``window_s``, in each of ``stretches`` equal stretches (x_start_m, x_end_m) of a
    chute ``length_m`` long.
    """
    x = dataset["x"].values
    h = dataset["h"].values[_late(dataset, window_s)]
    edges = np.linspace(0.0, length_m, stretches + 1)
    rows = []
    for start, end in zip(edges[:-1], edges[1:], strict=True):
        inside = h[:, (x >= start) & (x < end)]
        rows.append({"x_start_m": start, "x_end_m": end, "h_min_m": inside.min(), "h_max_m": inside.max()})
    return rows


def wave_speed(dataset: xr.Dataset, window_s: float, g_normal: float, from_fraction: float = 0.5) -> float:
    """The speed [m s⁻¹] of a one-dimensional wave train downstream of ``from_fraction`` of the chute,
    over the frames of its last ``window_s``: for each pair of consecutive frames, the shift s that
    maximises the correlation coefficient of the deviations of h(x, t) and h(x + s, t + Δt) (a
    parabola through the best whole-cell shift and its neighbours), divided by Δt; the mean over
    the pairs.  The coefficient, not the plain product, so that waves growing downstream do not
    favour the longer shifts.

    The shifts searched are those up to max(|ū| + √(g'h)) Δt (g' = ``g_normal``): no wave outruns
    the fastest characteristic, so the motion is not mistaken for a shift by a wavelength.
    """
    x = dataset["x"].values
    dx = float(x[1] - x[0])
    late = _late(dataset, window_s)
    h, u = dataset["h"].values[late], dataset["u"].values[late]
    dt = float(np.diff(dataset["time"].values[late]).mean())
    reach = int(math.ceil(float(np.max(np.abs(u) + np.sqrt(g_normal * h))) * dt / dx)) + 1
    start = int(np.searchsorted(x, from_fraction * x[-1]))
    span = x.size - start - reach
    if span < 4:
        raise ValueError(
            f"the chute downstream of {from_fraction:g} of its length ({x.size - start} cells) is too short for "
            f"waves that may travel {reach} cells between frames"
        )
    speeds = []
    for before, after in zip(h[:-1], h[1:], strict=True):
        window = before[start : start + span] - before[start : start + span].mean()
        shifted = np.array([after[start + k : start + k + span] for k in range(reach + 1)])
        shifted -= shifted.mean(axis=1, keepdims=True)
        correlation = shifted @ window / np.linalg.norm(shifted, axis=1)
        best = int(np.clip(np.argmax(correlation), 1, reach - 1))
        left, centre, right = correlation[best - 1 : best + 2]
        curvature = left - 2.0 * centre + right
        offset = 0.5 * (left - right) / curvature if curvature < 0.0 else 0.0
        speeds.append((best + offset) * dx / dt)
    return float(np.mean(speeds))


def box_scenario(
    width_m: float,
    slope_deg: float,
    viscous: bool,
    wall: Wall,
    thickness_m: float,
    box_length_m: float,
    length_m: float,
    cells_x: int,
    cells_y: int,
    end_time_s: float,
    output_interval_s: float,
    material: Material,
) -> dict:
    """X4: a box of grains over the whole width at the top of a dry, closed chute, released at rest."""
    return {
        "slope_deg": slope_deg,
        "material": _material(material),
        "viscous": viscous,
        "domain": {
            "length_m": length_m,
            "width_m": width_m,
            "cells_x": cells_x,
            "cells_y": cells_y,
            "x_boundary": "closed",
            "walls": _walls(wall),
        },
        "initial": {"kind": "box", "thickness_m": thickness_m, "x0_m": 0.0, "x1_m": box_length_m},
        "end_time_s": end_time_s,
        "output_interval_s": output_interval_s,
    }


def front_positions(dataset: xr.Dataset, threshold_m: float) -> np.ndarray:
    """The front (largest x with h > ``threshold_m`` anywhere across) at each output time [m].

    Raises ``ValueError`` naming the first time at which there is none: no cell that thick, or
    the material at the chute's end, so that a longer chute (``length_m``) is needed.
    """
    fronts = [front_position(dataset, frame, threshold_m) for frame in range(dataset.sizes["time"])]
    if None in fronts:
        time = float(dataset["time"].values[fronts.index(None)])
        raise ValueError(
            f"no front inside the chute at t = {time:g} s: no cell has h > {threshold_m:g} m, or the material "
            f"has reached the end of the chute (x = {float(dataset['x'].values[-1]):g} m); lengthen length_m"
        )
    return np.array(fronts)


FRONT_SPEED_FROM = 0.5
"""The front speed is fitted over the frames after this fraction of the run (the initial collapse left out)."""


def front_speed(time_s: np.ndarray, front_m: np.ndarray) -> tuple[float, float]:
    """(speed [m s⁻¹], first time of the fit [s]): the least-squares slope of the front position over
    the frames after :data:`FRONT_SPEED_FROM` of the run.
    """
    late = time_s >= FRONT_SPEED_FROM * time_s[-1]
    return float(np.polyfit(time_s[late], front_m[late], 1)[0]), float(time_s[late][0])
