"""The viscous stress ν h^{3/2} D̄ of (3.1) in (3.8)–(3.9), the wall traction and the viscous time step
of chuteflow.unsteady.viscous: the properties its module docstring states.
"""

import math

import numpy as np
import pytest

from chuteflow.unsteady import kernels
from chuteflow.unsteady.boundaries import Boundaries, pad
from chuteflow.unsteady.viscous import VISCOUS_SAFETY, add_viscous_rate, face_powers, viscous_time_step

G_NORMAL = 9.81 * math.cos(math.radians(26.0))
NU = 0.7
EPS = np.finfo(float).eps
NO_WALL_LAW = np.array([0.0, 0.0, 1.0, 1.0])


def padded(h, u, v, two_dimensional):
    """The ghost-padded (h, ū, v̄), periodic in x, mirrored at the sidewalls."""
    q = np.stack([h, h * u, h * v])
    return pad(q, Boundaries("periodic", two_dimensional, G_NORMAL))


def viscous_rate(h, u, v, dx, dy, two_dimensional, walls=kernels.WALL_FRICTIONLESS, wall_law=NO_WALL_LAW, nu=NU):
    """The viscous rate of q alone (the flux part left at zero)."""
    rate = np.zeros((3, *h.shape))
    add_viscous_rate(rate, *padded(h, u, v, two_dimensional), nu, dx, dy, two_dimensional, walls, wall_law)
    return rate


@pytest.mark.parametrize("two_dimensional", [False, True], ids=["1d", "2d"])
def test_uniform_velocity_has_zero_rate(two_dimensional):
    """Module docstring: the stress is ν h^{3/2} D̄, which vanishes for a uniform velocity whatever h;
    with frictionless walls there is no wall traction either, so the rate is exactly zero.
    """
    rng = np.random.default_rng(1)
    shape = (5, 6) if two_dimensional else (1, 6)
    h = rng.choice(2.0 ** np.arange(-10, -6), shape)  # powers of 2 (1/h exact), so hū/h is ū exactly
    u = np.full(shape, 0.3)
    rate = viscous_rate(h, u, np.zeros(shape), 0.01, 0.008, two_dimensional)
    assert np.all(rate == 0.0)


def _smooth_flow(x, y, length, width):
    """H, ū, v̄ and the exact momentum rates ∂_x σ_xx + ∂_y σ_xy, ∂_x σ_xy + ∂_y σ_yy of the module
    docstring, for fields periodic in x, with ∂ū/∂y = 0 and v̄ = 0 on y = 0, W (frictionless walls).
    """
    k, m = 2.0 * math.pi / length, math.pi / width
    c, s, cy, sy = np.cos(k * x), np.sin(k * x), np.cos(m * y), np.sin(m * y)
    h0, eps, u0, a, b, d = 0.01, 0.3, 0.2, 0.1, 0.05, 0.1
    h = h0 * (1.0 + eps * c * cy)
    h_x, h_y = -h0 * eps * k * s * cy, -h0 * eps * m * c * sy
    coefficient = NU * h**1.5
    coefficient_x, coefficient_y = 1.5 * NU * np.sqrt(h) * h_x, 1.5 * NU * np.sqrt(h) * h_y
    u = u0 + a * c * cy + b * s
    u_x, u_y = -a * k * s * cy + b * k * c, -a * m * c * sy
    u_xx, u_yy, u_xy = -a * k * k * c * cy - b * k * k * s, -a * m * m * c * cy, a * k * m * s * sy
    v = d * s * sy
    v_x, v_y = d * k * c * sy, d * m * s * cy
    v_xx, v_yy, v_xy = -d * k * k * s * sy, -d * m * m * s * sy, d * k * m * c * cy
    rate_x = coefficient_x * u_x + coefficient * u_xx + 0.5 * coefficient_y * (u_y + v_x)
    rate_x += 0.5 * coefficient * (u_yy + v_xy)
    rate_y = 0.5 * coefficient_x * (u_y + v_x) + 0.5 * coefficient * (u_xy + v_xx) + coefficient_y * v_y
    rate_y += coefficient * v_yy
    return h, u, v, rate_x, rate_y


