r"""Gravity and basal friction g h S of (2.4): an implicit per-cell update that can stop the flow.

In velocity form the source of (3.8)–(3.9) is

.. math::

    \partial_t \bar{\mathbf u} = g\sin\zeta\,\mathbf i
        - g\cos\zeta\,\mu_b(h, |\bar{\mathbf u}|)\,\frac{\bar{\mathbf u}}{|\bar{\mathbf u}|},

with μ_b Pouliquen's law (2.5)–(2.6) or a constant Coulomb μ = tan δ.  After each
explicit stage the predicted velocity w = ū* + Δt g sin ζ i is corrected implicitly,

.. math:: \bar{\mathbf u}^{new} + \Delta t\, g\cos\zeta\,\mu_b(h, s)\,\frac{\bar{\mathbf u}^{new}}{s} = \mathbf w,
    \qquad s = |\bar{\mathbf u}^{new}|.

The friction is parallel to ū^new, so ū^new = s w/|w|: the update never reverses a
velocity, only shortens it.  The speed solves s + D μ_b(h, s) = |w| with D = Δt g cos ζ,
whose left side increases with s, so there is one root, and none with s > 0 when
|w| ≤ D μ_b(h, 0): the cell stops, and it stays stopped while the driving force is below
the static friction (tan ζ ≤ μ₁ for an isolated cell).  For Coulomb friction
s = max(|w| − D tan δ, 0).  For (2.5), μ_b = μ₁ + (μ₂ − μ₁) s/(s + a) with
a = β h √(g h cos ζ)/𝓛 (so that βh/(𝓛 Fr) = a/s), and the root is that of the quadratic

.. math:: s^2 + (a + D\mu_2 - |w|)\,s + a(D\mu_1 - |w|) = 0,

taken in the cancellation-free form.  No iteration and no time-step limit: the update is
unconditionally stable.  At a steady uniform state (μ_b(h₀, ū₀) = tan ζ, (4.8)) the root is
ū₀ itself, to round-off, for every Δt: the scheme keeps the steady uniform flow of each
basal law steady.

Second order: :meth:`Sources.step` is the implicit midpoint rule built from this update,
q^{n+1} = 2 S_{Δt/2}(q^n) − q^n (for an autonomous ODE, a backward-Euler half step followed
by linear extrapolation is the implicit midpoint rule: second order, A-stable), which the
time loop uses in a Strang splitting.  It keeps both properties of the update: where the
half step stops a cell, or where the extrapolation would turn the velocity against the
half-step one (friction that stops the flow within Δt), the cell takes the backward-Euler
update over the whole Δt instead, which stops it exactly or shortens its velocity.  The
steady uniform flow is a fixed point of S_{Δt/2}, so also of the midpoint step.

Coulomb sidewalls without the viscous term apply their traction (:mod:`.wall_traction`) in the
same step, as the same kind of stopping update on ū of the cells next to a wall.
"""

from dataclasses import dataclass

import numpy as np

from chuteflow.unsteady import kernels


@dataclass(frozen=True)
class Sources:
    """Gravity along the slope and the basal friction law, with the inviscid wall traction."""

    g_normal: float
    """g cos ζ [m s⁻²]."""
    g_along: float
    """g sin ζ [m s⁻²]."""
    mu1: float
    """μ₁ of (2.5), or tan δ of Coulomb friction."""
    mu2: float
    """μ₂ of (2.5), or tan δ of Coulomb friction."""
    speed_scale: float
    """β √(g cos ζ)/𝓛 [m^{-1/2} s⁻¹]: a = speed_scale h^{3/2}; 0 for Coulomb friction."""
    wall_mu_g_over_2dy: float = 0.0
    """tan ζ_w g cos ζ/(2Δy) of inviscid Coulomb walls (:attr:`.wall_traction.WallTraction.inviscid`), else 0."""

    def step(self, q: np.ndarray, dt: float) -> np.ndarray:
        """Δt of gravity and friction at second order: the implicit midpoint step of the docstring
        (a new state; q is kept), by the compiled :func:`.kernels.sources`.
        """
        new = np.empty_like(q)
        kernels.sources(
            q,
            dt,
            self.g_normal,
            self.g_along,
            self.mu1,
            self.mu2,
            self.speed_scale,
            self.wall_mu_g_over_2dy,
            new,
            threads=1,
        )
        return new
