r"""Wall friction from measurements: least-squares fits of either theory (§7).

Given measured surface velocities u_s(y) (Figures 10–11) and/or mass fluxes M(h₀) (Figure 9),
in the schemas of ``data/experiments/README.md``, :func:`fit_wall_friction` finds the wall
friction for which a theory fits them best:

* ``theory="depth-averaged"``: the depth-averaged theory (4.17)–(4.21), with the Bagnold
  reconstruction (5.9) and the fluxes (5.6)–(5.7);
* ``theory="full"``: the full μ(I)-rheology (6.24)–(6.30) of :mod:`chuteflow.steady.full_rheology`,
  with û_s = û(ŷ, 1) and û_f its mean velocity (5.5), solved at mesh level ``resolution``;

and for either, the wall model

* ``model="constant"``: one Coulomb angle ζ_w;
* ``model="law"``: the rate-strengthening law of :mod:`chuteflow.physics.walls`, its static
  angle ζ_w1, dynamic angle ζ_w2 = ζ_w1 + Δ (Δ ≥ 0) and velocity scale û_r (fitted as ln û_r).

Both theories go through the same fit; :class:`Theory` is all that differs.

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
The interval is only meaningful where the data determine the parameter.  Each theory has a
sticking angle ζ_stick (:attr:`FitResult.critical_deg`) at and above which every measured
wall sticks, and the angle (ζ_w, or ζ_w1 of the law) is searched in [0, ζ_search]:

* depth-averaged: ζ_stick = ζ_w*_max, the largest ζ_w* of the measured channels (§4,
  Figure 4), and ζ_search = ζ_stick: from ζ_w* on, every angle gives the same no-slip
  profile, continuously.
* full: the Coulomb wall (6.29) acts pointwise with the local pressure p ∝ 1 − ẑ, and near the
  free surface the bulk's stress ratio μ(I) tends to μ₂ (I → ∞ as p → 0), so a wall with
  μ_w < μ₂ always slips near the surface: the walls never stick completely below ζ₂ =
  arctan μ₂ (29° for Table 1), and at and above it the solver makes them stick
  (:func:`chuteflow.steady.full_rheology.wall_friction`), so ζ_stick = ζ₂.  The profile keeps
  depending on ζ_w up to ζ₂, weakly at large angles, and its value at the wall node is not
  continuous there: computed at mesh level 8 for the channel of Figure 11 (ε = 0.2,
  ζ = 28°), the slip at the top of the wall is û(0, 1) = 0.68, 0.64 and 0.638 at ζ_w = 20°,
  28° and 28.999°, but 0 (sticking) at 29°, an RMS jump of û_s at measured points that include
  ŷ = 0 of 0.13 (``benchmarks/bench_fit.py --theory full --angles``).  The solution itself is
  continuous at ζ₂ (:func:`chuteflow.steady.full_rheology.wall_friction`): just off the wall the
  no-slip surface velocity rises to the same slip within a layer that shrinks with the mesh.  The
  search is therefore on the slipping branch only, ζ_search = ζ₂ − :data:`STICKING_MARGIN_DEG`,
  and the sticking walls are one more candidate: when their sum of squares is below the
  slipping optimum's, they are the fit.

In both, if the sum of squares at ζ_search or at ζ_stick is within the 95 % profile threshold
RSS_min (1 + t²/(n − p)) of the minimum, the data cannot bound the angle from above: it is
reported as not identifiable, with no value, and the lowest angle within the threshold in
``ci_low`` ("the data only bound ζ_w ≥ …").  For the law, ζ_w2 ≥ ζ_w1 is then not bounded
above either; the scale is reported unbounded where the walls stick (depth-averaged theory,
or sticking walls the best full-theory fit), since it has no influence at all, and is
otherwise judged from the Jacobian as below.

* **Collinear parameters.** For the law, the depth-averaged wall condition samples μ_w only
  at each channel's slip velocity, so a few channels cannot fix all three parameters.  If
  the smallest singular value of the column-normalised Jacobian is below
  :data:`RANK_TOLERANCE` times the largest, the parameters that carry the unresolved
  direction are reported as not identifiable with their search bounds; so is a parameter
  whose 95 % interval covers its whole search range.

Mesh error (full theory)
------------------------
The full theory is solved on a mesh of level ``resolution``.  The fit is then repeated at
twice the level, starting from the optimum, over the parameters that have a value (the others
held at the optimum: their flat directions would only stall the trust region), and each
estimate with a value reports the magnitude of its change as ``mesh_error`` (``None`` for a
parameter without a value, and for sticking walls, whose profile the fit does not vary);
``residual_rms_refined`` is the RMS residual of that second fit.  A change below the fit's
tolerances (ftol = xtol = 1e-8) is not resolved.  (A single Gauss–Newton step at the finer
level, one solve per channel instead of a fit, was tried: at ζ_w = 25° it gave 60–70 % of the
actual change, the profile depending non-linearly on ζ_w there.)
"""

