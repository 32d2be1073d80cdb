"""Ghost cells: the x-boundaries (periodic, closed, inflow/outflow) and the sidewalls.

The state is padded with :data:`GHOSTS` cells on each side in x and, in two dimensions,
in y: the boundary face's outer cell is reconstructed from five cells by the MP5 of
:mod:`chuteflow.unsteady.flux`, which reach three cells beyond the domain.

x-boundaries
    *periodic*: wrapped.  *closed*: mirrored with hū reversed (an impermeable end).
    *inflow* at x = 0 with volume flux q = M/(ρW) per unit width (M/ρ in one
    dimension), or q (1 + a sin 2πt/T) with a periodic forcing, and *free outflow* at x = L.
    At the inflow the characteristics decide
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
    The x = 0 face of the inflow carries the physical flux F of the boundary state
    (h_b, ū_b = q/h_b, v̄ = 0) in place of the central-upwind flux (:func:`inflow_face`): its
    mass flux is the imposed q exactly, whatever the interior state.  (The central-upwind flux
    there would blend the boundary state with the interior one and, once the walls have slowed
    and thickened the flow, let through less than q.)

Sidewalls (y = 0, W)
    Mirrored with hv̄ reversed: no mass or momentum crosses a wall and the pressure
    ½ g h² cos ζ acts on it.  The tangential wall stress is not a ghost-cell matter: it is
    the wall traction of :mod:`chuteflow.unsteady.wall_traction`.
"""

import math
from dataclasses import dataclass

import numpy as np

from chuteflow.unsteady import kernels

GHOSTS = kernels.GHOSTS
"""Ghost cells on each side: the outer cell of a boundary face and its two MP5 neighbours beyond it."""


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
    def kind(self) -> int:
        """The x-boundary as :func:`.kernels.pad_primitive` takes it."""
        return {"periodic": kernels.PERIODIC, "closed": kernels.CLOSED, "inflow": kernels.INFLOW}[self.x_boundary]

    @property
    def inflow_supercritical(self) -> bool:
        """Whether the given inflow state has Fr ≥ 1, so that its thickness is imposed."""
        c_in = np.sqrt(self.g_normal * self.inflow_thickness)
        return self.inflow_flux >= self.inflow_thickness * c_in


def pad(q: np.ndarray, bounds: Boundaries, t: float = 0.0) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The primitive fields (h, ū, v̄) at time ``t`` with their ghost cells, each of shape
    (ny + 2G, nx + 2G), or (1, nx + 2G) in 1-D (the compiled :func:`.kernels.pad_primitive`).
    """
    g = GHOSTS
    rows = q.shape[1] + 2 * g if bounds.two_dimensional else 1
    h, u, v = (np.empty((rows, q.shape[2] + 2 * g)) for _ in range(3))
    kernels.pad_primitive(
        q,
        bounds.kind,
        bounds.two_dimensional,
        bounds.g_normal,
        bounds.inflow_flux_at(t),
        bounds.inflow_thickness,
        bounds.inflow_supercritical,
        h,
        u,
        v,
    )
    return h, u, v


def inflow_face(h, u, dx: float, rate: np.ndarray, boundary_flux: np.ndarray, bounds: Boundaries) -> None:
    """Give the x = 0 face of an inflow boundary its physical flux (module docstring): corrects, in
    place, the ``rate`` (3, ny, nx) and the x = 0 fluxes ``boundary_flux[:, 0]`` (3, 2, ny) that
    :func:`.flux.flux_divergence` computed from the same ghost-padded h, ū (the compiled
    :func:`.kernels.inflow_face`).
    """
    row0 = GHOSTS if bounds.two_dimensional else 0
    kernels.inflow_face(h, u, row0, GHOSTS, bounds.g_normal, dx, rate, boundary_flux)
