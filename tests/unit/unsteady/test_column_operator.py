"""The column operator W of ``viscous_stepping`` (:mod:`chuteflow.unsteady.viscous`): its pieces
against their definitions, on random columns.

W's backward-Euler solve is Newton's method on G(U) = U − P(Z(U)); its step must solve
J δ = −G with J the derivative of G, else Newton loses its quadratic convergence (it did, for
rate-dependent walls with ū₁ < 0, until a finite-difference check like this one).  The stress
W solves implicitly must be exactly what the explicit rate drops when ``implicit`` is set.
"""

import numpy as np
import pytest

from chuteflow.unsteady import kernels

G = kernels.GHOSTS
NU, DY, TAU = 0.003, 1e-3, 2e-3
LAWS = {
    "frictionless": (kernels.WALL_FRICTIONLESS, np.array([0.5, 0.5, 1.0, 1.0])),
    "no-slip": (kernels.WALL_NO_SLIP, np.array([0.5, 0.5, 1.0, 1.0])),
    "coulomb, capped": (kernels.WALL_FRICTION, np.array([0.5, 0.5, 1.0, 1.0])),
    "coulomb, holding": (kernels.WALL_FRICTION, np.array([50.0, 50.0, 1.0, 1.0])),
    "rate law": (kernels.WALL_FRICTION, np.array([0.05, 2.0, 0.3, 1.5])),
}


def column(speed_scale, walls, law, h):
    """The params and work rows of a column solve (as :func:`.kernels._column_block` sets them)."""
    params = np.zeros(kernels.WALL + 4)
    names = ("G_NORMAL", "G_ALONG", "MU1", "MU2", "SPEED_SCALE", "DX", "DY", "NU")
    params[[getattr(kernels, name) for name in names]] = [9.0, 4.0, 0.38, 0.64, speed_scale, 0.01, DY, NU]
    params[kernels.WALL :] = law
    n = h.size
    work = np.zeros((kernels.COLUMN_WORK_ROWS, n + 1))
    work[kernels.INVERSE_H, :n] = np.where(h > kernels.DRY, 1.0 / np.maximum(h, 1e-300), 0.0)
    work[kernels.FRICTION_A, :n] = speed_scale * h**1.5
    kernels._column_faces(h, TAU, NU, DY, work[kernels.FACE_U], work[kernels.FACE_V])
    return params, work


def residual(h, base, u, v, params, walls, work):
    """G(U) of the column, (u part, v part) stacked."""
    kernels._column_drive(h, base, u, v, TAU, params[kernels.G_ALONG], NU, DY, walls, params[kernels.WALL :], work)
    kernels._column_residual(h, u, v, TAU * params[kernels.G_NORMAL], params[kernels.MU1], params[kernels.MU2], work)
    n = h.size
    return np.concatenate([work[kernels.RESIDUAL_U, :n], work[kernels.RESIDUAL_V, :n]])


@pytest.mark.parametrize("speed_scale", [0.5, 0.0], ids=["pouliquen", "coulomb"])
@pytest.mark.parametrize("wall_speed", [1.0, -1.0], ids=["u1>0", "u1<0"])
@pytest.mark.parametrize("wall", LAWS)
def test_newtons_step_solves_with_the_derivative_of_the_residual(wall, wall_speed, speed_scale):
    """|J_fd δ + r| ≤ 1e-6 |r| for Newton's δ of a random right-hand side r, J_fd the central
    finite-difference Jacobian of G (step 1e-7: its error is about 1e-9 here), on a column with
    cross-channel motion (v̄ ≠ 0) and one dry cell, the wall cells moving either way.
    """
    walls, law = LAWS[wall]
    rng = np.random.default_rng(0)
    n = 8
    h = rng.uniform(2e-3, 8e-3, n)
    h[4] = 0.0
    base = np.stack([rng.uniform(0.2, 1.0, n), rng.uniform(-0.3, 0.3, n)]) * (h > 0.0)
    u, v = (base + rng.uniform(-0.05, 0.05, (2, n))) * (h > 0.0)
    u[0], u[-1] = 0.3 * wall_speed, 0.2 * wall_speed
    params, work = column(speed_scale, walls, law, h)
    x = np.concatenate([u, v])
    jacobian = np.zeros((2 * n, 2 * n))
    for k in range(2 * n):
        step = 1e-7 * max(1.0, abs(x[k]))
        plus, minus = x.copy(), x.copy()
        plus[k] += step
        minus[k] -= step
        jacobian[:, k] = (
            residual(h, base, plus[:n].copy(), plus[n:].copy(), params, walls, work.copy())
            - residual(h, base, minus[:n].copy(), minus[n:].copy(), params, walls, work.copy())
        ) / (2.0 * step)
    residual(h, base, u, v, params, walls, work)  # Newton's step is taken at (u, v)
    r = rng.standard_normal(2 * n)
    du, dv = r[:n].copy(), r[n:].copy()
    kernels._column_newton_step(
        h, TAU * params[kernels.G_NORMAL], params[kernels.MU1], params[kernels.MU2], work, du, dv
    )
    assert np.abs(jacobian @ np.concatenate([du, dv]) + r).max() <= 1e-6 * np.abs(r).max()


@pytest.mark.parametrize("wall", LAWS)
def test_the_column_operator_solves_exactly_the_stress_the_explicit_rate_drops(wall):
    """viscous_y(implicit=False) − viscous_y(implicit=True) = h (Z − base) of the column drive
    with τ = 1 and no gravity: the interior normal derivatives, σ_yy at the walls and the wall
    traction, and nothing else (to round-off), with dry cells among the wet.
    """
    walls, law = LAWS[wall]
    rng = np.random.default_rng(1)
    ny, nx = 9, 5
    h = rng.uniform(1e-3, 8e-3, (ny + 2 * G, nx + 2 * G))
    h[rng.random(h.shape) < 0.15] = 0.0
    u, v = rng.normal(0.4, 0.3, h.shape), rng.normal(0.0, 0.2, h.shape)
    u[h == 0.0] = v[h == 0.0] = 0.0
    for k in range(G):  # the sidewall ghosts of pad_primitive: mirrored, v̄ reversed
        h[G - 1 - k], u[G - 1 - k], v[G - 1 - k] = h[G + k], u[G + k], -v[G + k]
        top, inner = G + ny + k, G + ny - 1 - k
        h[top], u[top], v[top] = h[inner], u[inner], -v[inner]
    rates = []
    for implicit in (False, True):
        rate = np.zeros((3, ny, nx))
        kernels.viscous_y(h, u, v, G, NU, 0.01, DY, walls, law, implicit, rate, 1)
        rates.append(rate)
    dropped = rates[0] - rates[1]
    for i in range(nx):
        cells = h[G : G + ny, G + i].copy()
        velocities = np.stack([u[G : G + ny, G + i], v[G : G + ny, G + i]])
        params, work = column(0.5, walls, law, cells)
        kernels._column_faces(cells, 1.0, NU, DY, work[kernels.FACE_U], work[kernels.FACE_V])
        kernels._column_drive(cells, np.zeros((2, ny)), *velocities.copy(), 1.0, 0.0, NU, DY, walls, law, work)
        implicit_rate = np.stack([work[kernels.DRIVE_U, :ny], work[kernels.DRIVE_V, :ny]]) * cells
        scale = np.abs(rates[0][1:, :, i]).max()
        assert np.abs(dropped[1:, :, i] - implicit_rate).max() <= 1e-12 * scale, i
