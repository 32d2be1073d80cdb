r"""Steady uniform channel flow under the full μ(I)-rheology (§6, eqs 6.24–6.30, figures 6–8).

The scaled problem on the cross-section 0 < ŷ < 1, 0 < ẑ < 1 is

.. math::

    \varepsilon^2 \partial_{\hat y}(\hat\eta\, \partial_{\hat y}\hat u)
    + \partial_{\hat z}(\hat\eta\, \partial_{\hat z}\hat u) = -\tan\zeta, \qquad
    \hat\eta = \frac{\mu(I)(1 - \hat z)}{q}, \quad
    q = (\varepsilon^2 \hat u_{\hat y}^2 + \hat u_{\hat z}^2)^{1/2}, \quad
    I = \frac{2 I_0 q}{5\gamma\sqrt{1 - \hat z}},

with û = 0 at the base (6.27), a traction-free surface, and either no-slip (6.28) or Coulomb
slip (6.29)–(6.30) walls. I₀ cancels: μ = μ₁ + (μ₂ − μ₁) q/(a + q), a(ẑ) = (5γ/2)√(1 − ẑ).

**Reformulation.** With Y = ŷ/ε the operator is div(η∇û) in (Y, ẑ) and q = |∇û|; by symmetry
only the half channel 0 < Y < 1/(2ε) is solved (natural condition on Y = 1/(2ε)). The PDE is
the Euler–Lagrange equation of the strictly convex energy

    E(u) = ∫ Ψ(ẑ, |∇u|) − tan ζ u dY dẑ + ∫_{Y=0} μ_w (1 − ẑ) |u| dẑ,
    Ψ(ẑ, q) = (1 − ẑ)[μ₂ q − (μ₂ − μ₁) a ln(1 + q/a)],  ∂Ψ/∂q = (1 − ẑ) μ(q),

and the wall integral is the weak form of (6.29): η ∂ₙu = −sgn(u) μ_w (1 − ẑ), where
μ_w = tan ζ_w (so a wall sticks wherever the bulk cannot supply μ_w(1 − ẑ)).  With the
rate-strengthening law of :class:`chuteflow.physics.walls.Wall`, μ_w(|û|) applies
pointwise along the wall, û in units of ū₀ as the law's scale: μ_w |u| becomes Φ(|u|) =
∫₀^|u| μ_w, convex because μ_w' ≥ 0, so E stays convex and the same Newton method applies.

**Regularisation.** Ψ grows like μ₁(1 − ẑ)|∇u| at small strain rate (a yield stress), and |u|
on the wall is not differentiable. Both are smoothed with one parameter r (dimensionless, in
units of ū₀/h₀): q is replaced by q_r = √(q² + r²) in Ψ (hence in η and I), and |u| by
√(u² + r²) on the wall (velocity unit ū₀). The degeneracy at ẑ = 1 (η → 0) is not
regularised: quadrature points lie inside the cells, where 1 − ẑ > 0. E is minimised by
Newton's method with Armijo backtracking for r = 1, 10⁻¹, … down to ``regularisation``,
each stage starting from the previous one, on the coarsest mesh; a finer mesh starts from
the coarser solution, and a further r on the same mesh from the solution at the nearest r
(:class:`CaseSolver`). Where the full Newton step is rejected the
p⊗p part of the Hessian is damped towards the lagged-viscosity (Kačanov) matrix η𝟙 and
restored as steps are accepted (:mod:`chuteflow.steady.full_rheology.fem`).

**Discretisation.** Q2 elements on a tensor-product mesh with ``2·resolution`` cells in depth
(graded towards base and surface) and ``m·resolution`` cells across the half channel (graded
quadratically into the wall, then growing exponentially when 1/(2ε) > 1; m = 1 + ⌈ln(1/2ε)⌉).
:func:`convergence_study` measures the error in û_f over resolution, and
:func:`solve_with_error_estimate` adds the regularisation error (what ``chuteflow full`` reports).
"""

import math
from collections.abc import Mapping
from dataclasses import dataclass, field

import numpy as np

from chuteflow.base.checks import check_aspect_ratio, require_in_range, require_within
from chuteflow.physics.material import TABLE1, Material
from chuteflow.physics.walls import NO_SLIP, Wall
from chuteflow.steady.full_rheology.fem import (
    CrossSection,
    InitialGuess,
    NewtonConvergenceError,
    ProgressCallback,
    SectionSolve,
    SectionSolver,
    TensorField,
)

