r"""Steady depth-averaged flow between parallel walls: the boundary-value problem (4.17)–(4.21).

The scaled downslope velocity û(ŷ) solves

.. math::

    \varepsilon^2 \hat u'' = F(\hat u) = \frac{9}{\tan\zeta}\big(\mu_b(\hat u) - \tan\zeta\big)
    = K\,\frac{\hat u - 1}{\gamma + \hat u},
    \qquad K = \frac{9(\mu_2-\mu_1)\gamma}{(1+\gamma)\tan\zeta},

with no-slip walls (4.19), û(0) = û(1) = 0, or Coulomb walls (4.20)–(4.21),
ε û'(0) = S sgn(û_w) with S = 9 tan ζ_w / (2 tan ζ).  With the rate-strengthening wall law
of :mod:`chuteflow.physics.walls` in place of tan ζ_w the wall shear depends on the slip
velocity, S(û_w) = 9 μ_w(û_w) / (2 tan ζ); a constant ζ_w is the law with μ_w1 = μ_w2.

How it is solved
----------------
The ODE is autonomous and the solution is symmetric about ŷ = 1/2, so it has the first
integral ε² û'²/2 = ΔG(û) = G(û) − G(û_c), where û_c = 1 − δ is the centreline velocity
and G' = F has the closed form used in :meth:`_Slope.potential_drop`.  Writing
1 − û = δ cosh²σ maps the half channel onto 0 ≤ σ ≤ σ_w, with σ = 0 at the centre, and

.. math::

    \frac{1}{\varepsilon}\Big|\frac{d\hat y}{d\sigma}\Big|
    = g(\sigma) = \frac{2(\gamma + \hat u)}
      {\sqrt{2K\,[\gamma + \hat u - (1+\gamma)\,\varphi(x)\tanh^2\sigma]}},
    \quad x = \frac{\delta\sinh^2\sigma}{\gamma + \hat u},
    \quad \varphi(x) = \frac{x - \ln(1+x)}{x^2},

a smooth bounded integrand, even in the thin wall layers of ε → 0.  The whole
problem reduces to one scalar equation for λ = ln δ, the half-width condition
ε ∫₀^{σ_w} g dσ = 1/2, where the wall position σ_w follows from û_w = 0 (no slip) or from
the Coulomb condition ε û'(0) = S, i.e. 2ΔG(û_w) = S(û_w)².  All quantities are evaluated in
terms of λ, so δ may be far below the smallest double (ε = 0.001 needs δ ≈ e⁻⁹⁰⁰).

The wall equation has one root, found by bracketing, also with the wall law.  Write
ℓ = ln(1 − û_w) ∈ [λ, 0] (ℓ = λ: û_w = û_c; ℓ = 0: û_w = 0).  As ℓ grows, û_w falls; since
G' = F < 0 on [0, 1), ΔG(û_w) = G(û_w) − G(û_c) grows strictly from 0, while S(û_w) is
non-increasing because a rate-strengthening law has μ_w' ≥ 0 and û_w falls.  So the excess
2ΔG(û_w) − S(û_w)² is strictly increasing in ℓ, negative at ℓ = λ (−S(û_c)² < 0) and, unless
the wall sticks, positive at ℓ = 0; Brent's method on [λ, 0] finds its only root.

The sign functions of (4.17)–(4.21) are handled as the paper explains after Figure 3:
the right-hand side of (4.17) is negative for |û| ≤ 1, so û is concave and the wall
velocity cannot be negative.  The no-slip solution fixes the largest wall shear the
flow can carry, S*; when S ≥ S* (ζ_w ≥ ζ_w*) the walls stick and the solution is the
no-slip one with û_w = 0 exactly.  ζ_w* = atan(2 S* tan ζ / 9) is therefore computed
directly from the no-slip solution (:func:`critical_wall_friction_deg`).  A sticking wall
has û_w = 0, where the wall law gives its static value μ_w(0) = μ_w1: with the law the walls
stick exactly when S(0) = 9 μ_w1/(2 tan ζ) ≥ S*, i.e. μ_w1 ≥ tan ζ_w*, whatever μ_w2 and û_r.

The integrals use composite Gauss–Legendre quadrature; each solve is repeated with
twice as many panels, and the change in ū_f is the reported error estimate.
"""

