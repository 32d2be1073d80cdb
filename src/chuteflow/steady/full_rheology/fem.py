r"""Finite-element core for the steady cross-channel μ(I) problem (§6): mesh, forms, Newton.

The core is unit-agnostic. On the rectangle 0 < y < ``width``, 0 < z < H it minimises

.. math::

    E(u) = \int \Psi_r(z, |\nabla u|) - \tan\zeta\, u \, dy\, dz
         + \int_{\text{walls}} \mu_w (H - z) \sqrt{u^2 + r_w^2}\, dz,

    \Psi(z, q) = (H - z)\,[\mu_2 q - (\mu_2 - \mu_1)\, a \ln(1 + q/a)], \quad
    a(z) = a_c \sqrt{H - z}, \quad \Psi_r(z, q) = \Psi(z, \sqrt{q^2 + r^2}),

whose Euler–Lagrange equation is div(η∇u) = −tan ζ with η = (H − z) μ(I)/q, i.e. (6.13)–(6.14)
in physical units or (6.24)–(6.25) after the stretch Y = ŷ/ε. ∂Ψ/∂q = (H − z) μ(q) with
μ(q) = μ₁ + (μ₂ − μ₁) q/(a + q), which is μ(I) of (2.12) because I/I₀ = q/a. The wall integral
is the weak form of the Coulomb slip law (6.18)/(6.29); without it the walls are no-slip (6.28).
With the rate-strengthening wall law (:mod:`chuteflow.physics.walls`) μ_w √(u² + r_w²) is
replaced by Φ(√(u² + r_w²)), Φ(s) = ∫₀^s μ_w: convex and non-decreasing in s, so the wall term,
and E, stay convex (:meth:`CrossSection.wall_law_terms`); its Hessian weight
(H − z)[μ_w(s)(1/s − u²/s³) + μ_w'(s) u²/s²] is non-negative.
The base z = 0 is no-slip (6.27); the surface z = H is natural (η = 0 there, (6.12)).

The regularised integrand has gradient η_r p with η_r = (H − z) μ(q_r)/q_r and Hessian
η_r 𝟙 + (Ψ''(q_r) − η_r) p⊗p / q_r², Ψ'' = (H − z)(μ₂ − μ₁) a/(a + q_r)² > 0. Its eigenvalues
are η_r (across p) and η_r r²/q_r² + Ψ'' q²/q_r² (along p), both positive for z < H, so E is
strictly convex and Newton with Armijo backtracking on E converges from any start.

Q2 elements (scikit-fem's :class:`skfem.ElementQuad2` on its tensor mesh :class:`skfem.MeshQuad`,
5 × 5 Gauss points per cell, :mod:`chuteflow.steady.full_rheology.discretisation`): in z the nodes
are graded towards both the base and the surface, in y towards each wall, with geometric growth
away from the wall when the half-width exceeds the depth (see :func:`graded_nodes`). In the
scaled variables of §6 (y = Y = ŷ/ε, H = 1) this is the discrete form of (6.24)–(6.30).
"""

import math
import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from chuteflow.physics.friction import saturating_coefficient, saturating_energy, saturating_slope
from chuteflow.steady.full_rheology import forms
from chuteflow.steady.full_rheology.discretisation import Discretisation
from chuteflow.steady.full_rheology.nodal_field import TensorField


class NewtonConvergenceError(RuntimeError):
    """Newton's method did not reach the residual tolerance; the message holds the history."""

    def __init__(self, message: str, residual_history: tuple[float, ...]):
        super().__init__(message)
        self.residual_history = residual_history


