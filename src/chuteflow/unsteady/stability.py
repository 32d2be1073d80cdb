r"""Linear stability of steady uniform flow: the dispersion relation of (3.7)–(3.8).

Derivation
----------
In one dimension, with χ = 1, g' = g cos ζ and ν from (2.27), (3.7)–(3.8) in
non-conservative form read

.. math::

    h_t + (h\bar u)_x = 0, \qquad
    \bar u_t + \bar u\,\bar u_x + g' h_x
      = g'\big(\tan\zeta - \mu_b(h, \bar u)\big) + \frac{1}{h}\big(\nu h^{3/2}\bar u_x\big)_x .

Steady uniform flow has μ_b(h₀, ū₀) = tan ζ, i.e. ū₀ of (4.8).  Put h = h₀ + ĥ e^{ikx+σt},
ū = ū₀ + û e^{ikx+σt} and keep first-order terms; with μ_h = ∂μ_b/∂h and μ_u = ∂μ_b/∂ū at
(h₀, ū₀),

.. math::

    (\sigma + ik\bar u_0)\,\hat h + ik h_0\,\hat u = 0, \qquad
    (ikg' + g'\mu_h)\,\hat h + (\sigma + ik\bar u_0 + g'\mu_u + \nu h_0^{1/2}k^2)\,\hat u = 0 .

The viscous term linearises to ν h₀^{1/2} k² û because ū₀ is uniform.  A non-trivial
solution needs

.. math::

    (\sigma + ik\bar u_0)(\sigma + ik\bar u_0 + g'\mu_u + \nu h_0^{1/2}k^2)
      - ik h_0 (ikg' + g'\mu_h) = 0,

a quadratic in σ with two roots; :func:`growth_rates` returns both, and
:func:`growth_rate` the one with the larger real part (the growth rate σ(k) of the
perturbation).  For Pouliquen's law (2.5), μ_b = μ₁ + (μ₂ − μ₁) ū/(ū + γ₀ ū₀ (h/h₀)^{3/2})
with γ₀ = γ of (4.7), so that

.. math::

    \mu_u = \frac{(\mu_2-\mu_1)\gamma}{\bar u_0 (1+\gamma)^2}, \qquad
    \mu_h = -\frac{3}{2}\frac{\bar u_0}{h_0}\mu_u .

Long waves (inviscid threshold).  Expanding the slow root for k → 0,
σ = −ik(ū₀ − h₀μ_h/μ_u) + k²[(h₀μ_h/μ_u)² − g'h₀]/(g'μ_u) + O(k³), and the viscous term
enters only at O(k³).  With h₀μ_h/μ_u = −3ū₀/2 the O(k²) growth is positive exactly when
(3ū₀/2)² > g'h₀, i.e. when Fr = ū₀/√(g'h₀) > 2/3 (Forterre & Pouliquen 2003): the
kinematic wave speed 5ū₀/2 then outruns the gravity wave ū₀ + c.  For Pouliquen's law
Fr = βh₀/(𝓛γ) at steady state, so the threshold thickness is h₀ = 2𝓛γ/(3β).

Short waves (viscous cut-off).  For k → ∞ the inviscid growth rate tends to a positive
constant when Fr > 2/3, so arbitrarily short waves grow: the inviscid equations are not
a good model of roll waves.  The viscous term adds −ν h₀^{1/2} k² to the trace of the
system, and the growth rate becomes negative above a cut-off wavenumber k_c
(:func:`cutoff_wavenumber`), as Gray & Edwards (2014) found for the one-dimensional
depth-averaged μ(I)-rheology, with a cut-off frequency ω_c = Im σ(k_c) that matches the
experiments of Forterre & Pouliquen (2003) without fitting.
"""

import math
from dataclasses import dataclass

import numpy as np

from chuteflow.base.roots import brentq
from chuteflow.physics.material import TABLE1, Material


