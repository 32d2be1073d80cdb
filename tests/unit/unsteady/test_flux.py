"""The central-upwind flux divergence of chuteflow.unsteady.flux: the properties its module docstring states.

The transport part of (3.7)–(3.9), F = (hū, hū² + ½g'h², hūv̄), is checked on small ghost-padded
states built with :func:`chuteflow.unsteady.boundaries.pad`.
"""

import math

import numpy as np
import pytest

from chuteflow.unsteady import kernels
from chuteflow.unsteady.boundaries import Boundaries, pad
from chuteflow.unsteady.flux import flux_divergence

G_NORMAL = 9.81 * math.cos(math.radians(26.0))
EPS = np.finfo(float).eps


def state(h, u, v=None):
    """Q = (h, hū, hv̄) of shape (3, ny, nx) from the primitive fields."""
    h = np.atleast_2d(np.asarray(h, dtype=float))
    u = np.broadcast_to(np.asarray(u, dtype=float), h.shape)
    v = np.zeros_like(h) if v is None else np.broadcast_to(np.asarray(v, dtype=float), h.shape)
    return np.stack([h, h * u, h * v])


def divergence(q, dx, dy, two_dimensional, x_boundary="periodic"):
    """Flux_divergence of the padded q: (rate, speed_x, speed_y, fluxes through x = 0 and x = L (3, 2, ny))."""
    h, u, v = pad(q, Boundaries(x_boundary, two_dimensional, G_NORMAL))
    return flux_divergence(h, u, v, dx, dy, two_dimensional, G_NORMAL)


def random_state(rng, ny, nx, two_dimensional, dry_fraction=0.0):
    h = rng.uniform(0.002, 0.01, (ny, nx)) * (rng.uniform(size=(ny, nx)) >= dry_fraction)
    h[0, 0] = 0.006  # never all dry
    u = rng.normal(0.0, 0.5, (ny, nx))
    v = rng.normal(0.0, 0.5, (ny, nx)) if two_dimensional else None
    return state(h, u, v)


@pytest.mark.parametrize("two_dimensional", [False, True], ids=["1d", "2d"])
@pytest.mark.parametrize("x_boundary", ["periodic", "closed-at-rest"])
def test_uniform_state_has_zero_rate_exactly(two_dimensional, x_boundary):
    """Module docstring, Reconstruction: the incline is flat, so a uniform state has identical fluxes on
    every face and stays uniform to the last bit (the steady uniform flows of test (b)); also at
    rest between closed ends and sidewalls, where the hydrostatic pressure ½g'h² is balanced exactly.
    """
    ny, nx = (5, 7) if two_dimensional else (1, 7)
    speed = 0.0 if x_boundary == "closed-at-rest" else 0.37
    q = state(np.full((ny, nx), 0.0046), speed)
    rate, *_ = divergence(q, 0.01, 0.008, two_dimensional, x_boundary.removesuffix("-at-rest"))
    assert rate.shape == (3, ny, nx)
    assert np.all(rate == 0.0)


@pytest.mark.parametrize("two_dimensional", [False, True], ids=["1d", "2d"])
def test_periodic_run_conserves_mass_and_downslope_momentum(two_dimensional):
    """Solver docstring: with periodic x-boundaries mass changes only through the boundary fluxes, so is
    conserved to round-off; the sidewalls carry no mass and no ū-momentum (mirrored ghosts, contact
    upwinding), so Σ rate of h and of hū vanish up to the summation's round-off.
    """
    rng = np.random.default_rng(7)
    ny, nx = (6, 9) if two_dimensional else (1, 9)
    q = random_state(rng, ny, nx, two_dimensional, dry_fraction=0.3)
    rate, *_ = divergence(q, 0.01, 0.008, two_dimensional)
    for component in (0, 1):
        terms = rate[component]
        assert np.abs(terms).sum() > 0.0
        assert abs(terms.sum()) <= 8 * EPS * np.abs(terms).sum()


def test_reflected_state_gives_reflected_rate_exactly():
    """The scheme is symmetric under x → −x: reflecting h, ū → −ū (the MP5 and Koren stencils and the
    one-sided speeds a± of the module docstring exchange sides) reflects the mass rate and
    reverses the momentum rate, bit for bit.
    """
    rng = np.random.default_rng(3)
    q = random_state(rng, 1, 12, False, dry_fraction=0.25)
    mirrored = q[:, :, ::-1].copy()
    mirrored[1] *= -1.0
    rate, speed, *_ = divergence(q, 0.01, 1.0, False)
    rate_mirrored, speed_mirrored, *_ = divergence(mirrored, 0.01, 1.0, False)
    np.testing.assert_array_equal(rate_mirrored[0], rate[0, :, ::-1])
    np.testing.assert_array_equal(rate_mirrored[1], -rate[1, :, ::-1])
    assert speed_mirrored == speed


