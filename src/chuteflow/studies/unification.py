"""The paper's open question (end of §7): one wall law for both theories?  Figure X5.

Figures 10–11 fit the measured surface velocities with ζ_w = 3.3° in the depth-averaged theory
but 10° in the full rheology, and the paper suggests that "including a velocity dependent
wall-friction coefficient may be necessary to unify the theories".  This module asks whether
one rate-strengthening wall law μ_w(|û|) (:mod:`chuteflow.physics.walls`) makes the two
theories predict the same surface velocity in the channels of Figures 10 and 11: the
depth-averaged theory (4.17)–(4.21) with the Bagnold reconstruction, û_s = (5/3) û(ŷ) (5.9),
against the full rheology (6.24)–(6.30), û_s = û(ŷ, 1).

Discrepancy
-----------
The discrepancy of a pair of walls (one for each theory) is the RMS of û_s,DA − û_s,full over
the channels and the half channel (both solutions are symmetric about ŷ = 1/2),

    D² = (1/N) Σ_channels 2 ∫₀^{1/2} (û_s,DA − û_s,full)² dŷ,

by the trapezoidal rule on the grid ŷ = s²/2 of an even s grid on [0, 1] (clustered at the wall,
where the no-slip wall layers are); D_c is the same for one channel.
The full rheology is solved on two mesh levels; D is reported on the finer one, and its error
estimate is the change from the coarser level plus the change when every other grid point is
left out (D converges at about third order in the level, so this bounds the error generously).

Fits
----
``scipy.optimize.least_squares`` minimises the discrepancy over

* a **common** wall, used by both theories: the law's static angle ζ_w1 ≥ a lower bound,
  strengthening ζ_w2 − ζ_w1 ≥ 0 and log-scale ln û_r (:meth:`Wall.from_fit_parameters`),
  searched as in :mod:`chuteflow.measured.fitting`;
* the **depth-averaged** wall alone (a constant angle, or the law), the full rheology keeping a
  given wall (the question behind the paper's two constant angles).

Both theories give the inviscid û_s = 5/3 for frictionless walls, so the unconstrained common
fit can end at ζ_w1 = ζ_w2 = 0.  Walls that fit the measurements have friction, so the common
law is also fitted with ζ_w1 bounded below (in the shipped config ``x5.fits`` by the smaller of
the paper's two angles, 3.3°).  The law's scale is searched in
:data:`SCALE_BOUNDS` and ζ_w2 − ζ_w1 in [0, :data:`chuteflow.measured.fitting.MAX_STRENGTHENING_DEG`]; a parameter that
ends on one of its bounds is listed in the table (``at_bounds``).  Each law fit starts from
every wall in :data:`LAW_STARTS` and keeps the best.  Every fit is made on the coarse level and
again on the fine level from the coarse optimum: the fine fit is reported and the change of
each parameter is its error estimate (none when the fine fit does not move from its start).
"""

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from functools import cached_property, lru_cache

import numpy as np
import pandas as pd

from chuteflow.measured.fitting import MAX_STRENGTHENING_DEG, MODELS, FitNotConverged
from chuteflow.physics.material import TABLE1, Material
from chuteflow.physics.walls import Wall
from chuteflow.steady.channel import Channel
from chuteflow.steady.depth_averaged import solve_depth_averaged
from chuteflow.steady.full_rheology import solve_full_rheology

SCALE_BOUNDS = (1e-2, 1e2)
"""Search range of the law's velocity scale û_r (units of ū₀).  Below 10⁻² the law is sticking
walls in effect (the discrepancy of the sticking-limit laws changes by < 10⁻⁴ from 10⁻² to
10⁻³), and the full rheology's Newton solves become slow."""

LAW_STARTS = ((5.0, 0.3), (30.0, 0.05))
"""(ζ_w2 − ζ_w1 [deg], û_r) of the starts of each law fit: a mild law, and one close to sticking."""

DIFF_STEP = 1e-4
"""Relative finite-difference step of the fits' Jacobians."""


_LAST_FULL: dict[tuple, object] = {}
"""The last full-rheology solution of each (ε, ζ, level, material): the next solve of that
channel starts from it (a warm start; fits solve many nearby walls)."""


@lru_cache(maxsize=4096)
def _surface_velocity(
    eps: float, slope_deg: float, wall: Wall, full: bool, resolution: int, material: Material, y_hat: tuple[float, ...]
) -> np.ndarray:
    if full:
        channel = (eps, slope_deg, resolution, material)
        solution = solve_full_rheology(
            eps, slope_deg, wall, material=material, resolution=resolution, start=_LAST_FULL.get(channel)
        )
        _LAST_FULL[channel] = solution
    else:
        solution = solve_depth_averaged(eps, slope_deg, wall, material=material)
    return solution.surface_velocity(np.array(y_hat))