@dataclass(frozen=True)
class CrossSection:
    """Geometry and rheology of one cross-channel problem, in any consistent units."""

    width: float
    """Extent in y of the computational domain (half the channel if ``symmetric``)."""
    depth: float
    """Flow thickness H."""
    tan_zeta: float
    """Driving term tan ζ of (6.13)."""
    mu1: float
    mu2: float
    a_coeff: float
    """a_c in a(z) = a_c √(H − z), the strain rate at which I = I₀."""
    gamma: float
    """γ = (μ₂ − tan ζ)/(tan ζ − μ₁) (4.4), :meth:`chuteflow.physics.material.Material.gamma`."""
    mu_w: float | None
    """Wall friction tan ζ_w of (6.18); ``None`` for no-slip walls (6.17).  With a wall law,
    its static coefficient μ_w1."""
    symmetric: bool
    """True: y = 0 is a wall and y = ``width`` the symmetry plane; False: walls at both ends."""
    mu_w_dynamic: float | None = None
    """μ_w2 ≥ ``mu_w`` of the rate-strengthening wall law μ_w(s) = μ_w1 + (μ_w2 − μ_w1)
    s/(U + s) (:mod:`chuteflow.physics.walls`); ``None``: the constant Coulomb wall."""
    wall_velocity_scale: float = 1.0
    """U, the law's velocity scale, in the velocity unit of this section."""

    def wall_law_terms(self, speed):
        """(Φ(s), μ_w(s), μ_w'(s)) of the wall law at slip speeds ``speed`` = s ≥ 0.

        Φ(s) = μ_w2 s − (μ_w2 − μ_w1) U ln(1 + s/U) = ∫₀^s μ_w is the wall energy density; it
        is convex (Φ'' = μ_w' ≥ 0) and non-decreasing, so Φ(√(u² + r_w²)) is convex in u.
        """
        law = (self.mu_w, self.mu_w_dynamic, self.wall_velocity_scale)
        return saturating_energy(speed, *law), saturating_coefficient(speed, *law), saturating_slope(speed, *law)

    @property
    def bagnold_coeff(self) -> float:
        """The frictionless solution is u = (2 a_c / 3γ)(H^{3/2} − (H − z)^{3/2}) (2.18)."""
        return 2.0 * self.a_coeff / (3.0 * self.gamma)

    def bagnold(self, z):
        """Frictionless (1-D) velocity at height z."""
        return self.bagnold_coeff * (self.depth**1.5 - np.clip(self.depth - z, 0.0, None) ** 1.5)


def graded_nodes(length: float, cells: int, *, wall: bool, scale: float = 1.0):
    """Nodes on [0, length]: the image of a uniform grid in s ∈ [0, 1] under a fixed smooth map.

    ``wall=False`` (depth): φ(s) = s − 0.8 sin(2πs)/2π, cells at both ends 5× finer than the
    mean. ``wall=True`` (half-width from a wall at 0): φ(s) = s², quadratic grading into the wall;
    if length > ``scale`` an exponential map L(e^{κφ} − 1)/(e^κ − 1) is applied on top, with κ
    such that the map has the slope it would have on [0, ``scale``] (the wall layer is O(depth)
    wide, the far field nearly uniform in y). The map does not depend on ``cells``, so refining
    is uniform in s and Richardson extrapolation applies.
    """
    s = np.linspace(0.0, 1.0, cells + 1)
    if not wall:
        return length * (s - 0.8 * np.sin(2 * np.pi * s) / (2 * np.pi))
    phi = s**2
    if length <= scale:
        return length * phi
    kappa = _solve_kappa(length / scale)
    return length * np.expm1(kappa * phi) / math.expm1(kappa)


def _solve_kappa(ratio: float) -> float:
    """κ with (e^κ − 1)/κ = ratio, so the map's slope at 0 is 1/ratio of the mean slope."""
    lo, hi = 1e-9, 2.0 * math.log(ratio) + 2.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if math.expm1(mid) / mid < ratio:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def wall_cells_per_level(half_width: float, depth: float) -> int:
    """Cells in y per unit of ``level``: 1 + ⌈ln(half-width/depth)⌉ when the channel is wide."""
    return 1 + max(0, math.ceil(math.log(half_width / depth))) if half_width > depth else 1