@pytest.mark.parametrize(("ny", "nx"), [(7, 7), (450, 4)])
def test_transposed_state_gives_transposed_rate(ny, nx):
    """G is F with the roles of ū and v̄ exchanged (module docstring): with closed ends and sidewalls
    (both mirrors reversing the normal momentum) and Δx = Δy, the transposed state, ū ↔ v̄, has
    the transposed rate with the momentum components exchanged, to round-off (the x and y sweeps
    add to the rate in the other order).  On 450 × 4 cells the y sweep takes three passes along
    the line of padded rows (:data:`.kernels.LINE_CELLS`), carrying each pass's last row to the
    next, and the x sweep of the transposed state four rows per pass.
    """
    rng = np.random.default_rng(11)
    q = random_state(rng, ny, nx, True, dry_fraction=0.2)
    transposed = np.stack([q[0].T, q[2].T, q[1].T])
    rate, speed_x, speed_y, _ = divergence(q, 0.01, 0.01, True, "closed")
    rate_t, speed_x_t, speed_y_t, _ = divergence(transposed, 0.01, 0.01, True, "closed")
    scale = np.abs(rate).max()
    np.testing.assert_allclose(rate_t[0], rate[0].T, rtol=0, atol=4 * EPS * scale)
    np.testing.assert_allclose(rate_t[1], rate[2].T, rtol=0, atol=4 * EPS * scale)
    np.testing.assert_allclose(rate_t[2], rate[1].T, rtol=0, atol=4 * EPS * scale)
    assert (speed_x_t, speed_y_t) == (speed_y, speed_x)


def test_shear_flow_has_no_flux_across_y_faces():
    """Module docstring, Flux: with contact upwinding a flow ū(y), v̄ = 0, h = h₀ has zero flux across
    every y-face, exactly (the plain central-upwind flux would diffuse ū with a viscosity ≈ cΔy).
    Uniform in x, its rate is then exactly zero.
    """
    ny, nx = 8, 4
    y = (np.arange(ny) + 0.5) / ny
    u = 0.4 * np.sin(math.pi * y) + 0.1 * np.cos(5.0 * y)  # not monotone: the limiter acts too
    q = state(np.full((ny, nx), 0.005), u[:, None] * np.ones((ny, nx)))
    rate, _, speed_y, _ = divergence(q, 0.01, 0.006, True)
    assert np.all(rate == 0.0)
    assert speed_y == pytest.approx(math.sqrt(G_NORMAL * 0.005), rel=EPS)


def thin_and_thick_states(rng, ny, nx, two_dimensional, count):
    """Wet states where MP5's face thicknesses can sum to far more than twice a cell's: thicknesses
    log-uniform over 1e-9–1e-2 m side by side, and a smooth valley almost dry at its bottom under
    a diverging flow, both at Froude numbers of several.
    """
    x = np.arange(nx) - (nx - 1) / 2
    for k in range(count):
        if k % 2:
            h = 10.0 ** rng.uniform(-9.0, -2.0, (ny, nx))
            u = rng.normal(0.0, 3.0, (ny, nx))
        else:
            bottom = 10.0 ** rng.uniform(-9.0, -4.0)
            h = np.tile(bottom + rng.uniform(1e-4, 1e-2) * (x - rng.uniform(-0.5, 0.5)) ** 2, (ny, 1))
            u = np.tile(rng.uniform(0.1, 5.0) * np.tanh(x / rng.uniform(0.5, 3.0)), (ny, 1))
        yield state(h, u, rng.normal(0.0, 3.0, (ny, nx)) if two_dimensional else None)