DEFAULT_RESOLUTION = 8
"""Mesh level of :func:`solve_full_rheology`: 16 cells in depth."""
DEFAULT_REGULARISATION = 1e-4
"""Final r of the strain-rate and wall-slip regularisation (units ū₀/h₀ and ū₀)."""

__all__ = [
    "CaseSolver",
    "ConvergenceLevel",
    "ConvergenceStudy",
    "DimensionalSolution",
    "EstimatedSolution",
    "FullRheologySolution",
    "NewtonConvergenceError",
    "SAFETY_FACTOR",
    "convergence_study",
    "regularisation_error",
    "solve_dimensional",
    "solve_full_rheology",
    "solve_with_error_estimate",
]


@dataclass(frozen=True)
class FullRheologySolution:
    """Scaled downslope velocity û(ŷ, ẑ) of (6.24)–(6.30) and summary numbers."""

    eps: float
    """ε = h₀/W, the channel aspect ratio."""
    slope_deg: float
    """ζ [deg], the chute inclination."""
    wall: Wall
    """The sidewalls: no-slip (6.28), Coulomb (6.29)–(6.30), or the wall law μ_w(|û|)."""
    u_f: float
    """Mean velocity (5.5) scaled with ū₀: ∫∫ û dŷ dẑ over the unit cross-section."""
    u_surface_centre: float
    """û(1/2, 1)."""
    u_wall_surface: float
    """û(0, 1), the slip velocity at the top of the wall (0 for no-slip)."""
    dofs: int
    elements: int
    newton_iterations: int
    """Newton iterations of this solve alone (not those of the solve it started from)."""
    seconds: float
    """Wall time of this solve alone."""
    regularisation: float
    """Final regularisation r."""
    residual_history: tuple[float, ...]
    """‖∂E/∂u‖/‖load‖ at every Newton iterate of this solve, all continuation stages in order."""
    resolution: int
    """Mesh level."""
    assembly_seconds: float = 0.0
    linear_solve_seconds: float = 0.0
    line_search_seconds: float = 0.0
    full_width: bool = False
    """True if the whole channel was solved instead of the half with symmetry."""
    _field: TensorField | None = field(default=None, repr=False, compare=False)

    def _Y(self, y_hat):
        y_hat = require_within("y_hat", y_hat, 0.0, 1.0)
        return (y_hat if self.full_width else np.minimum(y_hat, 1.0 - y_hat)) / self.eps

    def velocity(self, y_hat, z_hat) -> np.ndarray:
        """û at points (ŷ, ẑ) in [0, 1]², broadcast; ŷ > 1/2 by symmetry unless full width."""
        return self._field(self._Y(y_hat), require_within("z_hat", z_hat, 0.0, 1.0))

    def depth_averaged_velocity(self, y_hat) -> np.ndarray:
        """∫₀¹ û dẑ at ŷ (figure 7)."""
        return self._field.integral_over_z(self._Y(y_hat))

    def surface_velocity(self, y_hat) -> np.ndarray:
        """û_s(ŷ) = û(ŷ, 1), the computed surface velocity (Figures 10–11)."""
        return self.velocity(y_hat, 1.0)

    def width_averaged_velocity(self, z_hat) -> np.ndarray:
        """û_w(ẑ) = ∫₀¹ û dŷ, (5.4) scaled with (6.23) (figure 8)."""
        extent = self._field.y_nodes[-1]
        return self._field.integral_over_y(require_within("z_hat", z_hat, 0.0, 1.0)) / extent


def _check_inputs(eps, slope_deg, wall: Wall, material: Material):
    if not isinstance(wall, Wall):
        raise ValueError(f"wall = {wall!r} is not a chuteflow.physics.walls.Wall (Wall.of reads the usual forms)")
    return check_aspect_ratio(eps), material.check_slope(slope_deg), wall


def _check_numerics(resolution, regularisation):
    level = require_in_range("resolution", resolution, 1, 4096, low_open=False)
    if level != int(level):
        raise ValueError(f"resolution = {resolution!r} must be an integer mesh level")
    r = require_in_range("regularisation", regularisation, 0.0, 1.0, high_open=False)
    return int(level), r


