r"""Compiled (numba) loops of the time step: the x and y flux sweeps, the viscous stress, the sources.

Each kernel is the per-cell form of the scheme its caller documents: :mod:`.flux` (MP5
reconstruction, Koren's κ = 1/3 next to a dry bed, and the central-upwind flux with Kurganov &
Lin's anti-diffusion term),
:mod:`.viscous` (the stress (3.1) on faces and the wall traction (4.11), (4.19)) and
:mod:`.sources` (the implicit gravity and friction update of (2.4)–(2.6) and its midpoint
step). The arrays are the ghost-padded fields of :mod:`.boundaries`; the result arrays cover
the interior cells. ``cache=True`` keeps the compiled code on disk beside this file, so only
the first run after an install compiles (about 90 s of CPU on the shared two-core machine,
2026-12-25: 89 s, against 77 s before the line passes of that day);
later imports load it (:func:`_load`), and numba's import and the loading of the machine code
are most of a run's start-up (0.5–0.8 s of CPU for the whole of a small ``chuteflow simulate``
there, 2026-12-25, at ``machine_unit_s`` 1.8).

The flux sweeps, the viscous stresses and the time-step bound are written so that the compiler
can vectorise them: a line is swept in passes (for the flux: reconstruct every cell, then the
flux of every face, then each cell's difference), each with no dependence from one cell to the
next.  The line is the padded fields in C order, so that a pass runs over several rows of a
narrow channel at once (stencils one cell apart along x, one padded row apart along y), and the
ghost cells between two rows' interior cells are swept too, their results unused.  Inside such
a pass the arrays are read and written through views that begin at the pass's first cell,
indexed from 0: an index offset by a number known only at run time (a thread's first row or
column, a pass's start on the line, or the ghost count passed into a threaded loop) keeps
numba's negative-index wraparound in the loop, which stops it being vectorised (4–6 ns a cell
against 0.6 for the view, measured on a row's rate update).  A pass's work array is shaped
(quantities, rows, padded row), and a row's results are read back as ``work[c, r, k]``, which
vectorises as the view does, without one: each view's creation and release are two atomic
reference counts, which a row of a narrow channel pays for more than for its arithmetic (43 %
of X1's step, 4 cells by 64 rows, when each row took its own views).  The views that remain
are a pass's: the shifted cells of the reconstruction's stencil, and the work array's rows.  The
functions that make them (:func:`_reconstruct_cells`, :func:`_x_pass`, :func:`_y_pass`, and so
:func:`_y_block`, :func:`_viscous_x_faces` and :func:`_viscous_y_faces`, the viscous stresses'
line passes) allocate nothing and are given every array by their callers, which hold it for the
call, so they are compiled without numba's reference counting (``_nrt=False``, an option of the
numba release pinned in ``constraints.txt``).  On a channel of 4 × 8 cells their views had made
58 % of the atomic reference counts of a step (1336 of about 2300, counted with gdb), and those
counts about half of its CPU (perf, 2026-12-25).  Indexing the stencil from a run-time offset
instead of through views was slower: scalar with a signed offset (3.4 against 0.3 ns a cell),
and vectorised worse with an unsigned one.  The loops that dominate a step take a ``threads``
argument and split their rows (the flux sweeps, the viscous stresses, the sources, the time-step
bound, the stage update) or columns (the column operator) into that many blocks under
``prange``; with one thread, or a one-dimensional run, they are the serial loop and start no
thread.  The thread count is passed in, not read with ``numba.get_num_threads()``: a function
that calls that cannot be cached on disk.
"""

import math
from contextlib import contextmanager
from pathlib import Path

import numpy as np
from numba import njit, prange

_TINY = np.finfo(np.float64).tiny
_EPSILON = np.finfo(np.float64).eps
"""Constants of float64 for the compiled code (``np.finfo`` inside it needs numba's array-math
module at load: :func:`_maximum`)."""
DRY = 1e-10
"""DRY_THICKNESS_M of :mod:`.grid` (a cell with h at most this is dry); repeated as a compile-time constant."""

WALL_FRICTIONLESS, WALL_NO_SLIP, WALL_FRICTION = 0, 1, 2
"""Wall kinds as the viscous kernel takes them (WALL_FRICTION: Coulomb or the rate-dependent law)."""


@njit(cache=True, error_model="numpy")
def _offsets(a, b, c):
    """Koren-limited (q_{i+1/2}^- − q_i, q_i − q_{i−1/2}^+) of the cell b between a and c."""
    minus = b - a
    plus = c - b
    if minus * plus <= 0.0:
        return 0.0, 0.0
    bound = min(abs(minus), abs(plus))
    sign = 1.0 if plus > 0.0 else -1.0
    return sign * min(bound, abs(minus + 2.0 * plus) / 6.0), sign * min(bound, abs(plus + 2.0 * minus) / 6.0)


@njit(cache=True, error_model="numpy")
def _reconstruct(h0, h1, h2, n0, n1, n2, t0, t1, t2):
    """The reconstructed (h, normal, tangential velocity) of the middle cell of three on its lower
    face (q_{i−1/2}^+) and on its upper face (q_{i+1/2}^−): six numbers, computed once per cell.
    """
    rh, lh = _offsets(h0, h1, h2)
    rn, ln = _offsets(n0, n1, n2)
    rt, lt = _offsets(t0, t1, t2)
    return h1 - lh, n1 - ln, t1 - lt, h1 + rh, n1 + rn, t1 + rt


@njit(cache=True, error_model="numpy", inline="always")
def _minmod(a, b):
    """minmod(a, b): the smaller in magnitude if a and b have one sign, else 0 (branch-free)."""
    return 0.5 * (math.copysign(1.0, a) + math.copysign(1.0, b)) * min(abs(a), abs(b))


@njit(cache=True, error_model="numpy", inline="always")
def _curvature_bound(curvature, neighbour):
    """d^{M4} of Suresh & Huynh (1997) between a cell's second difference and a neighbour's."""
    return _minmod(_minmod(4.0 * curvature - neighbour, 4.0 * neighbour - curvature), _minmod(curvature, neighbour))


@njit(cache=True, error_model="numpy", inline="always")
def _mp5_limited(linear, c, d, previous, own_bound, other_bound):
    """The MP5 value on the face between c and d, ``previous`` the cell before c, from the
    unlimited interpolant ``linear`` and the d^{M4} of the face (``own_bound``) and of c's other
    face (``other_bound``): ``linear`` moved into Suresh & Huynh's bounds (α = 4).
    """
    upper_limit = c + 4.0 * (c - previous)
    median = 0.5 * (c + d) - 0.5 * own_bound
    large_curvature = c + 0.5 * (c - previous) + (4.0 / 3.0) * other_bound
    low = max(min(min(c, d), median), min(min(c, upper_limit), large_curvature))
    high = min(max(max(c, d), median), max(max(c, upper_limit), large_curvature))
    return linear + _minmod(low - linear, high - linear)


@njit(cache=True, error_model="numpy", inline="always")
def _mp5(a, b, c, d, e):
    """The MP5 values (lower face, upper face) of the middle cell c of the five cells a b c d e
    (:mod:`.flux`): on each face the fifth-order upwind-biased interpolant, kept by Suresh &
    Huynh's (1997) bounds with α = 4.  The two faces share c's three second differences and
    their two d^{M4}, so these are computed once.
    """
    curvature_minus, curvature, curvature_plus = a - 2.0 * b + c, b - 2.0 * c + d, c - 2.0 * d + e
    bound_minus = _curvature_bound(curvature, curvature_minus)
    bound_plus = _curvature_bound(curvature, curvature_plus)
    lower = _mp5_limited(
        (2.0 * e - 13.0 * d + 47.0 * c + 27.0 * b - 3.0 * a) * (1.0 / 60.0), c, b, d, bound_minus, bound_plus
    )
    upper = _mp5_limited(
        (2.0 * a - 13.0 * b + 47.0 * c + 27.0 * d - 3.0 * e) * (1.0 / 60.0), c, d, b, bound_plus, bound_minus
    )
    return lower, upper


POSITIVITY_BUDGET = 2.5
"""The most the two face thicknesses of a cell may sum to, in units of its own, for a
forward-Euler stage to keep it h ≥ 0 at Courant number 1/2.5 = 0.4 (:mod:`.flux`); Koren's
κ = 1/3 faces never sum to more."""


@njit(cache=True, error_model="numpy", inline="always")
def _mp5_faces(a, b, c, d, e, lower, upper, count):
    """MP5 (:func:`_mp5`) on the lower and upper faces of each cell c[k], k < ``count``, of a line,
    between its neighbours a[k], b[k] before it and d[k], e[k] after it.  A line of zeros (v̄ in one
    dimension, or in a flow along x) has zero faces, which are set without the arithmetic.
    """
    for k in range(count):
        if a[k] != 0.0 or b[k] != 0.0 or c[k] != 0.0 or d[k] != 0.0 or e[k] != 0.0:
            break
    else:
        lower[:count] = 0.0
        upper[:count] = 0.0
        return
    for k in range(count):
        lower[k], upper[k] = _mp5(a[k], b[k], c[k], d[k], e[k])


@njit(cache=True, error_model="numpy", _nrt=False)
def _reconstruct_cells(h, n, t, start, step, lower, upper, w, choice):
    """The reconstructed (h, normal, tangential velocity) of the cells ``start … start + w − 1``
    of the padded fields as one line (C order: ``h.reshape(-1)``), on
    their lower faces (``lower[:, k]``, q_{i−1/2}^+) and upper faces (``upper[:, k]``,
    q_{i+1/2}^−), with stencils ``step`` cells apart: 1 along x (the row), a padded row along y
    (the column).  MP5 (:func:`_mp5`), and Koren's κ = 1/3 (:func:`_reconstruct`) for a cell
    whose MP5 thickness would be negative on a face or which has a dry cell among itself and
    its neighbours.  Where MP5's two face thicknesses sum to more than
    :data:`POSITIVITY_BUDGET` times the cell's, they are moved towards Koren's (whose sum is
    within it) just far enough to meet it; the velocities keep MP5's (:mod:`.flux`).

    The cells run along the line in both directions, so each pass is a loop over contiguous
    memory (:func:`_mp5_faces`) with no dependence from one cell to the next, which the compiler
    vectorises.  ``choice`` (int8, at least ``w``) is the caller's scratch for which cells leave
    MP5: the function is compiled without reference counting and so allocates nothing (module
    docstring).
    """
    for p, q in ((0, h), (1, n), (2, t)):
        _mp5_faces(
            q[start - 2 * step : start - 2 * step + w],
            q[start - step : start - step + w],
            q[start : start + w],
            q[start + step : start + step + w],
            q[start + 2 * step : start + 2 * step + w],
            lower[p],
            upper[p],
            w,
        )
    h_before, h_cell, h_after = (
        h[start - step : start - step + w],
        h[start : start + w],
        h[start + step : start + step + w],
    )
    kept, over_budget, koren_only = 0, 1, 2  # a cell's MP5 faces kept, moved towards Koren's, or Koren's
    for k in range(w):  # which: a pass the compiler vectorises, the rare others after it
        low, high = lower[0, k], upper[0, k]
        usable = min(low, high) >= 0.0 and min(h_before[k], h_cell[k], h_after[k]) > DRY
        choice[k] = (kept if low + high <= POSITIVITY_BUDGET * h_cell[k] else over_budget) if usable else koren_only
    for k in range(w):
        if choice[k] == kept:
            continue
        low, high, budget = lower[0, k], upper[0, k], POSITIVITY_BUDGET * h_cell[k]
        if h_before[k] == 0.0 and h_cell[k] == 0.0 and h_after[k] == 0.0:  # a dry bed, where Koren's faces are zero
            lower[0, k] = lower[1, k] = lower[2, k] = upper[0, k] = upper[1, k] = upper[2, k] = 0.0
            continue
        j = start + k
        koren = _reconstruct(
            h_before[k], h_cell[k], h_after[k], n[j - step], n[j], n[j + step], t[j - step], t[j], t[j + step]
        )
        if choice[k] == over_budget:  # which Koren's sum is not: move h towards Koren's
            share = (budget - koren[0] - koren[3]) / (low + high - koren[0] - koren[3])
            lower[0, k], upper[0, k] = koren[0] + share * (low - koren[0]), koren[3] + share * (high - koren[3])
        else:
            lower[0, k], lower[1, k], lower[2, k], upper[0, k], upper[1, k], upper[2, k] = koren