@pytest.mark.parametrize("two_dimensional", [False, True], ids=["1d", "2d"])
def test_forward_euler_at_courant_0_4_keeps_thickness_nonnegative(two_dimensional):
    """Module docstring, Flux: a forward-Euler stage at σ = Δt (a_x/Δx + a_y/Δy) = 0.4, a_x, a_y the
    solver's bounds of the face speeds (:func:`.kernels.time_step_rates`), keeps h ≥ 0: for states
    with dry cells next to fast wet ones (Koren's faces), and for wet thin and thick cells side by
    side, where MP5 alone left h < 0 in one state of seven (its faces next to a cell of 2e-10 m
    were 10⁴ times thicker than the cell) until cells past the 2.5 h̄ budget took Koren's faces.
    """
    rng = np.random.default_rng(5)
    ny, nx = (6, 10) if two_dimensional else (1, 10)
    dx, dy = 0.01, 0.007
    bounds = Boundaries("periodic", two_dimensional, G_NORMAL)
    faster = [[[1.0]], [[6.0]], [[6.0]]]  # Froude numbers of several: the outflow of a cell is what empties it
    dry = [random_state(rng, ny, nx, two_dimensional, dry_fraction=0.5) * faster for _ in range(40)]
    for q in [*dry, *thin_and_thick_states(rng, ny, nx, two_dimensional, 400)]:
        padded = pad(q, bounds)
        rate, *_ = flux_divergence(*padded, dx, dy, two_dimensional, G_NORMAL)
        speeds, _, _ = kernels.time_step_rates(*padded, two_dimensional, G_NORMAL, dx, dy, 0.0, 1)
        thickness = q[0] + 0.4 / speeds * rate[0]
        assert thickness.min() >= -4 * EPS * q[0].max()


def one_sided_speeds(h_l, n_l, h_r, n_r):
    """(a⁺, a⁻) of the module docstring's Flux for the two states of a face."""
    c_l, c_r = math.sqrt(G_NORMAL * h_l), math.sqrt(G_NORMAL * h_r)
    return max(n_l + c_l, n_r + c_r, 0.0), min(n_l - c_l, n_r - c_r, 0.0)


def face_states(rng, count):
    """Random (h⁻, ū⁻, v̄⁻, h⁺, ū⁺, v̄⁺) of ``count`` faces, a third of the sides dry."""
    h = rng.uniform(0.0, 0.01, (2, count)) * (rng.uniform(size=(2, count)) > 1 / 3)
    u = rng.normal(0.0, 0.5, (2, count)) * (h > 0)
    t = rng.normal(0.0, 0.5, (2, count)) * (h > 0)
    return h[0], u[0], t[0], h[1], u[1], t[1]


def test_face_flux_is_central_upwind_with_kurganov_lins_anti_diffusion():
    """Module docstring, Flux: (a⁺F(q⁻) − a⁻F(q⁺) + a⁺a⁻(q⁺ − q⁻ − δq))/(a⁺ − a⁻), δq = minmod(q⁺ − q*,
    q* − q⁻) with q* the fan's mean state, written out here as the docstring has it; and the
    tangential momentum carried by the upwinded mass flux.
    """
    rng = np.random.default_rng(11)
    for h_l, n_l, t_l, h_r, n_r, t_r in zip(*face_states(rng, 300), strict=True):
        if h_l == h_r == 0.0:
            continue
        a_plus, a_minus = one_sided_speeds(h_l, n_l, h_r, n_r)
        left, right = np.array([h_l, h_l * n_l]), np.array([h_r, h_r * n_r])
        flux_l = np.array([h_l * n_l, h_l * n_l**2 + 0.5 * G_NORMAL * h_l**2])
        flux_r = np.array([h_r * n_r, h_r * n_r**2 + 0.5 * G_NORMAL * h_r**2])
        middle = (a_plus * right - a_minus * left - (flux_r - flux_l)) / (a_plus - a_minus)
        up, down = right - middle, middle - left
        delta = np.where(up * down > 0, np.sign(up) * np.minimum(abs(up), abs(down)), 0.0)
        expected = (a_plus * flux_l - a_minus * flux_r + a_plus * a_minus * (right - left - delta)) / (a_plus - a_minus)
        mass, normal, tangential, speed = kernels._central_upwind(h_l, n_l, t_l, h_r, n_r, t_r, G_NORMAL)
        scale = (a_plus - a_minus) * max(h_l, h_r)
        assert mass == pytest.approx(expected[0], abs=1e-13 * scale)
        assert normal == pytest.approx(expected[1], abs=1e-13 * scale * (a_plus - a_minus))
        assert tangential == (mass * t_l if mass > 0 else mass * t_r)
        assert speed == max(a_plus, -a_minus)


def test_face_mass_flux_lies_between_its_one_sided_bounds():
    """Module docstring, Flux: a⁻h⁺ ≤ H ≤ a⁺h⁻ on every face, the anti-diffusion term included, the
    bound the positivity of a forward-Euler stage rests on; HLL's flux (δh = 0) comes nearer
    them only where δh pushes it there.
    """
    rng = np.random.default_rng(12)
    h_l, n_l, t_l, h_r, n_r, t_r = face_states(rng, 20000)
    near_either = 0
    for face in zip(h_l, n_l, t_l, h_r, n_r, t_r, strict=True):
        mass, *_ = kernels._central_upwind(*face, G_NORMAL)
        a_plus, a_minus = one_sided_speeds(face[0], face[1], face[3], face[4])
        slack = 4 * EPS * (a_plus - a_minus) * max(face[0], face[3])
        assert a_minus * face[3] - slack <= mass <= a_plus * face[0] + slack
        near_either += min(mass - a_minus * face[3], a_plus * face[0] - mass) < 0.05 * (a_plus - a_minus) * max(
            face[0], face[3], 1e-300
        )
    assert near_either > 100  # the bounds are approached, so the check is not vacuous


