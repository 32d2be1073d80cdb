r"""Wall friction from measurements: least-squares fits of the depth-averaged theory (§7).

Given measured surface velocities u_s(y) (Figures 10–11) and/or mass fluxes M(h₀) (Figure 9),
in the schemas of ``data/experiments/README.md``, :func:`fit_wall_friction` finds the wall
friction for which the depth-averaged theory (4.17)–(4.21), with the Bagnold reconstruction
(5.9) and the fluxes (5.6)–(5.7), fits them best:

* ``model="constant"``: one Coulomb angle ζ_w;
* ``model="law"``: the rate-strengthening law of :mod:`chuteflow.wall_friction`, its static
  angle ζ_w1, dynamic angle ζ_w2 = ζ_w1 + Δ (Δ ≥ 0) and velocity scale û_r (fitted as ln û_r).

Residuals
---------
Each point gives one dimensionless residual: (û_s,theory − u_s/ū₀) for a surface velocity and
(û_f,theory − M/M₀) for a mass flux, with ū₀ (4.8) and M₀ (5.8) of the point's channel, so
points of both files are comparable.  When every point used has an uncertainty
(``us_err_m_s``, ``M_err_kg_s``) above zero, each residual is divided by its scaled
uncertainty; otherwise all points weigh the same.  ``residual_rms`` is the RMS of these
residuals.  ``scipy.optimize.least_squares`` minimises their sum of squares within the
parameter bounds.

Confidence intervals
--------------------
From the Jacobian J of the residuals at the optimum: cov = s² (JᵀJ)⁻¹ with s² = RSS/(n − p)
(the scatter of the data sets the noise level), and the 95 % interval is the estimate
± t₀.₉₇₅,ₙ₋ₚ √cov_ii.  For ζ_w2 the variance is that of ζ_w1 + Δ; the interval of û_r is the
exponential of that of ln û_r.

Identifiability
---------------
The interval is only meaningful where the data determine the parameter:

* **Sticking walls.** When ζ_w (or ζ_w1) ≥ ζ_w* of every measured channel the walls stick
  (§4, Figure 4) and every such angle gives the same no-slip profile.  The fit is searched
  in [0, ζ_w*_max], and if the sum of squares at ζ_w*_max is within the 95 % profile
  threshold RSS_min (1 + t²/(n − p)) of the minimum, the data cannot bound the angle from
  above: it is reported as not identifiable, with no value, and the lower end of the
  profile region in ``ci_low`` ("the data only bound ζ_w ≥ …").  The dynamic angle and the
  scale then have no influence at all and are reported unbounded.
* **Collinear parameters.** For the law, the depth-averaged wall condition samples μ_w only
  at each channel's slip velocity, so a few channels cannot fix all three parameters.  If
  the smallest singular value of the column-normalised Jacobian is below
  :data:`RANK_TOLERANCE` times the largest, the parameters that carry the unresolved
  direction are reported as not identifiable with their search bounds; so is a parameter
  whose 95 % interval covers its whole search range.
"""

import math
from collections.abc import Callable
from dataclasses import dataclass, field
from functools import lru_cache

import numpy as np
import pandas as pd

from chuteflow._roots import brentq
from chuteflow.bagnold import SURFACE_FACTOR
from chuteflow.channel import Channel
from chuteflow.depth_averaged import critical_wall_friction_deg, solve_depth_averaged
from chuteflow.materials import TABLE1, Material
from chuteflow.measurements import ROW_COLUMN, MeasurementFileError, Problem
from chuteflow.wall_friction import WallLaw

MODELS = ("constant", "law")
"""The wall models :func:`fit_wall_friction` fits."""

THEORY = "depth-averaged"
"""The theory fitted (the value of the ``theory`` key of the result)."""

CONFIDENCE = 0.95
"""Level of the reported intervals."""

RANK_TOLERANCE = 1e-3
"""Relative singular value of the column-normalised Jacobian below which a direction of
parameter space counts as undetermined by the data."""

SCALE_BOUNDS = (1e-3, 1e3)
"""Search range of the law's velocity scale û_r (units of ū₀)."""