@njit(cache=True, error_model="numpy", inline="always")
def _anti_diffusion(a_plus, a_minus, jump, flux_jump):
    """(a⁺ − a⁻) times Kurganov & Lin's (2007) correction of one component at a face,
    minmod(q⁺ − q*, q* − q⁻), q* = (a⁺q⁺ − a⁻q⁻ − (F(q⁺) − F(q⁻)))/(a⁺ − a⁻) the intermediate
    state of the Riemann fan; ``jump`` is q⁺ − q⁻ and ``flux_jump`` F(q⁺) − F(q⁻).
    """
    return _minmod(flux_jump - a_minus * jump, a_plus * jump - flux_jump)


@njit(cache=True, error_model="numpy", inline="always")
def _central_upwind(h_l, n_l, t_l, h_r, n_r, t_r, g):
    """Mass, normal- and tangential-momentum flux and the largest |speed| at one face (:mod:`.flux`)."""
    c_l = math.sqrt(g * h_l)
    c_r = math.sqrt(g * h_r)
    a_plus = max(n_l + c_l, n_r + c_r, 0.0)
    a_minus = min(n_l - c_l, n_r - c_r, 0.0)
    inverse_span = 1.0 / max(a_plus - a_minus, _TINY)
    q_l = h_l * n_l
    q_r = h_r * n_r
    f_l = q_l * n_l + 0.5 * g * h_l * h_l
    f_r = q_r * n_r + 0.5 * g * h_r * h_r
    product = a_plus * a_minus
    jump_h = (h_r - h_l) - _anti_diffusion(a_plus, a_minus, h_r - h_l, q_r - q_l) * inverse_span
    jump_q = (q_r - q_l) - _anti_diffusion(a_plus, a_minus, q_r - q_l, f_r - f_l) * inverse_span
    mass = (a_plus * q_l - a_minus * q_r + product * jump_h) * inverse_span
    normal = (a_plus * f_l - a_minus * f_r + product * jump_q) * inverse_span
    tangential = max(mass, 0.0) * t_l + min(mass, 0.0) * t_r
    return mass, normal, tangential, max(a_plus, -a_minus)


LINE_CELLS = 2048
"""About the padded cells a flux sweep takes in one pass (:func:`_x_rows`, :func:`_y_rows`):
``LINE_CELLS // (nx + 6)`` rows per pass, at least one."""


