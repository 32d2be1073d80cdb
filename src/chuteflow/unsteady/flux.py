r"""The hyperbolic part of (3.7)–(3.9): a central-upwind finite-volume flux divergence.

The transport terms are, with g' = g cos ζ and χ = 1,

.. math::

    \partial_t \mathbf q + \partial_x \mathbf F(\mathbf q) + \partial_y \mathbf G(\mathbf q) = \dots,
    \quad \mathbf q = (h, h\bar u, h\bar v),
    \quad \mathbf F = (h\bar u,\ h\bar u^2 + \tfrac12 g' h^2,\ h\bar u\bar v),

and G the same with the roles of ū and v̄ exchanged.

Reconstruction
    Piecewise quadratic-upwind (κ = 1/3) in the primitive variables (h, ū, v̄), limited
    with Koren's limiter (Koren 1993): with the one-sided differences Δ₋ = q_i − q_{i−1},
    Δ₊ = q_{i+1} − q_i, the face values are

    .. math:: q_{i+1/2}^- = q_i + \operatorname{minmod}(Δ_+,\ Δ_-,\ (Δ_- + 2Δ_+)/6),\quad
              q_{i-1/2}^+ = q_i - \operatorname{minmod}(Δ_-,\ Δ_+,\ (Δ_+ + 2Δ_-)/6).

    Where the fields are smooth the third term is taken, the unlimited κ = 1/3 scheme: third
    order in space, whose leading error is dissipative, so the phase of a wave train is
    much better kept than with a centred-slope (second-order) reconstruction; on the
    roll-wave benchmark of ``benchmarks/bench_peers.py`` this cut the error at 50 cells per
    wavelength from 0.10 to 0.023.  At extrema and fronts the value is the cell value
    (first order).  A face value lies between the two neighbouring cell values, so it is
    never negative.  The incline is flat (the slope enters only as the source g h sin ζ),
    so the hydrostatic reconstruction of Kurganov & Petrova (2007) and Basilisk's
    ``saint-venant.h`` reduces to this one and there is no bed-slope term to balance: a
    uniform state has identical fluxes on every face and stays uniform to the last bit
    (the steady uniform flows of test (b)).

Flux
    The central-upwind flux of Kurganov, Noelle & Petrova (2001) / Kurganov & Petrova
    (2007) for h and the normal momentum, with the one-sided local speeds
    a⁺ = max(u⁻ + c⁻, u⁺ + c⁺, 0), a⁻ = min(u⁻ − c⁻, u⁺ − c⁺, 0), c = √(g'h),

    .. math:: F = \frac{a^+ F(q^-) - a^- F(q^+) + a^+ a^-(q^+ - q^-)}{a^+ - a^-}.

    With face values h ≥ 0 a forward-Euler stage keeps h ≥ 0 under the Courant condition
    Δt (max a_x/Δx + max a_y/Δy) ≤ 1/2: the argument of Kurganov & Petrova (2007,
    Theorem 2.1), with the cell average split between the x and y updates in proportion
    to their Courant numbers.  It holds for ``cfl`` ≤ 0.5; for larger values the time loop
    retries a step with half the Δt if h < 0.
    The tangential momentum is carried by the mass flux and upwinded by its sign, the
    contact (shear) wave of the HLLC solver.  The plain central-upwind flux would
    instead diffuse the tangential velocity with a numerical viscosity ≈ c Δy, which
    near a sidewall is several times the physical ν h^{1/2} of (3.1) and would spoil
    the cross-channel profile of (4.17); with contact upwinding a flow ū(y), v̄ = 0,
    h = h₀ has zero flux across every y-face, exactly.
"""

import numpy as np

from chuteflow.unsteady import kernels
from chuteflow.unsteady.boundaries import GHOSTS


def flux_divergence(
    h: np.ndarray,
    u: np.ndarray,
    v: np.ndarray,
    dx: float,
    dy: float,
    two_dimensional: bool,
    g_normal: float,
):
    """−∂F/∂x − ∂G/∂y on the interior cells, from the ghost-padded h, ū, v̄ (the compiled sweeps of
    :mod:`chuteflow.unsteady.kernels`).  Every face, the boundary faces included, carries the
    central-upwind flux of its two reconstructed states; an inflow boundary then replaces that
    of its face (:func:`.boundaries.inflow_face`).

    Returns (rate of q, max speed on x-faces, max speed on y-faces, volume flux per unit
    width through the x = 0 and x = L faces per row, shape (2, ny)).
    """
    g = GHOSTS
    ny = h.shape[0] - 2 * g if two_dimensional else h.shape[0]
    nx = h.shape[1] - 2 * g
    rate = np.zeros((3, ny, nx))
    speeds = np.empty(ny)
    boundary_mass = np.empty((2, ny))
    kernels.x_sweep(h, u, v, g if two_dimensional else 0, g, g_normal, dx, rate, speeds, boundary_mass, threads=1)
    speed_x = float(speeds.max())
    speed_y = 0.0
    if two_dimensional:
        speeds = np.empty(nx)
        kernels.y_sweep(h, u, v, g, g_normal, dy, rate, speeds, threads=1)
        speed_y = float(speeds.max())
    return rate, speed_x, speed_y, boundary_mass
