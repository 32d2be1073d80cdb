"""Finite-element core for the steady cross-channel μ(I) problem (§6): mesh, forms, Newton.

The core is unit-agnostic. On the rectangle 0 < y < ``width``, 0 < z < H it minimises

.. math::

    E(u) = \\int \\Psi_r(z, |\\nabla u|) - \\tan\\zeta\\, u \\, dy\\, dz
         + \\int_{\\text{walls}} \\mu_w (H - z) \\sqrt{u^2 + r_w^2}\\, dz,

    \\Psi(z, q) = (H - z)\\,[\\mu_2 q - (\\mu_2 - \\mu_1)\\, a \\ln(1 + q/a)], \\quad
    a(z) = a_c \\sqrt{H - z}, \\quad \\Psi_r(z, q) = \\Psi(z, \\sqrt{q^2 + r^2}),

whose Euler–Lagrange equation is div(η∇u) = −tan ζ with η = (H − z) μ(I)/q, i.e. (6.13)–(6.14)
in physical units or (6.24)–(6.25) after the stretch Y = ŷ/ε. ∂Ψ/∂q = (H − z) μ(q) with
μ(q) = μ₁ + (μ₂ − μ₁) q/(a + q), which is μ(I) of (2.12) because I/I₀ = q/a. The wall integral
is the weak form of the Coulomb slip law (6.18)/(6.29); without it the walls are no-slip (6.28).
The base z = 0 is no-slip (6.27); the surface z = H is natural (η = 0 there, (6.12)).

The regularised integrand has gradient η_r p with η_r = (H − z) μ(q_r)/q_r and Hessian
η_r 𝟙 + (Ψ''(q_r) − η_r) p⊗p / q_r², Ψ'' = (H − z)(μ₂ − μ₁) a/(a + q_r)² > 0. Its eigenvalues
are η_r (across p) and η_r r²/q_r² + Ψ'' q²/q_r² (along p), both positive for z < H, so E is
strictly convex and Newton with Armijo backtracking on E converges from any start.

Q2 elements on a tensor-product quadrilateral mesh: in z the nodes are graded towards both the
base and the surface, in y towards each wall, with geometric growth away from the wall when the
half-width exceeds the depth (see :func:`graded_nodes`).
"""

import math
import time
from dataclasses import dataclass

import numpy as np
from scipy.sparse.linalg import spsolve
from skfem import Basis, BilinearForm, ElementQuad2, FacetBasis, Functional, LinearForm, MeshQuad
from skfem.helpers import dot, grad

from chuteflow._checks import require_in_range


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
    mu_w: float | None
    """Wall friction tan ζ_w of (6.18); ``None`` for no-slip walls (6.17)."""
    symmetric: bool
    """True: y = 0 is a wall and y = ``width`` the symmetry plane; False: walls at both ends."""

    @property
    def bagnold_coeff(self) -> float:
        """The frictionless solution is u = (2 a_c / 3γ)(H^{3/2} − (H − z)^{3/2}) (2.18)."""
        gamma = (self.mu2 - self.tan_zeta) / (self.tan_zeta - self.mu1)
        return 2.0 * self.a_coeff / (3.0 * gamma)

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


def build_mesh(section: CrossSection, level: int) -> MeshQuad:
    """Tensor-product mesh with ``2·level`` cells in z and ``m·level`` in each half-width."""
    half = section.width if section.symmetric else 0.5 * section.width
    ny = level * wall_cells_per_level(half, section.depth)
    z = graded_nodes(section.depth, 2 * level, wall=False)
    y = graded_nodes(half, max(ny, 2), wall=True, scale=section.depth)
    if not section.symmetric:
        y = np.concatenate([y, section.width - y[-2::-1]])
    return MeshQuad.init_tensor(y, z).with_boundaries(
        {
            "base": lambda x: np.isclose(x[1], 0.0),
            "left": lambda x: np.isclose(x[0], 0.0),
            "right": lambda x: np.isclose(x[0], section.width),
        }
    )


@BilinearForm
def hessian(u, v, w):
    """Second variation of E: ∫ η ∇u·∇v + β (p·∇u)(p·∇v), p = ∇u_prev."""
    p = w["prev"].grad
    return w["eta"] * dot(grad(u), grad(v)) + w["beta"] * dot(p, grad(u)) * dot(p, grad(v))