@dataclass(frozen=True)
class Comparison:
    """û_s of the two theories in ``channels`` on the grid ``y_hat``, full rheology on ``resolution``."""

    channels: tuple[Channel, ...]
    y_hat: tuple[float, ...]
    resolution: int
    material: Material = TABLE1

    def surface_velocity(self, wall: Wall, channel: Channel, *, full: bool) -> np.ndarray:
        """û_s on ``y_hat``: (5/3) û (5.9), or with ``full`` û(ŷ, 1) of (6.24); solves are kept."""
        return _surface_velocity(channel.eps, channel.slope_deg, wall, full, self.resolution, self.material, self.y_hat)

    def differences(self, depth_averaged: Wall, full: Wall) -> np.ndarray:
        """û_s,DA − û_s,full of each channel (rows) on ``y_hat`` (columns)."""
        return np.array(
            [
                self.surface_velocity(depth_averaged, channel, full=False)
                - self.surface_velocity(full, channel, full=True)
                for channel in self.channels
            ]
        )

    @cached_property
    def _residual_scale(self) -> np.ndarray:
        return np.sqrt(trapezoid_weights(self.y_hat) / len(self.channels))

    def weighted_differences(self, depth_averaged: Wall, full: Wall) -> np.ndarray:
        """:meth:`differences` times √(weight/N): their sum of squares is D² (module docstring)."""
        return self.differences(depth_averaged, full) * self._residual_scale

    def discrepancy(self, depth_averaged: Wall, full: Wall) -> float:
        """The discrepancy D of two walls over all channels (module docstring)."""
        return discrepancy_of(self.differences(depth_averaged, full), self.y_hat)

    def fit(
        self, model: str, *, full: Wall | str = "common", min_static_deg: float = 0.0, start: Wall | None = None
    ) -> "WallFit":
        """The wall of ``model`` (``"constant"`` or ``"law"``) that minimises the discrepancy.

        ``full="common"`` fits one wall used by both theories; a :class:`Wall` keeps that wall in
        the full rheology and fits the depth-averaged one.  ζ_w (ζ_w1) ≥ ``min_static_deg``.
        ``start`` replaces the starts: by default the static angle starts 3° above its bound,
        and a law from each of :data:`LAW_STARTS` (module docstring).
        """
        if model not in MODELS:
            raise ValueError(f"model = {model!r} is not one of {list(MODELS)}")
        law_of, starts, bounds, names = _parametrisation(model, min_static_deg, start)
        common = isinstance(full, str)
        history: list[float] = []

        def residuals(x):
            law = law_of(x)
            weighted = self.weighted_differences(law, law if common else full).ravel()
            history.append(float(np.sqrt(np.sum(weighted**2))))
            return weighted

        from scipy.optimize import least_squares

        results = [least_squares(residuals, x0, bounds=bounds, diff_step=DIFF_STEP) for x0 in starts]
        failed = [result for result in results if result.status <= 0]
        if failed:
            raise FitNotConverged(
                f"least_squares did not converge ({failed[0].message}) after {len(history)} evaluations; "
                f"last discrepancies: {', '.join(f'{value:.6g}' for value in history[-10:])}"
            )
        best = min(results, key=lambda result: result.cost)
        at_bounds = tuple(
            name
            for name, value, low, high in zip(names, best.x, *bounds)
            if np.isclose(value, low, rtol=0.0, atol=1e-6) or np.isclose(value, high, rtol=0.0, atol=1e-6)
        )
        return WallFit(law_of(best.x), float(np.sqrt(2.0 * best.cost)), sum(int(r.nfev) for r in results), at_bounds)


@dataclass(frozen=True)
class WallFit:
    """The result of :meth:`Comparison.fit`."""

    law: Wall
    discrepancy: float
    evaluations: int
    """Discrepancy evaluations of all starts (the Jacobians' are not counted)."""
    at_bounds: tuple[str, ...]
    """The fitted parameters that end on a bound of their search range."""


def _parametrisation(model: str, min_static_deg: float, start: Wall | None):
    """The wall of a parameter vector, the initial vectors, the bounds and the parameters' names."""
    first = min_static_deg + 3.0 if start is None else start.static_deg
    if model == "constant":
        return ((lambda x: Wall.coulomb(float(x[0]))), [[first]], ([min_static_deg], [60.0]), ("zeta_w",))
    laws = LAW_STARTS if start is None else ((start.dynamic_deg - start.static_deg, start.scale),)
    log_bounds = [math.log(value) for value in SCALE_BOUNDS]
    return (
        (lambda x: Wall.from_fit_parameters(*x)),
        [[first, strengthening, float(np.clip(math.log(scale), *log_bounds))] for strengthening, scale in laws],
        ([min_static_deg, 0.0, log_bounds[0]], [60.0, MAX_STRENGTHENING_DEG, log_bounds[1]]),
        ("zeta_w1", "zeta_w2 - zeta_w1", "scale"),
    )


