"""Friction laws: the basal law (2.5), its scaled form (4.18), and μ(I) (2.13)."""

import numpy as np

from chuteflow.base.checks import require_within
from chuteflow.physics.material import TABLE1, Material


def basal_friction(thickness_m, froude, material: Material = TABLE1):
    """μ_b(h, Fr) = μ₁ + (μ₂ − μ₁)/(βh/(𝓛 Fr) + 1), the dynamic friction law (2.5).

    Used for all Froude numbers, as in the paper (no switching below Fr = β).
    """
    h = np.asarray(thickness_m, dtype=float)
    fr = np.asarray(froude, dtype=float)
    return material.mu1 + (material.mu2 - material.mu1) * fr / (
        material.beta * h / material.length_scale_m + fr
    )


def scaled_basal_friction(u_hat, slope_deg: float, material: Material = TABLE1):
    """μ_b(û) = μ₁ + (μ₂ − μ₁)/(γ/|û| + 1) (4.18); û = ū/ū₀ and μ_b(1) = tan ζ."""
    speed = np.abs(np.asarray(u_hat, dtype=float))
    gamma = material.gamma(slope_deg)
    return material.mu1 + (material.mu2 - material.mu1) * speed / (gamma + speed)


def mu_of_inertial_number(inertial_number, material: Material = TABLE1):
    """μ(I) = μ₁ + (μ₂ − μ₁)/(I₀/I + 1) (2.13); μ(0) = μ₁ and μ(∞) = μ₂."""
    i = require_within("inertial_number", inertial_number, 0.0, np.inf)
    return material.mu1 + (material.mu2 - material.mu1) * i / (material.I0 + i)
