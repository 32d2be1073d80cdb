r"""Friction laws: one saturating form for the basal law (2.5), its scaled form (4.18), μ(I) (2.13),
the full rheology's μ(|∇û|) (6.24) and the sidewall law.

Every friction coefficient of the paper, and the wall law of :mod:`chuteflow.physics.walls`,
has the form

.. math::

    \mu(s) = \mu_1 + (\mu_2 - \mu_1)\,\frac{s}{a + s}, \qquad s \ge 0,\ a > 0,

rising from μ₁ at s = 0 to μ₂ as s → ∞, half-way at s = a: (2.5) with s = Fr, a = βh/𝓛;
(4.18) with s = |û|, a = γ; (2.13) with s = I, a = I₀.  Its energy (the integral from 0) and
its slope are what the energy-minimising full-rheology solver and the convexity argument of the
wall law need:

.. math::

    \Phi(s) = \int_0^s \mu = \mu_2 s - (\mu_2 - \mu_1)\,a\ln(1 + s/a), \qquad
    \mu'(s) = \frac{(\mu_2 - \mu_1)\,a}{(a + s)^2} \ge 0 \text{ for } \mu_2 \ge \mu_1.

The three functions below take arrays and do no checks (they sit in solvers' inner loops); the
named laws check their input.
"""

import numpy as np

from chuteflow.base.checks import require_within
from chuteflow.physics.material import TABLE1, Material


def saturating_coefficient(s, mu1, mu2, a):
    """μ(s) = μ₁ + (μ₂ − μ₁) s/(a + s) (module docstring), for s ≥ 0."""
    return mu1 + (mu2 - mu1) * s / (a + s)


def saturating_energy(s, mu1, mu2, a):
    """Φ(s) = ∫₀^s μ = μ₂ s − (μ₂ − μ₁) a ln(1 + s/a), for s ≥ 0."""
    return mu2 * s - (mu2 - mu1) * a * np.log1p(s / a)


def saturating_slope(s, mu1, mu2, a):
    """μ'(s) = (μ₂ − μ₁) a/(a + s)², for s ≥ 0."""
    return (mu2 - mu1) * a / (a + s) ** 2


def basal_friction(thickness_m, froude, material: Material = TABLE1):
    """μ_b(h, Fr) = μ₁ + (μ₂ − μ₁)/(βh/(𝓛 Fr) + 1), the dynamic friction law (2.5).

    Used for all Froude numbers, as in the paper (no switching below Fr = β).
    """
    h = np.asarray(thickness_m, dtype=float)
    fr = np.asarray(froude, dtype=float)
    return saturating_coefficient(fr, material.mu1, material.mu2, material.beta * h / material.length_scale_m)


def scaled_basal_friction(u_hat, slope_deg: float, material: Material = TABLE1):
    """μ_b(û) = μ₁ + (μ₂ − μ₁)/(γ/|û| + 1) (4.18); û = ū/ū₀ and μ_b(1) = tan ζ."""
    speed = np.abs(np.asarray(u_hat, dtype=float))
    return saturating_coefficient(speed, material.mu1, material.mu2, material.gamma(slope_deg))


def mu_of_inertial_number(inertial_number, material: Material = TABLE1):
    """μ(I) = μ₁ + (μ₂ − μ₁)/(I₀/I + 1) (2.13); μ(0) = μ₁ and μ(∞) = μ₂."""
    i = require_within("inertial_number", inertial_number, 0.0, np.inf)
    return saturating_coefficient(i, material.mu1, material.mu2, material.I0)
