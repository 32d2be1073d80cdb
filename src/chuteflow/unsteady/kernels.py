r"""Compiled (numba) loops of the time step: the x and y flux sweeps, the viscous stress, the sources.

Each kernel is the per-cell form of the scheme its caller documents: :mod:`.flux`
(Koren κ = 1/3 reconstruction and central-upwind flux), :mod:`.viscous` (the stress (3.1) on
faces and the wall traction (4.11), (4.19)) and :mod:`.sources` (the implicit gravity and
friction update of (2.4)–(2.6) and its midpoint step).  The arrays are the ghost-padded
fields of :mod:`.boundaries`; the result arrays cover the interior cells.  ``cache=True``
keeps the compiled code on disk beside this file, so only the first run after an install
compiles (about 4 s of CPU here).
"""

import math

import numpy as np
from numba import njit

_TINY = np.finfo(np.float64).tiny
DRY = 1e-10
"""DRY_THICKNESS_M of :mod:`.grid` (a cell with h at most this is dry); repeated as a compile-time constant."""

WALL_FRICTIONLESS, WALL_NO_SLIP, WALL_COULOMB = 0, 1, 2
"""Wall kinds as the viscous kernel takes them."""


@njit(cache=True, inline="always")
def _offsets(a, b, c):
    """Koren-limited (q_{i+1/2}^- − q_i, q_i − q_{i−1/2}^+) of the cell b between a and c."""
    minus = b - a
    plus = c - b
    if minus * plus <= 0.0:
        return 0.0, 0.0
    bound = min(abs(minus), abs(plus))
    sign = 1.0 if plus > 0.0 else -1.0
    return sign * min(bound, abs(minus + 2.0 * plus) / 6.0), sign * min(bound, abs(plus + 2.0 * minus) / 6.0)


@njit(cache=True, inline="always")
def _central_upwind(h_l, n_l, t_l, h_r, n_r, t_r, g):
    """Mass, normal- and tangential-momentum flux and the largest |speed| at one face (:func:`.flux.central_upwind_flux`)."""
    c_l = math.sqrt(g * h_l)
    c_r = math.sqrt(g * h_r)
    a_plus = max(n_l + c_l, n_r + c_r, 0.0)
    a_minus = min(n_l - c_l, n_r - c_r, 0.0)
    inverse_span = 1.0 / max(a_plus - a_minus, _TINY)
    q_l = h_l * n_l
    q_r = h_r * n_r
    product = a_plus * a_minus
    mass = (a_plus * q_l - a_minus * q_r + product * (h_r - h_l)) * inverse_span
    normal = (a_plus * (q_l * n_l + 0.5 * g * h_l * h_l) - a_minus * (q_r * n_r + 0.5 * g * h_r * h_r)
              + product * (q_r - q_l)) * inverse_span
    tangential = max(mass, 0.0) * t_l + min(mass, 0.0) * t_r
    return mass, normal, tangential, max(a_plus, -a_minus)


@njit(cache=True, inline="always")
def _face(h, n, t, i0, i1, i2, i3, g):
    """The flux between cells i1 and i2 of one line (i0, i3 their outer neighbours), from the reconstruction."""
    rh, _ = _offsets(h[i0], h[i1], h[i2])
    rn, _ = _offsets(n[i0], n[i1], n[i2])
    rt, _ = _offsets(t[i0], t[i1], t[i2])
    _, lh = _offsets(h[i1], h[i2], h[i3])
    _, ln = _offsets(n[i1], n[i2], n[i3])
    _, lt = _offsets(t[i1], t[i2], t[i3])
    return _central_upwind(h[i1] + rh, n[i1] + rn, t[i1] + rt, h[i2] - lh, n[i2] - ln, t[i2] - lt, g)