import math
from collections.abc import Callable
from dataclasses import dataclass, field, replace
from functools import lru_cache

import numpy as np

from chuteflow.base.checks import require_in_range
from chuteflow.base.roots import brentq
from chuteflow.measured.observations import Observations
from chuteflow.physics.material import Material
from chuteflow.physics.walls import Wall
from chuteflow.steady.depth_averaged import critical_wall_friction_deg, solve_depth_averaged
from chuteflow.steady.full_rheology import DEFAULT_RESOLUTION, FullRheologySolution, solve_full_rheology
from chuteflow.steady.theory import DEPTH_AVERAGED, FULL, check_theory

MODELS = ("constant", "law")
"""The wall models :func:`fit_wall_friction` fits."""

"""The theories :func:`fit_wall_friction` fits (the value of the ``theory`` key of the result)."""

STICKING_MARGIN_DEG = 1e-3
"""The full theory's angle is searched up to ζ₂ − this, on the slipping branch (module docstring)."""

MAX_RESOLUTION = 256
"""Largest mesh level of a full-theory fit (its mesh check solves at twice the level)."""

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
class Theory:
    """The theory whose predictions are fitted: its name and, for the full one, its mesh level."""

    name: str = DEPTH_AVERAGED
    """One of :data:`THEORIES`."""
    resolution: int = DEFAULT_RESOLUTION
    """Mesh level of the full rheology (:func:`chuteflow.steady.full_rheology.solve_full_rheology`)."""

    def __post_init__(self) -> None:
        check_theory(self.name)
        level = require_in_range("resolution", self.resolution, 1, MAX_RESOLUTION, low_open=False, high_open=False)
        if level != int(level):
            raise ValueError(f"resolution = {self.resolution!r} must be an integer mesh level")
        object.__setattr__(self, "resolution", int(level))

    @property
    def is_full(self) -> bool:
        """Whether this is the full rheology, which has a mesh."""
        return self.name == FULL

    def refined(self) -> "Theory":
        """The same theory at twice the mesh level (the mesh check of a full-theory fit)."""
        return Theory(self.name, 2 * self.resolution)

    def sticking_deg(self, channels) -> float:
        """ζ_stick of the module docstring: ζ_w*_max of ``channels``, or ζ₂ for the full theory."""
        if self.is_full:
            return max(c.material.zeta2_deg for c in channels)
        return max(critical_wall_friction_deg(c.eps, c.slope_deg, material=c.material)[0] for c in channels)

    def search_bound_deg(self, sticking_deg: float) -> float:
        """ζ_search: the largest angle searched (module docstring)."""
        return sticking_deg - STICKING_MARGIN_DEG if self.is_full else sticking_deg


DEFAULT_THEORY = Theory()
"""The default theory of the fit: the depth-averaged one."""


@lru_cache(maxsize=512)
def solution_for(eps: float, slope_deg: float, material: Material, law: Wall, theory: Theory = DEFAULT_THEORY):
    """The solution of ``theory`` with ``law``, kept: the profile search, the plot and fits
    that start from the same guess solve the same channel at the same law again.
    """
    if theory.is_full:
        return solve_full_rheology(eps, slope_deg, law, material=material, resolution=theory.resolution)
    return solve_depth_averaged(eps, slope_deg, law, material=material)


