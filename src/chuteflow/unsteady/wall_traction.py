r"""The traction of the sidewalls y = 0, W on the flow, in both regimes: one home for (4.11), (4.19).

The wall is the one wall type of the project (:class:`chuteflow.physics.walls.Wall`): no-slip,
frictionless, Coulomb (ζ_w) or the rate-dependent law μ_w(û).  :class:`WallTraction` turns it
into the numbers the compiled loops of :mod:`.kernels` take; which loop applies it depends on
whether the run has the viscous term.

With the viscous term (:mod:`.viscous`)
    The stress on a wall is hτ̄_w = ∓σ_xy (4.12)–(4.13).  The no-slip (4.19) stress
    takes ∂ū/∂y at the wall from the parabola through ū = 0 on the wall and the first two
    cell values, ∂ū/∂y = (9ū₁ − ū₂)/(3Δy) (second order; the two-point (ū₁ − 0)/(Δy/2)
    would make the whole profile first order): σ_ns = ½ν h₁^{3/2}(9ū₁ − ū₂)/(3Δy),
    with the outward sign.  Coulomb walls
    (4.11) carry at most ½ tan ζ_w g h₁² cos ζ: the wall stress is
    sgn(ū₁) min(|σ_ns|, ½ tan ζ_w g cos ζ h₁²).  Where the Coulomb bound exceeds σ_ns the
    wall holds the flow (it sticks, û_w = 0, as in the steady theory for ζ_w ≥ ζ_w*);
    otherwise it slips with the full Coulomb traction, the discrete form of (4.14)–(4.15)
    and of its scaled form (4.20)–(4.21).  A steady ū(y), v̄ = 0, h = h₀ of the discrete
    scheme therefore solves a second-order finite-volume form of (4.17)–(4.21).
    The compiled form is ``kernels._wall_traction``, called on the wall faces of
    :func:`.kernels.viscous_y`.

Without it (inviscid runs, :mod:`.sources`)
    There is no shear stress to take to the wall, so a no-slip wall has no meaning (the scenario
    refuses it), and a Coulomb wall applies its greatest traction (4.11), ½ tan ζ_w g cos ζ h²,
    as a stopping update on ū of the cells next to it, in the implicit friction step:
    ū ← sgn(ū) max(|ū| − Δt tan ζ_w g cos ζ h/(2Δy), 0); it slows the flow, and stops it
    where it can hold it, but never reverses it.

Frictionless walls, and every run in one dimension, carry no traction.
"""

import math
from dataclasses import dataclass

import numpy as np

from chuteflow.physics.material import Material
from chuteflow.physics.walls import Wall
from chuteflow.unsteady import kernels


@dataclass(frozen=True)
class WallTraction:
    """The sidewall traction of a run, as the compiled loops take it."""

    kind: int
    """``kernels.WALL_FRICTIONLESS``, ``WALL_NO_SLIP`` or ``WALL_FRICTION`` (Coulomb or the law)."""
    law: np.ndarray
    """μ_w1 g cos ζ, μ_w2 g cos ζ, û_r and ū₀/h^{3/2} (4.8) of a friction wall (1 for a constant one)."""
    inviscid: float
    """tan ζ_w g cos ζ/(2Δy) of a Coulomb wall in an inviscid run, else 0."""

    @classmethod
    def of(cls, wall: Wall | None, material: Material, slope_deg: float, dy: float, viscous: bool) -> "WallTraction":
        """The traction of ``wall`` (``None``: one dimension) on a ``slope_deg`` chute with cells Δy = ``dy``."""
        if wall is None or (not wall.is_no_slip and wall.dynamic_deg == 0.0):
            return cls(kernels.WALL_FRICTIONLESS, np.array([0.0, 0.0, 1.0, 1.0]), 0.0)
        if wall.is_no_slip:
            return cls(kernels.WALL_NO_SLIP, np.array([0.0, 0.0, 1.0, 1.0]), 0.0)
        g_normal = material.g_normal(slope_deg)
        u0_coefficient = 1.0 if wall.is_constant else material.uniform_velocity_m_s(slope_deg, 1.0)
        law = np.array(
            [
                math.tan(math.radians(wall.static_deg)) * g_normal,
                math.tan(math.radians(wall.dynamic_deg)) * g_normal,
                wall.scale,
                u0_coefficient,
            ]
        )
        return cls(kernels.WALL_FRICTION, law, 0.0 if viscous else law[0] / (2.0 * dy))
