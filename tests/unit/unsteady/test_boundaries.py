"""Ghost cells of chuteflow.unsteady.boundaries: the x-boundaries (periodic, closed, inflow/outflow) and the
sidewalls, as its module docstring states them.
"""

import math

import numpy as np
import pytest

from chuteflow.unsteady.boundaries import GHOSTS, Boundaries, inflow_face, pad
from chuteflow.unsteady.flux import flux_divergence

G_NORMAL = 9.81 * math.cos(math.radians(26.0))
G = GHOSTS
EPS = np.finfo(float).eps


def random_state(ny, nx, seed=0):
    rng = np.random.default_rng(seed)
    h = rng.uniform(0.002, 0.01, (ny, nx))
    return np.stack([h, h * rng.normal(0.3, 0.2, (ny, nx)), h * rng.normal(0.0, 0.1, (ny, nx))])


def interior(field, two_dimensional):
    return field[G:-G, G:-G] if two_dimensional else field[:, G:-G]


@pytest.mark.parametrize("two_dimensional", [False, True], ids=["1d", "2d"])
def test_interior_holds_the_primitive_fields(two_dimensional):
    """Pad: the primitive fields (h, ū = hū/h, v̄ = hv̄/h), of shape (ny + 2G, nx + 2G), or (1, nx + 2G) in
    1-D, with ū = v̄ = 0 in a dry cell.
    """
    ny, nx = (3, 5) if two_dimensional else (1, 5)
    q = random_state(ny, nx)
    q[:, 0, 1] = [0.0, 1e-3, 1e-3]  # momentum without thickness: dry, at rest
    h, u, v = pad(q, Boundaries("periodic", two_dimensional, G_NORMAL))
    assert h.shape == u.shape == v.shape == ((ny + 2 * G) if two_dimensional else 1, nx + 2 * G)
    np.testing.assert_array_equal(interior(h, two_dimensional), q[0])
    wet = q[0] > 0
    np.testing.assert_allclose(interior(u, two_dimensional)[wet], (q[1] / np.where(wet, q[0], 1))[wet], rtol=1e-15)
    np.testing.assert_allclose(interior(v, two_dimensional)[wet], (q[2] / np.where(wet, q[0], 1))[wet], rtol=1e-15)
    assert interior(u, two_dimensional)[0, 1] == 0.0 and interior(v, two_dimensional)[0, 1] == 0.0


@pytest.mark.parametrize("two_dimensional", [False, True], ids=["1d", "2d"])
def test_periodic_ghosts_wrap(two_dimensional):
    """Module docstring: periodic x-boundaries are wrapped, the G ghosts on each side the last and first G cells."""
    ny, nx = (3, 6) if two_dimensional else (1, 6)
    rows = slice(G, -G) if two_dimensional else slice(None)
    for field in pad(random_state(ny, nx), Boundaries("periodic", two_dimensional, G_NORMAL)):
        np.testing.assert_array_equal(field[rows, :G], field[rows, nx : nx + G])
        np.testing.assert_array_equal(field[rows, nx + G :], field[rows, G : 2 * G])


@pytest.mark.parametrize("two_dimensional", [False, True], ids=["1d", "2d"])
def test_closed_ghosts_mirror_with_downslope_momentum_reversed(two_dimensional):
    """Module docstring: closed x-boundaries (an impermeable end) are mirrored with hū reversed."""
    ny, nx = (3, 6) if two_dimensional else (1, 6)
    rows = slice(G, -G) if two_dimensional else slice(None)
    h, u, v = pad(random_state(ny, nx), Boundaries("closed", two_dimensional, G_NORMAL))
    for field, sign in ((h, 1.0), (u, -1.0), (v, 1.0)):
        np.testing.assert_array_equal(field[rows, :G], sign * field[rows, G : 2 * G][:, ::-1])
        np.testing.assert_array_equal(field[rows, nx + G :], sign * field[rows, nx : nx + G][:, ::-1])


