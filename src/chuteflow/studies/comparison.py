"""The full μ(I)-rheology against the depth-averaged theory: the tables behind Figures 6–8, 10–11.

:func:`full_rheology_case` solves one channel with the full rheology (6.24)–(6.30) at several
mesh levels and regularisations and returns its tables; the other functions put the cases
side by side with the depth-averaged theory (§4, §5).
"""

import dataclasses
from collections.abc import Mapping, Sequence
from decimal import ROUND_HALF_EVEN, Decimal

import numpy as np
import pandas as pd

from chuteflow.physics.material import TABLE1, Material
from chuteflow.physics.walls import Wall
from chuteflow.steady.depth_averaged import solve_depth_averaged
from chuteflow.steady.theory import DEPTH_AVERAGED, FULL, check_theory
from chuteflow.studies.sweeps import case_summary, grid_table, uniform_grid


def full_rheology_case(
    case: Mapping,
    *,
    levels: Sequence[int],
    regularisation: float,
    regularisation_study: Sequence[float],
    regularisation_study_level: int,
    y_points: int,
    z_points: int,
    profile_y_hat: Sequence[float],
    material: Material = TABLE1,
) -> dict[str, pd.DataFrame]:
    """Tables of one channel ``case`` (``name``, ``eps``, ``slope_deg``, ``wall``).

    The solution on the finest of ``levels`` is tabulated. ``convergence`` holds û_f at each
    mesh level and, at the level ``regularisation_study_level``, for each regularisation r of
    ``regularisation_study``, with the Newton iterations and seconds of that solve alone (each
    (level, r) is solved once, starting from the nearest one solved before). The error estimate
    of û_f is the Richardson estimate of the mesh study plus the change of û_f from
    r = ``regularisation`` to the next smaller r studied.
    """
    # The finite-element solver (scikit-fem, scipy.sparse): imported by the solving jobs only, not
    # by the jobs that compare tables with this module's other functions.
    from chuteflow.steady.full_rheology import CaseSolver, ConvergenceLevel, convergence_study, regularisation_error

    name, eps, slope, wall = case["name"], case["eps"], case["slope_deg"], Wall.of(case["wall"])
    solver = CaseSolver(eps, slope, wall, material=material)
    study = convergence_study(eps, slope, wall, levels=tuple(levels), regularisation=regularisation, solver=solver)
    mesh_rows = pd.DataFrame([dataclasses.asdict(row) for row in study.rows]).rename(columns={"resolution": "level"})
    mesh_rows.insert(0, "study", "mesh")
    mesh_rows["observed_order"] = study.observed_order
    mesh_rows["u_f_extrapolated"] = study.u_f_extrapolated
    mesh_rows["error_estimate"] = np.nan
    mesh_rows.loc[mesh_rows.index[-1], "error_estimate"] = study.error_estimate
    # The solver keeps every (level, r) it has solved, so a pair of both studies is solved once.
    regularisation_rows = pd.DataFrame(
        [
            dataclasses.asdict(ConvergenceLevel.of(solver.solve(regularisation_study_level, r)))
            for r in regularisation_study
        ]
    ).rename(columns={"resolution": "level"})
    regularisation_rows.insert(0, "study", "regularisation")
    convergence = pd.concat([mesh_rows, regularisation_rows], ignore_index=True)
    convergence.insert(0, "case", name)
    error = study.error_estimate + regularisation_error(
        dict(zip(regularisation_rows["regularisation"], regularisation_rows["u_f"])), regularisation
    )

    solution = study.finest
    y, z = uniform_grid(y_points), uniform_grid(z_points)
    profile_y = np.asarray(profile_y_hat, dtype=float)
    summary = case_summary(case, slope, solution.u_f, error)
    summary.update(
        mesh_error_estimate=study.error_estimate,
        observed_order=study.observed_order,
        u_surface_centre=solution.u_surface_centre,
        u_wall_surface=solution.u_wall_surface,
        dofs=solution.dofs,
    )
    return {
        "convergence": convergence,
        "summary": pd.DataFrame([summary]),
        "fields": grid_table(name, y, z, solution.velocity(y[None, :], z[:, None])),
        "profiles": grid_table(name, profile_y, z, solution.velocity(profile_y[None, :], z[:, None])),
        "depth_averaged": pd.DataFrame(
            {"case": name, "theory": FULL, "y_hat": y, "u_hat": solution.depth_averaged_velocity(y)}
        ),
        "width_averaged": pd.DataFrame(
            {"case": name, "theory": FULL, "z_hat": z, "u_hat": solution.width_averaged_velocity(z)}
        ),
        "surface": pd.DataFrame({"case": name, "y_hat": y, "us_hat": solution.surface_velocity(y)}),
    }


def depth_averaged_comparison(
    cases: Sequence[Mapping],
    full: Sequence[pd.DataFrame],
    column: str,
    points: int,
    material: Material = TABLE1,
) -> pd.DataFrame:
    """Depth-averaged û(ŷ) (``column="y_hat"``, Figure 7) or width-averaged û_w(ẑ) (5.4)
    (``column="z_hat"``, Figure 8) of both theories, one block per case and theory.
    """
    x = uniform_grid(points)
    frames = []
    for case in cases:
        solution = solve_depth_averaged(case["eps"], case["slope_deg"], Wall.of(case["wall"]), material=material)
        u = solution.depth_averaged_velocity(x) if column == "y_hat" else solution.width_averaged_velocity(x)
        frames.append(pd.DataFrame({"case": case["name"], "theory": DEPTH_AVERAGED, column: x, "u_hat": u}))
    return pd.concat([*frames, *full], ignore_index=True)


