"""Ghost cells: the x-boundaries (periodic, closed, inflow/outflow) and the sidewalls.

The state is padded with :data:`GHOSTS` cells on each side in x and, in two dimensions,
in y, enough for the second-order reconstruction of :mod:`chuteflow.unsteady.flux`.

x-boundaries
    *periodic*: wrapped.  *closed*: mirrored with hū reversed (an impermeable end).
    *inflow* at x = 0 with volume flux q = M/(ρW) per unit width (M/ρ in one
    dimension), or q (1 + a sin 2πt/T) with a periodic forcing, and *free outflow* at x = L.  At the inflow the characteristics decide
    what is imposed: ū ± c with c = √(g h cos ζ).  If the given inflow state
    (q, h_in) is supercritical, Fr = q/(h_in c_in) ≥ 1, both characteristics enter and
    h = h_in, hū = q are imposed.  If it is subcritical, only q is imposed; the
    thickness h_b comes from the flow through the outgoing Riemann invariant
    R₋ = ū − 2c of the first interior cell: q/h_b − 2√(g cos ζ h_b) = R₋, a cubic
    2c_b³ + R₋c_b² − q g cos ζ = 0 with exactly one positive root, found by Newton's
    method from a point above it, where the cubic is convex (monotone convergence).
    The outflow copies the last cell (transmissive): when it is supercritical all
    characteristics leave and nothing is imposed; when subcritical this sets the one
    incoming invariant equal to the interior one, a non-reflecting condition.

Sidewalls (y = 0, W)
    Mirrored with hv̄ reversed: no mass or momentum crosses a wall and the pressure
    ½ g h² cos ζ acts on it.  The tangential wall stress is not a ghost-cell matter: it is
    the wall traction of :mod:`chuteflow.unsteady.viscous` (no-slip, Coulomb (4.11)) or
    :mod:`chuteflow.unsteady.sources` (Coulomb without the viscous term).
"""

import math
from dataclasses import dataclass

import numpy as np

GHOSTS = 2
"""Ghost cells on each side: the reconstruction needs the neighbours' neighbours."""

_NEWTON_ITERATIONS = 40


@dataclass(frozen=True)
class Boundaries:
    """What the ghost cells need to know."""

    x_boundary: str
    """``"periodic"``, ``"closed"`` or ``"inflow"``."""
    two_dimensional: bool
    g_normal: float
    """g cos ζ [m s⁻²]."""
    inflow_flux: float = 0.0
    """q [m² s⁻¹], the volume flux per unit width at x = 0."""
    inflow_thickness: float = 0.0
    """h_in [m]."""
    inflow_amplitude: float = 0.0
    """a of the forcing q (1 + a sin 2πt/T)."""
    inflow_period: float = math.inf
    """T [s] of the forcing."""

    def inflow_flux_at(self, t: float) -> float:
        """q(t) = q (1 + a sin 2πt/T) [m² s⁻¹]."""
        return self.inflow_flux * (1.0 + self.inflow_amplitude * math.sin(2.0 * math.pi * t / self.inflow_period))

    @property
    def inflow_supercritical(self) -> bool:
        """Whether the given inflow state has Fr ≥ 1, so that its thickness is imposed."""
        c_in = np.sqrt(self.g_normal * self.inflow_thickness)
        return self.inflow_flux >= self.inflow_thickness * c_in


def subcritical_inflow_thickness(flux: float, invariant: np.ndarray, g_normal: float) -> np.ndarray:
    """h_b with q/h_b − 2√(g cos ζ h_b) = R₋ (the outgoing invariant), per row."""
    target = flux * g_normal
    c = np.maximum(-invariant, 0.0) + np.cbrt(target)  # above the root, where the cubic is convex
    for _ in range(_NEWTON_ITERATIONS):
        step = (2.0 * c**3 + invariant * c**2 - target) / (6.0 * c**2 + 2.0 * invariant * c)
        c = c - step
        if np.all(np.abs(step) <= 1e-15 * c):
            break
    return c**2 / g_normal


def _pad_x(q: np.ndarray, bounds: Boundaries, t: float) -> np.ndarray:
    g = GHOSTS
    padded = np.empty(q.shape[:2] + (q.shape[2] + 2 * g,))
    padded[:, :, g:-g] = q
    if bounds.x_boundary == "periodic":
        padded[:, :, :g] = q[:, :, -g:]
        padded[:, :, -g:] = q[:, :, :g]
        return padded
    if bounds.x_boundary == "closed":
        padded[:, :, :g] = q[:, :, g - 1 :: -1]
        padded[:, :, -g:] = q[:, :, : -g - 1 : -1]
        padded[1, :, :g] *= -1.0
        padded[1, :, -g:] *= -1.0
        return padded
    padded[:, :, -g:] = q[:, :, -1:]  # free outflow
    flux = bounds.inflow_flux_at(t)
    if bounds.inflow_supercritical:
        thickness = np.full(q.shape[1], bounds.inflow_thickness)
    else:
        h1 = q[0, :, 0]
        u1 = np.divide(q[1, :, 0], h1, out=np.zeros_like(h1), where=h1 > 0.0)
        invariant = u1 - 2.0 * np.sqrt(bounds.g_normal * h1)
        thickness = subcritical_inflow_thickness(flux, invariant, bounds.g_normal)
    padded[0, :, :g] = thickness[:, None]
    padded[1, :, :g] = flux
    padded[2, :, :g] = 0.0
    return padded


def pad(q: np.ndarray, bounds: Boundaries, t: float = 0.0) -> np.ndarray:
    """The state at time ``t`` with its ghost cells: shape (3, ny + 2G, nx + 2G), or (3, 1, nx + 2G) in 1-D."""
    padded = _pad_x(q, bounds, t)
    if not bounds.two_dimensional:
        return padded
    g = GHOSTS
    full = np.empty((3, padded.shape[1] + 2 * g, padded.shape[2]))
    full[:, g:-g] = padded
    full[:, :g] = padded[:, g - 1 :: -1]
    full[:, -g:] = padded[:, : -g - 1 : -1]
    full[2, :g] *= -1.0
    full[2, -g:] *= -1.0
    return full