MAX_STRENGTHENING_DEG = 60.0
"""Search range of Δ = ζ_w2 − ζ_w1 is [0, this]."""

DIFF_STEP = 1e-6
"""Relative finite-difference step of the Jacobian (the solver is accurate to ~1e-10)."""

MAX_EVALUATIONS = 100
"""Model evaluations per parameter after which the least-squares solve counts as failed."""


class FitNotConverged(RuntimeError):
    """``least_squares`` stopped without meeting its tolerances; the message has the RSS history."""


@dataclass(frozen=True)
class Observations:
    """Measured points, scaled: one row per point, with the channel (W, h₀, ζ) it belongs to."""

    channels: tuple[Channel, ...]
    """The distinct measured channels (wall friction unset; used for ε, ū₀ and M₀)."""
    channel: np.ndarray
    """Index into ``channels`` of each point."""
    y_hat: np.ndarray
    """ŷ = y/W of a surface-velocity point; NaN for a mass-flux point."""
    value: np.ndarray
    """Measured u_s/ū₀ or M/M₀."""
    sigma: np.ndarray
    """Scaled uncertainty of each point (ones when the data are unweighted)."""
    weighted: bool
    """Whether the residuals are divided by the measured uncertainties."""

    @property
    def points(self) -> int:
        """Number of points."""
        return len(self.value)

    @property
    def is_flux(self) -> np.ndarray:
        """Which points are mass fluxes."""
        return np.isnan(self.y_hat)


def observations(
    surface_velocity: pd.DataFrame | None = None,
    mass_flux: pd.DataFrame | None = None,
    material: Material = TABLE1,
) -> Observations:
    """The points of validated measurement tables (:func:`chuteflow.experiments.load_measurements`).

    A slope outside (ζ₁, ζ₂) of ``material`` raises :class:`MeasurementFileError` naming the
    file and data row.
    """
    channels: dict[tuple[float, float, float], int] = {}
    made: list[Channel] = []
    rows: list[tuple[int, float, float, float]] = []  # channel, ŷ, value, σ (NaN: none given)
    for table, is_flux in ((surface_velocity, False), (mass_flux, True)):
        if table is None:
            continue
        source = table.attrs.get("source", "measured table")
        for position, row in enumerate(table.to_dict("records"), start=1):
            key = (float(row["W_mm"]), float(row["h0_mm"]), float(row["zeta_deg"]))
            if key not in channels:
                try:
                    made.append(Channel.from_mm(*key, None, material))
                except ValueError as error:
                    raise MeasurementFileError(
                        [Problem(source, str(error), row=int(row.get(ROW_COLUMN, position)))]
                    ) from None
                channels[key] = len(made) - 1
            channel = made[channels[key]]
            if is_flux:
                scale = channel.inviscid_mass_flux_kg_s
                rows.append((channels[key], math.nan, row["M_kg_s"] / scale,
                             row.get("M_err_kg_s", math.nan) / scale))
            else:
                scale = channel.uniform_velocity_m_s
                rows.append((channels[key], row["y_mm"] / row["W_mm"], row["us_m_s"] / scale,
                             row.get("us_err_m_s", math.nan) / scale))
    if not rows:
        raise ValueError("no measurements: give a surface-velocity and/or a mass-flux file")
    index, y_hat, value, sigma = (np.array(column) for column in zip(*rows))
    weighted = bool(np.all(sigma > 0.0))  # NaN compares False
    return Observations(
        channels=tuple(made), channel=index.astype(int), y_hat=y_hat, value=value,
        sigma=sigma if weighted else np.ones_like(value), weighted=weighted,
    )


@lru_cache(maxsize=512)
def solution_for(eps: float, zeta_deg: float, material: Material, law: WallLaw):
    """The depth-averaged solution with ``law``, kept: the profile search, the plot and fits
    that start from the same guess solve the same channel at the same law again."""
    return solve_depth_averaged(eps, zeta_deg, material=material, wall_law=law)