MEASURED = "measured"


def surface_velocity_comparison(
    depth_averaged: pd.DataFrame,
    full: pd.DataFrame,
    full_wall: Wall,
    measured: pd.DataFrame,
    material: Material = TABLE1,
) -> pd.DataFrame:
    """Surface velocity û_s(ŷ) of the depth-averaged theory (5.9), the full rheology û(ŷ, 1)
    and any measured points of the same channel, scaled with ū₀ (4.8) (Figures 10–11).

    Columns ``y_hat``, ``model`` (``depth-averaged``, ``full`` or ``measured``),
    ``zeta_w_deg`` (of the theory's Coulomb wall; ``full_wall`` is the full rheology's),
    ``us_hat`` and ``us_err_hat`` (measured uncertainty, else NaN).
    ``measured`` is a validated surface-velocity table; rows of other channels are ignored.
    """
    channel = depth_averaged.iloc[0]
    width, thickness, zeta = channel["W_mm"], channel["h0_mm"], channel["slope_deg"]
    same = (
        np.isclose(measured["W_mm"], width)
        & np.isclose(measured["h0_mm"], thickness)
        & np.isclose(measured["slope_deg"], zeta)
    )
    points = measured[same]
    scale = material.uniform_velocity_m_s(zeta, thickness * 1e-3) if len(points) else np.nan
    measured_rows = pd.DataFrame(
        {
            "y_hat": points["y_mm"] / width,
            "model": MEASURED,
            "zeta_w_deg": np.nan,
            "us_hat": points["us_m_s"] / scale,
            "us_err_hat": points.get("us_err_m_s", np.nan) / scale,
        }
    )
    columns = ["y_hat", "model", "zeta_w_deg", "us_hat"]
    table = pd.concat(
        [depth_averaged[columns], full.assign(model=FULL, zeta_w_deg=full_wall.zeta_w_deg)[columns], measured_rows],
        ignore_index=True,
    )
    return table.assign(W_mm=width, h0_mm=thickness, slope_deg=zeta, eps=thickness / width)


UF_STATUS = ("agree", "last digit", "differs")
"""The values of the ``status`` column of :func:`uf_checks`, closest first."""


def quoted_agreement(value: float, quoted: str) -> tuple[bool, str]:
    """(``rounds_to_paper``, ``status``) of a reproduced ``value`` against the paper's ``quoted`` text.

    ``quoted`` is the number as printed (e.g. ``"0.983"``), so its digits say how it was
    rounded.  ``rounds_to_paper`` is true when ``value`` rounded to those digits is the quoted
    number; ``status`` is ``"agree"`` then, ``"last digit"`` when ``value`` is within one unit of
    the last quoted digit, and ``"differs"`` otherwise.
    """
    paper = Decimal(quoted.strip())
    unit = Decimal(1).scaleb(paper.as_tuple().exponent)
    reproduced = Decimal(repr(float(value)))
    rounds = reproduced.quantize(unit, rounding=ROUND_HALF_EVEN) == paper
    if rounds:
        return True, "agree"
    return False, "last digit" if abs(reproduced - paper) <= unit else "differs"


def uf_checks(quoted: pd.DataFrame, full_summary: pd.DataFrame, material: Material = TABLE1) -> pd.DataFrame:
    """Reproduce each quoted û_f, with ``rounds_to_paper`` and ``status`` from :func:`quoted_agreement`.

    ``quoted`` has the columns ``case``, ``theory`` (``depth-averaged`` or ``full``), ``eps``,
    ``slope_deg``, ``wall`` (as :meth:`Wall.of <chuteflow.physics.walls.Wall.of>` reads it) and
    ``paper`` (``data/paper/quoted_uf.csv``, with
    ``paper`` read as text so that its printed digits are kept).  Depth-averaged values are
    solved here; full-rheology values are looked up by case in ``full_summary`` (the pipeline's
    per-case solves), whose parameters must match.
    """
    rows = []
    for row in quoted.itertuples(index=False):
        wall = Wall.of(row.wall, f"quoted case {row.case!r}: wall")
        if check_theory(row.theory) == DEPTH_AVERAGED:
            solution = solve_depth_averaged(row.eps, row.slope_deg, wall, material=material)
            value, error = solution.u_f, solution.error_estimate
        else:
            value, error = _full_value(full_summary, row, wall)
        rounds, status = quoted_agreement(value, str(row.paper))
        rows.append(
            {
                **row._asdict(),
                "reproduced": value,
                "error_estimate": error,
                "abs_diff": abs(value - float(row.paper)),
                "rounds_to_paper": rounds,
                "status": status,
            }
        )
    return pd.DataFrame(rows)


def _full_value(summary: pd.DataFrame, row, wall: Wall) -> tuple[float, float]:
    match = summary[summary["case"] == row.case]
    if len(match) != 1:
        raise ValueError(f"case = {row.case!r} has no full-rheology solve (cases: {list(summary['case'])})")
    solved = match.iloc[0]
    same = (
        np.isclose(solved["eps"], row.eps)
        and np.isclose(solved["slope_deg"], row.slope_deg)
        and Wall.of(solved["wall"]) == wall
    )
    if not same:
        raise ValueError(f"case = {row.case!r}: the quoted parameters differ from the solved ones")
    return float(solved["u_f"]), float(solved["error_estimate"])