import math
from dataclasses import dataclass, field

import numpy as np

from chuteflow.base.checks import check_aspect_ratio, require_in_range, require_within
from chuteflow.base.roots import brentq
from chuteflow.physics.bagnold import SURFACE_FACTOR, bagnold_shape
from chuteflow.physics.material import TABLE1, Material
from chuteflow.physics.walls import NO_SLIP, Wall

GAUSS_POINTS = 8
"""Gauss–Legendre points per quadrature panel."""

DEFAULT_TOLERANCE = 1e-10
"""Target for the quadrature error estimate of ū_f and ζ_w*."""

ROUNDOFF_FLOOR = 1e-14
"""Smallest error estimate reported: the root finders stop at about this level."""

STICKING_TOLERANCE = 1e-12
"""Walls whose Coulomb shear is within this relative distance below S* stick: ζ_w = ζ_w*
computed by this module, fed back in, must give the no-slip solution despite round-off."""

_NODES, _WEIGHTS = np.polynomial.legendre.leggauss(GAUSS_POINTS)
_INITIAL_PANELS = 16
_MAX_PANELS = 2**14
_LOG_DELTA_FLOOR = -1.0e12


class DepthAveragedConvergenceError(RuntimeError):
    """The quadrature did not reach its tolerance; the message lists the error history."""


@dataclass(frozen=True)
class _WallShear:
    """S(û_w) = 9 μ_w(û_w) / (2 tan ζ), the scaled wall shear ε dû/dŷ of (4.20)–(4.21).

    For a constant law μ_w = μ_w1 exactly (the strengthening term is 0.0), so the shear is
    bit for bit the constant Coulomb wall's 9 tan ζ_w / (2 tan ζ).
    """

    law: Wall
    tan_zeta: float

    def at(self, log_b: float) -> float:
        """S at the wall velocity û_w = 1 − e^{log_b}."""
        mu = self.law.unchecked_coefficient(-math.expm1(log_b))
        return 9.0 * mu / (2.0 * self.tan_zeta)

    @property
    def static(self) -> float:
        """S(0) = 9 μ_w1 / (2 tan ζ): the largest shear a sticking wall carries."""
        return self.at(0.0)

    @property
    def frictionless(self) -> bool:
        """μ_w ≡ 0 (ζ_w1 = ζ_w2 = 0): the inviscid û ≡ 1 is exact."""
        return self.law.dynamic_deg == 0.0


def _log1p_minus_x_over_x2(x: np.ndarray) -> np.ndarray:
    """φ(x) = (x − ln(1 + x))/x² for x ≥ 0, accurate as x → 0 (φ(0) = 1/2): below x = 0.05 its
    series, evaluated on those entries only.
    """
    x = np.asarray(x, dtype=float)
    small = x < 0.05
    phi = np.empty_like(x)
    large = x[~small]
    phi[~small] = (large - np.log1p(large)) / large**2
    xs = x[small]
    series = np.full_like(xs, 1.0 / 16.0)
    for k in range(13, 0, -1):  # φ(x) = Σ_{k≥0} (−x)^k / (k + 2)
        series = 1.0 / (k + 2) - xs * series
    phi[small] = 0.5 - xs * series
    return phi


def _log1p_minus_x_over_x2_scalar(x: float) -> float:
    """:func:`_log1p_minus_x_over_x2` of one number, with the same operations in plain floats
    (the wall condition's root finder calls it thousands of times per solve).
    """
    if x < 0.05:
        series = 0.0
        for k in range(14, 0, -1):
            series = 1.0 / (k + 2) - x * series
        return 0.5 - x * series
    return (x - math.log1p(x)) / x**2