def predict(
    data: Observations,
    law: Wall,
    theory: Theory = DEFAULT_THEORY,
    starts: dict[int, FullRheologySolution] | None = None,
) -> np.ndarray:
    """The theory at every point: û_s (the solutions' ``surface_velocity``) or û_f = M/M₀ (5.5)–(5.7).

    ``starts`` (full theory only) maps a channel's index to the solution its solve starts from
    (warm start), and receives the new solutions; without it, solutions are :func:`solution_for`'s.
    """
    result = np.empty(data.points)
    for k, channel in enumerate(data.channels):
        if starts is None:
            solution = solution_for(channel.eps, channel.slope_deg, channel.material, law, theory)
        else:
            solution = starts[k] = solve_full_rheology(
                channel.eps,
                channel.slope_deg,
                law,
                material=channel.material,
                resolution=theory.resolution,
                start=starts.get(k),
            )
        mine = data.channel == k
        flux = mine & data.is_flux
        surface = mine & ~data.is_flux
        result[flux] = solution.u_f
        if surface.any():
            result[surface] = solution.surface_velocity(data.y_hat[surface])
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
    mesh_error: float | None = None
    """Full theory: |change of the value| at twice the mesh level (module docstring); ``None``
    without a value or a mesh."""

    def as_dict(self) -> dict:
        """The JSON form of the issue: value, ci_low, ci_high, identifiable (and a note)."""
        out = {"value": self.value, "ci_low": self.ci_low, "ci_high": self.ci_high, "identifiable": self.identifiable}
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
    law: Wall
    """The law at the optimum (for ``constant``: ``Wall.coulomb(ζ_w)``)."""
    critical_deg: float
    """ζ_stick (module docstring): at and above it all measured walls stick; ζ_w*_max of the
    measured channels for the depth-averaged theory, ζ₂ for the full one."""
    evaluations: int
    """Model evaluations of the least-squares solve."""
    theory: Theory = field(default=DEFAULT_THEORY)
    """The theory fitted."""
    residual_rms_refined: float | None = None
    """Full theory: ``residual_rms`` of the fit repeated at twice the mesh level."""

    def as_dict(self) -> dict:
        """The JSON object of ``chuteflow fit --json``.

        Keys: theory, model, parameters (each: value, ci_low, ci_high, identifiable, a note if
        not identifiable, and for the full theory mesh_error), residual_rms, points, weighted;
        for the depth-averaged theory zeta_w_star_max_deg (ζ_w*_max); for the full one
        zeta_w_sticking_deg (ζ₂), resolution, mesh_check_resolution (twice it) and
        residual_rms_refined.
        """
        full = self.theory.is_full
        return {
            "theory": self.theory.name,
            "model": self.model,
            "parameters": {
                name: estimate.as_dict() | ({"mesh_error": estimate.mesh_error} if full else {})
                for name, estimate in self.parameters.items()
            },
            "residual_rms": self.residual_rms,
            "points": self.points,
            "weighted": self.weighted,
            **(
                {
                    "zeta_w_sticking_deg": self.critical_deg,
                    "resolution": self.theory.resolution,
                    "mesh_check_resolution": self.theory.refined().resolution,
                    "residual_rms_refined": self.residual_rms_refined,
                }
                if full
                else {"zeta_w_star_max_deg": self.critical_deg}
            ),
        }


def _t_quantile(dof: int) -> float:
    from scipy.special import stdtrit

    return float(stdtrit(dof, 0.5 + CONFIDENCE / 2.0))


class _Problem:
    """Residuals of a parameter vector, cached: nearby solves are reused by the profile search.

    In the full theory each solve starts from the channel's previous one in this problem (the
    least-squares iterates and finite-difference steps are nearby parameters), ``starts``.
    """

    def __init__(self, data: Observations, law_of: Callable[[np.ndarray], Wall], theory: Theory) -> None:
        self.data = data
        self.law_of = law_of
        self.theory = theory
        self.starts: dict[int, FullRheologySolution] | None = {} if theory.is_full else None
        self.cache: dict[tuple[float, ...], np.ndarray] = {}
        self.history: list[float] = []

    def residuals(self, x: np.ndarray) -> np.ndarray:
        key = tuple(float(v) for v in x)
        if key not in self.cache:
            law = self.law_of(np.asarray(key))
            predicted = predict(self.data, law, self.theory, self.starts)
            self.cache[key] = (predicted - self.data.value) / self.data.sigma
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