@pytest.mark.parametrize("x_boundary", ["periodic", "closed", "inflow"])
def test_sidewall_ghosts_mirror_with_cross_slope_momentum_reversed(x_boundary):
    """Module docstring, Sidewalls: mirrored with hv̄ reversed (no mass or momentum crosses a wall), in
    every column, the x-ghosts included.
    """
    ny, nx = 4, 5
    bounds = Boundaries(x_boundary, True, G_NORMAL, 0.002, 0.001)
    h, u, v = pad(random_state(ny, nx, seed=3), bounds)
    for field, sign in ((h, 1.0), (u, 1.0), (v, -1.0)):
        np.testing.assert_array_equal(field[:G], sign * field[G : 2 * G][::-1])
        np.testing.assert_array_equal(field[ny + G :], sign * field[ny : ny + G][::-1])


@pytest.mark.parametrize("two_dimensional", [False, True], ids=["1d", "2d"])
def test_supercritical_inflow_imposes_thickness_and_flux(two_dimensional):
    """Module docstring: if the inflow state (q, h_in) has Fr = q/(h_in c_in) ≥ 1 both characteristics
    enter and h = h_in, hū = q are imposed (v̄ = 0), whatever the interior; the outflow copies the last cell.
    """
    flux, thickness = 0.003, 0.001
    bounds = Boundaries("inflow", two_dimensional, G_NORMAL, flux, thickness)
    assert flux / (thickness * math.sqrt(G_NORMAL * thickness)) >= 1.0 and bounds.inflow_supercritical
    ny, nx = (3, 5) if two_dimensional else (1, 5)
    rows = slice(G, -G) if two_dimensional else slice(None)
    h, u, v = pad(random_state(ny, nx), bounds)
    assert np.all(h[rows, :G] == thickness)
    np.testing.assert_allclose(h[rows, :G] * u[rows, :G], flux, rtol=1e-15)
    assert np.all(v[rows, :G] == 0.0)
    for field in (h, u, v):
        np.testing.assert_array_equal(field[rows, nx + G :], np.repeat(field[rows, nx + G - 1 : nx + G], G, axis=1))


def test_froude_number_one_is_supercritical():
    """Module docstring: the inflow is supercritical when Fr ≥ 1, subcritical below."""
    thickness = 0.004
    critical = thickness * math.sqrt(G_NORMAL * thickness)
    assert Boundaries("inflow", False, G_NORMAL, critical, thickness).inflow_supercritical
    assert not Boundaries("inflow", False, G_NORMAL, critical * (1 - 1e-12), thickness).inflow_supercritical


@pytest.mark.parametrize("flux", [1e-5, 1e-3, 0.05])
def test_subcritical_inflow_thickness_keeps_the_outgoing_invariant(flux):
    """Module docstring: for a subcritical inflow only q is imposed, and h_b solves
    q/h_b − 2√(g cos ζ h_b) = R₋ = ū₁ − 2c₁ of the first interior cell, the one positive root of
    2c_b³ + R₋c_b² − q g cos ζ = 0; ū_b = q/h_b and v̄_b = 0 in every ghost of the row.
    """
    bounds = Boundaries("inflow", True, G_NORMAL, flux, 1.0)
    assert not bounds.inflow_supercritical
    h1 = np.array([1e-4, 1e-3, 0.005, 0.02, 0.1])
    u1 = np.array([-0.3, 0.0, 0.2, 1.0, 3.0])
    q = np.zeros((3, 5, 3))
    q[0] = 0.01
    q[0, :, 0], q[1, :, 0] = h1, h1 * u1
    h, u, v = pad(q, bounds)
    boundary = h[G:-G, 0]
    invariant = u1 - 2.0 * np.sqrt(G_NORMAL * h1)
    residual = flux / boundary - 2.0 * np.sqrt(G_NORMAL * boundary) - invariant
    assert np.all(np.abs(residual) <= 1e-12 * np.maximum(np.abs(invariant), flux / boundary))
    for row, r_minus in enumerate(invariant):
        roots = np.roots([2.0, r_minus, 0.0, -flux * G_NORMAL])
        positive = roots[(np.abs(roots.imag) < 1e-12) & (roots.real > 0)].real
        assert positive.size == 1
        assert boundary[row] == pytest.approx(positive[0] ** 2 / G_NORMAL, rel=1e-12)
    np.testing.assert_array_equal(h[G:-G, 1], boundary)
    np.testing.assert_allclose(h[G:-G, :G] * u[G:-G, :G], flux, rtol=1e-15)
    assert np.all(v[G:-G, :G] == 0.0)