@njit(cache=True)
def x_sweep(h, u, v, row0, ghosts, g, dx, inflow, rate, speeds, boundary_mass):
    """Add −∂F/∂x to ``rate`` (3, ny, nx) from the padded fields; per row, the largest x-face speed
    into ``speeds`` and the mass flux through x = 0 and x = L into ``boundary_mass`` (2, ny).

    Rows ``row0 … row0 + ny − 1`` of the padded arrays are the interior rows.  With ``inflow``
    the x = 0 face carries the physical flux of the first ghost cell's state (:func:`.flux.flux_divergence`).
    """
    ny, nx = rate.shape[1], rate.shape[2]
    for j in range(ny):
        row = row0 + j
        hr, ur, vr = h[row], u[row], v[row]
        largest = 0.0
        for k in range(nx + 1):  # the face between padded columns ghosts − 1 + k and ghosts + k
            i = ghosts - 1 + k
            mass, normal, tangential, speed = _face(hr, ur, vr, i - 1, i, i + 1, i + 2, g)
            if inflow and k == 0:
                mass = hr[i] * ur[i]
                normal = mass * ur[i] + 0.5 * g * hr[i] * hr[i]
                tangential = 0.0
            largest = max(largest, speed)
            if k > 0:
                rate[0, j, k - 1] -= mass / dx
                rate[1, j, k - 1] -= normal / dx
                rate[2, j, k - 1] -= tangential / dx
            else:
                boundary_mass[0, j] = mass
            if k < nx:
                rate[0, j, k] += mass / dx
                rate[1, j, k] += normal / dx
                rate[2, j, k] += tangential / dx
            else:
                boundary_mass[1, j] = mass
        speeds[j] = largest


@njit(cache=True)
def y_sweep(h, u, v, ghosts, g, dy, rate, speeds):
    """Add −∂G/∂y to ``rate`` (3, ny, nx) from the padded fields; per column, the largest y-face speed."""
    ny, nx = rate.shape[1], rate.shape[2]
    for i in range(nx):
        col = ghosts + i
        hc, vc, uc = h[:, col], v[:, col], u[:, col]
        largest = 0.0
        for m in range(ny + 1):  # the face between padded rows ghosts − 1 + m and ghosts + m
            r = ghosts - 1 + m
            mass, normal, tangential, speed = _face(hc, vc, uc, r - 1, r, r + 1, r + 2, g)
            largest = max(largest, speed)
            if m > 0:
                rate[0, m - 1, i] -= mass / dy
                rate[2, m - 1, i] -= normal / dy
                rate[1, m - 1, i] -= tangential / dy
            if m < ny:
                rate[0, m, i] += mass / dy
                rate[2, m, i] += normal / dy
                rate[1, m, i] += tangential / dy
        speeds[i] = largest


@njit(cache=True, inline="always")
def _face_power(a, b):
    """h̄^{3/2} of the harmonic mean of two cells' thicknesses."""
    return (2.0 * a * b / max(a + b, _TINY)) ** 1.5


@njit(cache=True, inline="always")
def _wall_stress(h1, u1, u2, nu, dy, walls, wall_mu):
    """σ_xy at a wall, outward sign (:func:`.viscous.wall_stress`)."""
    if walls == WALL_FRICTIONLESS:
        return 0.0
    no_slip = nu * h1**1.5 * (9.0 * u1 - u2) / (6.0 * dy)
    if walls == WALL_NO_SLIP:
        return no_slip
    bound = 0.5 * wall_mu * h1 * h1
    return min(max(no_slip, -bound), bound)


@njit(cache=True)
def viscous_x(h, u, v, row0, ghosts, nu, dx, dy, two_dimensional, wall_sign, rate):
    """Add the x-face part of the viscous rates (:func:`.viscous.viscous_rate`) to ``rate[1:]``.

    ``wall_sign`` is −1 for no-slip walls (the ghost velocity of a wall at rest, used by the
    tangential derivatives), else +1.
    """
    ny, nx = rate.shape[1], rate.shape[2]
    nyp = h.shape[0]
    for j in range(ny):
        row = row0 + j
        for k in range(nx + 1):
            i = ghosts - 1 + k
            coefficient = nu * _face_power(h[row, i], h[row, i + 1])
            sigma_xx = coefficient * (u[row, i + 1] - u[row, i]) / dx
            sigma_xy = 0.0
            if two_dimensional:
                up = row + 1
                down = row - 1
                s_up = wall_sign if up >= nyp - ghosts else 1.0
                s_down = wall_sign if down < ghosts else 1.0
                du_dy = 0.25 * ((s_up * u[up, i] - s_down * u[down, i])
                                + (s_up * u[up, i + 1] - s_down * u[down, i + 1])) / dy
                sigma_xy = 0.5 * coefficient * (du_dy + (v[row, i + 1] - v[row, i]) / dx)
            if k > 0:
                rate[1, j, k - 1] += sigma_xx / dx
                rate[2, j, k - 1] += sigma_xy / dx
            if k < nx:
                rate[1, j, k] -= sigma_xx / dx
                rate[2, j, k] -= sigma_xy / dx