def _least_squares(problem: _Problem, x0, lower, upper, free: np.ndarray | None = None):
    """``least_squares`` over the parameters ``free`` (default all), the others held at ``x0``;
    the result's ``x`` is the whole vector, its ``jac`` that of the free parameters.
    """
    from scipy.optimize import least_squares

    x0 = np.asarray(x0, dtype=float)
    free = np.ones(x0.size, dtype=bool) if free is None else free

    def whole(z) -> np.ndarray:
        x = x0.copy()
        x[free] = z
        return x

    result = least_squares(
        lambda z: problem.residuals(whole(z)),
        x0[free],
        bounds=(np.asarray(lower)[free], np.asarray(upper)[free]),
        diff_step=DIFF_STEP,
        x_scale="jac",
        xtol=1e-8,
        ftol=1e-8,
        gtol=1e-8,
        max_nfev=MAX_EVALUATIONS * int(free.sum()),
    )
    result.x = whole(result.x)
    if result.status <= 0:
        shown = ", ".join(f"{value:.6g}" for value in problem.history[-10:])
        raise FitNotConverged(
            f"least_squares did not converge ({result.message}) after {len(problem.history)} "
            f"model evaluations; last sums of squares: {shown}"
        )
    return result


@dataclass(frozen=True)
class _Optimum:
    """The least-squares optimum on the slipping branch and what the identifiability tests need."""

    problem: _Problem
    x: np.ndarray
    """The optimum of the search in [0, ζ_search] for the angle."""
    jacobian: np.ndarray
    rss: float
    """The least sum of squares: at ``x``, or of the sticking walls when those fit better."""
    dof: int
    t: float
    threshold: float
    """The 95 % profile threshold rss (1 + t²/dof)."""
    sticking_deg: float
    """ζ_stick."""
    at_sticking: bool
    """Whether sticking walls (the angle at ζ_stick) fit better than ``x``."""
    unbounded: bool
    """Whether the data cannot bound the angle from above (module docstring)."""

    @property
    def x_best(self) -> np.ndarray:
        """The parameters of the best fit: ``x``, with the angle at ζ_stick if sticking fits better."""
        return _with_angle(self.x, self.sticking_deg) if self.at_sticking else self.x


def _with_angle(x: np.ndarray, angle: float) -> np.ndarray:
    out = np.array(x, dtype=float)
    out[0] = angle
    return out


def _lowest_angle(optimum: _Optimum) -> float:
    """Lowest angle (other parameters at the optimum) whose RSS is within the threshold: found
    below the slipping optimum when that is within it, else ζ_stick (only sticking walls are).
    """

    def excess(angle: float) -> float:
        return optimum.problem.rss(_with_angle(optimum.x, angle)) - optimum.threshold

    inside = float(optimum.x[0])
    if excess(inside) > 0.0:
        return optimum.sticking_deg
    if excess(0.0) <= 0.0:
        return 0.0
    return brentq(excess, 0.0, inside, xtol=1e-6)