@njit(cache=True, error_model="numpy")
def _x_rows(h, u, v, row0, ghosts, g, dx, rate, speeds, boundary_flux, first, last):
    """Rows ``first … last − 1`` of :func:`x_sweep`: add −∂F/∂x to ``rate`` (3, ny, nx) from the
    padded fields; per row, the largest x-face speed into ``speeds`` and the fluxes of (h, hū, hv̄)
    through x = 0 and x = L into ``boundary_flux`` (3, 2, ny).

    Rows ``row0 … row0 + ny − 1`` of the padded arrays are the interior rows.  In three passes
    without a dependence from one cell to the next, so that the compiler can vectorise each:
    the reconstruction of every cell (once per cell), the flux of every face, and each cell's
    rate as its two faces' flux difference over Δx.  The passes run along the padded rows as
    one line (the arrays are C-ordered), about :data:`LINE_CELLS` cells at a time: a row
    narrower than that shares a pass with the next rows instead of paying its set-up alone
    (half the CPU of the sweep on X1's rows of 4 cells).  The ghost cells between two rows'
    interior cells, and their faces, are swept and left unused.
    """
    nxp = h.shape[1]
    rows = min(max(1, LINE_CELLS // nxp), last - first)
    h_line, u_line, v_line = h.reshape(-1), u.reshape(-1), v.reshape(-1)
    work = np.empty((10 + 1, rows, nxp))  # one quantity more, for the window of _x_pass
    choice = np.empty(rows * nxp, dtype=np.int8)
    for j0 in range(first, last, rows):
        start = (row0 + j0) * nxp + ghosts - 1
        _x_pass(
            h_line,
            u_line,
            v_line,
            start,
            g,
            1.0 / dx,
            rate,
            speeds,
            boundary_flux,
            j0,
            min(j0 + rows, last),
            work,
            choice,
        )


@njit(cache=True, error_model="numpy", _nrt=False)
def _x_pass(h, u, v, start, g, inverse_dx, rate, speeds, boundary_flux, j0, j1, work, choice):
    """Rows ``j0 … j1 − 1`` of :func:`_x_rows` in one pass along the padded fields as one line
    (h, u, v, ``reshape(-1)``) from its cell ``start``, the first row's padded cell ghosts − 1,
    to the last row's ghosts + nx.  ``work`` (11, rows, nxp) holds the line row by row:
    ``work[:, r, k]`` is line cell ``start + r nxp + k``, with its lower and upper faces in
    quantities 0–2 and 3–5 and the flux and largest speed of its upper face, row j0 + r's
    face k, in quantities 6–8 and 9.  The passes take the line as a (10, line) view of the
    work array; each row's rates read ``work[c, r, k]``, which the compiler vectorises as it
    does a view from 0 (module docstring), without the view's reference count, which costs more
    than a short row.  ``choice`` is the reconstruction's scratch (:func:`_reconstruct_cells`).

    Only the line's cells from two before its first non-zero h to two after its last
    (:func:`_wet_window`) are reconstructed, and only their faces' fluxes computed: beyond them
    every face state is zero (a cell's faces are, when it and both neighbours have h = 0) and
    so is every flux and speed, which are set.  The window is the line's cells as one view
    that begins at the window's first cell (the eleventh quantity is its room).
    """
    nx, nxp = rate.shape[2], work.shape[2]
    count = (j1 - j0 - 1) * nxp + nx + 2
    line = work.shape[1] * nxp
    flat = work.reshape(-1)
    first, last = _wet_window(h, start, count)
    window = flat[first : first + 10 * line].reshape(10, line)  # window[:, k] is line cell first + k
    _reconstruct_cells(h, u, v, start + first, 1, window[0:3], window[3:6], last - first, choice)
    _face_fluxes(window[3:6], 0, window[0:3], 1, g, window[6:9], 0, window[9], 0, last - first - 1)
    cells = flat[: 10 * line].reshape(10, line)  # faces first … last − 2 are computed, the others zero
    cells[6:10, :first] = 0.0
    cells[6:10, max(last - 1, first) : count - 1] = 0.0
    for j in range(j0, j1):
        r = j - j0
        for c in range(3):
            for k in range(nx):
                rate[c, j, k] += (work[6 + c, r, k] - work[6 + c, r, k + 1]) * inverse_dx
            boundary_flux[c, 0, j], boundary_flux[c, 1, j] = work[6 + c, r, 0], work[6 + c, r, nx]
        speeds[j] = _largest(work, 9, r, nx + 1)


@njit(cache=True, error_model="numpy", _nrt=False)
def _wet_window(h, start, count):
    """(first, last): the cells ``first … last − 1`` of the ``count`` line cells from ``start``
    whose faces can carry a flux, from two before the first cell of the line, or of its
    neighbours before and after it, with h ≠ 0 (NaN too) to two after the last; (0, 0) if
    there is none.
    """
    wet = count + 1  # the first cell, from −1 on, with h ≠ 0
    for k in range(-1, count + 1):
        if h[start + k] != 0.0:
            wet = k
            break
    if wet > count:
        return 0, 0
    last = wet  # the last such cell
    for k in range(count, wet, -1):
        if h[start + k] != 0.0:
            last = k
            break
    return max(wet - 2, 0), min(last + 3, count)


@njit(cache=True, error_model="numpy")
def _y_rows(h, u, v, ghosts, g, dy, rate, speeds, first, last):
    """Rows ``first … last − 1`` of :func:`y_sweep`: add −∂G/∂y to ``rate`` (3, ny, nx) from the
    padded fields; the largest speed on each row of faces m = ``first … last − 1`` (the faces
    below row m) into ``speeds[m]``, and on the top wall's, m = ny, with the last row.

    Along the padded fields as one line (C order), as :func:`_x_rows`: the rows in passes of
    about :data:`LINE_CELLS` cells (:func:`_y_pass`), so that the rows of a narrow channel share
    a pass instead of paying its set-up each (a third less CPU for the sweep on X1's rows of 4
    cells); the normal velocity is v̄, the tangential ū.  Two work arrays alternate, the last
    pass's last row of upper faces and fluxes being read by the next, so each row is
    reconstructed once; the row beneath ``first`` and the row above ``last − 1`` are
    reconstructed for the block's outer faces.
    """
    nxp = h.shape[1]
    rows = min(max(1, LINE_CELLS // nxp), last - first)
    _y_block(
        h, u, v, ghosts, g, dy, rate, speeds, first, last,
        (np.empty((10, rows, nxp)), np.empty((10, rows, nxp))),
        np.empty((10, 1, nxp)), np.empty((10, 1, nxp)), np.empty(rows * nxp, dtype=np.int8),
    )  # fmt: skip


@njit(cache=True, error_model="numpy", _nrt=False)
def _y_block(h, u, v, ghosts, g, dy, rate, speeds, first, last, buffers, previous, top, choice):
    """:func:`_y_rows` with its work arrays, compiled without reference counting (module
    docstring): the two that alternate between passes (``buffers``), ``previous`` and ``top`` for
    the row beneath ``first`` and the row above ``last − 1``, and the reconstruction's scratch.
    """
    nxp, nx = h.shape[1], rate.shape[2]
    line = (h.reshape(-1), v.reshape(-1), u.reshape(-1))
    inverse_dy = 1.0 / dy
    rows = buffers[0].shape[1]
    outer = previous.reshape(10, -1)
    _reconstruct_cells(*line, (ghosts - 1 + first) * nxp + ghosts, nxp, outer[0:3], outer[3:6], nx, choice)
    beneath = 0  # the row of ``previous`` beneath the next pass
    for index, c0 in enumerate(range(first, last, rows)):
        c1 = min(c0 + rows, last)
        current = buffers[index % 2]
        _y_pass(
            line,
            (ghosts + c0) * nxp + ghosts,
            g,
            inverse_dy,
            rate,
            speeds,
            c0,
            c1,
            first,
            current,
            previous,
            beneath,
            choice,
        )
        previous, beneath = current, c1 - c0 - 1
    outer = top.reshape(10, -1)  # the row above the last: its lower faces
    _reconstruct_cells(*line, (ghosts + last) * nxp + ghosts, nxp, outer[0:3], outer[3:6], nx, choice)
    _face_fluxes(previous.reshape(10, -1)[3:6], beneath * nxp, outer[0:3], 0, g, outer[6:9], 0, outer[9], 0, nx)
    if last == rate.shape[1]:
        speeds[last] = _largest(top, 9, 0, nx)
    _cell_row_rates(previous, beneath, top, 0, inverse_dy, rate, last - 1)


@njit(cache=True, error_model="numpy", _nrt=False)
def _y_pass(line, start, g, inverse_dy, rate, speeds, c0, c1, first, work, previous, beneath, choice):
    """Rows ``c0 … c1 − 1`` of :func:`_y_rows` in one pass along ``line`` (the padded h, normal
    and tangential velocity, ``reshape(-1)``) from its cell ``start``, the first row's first
    interior cell, to the last row's last (the ghost cells between rows are swept too and left
    unused).  ``work`` (10, rows, nxp) holds the pass row by row, as :func:`_x_pass`'s does:
    ``work[:, r, k]`` is row c0 + r's cell k, with its lower and upper faces in quantities 0–2
    and 3–5 and the flux and largest speed of its face below in quantities 6–8 and 9.  The row beneath
    the pass is row ``beneath`` of ``previous`` (the last pass's work).  ``choice`` is the
    reconstruction's scratch (:func:`_reconstruct_cells`).
    """
    nx, nxp = rate.shape[2], work.shape[2]
    count = (c1 - c0 - 1) * nxp + nx
    cells, below = work.reshape(10, -1), previous.reshape(10, -1)  # the pass's cells as one line
    _reconstruct_cells(*line, start, nxp, cells[0:3], cells[3:6], count, choice)
    _face_fluxes(below[3:6], beneath * nxp, cells[0:3], 0, g, cells[6:9], 0, cells[9], 0, nx)
    _face_fluxes(cells[3:6], 0, cells[0:3], nxp, g, cells[6:9], nxp, cells[9], nxp, count - nxp)
    for m in range(c0, c1):
        r = m - c0
        speeds[m] = _largest(work, 9, r, nx)
        if m > first and r == 0:
            _cell_row_rates(previous, beneath, work, 0, inverse_dy, rate, m - 1)
        elif m > first:
            _cell_row_rates(work, r - 1, work, r, inverse_dy, rate, m - 1)


@njit(cache=True, error_model="numpy", inline="always")
def _face_fluxes(below, b, above, a, g, flux, f, speed, s, count):
    """The central-upwind flux and largest |speed| (:func:`_central_upwind`) of the faces
    k = 0 … ``count`` − 1 between the reconstructed states ``below[:, b + k]`` beneath them and
    ``above[:, a + k]`` above, into ``flux[:, f + k]`` and ``speed[s + k]`` (through views
    indexed from 0, module docstring).
    """
    if count <= 0:
        return
    b0, b1, b2 = below[0, b : b + count], below[1, b : b + count], below[2, b : b + count]
    a0, a1, a2 = above[0, a : a + count], above[1, a : a + count], above[2, a : a + count]
    f0, f1, f2 = flux[0, f : f + count], flux[1, f : f + count], flux[2, f : f + count]
    out = speed[s : s + count]
    for k in range(count):
        f0[k], f1[k], f2[k], out[k] = _central_upwind(b0[k], b1[k], b2[k], a0[k], a1[k], a2[k], g)


@njit(cache=True, error_model="numpy")
def _cell_row_rates(low, lo, high, hi, inverse_dy, rate, j):
    """Add (G_{j−1/2} − G_{j+1/2})/Δy to row j of ``rate``: the fluxes of (h, hv̄, hū) on its faces
    beneath, row ``lo`` of the work array ``low`` (:func:`_y_pass`), and above, row ``hi`` of
    ``high``, to (h, hū, hv̄).
    """
    for c, component in ((0, 0), (1, 2), (2, 1)):
        for i in range(rate.shape[2]):
            rate[component, j, i] += (low[6 + c, lo, i] - high[6 + c, hi, i]) * inverse_dy


@njit(cache=True, error_model="numpy")
def _largest(work, component, r, count):
    """max(work[component, r, :count]) of a work array of :func:`_x_pass` or :func:`_y_pass`, NaN
    if any is (as numpy's ``max``: a NaN speed is the step's to report, :func:`_step`).
    """
    largest = work[component, r, 0]
    for k in range(1, count):
        value = work[component, r, k]
        if value > largest or math.isnan(value):
            largest = value
    return largest


@njit(cache=True, error_model="numpy", inline="always")
def _maximum(values):
    """max(values) of a 1-D array, NaN if any is (:func:`_largest`).

    Not ``values.max()``: the loop's cached code would then need numba's array-math module
    (``numba.np.arraymath``) at load, whose import takes scipy.linalg and with it every numpy
    submodule (0.39 s of CPU, 2026-12-25), for the few maxima of a step.  Any numpy function or
    array method of that module in a kernel brings it back; ``test_kernel_cache.UNNEEDED`` is
    what notices.
    """
    return _largest(values.reshape((1, 1, values.size)), 0, 0, values.size)


@njit(cache=True, error_model="numpy")
def _blocks(count, threads):
    """Bounds of ``threads`` (at most ``count``) near-equal blocks of ``count`` rows or columns:
    one block, and no thread started, when the run has one thread or one row.

    Each parallel driver spells out the same few lines around it (the serial call for one block,
    else one ``prange`` iteration per block) instead of one driver taking the serial loop as an
    argument: numba cannot cache a function that takes another compiled function.
    """
    blocks = max(min(threads, count), 1)
    bounds = np.empty(blocks + 1, np.int64)
    for b in range(blocks + 1):
        bounds[b] = count * b // blocks
    return bounds


@njit(cache=True, error_model="numpy", parallel=True)
def x_sweep(h, u, v, row0, ghosts, g, dx, rate, speeds, boundary_flux, threads):
    """Add −∂F/∂x to ``rate`` (3, ny, nx) from the padded fields (:func:`_x_rows`), blocks of rows in parallel."""
    bounds = _blocks(rate.shape[1], threads)
    if bounds.size == 2:
        _x_rows(h, u, v, row0, ghosts, g, dx, rate, speeds, boundary_flux, 0, bounds[1])
        return
    for b in prange(bounds.size - 1):
        _x_rows(h, u, v, row0, ghosts, g, dx, rate, speeds, boundary_flux, bounds[b], bounds[b + 1])


@njit(cache=True, error_model="numpy", parallel=True)
def y_sweep(h, u, v, ghosts, g, dy, rate, speeds, threads):
    """Add −∂G/∂y to ``rate`` (3, ny, nx) from the padded fields (:func:`_y_rows`), blocks of rows in
    parallel; ``speeds`` (ny + 1) gets the largest speed on each row of faces.
    """
    bounds = _blocks(rate.shape[1], threads)
    if bounds.size == 2:
        _y_rows(h, u, v, ghosts, g, dy, rate, speeds, 0, bounds[1])
        return
    for b in prange(bounds.size - 1):
        _y_rows(h, u, v, ghosts, g, dy, rate, speeds, bounds[b], bounds[b + 1])


@njit(cache=True, error_model="numpy")
def _three_halves(h):
    """h^{3/2}, as h√h: a power costs several times a square root."""
    return h * math.sqrt(h)


@njit(cache=True, error_model="numpy")
def _face_power(a, b):
    """h̄^{3/2} of the harmonic mean of two cells' thicknesses."""
    return _three_halves(2.0 * a * b / max(a + b, _TINY))


@njit(cache=True, error_model="numpy", inline="always")
def _wall_traction(h1, u1, u2, nu, dy, walls, wall):
    """(σ_xy at a wall, ∂σ/∂ū₁, ∂σ/∂ū₂), outward sign (:mod:`.wall_traction`): the no-slip stress,
    capped for friction walls at ½ μ_w(û) g cos ζ h₁², μ_w(û) g cos ζ = wall[0] + (wall[1] −
    wall[0]) û/(wall[2] + û) with û = |ū₁|/ū₀(h₁), ū₀ = wall[3] h^{3/2} (4.8) (a Coulomb wall has
    wall[0] = wall[1] = tan ζ_w g cos ζ).  The derivatives (the column operator's Jacobian) are
    the no-slip stress's or, where the cap binds, the cap's, which depends on ū₁ through μ_w(û).
    ``wall`` holds the four numbers, as an array or a tuple.
    """
    if walls == WALL_FRICTIONLESS:
        return 0.0, 0.0, 0.0
    no_slip = nu * _three_halves(h1) * (9.0 * u1 - u2) / (6.0 * dy)
    slope = nu * _three_halves(h1) / (6.0 * dy)
    if walls == WALL_NO_SLIP:
        return no_slip, 9.0 * slope, -slope
    mu_g, mu_slope = wall[0], 0.0
    if wall[1] != wall[0] and h1 > DRY:
        scale = wall[3] * _three_halves(h1)
        speed = abs(u1) / scale
        mu_g += (wall[1] - wall[0]) * speed / (wall[2] + speed)
        mu_slope = math.copysign((wall[1] - wall[0]) * wall[2] / ((wall[2] + speed) ** 2 * scale), u1)
    bound = 0.5 * mu_g * h1 * h1
    if abs(no_slip) <= bound:
        return no_slip, 9.0 * slope, -slope
    sign = math.copysign(1.0, no_slip)
    return sign * bound, sign * 0.5 * mu_slope * h1 * h1, 0.0


@njit(cache=True, error_model="numpy", inline="always")
def _shear_xy(
    coefficient, up_left, up_right, down_left, down_right, v_left, v_right, s_up, s_down, inverse_dx, inverse_dy
):
    """σ_xy = ½ νH^{3/2} (∂ū/∂y + ∂v̄/∂x) on an x-face of :func:`_viscous_x_rows` from ū of the four
    cells above and below it and v̄ of its two, the rows beyond a wall taken with the signs
    ``s_up`` and ``s_down`` (1 elsewhere, which multiplies exactly).
    """
    du_dy = 0.25 * ((s_up * up_left - s_down * down_left) + (s_up * up_right - s_down * down_right)) * inverse_dy
    return 0.5 * coefficient * (du_dy + (v_right - v_left) * inverse_dx)


@njit(cache=True, error_model="numpy")
def _viscous_x_rows(h, u, v, row0, ghosts, nu, dx, dy, two_dimensional, wall_sign, rate, first, last):
    """Rows ``first … last − 1`` of :func:`viscous_x`: :func:`_viscous_x_faces` with its work array."""
    faces = np.empty((3, last - first, h.shape[1]))  # ν H^{3/2}, σ_xx, σ_xy (0 in one dimension), row by row
    _viscous_x_faces(h, u, v, row0, ghosts, nu, dx, dy, two_dimensional, wall_sign, rate, first, last, faces)


@njit(cache=True, error_model="numpy", _nrt=False)
def _viscous_x_faces(h, u, v, row0, ghosts, nu, dx, dy, two_dimensional, wall_sign, rate, first, last, faces):
    """Rows ``first … last − 1`` of :func:`viscous_x`, the x-faces' ν H^{3/2}, σ_xx and σ_xy in
    ``faces`` (3, rows, padded row); compiled without reference counting (module docstring).

    The x-faces of all the rows in one pass along the padded fields as one line, as
    :func:`_viscous_y_rows` takes the y-faces: face k of the line lies between line cells
    ``start + k`` and ``start + k + 1``, and row j's faces are ``faces[:, j − first, 0 … nx]``.  The
    pass takes the ghost rows beyond the walls as they are (``wall_sign`` = 1); with no-slip walls
    the faces of the rows next to a wall are then taken again with their ghost velocities reversed.
    """
    nx, nxp, nyp = rate.shape[2], h.shape[1], h.shape[0]
    inverse_dx, inverse_dy = 1.0 / dx, 1.0 / dy
    count = (last - first - 1) * nxp + nx + 1
    start = (row0 + first) * nxp + ghosts - 1  # the cell left of the first row's first face
    h_line, u_line, v_line = h.reshape(-1), u.reshape(-1), v.reshape(-1)
    h_left, h_right = h_line[start : start + count], h_line[start + 1 : start + 1 + count]
    u_left, u_right = u_line[start : start + count], u_line[start + 1 : start + 1 + count]
    line = faces.reshape(3, -1)
    if not two_dimensional:
        line[2, :count] = 0.0
    for k in range(count):
        line[0, k] = nu * _face_power(h_left[k], h_right[k])
        line[1, k] = line[0, k] * (u_right[k] - u_left[k]) * inverse_dx
    if two_dimensional:
        v_left, v_right = v_line[start : start + count], v_line[start + 1 : start + 1 + count]
        up, down = start + nxp, start - nxp
        up_left, up_right = u_line[up : up + count], u_line[up + 1 : up + 1 + count]
        down_left, down_right = u_line[down : down + count], u_line[down + 1 : down + 1 + count]
        for k in range(count):
            line[2, k] = _shear_xy(
                line[0, k], up_left[k], up_right[k], down_left[k], down_right[k], v_left[k], v_right[k],
                1.0, 1.0, inverse_dx, inverse_dy,
            )  # fmt: skip
        for j in range(first, last):
            s_up = wall_sign if row0 + j + 1 >= nyp - ghosts else 1.0
            s_down = wall_sign if row0 + j - 1 < ghosts else 1.0
            if s_up == 1.0 and s_down == 1.0:
                continue
            for k in range((j - first) * nxp, (j - first) * nxp + nx + 1):
                line[2, k] = _shear_xy(
                    line[0, k], up_left[k], up_right[k], down_left[k], down_right[k], v_left[k], v_right[k],
                    s_up, s_down, inverse_dx, inverse_dy,
                )  # fmt: skip
    for j in range(first, last):
        r = j - first
        for i in range(nx):
            rate[1, j, i] += (faces[1, r, i + 1] - faces[1, r, i]) * inverse_dx
            rate[2, j, i] += (faces[2, r, i + 1] - faces[2, r, i]) * inverse_dx


@njit(cache=True, error_model="numpy")
def _viscous_y_rows(h, u, v, ghosts, nu, dx, dy, walls, wall, implicit, rate, first, last):
    """Rows ``first … last − 1`` of :func:`viscous_y`: :func:`_viscous_y_faces` with its work array."""
    faces = np.empty((2, last - first + 1, h.shape[1]))  # σ_yx, σ_yy, row of faces by row
    _viscous_y_faces(h, u, v, ghosts, nu, dx, dy, walls, wall, implicit, rate, first, last, faces)


@njit(cache=True, error_model="numpy", _nrt=False)
def _viscous_y_faces(h, u, v, ghosts, nu, dx, dy, walls, wall, implicit, rate, first, last, faces):
    """Rows ``first … last − 1`` of :func:`viscous_y`, from the rows of y-faces ``first … last``,
    whose σ_yx and σ_yy go to ``faces`` (2, rows + 1, padded row); compiled without reference
    counting (module docstring).

    As the flux sweeps do (:func:`_x_rows`), the faces are taken along the padded fields as one
    line (C order), all rows in one pass the compiler vectorises, the ghost columns between rows
    swept too and left unused: face k of the line lies between line cells ``start + k`` and
    ``start + k + nxp``.  The pass computes ν H^{3/2}, σ_yy and the interior σ_yx on every face;
    the wall rows' σ_yx is then the wall traction, and each row of cells gets the difference of
    its two rows of faces.  A narrow channel's rows share the pass, instead of each paying its
    own array views (whose reference counts measured 43 % of X1's step).
    """
    nx, nxp = rate.shape[2], h.shape[1]
    ny = rate.shape[1]
    inverse_dx, inverse_dy = 1.0 / dx, 1.0 / dy
    normal = 0.0 if implicit else inverse_dy  # the normal derivatives' factor: 0 where they are implicit
    count = (last - first) * nxp + nx
    start = (ghosts - 1 + first) * nxp + ghosts  # the cell beneath the first face
    above = start + nxp
    h_line, u_line, v_line = h.reshape(-1), u.reshape(-1), v.reshape(-1)
    h_low, h_high = h_line[start : start + count], h_line[above : above + count]
    u_low, u_high = u_line[start : start + count], u_line[above : above + count]
    v_low, v_high = v_line[start : start + count], v_line[above : above + count]
    v_low_left, v_low_right = v_line[start - 1 : start - 1 + count], v_line[start + 1 : start + 1 + count]
    v_high_left, v_high_right = v_line[above - 1 : above - 1 + count], v_line[above + 1 : above + 1 + count]
    line = faces.reshape(2, -1)
    for k in range(count):
        coefficient = nu * _face_power(h_low[k], h_high[k])
        line[1, k] = coefficient * (v_high[k] - v_low[k]) * normal
        dv_dx = 0.25 * ((v_low_right[k] - v_low_left[k]) + (v_high_right[k] - v_high_left[k])) * inverse_dx
        line[0, k] = 0.5 * coefficient * ((u_high[k] - u_low[k]) * normal + dv_dx)
    law = (wall[0], wall[1], wall[2], wall[3])  # a tuple: passing the array to each wall cell's call counts references
    for m in (0, ny):  # the walls y = 0 (beneath row 0) and y = W (above row ny − 1)
        if first <= m <= last:
            row = (m - first) * nxp
            for k in range(row, row + nx):
                if implicit:
                    line[0, k] = 0.0
                elif m == 0:  # the first row and the second row in from the wall
                    line[0, k] = _wall_traction(h_high[k], u_high[k], u_high[k + nxp], nu, dy, walls, law)[0]
                else:
                    line[0, k] = -_wall_traction(h_low[k], u_low[k], u_low[k - nxp], nu, dy, walls, law)[0]
    for j in range(first, last):
        r = j - first
        for i in range(nx):
            rate[1, j, i] += (faces[0, r + 1, i] - faces[0, r, i]) * inverse_dy
            rate[2, j, i] += (faces[1, r + 1, i] - faces[1, r, i]) * inverse_dy


@njit(cache=True, error_model="numpy", parallel=True)
def viscous_x(h, u, v, row0, ghosts, nu, dx, dy, two_dimensional, wall_sign, rate, threads):
    """Add the x-face part of the viscous rates (:func:`.viscous.add_viscous_rate`) to ``rate[1:]``
    (:func:`_viscous_x_rows`), blocks of rows in parallel.

    ``wall_sign`` is −1 for no-slip walls (the ghost velocity of a wall at rest, used by the
    tangential derivatives), else +1.
    """
    bounds = _blocks(rate.shape[1], threads)
    if bounds.size == 2:
        _viscous_x_rows(h, u, v, row0, ghosts, nu, dx, dy, two_dimensional, wall_sign, rate, 0, bounds[1])
        return
    for b in prange(bounds.size - 1):
        _viscous_x_rows(h, u, v, row0, ghosts, nu, dx, dy, two_dimensional, wall_sign, rate, bounds[b], bounds[b + 1])


@njit(cache=True, error_model="numpy", parallel=True)
def viscous_y(h, u, v, ghosts, nu, dx, dy, walls, wall, implicit, rate, threads):
    """Add the y-face part of the viscous rates, with the wall traction on the wall faces, to
    ``rate[1:]`` (:func:`_viscous_y_rows`), blocks of rows in parallel (a row of faces between
    two blocks computed by both).  If ``implicit``, only the mixed term ½νH^{3/2} ∂_x v̄ of σ_yx
    on the interior faces: the rest is the column operator's (:func:`columns`).
    """
    bounds = _blocks(rate.shape[1], threads)
    if bounds.size == 2:
        _viscous_y_rows(h, u, v, ghosts, nu, dx, dy, walls, wall, implicit, rate, 0, bounds[1])
        return
    for b in prange(bounds.size - 1):
        _viscous_y_rows(h, u, v, ghosts, nu, dx, dy, walls, wall, implicit, rate, bounds[b], bounds[b + 1])


@njit(cache=True, error_model="numpy", inline="always")
def _friction_speed(drive, a, damping, mu1, mu2):
    """The speed s of the implicit friction update of :mod:`.sources`: the root of
    s + D μ_b(s) = |w| (``drive`` = |w|, ``damping`` = D = Δt g cos ζ, μ_b Pouliquen's (2.5)
    with a = β h √(g h cos ζ)/𝓛, or Coulomb friction if a = 0), 0 where |w| ≤ D μ₁.
    """
    if drive <= damping * mu1:
        return 0.0
    if a == 0.0:
        return drive - damping * mu1
    b = a + damping * mu2 - drive
    c = a * (damping * mu1 - drive)
    root = math.sqrt(max(b * b - 4.0 * c, 0.0))
    return -2.0 * c / max(b + root, _TINY) if b > 0.0 else 0.5 * (root - b)


@njit(cache=True, error_model="numpy", inline="always")
def _friction_slope(speed, a, damping, mu1, mu2):
    """ds/d|w| of :func:`_friction_speed` at a moving cell's speed s > 0: 1/(1 + D ∂μ_b/∂s),
    that is (s + a)²/((s + a)² + D (μ₂ − μ₁) a).
    """
    square = (speed + a) * (speed + a)
    return square / (square + damping * (mu2 - mu1) * a)


@njit(cache=True, error_model="numpy", inline="always")
def _backward_euler(h, hu, hv, dt, g_normal, g_along, mu1, mu2, speed_scale, wall_loss):
    """(hū, hv̄) after Δt of the implicit (backward-Euler) update of :mod:`.sources` in one cell
    ((0, 0) where it is dry).

    ``wall_loss`` is Δt tan ζ_w g cos ζ h/(2Δy) in a wall row of an inviscid Coulomb-wall run, else 0.
    Written without a branch around the arithmetic (a dry cell's is computed and dropped), and
    with |w| as √(u² + v²), not ``math.hypot`` (a library call), so that a row of cells
    vectorises: 3–6 times faster on the runs' rows.
    """
    u = hu / h + dt * g_along
    v = hv / h
    drive = math.sqrt(u * u + v * v)
    a = speed_scale * _three_halves(h) if speed_scale != 0.0 else 0.0
    ratio = _friction_speed(drive, a, dt * g_normal, mu1, mu2) / max(drive, _TINY)
    u *= ratio
    v *= ratio
    if wall_loss > 0.0:
        u = math.copysign(max(abs(u) - wall_loss, 0.0), u)
    wet = h > DRY
    return (h * u if wet else 0.0), (h * v if wet else 0.0)


@njit(cache=True, error_model="numpy")
def _source_rows(q, dt, g_normal, g_along, mu1, mu2, speed_scale, wall_coefficient, out, first, last):
    """Rows ``first … last − 1`` of :func:`sources`: per row, the midpoint step of every cell in a
    pass the compiler vectorises, then backward Euler over Δt in the cells where it turned.  Dry
    cells (h = 0: half = new = 0) are among them; keeping them out of the second pass by a
    select in the first was 7–10 % slower on a half-dry row (800 and 3200 cells, 2026-12-25).
    """
    ny, nx = q.shape[1], q.shape[2]
    turned = np.empty(nx, dtype=np.bool_)
    for j in range(first, last):
        wall = wall_coefficient if (j == 0 or j == ny - 1) else 0.0
        for i in range(nx):
            h, hu, hv = q[0, j, i], q[1, j, i], q[2, j, i]
            out[0, j, i] = h
            half_u, half_v = _backward_euler(
                h, hu, hv, 0.5 * dt, g_normal, g_along, mu1, mu2, speed_scale, 0.5 * dt * wall * h
            )
            out[1, j, i] = new_u = 2.0 * half_u - hu
            out[2, j, i] = new_v = 2.0 * half_v - hv
            turned[i] = half_u * new_u + half_v * new_v <= 0.0  # dry cells too: redone as (0, 0)
        for i in range(nx):
            if turned[i]:
                h, hu, hv = q[0, j, i], q[1, j, i], q[2, j, i]
                out[1, j, i], out[2, j, i] = _backward_euler(
                    h, hu, hv, dt, g_normal, g_along, mu1, mu2, speed_scale, dt * wall * h
                )


@njit(cache=True, error_model="numpy", parallel=True)
def sources(q, dt, g_normal, g_along, mu1, mu2, speed_scale, wall_coefficient, out, threads):
    """Gravity and friction over Δt into ``out``: the implicit-midpoint step of
    :meth:`.sources.Sources.step` (backward Euler over Δt where the half step stops the cell
    or turns its velocity); h is copied.  ``wall_coefficient`` is
    tan ζ_w g cos ζ/(2Δy) of inviscid Coulomb walls, applied to the first and last rows.
    Blocks of rows in parallel (:func:`_source_rows`); ``out`` must not be ``q`` (a row's cells
    that turn are redone from ``q`` after the row is written).
    """
    bounds = _blocks(q.shape[1], threads)
    if bounds.size == 2:
        _source_rows(q, dt, g_normal, g_along, mu1, mu2, speed_scale, wall_coefficient, out, 0, bounds[1])
        return
    for b in prange(bounds.size - 1):
        _source_rows(q, dt, g_normal, g_along, mu1, mu2, speed_scale, wall_coefficient, out, bounds[b], bounds[b + 1])


COLUMN_ITERATIONS = 40
"""Newton iterations of an implicit column solve (:func:`_column_backward_euler`) before it is given up."""

COLUMN_TOLERANCE = 1e-10
"""max |U − P(Z(U))| of a converged column solve, relative to its largest velocity (or τ g sin ζ):
far below the error of a time step, which the solve's error (about this residual) adds to.  Where
the column is stiffer, the tolerance is 16 ε times its largest τ νH^{3/2}/(Δy² h), the residual's
round-off."""

SDIRK_GAMMA = 1.0 - 1.0 / math.sqrt(2.0)
"""γ of the two-stage, second-order, L-stable SDIRK method of :func:`_column_step` (Alexander 1977)."""

(
    INVERSE_H, FRICTION_A, FACE_U, FACE_V, DRIVE_U, DRIVE_V, SLOPE_U, LOWER_U, UPPER_U, SPEED, INVERSE_DRIVE,
    RESIDUAL_U, RESIDUAL_V, STEP_U, STEP_V, TRIAL_U, TRIAL_V, ELIMINATED, FIRST_STAGE, EXTRAPOLATED,
) = (*range(17), 17, 23, 25)  # fmt: skip
"""Rows of a column's work array (each the column's cells + 1 long): per column 1/h and the friction
a (:func:`_friction_speed`); per τ the face coefficients (:func:`_column_faces`); per evaluation
Z, the derivatives of its u part, s and 1/|Z| (:func:`_column_drive`, :func:`_column_residual`)
and G; Newton's step and the line search's trial point; from ELIMINATED on, six rows of the
block elimination (:func:`_column_newton_step`); the SDIRK stages (:func:`_column_step`), two
rows each."""

COLUMN_WORK_ROWS = EXTRAPOLATED + 2


@njit(cache=True, error_model="numpy")
def _column_faces(h, tau, nu, dy, fu, fv):
    """The face coefficients of :func:`_column_drive` for a step τ: τ νH^{3/2}/(2Δy²) of σ_yx and
    τ νH^{3/2}/Δy² of σ_yy on the interior faces 1 … n − 1 (face j between cells j − 1 and j),
    and on the two walls 0 and n, where σ_yx is the wall traction, τ ν h^{3/2} 2/Δy² of σ_yy
    (v̄ = 0 on the wall, half a cell away: the mirrored ghost of :func:`pad_primitive`).
    """
    n = h.size
    scale = tau * nu / (dy * dy)
    fu[0] = fu[n] = 0.0
    fv[0] = 2.0 * scale * _three_halves(h[0])
    fv[n] = 2.0 * scale * _three_halves(h[n - 1])
    for j in range(1, n):
        power = _face_power(h[j - 1], h[j])
        fu[j] = 0.5 * scale * power
        fv[j] = scale * power


@njit(cache=True, error_model="numpy")
def _column_drive(h, base, u, v, tau, g_along, nu, dy, walls, wall, work):
    """The drive Z = base + τ (g sin ζ i + ∂_y σ/h) of the backward-Euler column equation U = P(Z)
    (:func:`_column_backward_euler`) at the velocities (u, v), into the rows DRIVE_U and DRIVE_V
    of ``work``, with the derivatives of its u part by u_j, u_{j−1} and u_{j+1} (those of its v
    part are the constant faces of FACE_V).  ``base`` is (u, v) at the start of the solve.
    """
    n = h.size
    inverse, fu, fv = work[INVERSE_H], work[FACE_U], work[FACE_V]
    zu, zv, au, lu, uu = work[DRIVE_U], work[DRIVE_V], work[SLOPE_U], work[LOWER_U], work[UPPER_U]
    wall_factor = tau / dy
    low, low_1, low_2 = _wall_traction(h[0], u[0], u[1], nu, dy, walls, wall)
    high, high_1, high_2 = _wall_traction(h[n - 1], u[n - 1], u[n - 2], nu, dy, walls, wall)
    low, high = wall_factor * low, -wall_factor * high
    below_u, below_v = low, fv[0] * v[0]
    for j in range(n):
        if j < n - 1:
            above_u, above_v = fu[j + 1] * (u[j + 1] - u[j]), fv[j + 1] * (v[j + 1] - v[j])
        else:
            above_u, above_v = high, -fv[n] * v[n - 1]
        zu[j] = base[0, j] + tau * g_along + (above_u - below_u) * inverse[j]
        zv[j] = base[1, j] + (above_v - below_v) * inverse[j]
        au[j] = -(fu[j] + fu[j + 1]) * inverse[j]
        lu[j] = fu[j] * inverse[j]
        uu[j] = fu[j + 1] * inverse[j]
        below_u, below_v = above_u, above_v
    au[0] -= wall_factor * low_1 * inverse[0]
    uu[0] -= wall_factor * low_2 * inverse[0]
    au[n - 1] -= wall_factor * high_1 * inverse[n - 1]
    lu[n - 1] -= wall_factor * high_2 * inverse[n - 1]


@njit(cache=True, error_model="numpy")
def _column_residual(h, u, v, damping, mu1, mu2, work):
    """G = U − P(Z) of the column into the rows RESIDUAL_U and RESIDUAL_V, P the friction update of
    :func:`_friction_speed` (0 in dry cells), keeping each cell's s and 1/|Z| for Newton's step;
    returns max |G|, or NaN if G is not finite.
    """
    a, zu, zv = work[FRICTION_A], work[DRIVE_U], work[DRIVE_V]
    speeds, inverse_drives, gu, gv = work[SPEED], work[INVERSE_DRIVE], work[RESIDUAL_U], work[RESIDUAL_V]
    largest = 0.0
    finite = True
    for j in range(h.size):
        speed = inverse = 0.0
        if h[j] > DRY:
            drive = math.sqrt(zu[j] * zu[j] + zv[j] * zv[j])
            speed = _friction_speed(drive, a[j], damping, mu1, mu2)
            inverse = 1.0 / drive if speed > 0.0 else 0.0
        speeds[j], inverse_drives[j] = speed, inverse
        ratio = speed * inverse
        gu[j], gv[j] = u[j] - ratio * zu[j], v[j] - ratio * zv[j]
        largest = max(largest, abs(gu[j]), abs(gv[j]))
        finite = finite and math.isfinite(gu[j]) and math.isfinite(gv[j])
    return largest if finite else np.nan


@njit(cache=True, error_model="numpy")
def _column_newton_step(h, damping, mu1, mu2, work, du, dv):
    """Newton's correction (δu, δv) of the column into (du, dv), which hold G on entry: the solution
    of (I − J_P J_Z) δ = −G, block-tridiagonal in 2 × 2 blocks, by the block Thomas algorithm.

    J_P is P's (generalised) derivative at Z: 0 where the cell stops or is dry, else
    (s/|Z|) I + (s' − s/|Z|) n nᵀ, n = Z/|Z|, s' = :func:`_friction_slope`; J_Z couples each
    cell's u and v to its neighbours' alone (:func:`_column_drive`).
    """
    n = h.size
    inverse_h, a, fv = work[INVERSE_H], work[FRICTION_A], work[FACE_V]
    zu, zv, au, lu, uu = work[DRIVE_U], work[DRIVE_V], work[SLOPE_U], work[LOWER_U], work[UPPER_U]
    speeds, inverse_drives = work[SPEED], work[INVERSE_DRIVE]
    uppers, rhs = work[ELIMINATED : ELIMINATED + 4], work[ELIMINATED + 4 : ELIMINATED + 6]
    for j in range(n):
        p11 = p12 = p22 = 0.0
        if speeds[j] > 0.0:
            inverse = inverse_drives[j]
            ratio = speeds[j] * inverse
            excess = (_friction_slope(speeds[j], a[j], damping, mu1, mu2) - ratio) * inverse * inverse
            p11, p12, p22 = ratio + excess * zu[j] * zu[j], excess * zu[j] * zv[j], ratio + excess * zv[j] * zv[j]
        av, lv, uv = -(fv[j] + fv[j + 1]) * inverse_h[j], fv[j] * inverse_h[j], fv[j + 1] * inverse_h[j]
        # row j: L δ_{j−1} + D δ_j + U δ_{j+1} = −G_j, with D = I − J_P diag(au, av), L, U = −J_P diag(l, u)
        d11, d12, d21, d22 = 1.0 - p11 * au[j], -p12 * av, -p12 * au[j], 1.0 - p22 * av
        r1, r2 = -du[j], -dv[j]
        if j > 0:
            l11, l12, l21, l22 = -p11 * lu[j], -p12 * lv, -p12 * lu[j], -p22 * lv
            # D ← D − L C_{j−1}, r ← r − L y_{j−1}, with C = D'⁻¹ U and y = D'⁻¹ r of the row before
            c11, c12, c21, c22 = uppers[0, j - 1], uppers[1, j - 1], uppers[2, j - 1], uppers[3, j - 1]
            d11 -= l11 * c11 + l12 * c21
            d12 -= l11 * c12 + l12 * c22
            d21 -= l21 * c11 + l22 * c21
            d22 -= l21 * c12 + l22 * c22
            r1 -= l11 * rhs[0, j - 1] + l12 * rhs[1, j - 1]
            r2 -= l21 * rhs[0, j - 1] + l22 * rhs[1, j - 1]
        scale = 1.0 / (d11 * d22 - d12 * d21)
        i11, i12, i21, i22 = d22 * scale, -d12 * scale, -d21 * scale, d11 * scale
        rhs[0, j], rhs[1, j] = i11 * r1 + i12 * r2, i21 * r1 + i22 * r2
        if j < n - 1:
            e11, e12, e21, e22 = -p11 * uu[j], -p12 * uv, -p12 * uu[j], -p22 * uv
            uppers[0, j], uppers[1, j] = i11 * e11 + i12 * e21, i11 * e12 + i12 * e22
            uppers[2, j], uppers[3, j] = i21 * e11 + i22 * e21, i21 * e12 + i22 * e22
    du[n - 1], dv[n - 1] = rhs[0, n - 1], rhs[1, n - 1]
    for j in range(n - 2, -1, -1):
        du[j] = rhs[0, j] - (uppers[0, j] * du[j + 1] + uppers[1, j] * dv[j + 1])
        dv[j] = rhs[1, j] - (uppers[2, j] * du[j + 1] + uppers[3, j] * dv[j + 1])


@njit(cache=True, error_model="numpy")
def _column_backward_euler(h, base, tau, params, walls, u, v, work, history, same_step):
    """Backward Euler over τ of the column operator W (:mod:`.viscous`) for one column of frozen thicknesses h.

    The velocities (u, v) are on entry the first guess and on return the solution of

        U_j = P_j(Z_j(U)),  Z_j = U⁰_j + τ g sin ζ i + (τ/h_j) [σ_{j+1/2} − σ_{j−1/2}]/Δy,

    U⁰ = ``base``, σ the cross-channel stresses (½ν H^{3/2} ∂_y ū, ν H^{3/2} ∂_y v̄) with the
    wall traction (:func:`_wall_traction`) on the walls, and P_j the implicit friction update of
    :mod:`.sources` over τ (which stops a cell exactly).  By Newton's method on
    G(U) = U − P(Z(U)) (semismooth: P is piecewise smooth), the step halved while max |G| does
    not fall; U is finally set to P(Z(U)), so a cell that friction holds is at rest exactly.
    Returns the iterations taken, or −1, with max |G| of every iteration in ``history``, if
    :data:`COLUMN_ITERATIONS` did not reach the tolerance of :data:`COLUMN_TOLERANCE`.
    The rows INVERSE_H and FRICTION_A of ``work`` are the column's (:func:`_column_block`);
    ``same_step``: the last call was for this column and τ, so its faces in ``work`` are reused.
    """
    n = h.size
    damping = tau * params[G_NORMAL]
    g_along, mu1, mu2, nu, dy, wall = params[G_ALONG], params[MU1], params[MU2], params[NU], params[DY], params[WALL:]
    fu, fv, gu, gv = work[FACE_U], work[FACE_V], work[RESIDUAL_U, :n], work[RESIDUAL_V, :n]
    step_u, step_v, trial_u, trial_v = work[STEP_U, :n], work[STEP_V, :n], work[TRIAL_U, :n], work[TRIAL_V, :n]
    if not same_step:
        _column_faces(h, tau, nu, dy, fu[: n + 1], fv[: n + 1])
    scale = tau * g_along
    stiffness = 0.0
    for j in range(n):
        scale = max(scale, abs(base[0, j]), abs(base[1, j]))
        stiffness = max(stiffness, (fu[j] + fu[j + 1] + fv[j] + fv[j + 1]) * work[INVERSE_H, j])
    tolerance = max(scale, _TINY) * max(COLUMN_TOLERANCE, 16.0 * _EPSILON * stiffness)
    _column_drive(h, base, u, v, tau, g_along, nu, dy, walls, wall, work)
    residual = _column_residual(h, u, v, damping, mu1, mu2, work)
    for iteration in range(COLUMN_ITERATIONS + 1):
        history[iteration] = residual
        if residual <= tolerance:
            for j in range(n):  # U ← P(Z(U)) = U − G: a held cell is at rest exactly
                u[j] -= gu[j]
                v[j] -= gv[j]
            return iteration
        if iteration == COLUMN_ITERATIONS:
            break
        step_u[:] = gu
        step_v[:] = gv
        _column_newton_step(h, damping, mu1, mu2, work, step_u, step_v)
        fraction = 1.0
        for _ in range(30):
            for j in range(n):
                wet = h[j] > DRY
                trial_u[j] = u[j] + fraction * step_u[j] if wet else 0.0
                trial_v[j] = v[j] + fraction * step_v[j] if wet else 0.0
            _column_drive(h, base, trial_u, trial_v, tau, g_along, nu, dy, walls, wall, work)
            trial = _column_residual(h, trial_u, trial_v, damping, mu1, mu2, work)
            if trial < residual or math.isnan(residual):
                break
            fraction *= 0.5
        residual = trial
        u[:] = trial_u
        v[:] = trial_v
    return -1


@njit(cache=True, error_model="numpy")
def _column_step(h, start, tau, params, walls, new, work, history):
    """W_τ of one column: the velocities ``start`` (2, n) after τ of the column operator, into ``new``.

    By the two-stage SDIRK method of Alexander (1977), second order and L-stable (stiff
    cross-channel modes are damped, not just bounded as by the implicit midpoint rule):

        Y₁ = BE_{γτ}(U⁰),  W_τ U⁰ = BE_{γτ}(U⁰ + (1 − γ)/γ (Y₁ − U⁰)),  γ = 1 − 1/√2,

    BE_τ :func:`_column_backward_euler`.  Where the result turns a cell's velocity against its
    start or its first stage, the column takes BE_τ(U⁰) instead, first order: that is where
    friction stops a cell within the step, and the extrapolated second stage can carry it past
    rest, which backward Euler, like the update of :mod:`.sources`, never does (it stops a held
    cell exactly); rarely it is viscosity turning a slow cell, which then costs only the order.
    Returns 0, or −1 if a solve did not converge (its residuals in ``history``).
    """
    n = h.size
    first, extrapolated = work[FIRST_STAGE : FIRST_STAGE + 2, :n], work[EXTRAPOLATED : EXTRAPOLATED + 2, :n]
    u, v = new[0], new[1]
    u[:] = start[0]
    v[:] = start[1]
    if _column_backward_euler(h, start, SDIRK_GAMMA * tau, params, walls, u, v, work, history, False) < 0:
        return -1
    weight = (1.0 - SDIRK_GAMMA) / SDIRK_GAMMA
    for j in range(n):
        first[0, j], first[1, j] = u[j], v[j]
        extrapolated[0, j] = start[0, j] + weight * (u[j] - start[0, j])
        extrapolated[1, j] = start[1, j] + weight * (v[j] - start[1, j])
    if _column_backward_euler(h, extrapolated, SDIRK_GAMMA * tau, params, walls, u, v, work, history, True) < 0:
        return -1
    for j in range(n):
        if start[0, j] * u[j] + start[1, j] * v[j] < 0.0 or first[0, j] * u[j] + first[1, j] * v[j] < 0.0:
            u[:] = start[0]
            v[:] = start[1]
            return 0 if _column_backward_euler(h, start, tau, params, walls, u, v, work, history, False) >= 0 else -1
    return 0


@njit(cache=True, error_model="numpy")
def _column_block(q, tau, params, walls, out, first, last, history):
    """Columns ``first … last − 1`` of :func:`columns`; 0, or −1 at the first column that failed."""
    ny = q.shape[1]
    work = np.empty((COLUMN_WORK_ROWS, ny + 1))
    h, start, new = np.empty(ny), np.empty((2, ny)), np.empty((2, ny))
    speed_scale = params[SPEED_SCALE]
    for i in range(first, last):
        wet = False
        for j in range(ny):
            wet = wet or q[0, j, i] > DRY
        if not wet:  # a dry column is at rest
            for j in range(ny):
                out[0, j, i], out[1, j, i], out[2, j, i] = q[0, j, i], 0.0, 0.0
            continue
        for j in range(ny):
            h[j] = q[0, j, i]
            inverse = 1.0 / h[j] if h[j] > DRY else 0.0
            work[INVERSE_H, j] = inverse
            work[FRICTION_A, j] = speed_scale * _three_halves(h[j]) if speed_scale != 0.0 else 0.0
            start[0, j], start[1, j] = q[1, j, i] * inverse, q[2, j, i] * inverse
        if _column_step(h, start, tau, params, walls, new, work, history) < 0:
            return -1
        for j in range(ny):
            out[0, j, i] = h[j]
            out[1, j, i] = h[j] * new[0, j]
            out[2, j, i] = h[j] * new[1, j]
    return 0


@njit(cache=True, error_model="numpy", parallel=True)
def columns(q, tau, params, walls, out, history, threads):
    """W_τ (:func:`_column_step`) of every column x = const of the two-dimensional state q into
    ``out`` (h copied), blocks of columns in parallel; returns 0, or −1 if a column's solve did
    not converge, with its residuals in ``history`` (length :data:`COLUMN_ITERATIONS` + 1).
    """
    bounds = _blocks(q.shape[2], threads)
    if bounds.size == 2:
        return _column_block(q, tau, params, walls, out, 0, bounds[1], history)
    blocks = bounds.size - 1
    statuses = np.zeros(blocks, dtype=np.int64)
    histories = np.zeros((blocks, history.size))
    for b in prange(blocks):
        statuses[b] = _column_block(q, tau, params, walls, out, bounds[b], bounds[b + 1], histories[b])
    for b in range(blocks):
        if statuses[b] < 0:
            history[:] = histories[b]
            return -1
    return 0


PERIODIC, CLOSED, INFLOW = 0, 1, 2
"""x-boundary kinds as :func:`pad_primitive` takes them."""

GHOSTS = 3
"""GHOSTS of :mod:`.boundaries`, as a compile-time constant."""

NEWTON_ITERATIONS = 40


@njit(cache=True, error_model="numpy")
def subcritical_inflow_thickness(flux, invariant, g_normal):
    """h_b with q/h_b − 2√(g cos ζ h_b) = R₋ (:mod:`.boundaries`): Newton on the cubic
    2c³ + R₋c² − q g cos ζ = 0 from a point above its one positive root, where it is convex.
    """
    target = flux * g_normal
    c = max(-invariant, 0.0) + target ** (1.0 / 3.0)
    for _ in range(NEWTON_ITERATIONS):
        step = (2.0 * c**3 + invariant * c**2 - target) / (6.0 * c**2 + 2.0 * invariant * c)
        c -= step
        if abs(step) <= 1e-15 * c:
            break
    return c * c / g_normal


@njit(cache=True, error_model="numpy")
def pad_primitive(q, kind, two_dimensional, g_normal, flux, inflow_thickness, supercritical, h, u, v):
    """Fill the ghost-padded primitive fields h, ū, v̄ (ū = hū/h, 0 where dry) from the state q
    and the boundary conditions of :mod:`.boundaries` (``flux`` is the inflow q(t)).
    """
    g = GHOSTS
    ny, nx = q.shape[1], q.shape[2]
    r0 = g if two_dimensional else 0
    for j in range(ny):
        row = r0 + j
        for i in range(nx):
            depth = q[0, j, i]
            inverse = 1.0 / depth if depth > DRY else 0.0
            h[row, g + i] = depth
            u[row, g + i] = q[1, j, i] * inverse
            v[row, g + i] = q[2, j, i] * inverse
        for k in range(g):
            if kind == PERIODIC:
                left, right, sign = g + nx - g + k, g + k, 1.0
            elif kind == CLOSED:
                left, right, sign = g + g - 1 - k, g + nx - 1 - k, -1.0
            else:
                left, right, sign = -1, g + nx - 1, 1.0
            if left >= 0:
                h[row, k], u[row, k], v[row, k] = h[row, left], sign * u[row, left], v[row, left]
            h[row, g + nx + k], u[row, g + nx + k], v[row, g + nx + k] = (
                h[row, right],
                sign * u[row, right],
                v[row, right],
            )
        if kind == INFLOW:
            if supercritical:
                boundary = inflow_thickness
            else:
                h1 = q[0, j, 0]
                u1 = q[1, j, 0] / h1 if h1 > 0.0 else 0.0
                boundary = subcritical_inflow_thickness(flux, u1 - 2.0 * math.sqrt(g_normal * h1), g_normal)
            for k in range(g):
                h[row, k] = boundary
                u[row, k] = flux / boundary if boundary > DRY else 0.0
                v[row, k] = 0.0
    if two_dimensional:  # sidewalls: mirrored, v̄ reversed
        for k in range(g):
            for i in range(h.shape[1]):
                inner, outer = g + k, g - 1 - k
                h[outer, i], u[outer, i], v[outer, i] = h[inner, i], u[inner, i], -v[inner, i]
                inner, outer = g + ny - 1 - k, g + ny + k
                h[outer, i], u[outer, i], v[outer, i] = h[inner, i], u[inner, i], -v[inner, i]


@njit(cache=True, error_model="numpy")
def inflow_face(h, u, row0, ghosts, g, dx, rate, boundary_flux):
    """Give the x = 0 face of an inflow boundary the physical flux F of the boundary state in the
    first ghost cell (h_b, ū_b = q/h_b, v̄ = 0; :mod:`.boundaries`) in place of the central-upwind
    flux :func:`x_sweep` put there (``boundary_flux[:, 0]``): its mass flux is then the imposed q
    exactly, whatever the interior state.  Corrects ``rate`` of the first column and
    ``boundary_flux[:, 0]``.
    """
    i = ghosts - 1
    for j in range(rate.shape[1]):
        depth, speed = h[row0 + j, i], u[row0 + j, i]
        boundary = (depth * speed, depth * speed * speed + 0.5 * g * depth * depth, 0.0)
        for c in range(3):
            rate[c, j, 0] += (boundary[c] - boundary_flux[c, 0, j]) / dx
            boundary_flux[c, 0, j] = boundary[c]


@njit(cache=True, error_model="numpy")
def rate(
    h,
    u,
    v,
    two_dimensional,
    g_normal,
    dx,
    dy,
    kind,
    nu,
    walls,
    wall,
    implicit,
    out,
    boundary_flux,
    speeds_x,
    speeds_y,
    threads,
):
    """R(q) into ``out`` (3, ny, nx) from the padded primitive fields: the flux sweeps, with the
    inflow face of an ``INFLOW`` x-boundary (:func:`inflow_face`), plus, if ν > 0, the viscous
    stress (without the column operator's terms if ``implicit``); returns the largest x- and
    y-face speeds.
    """
    out[:] = 0.0
    row0 = GHOSTS if two_dimensional else 0
    x_sweep(h, u, v, row0, GHOSTS, g_normal, dx, out, speeds_x, boundary_flux, threads)
    if kind == INFLOW:
        inflow_face(h, u, row0, GHOSTS, g_normal, dx, out, boundary_flux)
    speed_y = 0.0
    if two_dimensional:
        y_sweep(h, u, v, GHOSTS, g_normal, dy, out, speeds_y, threads)
        speed_y = _maximum(speeds_y)
    if nu > 0.0:
        viscous_x(
            h, u, v, row0, GHOSTS, nu, dx, dy, two_dimensional, -1.0 if walls == WALL_NO_SLIP else 1.0, out, threads
        )
        if two_dimensional:
            viscous_y(h, u, v, GHOSTS, nu, dx, dy, walls, wall, implicit, out, threads)
    return _maximum(speeds_x), speed_y


@njit(cache=True, error_model="numpy", inline="always")
def _mp5_speed(velocity, thickness, h0, h1, h2, n0, n1, n2, g_normal):
    """:func:`_face_speed`'s bound for an MP5 state of the middle cell of 0 1 2, the face's
    largest |normal velocity| and thickness passed by half that cell's second differences.
    """
    return velocity + 0.5 * abs(n0 - 2.0 * n1 + n2) + math.sqrt(g_normal * (thickness + 0.5 * abs(h0 - 2.0 * h1 + h2)))


@njit(cache=True, error_model="numpy", inline="always")
def _face_speed(h0, h1, h2, h3, n0, n1, n2, n3, g_normal):
    """A bound of the one-sided speeds |normal velocity| + √(g' h) of both reconstructed states on
    the face between cells 1 and 2 of the line 0 1 2 3 (thicknesses h, normal velocities n).

    A Koren value lies between the face's two cells.  An MP5 value (:func:`_mp5`) lies between
    its two Suresh–Huynh bounds, and both lie between those two cells and the median
    ½(c + d) − ½ d^{M4}, |d^{M4}| at most the second difference of its own cell: so it passes
    the two cells' values by at most half that second difference.  A state of a cell with a dry
    cell among itself and its neighbours is Koren's (:func:`_reconstruct_cells`).
    """
    velocity, thickness = max(abs(n1), abs(n2)), max(h1, h2)
    speed = velocity + math.sqrt(g_normal * thickness)
    if min(h0, h1, h2) > DRY:  # cell 1's upper face may be MP5's
        speed = max(speed, _mp5_speed(velocity, thickness, h0, h1, h2, n0, n1, n2, g_normal))
    if min(h1, h2, h3) > DRY:  # cell 2's lower face may be MP5's
        speed = max(speed, _mp5_speed(velocity, thickness, h1, h2, h3, n1, n2, n3, g_normal))
    return speed


@njit(cache=True, error_model="numpy")
def _face_speeds(h, n, start, step, count, g_normal, out):
    """:func:`_face_speed` of the faces k < ``count`` of a line of faces into ``out[k]``: face k lies
    between cells ``start + k + step`` and ``start + k + 2 step`` of the padded thicknesses ``h``
    and normal velocities ``n`` as one line (``reshape(-1)``), its four cells ``step`` apart.
    """
    second, third, fourth = start + step, start + 2 * step, start + 3 * step
    h0, h1, h2, h3 = (
        h[start : start + count],
        h[second : second + count],
        h[third : third + count],
        h[fourth : fourth + count],
    )
    n0, n1, n2, n3 = (
        n[start : start + count],
        n[second : second + count],
        n[third : third + count],
        n[fourth : fourth + count],
    )
    for k in range(count):
        out[k] = _face_speed(h0[k], h1[k], h2[k], h3[k], n0[k], n1[k], n2[k], n3[k], g_normal)


@njit(cache=True, error_model="numpy")
def _face_powers(h, start, step, count, out):
    """:func:`_face_power` of the faces k < ``count`` between cells ``start + k`` and
    ``start + k + step`` of the padded thicknesses ``h`` as one line into ``out[k]``.
    """
    a, b = h[start : start + count], h[start + step : start + step + count]
    for k in range(count):
        out[k] = _face_power(a[k], b[k])


@njit(cache=True, error_model="numpy")
def _time_step_rows(h, u, v, two_dimensional, g_normal, nu, dx, dy, first, last):
    """(a_x, a_y, the worst Σ_faces H^{3/2}/(Δ² h), the same with Δ² = 2ΔxΔy on the y-faces) over the
    interior rows ``first … last − 1`` of :func:`time_step_rates`, the y-faces below them included,
    and the top wall face with the last row.  The last is the bound of the viscous stress left
    explicit by the column operator (its along-channel and mixed terms, :mod:`.viscous`).

    The faces of all the block's rows in one pass per quantity along the padded fields as one line
    (:func:`_x_pass`): their speeds (:func:`_face_speeds`) and H^{3/2} (:func:`_face_powers`)
    into a work array of rows, which the compiler vectorises, then the maxima row by row.
    """
    g = GHOSTS
    nyp, nxp = h.shape
    nx = nxp - 2 * g
    row0 = g if two_dimensional else 0
    rows = last - first
    h_line, u_line, v_line = h.reshape(-1), u.reshape(-1), v.reshape(-1)
    work = np.empty((4, rows + 1, nxp))  # x-face speeds, y-face speeds, x-face and y-face H^{3/2}, by row
    line = work.reshape(4, -1)
    x_start, x_count = (row0 + first) * nxp + g - 2, (rows - 1) * nxp + nx + 1  # x-face k of row r: r nxp + k
    _face_speeds(h_line, u_line, x_start, 1, x_count, g_normal, line[0])
    top_wall = two_dimensional and last == nyp - 2 * g  # the block's last row is next to the wall y = W
    y_rows = rows + 1 if top_wall else rows  # rows of y-faces: those below the rows, and the wall's
    y_start, y_count = (row0 + first - 2) * nxp + g, (y_rows - 1) * nxp + nx  # y-face k below row r: r nxp + k
    if two_dimensional:
        _face_speeds(h_line, v_line, y_start, nxp, y_count, g_normal, line[1])
    if nu > 0.0:
        _face_powers(h_line, x_start + 1, 1, x_count, line[2])
        if two_dimensional:
            _face_powers(h_line, y_start + nxp, nxp, rows * nxp + nx, line[3])
    speed_x = speed_y = worst = worst_explicit_part = 0.0
    for r in range(rows):
        for k in range(nx + 1):
            speed_x = max(speed_x, work[0, r, k])
    for r in range(y_rows if two_dimensional else 0):
        for k in range(nx):
            speed_y = max(speed_y, work[1, r, k])
    if nu > 0.0:
        for r in range(rows):
            row = row0 + first + r
            for k in range(nx):
                depth = h[row, g + k]
                along = (work[2, r, k] + work[2, r, k + 1]) / dx**2
                across = work[3, r, k] + work[3, r + 1, k] if two_dimensional else 0.0
                ratio = (along + across / dy**2) / depth if depth > 0.0 else 0.0
                part_ratio = (along + across / (2.0 * dx * dy)) / depth if depth > 0.0 else 0.0
                worst = max(worst, ratio)
                worst_explicit_part = max(worst_explicit_part, part_ratio)
    return speed_x, speed_y, worst, worst_explicit_part


@njit(cache=True, error_model="numpy", parallel=True)
def time_step_rates(h, u, v, two_dimensional, g_normal, dx, dy, nu, threads):
    """(a_x/Δx + a_y/Δy, Σ_faces ν H^{3/2}/(Δ² h) at its worst cell, and the same for the viscous
    stress that the column operator leaves explicit) from the padded primitive fields.

    a_x bounds the one-sided speeds |ū| + √(g' h) of the reconstructed states on every x-face
    by :func:`_face_speed` of the face's two cells and their outer neighbours (an MP5 value
    may pass the two cell values by half a second difference, :mod:`.flux`); the larger of the
    two cells' |ū| + √(g' h) is not a bound, as a face state can pair one cell's ū with the
    other's h.  a_y likewise.  The second number is the viscous bound of
    :func:`.viscous.viscous_time_step` (0 if ν = 0), the third that of the explicit part alone
    (:func:`_time_step_rows`; the second in one dimension).  Blocks of rows in parallel.
    """
    ny = h.shape[0] - 2 * GHOSTS if two_dimensional else h.shape[0]
    bounds = _blocks(ny, threads)
    parts = np.empty((bounds.size - 1, 4))
    if bounds.size == 2:
        parts[0, 0], parts[0, 1], parts[0, 2], parts[0, 3] = _time_step_rows(
            h, u, v, two_dimensional, g_normal, nu, dx, dy, 0, ny
        )
    else:
        for b in prange(bounds.size - 1):
            parts[b, 0], parts[b, 1], parts[b, 2], parts[b, 3] = _time_step_rows(
                h, u, v, two_dimensional, g_normal, nu, dx, dy, bounds[b], bounds[b + 1]
            )
    for b in range(1, bounds.size - 1):  # a loop, not parts.max(): in a parallel function that is a threaded reduction
        for k in range(4):
            parts[0, k] = max(parts[0, k], parts[b, k])
    rate = parts[0, 0] / dx
    if two_dimensional:
        rate += parts[0, 1] / dy
    return rate, nu * parts[0, 2], nu * parts[0, 3]


SSP_RK43 = np.array([[1.0, 0.5], [1.0, 0.5], [1.0 / 3.0, 1.0 / 6.0], [1.0, 0.5]])
"""SSP-RK(4,3) (Kraaijevanger 1991; Spiteri & Ruuth 2002, the default) as (c_k, d_k) rows
(:func:`ssp_coefficient`): four forward-Euler steps of Δt/2, q^{(1)} = q + ½Δt R(q), q^{(2)} =
q^{(1)} + ½Δt R(q^{(1)}), q^{(3)} = ⅔ q + ⅓ (q^{(2)} + ½Δt R(q^{(2)})), q^{n+1} = q^{(3)} +
½Δt R(q^{(3)}): third order with SSP coefficient 2."""

SSP_RK3 = np.array([[1.0, 1.0], [0.25, 0.25], [2.0 / 3.0, 2.0 / 3.0]])
"""SSP-RK3 of Shu & Osher (1988): q^{(1)} = q + Δt R(q), q^{(2)} = ¾ q + ¼ (q^{(1)} + Δt R(q^{(1)})),
q^{n+1} = ⅓ q + ⅔ (q^{(2)} + Δt R(q^{(2)})): third order with SSP coefficient 1."""

SSP_RK2 = np.array([[1.0, 1.0], [0.5, 0.5]])
"""SSP-RK2 (Heun's method): q^{(1)} = q + Δt R(q), q^{n+1} = ½ q + ½ (q^{(1)} + Δt R(q^{(1)})):
second order with SSP coefficient 1."""


@njit(cache=True, error_model="numpy")
def ssp_coefficient(tableau):
    """min_k c_k/d_k of a Runge–Kutta step whose row k is (c_k, d_k): stage k + 1 is
    q + c_k (q^{(k)} − q) + d_k Δt R(q^{(k)}) (q^{(0)} = q, where c_0 multiplies zero and is
    written as 1), that is
    (1 − c_k) q + c_k (q^{(k)} + (d_k/c_k) Δt R(q^{(k)})), a convex combination of q and a
    forward-Euler step of (d_k/c_k) Δt, written so that R = 0 leaves q bit for bit.  A step of
    Δt keeps h ≥ 0 wherever a forward-Euler step of Δt divided by this coefficient does
    (Gottlieb, Shu & Tadmor 2001).
    """
    coefficient = np.inf
    for k in range(tableau.shape[0]):
        coefficient = min(coefficient, tableau[k, 0] / tableau[k, 1])
    return coefficient


@njit(cache=True, error_model="numpy")
def stage_times_and_weights(tableau):
    """(τ_k, b_k) of the (c_k, d_k) rows of :func:`ssp_coefficient`: stage k is
    q + Δt Σ_j a_kj R(q^{(j)}), with a_{k+1} = c_k a_k + d_k e_k, its time is t + τ_k Δt with
    τ_k = Σ_j a_kj, and the last stage is q + Δt Σ_k b_k R(q^{(k)}).
    """
    stages = tableau.shape[0]
    a = np.zeros(stages)
    times = np.zeros(stages)
    for k in range(stages):
        for j in range(stages):  # a.sum(), as numba sums: in order
            times[k] += a[j]
        a *= tableau[k, 0]
        a[k] += tableau[k, 1]
    return times, a


STEP_OK, STEP_COURANT, STEP_BAD, STEP_COLUMN = 0, 1, 2, 3
"""Outcomes of a step of :func:`integrate`."""

NEGATIVE_ROUNDOFF = 1e-14
"""h above −NEGATIVE_ROUNDOFF·max h is round-off and set to 0 (:mod:`.solver`)."""


(
    G_NORMAL,
    G_ALONG,
    MU1,
    MU2,
    SPEED_SCALE,
    WALL_INVISCID,
    DX,
    DY,
    NU,
    CFL,
    FLUX,
    AMPLITUDE,
    PERIOD,
    INFLOW_THICKNESS,
    VISCOUS_STEPPING,
    WALL,
) = range(16)
"""Positions in the ``params`` array of :func:`integrate`: g cos ζ, g sin ζ, μ₁, μ₂, the speed scale
and the inviscid wall coefficient of :func:`sources`; Δx, Δy; ν; the Courant number; the inflow
q, forcing amplitude a and period T; the inflow thickness; how the viscous stress is stepped
(:data:`VISCOUS_AUTO`, ``VISCOUS_EXPLICIT`` or ``VISCOUS_IMPLICIT``); from WALL on, the four
numbers of the wall law of :func:`_wall_traction`."""

VISCOUS_AUTO, VISCOUS_EXPLICIT, VISCOUS_IMPLICIT = 0, 1, 2
"""The ``viscous_stepping`` of a run as :func:`stable_time_step` takes it: the column operator W
(:func:`columns`) for each step where it lets Δt grow by more than :data:`AUTO_GAIN`, never, or
always."""

AUTO_GAIN = 2.0
"""How many times the explicit Δt the step with the column operator must be for ``auto`` to take
it: such a step cost 1.4–1.7 explicit steps on the channel and box runs of :mod:`.viscous`."""

MAX_RETRIES = 10
"""Δt halvings before a step is given up."""

VISCOUS_SAFETY = 0.9
"""Fraction of the forward-Euler viscous bound used as Δt_ν (:mod:`.viscous`)."""


@njit(cache=True, error_model="numpy")
def inflow_flux(params, t):
    """q(t) = q (1 + a sin 2πt/T)."""
    return params[FLUX] * (1.0 + params[AMPLITUDE] * math.sin(2.0 * math.pi * t / params[PERIOD]))


@njit(cache=True, error_model="numpy")
def stable_time_step(q, t, kind, walls, two_dimensional, supercritical, params, ssp, h, u, v, threads):
    """(Δt, whether the step takes the column operator W) of :mod:`.solver` for a tableau with SSP
    coefficient ``ssp`` (:func:`ssp_coefficient`).

    Δt = min(ssp cfl/r, 1/(r/ssp + 1/Δt_ν)), r = a_x/Δx + a_y/Δy, so each forward-Euler stage, of
    Δt/ssp, is at most at the Courant number ``cfl``, and its Courant number plus Δt/Δt_ν, with
    the whole Δt (the viscous limit is not stretched), is at most 1; Δt_ν is the limit of the
    whole viscous stress, or, with W, of the part it leaves explicit (:func:`time_step_rates`).
    """
    pad_primitive(
        q,
        kind,
        two_dimensional,
        params[G_NORMAL],
        inflow_flux(params, t),
        params[INFLOW_THICKNESS],
        supercritical,
        h,
        u,
        v,
    )
    rate, viscous, explicit_part = time_step_rates(
        h, u, v, two_dimensional, params[G_NORMAL], params[DX], params[DY], params[NU], threads
    )
    courant = ssp * params[CFL] / rate if rate > 0.0 else np.inf
    combined, combined_part = rate / ssp + viscous / VISCOUS_SAFETY, rate / ssp + explicit_part / VISCOUS_SAFETY
    explicit = min(courant, 1.0 / combined if combined > 0.0 else np.inf)
    implicit = min(courant, 1.0 / combined_part if combined_part > 0.0 else np.inf)
    stepping = params[VISCOUS_STEPPING]
    if stepping == VISCOUS_IMPLICIT or (stepping == VISCOUS_AUTO and implicit > AUTO_GAIN * explicit):
        return implicit, True
    return explicit, False


@njit(cache=True, error_model="numpy")
def _half_sources(q, dt, params, walls, implicit, out, history, threads):
    """S_{Δt/2} of the Strang splitting (:func:`sources` over half the step) with the step's numbers,
    or, if ``implicit``, the column operator W_{Δt/2} (:func:`columns`); 0, or −1 if a column's
    solve failed.
    """
    if implicit:
        return columns(q, 0.5 * dt, params, walls, out, history, threads)
    sources(
        q,
        0.5 * dt,
        params[G_NORMAL],
        params[G_ALONG],
        params[MU1],
        params[MU2],
        params[SPEED_SCALE],
        params[WALL_INVISCID],
        out,
        threads,
    )
    return 0


@njit(cache=True, error_model="numpy")
def _stage_rows(stage, start, dq, c_k, dt_stage, first, last):
    """Rows ``first … last − 1`` of :func:`_stage`."""
    for c in range(3):
        for j in range(first, last):
            for i in range(stage.shape[2]):
                stage[c, j, i] = start[c, j, i] + (c_k * (stage[c, j, i] - start[c, j, i]) + dt_stage * dq[c, j, i])


@njit(cache=True, error_model="numpy", parallel=True)
def _stage(stage, start, dq, c_k, dt_stage, threads):
    """The next Runge–Kutta stage in place of ``stage``: q + c_k (q^{(k−1)} − q) + d_k Δt R of a
    tableau (:func:`ssp_coefficient`; q = ``start``, R = ``dq``, ``dt_stage`` = d_k Δt),
    blocks of rows in parallel.
    """
    bounds = _blocks(stage.shape[1], threads)
    if bounds.size == 2:
        _stage_rows(stage, start, dq, c_k, dt_stage, 0, bounds[1])
        return
    for b in prange(bounds.size - 1):
        _stage_rows(stage, start, dq, c_k, dt_stage, bounds[b], bounds[b + 1])


@njit(cache=True, error_model="numpy")
def _scratch(q):
    """The work arrays of :func:`_step` for a state q (3, ny, nx): the stage's rate, the state after
    the first half step of the sources, the stage, the x-boundary fluxes, the largest speeds on
    each row's x-faces and on each row of y-faces.
    """
    ny = q.shape[1]
    return np.empty_like(q), np.empty_like(q), np.empty_like(q), np.empty((3, 2, ny)), np.empty(ny), np.empty(ny + 1)


@njit(cache=True, error_model="numpy")
def _step(
    q, t, dt, kind, walls, two_dimensional, supercritical, params, implicit, tableau, stages, h, u, v, scratch, out,
    history, threads,
):  # fmt: skip
    """One step S_{Δt/2} H_Δt S_{Δt/2} (:mod:`.solver`), or, if ``implicit``, W_{Δt/2} H_Δt W_{Δt/2}
    with the column operator (:mod:`.viscous`), of q into ``out``: (outcome, volume in through the
    x-boundaries during the step, per metre of width in one dimension).

    ``stages`` is :func:`stage_times_and_weights` of ``tableau`` and ``scratch`` is
    :func:`_scratch`'s arrays, both reused from step to step.
    """
    ny, nx = q.shape[1], q.shape[2]
    dx, dy, g_normal = params[DX], params[DY], params[G_NORMAL]
    dq, start, stage, boundary_flux, speeds_x, speeds_y = scratch
    times, final_weights = stages
    if _half_sources(q, dt, params, walls, implicit, start, history, threads) < 0:
        return STEP_COLUMN, 0.0
    stage[...] = start
    inflow = 0.0
    for k in range(tableau.shape[0]):
        c_k, dt_stage = tableau[k, 0], tableau[k, 1] * dt
        pad_primitive(
            stage,
            kind,
            two_dimensional,
            g_normal,
            inflow_flux(params, t + times[k] * dt),
            params[INFLOW_THICKNESS],
            supercritical,
            h,
            u,
            v,
        )
        speed_x, speed_y = rate(
            h,
            u,
            v,
            two_dimensional,
            g_normal,
            dx,
            dy,
            kind,
            params[NU],
            walls,
            params[WALL:],
            implicit,
            dq,
            boundary_flux,
            speeds_x,
            speeds_y,
            threads,
        )
        # the stage's forward-Euler step past the Courant condition; NaN speeds go on, to be named below
        if dt_stage / c_k * (speed_x / dx + speed_y / dy) >= 1.0:
            return STEP_COURANT, 0.0
        net = 0.0
        for j in range(ny):
            net += boundary_flux[0, 0, j] - boundary_flux[0, 1, j]
        inflow += final_weights[k] * net * dy
        _stage(stage, start, dq, c_k, dt_stage, threads)
    if _half_sources(stage, dt, params, walls, implicit, out, history, threads) < 0:
        return STEP_COLUMN, 0.0
    largest = 0.0
    for j in range(ny):
        for i in range(nx):
            for c in range(3):
                if not math.isfinite(out[c, j, i]):
                    return STEP_BAD, 0.0
            largest = max(largest, out[0, j, i])
    for j in range(ny):
        for i in range(nx):
            if out[0, j, i] < -NEGATIVE_ROUNDOFF * largest:
                return STEP_BAD, 0.0
    for j in range(ny):
        for i in range(nx):
            out[0, j, i] = max(out[0, j, i], 0.0)
    return STEP_OK, dt * inflow


@njit(cache=True, error_model="numpy")
def integrate(
    q, t, target, max_steps, kind, walls, two_dimensional, supercritical, params, tableau, work, history, threads
):
    """Advance q (in place) from t towards ``target`` by at most ``max_steps`` steps of the largest
    stable Δt (capped at the target), each retried with half Δt up to :data:`MAX_RETRIES` times.

    Returns (outcome, t reached, steps taken, inflow volume, last Δt).  On failure q is the
    state before the failed step and ``work`` holds the last attempt's result, or, if a column
    solve failed (``STEP_COLUMN``), ``history`` its residuals (:func:`columns`).  ``threads``
    (at most numba's ``NUMBA_NUM_THREADS``) share the rows or columns of each parallel kernel
    (module docstring); with 1 no thread is started.  The result does not
    depend on it, to the bit: each cell's arithmetic is the same whichever thread does it.
    """
    g = GHOSTS
    nyp = q.shape[1] + 2 * g if two_dimensional else 1
    h = np.empty((nyp, q.shape[2] + 2 * g))
    u = np.empty_like(h)
    v = np.empty_like(h)
    scratch = _scratch(q)
    ssp = ssp_coefficient(tableau)
    stages = stage_times_and_weights(tableau)
    steps = 0
    inflow = 0.0
    dt = 0.0
    while target - t > 1e-12 * target and steps < max_steps:
        dt, implicit = stable_time_step(
            q, t, kind, walls, two_dimensional, supercritical, params, ssp, h, u, v, threads
        )
        dt = min(dt, target - t)
        outcome = STEP_BAD
        volume = 0.0
        for _ in range(MAX_RETRIES + 1):
            outcome, volume = _step(
                q,
                t,
                dt,
                kind,
                walls,
                two_dimensional,
                supercritical,
                params,
                implicit,
                tableau,
                stages,
                h,
                u,
                v,
                scratch,
                work,
                history,
                threads,
            )
            if outcome == STEP_OK:
                break
            dt *= 0.5
        if outcome != STEP_OK:
            return outcome, t, steps, inflow, 2.0 * dt
        q[...] = work
        inflow += volume
        t = target if target - (t + dt) <= 1e-12 * target else t + dt
        steps += 1
    return STEP_OK, t, steps, inflow, dt


CACHE_LOCK = Path(__file__).with_name("__pycache__") / "kernels.lock"
"""The file locked while a process loads or compiles the time loop (:func:`_cache_locked`)."""


@contextmanager
def _cache_locked():
    """Hold an exclusive lock on :data:`CACHE_LOCK` (``fcntl.flock``): one process at a time
    reads or writes numba's on-disk cache of the time loop.  Two processes compiling into an
    empty cache at once, as the two jobs of a fresh clone's ``snakemake -j2`` do, can otherwise
    leave one loading the other's half-written entries, and it dies with a segmentation fault
    (numba issues 4807 and 10128; it happened here to one job of a fresh clone's
    ``snakemake -j2``).  Where the lock cannot be taken (no ``fcntl``, a read-only install
    whose cache numba keeps per user), the loop is loaded without it.
    """
    try:
        import fcntl  # noqa: PLC0415 (POSIX only)

        CACHE_LOCK.parent.mkdir(exist_ok=True)
        handle = open(CACHE_LOCK, "a")  # noqa: SIM115 (held open while locked)
    except (ImportError, OSError):
        yield
        return
    with handle:
        fcntl.flock(handle, fcntl.LOCK_EX)
        try:
            yield
        finally:
            fcntl.flock(handle, fcntl.LOCK_UN)


DEFERRING_NUMBA = "0.68."
"""The numba release whose ``Cache.load_overload`` :func:`_lowering_deferred` replaces."""


@contextmanager
def _lowering_deferred():
    """Load cached machine code without first installing numba's lowering registries.

    Before it reads the cache, numba's ``Cache.load_overload`` refreshes the CPU target: it
    imports and installs every registry of lowering implementations (numba.np, numba.cpython, the
    typed containers, jitclass and more) and refreshes the typing context.  That is 0.2–0.3 s of
    CPU, a quarter of a process that runs the loop (2026-12-25, interleaved, median of 8: 0.95
    against 1.19 s for importing this module), and only compiling needs it.  Loading needs
    numba's runtime (NRT), which the loop allocates with; this initialises it.  A cache miss
    still returns ``None`` and numba's compiler then refreshes the target itself
    (``numba.core.compiler.CompilerBase``), so compiling is unchanged.  The method replaced for
    the duration is numba 0.68's own less the refresh (:data:`DEFERRING_NUMBA`, the version
    pinned in ``constraints.txt``); with another numba nothing is replaced, and
    ``tests/unit/unsteady/test_kernel_cache.py`` fails, so that a new pin is checked against
    numba's method before it is deferred again.  (The interleaved times above are of the import
    alone, without bytecode caching of the package's own modules.)
    """
    import numba  # noqa: PLC0415
    from numba.core.caching import Cache  # noqa: PLC0415
    from numba.core.runtime import nrt  # noqa: PLC0415

    if not numba.__version__.startswith(DEFERRING_NUMBA):
        yield
        return

    def load_overload(cache, signature, target_context):
        nrt.rtsys.initialize(target_context)
        with cache._guard_against_spurious_io_errors():  # noqa: SLF001 (numba's own method, less the refresh)
            return cache._load_overload(signature, target_context)  # noqa: SLF001

    numba_load_overload = Cache.load_overload
    Cache.load_overload = load_overload
    try:
        yield
    finally:
        Cache.load_overload = numba_load_overload


def _load() -> None:
    """Load (or, with an empty cache, compile) the time loop at import, as a Fortran extension is
    loaded at import: a run's first step then costs what the others do.  One step of a small
    dry-bed state in each dimensionality, under :func:`_cache_locked` and
    :func:`_lowering_deferred`.
    """
    params = np.zeros(WALL + 4)
    params[G_NORMAL], params[DX], params[DY], params[CFL], params[PERIOD] = 9.0, 1.0, 1.0, 0.4, np.inf
    with _cache_locked(), _lowering_deferred():
        for rows, two_dimensional in ((1, False), (4, True)):
            state = np.zeros((3, rows, 4))
            state[0, :, 0] = 1.0
            integrate(
                state,
                0.0,
                1e-3,
                1,
                PERIODIC,
                WALL_FRICTIONLESS,
                two_dimensional,
                False,
                params,
                SSP_RK43,
                np.empty_like(state),
                np.empty(COLUMN_ITERATIONS + 1),
                1,
            )


_load()