@LinearForm
def gradient(v, w):
    """First variation of E: ∫ η ∇u_prev·∇v − tan ζ v."""
    return w["eta"] * dot(w["prev"].grad, grad(v)) - w["tan_zeta"] * v


@Functional
def energy_density(w):
    """Integrand of E in the bulk: Ψ_r − tan ζ u."""
    return w["psi"] - w["tan_zeta"] * w["prev"]


@BilinearForm
def wall_hessian(u, v, w):
    """Second variation of the wall friction, κ u v (κ = μ_w (H − z) r_w²/(u² + r_w²)^{3/2})."""
    return w["kappa"] * u * v


@LinearForm
def wall_gradient(v, w):
    """First variation of the wall friction: μ_w (H − z) u/√(u² + r_w²) v, weak (6.29)."""
    return w["traction"] * v


@Functional
def wall_energy(w):
    """Wall friction work μ_w (H − z) √(u² + r_w²)."""
    return w["work"]


@Functional
def mean_velocity_integral(w):
    """∫∫ u dy dz."""
    return w["prev"]


class _Model:
    """Bulk and wall quadrature data plus the regularised constitutive functions."""

    def __init__(self, section: CrossSection, mesh: MeshQuad):
        self.section = section
        self.basis = Basis(mesh, ElementQuad2())
        zq = np.asarray(self.basis.global_coordinates())[1]
        self.pressure = np.clip(section.depth - zq, 0.0, None)
        self.a = section.a_coeff * np.sqrt(self.pressure)
        walls = [] if section.mu_w is None else (["left"] if section.symmetric else ["left", "right"])
        self.has_wall = bool(walls)
        if self.has_wall:
            facets = np.concatenate([mesh.boundaries[name] for name in walls])
            self.wall = FacetBasis(mesh, self.basis.elem, facets=facets)
            zw = np.asarray(self.wall.global_coordinates())[1]
            self.wall_weight = section.mu_w * np.clip(section.depth - zw, 0.0, None)
        dirichlet = ["base"] + ([] if section.mu_w is not None else (
            ["left"] if section.symmetric else ["left", "right"]))
        self.fixed = self.basis.get_dofs(dirichlet).all()
        self.free = np.setdiff1d(np.arange(self.basis.N), self.fixed)

    def bulk_fields(self, u, r: float, second: bool):
        s = self.section
        prev = self.basis.interpolate(u)
        q2 = np.sum(prev.grad**2, axis=0)
        qr = np.sqrt(q2 + r * r)
        mu = s.mu2 - (s.mu2 - s.mu1) * self.a / (self.a + qr)
        eta = self.pressure * mu / qr
        fields = {"prev": prev, "eta": eta, "tan_zeta": s.tan_zeta}
        if second:
            psi2 = self.pressure * (s.mu2 - s.mu1) * self.a / (self.a + qr) ** 2
            fields["beta"] = (psi2 - eta) / qr**2
        return fields

    def energy(self, u, r: float, r_w: float) -> float:
        s = self.section
        prev = self.basis.interpolate(u)
        qr = np.sqrt(np.sum(prev.grad**2, axis=0) + r * r)
        psi = self.pressure * (s.mu2 * qr - (s.mu2 - s.mu1) * self.a * np.log1p(qr / self.a))
        value = energy_density.assemble(self.basis, prev=prev, psi=psi, tan_zeta=s.tan_zeta)
        if self.has_wall:
            uw = np.asarray(self.wall.interpolate(u))
            value += wall_energy.assemble(self.wall, work=self.wall_weight * np.sqrt(uw**2 + r_w**2))
        return value

    def residual_and_jacobian(self, u, r: float, r_w: float, jacobian: bool, theta: float = 1.0):
        fields = self.bulk_fields(u, r, second=jacobian)
        if jacobian:
            fields["beta"] = theta * fields["beta"]
        res = gradient.assemble(self.basis, **fields)
        jac = hessian.assemble(self.basis, **fields) if jacobian else None
        if self.has_wall:
            uw = np.asarray(self.wall.interpolate(u))
            root = np.sqrt(uw**2 + r_w**2)
            res = res + wall_gradient.assemble(self.wall, traction=self.wall_weight * uw / root)
            if jacobian:
                kappa = self.wall_weight * (1.0 / root - theta * uw**2 / root**3)
                jac = jac + wall_hessian.assemble(self.wall, kappa=kappa)
        return res, jac