def fit_wall_friction(
    data: Observations, model: str = "constant", theory: str = "depth-averaged", resolution: int = DEFAULT_RESOLUTION
) -> FitResult:
    """Fit the wall friction of ``theory`` to ``data`` (module docstring).

    ``resolution`` is the mesh level of the full theory (ignored by the depth-averaged one).
    """
    if model not in MODELS:
        raise ValueError(f"model = {model!r} is not one of {list(MODELS)}")
    fitted = Theory(theory, resolution)
    parameters = 1 if model == "constant" else 3
    _check_points(data, parameters)
    critical = fitted.sticking_deg(data.channels)
    search = fitted.search_bound_deg(critical)
    if model == "constant":

        def law_of(x):
            return Wall.coulomb(min(x[0], critical))

        x0, lower, upper = [0.5 * search], [0.0], [search]
    else:

        def law_of(x):
            return Wall.from_fit_parameters(min(x[0], critical), x[1], x[2])

        x0 = [0.5 * search, 5.0, 0.0]
        lower = [0.0, 0.0, math.log(SCALE_BOUNDS[0])]
        upper = [search, MAX_STRENGTHENING_DEG, math.log(SCALE_BOUNDS[1])]
    problem = _Problem(data, law_of, fitted)
    solution = _least_squares(problem, x0, lower, upper)
    x = solution.x
    rss_sticking = problem.rss(_with_angle(x, critical))
    rss = min(problem.rss(x), rss_sticking)
    dof = data.points - parameters
    t = _t_quantile(dof)
    threshold = rss * (1.0 + t**2 / dof)
    optimum = _Optimum(
        problem=problem,
        x=x,
        jacobian=solution.jac,
        rss=rss,
        dof=dof,
        t=t,
        threshold=threshold,
        sticking_deg=critical,
        at_sticking=rss_sticking < problem.rss(x),
        unbounded=min(problem.rss(_with_angle(x, search)), rss_sticking) <= threshold,
    )
    estimates = _constant_estimates(optimum) if model == "constant" else _law_estimates(optimum, (lower, upper))
    refined_rms = None
    if fitted.is_full:
        estimates, refined_rms = _mesh_check(optimum, estimates, model, (lower, upper))
    return FitResult(
        model=model,
        parameters=estimates,
        residual_rms=math.sqrt(rss / data.points),
        points=data.points,
        weighted=data.weighted,
        law=law_of(optimum.x_best),
        critical_deg=critical,
        evaluations=int(solution.nfev),
        theory=fitted,
        residual_rms_refined=refined_rms,
    )


def _reported(model: str, x: np.ndarray) -> dict[str, float]:
    """The reported values of a parameter vector: ζ_w; or ζ_w1, ζ_w2 = ζ_w1 + Δ, û_r = exp(ln û_r)."""
    if model == "constant":
        return {"zeta_w_deg": float(x[0])}
    return {"static_deg": float(x[0]), "dynamic_deg": float(x[0] + x[1]), "scale": math.exp(x[2])}


def _with_values(model: str, estimates: dict[str, Estimate]) -> np.ndarray:
    """Which entries of the parameter vector (ζ_w; or ζ_w1, Δ, ln û_r) belong to an estimate
    with a value (Δ to ζ_w2 = ζ_w1 + Δ).
    """
    names = ("zeta_w_deg",) if model == "constant" else ("static_deg", "dynamic_deg", "scale")
    return np.array([estimates[name].value is not None for name in names])


def _mesh_check(optimum: _Optimum, estimates: dict[str, Estimate], model: str, bounds):
    """The estimates with their mesh errors, and the RMS residual at twice the mesh level: the
    fit repeated at twice the level from the optimum (module docstring).
    """
    coarse = optimum.problem
    fine = _Problem(coarse.data, coarse.law_of, coarse.theory.refined())
    free = _with_values(model, estimates)
    if optimum.at_sticking or not free.any():  # nothing with a value to check
        return estimates, math.sqrt(fine.rss(optimum.x_best) / coarse.data.points)
    refit = _least_squares(fine, optimum.x, *bounds, free=free).x
    before, after = _reported(model, optimum.x), _reported(model, refit)
    checked = {
        name: replace(estimate, mesh_error=abs(after[name] - before[name])) if estimate.value is not None else estimate
        for name, estimate in estimates.items()
    }
    return checked, math.sqrt(fine.rss(refit) / coarse.data.points)


def _covariance(jacobian: np.ndarray, rss: float, dof: int) -> np.ndarray:
    return rss / dof * np.linalg.pinv(jacobian.T @ jacobian)


def _interval(value: float, variance: float, t: float) -> Estimate:
    half = t * math.sqrt(max(variance, 0.0))
    return Estimate(value, value - half, value + half, True)


