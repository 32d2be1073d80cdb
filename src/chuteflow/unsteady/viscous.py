r"""The depth-integrated viscous stress ν h^{3/2} D̄ of (3.1) in (3.8)–(3.9), and the wall traction.

Divided by ρ, the stress has components

.. math::

    \sigma_{xx} = \nu h^{3/2}\,\partial_x\bar u, \quad
    \sigma_{xy} = \tfrac12\nu h^{3/2}(\partial_y\bar u + \partial_x\bar v), \quad
    \sigma_{yy} = \nu h^{3/2}\,\partial_y\bar v,

with ν from (2.27), and the momentum rates are ∂_x σ_xx + ∂_y σ_xy and
∂_x σ_xy + ∂_y σ_yy, the right-hand sides of (3.8)–(3.9).

Discretisation
    Conservative: the stresses are evaluated on the cell faces (normal derivatives by the
    two-point difference, tangential ones by the average of the two cells' central
    differences), so the scheme is second order and conserves momentum up to the wall
    traction.  The face coefficient h^{3/2} uses the harmonic mean of the two cells'
    thicknesses: second order where h is smooth, and at most 2^{3/2} h_cell^{3/2}
    next to a front, so the effective kinematic viscosity ν h^{1/2} of a thin cell stays
    bounded as h → 0 and the term degenerates at the front as the paper says (§2.2).

Sidewall traction (the tangential stress on y = 0, W)
    The stress on the wall faces is the wall traction of :mod:`.wall_traction` (no-slip (4.19),
    Coulomb (4.11) or the rate-dependent law), added to σ_xy there.

Stability (explicit: the measured time-step limits show it is the cheaper choice)
    For uniform h the discrete operator acting on (ū, v̄) at the Fourier mode (θ_x, θ_y)
    is −νh^{1/2} times [[A + B/2, C], [C, A/2 + B]] with A = 4 sin²(θ_x/2)/Δx²,
    B = 4 sin²(θ_y/2)/Δy² and the cross term C² ≤ AB/4; its largest eigenvalue is at
    most νh^{1/2}(A + B) ≤ 4νh^{1/2}(1/Δx² + 1/Δy²).  Forward Euler, and so each stage of
    the SSP Runge–Kutta step (a convex combination of forward-Euler steps), is stable when
    2Δt νh^{1/2}(1/Δx² + 1/Δy²) ≤ 1.  For variable h the same bound is taken cell by
    cell, Δt Σ_faces ν H^{3/2}/(Δ² h) ≤ 1 over the four faces (Gershgorin), and
    :func:`viscous_time_step` returns Δt_ν, :data:`VISCOUS_SAFETY` times it.  The time
    loop then keeps each stage's Courant number plus Δt/Δt_ν at most 1, because the numerical
    diffusion of the flux adds to the physical one (with each limit alone, short viscous
    waves on 0.13 mm cells grew without bound).  For the Table 1 material
    ν h^{1/2} ≈ 7·10⁻⁵ m² s⁻¹ at h = 5 mm, ζ = 26°: on the 2.5 mm cells of the 2-D
    benchmark Δt_ν = 19 ms against an advective limit of 2.6 ms (SSP-RK(4,3) at cfl 0.4;
    1.3 ms with SSP-RK3).  Δt_ν scales with Δ² and the advective limit with Δ, so the
    viscous term shortens the steps only on cells finer than about 0.7 mm (0.3 mm with
    SSP-RK3); there an implicit solve would pay, elsewhere it would
    cost a sparse system with h-dependent coefficients per stage for no longer step.
    ``benchmarks/bench_unsteady.py`` reports both limits.  The term binds hardest in thin
    flows across narrow channels: in that benchmark's relaxation study (h₀ = 1 mm, W = 10 mm,
    Δx = 5 mm) the runs take 2.4, 4.5 and 8.8 times the steps of the advective limit on
    0.31, 0.16 and 0.078 mm cells (measured 2026-12-24).
"""

import numpy as np

from chuteflow.unsteady import kernels
from chuteflow.unsteady.boundaries import GHOSTS

VISCOUS_SAFETY = 0.9
"""Fraction of the forward-Euler stability bound used as the viscous time-step limit."""


def _harmonic_mean(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return 2.0 * a * b / np.maximum(a + b, np.finfo(float).tiny)


def add_viscous_rate(
    rate: np.ndarray,
    h: np.ndarray,
    u: np.ndarray,
    v: np.ndarray,
    nu: float,
    dx: float,
    dy: float,
    two_dimensional: bool,
    walls: int,
    wall_law: np.ndarray,
) -> None:
    """Add the viscous rates of (hū, hv̄) on the interior cells, from the ghost-padded h, ū, v̄, to ``rate[1:]``.

    ``rate`` is the (3, ny, nx) rate of the flux (:func:`.flux.flux_divergence`), which this
    completes; ``walls`` and ``wall_law`` are the ``kind`` and ``law`` of a :class:`.wall_traction.WallTraction`.
    The loops are the compiled
    :func:`.kernels.viscous_x` and :func:`.kernels.viscous_y` (the no-slip wall stress,
    σ_ns = ½ν h₁^{3/2}(9ū₁ − ū₂)/(3Δy), capped at ½ tan ζ_w g cos ζ h₁² for Coulomb walls).
    """
    g = GHOSTS
    wall_sign = -1.0 if walls == kernels.WALL_NO_SLIP else 1.0
    kernels.viscous_x(h, u, v, g if two_dimensional else 0, g, nu, dx, dy, two_dimensional, wall_sign, rate, threads=1)
    if two_dimensional:
        kernels.viscous_y(h, u, v, g, nu, dx, dy, walls, wall_law, rate, threads=1)


def face_powers(h: np.ndarray, two_dimensional: bool) -> tuple[np.ndarray, np.ndarray | None]:
    """h̄^{3/2} on the x-faces (between columns g−1 … nx+g−1 and their right neighbours, interior
    rows) and, in two dimensions, on the y-faces (rows g−1 … ny+g−1 and their upper neighbours,
    interior columns) of the ghost-padded thickness ``h``, h̄ the harmonic mean of the two cells.
    """
    g = GHOSTS
    rows = slice(g, -g) if two_dimensional else slice(None)
    x_faces = _harmonic_mean(h[rows, g - 1 : -g], h[rows, g : -g + 1]) ** 1.5
    if not two_dimensional:
        return x_faces, None
    cols = slice(g, -g)
    return x_faces, _harmonic_mean(h[g - 1 : -g, cols], h[g : -g + 1, cols]) ** 1.5


def viscous_time_step(padded_h: np.ndarray, faces, nu: float, dx: float, dy: float, two_dimensional: bool) -> float:
    """The viscous Δt limit of the module docstring for the ghost-padded thickness, whose
    :func:`face_powers` are ``faces``, or ∞ if ν = 0.
    """
    if nu == 0.0:
        return np.inf
    g = GHOSTS
    rows = slice(g, -g) if two_dimensional else slice(None)
    x_faces, y_faces = faces
    total = (x_faces[:, :-1] + x_faces[:, 1:]) / dx**2
    if two_dimensional:
        total += (y_faces[:-1] + y_faces[1:]) / dy**2
    interior = padded_h[rows, g:-g]
    wet = interior > 0.0
    worst = float(np.max(total[wet] / interior[wet])) if np.any(wet) else 0.0
    return VISCOUS_SAFETY / (nu * worst) if worst > 0.0 else np.inf
