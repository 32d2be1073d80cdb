"""The pointwise integrands of the energy of (6.24)–(6.30), its gradient and its Hessian.

Each function is one term at the quadrature points of
:class:`~chuteflow.steady.full_rheology.discretisation.Discretisation`; ``pressure`` is H − z
and ``a`` = a_c √(H − z) there. The bulk integrand Ψ_r(z, |∇u|) (whose Euler–Lagrange equation
is (6.24) with η of (6.25)) and the wall friction work of the Coulomb condition (6.29) (no-slip
walls (6.28) are Dirichlet DOFs instead) are those of the docstring of
:mod:`chuteflow.steady.full_rheology.fem`.
"""

import numpy as np

from chuteflow.physics.friction import saturating_coefficient, saturating_energy, saturating_slope


def bulk_energy_density(section, pressure, a, q_r):
    """Ψ(z, q_r) = (H − z)[μ₂ q_r − (μ₂ − μ₁) a ln(1 + q_r/a)], with ∂Ψ/∂q = (H − z) μ(I)."""
    return pressure * saturating_energy(q_r, section.mu1, section.mu2, a)


def bulk_viscosity(section, pressure, a, q_r):
    """(η_r, Ψ''): η_r = (H − z) μ(q_r)/q_r of (6.25) and Ψ'' = (H − z)(μ₂ − μ₁) a/(a + q_r)²."""
    mu = saturating_coefficient(q_r, section.mu1, section.mu2, a)
    return pressure * mu / q_r, pressure * saturating_slope(q_r, section.mu1, section.mu2, a)


def bulk_tangent(section, pressure, a, u_y, u_z, q_r, theta: float):
    """(η_r, C_yy, C_yz, C_zz): the flux η_r ∇u and the Hessian η_r 𝟙 + θ β ∇u⊗∇u, β = (Ψ'' − η_r)/q_r².

    ``theta`` < 1 damps the p⊗p part towards the lagged-viscosity (Kačanov) matrix η_r 𝟙.
    """
    eta, psi2 = bulk_viscosity(section, pressure, a, q_r)
    beta = theta * (psi2 - eta) / q_r**2
    return eta, eta + beta * u_y**2, beta * u_y * u_z, eta + beta * u_z**2


def wall_energy_density(section, pressure, speed):
    """The friction work per unit wall length at slip speed √(u² + r_w²) (6.29).

    Coulomb: μ_w (H − z) s; the rate-strengthening law: (H − z) Φ(s), Φ = ∫₀^s μ_w.
    """
    if section.mu_w_dynamic is None:
        return section.mu_w * pressure * speed
    return pressure * section.wall_law_terms(speed)[0]


def wall_traction_and_stiffness(section, pressure, u, r_w: float, theta: float):
    """(t, κ): the wall traction t = (H − z) μ_w(s) u/s of the weak form of (6.29), s = √(u² + r_w²),
    and its derivative κ = (H − z)[μ_w(s)(1/s − θ u²/s³) + θ μ_w'(s) u²/s²] ≥ 0.
    """
    root = np.sqrt(u**2 + r_w**2)
    if section.mu_w_dynamic is None:
        mu, slope = section.mu_w, 0.0
    else:
        _, mu, slope = section.wall_law_terms(root)
    traction = pressure * mu * u / root
    stiffness = pressure * (mu * (1.0 / root - theta * u**2 / root**3) + theta * slope * u**2 / root**2)
    return traction, stiffness