def _sticking_estimate(optimum: _Optimum, name: str) -> Estimate:
    bound = _lowest_angle(optimum)
    if not optimum.problem.theory.is_full:
        why = "every larger angle gives sticking walls and the same no-slip profile"
    elif bound >= optimum.sticking_deg:
        why = (
            f"only sticking walls ({name} >= zeta_2 = {optimum.sticking_deg:g} deg) fit within the "
            "95 % profile threshold"
        )
    else:
        why = (
            f"the sum of squares at the largest angle searched "
            f"({optimum.sticking_deg - STICKING_MARGIN_DEG:g} deg) or with sticking walls "
            f"(zeta_2 = {optimum.sticking_deg:g} deg) is within the 95 % profile threshold"
        )
    return Estimate(None, bound, None, False, f"the data only bound {name} >= {bound:.4g} deg: {why}")


def _constant_estimates(optimum: _Optimum) -> dict[str, Estimate]:
    if optimum.unbounded:
        return {"zeta_w_deg": _sticking_estimate(optimum, "zeta_w")}
    variance = _covariance(optimum.jacobian, optimum.rss, optimum.dof)[0, 0]
    return {"zeta_w_deg": _interval(float(optimum.x[0]), variance, optimum.t)}


def _unbounded(low: float | None, note: str) -> Estimate:
    return Estimate(None, low, None, False, note)


def _law_estimates(optimum: _Optimum, bounds) -> dict[str, Estimate]:
    """Interval or bound of each law parameter (module docstring).  With the static angle not
    bounded above, ζ_w2 ≥ ζ_w1 is not either; the scale says nothing when the walls stick
    (depth-averaged theory, or sticking walls the best full-theory fit), else it is judged
    from the Jacobian.
    """
    if not optimum.unbounded:
        return _jacobian_estimates(optimum, bounds)
    static = _sticking_estimate(optimum, "zeta_w1")
    if optimum.at_sticking or not optimum.problem.theory.is_full:
        silent = "the walls stick, so the data carry no information on it"
        return {
            "static_deg": static,
            "dynamic_deg": _unbounded(static.ci_low, silent + " (zeta_w2 >= zeta_w1)"),
            "scale": _unbounded(None, silent),
        }
    return _jacobian_estimates(optimum, bounds) | {
        "static_deg": static,
        "dynamic_deg": _unbounded(static.ci_low, "zeta_w2 >= zeta_w1, which the data do not bound from above"),
    }


def _jacobian_estimates(optimum: _Optimum, bounds) -> dict[str, Estimate]:
    """The law's parameters from the Jacobian: intervals, or not identifiable (module docstring)."""
    jacobian, x, t = optimum.jacobian, optimum.x, optimum.t
    static, strengthening, log_scale = (float(v) for v in x)
    norms = np.linalg.norm(jacobian, axis=0)
    normalised = jacobian / np.where(norms > 0.0, norms, 1.0)
    _, singular, right = np.linalg.svd(normalised, full_matrices=False)
    undetermined = np.zeros(3, dtype=bool)
    for k, value in enumerate(singular):
        if value < RANK_TOLERANCE * singular[0] or norms[np.argmax(np.abs(right[k]))] == 0.0:
            undetermined |= np.abs(right[k]) > 0.3
    undetermined |= norms == 0.0
    cov = _covariance(jacobian, optimum.rss, optimum.dof)
    names = ("static_deg", "dynamic_deg", "scale")
    gradient = {
        "static_deg": np.array([1.0, 0.0, 0.0]),
        "dynamic_deg": np.array([1.0, 1.0, 0.0]),
        "scale": np.array([0.0, 0.0, 1.0]),
    }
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
            estimates[name] = Estimate(
                None,
                low,
                high,
                False,
                f"not determined by these data within its search range [{low:g}, {high:g}] (Jacobian rank deficient)",
            )
            continue
        estimate = _interval(values[name], float(gradient[name] @ cov @ gradient[name]), t)
        low, high = search[name] if name != "scale" else np.log(SCALE_BOUNDS)
        if estimate.ci_low <= low and estimate.ci_high >= high:
            estimates[name] = Estimate(
                None,
                search[name][0],
                search[name][1],
                False,
                f"the 95 % interval covers its whole search range [{search[name][0]:g}, {search[name][1]:g}]",
            )
            continue
        if name == "scale":
            estimate = Estimate(math.exp(estimate.value), math.exp(estimate.ci_low), math.exp(estimate.ci_high), True)
        estimates[name] = estimate
    return estimates
