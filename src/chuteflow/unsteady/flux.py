r"""The hyperbolic part of (3.7)–(3.9): a central-upwind finite-volume flux divergence.

The transport terms are, with g' = g cos ζ and χ = 1,

.. math::

    \partial_t \mathbf q + \partial_x \mathbf F(\mathbf q) + \partial_y \mathbf G(\mathbf q) = \dots,
    \quad \mathbf q = (h, h\bar u, h\bar v),
    \quad \mathbf F = (h\bar u,\ h\bar u^2 + \tfrac12 g' h^2,\ h\bar u\bar v),

and G the same with the roles of ū and v̄ exchanged.

Reconstruction
    MP5 (Suresh & Huynh 1997) in the primitive variables (h, ū, v̄), cell by cell and direction
    by direction: the fifth-order upwind-biased interpolant of five cells,

    .. math:: q_{i+1/2}^{L} = (2q_{i-2} - 13q_{i-1} + 47q_i + 27q_{i+1} - 3q_{i+2})/60,

    brought back into Suresh & Huynh's monotonicity-preserving interval (α = 4, the
    curvatures limited by minmod of four) where it leaves it, and q_{i−1/2}^+ the mirror
    image.  Unlike a TVD limiter it keeps smooth extrema: at 50 cells per wavelength of the
    roll-wave benchmark of ``benchmarks/bench_peers.py`` its error against PyClaw's 4000-cell
    reference was 1.0e-3, against 0.023 with the Koren-limited κ = 1/3 reconstruction used
    before and 0.011 for PyClaw's own MC-limited scheme.  MP5 alone does not keep h ≥ 0 (see
    Flux), so a cell with a dry cell among itself and its two neighbours, or whose MP5
    thickness would be negative on a face, takes the Koren-limited κ = 1/3 reconstruction
    instead, and where MP5's two face thicknesses sum to more than 2.5 h̄_i they are moved
    towards Koren's just far enough to sum to 2.5 h̄_i (the velocities keep MP5's).  Koren's,
    with Δ₋ = q_i − q_{i−1}, Δ₊ = q_{i+1} − q_i, are

    .. math:: q_{i+1/2}^- = q_i + \operatorname{minmod}(Δ_+,\ Δ_-,\ (Δ_- + 2Δ_+)/6),\quad
              q_{i-1/2}^+ = q_i - \operatorname{minmod}(Δ_-,\ Δ_+,\ (Δ_+ + 2Δ_-)/6),

    which lie between the two neighbouring cell values, so h ≥ 0 on every face, and whose two
    face thicknesses sum to at most 2.5 h̄_i (the two limited offsets differ by at most half the
    smaller one-sided difference, which is at most h̄_i).  On the 1-D dam break this budget
    costs MP5 some of its gain in the thin tip (with the HLL flux, L1 1.77e-4 at 1600 cells,
    against 1.51e-4 without it and Koren's 3.41e-4) and gives the guarantee below.
    An MP5 face value may pass the two cell values by half a second difference (an
    accepted extremum), which the time-step bound allows for (:func:`.kernels.time_step_rates`).
    MP5 is fifth order for cell averages, but ū is (hū)/h of averages, which differs from the
    average of ū by O(Δx²), so the flux divergence of a smooth flow, and a smooth run, are
    second order, with an error constant far below the limited κ = 1/3 scheme's.
    The incline is flat (the slope enters only as the source g h sin ζ),
    so the hydrostatic reconstruction of Kurganov & Petrova (2007) and Basilisk's
    ``saint-venant.h`` reduces to this one and there is no bed-slope term to balance: a
    uniform state has identical fluxes on every face and stays uniform to the last bit
    (the steady uniform flows of test (b)).

Flux
    The central-upwind flux of Kurganov, Noelle & Petrova (2001) / Kurganov & Petrova
    (2007) for h and the normal momentum, with the one-sided local speeds
    a⁺ = max(u⁻ + c⁻, u⁺ + c⁺, 0), a⁻ = min(u⁻ − c⁻, u⁺ − c⁺, 0), c = √(g'h), and the
    anti-diffusion term of Kurganov & Lin (2007):

    .. math:: F = \frac{a^+ F(q^-) - a^- F(q^+) + a^+ a^-(q^+ - q^- - \delta q)}{a^+ - a^-},\quad
              \delta q = \operatorname{minmod}(q^+ - q^*,\ q^* - q^-),\quad
              q^* = \frac{a^+ q^+ - a^- q^- - (F(q^+) - F(q^-))}{a^+ - a^-},

    q* the mean state of the Riemann fan.  Without δq the flux is HLL's; δq is the jump across
    the fan of a minmod-limited linear profile of its state, so HLL's numerical diffusion is
    reduced by at most half and never reversed.  On the 1-D dam break of
    ``benchmarks/bench_peers.py`` it cuts the L1 error on every grid by 1.45–1.52 (5.75e-5
    against 8.73e-5 at 3200 cells), as Roe's solver beats HLLE by 2 in PyClaw there; on the
    roll waves it changes the error by less than 0.1 %.
    A forward-Euler stage keeps h ≥ 0 under the Courant condition
    σ = Δt (max a_x/Δx + max a_y/Δy) ≤ 0.4.  For the mass flux H, with w = h* the fan's mean
    thickness, H_HLL = q⁻ + a⁻(w − h⁻) = q⁺ + a⁺(w − h⁺), and a⁻ h⁺ ≤ H_HLL ≤ a⁺ h⁻ since
    a⁻ ≤ ū ≤ a⁺ on both sides.  δh > 0 needs h⁻ < w < h⁺ and is at most w − h⁻, so it only
    raises H, to at most q⁻ − (a⁻)²(w − h⁻)/(a⁺ − a⁻) ≤ a⁺ h⁻; δh < 0 needs h⁺ < w < h⁻, and
    lowers H to no less than q⁺ + (a⁺)²(w − h⁺)/(a⁺ − a⁻) ≥ a⁻ h⁺.  So a⁻ h⁺ ≤ H ≤ a⁺ h⁻ on
    every face with the anti-diffusion term too, and in the new h̄_i the cell's own
    two face values, h_{i−1/2}^+ and h_{i+1/2}^−, lose at most Δt a/Δx times themselves while
    the neighbours' can only add (the argument of Kurganov & Petrova 2007, Theorem 2.1):
    h̄_i^{n+1} ≥ h̄_i − σ(h_{i−1/2}^+ + h_{i+1/2}^−) ≥ 0 when the face thicknesses are
    ≥ 0 and sum to at most 2.5 h̄_i, as the reconstruction above ensures (in two dimensions the
    cell average is split between the x and y updates in proportion to their Courant
    numbers).  A linear reconstruction has the sum 2 h̄_i, hence the 1/2 of the paper; MP5's
    can be far larger next to a nearly dry cell.  It holds for ``cfl`` ≤ 0.4; for larger
    values the time loop retries a step with half the Δt if h < 0.
    The tangential momentum is carried by the mass flux and upwinded by its sign, the
    contact (shear) wave of the HLLC solver.  The plain central-upwind flux would
    instead diffuse the tangential velocity with a numerical viscosity ≈ c Δy, which
    near a sidewall is several times the physical ν h^{1/2} of (3.1) and would spoil
    the cross-channel profile of (4.17); with contact upwinding a flow ū(y), v̄ = 0,
    h = h₀ has zero flux across every y-face, exactly.

Dry bed
    A cell with h = 0 between two others with h = 0 has zero face states, whatever its
    velocities (the reconstruction's dry bed), and a face between two zero states has zero flux
    and speed, which the central-upwind formula gives exactly.  So the x-sweep reconstructs a
    line of cells only from two before its first non-zero h to two after its last, and sets
    the fluxes and speeds beyond them to zero (:func:`.kernels._x_pass`): the same rates, bit
    for bit, for less work where a flow has not yet reached (an avalanche released on a dry
    chute, the dam break's bed ahead of its front).  On the peers' 1-D dam break, over its
    first 40 steps (best of 30 repeats, two sets each), a step took 14.7 against 16.8 µs on 200
    cells and 38.5 against 49.4 µs on 800 (2026-12-25, ``machine_unit_s`` about 1.2).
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

    Returns (rate of q, max speed on x-faces, max speed on y-faces, the fluxes of (h, hū, hv̄)
    through the x = 0 and x = L faces of each row, shape (3, 2, ny): the first component is the
    volume flux per unit width).
    """
    g = GHOSTS
    ny = h.shape[0] - 2 * g if two_dimensional else h.shape[0]
    nx = h.shape[1] - 2 * g
    rate = np.zeros((3, ny, nx))
    speeds = np.empty(ny)
    boundary_flux = np.empty((3, 2, ny))
    kernels.x_sweep(h, u, v, g if two_dimensional else 0, g, g_normal, dx, rate, speeds, boundary_flux, threads=1)
    speed_x = float(speeds.max())
    speed_y = 0.0
    if two_dimensional:
        speeds = np.empty(ny + 1)
        kernels.y_sweep(h, u, v, g, g_normal, dy, rate, speeds, threads=1)
        speed_y = float(speeds.max())
    return rate, speed_x, speed_y, boundary_flux
