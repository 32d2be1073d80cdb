r"""The depth-integrated viscous stress ν h^{3/2} D̄ of (3.1) in (3.8)–(3.9), the wall traction, and the column operator.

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

Stability of the explicit stress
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
    SSP-RK3), hardest in thin flows across narrow channels: in the relaxation study of
    ``benchmarks/bench_unsteady.py`` (h₀ = 1 mm, W = 10 mm, Δx = 5 mm) explicit runs take
    2.4, 4.5 and 8.8 times the steps of the advective limit on 0.31, 0.16 and 0.078 mm cells.

The column operator (``viscous_stepping``)
    There the cross-channel stress is solved implicitly, together with what it balances in a
    steady channel flow: the step is W_{Δt/2} H_Δt W_{Δt/2} in place of S_{Δt/2} H_Δt S_{Δt/2}
    (:mod:`.solver`), where W, for each column x = const with h frozen, advances

    .. math::

        \partial_t \bar{\mathbf u} = g\sin\zeta\,\mathbf i
            - g\cos\zeta\,\mu_b\,\bar{\mathbf u}/|\bar{\mathbf u}|
            + \frac1h\,\partial_y\big(\tfrac12\nu h^{3/2}\partial_y\bar u,\;
              \nu h^{3/2}\partial_y\bar v\big)

    with the wall traction (no-slip, Coulomb or the law μ_w(û)) on both walls, and H keeps the
    flux, ∂_x σ_xx, ∂_x(½νh^{3/2}∂_x v̄) and the mixed derivatives explicit
    (:func:`add_viscous_rate` with ``implicit``).  W is Alexander's two-stage SDIRK method
    (second order and L-stable, so stiff cross-channel modes are damped), each stage a
    backward-Euler solve U = P(Z(U)) of the column, P the friction update of :mod:`.sources`:
    Newton's method on this semismooth system, with 2 × 2-block tridiagonal systems (ū and v̄
    couple through the friction's direction), a halving line search, and a last P that stops
    a held cell exactly (``kernels._column_backward_euler``; a solve that does not converge
    raises :class:`~chuteflow.unsteady.solver.SolverFailure` with its residual history).
    Where the result would turn a velocity (friction stopping a cell within the step, which
    the extrapolated SDIRK stage can carry past rest), the column takes backward Euler over
    the whole step, which stops a held cell exactly.  An x-uniform steady state is a fixed point of W (and H leaves it
    alone), so the relaxation to (4.17) has no splitting error left: the split explicit routes
    tried before did not pass its test (``docs/theory.md``).  Δt is then the smaller of the
    Courant step and the forward-Euler bound of the explicit part, with the y-faces counted at
    Δ² = 2ΔxΔy (the Gershgorin radius of the mixed terms), which scales as Δy, not Δy².

    ``viscous_stepping: auto`` (the default) takes W for each step where it lets Δt grow by
    more than ``kernels.AUTO_GAIN`` = 2, since a step with W costs 1.4–1.7 explicit steps (two
    W half steps, each two backward-Euler column solves of one or two Newton iterations; per
    step over the first 200 steps, 2026-12-25, ``machine_unit_s`` 1.38: 1.67 and 1.65 times the
    explicit step on X1's 15 mm Coulomb channel at 4 × 128 and 4 × 512 cells, 1.53 and 1.36 on
    X4's viscous box release between Coulomb walls at 100 × 40 and 200 × 80 cells; the
    figures were 1.3–2.6 on 2026-12-24, before the explicit kernels swept all rows in one pass);
    ``explicit`` never, ``implicit`` always (two-dimensional viscous runs only).  Its columns
    are shared between ``threads`` like the rows of the other sweeps, with the same frames to
    the bit: a perturbed 16 × 512 channel (W = 15 mm, 0.1 s, 710 steps, all with W) took
    1.8–2.1 s wall on two threads against 3.0–3.2 s on one (three interleaved pairs).  On the
    shipped grids of Figures X1–X4 ``auto`` steps explicitly, to the bit.  Where the limit
    binds it pays (2026-12-24, ``machine_unit_s`` 1.73–1.76, CPU of ``simulate``).  X1's
    channels relaxing for 0.2 s from plug flow between Coulomb walls of 3.3°: W = 15 mm on 128
    cells across (0.12 mm) 1886 → 351 steps, 0.72 → 0.21 s; on 512 cells (0.03 mm)
    28476 → 1394 steps, 42.0 → 3.0 s; W = 100 mm on 512 cells 877 → 262 steps, 1.21 → 0.59 s;
    the velocities agree to 4e-9–2e-7 of the largest.  The relaxation to (4.17) on 0.078 mm
    cells (h₀ = 1 mm, 0.6–0.7 s, W forced): 7164–8358 → 822–959 steps, 2.6–3.6 → 0.40–0.57 s,
    with the same distance from (4.17) (3.0e-4 and 2.4e-4 of ū₀).  On square cells the
    explicit x terms keep Δt near the old limit, and ``auto`` stays explicit (a box release on
    0.5 mm cells: 1501 against 1951 steps, at 2.8 times the CPU per step).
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
    implicit: bool = False,
) -> None:
    """Add the viscous rates of (hū, hv̄) on the interior cells, from the ghost-padded h, ū, v̄, to ``rate[1:]``.

    ``rate`` is the (3, ny, nx) rate of the flux (:func:`.flux.flux_divergence`), which this
    completes; ``walls`` and ``wall_law`` are the ``kind`` and ``law`` of a :class:`.wall_traction.WallTraction`.
    The loops are the compiled
    :func:`.kernels.viscous_x` and :func:`.kernels.viscous_y` (the no-slip wall stress,
    σ_ns = ½ν h₁^{3/2}(9ū₁ − ū₂)/(3Δy), capped at ½ tan ζ_w g cos ζ h₁² for Coulomb walls).
    With ``implicit``, the part a step with the column operator keeps explicit: without the
    cross-channel normal derivatives and the wall traction (module docstring).
    """
    g = GHOSTS
    wall_sign = -1.0 if walls == kernels.WALL_NO_SLIP else 1.0
    kernels.viscous_x(h, u, v, g if two_dimensional else 0, g, nu, dx, dy, two_dimensional, wall_sign, rate, threads=1)
    if two_dimensional:
        kernels.viscous_y(h, u, v, g, nu, dx, dy, walls, wall_law, implicit, rate, threads=1)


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