def mesh_nodes(section: CrossSection, level: int):
    """Cell ends in y and z: ``2·level`` cells in z and ``m·level`` in each half-width."""
    half = section.width if section.symmetric else 0.5 * section.width
    ny = level * wall_cells_per_level(half, section.depth)
    z = graded_nodes(section.depth, 2 * level, wall=False)
    y = graded_nodes(half, max(ny, 2), wall=True, scale=section.depth)
    if not section.symmetric:
        y = np.concatenate([y, section.width - y[-2::-1]])
    return y, z


ProgressCallback = Callable[[int, int, float], None]
"""progress(level, iteration, residual), called at every Newton iterate."""


class _Model:
    """The discrete energy of one cross-section on one mesh, its gradient and Hessian.

    A field u is a vector over the DOFs of the scikit-fem
    :class:`~chuteflow.steady.full_rheology.discretisation.Discretisation` (``fe``); its
    Dirichlet DOFs (base, and no-slip walls) are zero.
    """

    def __init__(self, section: CrossSection, level: int):
        self.section = section
        self.level = level
        walls = ("wall",) if section.symmetric else ("wall", "far_wall")
        friction = () if section.mu_w is None else walls
        sticking = walls if section.mu_w is None else ()
        self.fe = Discretisation(*mesh_nodes(section, level), walls=friction, sticking=sticking)
        self.walls = [] if section.mu_w is None else [0, self.fe.grid_shape[0] - 1][: len(walls)]
        """Friction walls by node line (0: y = 0; the last line: y = ``width``)."""
        self.pressure = np.clip(section.depth - self.fe.z_points, 0.0, None)
        self.a = section.a_coeff * np.sqrt(self.pressure)
        if friction:
            self.wall_pressure = np.clip(section.depth - self.fe.wall_z, 0.0, None)
        self.free = self.fe.free
        self.driving = self.fe.load(-section.tan_zeta)
        """−∫ tan ζ φ_i, the driving term of (6.24)."""
        self.load = float(np.linalg.norm(self.driving[self.free]))
        """‖∫ tan ζ φ_i‖₂ over the free DOFs, the scale of the residual."""

    def energy(self, u, r: float, r_w: float) -> float:
        """E_r(u): ∫ Ψ_r − tan ζ u plus the wall friction work ∫ μ_w (H − z) √(u² + r_w²)."""
        _, u_y, u_z = self.fe.at_points(u)
        q_r = np.sqrt(u_y**2 + u_z**2 + r * r)
        total = self.fe.integral(forms.bulk_energy_density(self.section, self.pressure, self.a, q_r))
        total += float(self.driving @ u)
        if self.walls:
            speed = np.sqrt(self.fe.wall_values(u) ** 2 + r_w**2)
            total += self.fe.wall_integral(forms.wall_energy_density(self.section, self.wall_pressure, speed))
        return total

    def gradient_and_hessian(self, u, r: float, r_w: float, theta: float = 1.0):
        """∂E/∂u (zero on the fixed DOFs) and the Hessian with its p⊗p part scaled by ``theta``.

        Gradient: ∫ η_r ∇u·∇φ − tan ζ φ (+ wall: μ_w (H − z) u/√(u² + r_w²) φ, weak (6.29)).
        Hessian: ∫ η_r ∇φ·∇φ' + β (p·∇φ)(p·∇φ'), p = ∇u, β = (Ψ'' − η_r)/q_r²
        (+ wall: κ φ φ', κ = μ_w (H − z) r_w²/(u² + r_w²)^{3/2} at ``theta`` = 1).
        """
        _, u_y, u_z = self.fe.at_points(u)
        q_r = np.sqrt(u_y**2 + u_z**2 + r * r)
        eta, c_yy, c_yz, c_zz = forms.bulk_tangent(self.section, self.pressure, self.a, u_y, u_z, q_r, theta)
        gradient = self.fe.vector(eta * u_y, eta * u_z) + self.driving
        cells, wall = self.fe.cell_matrices(c_yy, c_yz, c_zz), None
        if self.walls:
            traction, stiffness = forms.wall_traction_and_stiffness(
                self.section, self.wall_pressure, self.fe.wall_values(u), r_w, theta
            )
            gradient += self.fe.wall_vector(traction)
            wall = self.fe.wall_matrices(stiffness)
        gradient[~self.free] = 0.0
        return gradient, self.fe.matrix(cells, wall)

    def newton_step(self, gradient, hessian):
        """δ with H δ = −∂E/∂u on the free DOFs."""
        return hessian.solve(-gradient)


