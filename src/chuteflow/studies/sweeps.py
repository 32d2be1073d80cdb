"""Parameter sweeps of the depth-averaged theory: the tables behind Figures 2–5 and 9–11.

Each function returns a :class:`pandas.DataFrame` in long format; the pipeline writes it
to ``results/tables/`` and the figure code only reads it.
"""

import math
from collections.abc import Sequence

import numpy as np
import pandas as pd

from chuteflow.base.checks import require_in_range
from chuteflow.physics.material import TABLE1, Material
from chuteflow.physics.walls import NO_SLIP, Wall
from chuteflow.steady.channel import Channel
from chuteflow.steady.depth_averaged import (
    DepthAveragedSolution,
    critical_wall_friction_deg,
    quadrature_refinement,
    solve_depth_averaged,
)
from chuteflow.steady.theory import DEPTH_AVERAGED


def uniform_grid(points: int) -> np.ndarray:
    """``points`` equally spaced values of ŷ or ẑ on [0, 1]."""
    return np.linspace(0.0, 1.0, points)


def _profile_table(solution: DepthAveragedSolution, y: np.ndarray) -> pd.DataFrame:
    """û(ŷ) of one solution, with its parameters, wall condition and error estimate."""
    return pd.DataFrame(
        {
            "eps": solution.eps,
            "slope_deg": solution.slope_deg,
            "zeta_w_deg": solution.wall.zeta_w_deg,
            "wall_condition": solution.wall_condition,
            "y_hat": y,
            "u_hat": solution.depth_averaged_velocity(y),
            "error_estimate": solution.error_estimate,
        }
    )


def profiles_by_aspect_ratio(
    eps: Sequence[float], slope_deg: float, points: int, material: Material = TABLE1
) -> pd.DataFrame:
    """û(ŷ) with no-slip walls for each ε (Figure 2)."""
    y = uniform_grid(points)
    return pd.concat(
        [_profile_table(solve_depth_averaged(a, slope_deg, NO_SLIP, material=material), y) for a in eps],
        ignore_index=True,
    )


def profiles_by_wall_friction(
    eps: float,
    slope_deg: float,
    zeta_w_deg: Sequence[float],
    points: int,
    material: Material = TABLE1,
) -> pd.DataFrame:
    """û(ŷ) with Coulomb walls for each ζ_w (Figure 3, main panel)."""
    y = uniform_grid(points)
    return pd.concat(
        [
            _profile_table(solve_depth_averaged(eps, slope_deg, Wall.coulomb(w), material=material), y)
            for w in zeta_w_deg
        ],
        ignore_index=True,
    )


def slip_velocity_curve(
    eps: float,
    slope_deg: float,
    zeta_w_max_deg: float,
    points: int,
    material: Material = TABLE1,
) -> pd.DataFrame:
    """û_w against ζ_w on [0, ζ_w,max], with ζ_w* of the same ε and ζ (Figure 3, inset)."""
    rows = []
    for angle in np.linspace(0.0, zeta_w_max_deg, points):
        solution = solve_depth_averaged(eps, slope_deg, Wall.coulomb(float(angle)), material=material)
        rows.append(
            {
                "eps": eps,
                "slope_deg": slope_deg,
                "zeta_w_deg": float(angle),
                "u_wall": solution.u_wall,
                "wall_condition": solution.wall_condition,
                "zeta_w_star_deg": solution.zeta_w_star_deg,
                "error_estimate": solution.error_estimate,
            }
        )
    return pd.DataFrame(rows)


def critical_wall_friction_table(
    eps: Sequence[float], slope_deg: Sequence[float], material: Material = TABLE1
) -> pd.DataFrame:
    """ζ_w*(ε, ζ) on the product of ``eps`` and ``slope_deg`` (Figure 4)."""
    rows = []
    for aspect in eps:
        for angle in slope_deg:
            value, error = critical_wall_friction_deg(aspect, angle, material=material)
            rows.append(
                {
                    "eps": aspect,
                    "slope_deg": angle,
                    "zeta_w_star_deg": value,
                    "error_estimate_deg": error,
                }
            )
    return pd.DataFrame(rows)