def _cosh_and_sinh_squared(sigma: np.ndarray, log_delta: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(δ cosh²σ, δ sinh²σ, tanh σ) at σ ≥ 0 for δ = e^{log_delta}, finite for any δ: with
    e = e^{−2σ}, δ cosh²σ = r (1 + e)² and δ sinh²σ = r (1 − e)², r = δ e^{2σ}/4 ≤ 1 where
    δ cosh²σ = 1 − û ≤ 1, so one exponential of the sum serves both.
    """
    e = np.exp(-2.0 * sigma)
    r = np.exp(2.0 * sigma + (log_delta - 2.0 * math.log(2.0)))
    plus, minus = 1.0 + e, 1.0 - e
    return r * plus * plus, r * minus * minus, minus / plus


def _acosh_of_exp(log_c: float) -> float:
    """acosh(e^L) for L ≥ 0 without overflow."""
    return log_c + math.log1p(math.sqrt(-math.expm1(-2.0 * log_c)))


@dataclass(frozen=True)
class _Slope:
    """Coefficients of (4.17) at one slope angle."""

    gamma: float
    K: float

    @classmethod
    def at(cls, slope_deg: float, material: Material) -> "_Slope":
        gamma = material.gamma(slope_deg)
        tan_zeta = math.tan(math.radians(slope_deg))
        K = 9.0 * (material.mu2 - material.mu1) * gamma / ((1.0 + gamma) * tan_zeta)
        return cls(gamma=gamma, K=K)

    def deficit_and_dy_dsigma(self, sigma: np.ndarray, log_delta: float) -> tuple[np.ndarray, np.ndarray]:
        """(1 − û, g(σ) = |dŷ/dσ|/ε) of the module docstring at σ."""
        b, delta_sinh2, tanh = _cosh_and_sinh_squared(sigma, log_delta)  # b = 1 − û
        gamma_u = self.gamma + (1.0 - b)
        x = delta_sinh2 / gamma_u
        bracket = gamma_u - (1.0 + self.gamma) * _log1p_minus_x_over_x2(x) * tanh * tanh
        return b, 2.0 * gamma_u / np.sqrt(2.0 * self.K * bracket)

    def potential_drop(self, log_b: float, log_delta: float) -> float:
        """ΔG = G(û) − G(û_c) = ε²û'²/2 at a point where 1 − û = e^{log_b} ≥ δ = e^{log_delta}."""
        b = math.exp(log_b)
        u = 1.0 - b
        x = -math.expm1(log_delta - log_b) * b / (self.gamma + u)  # (û_c − û)/(γ + û)
        return self.K * x * (b - (1.0 + self.gamma) * x * _log1p_minus_x_over_x2_scalar(x))


def _panel_edges(sigma_w: float, panels: int) -> np.ndarray:
    """Panel edges on [0, σ_w]: equal panels in a centre, a middle and a wall segment.

    The segment ends move continuously with σ_w, so the quadrature is a smooth function
    of ln δ and the root finder sees no jumps.  Each segment's edges are those of
    ``np.linspace`` (start + k·step, the end exactly), the three computed at once.
    """
    centre = min(4.0, sigma_w / 3.0)
    wall = max(sigma_w - 4.0, 2.0 * sigma_w / 3.0)
    starts, ends = np.array([0.0, centre, wall]), np.array([centre, wall, sigma_w])
    edges = np.arange(panels + 1.0) * ((ends - starts) / panels)[:, None] + starts[:, None]
    edges[:, -1] = ends
    return np.append(edges[:, :-1], sigma_w)


def _nodes_and_weights(edges: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    half = 0.5 * np.diff(edges)[:, None]
    mid = 0.5 * (edges[1:] + edges[:-1])[:, None]
    return (mid + half * _NODES).ravel(), (half * _WEIGHTS).ravel()


@dataclass(frozen=True)
class _HalfChannel:
    """One candidate solution: centreline deficit δ = e^λ and wall position σ_w."""

    slope: _Slope
    log_delta: float
    sigma_w: float
    panels: int

    def integrals(self) -> tuple[float, float]:
        """(∫ g dσ, ∫ (1 − û) g dσ) over the half channel."""
        sigma, weight = _nodes_and_weights(_panel_edges(self.sigma_w, self.panels))
        deficit, g = self.slope.deficit_and_dy_dsigma(sigma, self.log_delta)
        g = g * weight
        return float(g.sum()), float((deficit * g).sum())


def _wall_position(slope: _Slope, log_delta: float, shear: _WallShear | None) -> tuple[float, float]:
    """(ln(1 − û_w), σ_w) for no-slip (``shear=None``) or the wall shear S(û_w).

    Solves 2ΔG(û_w) = S(û_w)², monotone in ln(1 − û_w) (module docstring).
    """
    if shear is None:
        log_b_wall = 0.0
    else:

        def excess(log_b: float) -> float:
            return 2.0 * slope.potential_drop(log_b, log_delta) - shear.at(log_b) ** 2

        if excess(0.0) <= 0.0:  # even û_w = 0 carries less than S: the wall sticks
            log_b_wall = 0.0
        else:
            log_b_wall = brentq(excess, log_delta, 0.0, xtol=1e-15, rtol=1e-15)
    return log_b_wall, _acosh_of_exp(0.5 * (log_b_wall - log_delta))


def _solve_log_delta(slope: _Slope, eps: float, shear: _WallShear | None, panels: int, upper: float) -> float:
    """The λ = ln δ for which the half channel is 1/2 wide: ε ∫₀^{σ_w} g dσ = 1/2."""

    def misfit(log_delta: float) -> float:
        sigma_w = _wall_position(slope, log_delta, shear)[1]
        width = _HalfChannel(slope, log_delta, sigma_w, panels).integrals()[0]
        return eps * width - 0.5

    lower = min(-1.0, 2.0 * upper)
    while misfit(lower) < 0.0:
        if lower < _LOG_DELTA_FLOOR:
            raise DepthAveragedConvergenceError(
                f"no centreline velocity found for eps = {eps:g}: ln(1 - u_c) < {lower:g}"
            )
        lower *= 2.0
    upper_misfit = misfit(upper)
    if 0.0 < upper_misfit <= ROUNDOFF_FLOOR:  # the root is at the bracket end, up to round-off
        return upper
    if upper_misfit > 0.0:
        raise DepthAveragedConvergenceError(f"half-width bracket failed for eps = {eps:g} at ln(1 - u_c) = {upper:g}")
    return brentq(misfit, lower, upper, xtol=1e-13, rtol=1e-15, maxiter=200)


@dataclass(frozen=True)
class _Solve:
    """A converged solve at one quadrature resolution."""

    log_delta: float
    log_b_wall: float
    sigma_w: float
    panels: int
    u_f: float
    critical_shear: float
    width_error: float


def _solve_at(slope: _Slope, eps: float, shear: _WallShear | None, panels: int) -> _Solve:
    no_slip_log_delta = _solve_log_delta(slope, eps, None, panels, upper=0.0)
    critical_shear = math.sqrt(2.0 * slope.potential_drop(0.0, no_slip_log_delta))
    if shear is None or shear.static >= critical_shear * (1.0 - STICKING_TOLERANCE):
        log_delta = no_slip_log_delta
        log_b_wall, sigma_w = _wall_position(slope, log_delta, None)
    else:
        log_delta = _solve_log_delta(slope, eps, shear, panels, upper=no_slip_log_delta)
        log_b_wall, sigma_w = _wall_position(slope, log_delta, shear)
    width, deficit = _HalfChannel(slope, log_delta, sigma_w, panels).integrals()
    return _Solve(
        log_delta=log_delta,
        log_b_wall=log_b_wall,
        sigma_w=sigma_w,
        panels=panels,
        u_f=1.0 - deficit / width,
        critical_shear=critical_shear,
        width_error=abs(2.0 * eps * width - 1.0),
    )


@dataclass(frozen=True)
class DepthAveragedSolution:
    """Solution of (4.17) with no-slip (4.19) or Coulomb-slip (4.20)–(4.21) walls.

    Velocities are scaled with ū₀ (4.8) and ŷ = y/W (4.16).
    """

    eps: float
    """ε = h₀/W, the channel aspect ratio."""
    slope_deg: float
    """ζ [deg], the slope angle."""
    wall: Wall
    """The sidewalls: no-slip (4.19), Coulomb (4.20)–(4.21), or the wall law μ_w(û_w) in place of
    tan ζ_w there."""
    u_f: float
    """û_f, the mean velocity (5.5) scaled with ū₀."""
    u_centre: float
    """û(1/2), the centreline velocity."""
    u_wall: float
    """û_w = û(0) = û(1), the wall slip velocity (0 when the walls stick)."""
    wall_condition: str
    """``"slip"`` or ``"no-slip"``: the condition the solution has at the walls."""
    zeta_w_star_deg: float
    """ζ_w* [deg], the critical wall-friction angle above which the walls stick."""
    error_estimate: float
    """Error estimate of û_f (and of S*): the change on doubling the panels, at least
    :data:`ROUNDOFF_FLOOR`."""
    panels: int
    """Gauss–Legendre panels per segment of the converged quadrature."""
    error_history: tuple[float, ...]
    """Error estimates of the successive panel doublings."""
    material: Material = field(default=TABLE1, repr=False)
    _log_delta: float = field(default=-math.inf, repr=False)
    _sigma_w: float = field(default=0.0, repr=False)

    def velocity(self, y_hat, z_hat) -> np.ndarray:
        """û(ŷ, ẑ) = û(ŷ) f(ẑ), the Bagnold reconstruction (5.1), at points (ŷ, ẑ) (broadcast)."""
        y, z = np.broadcast_arrays(np.asarray(y_hat, dtype=float), np.asarray(z_hat, dtype=float))
        return self.depth_averaged_velocity(y) * bagnold_shape(z)

    def surface_velocity(self, y_hat) -> np.ndarray:
        """û_s(ŷ) = f(1) û(ŷ) = (5/3) û(ŷ), the surface velocity (5.9)."""
        return SURFACE_FACTOR * self.depth_averaged_velocity(y_hat)

    def width_averaged_velocity(self, z_hat) -> np.ndarray:
        """û_w(ẑ) = f(ẑ) ∫₀¹ û dŷ = û_f f(ẑ), the width average (5.4)."""
        return self.u_f * bagnold_shape(z_hat)

    def depth_averaged_velocity(self, y_hat) -> np.ndarray:
        """û(ŷ), the solution of (4.17), at the points ``y_hat`` in [0, 1]."""
        y = require_within("y_hat", y_hat, 0.0, 1.0)
        if self._log_delta == -math.inf:  # frictionless walls: û ≡ 1
            return np.ones_like(y)
        slope = _Slope.at(self.slope_deg, self.material)
        edges = _panel_edges(self._sigma_w, self.panels)
        nodes, weights = _nodes_and_weights(edges)
        per_panel = (slope.deficit_and_dy_dsigma(nodes, self._log_delta)[1] * weights).reshape(-1, GAUSS_POINTS)
        cumulative = np.concatenate([[0.0], np.cumsum(per_panel.sum(axis=1))])
        half_width = cumulative[-1]
        distance = np.minimum(y, 1.0 - y).ravel()  # from the nearer wall
        targets = np.clip(half_width - distance / self.eps, 0.0, half_width)  # ∫₀^σ g dσ at each point
        k = np.minimum(np.searchsorted(cumulative, targets, side="right") - 1, len(edges) - 2)
        whole = np.diff(cumulative)[k]
        sigma = _invert_in_panels(slope, self._log_delta, edges[k], edges[k + 1], targets - cumulative[k], whole)
        u = np.maximum(1.0 - _cosh_and_sinh_squared(sigma, self._log_delta)[0], 0.0)
        u[distance == 0.0] = self.u_wall  # exactly: 1 − δ cosh²σ_w is û_w only to round-off (±2e-16)
        return u.reshape(y.shape)


def _invert_in_panels(slope: _Slope, log_delta: float, lo, hi, gap, whole, tolerance: float = 1e-14) -> np.ndarray:
    """The σ in [lo, hi] (a quadrature panel each, ``whole`` its ∫ g dσ) with ∫_lo^σ g dσ = gap,
    for all points at once.

    The integral is the panel's Gauss–Legendre rule on [lo, σ], as for the half-width, so σ is
    the quadrature's own inverse.  It grows strictly with σ (g > 0); Newton's method on it (its
    derivative is g(σ)) from the linear interpolate, kept inside the shrinking bracket by
    bisection wherever a step would leave it, converges in a few iterations for all points
    together.  A point with gap ≤ 0 is at lo, one with gap ≥ ``whole`` at hi.  Raises
    :class:`DepthAveragedConvergenceError` with the largest residual of each iteration if the
    steps have not fallen below ``tolerance`` (relative to max(1, σ)) after 100 iterations.
    """
    sigma = np.where(gap <= 0.0, lo, hi).astype(float)
    free = np.flatnonzero((gap > 0.0) & (gap < whole))
    lo, hi, gap = lo[free], hi[free], gap[free]
    lower, upper = lo.copy(), hi.copy()
    root = lo + (hi - lo) * gap / whole[free]
    history = []
    for _ in range(100):
        half = 0.5 * (root - lo)
        nodes = (lo + half)[:, None] + half[:, None] * _NODES
        residual = (slope.deficit_and_dy_dsigma(nodes, log_delta)[1] * _WEIGHTS).sum(axis=1) * half - gap
        history.append(float(np.max(np.abs(residual), initial=0.0)))
        lower = np.where(residual <= 0.0, root, lower)
        upper = np.where(residual >= 0.0, root, upper)
        newton = root - residual / slope.deficit_and_dy_dsigma(root, log_delta)[1]
        step = np.where((newton > lower) & (newton < upper), newton, 0.5 * (lower + upper)) - root
        root = root + step
        if np.all(np.abs(step) <= tolerance * np.maximum(1.0, np.abs(root))):
            sigma[free] = root
            return sigma
    raise DepthAveragedConvergenceError(f"profile inversion did not converge; largest residual by iteration: {history}")


def _case(eps, slope_deg, wall: Wall, material: Material):
    """Checked (ε, ζ, wall), the coefficients of (4.17) and the wall shear S(û_w) (``None`` for
    no-slip walls).
    """
    eps = check_aspect_ratio(eps)
    slope_deg = material.check_slope(slope_deg)
    if not isinstance(wall, Wall):
        raise ValueError(f"wall = {wall!r} is not a chuteflow.physics.walls.Wall (Wall.of reads the usual forms)")
    shear = None if wall.is_no_slip else _WallShear(wall, math.tan(math.radians(slope_deg)))
    return eps, slope_deg, _Slope.at(slope_deg, material), shear


def solve_depth_averaged(
    eps: float,
    slope_deg: float,
    wall: Wall = NO_SLIP,
    *,
    material: Material = TABLE1,
    tolerance: float = DEFAULT_TOLERANCE,
) -> DepthAveragedSolution:
    """Solve (4.17)–(4.21) for aspect ratio ε, slope ζ and the sidewall ``wall``.

    A Coulomb wall (:meth:`Wall.coulomb`) gives (4.20)–(4.21) with tan ζ_w; a rate-strengthening
    law puts μ_w(û_w) in its place.  Raises ``ValueError`` for ε ≤ 0, ζ outside (ζ₁, ζ₂), or
    non-finite input, and :class:`DepthAveragedConvergenceError` if the quadrature error
    estimate does not fall below ``tolerance``.
    """
    eps, slope_deg, slope, shear = _case(eps, slope_deg, wall, material)
    tolerance = require_in_range("tolerance", tolerance, 0.0, 1.0)

    if shear is not None and shear.frictionless:  # the inviscid solution û ≡ 1 is exact
        no_slip = _converged(slope, eps, None, tolerance)
        return DepthAveragedSolution(
            eps=eps,
            slope_deg=slope_deg,
            wall=wall,
            u_f=1.0,
            u_centre=1.0,
            u_wall=1.0,
            wall_condition="slip",
            zeta_w_star_deg=_critical_angle_deg(slope_deg, no_slip[0].critical_shear),
            error_estimate=no_slip[1][-1],
            panels=no_slip[0].panels,
            error_history=no_slip[1],
            material=material,
        )

    result, history = _converged(slope, eps, shear, tolerance)
    sticks = result.log_b_wall == 0.0
    return DepthAveragedSolution(
        eps=eps,
        slope_deg=slope_deg,
        wall=wall,
        u_f=result.u_f,
        u_centre=-math.expm1(result.log_delta),
        u_wall=0.0 if sticks else -math.expm1(result.log_b_wall),
        wall_condition="no-slip" if sticks else "slip",
        zeta_w_star_deg=_critical_angle_deg(slope_deg, result.critical_shear),
        error_estimate=history[-1],
        panels=result.panels,
        error_history=history,
        material=material,
        _log_delta=result.log_delta,
        _sigma_w=result.sigma_w,
    )


def _critical_angle_deg(slope_deg: float, critical_shear: float) -> float:
    return math.degrees(math.atan(2.0 * critical_shear * math.tan(math.radians(slope_deg)) / 9.0))


def _converged(
    slope: _Slope, eps: float, shear: _WallShear | None, tolerance: float
) -> tuple[_Solve, tuple[float, ...]]:
    """Double the panels until ū_f and S* change by less than ``tolerance``."""
    history: list[float] = []
    coarse = _solve_at(slope, eps, shear, _INITIAL_PANELS)
    panels = _INITIAL_PANELS
    while panels < _MAX_PANELS:
        panels *= 2
        fine = _solve_at(slope, eps, shear, panels)
        change = max(
            abs(fine.u_f - coarse.u_f),
            abs(fine.critical_shear - coarse.critical_shear),
            fine.width_error,
            ROUNDOFF_FLOOR,
        )
        history.append(change)
        if change < tolerance:
            return fine, tuple(history)
        coarse = fine
    raise DepthAveragedConvergenceError(
        f"depth-averaged quadrature did not converge for eps = {eps:g}: "
        f"error estimates on doubling the panels were {history}"
    )


def critical_wall_friction_deg(
    eps: float, slope_deg: float, *, material: Material = TABLE1, tolerance: float = DEFAULT_TOLERANCE
) -> tuple[float, float]:
    """ζ_w*(ε, ζ) [deg] and its error estimate [deg], from the no-slip solution directly.

    ζ_w* = atan(2 S* tan ζ / 9), where S* = ε dû/dŷ(0) is the wall shear of the no-slip
    solution (4.19): walls with ζ_w ≥ ζ_w* stick, walls with ζ_w < ζ_w* slip (§4, Figure 4);
    with a wall law the static angle decides, ζ_w1 ≥ ζ_w* (module docstring).
    """
    eps, slope_deg, slope, _ = _case(eps, slope_deg, NO_SLIP, material)
    result, history = _converged(slope, eps, None, tolerance)
    angle = _critical_angle_deg(slope_deg, result.critical_shear)
    # history bounds the change of S*; dζ_w*/dS* = (2 tan ζ / 9) cos² ζ_w*
    per_unit_shear = 2.0 * math.tan(math.radians(slope_deg)) / 9.0 * math.cos(math.radians(angle)) ** 2
    return angle, math.degrees(per_unit_shear * history[-1])


def quadrature_refinement(
    eps: float,
    slope_deg: float,
    wall: Wall = NO_SLIP,
    *,
    panels: tuple[int, ...] = (1, 2, 4, 8, 16, 32),
    material: Material = TABLE1,
) -> list[dict[str, float]]:
    """û_f and ζ_w* solved at each quadrature resolution in ``panels``: the convergence evidence.

    Each row holds ``panels`` (per segment, three segments of ``GAUSS_POINTS`` points each),
    ``u_f`` and ``zeta_w_star_deg``.
    """
    eps, slope_deg, slope, shear = _case(eps, slope_deg, wall, material)
    rows = []
    for count in panels:
        result = _solve_at(slope, eps, shear, count)
        rows.append(
            {
                "panels": count,
                "u_f": 1.0 if shear is not None and shear.frictionless else result.u_f,
                "zeta_w_star_deg": _critical_angle_deg(slope_deg, result.critical_shear),
            }
        )
    return rows