@dataclass
class NewtonReport:
    """Counters filled in by :func:`minimise`."""

    iterations: int = 0
    assembly_seconds: float = 0.0
    solve_seconds: float = 0.0
    energy_seconds: float = 0.0
    residual_history: tuple[float, ...] = ()


def minimise(
    model: _Model,
    u0,
    schedule,
    *,
    tol: float,
    stage_tol: float,
    max_iterations: int,
    report: NewtonReport,
    progress: ProgressCallback | None = None,
):
    """Newton–Armijo on E for each (r, r_w) of ``schedule``; the last stage to ``tol``.

    The residual measure is ‖∂E/∂u‖₂ over free DOFs divided by ‖∫ tan ζ φ_i‖₂ (the load).
    Raises :class:`NewtonConvergenceError` with the residual history if a stage fails.
    """
    u = np.where(model.free, u0, 0.0)
    history = list(report.residual_history)
    theta = 1.0
    for stage, (r, r_w) in enumerate(schedule):
        target = tol if stage == len(schedule) - 1 else stage_tol
        for iteration in range(max_iterations + 1):
            t0 = time.perf_counter()
            res, jac = model.gradient_and_hessian(u, r, r_w, theta=theta)
            report.assembly_seconds += time.perf_counter() - t0
            norm = float(np.linalg.norm(res[model.free]) / model.load)
            history.append(norm)
            if progress is not None:
                progress(model.level, report.iterations, norm)
            if norm <= target:
                break
            if iteration == max_iterations:
                report.residual_history = tuple(history)
                raise NewtonConvergenceError(
                    f"Newton did not converge in {max_iterations} iterations at regularisation "
                    f"r = {r:g} (stage {stage + 1} of {len(schedule)}); residual ‖∂E/∂u‖/‖load‖ "
                    f"history: {', '.join(f'{h:.3e}' for h in history)}",
                    tuple(history),
                )
            t0 = time.perf_counter()
            step = model.newton_step(res, jac)
            report.solve_seconds += time.perf_counter() - t0
            t0 = time.perf_counter()
            u, t = _armijo(model, u, step, float(np.sum(res * step)), r, r_w)
            theta = min(1.0, 2.0 * theta) if t == 1.0 else theta * max(t, 0.1)
            report.energy_seconds += time.perf_counter() - t0
            report.iterations += 1
    report.residual_history = tuple(history)
    return u


def _armijo(model: _Model, u, step, slope: float, r: float, r_w: float):
    """Backtrack t = 1, 1/2, … until E(u + t δ) ≤ E(u) + 10⁻⁴ t ∂E·δ (δ is a descent direction)."""
    e0 = model.energy(u, r, r_w)
    t = 1.0
    for _ in range(40):
        trial = u + t * step
        e1 = model.energy(trial, r, r_w)
        if e1 <= e0 + 1e-4 * t * slope or abs(e1 - e0) <= 1e-13 * abs(e0):
            return trial, t
        t *= 0.5
    return u, 0.0  # no acceptable step: keep u; Newton damps the Hessian and tries again


def initial_guess(section: CrossSection, y, z):
    """Bagnold profile (2.18), damped as 1 − exp(−d/H) with distance d from a no-slip wall."""
    u = section.bagnold(z)
    if section.mu_w is None:
        d = y if section.symmetric else np.minimum(y, section.width - y)
        u = u * -np.expm1(-d / section.depth)
    return u


def regularisation_schedule(regularisation: float, start: float | None):
    """The r of the continuation stages: from 1 (``start=None``) or from ``start`` down by decades.

    The stages are the powers of ten strictly between the start and ``regularisation``, then
    ``regularisation``; a start below ``regularisation`` needs a single stage.
    """
    upper = 10.0 if start is None else start
    steps = math.ceil(-math.log10(regularisation) - 1e-9)
    decades = [10.0 ** (-k) for k in range(steps) if regularisation * (1 + 1e-9) < 10.0 ** (-k) < upper * (1 - 1e-9)]
    return decades + [regularisation]