def log_spaced(low: float, high: float, points: int) -> list[float]:
    """``points`` values spaced evenly in log between ``low`` and ``high``."""
    return list(np.geomspace(low, high, points))


def evenly_spaced(low: float, high: float, points: int) -> list[float]:
    """``points`` values spaced evenly between ``low`` and ``high``."""
    return list(np.linspace(low, high, points))


def reconstructed_cross_sections(
    cases: Sequence[dict],
    slope_deg: float,
    y_points: int,
    z_points: int,
    profile_y_hat: Sequence[float],
    material: Material = TABLE1,
) -> dict[str, pd.DataFrame]:
    """The Bagnold reconstruction û(ŷ)f(ẑ) (5.1), (5.3) of each case (Figure 5).

    ``cases`` holds dicts with ``name``, ``eps`` and ``wall`` (as :meth:`Wall.of` reads it).
    Returns the tables ``fields`` (û on a ŷ × ẑ grid), ``profiles`` (û(ẑ) at each ŷ of
    ``profile_y_hat``) and ``cases`` (one row per case with û_f and its error estimate).
    """
    y, z = uniform_grid(y_points), uniform_grid(z_points)
    fields, profiles, summary = [], [], []
    for case in cases:
        solution = solve_depth_averaged(case["eps"], slope_deg, Wall.of(case["wall"]), material=material)
        fields.append(grid_table(case["name"], y, z, solution.velocity(y[None, :], z[:, None])))
        profile_y = np.asarray(profile_y_hat, dtype=float)
        profiles.append(grid_table(case["name"], profile_y, z, solution.velocity(profile_y[None, :], z[:, None])))
        summary.append(case_summary(case, slope_deg, solution.u_f, solution.error_estimate))
    return {
        "fields": pd.concat(fields, ignore_index=True),
        "profiles": pd.concat(profiles, ignore_index=True),
        "cases": pd.DataFrame(summary),
    }


def grid_table(name: str, y: np.ndarray, z: np.ndarray, u: np.ndarray) -> pd.DataFrame:
    """Long table of the field ``u`` (shape (len z, len y)) on the grid ŷ = ``y``, ẑ = ``z``."""
    zz, yy = np.meshgrid(z, y, indexing="ij")
    return pd.DataFrame({"case": name, "y_hat": yy.ravel(), "z_hat": zz.ravel(), "u_hat": u.ravel()})


def case_summary(case: dict, slope_deg: float, u_f: float, error_estimate: float) -> dict:
    """One row describing a named case and its mean velocity û_f."""
    return {
        "case": case["name"],
        "eps": case["eps"],
        "slope_deg": slope_deg,
        "wall": Wall.of(case["wall"]).name,
        "zeta_w_deg": Wall.of(case["wall"]).zeta_w_deg,
        "u_f": u_f,
        "error_estimate": error_estimate,
    }


def depth_averaged_convergence(
    cases: Sequence[dict], slope_deg: float, panels: Sequence[int], material: Material = TABLE1
) -> pd.DataFrame:
    """û_f of each case against the number of quadrature panels, with the observed order.

    ``error_vs_finest`` is |û_f − û_f(finest)| and ``observed_order`` is
    log₂ of the ratio of successive errors (panels double at each level).
    """
    frames = []
    for case in cases:
        rows = pd.DataFrame(
            quadrature_refinement(
                case["eps"], slope_deg, Wall.of(case["wall"]), panels=tuple(panels), material=material
            )
        )
        error = (rows["u_f"] - rows["u_f"].iloc[-1]).abs()
        with np.errstate(divide="ignore", invalid="ignore"):
            order = np.log2(error.shift(1) / error)
        rows["error_vs_finest"] = error
        rows["observed_order"] = order.where(np.isfinite(order))
        rows.insert(0, "case", case["name"])
        frames.append(rows)
    return pd.concat(frames, ignore_index=True)