@dataclass
class NewtonReport:
    """Counters filled in by :func:`minimise`."""

    iterations: int = 0
    assembly_seconds: float = 0.0
    solve_seconds: float = 0.0
    energy_seconds: float = 0.0
    residual_history: tuple[float, ...] = ()


def minimise(model: _Model, u0, schedule, *, tol: float, stage_tol: float, max_iterations: int,
             report: NewtonReport):
    """Newton–Armijo on E for each (r, r_w) of ``schedule``; the last stage to ``tol``.

    The residual measure is ‖∂E/∂u‖₂ over free DOFs divided by ‖∫ tan ζ φ_i‖₂ (the load).
    Raises :class:`NewtonConvergenceError` with the residual history if a stage fails.
    """
    u = np.array(u0, dtype=float)
    u[model.fixed] = 0.0
    free = model.free
    load = np.linalg.norm(gradient.assemble(
        model.basis, prev=np.zeros(model.basis.N), eta=0.0, tan_zeta=model.section.tan_zeta)[free])
    history = list(report.residual_history)
    theta = 1.0
    for stage, (r, r_w) in enumerate(schedule):
        target = tol if stage == len(schedule) - 1 else stage_tol
        for iteration in range(max_iterations + 1):
            t0 = time.perf_counter()
            res, jac = model.residual_and_jacobian(u, r, r_w, jacobian=True, theta=theta)
            report.assembly_seconds += time.perf_counter() - t0
            norm = float(np.linalg.norm(res[free]) / load)
            history.append(norm)
            if norm <= target:
                break
            if iteration == max_iterations:
                report.residual_history = tuple(history)
                raise NewtonConvergenceError(
                    f"Newton did not converge in {max_iterations} iterations at regularisation "
                    f"r = {r:g} (stage {stage + 1} of {len(schedule)}); residual ‖∂E/∂u‖/‖load‖ "
                    f"history: {', '.join(f'{h:.3e}' for h in history)}", tuple(history))
            t0 = time.perf_counter()
            step = np.zeros_like(u)
            step[free] = spsolve(jac[free][:, free].tocsc(), -res[free])
            report.solve_seconds += time.perf_counter() - t0
            t0 = time.perf_counter()
            u, t = _armijo(model, u, step, float(res[free] @ step[free]), r, r_w)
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


def initial_guess(section: CrossSection, x):
    """Bagnold profile (2.18), damped as 1 − exp(−d/H) with distance d from a no-slip wall."""
    u = section.bagnold(x[1])
    if section.mu_w is None:
        d = x[0] if section.symmetric else np.minimum(x[0], section.width - x[0])
        u = u * -np.expm1(-d / section.depth)
    return u


COARSEST_LEVEL = 4
"""Levels above this start from the solution at half the level (nested iteration)."""
FINE_START_DECADE = 4
"""On the finer levels of the nested iteration r is continued from 10⁻⁴ if smaller."""


def solve_section(section: CrossSection, level: int, *, regularisation: float, strain_scale: float,
                  max_newton_iterations: int = 100, tol: float = 1e-9, report=None):
    """Solve one cross-section at mesh ``level``; returns (model, u, report).

    At levels ≤ :data:`COARSEST_LEVEL` r is continued 1, 10⁻¹, … down to ``regularisation``
    from the (wall-damped) Bagnold profile; finer levels continue r only from 10⁻⁴ (a single
    stage at the default r), starting from the interpolated solution of level ⌈level/2⌉ (whose Newton work is included in
    ``report``). r multiplies ``strain_scale``; r_w = r · strain_scale · depth (a velocity)
    regularises |u| on the walls.
    """
    require_in_range("resolution", level, 0, math.inf)
    report = NewtonReport() if report is None else report
    model = _Model(section, build_mesh(section, level))
    if level > COARSEST_LEVEL:
        coarse, u_coarse, _ = solve_section(
            section, (level + 1) // 2, regularisation=regularisation, strain_scale=strain_scale,
            max_newton_iterations=max_newton_iterations, tol=tol, report=report)
        u0 = TensorField(coarse.basis, u_coarse)(*model.basis.doflocs)
        first = FINE_START_DECADE
    else:
        u0 = initial_guess(section, model.basis.doflocs)
        first = 0
    steps = max(0, math.ceil(-math.log10(regularisation) - 1e-9))
    rs = [10.0 ** (-k) for k in range(first, steps)] + [regularisation]
    schedule = [(r * strain_scale, r * strain_scale * section.depth) for r in rs]
    u = minimise(model, u0, schedule, tol=tol, stage_tol=1e-4,
                 max_iterations=max_newton_iterations, report=report)
    return model, u, report


