"""Gravity and basal friction g h S of (2.4)–(2.6) in chuteflow.unsteady.sources: the implicit update and
its midpoint step, checked against the properties of the module docstring and the exact solutions.
"""

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from chuteflow.physics.material import TABLE1
from chuteflow.unsteady.sources import Sources

SLOPE_DEG = 26.0
G_NORMAL = TABLE1.g_normal(SLOPE_DEG)
G_ALONG = TABLE1.gravity_m_s2 * math.sin(math.radians(SLOPE_DEG))
EPS = np.finfo(float).eps
POULIQUEN = Sources(
    G_NORMAL, G_ALONG, TABLE1.mu1, TABLE1.mu2, TABLE1.beta * math.sqrt(G_NORMAL) / TABLE1.length_scale_m
)


def coulomb(delta_deg, g_along=G_ALONG, wall=0.0):
    mu = math.tan(math.radians(delta_deg))
    return Sources(G_NORMAL, g_along, mu, mu, 0.0, wall)


def state(h, u, v=0.0):
    h = np.atleast_2d(np.asarray(h, dtype=float))
    return np.stack([h, h * np.broadcast_to(u, h.shape), h * np.broadcast_to(v, h.shape)])


def test_thickness_is_unchanged_dry_cells_stay_at_rest_and_q_is_kept():
    """Step: a new state, q kept; the sources change only the velocity (h is copied bit for bit) and a
    dry cell has no velocity to change.
    """
    rng = np.random.default_rng(0)
    q = state(rng.uniform(0.001, 0.01, (3, 4)), rng.normal(0.0, 0.5, (3, 4)), rng.normal(0.0, 0.5, (3, 4)))
    q[:, 1, 2] = 0.0
    kept = q.copy()
    for sources in (POULIQUEN, coulomb(24.0)):
        new = sources.step(q, 0.01)
        np.testing.assert_array_equal(q, kept)
        np.testing.assert_array_equal(new[0], q[0])
        assert new[1, 1, 2] == 0.0 and new[2, 1, 2] == 0.0


@pytest.mark.parametrize("delta_deg", [20.0, 30.0], ids=["accelerating", "decelerating"])
@pytest.mark.parametrize("dt", [1e-4, 1e-2, 0.5])
def test_coulomb_step_is_the_exact_solution(delta_deg, dt):
    """Module docstring: for Coulomb friction s = max(|w| − D tan δ, 0), w = ū + Δt g sin ζ, D = Δt g cos ζ;
    for a cell moving downslope the midpoint step gives the same over the whole Δt, which is the exact
    solution of du/dt = g sin ζ − g cos ζ tan δ (linear in t) until the cell stops, and 0 after.
    """
    sources = coulomb(delta_deg)
    u = np.array([0.0, 1e-3, 0.05, 0.3, 1.2])
    h = np.full(u.shape, 0.004)
    new = sources.step(state(h, u), dt)
    exact = np.maximum(u + dt * (G_ALONG - G_NORMAL * math.tan(math.radians(delta_deg))), 0.0)
    np.testing.assert_allclose(new[1, 0] / h, exact, rtol=1e-14, atol=1e-15 * dt * G_ALONG)
    assert np.all(new[2] == 0.0)


def test_coulomb_friction_stops_a_cell_exactly_when_the_drive_is_below_the_static_friction():
    """Module docstring: the cell stops, exactly, when |w| ≤ Δt g cos ζ tan δ, in any direction of
    motion; the midpoint step keeps this (backward Euler over Δt where the half step stops the cell).
    """
    rng = np.random.default_rng(1)
    sources = coulomb(32.0)
    mu = math.tan(math.radians(32.0))
    stopped = 0
    for _ in range(400):
        u, v, dt = rng.normal(0.0, 0.5), rng.normal(0.0, 0.5), rng.uniform(0.005, 0.3)
        drive = math.hypot(u + dt * G_ALONG, v)
        new = sources.step(state(0.003, u, v), dt)
        if drive <= dt * G_NORMAL * mu:
            stopped += 1
            assert new[1, 0, 0] == 0.0 and new[2, 0, 0] == 0.0
        else:
            assert math.hypot(new[1, 0, 0], new[2, 0, 0]) > 0.0
    assert 50 < stopped < 350