@njit(cache=True)
def viscous_y(h, u, v, ghosts, nu, dx, dy, walls, wall_mu, rate):
    """Add the y-face part of the viscous rates, with the wall traction on the wall faces, to ``rate[1:]``."""
    ny, nx = rate.shape[1], rate.shape[2]
    for i in range(nx):
        col = ghosts + i
        for m in range(ny + 1):
            r = ghosts - 1 + m
            if m == 0:
                sigma_yx = _wall_stress(h[ghosts, col], u[ghosts, col], u[ghosts + 1, col], nu, dy, walls, wall_mu)
                sigma_yy = nu * _face_power(h[r, col], h[r + 1, col]) * (v[r + 1, col] - v[r, col]) / dy
            elif m == ny:
                top = ghosts + ny - 1
                sigma_yx = -_wall_stress(h[top, col], u[top, col], u[top - 1, col], nu, dy, walls, wall_mu)
                sigma_yy = nu * _face_power(h[r, col], h[r + 1, col]) * (v[r + 1, col] - v[r, col]) / dy
            else:
                coefficient = nu * _face_power(h[r, col], h[r + 1, col])
                dv_dx = 0.25 * ((v[r, col + 1] - v[r, col - 1]) + (v[r + 1, col + 1] - v[r + 1, col - 1])) / dx
                sigma_yx = 0.5 * coefficient * ((u[r + 1, col] - u[r, col]) / dy + dv_dx)
                sigma_yy = coefficient * (v[r + 1, col] - v[r, col]) / dy
            if m > 0:
                rate[1, m - 1, i] += sigma_yx / dy
                rate[2, m - 1, i] += sigma_yy / dy
            if m < ny:
                rate[1, m, i] -= sigma_yx / dy
                rate[2, m, i] -= sigma_yy / dy


@njit(cache=True, inline="always")
def _backward_euler(h, hu, hv, dt, g_normal, g_along, mu1, mu2, speed_scale, wall_loss):
    """(hū, hv̄) after Δt of the implicit (backward-Euler) update of :mod:`.sources` in one cell.

    ``wall_loss`` is Δt tan ζ_w g cos ζ h/(2Δy) in a wall row of an inviscid Coulomb-wall run, else 0.
    """
    if h <= DRY:
        return 0.0, 0.0
    u = hu / h + dt * g_along
    v = hv / h
    drive = math.hypot(u, v)
    damping = dt * g_normal
    if drive <= damping * mu1:
        speed = 0.0
    elif speed_scale == 0.0:
        speed = drive - damping * mu1
    else:
        a = speed_scale * h**1.5
        b = a + damping * mu2 - drive
        c = a * (damping * mu1 - drive)
        root = math.sqrt(max(b * b - 4.0 * c, 0.0))
        speed = -2.0 * c / max(b + root, _TINY) if b > 0.0 else 0.5 * (root - b)
    ratio = speed / max(drive, _TINY)
    u *= ratio
    v *= ratio
    if wall_loss > 0.0:
        u = math.copysign(max(abs(u) - wall_loss, 0.0), u)
    return h * u, h * v


@njit(cache=True)
def sources(q, dt, g_normal, g_along, mu1, mu2, speed_scale, wall_coefficient, out):
    """Gravity and friction over Δt into ``out``: the implicit-midpoint step of
    :meth:`.sources.Sources.step` (backward Euler over Δt where the half step stops the cell
    or turns its velocity); h is copied.  ``wall_coefficient`` is
    tan ζ_w g cos ζ/(2Δy) of inviscid Coulomb walls, applied to the first and last rows."""
    ny, nx = q.shape[1], q.shape[2]
    for j in range(ny):
        wall = wall_coefficient if (j == 0 or j == ny - 1) else 0.0
        for i in range(nx):
            h, hu, hv = q[0, j, i], q[1, j, i], q[2, j, i]
            out[0, j, i] = h
            half_u, half_v = _backward_euler(
                h, hu, hv, 0.5 * dt, g_normal, g_along, mu1, mu2, speed_scale, 0.5 * dt * wall * h)
            new_u = 2.0 * half_u - hu
            new_v = 2.0 * half_v - hv
            if half_u * new_u + half_v * new_v <= 0.0:
                new_u, new_v = _backward_euler(h, hu, hv, dt, g_normal, g_along, mu1, mu2, speed_scale, dt * wall * h)
            out[1, j, i] = new_u
            out[2, j, i] = new_v