def wall_friction(wall: Wall, material: Material) -> float | None:
    """μ_w1 = tan ζ_w1 of the walls' static friction (6.29), or ``None``: solved as no-slip walls (6.28).

    Those are no-slip walls, and walls with μ_w ≥ μ₂.  The bulk's stress ratio is below μ₂,
    so such a wall can never carry more than μ₂p, and a Coulomb wall with μ_w ≥ μ₂ and the
    no-slip wall have the same continuum limit.  Neither sticks near the free surface in that
    limit: there μ(I) → μ₂, and the no-slip solution carries the jump to the slip velocity in a
    shear layer of vanishing width at the wall.  Checked numerically (eps = 0.1 at 26° and the
    Figure 11 channel at 28°, levels 4–32, r = 1e-2–1e-5): Coulomb solves at 30°–45° differ
    from the no-slip ones by O(h) in L2 over the section and of the surface velocity, and by
    ≤ 1e-5 in û_f at level 32; their slip is confined to the top cell, independent of r, and
    vanishes on refinement.  Only the value at the corner node itself, û(0, 1), changes at
    ζ₂ (from the slip just off the wall, ≈ 0.65, to 0), not the solution.
    """
    return None if wall.mu_static >= material.mu2 else wall.mu_static


def scaled_section(eps, slope_deg, wall: Wall, material: Material, *, full_width=False):
    """The scaled problem (6.24)–(6.30) in stretched coordinates (Y = ŷ/ε, ẑ).

    A Coulomb wall is the law with equal angles, exactly; a law's static coefficient decides
    sticking as in :func:`wall_friction`, and its scale is in units of ū₀, the velocity unit of
    the scaled problem.
    """
    mu_w = wall_friction(wall, material)
    law = {}
    if mu_w is not None and not wall.is_constant:
        law = {"mu_w_dynamic": wall.mu_dynamic, "wall_velocity_scale": wall.scale}
    return CrossSection(
        width=(1.0 if full_width else 0.5) / eps,
        depth=1.0,
        tan_zeta=math.tan(math.radians(slope_deg)),
        mu1=material.mu1,
        mu2=material.mu2,
        a_coeff=2.5 * material.gamma(slope_deg),
        gamma=material.gamma(slope_deg),
        mu_w=mu_w,
        symmetric=not full_width,
        **law,
    )


class CaseSolver:
    """Solutions of one case (ε, ζ, ζ_w) by (mesh level, r), each solved once.

    Every solve starts from the nearest one already solved (see
    :class:`~chuteflow.steady.full_rheology.fem.SectionSolver`) and reports only its own Newton
    iterations and seconds, so a study that asks for several (level, r) pairs does each once.
    ``start``, a solution of the same channel (ε, full width or not) with other wall friction
    or slope, is where the first solve starts instead (a warm start for fits that solve many
    nearby cases; the result agrees with a cold solve to the Newton tolerance).
    """

    def __init__(
        self,
        eps,
        slope_deg,
        wall: Wall = NO_SLIP,
        *,
        material: Material = TABLE1,
        full_width: bool = False,
        max_newton_iterations: int = 100,
        progress: ProgressCallback | None = None,
        start: "FullRheologySolution | None" = None,
    ):
        self.eps, self.slope_deg, self.wall = _check_inputs(eps, slope_deg, wall, material)
        self.full_width = full_width
        self.section = scaled_section(self.eps, self.slope_deg, self.wall, material, full_width=full_width)
        initial = None
        if start is not None:
            if start.eps != self.eps or start.full_width != full_width:
                raise ValueError(
                    f"start = solution at eps = {start.eps:g} (full_width = {start.full_width}) "
                    f"is not on this domain, eps = {self.eps:g} (full_width = {full_width})"
                )
            initial = InitialGuess(start._field, start.regularisation)
        self._solver = SectionSolver(
            self.section, max_newton_iterations=max_newton_iterations, progress=progress, initial=initial
        )
        self._solutions: dict[tuple[int, float], FullRheologySolution] = {}

    def solve(
        self, resolution: int = DEFAULT_RESOLUTION, regularisation: float = DEFAULT_REGULARISATION
    ) -> FullRheologySolution:
        """The solution at mesh level ``resolution`` and final regularisation ``regularisation``."""
        level, r = _check_numerics(resolution, regularisation)
        self._solver.solve(level, r)
        return self._solution(self._solver.solves[(level, r)])

    @property
    def solved(self) -> tuple[FullRheologySolution, ...]:
        """Every solve so far (including nested starting levels), in the order solved."""
        return tuple(self._solution(solve) for solve in self._solver.solves.values())

    def _solution(self, solve: SectionSolve) -> FullRheologySolution:
        key = (solve.level, solve.regularisation)
        if key not in self._solutions:
            width, grid, report = self.section.width, solve.field, solve.report
            self._solutions[key] = FullRheologySolution(
                eps=self.eps,
                slope_deg=self.slope_deg,
                wall=self.wall,
                u_f=grid.integral() / width,
                u_surface_centre=float(grid(0.5 / self.eps, 1.0)),
                u_wall_surface=float(grid(0.0, 1.0)),
                dofs=int(solve.u.size),
                elements=(grid.y_nodes.size - 1) * (grid.z_nodes.size - 1),
                newton_iterations=report.iterations,
                seconds=solve.seconds,
                regularisation=solve.regularisation,
                residual_history=report.residual_history,
                resolution=solve.level,
                assembly_seconds=report.assembly_seconds,
                linear_solve_seconds=report.solve_seconds,
                line_search_seconds=report.energy_seconds,
                full_width=self.full_width,
                _field=grid,
            )
        return self._solutions[key]