@dataclass(frozen=True)
class UniformFlow:
    """Steady uniform flow of Pouliquen's law (2.5) at thickness h₀ on slope ζ."""

    thickness_m: float
    slope_deg: float
    viscous: bool = True
    material: Material = TABLE1

    @property
    def g_normal(self) -> float:
        """G cos ζ [m s⁻²]."""
        return self.material.g_normal(self.slope_deg)

    @property
    def velocity(self) -> float:
        """ū₀ [m s⁻¹] of (4.8)."""
        return self.material.uniform_velocity_m_s(self.slope_deg, self.thickness_m)

    @property
    def froude(self) -> float:
        """Fr = ū₀/√(g h₀ cos ζ) (2.6), equal to βh₀/(𝓛γ)."""
        return self.velocity / math.sqrt(self.g_normal * self.thickness_m)

    @property
    def friction_derivatives(self) -> tuple[float, float]:
        """(μ_h [m⁻¹], μ_u [s m⁻¹]): the derivatives of (2.5) at (h₀, ū₀)."""
        material = self.material
        gamma = material.gamma(self.slope_deg)
        mu_u = (material.mu2 - material.mu1) * gamma / (self.velocity * (1.0 + gamma) ** 2)
        return -1.5 * self.velocity / self.thickness_m * mu_u, mu_u

    @property
    def diffusivity(self) -> float:
        """ν h₀^{1/2} [m² s⁻¹], or 0 when inviscid."""
        if not self.viscous:
            return 0.0
        return self.material.viscosity_coefficient(self.slope_deg) * math.sqrt(self.thickness_m)


def growth_rates(flow: UniformFlow, k) -> np.ndarray:
    """Both roots σ(k) [s⁻¹] of the dispersion relation, shape (2,) + shape(k)."""
    k = np.asarray(k, dtype=float)
    mu_h, mu_u = flow.friction_derivatives
    g, h0, u0 = flow.g_normal, flow.thickness_m, flow.velocity
    advect = 1j * k * u0
    trace = 2.0 * advect + g * mu_u + flow.diffusivity * k**2
    determinant = advect * (advect + g * mu_u + flow.diffusivity * k**2) - 1j * k * h0 * (1j * k * g + g * mu_h)
    root = np.sqrt(trace**2 - 4.0 * determinant + 0j)
    return np.stack([0.5 * (-trace + root), 0.5 * (-trace - root)])


def growth_rate(flow: UniformFlow, k) -> np.ndarray:
    """σ(k): the root with the larger real part; Re σ > 0 means the wave grows."""
    roots = growth_rates(flow, k)
    return np.where(roots[0].real >= roots[1].real, roots[0], roots[1])


def eigenmode_velocity(flow: UniformFlow, k: float) -> complex:
    """û/ĥ of the growing mode: from the mass balance, û = −(σ + ikū₀) ĥ/(ikh₀)."""
    sigma = complex(growth_rate(flow, k))
    return -(sigma + 1j * k * flow.velocity) / (1j * k * flow.thickness_m)


def long_wave_growth_coefficient(flow: UniformFlow) -> float:
    """lim_{k→0} Re σ/k² = [(3ū₀/2)² − g'h₀]/(g'μ_u) [m² s⁻¹]: positive iff Fr > 2/3."""
    mu_h, mu_u = flow.friction_derivatives
    return ((flow.thickness_m * mu_h / mu_u) ** 2 - flow.g_normal * flow.thickness_m) / (flow.g_normal * mu_u)


def cutoff_wavenumber(flow: UniformFlow, k_max: float = 1e6) -> float:
    """k_c [m⁻¹] above which all waves decay (viscous flow with Fr > 2/3)."""
    if not flow.viscous or flow.froude <= 2.0 / 3.0:
        raise ValueError(
            f"no viscous cut-off: needs viscous flow with Fr > 2/3 (Fr = {flow.froude:.4g}, viscous = {flow.viscous})"
        )

    def real_part(log_k: float) -> float:
        return float(growth_rate(flow, math.exp(log_k)).real)

    low = math.log(1e-3 / flow.thickness_m)
    return math.exp(brentq(real_part, low, math.log(k_max), xtol=1e-12))