def mass_flux_table(
    series: Sequence[tuple[float, float]],
    h0_mm: Sequence[float],
    wall: Wall,
    material: Material = TABLE1,
) -> pd.DataFrame:
    """M (5.6)–(5.7) and M₀ (5.8) against h₀ for each channel in ``series`` (Figure 9).

    ``series`` holds (W [mm], ζ [deg]) pairs and ``h0_mm`` the thicknesses [mm] at which
    each is evaluated; ``wall`` is the sidewall (Coulomb at 10° in Figure 9).  Columns:
    ``W_mm``, ``slope_deg``, ``zeta_w_deg`` (NaN for no slip), ``h0_mm``, ``eps``, ``u_f`` (= M/M₀),
    ``u_f_error`` (quadrature error estimate of û_f), ``wall_condition``, ``M_kg_s`` and ``M0_kg_s``.
    """
    rows = []
    for width_mm, slope_deg in series:
        for thickness_mm in h0_mm:
            channel = Channel.from_mm(width_mm, thickness_mm, slope_deg, wall, material)
            rows.append(
                {
                    "W_mm": float(width_mm),
                    "slope_deg": channel.slope_deg,
                    "zeta_w_deg": wall.zeta_w_deg,
                    "h0_mm": float(thickness_mm),
                    "eps": channel.eps,
                    "u_f": channel.solution.u_f,
                    "u_f_error": channel.solution.error_estimate,
                    "wall_condition": channel.solution.wall_condition,
                    "M_kg_s": channel.mass_flux_kg_s,
                    "M0_kg_s": channel.inviscid_mass_flux_kg_s,
                }
            )
    return pd.DataFrame(rows)


def surface_velocity_table(
    width_mm: float,
    h0_mm: float,
    slope_deg: float,
    walls: Sequence[Wall],
    points: int,
    material: Material = TABLE1,
) -> pd.DataFrame:
    """Depth-averaged surface velocity (5.9) across one channel for each ζ_w (Figures 10–11).

    Figure 10 is W = 100 mm, h₀ = 4.55 mm, ζ = 26°; Figure 11 is W = 15 mm, h₀ = 3.01 mm,
    ζ = 28°; both use ζ_w = 10° and 3.3°.  ``points`` equally spaced ŷ on [0, 1].
    Columns: ``W_mm``, ``h0_mm``, ``slope_deg``, ``eps``, ``model`` (``"depth-averaged"``),
    ``zeta_w_deg`` (NaN for no slip), ``wall_condition``, ``y_hat``, ``y_mm``, ``us_hat``
    (= u_s/ū₀), ``us_m_s`` and ``u_f_error``.
    """
    count = int(require_in_range("points", points, 2.0, math.inf, low_open=False))
    y_hat = np.linspace(0.0, 1.0, count)
    frames = []
    for wall in walls:
        channel = Channel.from_mm(width_mm, h0_mm, slope_deg, wall, material)
        us_hat = channel.surface_velocity_hat(y_hat)
        frames.append(
            pd.DataFrame(
                {
                    "W_mm": float(width_mm),
                    "h0_mm": float(h0_mm),
                    "slope_deg": channel.slope_deg,
                    "eps": channel.eps,
                    "model": DEPTH_AVERAGED,
                    "zeta_w_deg": wall.zeta_w_deg,
                    "wall_condition": channel.solution.wall_condition,
                    "y_hat": y_hat,
                    "y_mm": y_hat * float(width_mm),
                    "us_hat": us_hat,
                    "us_m_s": us_hat * channel.uniform_velocity_m_s,
                    "u_f_error": channel.solution.error_estimate,
                }
            )
        )
    return pd.concat(frames, ignore_index=True)