def test_rate_converges_to_the_stress_divergence_at_second_order():
    """Module docstring, Discretisation: stresses on the faces (two-point normal derivatives, averaged
    tangential ones, harmonic-mean h^{3/2}) make the scheme second order: against the exact
    ∂_x σ_xx + ∂_y σ_xy and ∂_x σ_xy + ∂_y σ_yy of a smooth flow with variable h (periodic x,
    frictionless sidewalls) the largest error falls by 4 per halving of the cells.
    """
    length, width = 1.0, 0.5
    errors = []
    for n in (16, 32, 64):
        dx, dy = length / n, width / n
        x, y = np.meshgrid((np.arange(n) + 0.5) * dx, (np.arange(n) + 0.5) * dy)
        h, u, v, exact_x, exact_y = _smooth_flow(x, y, length, width)
        rate = viscous_rate(h, u, v, dx, dy, True)
        assert np.all(rate[0] == 0.0)
        errors.append(
            [
                np.abs(rate[1] - exact_x).max() / np.abs(exact_x).max(),
                np.abs(rate[2] - exact_y).max() / np.abs(exact_y).max(),
            ]
        )
    orders = np.log2(np.array(errors[:-1]) / np.array(errors[1:]))
    assert errors[-1][0] < 2e-3 and errors[-1][1] < 1e-3
    assert orders.min() >= 1.9, orders


def test_no_slip_walls_are_exact_for_a_parabolic_profile():
    """Module docstring, Sidewall traction: the no-slip stress takes ∂ū/∂y at the wall from the parabola
    through ū = 0 on the wall and the first two cells, σ_ns = ½ν h₁^{3/2}(9ū₁ − ū₂)/(3Δy); with the
    interior two-point stresses the scheme is then exact for ū = y(W − y), h = h₀ (the no-slip (4.19)
    profile of constant ∂²ū/∂y²): every cell's rate is ½ν h₀^{3/2} ∂²ū/∂y² = −ν h₀^{3/2}, also next to
    the walls (the two-point (ū₁ − 0)/(Δy/2) would not be).
    """
    ny, nx, width, h0 = 8, 3, 0.5, 0.01
    dy = width / ny
    y = (np.arange(ny) + 0.5) * dy
    u = np.broadcast_to((y * (width - y))[:, None], (ny, nx)).copy()
    rate = viscous_rate(np.full((ny, nx), h0), u, np.zeros((ny, nx)), 0.01, dy, True, kernels.WALL_NO_SLIP)
    np.testing.assert_allclose(rate[1], -NU * h0**1.5, rtol=32 * EPS)
    assert np.all(rate[2] == 0.0)


def test_periodic_x_and_frictionless_walls_conserve_downslope_momentum():
    """Module docstring: the scheme is conservative (stresses on faces), so without wall traction the
    total ū-momentum rate vanishes up to round-off; in one dimension so does the only one.
    """
    rng = np.random.default_rng(4)
    for shape, two_dimensional in (((1, 9), False), ((6, 7), True)):
        h = rng.uniform(0.0, 0.01, shape)
        h[h < 0.002] = 0.0
        u, v = rng.normal(0.0, 0.3, shape), rng.normal(0.0, 0.3, shape)
        if not two_dimensional:
            v[:] = 0.0
        u[h == 0.0] = v[h == 0.0] = 0.0
        rate = viscous_rate(h, u, v, 0.01, 0.008, two_dimensional)
        assert np.abs(rate[1]).sum() > 0.0
        assert abs(rate[1].sum()) <= 16 * EPS * np.abs(rate[1]).sum()


@pytest.mark.parametrize("walls", [kernels.WALL_NO_SLIP, kernels.WALL_FRICTION], ids=["no-slip", "coulomb"])
def test_downslope_momentum_changes_only_by_the_wall_traction(walls):
    """Module docstring, Sidewall traction: the stress on a wall is ∓σ_xy (4.12)–(4.13), the no-slip
    σ_ns = ½ν h₁^{3/2}(9ū₁ − ū₂)/(3Δy) with the outward sign, capped for Coulomb walls (4.11) at
    ½ tan ζ_w g cos ζ h₁²; the total ū-momentum rate is the sum of these over both walls.
    """
    rng = np.random.default_rng(8)
    ny, nx, dx, dy = 6, 5, 0.01, 0.008
    h = rng.uniform(0.002, 0.01, (ny, nx))
    u, v = rng.uniform(0.0, 0.5, (ny, nx)), rng.normal(0.0, 0.1, (ny, nx))
    mu_g = math.tan(math.radians(12.0)) * G_NORMAL  # holds some columns, lets others slip
    wall_law = np.array([mu_g, mu_g, 1.0, 1.0])
    nu = 2e-3  # of the order of (2.27)'s: the Coulomb bound holds some wall cells, not all
    rate = viscous_rate(h, u, v, dx, dy, True, walls, wall_law, nu)

    def wall_stress(h1, u1, u2):
        stress = 0.5 * nu * h1**1.5 * (9.0 * u1 - u2) / (3.0 * dy)
        if walls == kernels.WALL_NO_SLIP:
            return stress
        bound = 0.5 * mu_g * h1**2
        return np.sign(stress) * np.minimum(np.abs(stress), bound)

    bottom, top = wall_stress(h[0], u[0], u[1]), wall_stress(h[-1], u[-1], u[-2])
    if walls == kernels.WALL_FRICTION:
        capped = np.abs(0.5 * nu * h[0] ** 1.5 * (9.0 * u[0] - u[1]) / (3.0 * dy)) > 0.5 * mu_g * h[0] ** 2
        assert capped.any() and not capped.all()
    expected = -(bottom + top).sum() * dx
    assert rate[1].sum() * dx * dy == pytest.approx(expected, rel=1e-13)


