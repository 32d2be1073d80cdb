r"""Where the depth-averaged theory agrees with the full μ(I)-rheology: the map of Figure X6.

The paper compares the two theories at two channels only (§6, Figures 5–8); its abstract and
§8 claim agreement "for sufficiently shallow channels". This module measures the agreement at
any point (ε, ζ, wall) with three numbers:

* the relative difference of the mean velocity (5.5), (û_f,DA − û_f,full)/û_f,full;
* the largest difference of the depth-averaged profile, max over ŷ of |û_DA(ŷ) − ∫₀¹ û dẑ|,
  with û_DA solving (4.17)–(4.21) and û solving (6.24)–(6.30);
* the largest difference of the surface velocity, max over ŷ of |(5/3) û_DA(ŷ) − û(ŷ, 1)|:
  the Bagnold reconstruction (5.9) against the full solution.

Each difference comes with an error estimate, and a difference is *resolved* only where it
exceeds its estimate. The full solution is the finest level of a mesh study
(:func:`chuteflow.steady.full_rheology.convergence_study`), and one more solve on the middle level
with r multiplied by :data:`REGULARISATION_STEP` gives the regularisation error. For û_f
the estimate is the Richardson estimate of the study plus the change of û_f with r on the
middle level. For the two profiles it is the largest change over ŷ from (finest level, r) to
(middle level, r·REGULARISATION_STEP): mesh and regularisation error together, an upper bound
of the finest level's mesh error when the observed order exceeds 1. The depth-averaged
quadrature error estimate is added to every estimate.
"""

import math
import time
from collections.abc import Sequence

import numpy as np
import pandas as pd

from chuteflow.base.checks import require_in_range
from chuteflow.physics.material import TABLE1, Material
from chuteflow.physics.walls import NO_SLIP, Wall
from chuteflow.steady.depth_averaged import solve_depth_averaged
from chuteflow.steady.full_rheology import convergence_study, regularisation_error, solve_full_rheology
from chuteflow.studies.sweeps import uniform_grid

REGULARISATION_STEP = 0.1
"""The factor on r of the extra solve that estimates the regularisation error."""


def _max_abs(a: np.ndarray, b: np.ndarray) -> float:
    return float(np.max(np.abs(a - b)))


def compare_point(
    eps: float,
    slope_deg: float,
    wall: Wall = NO_SLIP,
    *,
    levels: Sequence[int],
    regularisation: float,
    y_points: int,
    material: Material = TABLE1,
) -> dict:
    """The three differences between the theories at one point, with their error estimates.

    The full rheology is solved on the mesh ``levels`` (:func:`convergence_study`; its finest
    level is used) at regularisation ``regularisation``; the profiles are compared at
    ``y_points`` equally spaced ŷ in [0, 1]. Returns one row of the map table (see
    :func:`column_table`).
    """
    start = time.perf_counter()
    levels = tuple(int(level) for level in levels)
    y = uniform_grid(int(require_in_range("y_points", y_points, 2, math.inf, low_open=False)))
    depth_averaged = solve_depth_averaged(eps, slope_deg, wall, material=material)
    study = convergence_study(eps, slope_deg, wall, levels=levels, material=material, regularisation=regularisation)
    smoothed = solve_full_rheology(
        eps,
        slope_deg,
        wall,
        material=material,
        resolution=levels[-2],
        regularisation=regularisation * REGULARISATION_STEP,
    )
    full = study.finest
    depth_averaged_error = depth_averaged.error_estimate

    u_f_error = study.error_estimate + regularisation_error(
        {regularisation: study.rows[-2].u_f, smoothed.regularisation: smoothed.u_f}, regularisation
    )
    u_f_difference = depth_averaged.u_f - full.u_f

    profile = full.depth_averaged_velocity(y)
    profile_difference = _max_abs(depth_averaged.depth_averaged_velocity(y), profile)
    profile_error = _max_abs(profile, smoothed.depth_averaged_velocity(y)) + depth_averaged_error

    surface = full.surface_velocity(y)
    surface_difference = _max_abs(depth_averaged.surface_velocity(y), surface)  # (5.9)
    surface_error = _max_abs(surface, smoothed.surface_velocity(y)) + depth_averaged_error

    resolved = {
        "resolved_u_f": abs(u_f_difference) > u_f_error + depth_averaged_error,
        "resolved_profile": profile_difference > profile_error,
        "resolved_surface": surface_difference > surface_error,
    }
    return {
        "wall": wall.name,
        "zeta_w_deg": wall.zeta_w_deg,
        "eps": float(eps),
        "slope_deg": float(slope_deg),
        "level": levels[-1],
        "u_f_depth_averaged": depth_averaged.u_f,
        "u_f_depth_averaged_error": depth_averaged_error,
        "depth_averaged_wall_condition": depth_averaged.wall_condition,
        "u_f_full": full.u_f,
        "u_f_full_error": u_f_error,
        "observed_order": study.observed_order,
        "rel_diff_u_f": u_f_difference / full.u_f,
        "rel_diff_u_f_error": (u_f_error + depth_averaged_error) / full.u_f,
        "max_diff_profile": profile_difference,
        "max_diff_profile_error": profile_error,
        "max_diff_surface": surface_difference,
        "max_diff_surface_error": surface_error,
        **resolved,
        "resolved": all(resolved.values()),
        "seconds": time.perf_counter() - start,
    }


