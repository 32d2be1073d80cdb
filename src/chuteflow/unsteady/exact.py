r"""Exact solutions for verification: the dam break with Coulomb friction.

Mangeney, Heinrich & Roche (2000, Pure Appl. Geophys. 157): for the inviscid equations
with constant basal friction μ = tan δ < tan ζ and a reservoir of thickness h₀ at rest
behind a dam at x₀ on a dry bed, every fluid particle feels the same acceleration
m = g cos ζ (tan ζ − tan δ) while it moves downslope.  In the frame ξ = x − x₀ − m t²/2
that accelerates with it the problem is Ritter's dam break, with c₀ = √(g h₀ cos ζ):

.. math::

    h = \begin{cases} h_0, & \xi \le -c_0 t,\\
        \dfrac{(2c_0 - \xi/t)^2}{9 g\cos\zeta}, & -c_0 t < \xi < 2 c_0 t,\\
        0, & \xi \ge 2c_0 t, \end{cases}
    \qquad
    \bar u = m t + \begin{cases} 0, & \xi \le -c_0 t,\\ \tfrac23(\xi/t + c_0), & \text{fan.} \end{cases}

The velocity stays positive, so the friction keeps its sign.  The front is at
x₀ + 2c₀t + mt²/2, and the last point with h above a threshold h_* is 3t√(g h_* cos ζ)
behind it.
"""

import math
from dataclasses import dataclass

import numpy as np

from chuteflow.physics.material import TABLE1, Material


@dataclass(frozen=True)
class CoulombDamBreak:
    """The exact dam break of the module docstring."""

    thickness_m: float
    dam_position_m: float
    slope_deg: float
    friction_deg: float
    material: Material = TABLE1
    """Only its gravity g enters."""

    @property
    def g_normal(self) -> float:
        """G cos ζ [m s⁻²]."""
        return self.material.g_normal(self.slope_deg)

    @property
    def acceleration(self) -> float:
        """M = g cos ζ (tan ζ − tan δ) [m s⁻²]."""
        return self.g_normal * (math.tan(math.radians(self.slope_deg)) - math.tan(math.radians(self.friction_deg)))

    @property
    def wave_speed(self) -> float:
        """c₀ = √(g h₀ cos ζ) [m s⁻¹]."""
        return math.sqrt(self.g_normal * self.thickness_m)

    def _xi(self, x, t: float) -> np.ndarray:
        return np.asarray(x, dtype=float) - self.dam_position_m - 0.5 * self.acceleration * t * t

    def thickness(self, x, t: float) -> np.ndarray:
        """h(x, t) [m] for t > 0."""
        xi, c0 = self._xi(x, t), self.wave_speed
        fan = (2.0 * c0 - xi / t) ** 2 / (9.0 * self.g_normal)
        return np.where(xi <= -c0 * t, self.thickness_m, np.where(xi >= 2.0 * c0 * t, 0.0, fan))

    def velocity(self, x, t: float) -> np.ndarray:
        """ū(x, t) [m s⁻¹] where h > 0, for t > 0."""
        xi, c0 = self._xi(x, t), self.wave_speed
        return self.acceleration * t + np.where(xi <= -c0 * t, 0.0, 2.0 / 3.0 * (xi / t + c0))

    def front(self, t: float, threshold_m: float = 0.0) -> float:
        """The largest x with h > ``threshold_m`` at time t [m]."""
        tip = self.dam_position_m + 2.0 * self.wave_speed * t + 0.5 * self.acceleration * t * t
        return tip - 3.0 * t * math.sqrt(self.g_normal * threshold_m)