def solve_full_rheology(
    eps,
    slope_deg,
    wall: Wall = NO_SLIP,
    *,
    material: Material = TABLE1,
    resolution: int = DEFAULT_RESOLUTION,
    regularisation: float = DEFAULT_REGULARISATION,
    full_width: bool = False,
    max_newton_iterations: int = 100,
    start: FullRheologySolution | None = None,
) -> FullRheologySolution:
    """Solve (6.24)–(6.30) for aspect ratio ``eps``, slope ``slope_deg`` and the sidewall ``wall``.

    A no-slip wall gives (6.28), a Coulomb wall slip (6.29)–(6.30), a law the rate-strengthening
    wall μ_w(|û|).
    ``resolution`` is the mesh level (16 cells in depth at the default 8); ``regularisation``
    the final r (see the module docstring). ``full_width=True`` solves the whole channel
    instead of using the symmetry about ŷ = 1/2. Levels above 4 start from the solution at
    half the level (solved first; its work is not counted in the result), unless ``start``, a
    solution of the same channel with other wall friction, is given: Newton then starts from
    it (:class:`CaseSolver`). Raises
    ``ValueError`` for bad input and :class:`NewtonConvergenceError` (a ``RuntimeError``) with
    the residual history if a Newton stage needs more than ``max_newton_iterations`` iterations.
    """
    solver = CaseSolver(
        eps,
        slope_deg,
        wall,
        material=material,
        full_width=full_width,
        max_newton_iterations=max_newton_iterations,
        start=start,
    )
    return solver.solve(resolution, regularisation)


@dataclass(frozen=True)
class DimensionalSolution:
    """Velocity u(y, z) [m s⁻¹] of (6.13)–(6.22) on 0 < y < W, 0 < z < h₀ [m]."""

    width_m: float
    h0_m: float
    _field: TensorField = field(repr=False, compare=False)

    def velocity(self, y_m, z_m) -> np.ndarray:
        """U [m s⁻¹] at (y, z) [m], using the symmetry about y = W/2."""
        y = np.asarray(y_m, dtype=float)
        return self._field(np.minimum(y, self.width_m - y), np.asarray(z_m, dtype=float))


def solve_dimensional(
    width_m,
    h0_m,
    slope_deg,
    wall: Wall = NO_SLIP,
    *,
    material: Material = TABLE1,
    resolution: int = DEFAULT_RESOLUTION,
    regularisation: float = DEFAULT_REGULARISATION,
) -> DimensionalSolution:
    """Solve the unscaled problem (6.13)–(6.22) in metres and seconds.

    η' = μ(I)(h₀ − z)/|∇u| (6.14) with I = d|∇u|/√(Φ g cos ζ (h₀ − z)) (6.15), so in the core
    a(z) = I₀√(Φ g cos ζ (h₀ − z))/d. Only the regularisation is expressed in scaled units
    (r ū₀/h₀ for the strain rate, r ū₀ for the wall slip), so that the same ``regularisation``
    means the same thing at every physical size.
    """
    width = require_in_range("width_m", width_m, 0.0, math.inf)
    h0 = require_in_range("h0_m", h0_m, 0.0, math.inf)
    _, slope_deg, wall = _check_inputs(h0 / width, slope_deg, wall, material)
    level, r = _check_numerics(resolution, regularisation)
    zeta = math.radians(slope_deg)
    pressure_scale = math.sqrt(material.solid_fraction * material.gravity_m_s2 * math.cos(zeta))
    section = CrossSection(
        width=0.5 * width,
        depth=h0,
        tan_zeta=math.tan(zeta),
        mu1=material.mu1,
        mu2=material.mu2,
        a_coeff=material.I0 * pressure_scale / material.grain_diameter_m,
        gamma=material.gamma(slope_deg),
        mu_w=wall_friction(wall, material),
        symmetric=True,
    )
    strain_scale = material.uniform_velocity_m_s(slope_deg, h0) / h0
    solve = SectionSolver(section, strain_scale=strain_scale).solve(level, r)
    return DimensionalSolution(width_m=width, h0_m=h0, _field=solve.field)