@dataclass(frozen=True)
class SectionSolve:
    """One solve of :class:`SectionSolver`: the converged field and this solve's own work."""

    level: int
    regularisation: float
    model: _Model
    u: np.ndarray
    report: NewtonReport
    seconds: float
    field: "TensorField"


@dataclass(frozen=True)
class InitialGuess:
    """A field of a nearby case on the same domain, and the r it was converged at."""

    field: "TensorField"
    regularisation: float


COARSEST_LEVEL = 4
"""A level above this with nothing solved to start from first solves level ⌈level/2⌉."""


class SectionSolver:
    """Solutions of one cross-section by (mesh level, r), each solved once and kept.

    A new solve starts from the nearest one already solved: the same level at the nearest r
    (continuation in r), else the finest coarser level at the nearest r (its interpolant: nested
    iteration). With none, the first solve starts from ``initial`` (a nearby case's field,
    interpolated, r continued from its r); without that, a level above :data:`COARSEST_LEVEL`
    first solves level ⌈level/2⌉, and otherwise Newton starts from the (wall-damped) Bagnold
    profile with r continued 1, 10⁻¹, … .
    r multiplies ``strain_scale``; r_w = r · strain_scale · depth (a velocity) regularises |u|
    on the walls. ``progress(level, iteration, residual)`` is called at every Newton iterate.
    """

    def __init__(
        self,
        section: CrossSection,
        *,
        strain_scale: float = 1.0,
        max_newton_iterations: int = 100,
        tol: float = 1e-9,
        progress: ProgressCallback | None = None,
        initial: InitialGuess | None = None,
    ):
        self.section = section
        self.initial = initial
        self.strain_scale = strain_scale
        self.max_newton_iterations = max_newton_iterations
        self.tol = tol
        self.progress = progress
        self.solves: dict[tuple[int, float], SectionSolve] = {}
        """Every solve so far, in the order solved."""
        self._models: dict[int, _Model] = {}
        """The discrete problem of each mesh level solved, set up once (mesh, bases, pattern)."""

    def solve(self, level: int, regularisation: float) -> SectionSolve:
        """The solution at mesh ``level`` and final regularisation r = ``regularisation``."""
        key = (level, regularisation)
        if key not in self.solves:
            start = self._start(level, regularisation)
            if start is None and level > COARSEST_LEVEL:
                start = self.solve((level + 1) // 2, regularisation)
            self.solves[key] = self._solve(level, regularisation, start)
        return self.solves[key]

    def _start(self, level: int, regularisation: float) -> SectionSolve | InitialGuess | None:
        coarser = [solve for solve in self.solves.values() if solve.level <= level]
        if not coarser:
            return self.initial
        finest = max(solve.level for solve in coarser)
        return min(
            (solve for solve in coarser if solve.level == finest),
            key=lambda solve: (abs(math.log(solve.regularisation / regularisation)), solve.regularisation),
        )

    def _solve(self, level: int, regularisation: float, start: SectionSolve | InitialGuess | None) -> SectionSolve:
        t0 = time.perf_counter()
        if level not in self._models:
            self._models[level] = _Model(self.section, level)
        model = self._models[level]
        y, z = model.fe.doflocs
        u0 = initial_guess(self.section, y, z) if start is None else start.field(y, z)
        rs = regularisation_schedule(regularisation, None if start is None else start.regularisation)
        schedule = [(r * self.strain_scale, r * self.strain_scale * self.section.depth) for r in rs]
        report = NewtonReport()
        u = minimise(
            model,
            u0,
            schedule,
            tol=self.tol,
            stage_tol=1e-4,
            max_iterations=self.max_newton_iterations,
            report=report,
            progress=self.progress,
        )
        return SectionSolve(level, regularisation, model, u, report, time.perf_counter() - t0, model.fe.field(u))