def predict(data: Observations, law: WallLaw) -> np.ndarray:
    """The depth-averaged theory at every point: û_s = (5/3) û(ŷ) (5.9) or û_f = M/M₀ (5.6)–(5.7)."""
    result = np.empty(data.points)
    for k, channel in enumerate(data.channels):
        solution = solution_for(channel.eps, channel.zeta_deg, channel.material, law)
        mine = data.channel == k
        flux = mine & data.is_flux
        surface = mine & ~data.is_flux
        result[flux] = solution.u_f
        if surface.any():
            result[surface] = SURFACE_FACTOR * solution.velocity(data.y_hat[surface])
    return result


@dataclass(frozen=True)
class Estimate:
    """One fitted parameter with its 95 % interval, or the bound the data put on it."""

    value: float | None
    """The estimate; ``None`` when the data do not determine it."""
    ci_low: float | None
    """Lower end of the interval (for an unidentifiable parameter: its lower bound, if any)."""
    ci_high: float | None
    """Upper end (``None``: not bounded by the data)."""
    identifiable: bool
    """Whether the data determine the parameter."""
    note: str = ""
    """What the data say when the parameter is not identifiable."""

    def as_dict(self) -> dict:
        """The JSON form of the issue: value, ci_low, ci_high, identifiable (and a note)."""
        out = {"value": self.value, "ci_low": self.ci_low, "ci_high": self.ci_high,
               "identifiable": self.identifiable}
        return out | ({"note": self.note} if self.note else {})


@dataclass(frozen=True)
class FitResult:
    """A least-squares fit of the wall friction to measurements."""

    model: str
    """``"constant"`` or ``"law"``."""
    parameters: dict[str, Estimate]
    """``zeta_w_deg``; or ``static_deg``, ``dynamic_deg``, ``scale``."""
    residual_rms: float
    """RMS of the (scaled, possibly weighted) residuals at the optimum."""
    points: int
    """Number of measured points used."""
    weighted: bool
    """Whether residuals were divided by the measured uncertainties."""
    law: WallLaw
    """The law at the optimum (for ``constant``: ``WallLaw.constant(ζ_w)``)."""
    critical_deg: float
    """ζ_w*_max: the largest ζ_w* of the measured channels; above it all walls stick."""
    evaluations: int
    """Model evaluations of the least-squares solve."""
    theory: str = field(default=THEORY)

    def as_dict(self) -> dict:
        """The JSON object of ``chuteflow fit --json``."""
        return {
            "theory": self.theory,
            "model": self.model,
            "parameters": {name: estimate.as_dict() for name, estimate in self.parameters.items()},
            "residual_rms": self.residual_rms,
            "points": self.points,
            "weighted": self.weighted,
            "zeta_w_star_max_deg": self.critical_deg,
        }


def _t_quantile(dof: int) -> float:
    from scipy.special import stdtrit

    return float(stdtrit(dof, 0.5 + CONFIDENCE / 2.0))


class _Problem:
    """Residuals of a parameter vector, cached: nearby solves are reused by the profile search."""

    def __init__(self, data: Observations, law_of: Callable[[np.ndarray], WallLaw]) -> None:
        self.data = data
        self.law_of = law_of
        self.cache: dict[tuple[float, ...], np.ndarray] = {}
        self.history: list[float] = []

    def residuals(self, x: np.ndarray) -> np.ndarray:
        key = tuple(float(v) for v in x)
        if key not in self.cache:
            law = self.law_of(np.asarray(key))
            self.cache[key] = (predict(self.data, law) - self.data.value) / self.data.sigma
            self.history.append(float(np.sum(self.cache[key] ** 2)))
        return self.cache[key]

    def rss(self, x) -> float:
        return float(np.sum(self.residuals(np.asarray(x, dtype=float)) ** 2))


def _check_points(data: Observations, parameters: int) -> None:
    if data.points <= parameters:
        raise ValueError(
            f"points = {data.points}: a fit of {parameters} parameter(s) needs at least "
            f"{parameters + 1} measured points"
        )