def column_table(
    wall: str,
    slope_deg: float,
    points: Sequence[dict],
    *,
    regularisation: float,
    y_points: int,
    material: Material = TABLE1,
) -> pd.DataFrame:
    """One (wall, ζ) column of the map: :func:`compare_point` at each of ``points``.

    ``wall`` is the wall's name (:attr:`Wall.name <chuteflow.physics.walls.Wall.name>`); each point is a dict
    with ``eps``, the mesh ``levels`` of its full solve and ``case`` (the name of a channel
    the paper quotes, or ``""``). The columns are those of :func:`compare_point` after
    ``case``: ``wall``, ``zeta_w_deg``, ``eps``, ``slope_deg``, ``level`` (finest mesh level),
    ``u_f_depth_averaged`` and ``u_f_depth_averaged_error``, ``depth_averaged_wall_condition``, ``u_f_full`` and
    ``u_f_full_error``, ``observed_order``, the measures ``rel_diff_u_f``,
    ``max_diff_profile`` and ``max_diff_surface`` each with its ``_error``, the flags
    ``resolved_u_f``, ``resolved_profile``, ``resolved_surface`` and ``resolved`` (all
    three), and ``seconds``.
    """
    wall = Wall.of(wall)
    rows = [
        {
            "case": point["case"],
            **compare_point(
                point["eps"],
                slope_deg,
                wall,
                levels=point["levels"],
                regularisation=regularisation,
                y_points=y_points,
                material=material,
            ),
        }
        for point in sorted(points, key=lambda point: point["eps"])
    ]
    return pd.DataFrame(rows)


def map_table(columns: Sequence[pd.DataFrame]) -> pd.DataFrame:
    """The whole map: the column tables stacked, sorted by wall type, ζ and ε."""
    table = pd.concat(columns, ignore_index=True)
    order = table["wall"].map(lambda name: -1.0 if Wall.of(name).is_no_slip else Wall.of(name).mu_static)
    return (
        table.assign(_order=order)
        .sort_values(["_order", "slope_deg", "eps"])
        .drop(columns="_order")
        .reset_index(drop=True)
    )


QUOTED_AGREEMENT = 1e-11
"""Relative agreement required between the map and ``uf_checks.csv``: both tables are
written with 12 significant digits (:data:`chuteflow.reproducibility.artefacts.FLOAT_FORMAT`)."""


def check_quoted_cases(validity_map: pd.DataFrame, checks: pd.DataFrame) -> None:
    """Raise ``ValueError`` unless every quoted channel of the map has the û_f of ``uf_checks``.

    ``checks`` is the table of :func:`chuteflow.studies.comparison.uf_checks`. Both theories' û_f
    must agree, so the map's differences at those points are the ones ``uf_checks`` gives.
    """
    quoted = validity_map[validity_map["case"].fillna("") != ""]
    for row in quoted.itertuples(index=False):
        for column, theory in (("u_f_depth_averaged", "depth-averaged"), ("u_f_full", "full")):
            match = checks[(checks["case"] == row.case) & (checks["theory"] == theory)]
            if len(match) != 1:
                raise ValueError(f"case = {row.case!r} has no {theory} row in the u_f checks")
            reproduced = float(match["reproduced"].iloc[0])
            if not math.isclose(getattr(row, column), reproduced, rel_tol=QUOTED_AGREEMENT):
                raise ValueError(
                    f"case = {row.case!r}: {column} = {getattr(row, column)!r} on the map but "
                    f"{reproduced!r} in the u_f checks; solve both with the same numerics"
                )