def wall_grid(points: int) -> tuple[float, ...]:
    """ŷ = s²/2 at ``points`` even s in [0, 1] (module docstring); odd ``points`` nest with half."""
    return tuple((0.5 * np.linspace(0.0, 1.0, points) ** 2).tolist())


def trapezoid_weights(y_hat) -> np.ndarray:
    """Trapezoidal weights of the grid ``y_hat`` on [0, 1/2] for 2∫₀^{1/2} dŷ (they sum to 1)."""
    spacing = np.diff(y_hat)
    weights = np.zeros(len(y_hat))
    weights[:-1] += spacing
    weights[1:] += spacing
    return weights / weights.sum()


def channel_discrepancies(differences: np.ndarray, y_hat) -> np.ndarray:
    """D_c of each row of ``differences`` on ``y_hat`` (module docstring)."""
    return np.sqrt(differences**2 @ trapezoid_weights(y_hat))


def discrepancy_of(differences: np.ndarray, y_hat) -> float:
    """D of ``differences`` (one row per channel) on ``y_hat``: the RMS of the channels' D_c."""
    return float(np.sqrt(np.mean(channel_discrepancies(differences, y_hat) ** 2)))


def wall_columns(prefix: str, wall: Wall) -> dict[str, float]:
    """``{prefix}_static_deg``, ``_dynamic_deg``, ``_scale`` of a wall: NaN for no-slip, and
    a NaN scale for a constant wall (where it plays no part).
    """
    if wall.is_no_slip:
        values = (math.nan, math.nan, math.nan)
    else:
        values = (wall.static_deg, wall.dynamic_deg, math.nan if wall.is_constant else wall.scale)
    return {f"{prefix}_{key}": value for key, value in zip(("static_deg", "dynamic_deg", "scale"), values)}


FIT_WALLS = ("common", "depth-averaged")
"""What a fit of :func:`wall_law_tables` fits: one wall for both theories, or the depth-averaged one."""


def wall_law_tables(
    channels: Sequence[Channel],
    pairs: Sequence[Mapping],
    fits: Sequence[Mapping],
    full_wall: Wall,
    constant_sweep_deg: Sequence[float],
    levels: Sequence[int],
    y_points: int,
    material: Material = TABLE1,
) -> dict[str, pd.DataFrame]:
    """The tables of Figure X5 (module docstring).

    ``pairs`` are named pairs of walls to compare (``{"name", "depth_averaged", "full"}``);
    ``fits`` the least-squares fits (``{"walls": "common" or "depth-averaged", "model":
    "constant" or "law", "min_static_deg": bound, default 0}``), the depth-averaged ones
    against the full rheology with ``full_wall``; ``constant_sweep_deg`` the common constant
    angles of the discrepancy curve; the full rheology is solved on ``levels`` (coarse, fine)
    and û_s compared on :func:`wall_grid` (``y_points``).  Returns ``cases`` (one row per pair
    or fit: the walls, the discrepancy with its error estimate and per channel, and for a fit
    the change of its parameters from the coarse fit and the parameters on a bound),
    ``profiles`` (û_s of each case on the fine level) and ``sweep`` (the discrepancy of each
    common constant angle).
    """
    y_hat = wall_grid(y_points)
    coarse, fine = (Comparison(tuple(channels), y_hat, level, material) for level in levels)
    cases: list[dict] = []
    walls: list[tuple[str, Wall, Wall]] = []

    def discrepancies(depth_averaged: Wall, full: Wall, on_coarse: tuple[Wall, Wall]) -> dict[str, float]:
        differences = fine.differences(depth_averaged, full)
        each = channel_discrepancies(differences, y_hat)
        value = discrepancy_of(differences, y_hat)
        half = discrepancy_of(differences[:, ::2], y_hat[::2])
        return {
            "discrepancy": value,
            "discrepancy_error": abs(value - coarse.discrepancy(*on_coarse)) + abs(value - half),
            **{f"discrepancy_{channel.name}": float(d) for channel, d in zip(channels, each)},
        }

    def add(name: str, depth_averaged: Wall, full: Wall, on_coarse: tuple[Wall, Wall], row: dict) -> None:
        cases.append(
            {
                "case": name,
                "fitted": row.pop("fitted"),
                **wall_columns("depth_averaged", depth_averaged),
                **wall_columns("full", full),
                **discrepancies(depth_averaged, full, on_coarse),
                **row,
                "level": fine.resolution,
            }
        )
        walls.append((name, depth_averaged, full))

    for pair in pairs:
        depth_averaged, full = pair["depth_averaged"], pair["full"]
        add(pair["name"], depth_averaged, full, (depth_averaged, full), {"fitted": "none", "evaluations": 0})

    for settings in fits:
        model, bound = settings["model"], settings.get("min_static_deg", 0.0)
        if settings["walls"] not in FIT_WALLS:
            raise ValueError(f"walls = {settings['walls']!r} is not one of {list(FIT_WALLS)}")
        common = settings["walls"] == "common"
        target = "common" if common else full_wall
        first = coarse.fit(model, full=target, min_static_deg=bound)
        second = fine.fit(model, full=target, min_static_deg=bound, start=first.law)
        law, before = second.law, first.law
        name = (f"common {model}" if common else f"depth-averaged {model} fitted, full {describe(full_wall)}") + (
            f", zeta_w1 >= {bound:g} deg" if bound > 0.0 else ""
        )
        add(
            name,
            law,
            law if common else full_wall,
            (before, before if common else full_wall),
            {
                "fitted": settings["walls"],
                "model": model,
                "min_static_deg": bound,
                **_parameter_errors(law, before, moved=second.evaluations > 1),
                "at_bounds": "; ".join(second.at_bounds),
                "evaluations": first.evaluations + second.evaluations,
            },
        )

    profiles = pd.concat(
        [
            pd.DataFrame(
                {
                    "case": name,
                    "channel": channel.name,
                    "y_hat": y_hat,
                    "us_depth_averaged": fine.surface_velocity(depth_averaged, channel, full=False),
                    "us_full": fine.surface_velocity(full, channel, full=True),
                }
            )
            for name, depth_averaged, full in walls
            for channel in channels
        ],
        ignore_index=True,
    )
    constants = [Wall.coulomb(angle) for angle in constant_sweep_deg]
    sweep = pd.DataFrame(
        [{"zeta_w_deg": wall.static_deg, **discrepancies(wall, wall, (wall, wall))} for wall in constants]
    )
    return {"cases": pd.DataFrame(cases), "profiles": profiles, "sweep": sweep}