def face_bound(q):
    """B(q) on the faces i + 1/2 of a periodic line (the docstring below)."""
    second = np.abs(np.roll(q, 1) - 2 * q + np.roll(q, -1))
    return np.maximum(np.abs(q), np.abs(np.roll(q, -1))) + 0.5 * np.maximum(second, np.roll(second, -1))


def test_speed_is_the_largest_characteristic_speed():
    """The returned speed is max over the faces of max(a⁺, −a⁻), a± = max/min(ū ± c) with c = √(g'h)
    (module docstring): it is |ū| + c where that is largest over a plateau of cells, and, a face
    value passing the two cells' values by at most half a second difference, it never exceeds
    B(ū) + √(g' B(h)) over the faces, B(q) = max(|q_i|, |q_{i+1}|) + ½ max(|δ²q_i|, |δ²q_{i+1}|).
    """
    h = np.array([0.004, 0.002, 0.003, 0.006, 0.006, 0.006, 0.006, 0.001, 0.005, 0.002])
    u = np.array([0.3, -0.5, 0.1, -0.8, -0.8, -0.8, -0.8, 0.2, 0.6, 0.0])
    _, speed, speed_y, _ = divergence(state(h, u), 0.01, 1.0, False, "closed")
    assert speed == pytest.approx(0.8 + math.sqrt(G_NORMAL * 0.006), rel=2 * EPS)
    assert speed_y == 0.0
    rng = np.random.default_rng(2)
    for _ in range(20):
        q = random_state(rng, 1, 10, False, dry_fraction=0.3)
        _, speed, _, _ = divergence(q, 0.01, 1.0, False)
        h = q[0, 0]
        u = np.divide(q[1, 0], h, out=np.zeros_like(h), where=h > 0)
        faces = face_bound(u) + np.sqrt(G_NORMAL * face_bound(h))
        assert speed <= faces.max() * (1 + 2 * EPS)


def _cell_averages(f, n):
    nodes, weights = np.polynomial.legendre.leggauss(8)
    points = (np.arange(n)[:, None] + 0.5 * (nodes[None, :] + 1.0)) / n
    return 0.5 * (f(points) * weights).sum(axis=1)


def test_divergence_of_a_smooth_periodic_flow_converges_at_second_order():
    """Module docstring, Reconstruction: MP5 keeps its fifth order at smooth extrema, but ū is
    (hū)/h of cell averages, O(Δx²) from the average of ū; so −∂F/∂x of a smooth periodic
    flow converges at second order in the mean (L¹) against the exact cell average
    (F(x_{i−1/2}) − F(x_{i+1/2}))/Δx, for the mass and the momentum flux.
    """

    def thickness(x):
        return 0.01 * (1.0 + 0.2 * np.sin(2.0 * math.pi * x))

    def velocity(x):
        return 0.5 + 0.1 * np.cos(2.0 * math.pi * x)

    def mass_flux(x):
        return thickness(x) * velocity(x)

    def momentum_flux(x):
        return thickness(x) * velocity(x) ** 2 + 0.5 * G_NORMAL * thickness(x) ** 2

    errors = []
    for n in (32, 64, 128):
        q = np.zeros((3, 1, n))
        q[0, 0] = _cell_averages(thickness, n)
        q[1, 0] = _cell_averages(mass_flux, n)
        rate, *_ = divergence(q, 1.0 / n, 1.0, False)
        faces = np.arange(n + 1) / n
        exact = [(f(faces[:-1]) - f(faces[1:])) * n for f in (mass_flux, momentum_flux)]
        errors.append([np.abs(rate[c, 0] - exact[c]).mean() for c in (0, 1)])
    orders = np.log2(np.array(errors[:-1]) / np.array(errors[1:]))
    assert orders.min() >= 1.95, orders