def test_face_powers_of_uniform_thickness_are_its_three_halves_power():
    """face_powers: h̄^{3/2} on the x-faces (ny, nx + 1) and y-faces (ny + 1, nx), h̄ the harmonic mean,
    which for equal thicknesses is the thickness.
    """
    h0, ny, nx = 0.0047, 4, 6
    h, _, _ = padded(np.full((ny, nx), h0), np.zeros((ny, nx)), np.zeros((ny, nx)), True)
    x_faces, y_faces = face_powers(h, True)
    assert x_faces.shape == (ny, nx + 1) and y_faces.shape == (ny + 1, nx)
    np.testing.assert_allclose(x_faces, h0**1.5, rtol=2 * EPS)
    np.testing.assert_allclose(y_faces, h0**1.5, rtol=2 * EPS)
    h, _, _ = padded(np.full((1, nx), h0), np.zeros((1, nx)), np.zeros((1, nx)), False)
    x_faces, y_faces = face_powers(h, False)
    assert y_faces is None and x_faces.shape == (1, nx + 1)
    np.testing.assert_allclose(x_faces, h0**1.5, rtol=2 * EPS)


def test_face_powers_are_bounded_by_the_thinner_cell():
    """Module docstring, Discretisation: the harmonic mean keeps the face coefficient at most
    2^{3/2} h_cell^{3/2} next to a front (h̄ ≤ 2 min(h_l, h_r)), zero next to a dry cell, so the
    term degenerates at the front (§2.2).
    """
    h_row = np.array([[0.01, 0.0, 1e-6, 0.01, 0.02, 1e-9, 0.005, 0.0, 0.0, 0.003]])
    h, _, _ = padded(h_row, np.zeros_like(h_row), np.zeros_like(h_row), False)
    x_faces, _ = face_powers(h, False)
    g = kernels.GHOSTS
    left, right = h[0, g - 1 : -g], h[0, g : -g + 1]
    np.testing.assert_allclose(x_faces[0], (2 * left * right / np.maximum(left + right, 1e-300)) ** 1.5, rtol=4 * EPS)
    assert np.all(x_faces[0] <= 2**1.5 * np.minimum(left, right) ** 1.5 * (1 + 4 * EPS))
    assert np.all(x_faces[0][np.minimum(left, right) == 0.0] == 0.0)


def test_viscous_time_step_is_infinite_without_viscosity():
    """viscous_time_step: ∞ if ν = 0 (and for an all-dry state)."""
    h, _, _ = padded(np.full((3, 4), 0.005), np.zeros((3, 4)), np.zeros((3, 4)), True)
    assert viscous_time_step(h, face_powers(h, True), 0.0, 0.01, 0.01, True) == math.inf
    dry, _, _ = padded(np.zeros((3, 4)), np.zeros((3, 4)), np.zeros((3, 4)), True)
    assert viscous_time_step(dry, face_powers(dry, True), NU, 0.01, 0.01, True) == math.inf


def test_viscous_time_step_of_uniform_thickness_and_its_scaling_with_the_cell_size():
    """Module docstring, Stability: for uniform h forward Euler is stable when
    2Δt νh^{1/2}(1/Δx² + 1/Δy²) ≤ 1, and Δt_ν is VISCOUS_SAFETY times that; for any h, Δt_ν scales
    with Δ²: halving both cell sizes quarters it.
    """
    h0, dx, dy = 0.005, 0.0025, 0.002
    h, _, _ = padded(np.full((4, 5), h0), np.zeros((4, 5)), np.zeros((4, 5)), True)
    dt = viscous_time_step(h, face_powers(h, True), NU, dx, dy, True)
    assert dt == pytest.approx(VISCOUS_SAFETY / (2 * NU * math.sqrt(h0) * (1 / dx**2 + 1 / dy**2)), rel=4 * EPS)
    h1, _, _ = padded(np.full((1, 5), h0), np.zeros((1, 5)), np.zeros((1, 5)), False)
    dt1 = viscous_time_step(h1, face_powers(h1, False), NU, dx, 1.0, False)
    assert dt1 == pytest.approx(VISCOUS_SAFETY * dx**2 / (2 * NU * math.sqrt(h0)), rel=4 * EPS)
    rng = np.random.default_rng(6)
    h, _, _ = padded(rng.uniform(0.0, 0.01, (4, 5)), np.zeros((4, 5)), np.zeros((4, 5)), True)
    faces = face_powers(h, True)
    coarse = viscous_time_step(h, faces, NU, dx, dy, True)
    fine = viscous_time_step(h, faces, NU, dx / 2, dy / 2, True)
    assert fine == pytest.approx(coarse / 4, rel=4 * EPS)