def regularisation_error(u_f_by_regularisation: Mapping[float, float], regularisation: float) -> float:
    """|û_f(r) − û_f(r')|, r' the largest regularisation below r = ``regularisation`` solved.

    ``u_f_by_regularisation`` maps each solved r to its û_f on one mesh. Raises ``ValueError``
    if r or a smaller value is missing, since the estimate then cannot be made.
    """
    smaller = [value for value in u_f_by_regularisation if value < regularisation * (1.0 - 1e-9)]
    used = [value for value in u_f_by_regularisation if math.isclose(value, regularisation)]
    if not used or not smaller:
        raise ValueError(
            f"regularisations = {sorted(u_f_by_regularisation)} must include regularisation = "
            f"{regularisation:g} and a smaller value, to estimate the regularisation error"
        )
    return abs(u_f_by_regularisation[used[0]] - u_f_by_regularisation[max(smaller)])


@dataclass(frozen=True)
class ConvergenceLevel:
    """One row of a :class:`ConvergenceStudy`."""

    resolution: int
    elements: int
    dofs: int
    regularisation: float
    u_f: float
    newton_iterations: int
    seconds: float

    @classmethod
    def of(cls, solution: FullRheologySolution) -> "ConvergenceLevel":
        """The row of one solve."""
        return cls(
            solution.resolution,
            solution.elements,
            solution.dofs,
            solution.regularisation,
            solution.u_f,
            solution.newton_iterations,
            solution.seconds,
        )


@dataclass(frozen=True)
class ConvergenceStudy:
    """û_f over mesh levels, with Richardson extrapolation from the three finest."""

    eps: float
    slope_deg: float
    wall: Wall
    rows: tuple[ConvergenceLevel, ...]
    u_f_extrapolated: float
    observed_order: float
    """p from (u₂ − u₁)/(u₃ − u₂) = ρ^p, ρ the level ratio; NaN if the differences change sign."""
    error_estimate: float
    """:data:`SAFETY_FACTOR` · |u_f(finest) − u_f_extrapolated|, or the last difference if p is
    undefined."""
    finest: FullRheologySolution = field(repr=False, compare=False)
    """The solution on the finest level, whose û_f the error estimate refers to."""

    @property
    def differences(self) -> tuple[float, ...]:
        """Successive changes of û_f between levels."""
        values = [row.u_f for row in self.rows]
        return tuple(b - a for a, b in zip(values, values[1:]))


SAFETY_FACTOR = 1.25
"""Factor on the Richardson correction in :func:`convergence_study`: Roache's grid convergence
index for three or more levels. Where the observed order still drifts down towards its
asymptotic value (the no-slip channels), the bare correction |u_f − u_f_extrapolated| falls
short of the true error."""