def _parameter_errors(law: Wall, before: Wall, *, moved: bool) -> dict[str, float]:
    """The change of each parameter from the coarse fit ``before`` to the fine fit ``law``: its
    error estimate.  NaN when the fine fit did not move (its tolerances held at the start, as in
    a flat valley), where the change says nothing; the scale is NaN for a constant wall.
    """
    if not moved:
        return {"static_error_deg": math.nan, "dynamic_error_deg": math.nan, "scale_error": math.nan}
    return {
        "static_error_deg": abs(law.static_deg - before.static_deg),
        "dynamic_error_deg": abs(law.dynamic_deg - before.dynamic_deg),
        "scale_error": math.nan if law.is_constant else abs(law.scale - before.scale),
    }


def describe(wall: Wall) -> str:
    """A wall in words: ``no-slip``, ``zeta_w = 10 deg`` or ``law 2/9 deg, scale 0.2``."""
    if wall.is_no_slip:
        return "no-slip"
    if wall.is_constant:
        return f"zeta_w = {wall.static_deg:g} deg"
    return f"law {wall.static_deg:g}/{wall.dynamic_deg:g} deg, scale {wall.scale:g}"


def _wall_label(row: pd.Series, theory: str) -> str:
    """A wall of the X5 table in words (columns ``{theory}_static_deg``, …)."""
    static, dynamic, scale = (row[f"{theory}_{key}"] for key in ("static_deg", "dynamic_deg", "scale"))
    if np.isnan(static):
        return "no-slip"
    if np.isnan(scale):
        return f"$\\zeta_w$ = {static:.3g}°"
    return f"$\\zeta_{{w1}}$ = {static:.2g}°, $\\zeta_{{w2}}$ = {dynamic:.2g}°, $\\hat u_r$ = {scale:.2g}"


def x5_answer(cases: pd.DataFrame) -> str:
    """The answer of Figure X5 in words, from its table: whether each fitted common wall makes
    the two theories agree within the error estimate, and the discrepancy of each given pair.
    """

    def verdict(row: pd.Series) -> str:
        agree = row["discrepancy"] <= row["discrepancy_error"]
        frictionless = row["depth_averaged_dynamic_deg"] < 0.5
        return (
            f"({_wall_label(row, 'depth_averaged')}) D = {row['discrepancy']:.3g} ± "
            f"{row['discrepancy_error']:.1g}: "
            + ("agreement within the error" if agree else "the theories differ")
            + (", frictionless walls (both give 5/3)" if agree and frictionless else "")
        )

    common = cases[cases["fitted"] == "common"]
    fits = "\n".join(f"Best {row['case']} {verdict(row)}." for _, row in common.iterrows())
    pairs = "; ".join(
        f"{row.case}: D = {row.discrepancy:.3f}" for row in cases[cases["fitted"] == "none"].itertuples(index=False)
    )
    return f"{fits or 'No common wall fitted (config x5.fits).'}\nGiven pairs: {pairs}."