def test_inflow_flux_follows_the_periodic_forcing():
    """Module docstring: the inflow flux is q (1 + a sin 2πt/T) with a periodic forcing, q without one,
    and pad imposes the flux of its time t.
    """
    forced = Boundaries("inflow", False, G_NORMAL, 0.002, 0.0005, inflow_amplitude=0.3, inflow_period=0.8)
    for t in (0.0, 0.1, 0.2, 0.5, 1.7):
        assert forced.inflow_flux_at(t) == pytest.approx(0.002 * (1 + 0.3 * math.sin(2 * math.pi * t / 0.8)), rel=1e-15)
    assert forced.inflow_flux_at(0.2) == pytest.approx(0.0026, rel=1e-14)
    assert Boundaries("inflow", False, G_NORMAL, 0.002, 0.0005).inflow_flux_at(3.1) == 0.002
    h, u, _ = pad(random_state(1, 4), forced, t=0.6)
    np.testing.assert_allclose(h[0, :G] * u[0, :G], 0.002 * 0.7, rtol=1e-14)


@pytest.mark.parametrize("two_dimensional", [False, True], ids=["1d", "2d"])
@pytest.mark.parametrize("inflow_thickness", [0.001, 0.02], ids=["supercritical", "subcritical"])
def test_the_inflow_face_carries_the_imposed_flux(two_dimensional, inflow_thickness):
    """Module docstring: the x = 0 face of the inflow carries the physical flux of the boundary state, so
    its mass flux is the imposed q whatever the interior (here slower and thicker than the inflow,
    where the central-upwind flux, the uncorrected rate, lets through another flux); a
    transmissive outflow of a uniform interior lets out its flux hū, and only the first column changes.
    """
    flux, dx = 0.002, 0.01
    ny, nx = (4, 6) if two_dimensional else (1, 6)
    h0, u0 = 0.008, 0.05
    q = np.stack([np.full((ny, nx), h0), np.full((ny, nx), h0 * u0), np.zeros((ny, nx))])
    bounds = Boundaries("inflow", two_dimensional, G_NORMAL, flux, inflow_thickness)
    assert bounds.inflow_supercritical == (inflow_thickness == 0.001)
    h, u, v = pad(q, bounds)
    rate, _, _, fluxes = flux_divergence(h, u, v, dx, dx, two_dimensional, G_NORMAL)
    central = rate.copy()
    assert fluxes.shape == (3, 2, ny)
    assert np.all(np.abs(fluxes[0, 0] - flux) > 0.01 * flux)  # the central-upwind blend at x = 0
    inflow_face(h, u, dx, rate, fluxes, bounds)
    h_b = h[G if two_dimensional else 0, G - 1]
    np.testing.assert_allclose(fluxes[0, 0], flux, rtol=EPS, atol=0)
    np.testing.assert_allclose(fluxes[1, 0], flux**2 / h_b + 0.5 * G_NORMAL * h_b**2, rtol=4 * EPS)
    np.testing.assert_array_equal(fluxes[2, 0], 0.0)
    np.testing.assert_allclose(fluxes[0, 1], h0 * u0, rtol=4 * EPS, atol=0)
    np.testing.assert_allclose(rate[0, :, 0], (flux - h0 * u0) / dx, rtol=1e-12)
    np.testing.assert_allclose(rate[0, :, -1], 0.0, atol=4 * EPS * np.abs(rate[0]).max())
    np.testing.assert_array_equal(rate[:, :, 1:], central[:, :, 1:])
