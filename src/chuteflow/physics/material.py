"""Material parameters of Table 1 and the quantities derived from them (§2, §4).

All angles are in degrees at the interface and all lengths in metres.
"""

import dataclasses
import math
from dataclasses import dataclass

from chuteflow.base.checks import require_finite, require_in_range, require_within


@dataclass(frozen=True)
class Material:
    """Glass ballotini on the roughened chute of Baker, Barker & Gray (2016), Table 1.

    Any field can be overridden, e.g. ``Material(beta=0.136)`` or ``TABLE1.replace(gravity_m_s2=1.62)``.
    """

    zeta1_deg: float = 18.9
    """ζ₁ [deg]: minimum slope of steady uniform flow; μ₁ = tan ζ₁ (Table 1)."""
    zeta2_deg: float = 29.0
    """ζ₂ [deg]: maximum slope of steady uniform flow; μ₂ = tan ζ₂ (Table 1)."""
    beta: float = 0.150
    """β [-]: dimensionless constant of the basal friction law (2.5) (Table 1)."""
    length_scale_m: float = 1.0e-3
    """𝓛 [m]: length scale of the basal friction law (2.5) (Table 1)."""
    grain_diameter_m: float = 100.0e-6
    """d [m]: particle diameter (Table 1)."""
    solid_fraction: float = 0.6
    """Φ [-]: solids volume fraction (Table 1)."""
    grain_density_kg_m3: float = 2550.0
    """ρ* [kg m⁻³]: intrinsic density of the grains (Table 1)."""
    gravity_m_s2: float = 9.81
    """g [m s⁻²]: gravitational acceleration."""

    def __post_init__(self) -> None:
        for field in dataclasses.fields(self):
            require_finite(field.name, getattr(self, field.name))
        require_in_range("zeta1_deg", self.zeta1_deg, 0.0, 90.0)
        require_in_range("zeta2_deg", self.zeta2_deg, self.zeta1_deg, 90.0, why="ζ₂ must exceed ζ₁")
        for name in (
            "beta",
            "length_scale_m",
            "grain_diameter_m",
            "grain_density_kg_m3",
            "gravity_m_s2",
        ):
            require_in_range(name, getattr(self, name), 0.0, math.inf)
        require_in_range("solid_fraction", self.solid_fraction, 0.0, 1.0, high_open=False)

    def replace(self, **changes: float) -> "Material":
        """Return a copy with the given fields changed (validated like a new instance)."""
        return dataclasses.replace(self, **changes)

    @property
    def mu1(self) -> float:
        """μ₁ = tan ζ₁, the friction coefficient at vanishing inertial number (2.5)."""
        return math.tan(math.radians(self.zeta1_deg))

    @property
    def mu2(self) -> float:
        """μ₂ = tan ζ₂, the friction coefficient at infinite inertial number (2.5)."""
        return math.tan(math.radians(self.zeta2_deg))

    @property
    def I0(self) -> float:
        """I₀ = 5βd / (2𝓛√Φ), the inertial-number scale of μ(I) (2.14)."""
        return 5.0 * self.beta * self.grain_diameter_m / (2.0 * self.length_scale_m * math.sqrt(self.solid_fraction))

    @property
    def bulk_density_kg_m3(self) -> float:
        """ρ = ρ*Φ [kg m⁻³], the bulk density of the flow (2.15)."""
        return self.grain_density_kg_m3 * self.solid_fraction

    def g_normal(self, slope_deg: float) -> float:
        """G cos ζ [m s⁻²], the component of gravity normal to a slope ζ (§2), on any slope."""
        return self.gravity_m_s2 * math.cos(math.radians(slope_deg))

    def check_slope(self, slope_deg: float) -> float:
        """Return ``slope_deg`` if it lies in (ζ₁, ζ₂), where the theory is well posed.

        Outside that interval γ (4.7) and ν (2.27) are negative and the equations are
        ill-posed (§2.2), so a ``ValueError`` naming the range is raised.
        """
        return require_in_range(
            "slope_deg",
            slope_deg,
            self.zeta1_deg,
            self.zeta2_deg,
            why="outside (ζ₁, ζ₂) the viscosity ν (2.27) is negative and the theory is ill-posed",
        )

    def gamma(self, slope_deg: float) -> float:
        """γ = (μ₂ − tan ζ)/(tan ζ − μ₁) (4.7), positive for ζ in (ζ₁, ζ₂)."""
        tan_zeta = math.tan(math.radians(self.check_slope(slope_deg)))
        return (self.mu2 - tan_zeta) / (tan_zeta - self.mu1)

    def inertial_number(self, slope_deg: float) -> float:
        """I_ζ = I₀ (tan ζ − μ₁)/(μ₂ − tan ζ) = I₀/γ, the steady uniform inertial number (2.17)."""
        return self.I0 / self.gamma(slope_deg)

    def viscosity_coefficient(self, slope_deg: float) -> float:
        """ν = (2𝓛√g / 9β)(sin ζ/√cos ζ) γ [m^{1/2} s⁻¹], the viscosity coefficient (2.27).

        The depth-averaged kinematic viscosity is ν h^{3/2}/2 (§2.2).
        """
        zeta = math.radians(self.check_slope(slope_deg))
        return (
            2.0
            * self.length_scale_m
            * math.sqrt(self.gravity_m_s2)
            / (9.0 * self.beta)
            * math.sin(zeta)
            / math.sqrt(math.cos(zeta))
            * self.gamma(slope_deg)
        )

    def uniform_velocity_m_s(self, slope_deg: float, h0_m: float) -> float:
        """ū₀ = β√(g cos ζ) h₀^{3/2} / (𝓛γ) [m s⁻¹], the steady uniform depth-averaged velocity (4.8).

        It equals the depth-averaged Bagnold velocity (2.19) at thickness h₀.
        """
        h0 = require_in_range("h0_m", h0_m, 0.0, math.inf)
        return (
            self.beta
            * math.sqrt(self.g_normal(self.check_slope(slope_deg)))
            * h0**1.5
            / (self.length_scale_m * self.gamma(slope_deg))
        )

    def bagnold_velocity_m_s(self, slope_deg: float, h0_m: float, z_m):
        """u(z) = (2I_ζ/3d)√(Φ g cos ζ)(h₀^{3/2} − (h₀ − z)^{3/2}) [m s⁻¹], the Bagnold profile (2.18)."""
        h0 = require_in_range("h0_m", h0_m, 0.0, math.inf)
        z = require_within("z_m", z_m, 0.0, h0)
        zeta = math.radians(self.check_slope(slope_deg))
        prefactor = (
            2.0
            * self.inertial_number(slope_deg)
            / (3.0 * self.grain_diameter_m)
            * math.sqrt(self.solid_fraction * self.gravity_m_s2 * math.cos(zeta))
        )
        return prefactor * (h0**1.5 - (h0 - z) ** 1.5)


TABLE1 = Material()
"""The parameters of Table 1 with g = 9.81 m s⁻²."""