@pytest.mark.parametrize("sources", [POULIQUEN, coulomb(24.0, g_along=0.0)], ids=["pouliquen", "coulomb"])
def test_friction_never_reverses_or_lengthens_a_velocity(sources):
    """Module docstring: the friction is parallel to ū^new, so the update never reverses a velocity,
    only shortens it; without gravity along the slope (w = ū) the midpoint step's result is λū with
    0 ≤ λ ≤ 1 (it falls back on backward Euler where the extrapolation would turn the velocity).
    """
    if sources is POULIQUEN:
        sources = Sources(G_NORMAL, 0.0, sources.mu1, sources.mu2, sources.speed_scale)
    rng = np.random.default_rng(2)
    shape = (20, 20)
    u, v = rng.normal(0.0, 0.3, shape), rng.normal(0.0, 0.3, shape)
    q = state(rng.uniform(0.001, 0.01, shape), u, v)
    outcomes = set()
    for dt in (1e-3, 0.02, 0.3):
        new = sources.step(q, dt)
        dot = new[1] * q[1] + new[2] * q[2]
        squared = q[1] ** 2 + q[2] ** 2
        assert np.all(dot >= 0.0)
        assert np.all(dot <= squared)
        np.testing.assert_allclose(new[1] * q[2] - new[2] * q[1], 0.0, atol=4 * EPS * squared.max())
        outcomes |= {bool(d > 0.0) for d in dot.ravel()}
    assert outcomes == {False, True}  # some cells stop, some slide


@pytest.mark.parametrize("dt", [1e-5, 1e-3, 0.1, 10.0, 1e4])
def test_steady_uniform_flow_is_a_fixed_point_for_every_dt(dt):
    """Module docstring: at a steady uniform state, μ_b(h₀, ū₀) = tan ζ (4.8), the root is ū₀ itself to
    round-off for every Δt, so the midpoint step keeps the steady uniform flow of (2.5) steady.
    """
    h0 = np.array([[0.002, 0.0046, 0.01]])
    u0 = TABLE1.uniform_velocity_m_s(SLOPE_DEG, 1.0) * h0**1.5
    q = state(h0, u0)
    new = POULIQUEN.step(q, dt)
    np.testing.assert_allclose(new[1], q[1], rtol=32 * EPS)
    assert np.all(new[2] == 0.0)


def test_midpoint_step_of_pouliquen_friction_converges_at_second_order():
    """Module docstring, Second order: step is the implicit midpoint rule, so for an accelerating cell of
    (2.5)–(2.6), du/dt = g sin ζ − g cos ζ μ_b(h, u), the error at a fixed time falls by 4 per halving
    of Δt (reference: an adaptive Runge–Kutta solution at 10⁻¹³ tolerance).
    """
    h0 = 0.005
    u_start = 0.2 * TABLE1.uniform_velocity_m_s(SLOPE_DEG, h0)
    a = POULIQUEN.speed_scale * h0**1.5
    mu1, mu2 = POULIQUEN.mu1, POULIQUEN.mu2

    def acceleration(_, u):
        return G_ALONG - G_NORMAL * (mu1 + (mu2 - mu1) * u / (u + a))

    end = 0.05
    exact = solve_ivp(acceleration, (0.0, end), [u_start], method="DOP853", rtol=1e-13, atol=1e-15).y[0, -1]
    errors = []
    for steps in (4, 8, 16):
        q = state(h0, u_start)
        for _ in range(steps):
            q = POULIQUEN.step(q, end / steps)
        errors.append(abs(q[1, 0, 0] / h0 - exact))
    orders = np.log2(np.array(errors[:-1]) / np.array(errors[1:]))
    assert exact > 1.4 * u_start
    np.testing.assert_allclose(orders, 2.0, atol=0.02)


def test_inviscid_coulomb_walls_slow_only_the_wall_rows():
    """Module docstring: Coulomb sidewalls without the viscous term apply the traction (4.11) to the
    cells next to a wall, ū ← sgn(ū) max(|ū| − Δt tan ζ_w g cos ζ h/(2Δy), 0); the other rows are not
    touched (here without basal friction or gravity, so that only the wall acts).
    """
    dy = 0.002
    wall = math.tan(math.radians(15.0)) * G_NORMAL / (2.0 * dy)
    sources = Sources(G_NORMAL, 0.0, 0.0, 0.0, 0.0, wall)
    ny = 4
    h = np.full((ny, 5), 0.004)
    u = np.array([0.3, -0.3, 0.01, -0.002, 0.0]) * np.ones((ny, 1))
    dt = 0.01
    new = sources.step(state(h, u), dt)
    loss = dt * wall * 0.004
    expected = np.sign(u[0]) * np.maximum(np.abs(u[0]) - loss, 0.0)
    for row in (0, ny - 1):
        np.testing.assert_allclose(new[1, row] / h[row], expected, rtol=1e-14, atol=1e-17)
    np.testing.assert_array_equal(new[1, 1:-1], state(h, u)[1, 1:-1])
    assert expected[2] == 0.0 < abs(expected[0])