@pytest.mark.parametrize("two_dimensional", [False, True], ids=["1d", "2d"])
def test_the_time_step_bounds_the_face_speeds_of_the_flux(two_dimensional):
    """The time step's rate a_x/Δx + a_y/Δy (:func:`.kernels.time_step_rates`, solver docstring) is at
    least that of the speeds the flux finds on its faces, so a step at Courant number 1/2 keeps
    the positivity of the test above.  The first state pairs a fast thin cell with a slow thick
    one, where the larger of the two cells' |ū| + √(g'h) fell 27 % short of the face speed.
    """
    rng = np.random.default_rng(11)
    ny, nx = (5, 6) if two_dimensional else (1, 6)
    dx, dy = 1.0, 0.7
    h = np.array([0.1, 0.0058, 0.89, 0.079, 0.0032, 0.044])
    u = np.array([0.46, 2.9, 0.49, -2.07, 0.05, -0.05])
    states = [state(np.tile(h, (ny, 1)), u, np.tile(u[::-1], (ny, 1)) if two_dimensional else None)]
    states += [random_state(rng, ny, nx, two_dimensional, dry_fraction=0.3) * [[[1.0]], [[6.0]], [[6.0]]]]
    states += [random_state(rng, ny, nx, two_dimensional, dry_fraction=0.3) for _ in range(200)]
    bounds = Boundaries("periodic", two_dimensional, G_NORMAL)
    for q in states:
        padded = pad(q, bounds)
        _, speed_x, speed_y, _ = flux_divergence(*padded, dx, dy, two_dimensional, G_NORMAL)
        rate, _, _ = kernels.time_step_rates(*padded, two_dimensional, G_NORMAL, dx, dy, 0.0, 1)
        assert speed_x / dx + speed_y / dy <= rate * (1 + 4 * EPS)


def test_the_largest_speed_of_a_row_is_nan_if_any_is():
    """kernels._largest, as numpy's max: a NaN face speed reaches the step, which names the bad cell
    (Python's max would keep whichever came first).
    """
    work = np.zeros((10, 2, 8))
    work[9, 1, :5] = [0.5, 2.0, 1.0, 3.0, 0.25]
    assert kernels._largest(work, 9, 1, 5) == 3.0
    assert kernels._largest(work, 9, 1, 3) == 2.0
    for position in range(5):
        nan_row = work.copy()
        nan_row[9, 1, position] = np.nan
        assert np.isnan(kernels._largest(nan_row, 9, 1, 5)), position


def x_rates(q, x_boundary):
    """The x-sweep's rates (kernels.x_sweep) of the rows of q, swept in one line (one thread)."""
    ny, nx = q.shape[1:]
    two_dimensional = ny > 1
    h, u, v = pad(q, Boundaries(x_boundary, two_dimensional, G_NORMAL))
    rate = np.zeros((3, ny, nx))
    row0 = kernels.GHOSTS if two_dimensional else 0
    kernels.x_sweep(h, u, v, row0, kernels.GHOSTS, G_NORMAL, 0.01, rate, np.zeros(ny), np.zeros((3, 2, ny)), 1)
    return rate


@pytest.mark.parametrize("x_boundary", ["closed", "periodic"])
def test_a_rows_rates_do_not_depend_on_the_dry_cells_its_sweep_skips(x_boundary):
    """kernels._x_pass computes the fluxes only between two cells before a line's first non-zero h
    and two after its last (``_wet_window``).  A row's x-rates are its own, so the rates of a row
    with wet patches on a dry bed, swept alone (the window skips the dry ends), equal bit for bit
    those of the same row swept in one line between two rows wet everywhere (no cell is
    skipped), with the patches at the ends of the row, next to them and in its middle, and with
    a NaN momentum in a dry cell (the dry bed's faces are zero whatever its velocities).
    """
    rng = np.random.default_rng(4)
    nx = 40
    patch_sets = [[(0, 3), (20, 24)], [(2, 6)], [(15, 16)], [(30, 38)], [(37, 40)], [(1, 2), (38, 39)]]
    for wet, nan_cell in [*((patches, None) for patches in patch_sets), ([(30, 38)], 10)]:
        patches = np.zeros(nx)
        for first, last in wet:
            patches[first:last] = rng.uniform(0.002, 0.01, last - first)
        wet_everywhere = rng.uniform(0.002, 0.01, (2, nx))
        rows = state(np.stack([wet_everywhere[0], patches, wet_everywhere[1]]), rng.normal(0.0, 0.5, (3, nx)))
        if nan_cell is not None:
            rows[1, 1, nan_cell] = np.nan  # hū of a dry cell
        alone, together = x_rates(rows[:, 1:2], x_boundary)[:, 0], x_rates(rows, x_boundary)[:, 1]
        assert np.any(alone != 0.0) and np.array_equal(alone, together, equal_nan=True), wet
        assert np.array_equal(np.signbit(alone), np.signbit(together)), wet