class TensorField:
    """A Q2 field on a tensor-product mesh as a grid of nodal values, with exact quadrature.

    On each cell the field is the tensor product of quadratics through the cell's end and
    mid nodes, so Lagrange interpolation reproduces it and Simpson's rule integrates it exactly.
    """

    def __init__(self, basis: Basis, u):
        mesh = basis.mesh
        self.y_nodes = np.unique(mesh.p[0])
        self.z_nodes = np.unique(mesh.p[1])
        self.y = _with_midpoints(self.y_nodes)
        self.z = _with_midpoints(self.z_nodes)
        iy = _locate(self.y, basis.doflocs[0])
        iz = _locate(self.z, basis.doflocs[1])
        values = np.full((self.y.size, self.z.size), np.nan)
        values[iy, iz] = u
        if np.isnan(values).any():
            raise RuntimeError("Q2 DOFs do not fill the tensor grid; is the mesh a tensor mesh?")
        values.setflags(write=False)
        self.values = values
        self.y_weights = _simpson_weights(self.y_nodes)
        self.z_weights = _simpson_weights(self.z_nodes)

    def __call__(self, y, z):
        """Field at points (y, z) (broadcast)."""
        y, z = np.broadcast_arrays(np.asarray(y, dtype=float), np.asarray(z, dtype=float))
        jy, wy = _lagrange(self.y_nodes, y.ravel())
        jz, wz = _lagrange(self.z_nodes, z.ravel())
        out = np.zeros(y.size)
        for a in range(3):
            for b in range(3):
                out += wy[:, a] * wz[:, b] * self.values[jy[:, a], jz[:, b]]
        return out.reshape(y.shape)

    def integral_over_z(self, y):
        """∫ u dz over the whole depth at positions y."""
        column = self.values @ self.z_weights
        jy, wy = _lagrange(self.y_nodes, np.ravel(y))
        return np.sum(wy * column[jy], axis=1).reshape(np.shape(y))

    def integral_over_y(self, z):
        """∫ u dy over the whole mesh width at heights z."""
        row = self.y_weights @ self.values
        jz, wz = _lagrange(self.z_nodes, np.ravel(z))
        return np.sum(wz * row[jz], axis=1).reshape(np.shape(z))

    def integral(self) -> float:
        """∫∫ u dy dz."""
        return float(self.y_weights @ self.values @ self.z_weights)


def _with_midpoints(nodes):
    fine = np.empty(2 * nodes.size - 1)
    fine[0::2] = nodes
    fine[1::2] = 0.5 * (nodes[:-1] + nodes[1:])
    return fine


def _locate(grid, x):
    index = np.clip(np.searchsorted(grid, x), 1, grid.size - 1)
    index = np.where(np.abs(grid[index - 1] - x) < np.abs(grid[index] - x), index - 1, index)
    if not np.allclose(grid[index], x, rtol=0.0, atol=1e-9 * (grid[-1] - grid[0])):
        raise RuntimeError("a Q2 DOF is not at a node or midpoint of the tensor grid")
    return index


def _simpson_weights(nodes):
    h = np.diff(nodes)
    weights = np.zeros(2 * nodes.size - 1)
    weights[0:-1:2] += h / 6.0
    weights[1::2] += 4.0 * h / 6.0
    weights[2::2] += h / 6.0
    return weights


def _lagrange(nodes, x):
    """Fine-grid indices (n, 3) and quadratic Lagrange weights (n, 3) of the cells holding x."""
    cell = np.clip(np.searchsorted(nodes, x, side="right") - 1, 0, nodes.size - 2)
    x0, x2 = nodes[cell], nodes[cell + 1]
    t = (x - x0) / (x2 - x0)
    weights = np.stack([2 * (t - 0.5) * (t - 1.0), -4.0 * t * (t - 1.0), 2 * t * (t - 0.5)], axis=1)
    return 2 * cell[:, None] + np.arange(3), weights