def _least_squares(problem: _Problem, x0, lower, upper):
    from scipy.optimize import least_squares

    result = least_squares(problem.residuals, x0, bounds=(lower, upper), diff_step=DIFF_STEP,
                           x_scale="jac", xtol=1e-8, ftol=1e-8, gtol=1e-8,
                           max_nfev=MAX_EVALUATIONS * len(x0))
    if result.status <= 0:
        shown = ", ".join(f"{value:.6g}" for value in problem.history[-10:])
        raise FitNotConverged(
            f"least_squares did not converge ({result.message}) after {len(problem.history)} "
            f"model evaluations; last sums of squares: {shown}"
        )
    return result


def _sticking_bound(problem: _Problem, x_best: np.ndarray, index: int, critical: float,
                    threshold: float) -> float:
    """Lowest value of parameter ``index`` (others at ``x_best``) whose RSS is within ``threshold``."""
    def excess(angle: float) -> float:
        x = np.array(x_best, dtype=float)
        x[index] = angle
        return problem.rss(x) - threshold

    if excess(0.0) <= 0.0:
        return 0.0
    return brentq(excess, 0.0, critical, xtol=1e-6)


def fit_wall_friction(data: Observations, model: str = "constant") -> FitResult:
    """Fit the wall friction of the depth-averaged theory to ``data`` (module docstring)."""
    if model not in MODELS:
        raise ValueError(f"model = {model!r} is not one of {list(MODELS)}")
    parameters = 1 if model == "constant" else 3
    _check_points(data, parameters)
    critical = max(
        critical_wall_friction_deg(c.eps, c.zeta_deg, material=c.material)[0] for c in data.channels
    )
    if model == "constant":
        def law_of(x):
            return WallLaw.constant(min(x[0], critical))
        x0, lower, upper = [0.5 * critical], [0.0], [critical]
    else:
        def law_of(x):
            return WallLaw.from_fit_parameters(min(x[0], critical), x[1], x[2])
        x0 = [0.5 * critical, 5.0, 0.0]
        lower = [0.0, 0.0, math.log(SCALE_BOUNDS[0])]
        upper = [critical, MAX_STRENGTHENING_DEG, math.log(SCALE_BOUNDS[1])]
    problem = _Problem(data, law_of)
    solution = _least_squares(problem, x0, lower, upper)
    x = solution.x
    residuals = problem.residuals(x)
    rss = float(np.sum(residuals**2))
    dof = data.points - parameters
    t = _t_quantile(dof)
    threshold = rss * (1.0 + t**2 / dof)
    at_critical = np.array(x, dtype=float)
    at_critical[0] = critical
    sticks = problem.rss(at_critical) <= threshold
    jacobian = solution.jac
    estimates = (
        _constant_estimates(problem, x, jacobian, rss, dof, t, sticks, critical, threshold)
        if model == "constant"
        else _law_estimates(problem, x, jacobian, rss, dof, t, sticks, critical, threshold,
                            (lower, upper))
    )
    return FitResult(
        model=model,
        parameters=estimates,
        residual_rms=math.sqrt(rss / data.points),
        points=data.points,
        weighted=data.weighted,
        law=law_of(x),
        critical_deg=critical,
        evaluations=int(solution.nfev),
    )


def _covariance(jacobian: np.ndarray, rss: float, dof: int) -> np.ndarray:
    return rss / dof * np.linalg.pinv(jacobian.T @ jacobian)


def _interval(value: float, variance: float, t: float) -> Estimate:
    half = t * math.sqrt(max(variance, 0.0))
    return Estimate(value, value - half, value + half, True)


def _sticking_estimate(bound: float, name: str) -> Estimate:
    return Estimate(None, bound, None, False,
                    f"the data only bound {name} >= {bound:.4g} deg: every larger angle gives "
                    "sticking walls and the same no-slip profile")


def _constant_estimates(problem, x, jacobian, rss, dof, t, sticks, critical, threshold):
    if sticks:
        return {"zeta_w_deg": _sticking_estimate(
            _sticking_bound(problem, x, 0, critical, threshold), "zeta_w")}
    return {"zeta_w_deg": _interval(float(x[0]), _covariance(jacobian, rss, dof)[0, 0], t)}


def _unbounded(low: float | None, note: str) -> Estimate:
    return Estimate(None, low, None, False, note)