def test_a_thin_cell_next_to_a_thick_one_does_not_shorten_the_viscous_time_step():
    """Module docstring: with the harmonic mean the effective viscosity ν h^{1/2} of a thin cell stays
    bounded as h → 0, so a thin front cell gives a Δt_ν no shorter than the uniform flow's (an
    arithmetic mean would give a face coefficient ≈ (h/2)^{3/2} over a cell of thickness ε → 0).
    """
    h0 = 0.005
    uniform, _, _ = padded(np.full((1, 6), h0), np.zeros((1, 6)), np.zeros((1, 6)), False)
    reference = viscous_time_step(uniform, face_powers(uniform, False), NU, 0.01, 1.0, False)
    for thin in (1e-4, 1e-7, 1e-9):
        row = np.array([[h0, h0, h0, thin, 0.0, 0.0]])
        h, _, _ = padded(row, np.zeros_like(row), np.zeros_like(row), False)
        assert viscous_time_step(h, face_powers(h, False), NU, 0.01, 1.0, False) >= reference * (1 - 4 * EPS)


def _velocity_operator(h, dx, dy, two_dimensional, walls):
    """The matrix of (ū, v̄) ↦ ∂(ū, v̄)/∂t = viscous rate / h at fixed h, column by column."""
    cells = h.size
    unknowns = 2 * cells if two_dimensional else cells
    matrix = np.empty((unknowns, unknowns))
    for column in range(unknowns):
        velocity = np.zeros(2 * cells)
        velocity[column] = 1.0
        u, v = velocity[:cells].reshape(h.shape), velocity[cells:].reshape(h.shape)
        rate = viscous_rate(h, u, v, dx, dy, two_dimensional, walls)
        matrix[:, column] = np.concatenate([(rate[1] / h).ravel(), (rate[2] / h).ravel()])[:unknowns]
    return matrix


@pytest.mark.parametrize(
    ("two_dimensional", "walls", "varied"),
    [
        pytest.param(False, kernels.WALL_FRICTIONLESS, False, id="1d-uniform"),
        pytest.param(False, kernels.WALL_FRICTIONLESS, True, id="1d-varied"),
        pytest.param(True, kernels.WALL_FRICTIONLESS, False, id="2d-uniform"),
        pytest.param(True, kernels.WALL_NO_SLIP, False, id="2d-no-slip"),
    ],
)
def test_forward_euler_is_stable_at_the_viscous_limit(two_dimensional, walls, varied):
    """Module docstring, Stability: forward Euler with Δt = Δt_ν/VISCOUS_SAFETY (the bound itself) has
    every amplification factor |1 + Δt λ| ≤ 1, λ the eigenvalues of the discrete viscous operator on
    (ū, v̄): the Fourier bound for uniform h, Gershgorin cell by cell for variable h in one
    dimension.  In one dimension with uniform h the bound is sharp (the checkerboard mode has
    Δt λ = −2).
    """
    shape = (6, 6) if two_dimensional else (1, 12)
    h = np.full(shape, 0.005)
    if varied:
        h *= np.random.default_rng(9).uniform(0.05, 1.0, shape)
    dx, dy = 0.01, 0.007
    matrix = _velocity_operator(h, dx, dy, two_dimensional, walls)
    padded_h, _, _ = padded(h, np.zeros(shape), np.zeros(shape), two_dimensional)
    dt = viscous_time_step(padded_h, face_powers(padded_h, two_dimensional), NU, dx, dy, two_dimensional)
    eigenvalues = np.linalg.eigvals(dt / VISCOUS_SAFETY * matrix)
    assert np.abs(1.0 + eigenvalues).max() <= 1.0 + 1e-12
    if not two_dimensional and not varied:
        assert eigenvalues.real.min() == pytest.approx(-2.0, rel=1e-12)