def convergence_study(
    eps,
    slope_deg,
    wall: Wall = NO_SLIP,
    *,
    levels=(4, 8, 16),
    material: Material = TABLE1,
    regularisation: float = DEFAULT_REGULARISATION,
    solver: CaseSolver | None = None,
) -> ConvergenceStudy:
    """Solve at each mesh level (the last three must have a common ratio) and extrapolate.

    Each level starts from the one before (nested iteration); ``solver`` (a :class:`CaseSolver`
    of the same case) keeps the solutions for further solves, such as a regularisation study.
    """
    levels = tuple(int(level) for level in levels)
    if len(levels) < 3:
        raise ValueError(f"levels = {levels!r} must hold at least three mesh levels")
    ratio = levels[-1] / levels[-2]
    if ratio <= 1.0 or not math.isclose(levels[-2] / levels[-3], ratio):
        raise ValueError(f"levels = {levels!r}: the three finest must grow by a common ratio > 1")
    solver = solver or CaseSolver(eps, slope_deg, wall, material=material)
    solutions = [solver.solve(level, regularisation) for level in levels]
    rows = tuple(ConvergenceLevel.of(s) for s in solutions)
    u1, u2, u3 = (row.u_f for row in rows[-3:])
    d1, d2 = u2 - u1, u3 - u2
    if d1 != 0.0 and d2 != 0.0 and d1 / d2 > 1.0:
        order = math.log(d1 / d2) / math.log(ratio)
        extrapolated = u3 + d2 / (ratio**order - 1.0)
        error = SAFETY_FACTOR * abs(extrapolated - u3)
    else:
        order, extrapolated, error = math.nan, u3, abs(d2)
    return ConvergenceStudy(solver.eps, solver.slope_deg, solver.wall, rows, extrapolated, order, error, solutions[-1])


@dataclass(frozen=True)
class EstimatedSolution:
    """The solution of one case on its finest mesh with the estimate of its error in û_f."""

    study: ConvergenceStudy
    """The mesh study at levels resolution/4, /2 and resolution."""
    regularisation_error_estimate: float
    """|û_f(r) − û_f(r/10)| on the finest level (:func:`regularisation_error`)."""
    solves: tuple[ConvergenceLevel, ...]
    """Every solve, in order, with its own Newton iterations and seconds."""

    @property
    def solution(self) -> FullRheologySolution:
        """The solution on the finest level at the requested r."""
        return self.study.finest

    @property
    def error_estimate(self) -> float:
        """Mesh (Richardson) plus regularisation error estimate of û_f."""
        return self.study.error_estimate + self.regularisation_error_estimate

    def summary(self) -> dict:
        """The numbers ``chuteflow full`` reports, by name."""
        solution, study = self.solution, self.study
        return {
            "theory": "full",
            "eps": solution.eps,
            "slope_deg": solution.slope_deg,
            "wall": solution.wall.name,
            "u_f": solution.u_f,
            "u_surface_centre": solution.u_surface_centre,
            "u_wall_surface": solution.u_wall_surface,
            "error_estimate": self.error_estimate,
            "mesh_error_estimate": study.error_estimate,
            "regularisation_error_estimate": self.regularisation_error_estimate,
            "observed_order": study.observed_order,
            "u_f_extrapolated": study.u_f_extrapolated,
            "dofs": solution.dofs,
            "levels": [row.resolution for row in self.solves],
            "regularisations": [row.regularisation for row in self.solves],
            "newton_iterations_per_solve": [row.newton_iterations for row in self.solves],
            "seconds_per_solve": [row.seconds for row in self.solves],
            "newton_iterations": sum(row.newton_iterations for row in self.solves),
            "seconds": sum(row.seconds for row in self.solves),
        }


def solve_with_error_estimate(
    eps,
    slope_deg,
    wall: Wall = NO_SLIP,
    *,
    resolution: int = DEFAULT_RESOLUTION,
    regularisation: float = DEFAULT_REGULARISATION,
    material: Material = TABLE1,
    progress: ProgressCallback | None = None,
) -> EstimatedSolution:
    """Solve one case at mesh level ``resolution`` with an error estimate of its û_f.

    Levels resolution/4 and /2 give the Richardson (mesh) estimate, and a continuation of the
    finest solution to r/10 the regularisation estimate; each solve starts from the previous
    one. ``progress(level, iteration, residual)`` is called at every Newton iterate.
    """
    if resolution != int(resolution) or resolution < 4 or int(resolution) % 4:
        raise ValueError(f"resolution = {resolution} must be a positive multiple of 4")
    resolution = int(resolution)
    solver = CaseSolver(eps, slope_deg, wall, material=material, progress=progress)
    study = convergence_study(
        solver.eps,
        solver.slope_deg,
        solver.wall,
        levels=(resolution // 4, resolution // 2, resolution),
        regularisation=regularisation,
        solver=solver,
    )
    finer = solver.solve(resolution, regularisation / 10.0)
    error = regularisation_error({regularisation: study.finest.u_f, finer.regularisation: finer.u_f}, regularisation)
    return EstimatedSolution(study, error, tuple(ConvergenceLevel.of(s) for s in solver.solved))