def _law_estimates(problem, x, jacobian, rss, dof, t, sticks, critical, threshold, bounds):
    static, strengthening, log_scale = (float(v) for v in x)
    if sticks:
        bound = _sticking_bound(problem, x, 0, critical, threshold)
        silent = "the walls stick, so the data carry no information on it"
        return {
            "static_deg": _sticking_estimate(bound, "zeta_w1"),
            "dynamic_deg": _unbounded(bound, silent + " (zeta_w2 >= zeta_w1)"),
            "scale": _unbounded(None, silent),
        }
    norms = np.linalg.norm(jacobian, axis=0)
    normalised = jacobian / np.where(norms > 0.0, norms, 1.0)
    _, singular, right = np.linalg.svd(normalised, full_matrices=False)
    undetermined = np.zeros(3, dtype=bool)
    for k, value in enumerate(singular):
        if value < RANK_TOLERANCE * singular[0] or norms[np.argmax(np.abs(right[k]))] == 0.0:
            undetermined |= np.abs(right[k]) > 0.3
    undetermined |= norms == 0.0
    cov = _covariance(jacobian, rss, dof)
    names = ("static_deg", "dynamic_deg", "scale")
    gradient = {"static_deg": np.array([1.0, 0.0, 0.0]), "dynamic_deg": np.array([1.0, 1.0, 0.0]),
                "scale": np.array([0.0, 0.0, 1.0])}
    values = {"static_deg": static, "dynamic_deg": static + strengthening, "scale": log_scale}
    lower, upper = bounds
    search = {
        "static_deg": (lower[0], upper[0]),
        "dynamic_deg": (lower[0], upper[0] + upper[1]),
        "scale": SCALE_BOUNDS,
    }
    estimates = {}
    for name in names:
        involved = bool(np.any(undetermined[gradient[name] != 0.0]))
        if involved:
            low, high = search[name]
            estimates[name] = Estimate(None, low, high, False,
                                       f"not determined by these data within its search range "
                                       f"[{low:g}, {high:g}] (Jacobian rank deficient)")
            continue
        estimate = _interval(values[name], float(gradient[name] @ cov @ gradient[name]), t)
        low, high = search[name] if name != "scale" else np.log(SCALE_BOUNDS)
        if estimate.ci_low <= low and estimate.ci_high >= high:
            estimates[name] = Estimate(None, search[name][0], search[name][1], False,
                                       f"the 95 % interval covers its whole search range "
                                       f"[{search[name][0]:g}, {search[name][1]:g}]")
            continue
        if name == "scale":
            estimate = Estimate(math.exp(estimate.value), math.exp(estimate.ci_low),
                                math.exp(estimate.ci_high), True)
        estimates[name] = estimate
    return estimates


def synthetic_surface_velocity(
    law: WallLaw,
    channels_mm: list[tuple[float, float, float]],
    points_per_channel: int,
    noise_m_s: float,
    rng: np.random.Generator,
    material: Material = TABLE1,
) -> pd.DataFrame:
    """Surface velocities generated from the theory with ``law`` plus Gaussian noise, for tests.

    Not measurements: rows in the ``surface_velocity`` schema for each (W, h₀, ζ) of
    ``channels_mm``, at ``points_per_channel`` evenly spaced y, with noise of standard
    deviation ``noise_m_s`` and that value in ``us_err_m_s``.
    """
    rows = []
    for width, thickness, zeta in channels_mm:
        channel = Channel.from_mm(width, thickness, zeta, None, material)
        solution = solve_depth_averaged(channel.eps, zeta, material=material, wall_law=law)
        y = np.linspace(0.0, width, points_per_channel)
        us = SURFACE_FACTOR * channel.uniform_velocity_m_s * solution.velocity(y / width)
        noisy = np.maximum(us + noise_m_s * rng.standard_normal(len(y)), 0.0)
        rows += [{"W_mm": width, "h0_mm": thickness, "zeta_deg": zeta, "y_mm": yk, "us_m_s": uk,
                  "us_err_m_s": noise_m_s} for yk, uk in zip(y, noisy)]
    return pd.DataFrame(rows)

