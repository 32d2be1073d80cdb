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

from chuteflow.unsteady.boundaries import GHOSTS

_TINY = np.finfo(float).tiny


def _take(array: np.ndarray, start: int, stop: int | None, axis: int) -> np.ndarray:
    index = [slice(None)] * array.ndim
    index[axis] = slice(start, stop)
    return array[tuple(index)]


def face_offsets(values: np.ndarray, axis: int) -> tuple[np.ndarray, np.ndarray]:
    """Koren-limited offsets of all but the end cells (module docstring): (q_{i+1/2}^- − q_i, q_i − q_{i−1/2}^+)."""
    diff = np.diff(values, axis=axis)
    minus, plus = _take(diff, 0, -1, axis), _take(diff, 1, None, axis)
    bound = np.minimum(np.abs(minus), np.abs(plus)) * (minus * plus > 0.0)
    sign = np.sign(plus)
    right = sign * np.minimum(bound, np.abs(minus + 2.0 * plus) * (1.0 / 6.0))
    left = sign * np.minimum(bound, np.abs(plus + 2.0 * minus) * (1.0 / 6.0))
    return right, left


def central_upwind_flux(left, right, g_normal: float):
    """Fluxes (h, normal momentum, tangential momentum) and |speed| at faces.

    ``left`` and ``right`` are (h, normal velocity, tangential velocity) on the two sides.
    """
    h_l, n_l, t_l = left
    h_r, n_r, t_r = right
    c_l = np.sqrt(g_normal * h_l)
    c_r = np.sqrt(g_normal * h_r)
    a_plus = np.maximum(np.maximum(n_l + c_l, n_r + c_r), 0.0)
    a_minus = np.minimum(np.minimum(n_l - c_l, n_r - c_r), 0.0)
    inverse_span = 1.0 / np.maximum(a_plus - a_minus, _TINY)
    q_l = h_l * n_l
    q_r = h_r * n_r
    product = a_plus * a_minus
    mass = (a_plus * q_l - a_minus * q_r + product * (h_r - h_l)) * inverse_span
    normal = (
        a_plus * (q_l * n_l + 0.5 * g_normal * h_l * h_l)
        - a_minus * (q_r * n_r + 0.5 * g_normal * h_r * h_r)
        + product * (q_r - q_l)
    ) * inverse_span
    tangential = np.maximum(mass, 0.0) * t_l + np.minimum(mass, 0.0) * t_r
    return mass, normal, tangential, np.maximum(a_plus, -a_minus)


def _face_fluxes(primitive: np.ndarray, axis: int, g_normal: float):
    """Fluxes at the faces between the interior cells and their first ghosts along ``axis``.

    ``primitive`` is (h, normal velocity, tangential velocity) with :data:`GHOSTS` cells on
    each side along ``axis``; the result has one more entry than interior cells.
    """
    right_offset, left_offset = face_offsets(primitive, axis + 1)  # cells 1 … n + 2G − 2
    inner = _take(primitive, 1, -1, axis + 1)
    left = _take(inner, 0, -1, axis + 1) + _take(right_offset, 0, -1, axis + 1)
    right = _take(inner, 1, None, axis + 1) - _take(left_offset, 1, None, axis + 1)
    return central_upwind_flux(left, right, g_normal)


def flux_divergence(h: np.ndarray, u: np.ndarray, v: np.ndarray, dx: float, dy: float,
                    two_dimensional: bool, g_normal: float, inflow: bool = False):
    """−∂F/∂x − ∂G/∂y on the interior cells, from the ghost-padded h, ū, v̄.

    With ``inflow`` the x = 0 face carries the physical flux F of the boundary state held
    in the first ghost cell (h_b, ū_b = q/h_b, v̄ = 0): its mass flux is the imposed q
    exactly, whatever the interior state.  (The central-upwind flux there would blend the
    boundary state with the interior one and, once the walls have slowed and thickened the
    flow, let through less than q.)

    Returns (rate of q, max speed on x-faces, max speed on y-faces, volume flux per unit
    width through the x = 0 and x = L faces per row).
    """
    g = GHOSTS
    rows = slice(g, -g) if two_dimensional else slice(None)
    x_prim = np.stack([h[rows], u[rows], v[rows]])
    mass, normal, tangential, speed = _face_fluxes(x_prim, 1, g_normal)
    if inflow:
        h_b, u_b = x_prim[0, :, g - 1], x_prim[1, :, g - 1]
        mass[:, 0] = h_b * u_b
        normal[:, 0] = mass[:, 0] * u_b + 0.5 * g_normal * h_b * h_b
        tangential[:, 0] = 0.0
    rate = np.empty((3,) + mass[:, 1:].shape)
    rate[0] = (mass[:, :-1] - mass[:, 1:]) / dx
    rate[1] = (normal[:, :-1] - normal[:, 1:]) / dx
    rate[2] = (tangential[:, :-1] - tangential[:, 1:]) / dx
    boundary_mass = (mass[:, 0], mass[:, -1])
    speed_x = float(speed.max())
    speed_y = 0.0
    if two_dimensional:
        y_prim = np.stack([h[:, g:-g], v[:, g:-g], u[:, g:-g]])
        mass, normal, tangential, speed = _face_fluxes(y_prim, 0, g_normal)
        rate[0] += (mass[:-1] - mass[1:]) / dy
        rate[2] += (normal[:-1] - normal[1:]) / dy
        rate[1] += (tangential[:-1] - tangential[1:]) / dy
        speed_y = float(speed.max())
    return rate, speed_x, speed_y, boundary_mass
