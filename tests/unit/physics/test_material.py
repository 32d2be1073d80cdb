"""Table 1, the derived quantities of §2 and §4, and the friction laws (2.5), (2.13), (4.18)."""

import math

import numpy as np
import pytest
from scipy.integrate import quad

from chuteflow.physics.friction import basal_friction, mu_of_inertial_number, scaled_basal_friction
from chuteflow.physics.material import TABLE1, Material


def test_I0_of_table1_is_0_0484():
    """(2.14) with the Table 1 values gives the I₀ = 0.0484 printed in Table 1."""
    assert round(TABLE1.I0, 4) == 0.0484


@pytest.mark.parametrize("slope_deg", [19.0, 22.0, 26.0, 28.9])
def test_uniform_velocity_is_depth_averaged_bagnold(slope_deg):
    """ū₀ of (4.8) equals the depth average of the Bagnold profile (2.18), as stated after (4.8)."""
    h0 = 4.55e-3
    mean, _ = quad(lambda z: TABLE1.bagnold_velocity_m_s(slope_deg, h0, z), 0.0, h0, epsabs=0, epsrel=1e-12)
    assert mean / h0 == pytest.approx(TABLE1.uniform_velocity_m_s(slope_deg, h0), rel=1e-10)
    closed_form = (
        2
        * TABLE1.inertial_number(slope_deg)
        / (5 * TABLE1.grain_diameter_m)
        * math.sqrt(TABLE1.solid_fraction * TABLE1.gravity_m_s2 * math.cos(math.radians(slope_deg)))
        * h0**1.5
    )  # (2.19)
    assert closed_form == pytest.approx(TABLE1.uniform_velocity_m_s(slope_deg, h0), rel=1e-12)


@pytest.mark.parametrize("slope_deg", [19.0, 26.0, 28.9])
def test_friction_laws_balance_gravity_in_steady_uniform_flow(slope_deg):
    """μ(I_ζ) = tan ζ (2.17) and μ_b(û = 1) = tan ζ (4.18), and (2.5) at the steady Froude number."""
    tan_zeta = math.tan(math.radians(slope_deg))
    assert mu_of_inertial_number(TABLE1.inertial_number(slope_deg)) == pytest.approx(tan_zeta, rel=1e-13)
    assert scaled_basal_friction(1.0, slope_deg) == pytest.approx(tan_zeta, rel=1e-13)
    h0 = 3e-3
    froude = TABLE1.uniform_velocity_m_s(slope_deg, h0) / math.sqrt(
        TABLE1.gravity_m_s2 * h0 * math.cos(math.radians(slope_deg))
    )
    assert basal_friction(h0, froude) == pytest.approx(tan_zeta, rel=1e-13)


def test_friction_limits():
    """μ(0) = μ₁, μ(∞) → μ₂, and μ_b is even in û."""
    assert mu_of_inertial_number(0.0) == TABLE1.mu1
    assert mu_of_inertial_number(1e12) == pytest.approx(TABLE1.mu2, rel=1e-10)
    u = np.linspace(-3, 3, 13)
    assert np.array_equal(scaled_basal_friction(u, 26.0), scaled_basal_friction(-u, 26.0))


def test_viscosity_coefficient_matches_its_definition():
    """ν of (2.27) equals 5d/(3 I_ζ √(Φ g cos ζ)) · (ρ g sin ζ / 3) / ρ from (2.24)–(2.26)."""
    zeta = 26.0
    angle = math.radians(zeta)
    from_derivation = (
        5
        * TABLE1.grain_diameter_m
        / (3 * TABLE1.inertial_number(zeta) * math.sqrt(TABLE1.solid_fraction * TABLE1.gravity_m_s2 * math.cos(angle)))
        * TABLE1.gravity_m_s2
        * math.sin(angle)
        / 3
    )
    assert TABLE1.viscosity_coefficient(zeta) == pytest.approx(from_derivation, rel=1e-12)


def test_overrides_change_derived_quantities():
    material = TABLE1.replace(beta=0.3, gravity_m_s2=1.62)
    assert material.I0 == pytest.approx(2 * TABLE1.I0)
    assert material.uniform_velocity_m_s(26, 1e-3) < TABLE1.uniform_velocity_m_s(26, 1e-3)
    assert TABLE1.beta == 0.150  # the default is untouched


@pytest.mark.parametrize(
    ("changes", "message"),
    [
        pytest.param({"beta": -1.0}, "beta = -1 is outside the valid range", id="negative-beta"),
        pytest.param({"solid_fraction": 1.5}, "solid_fraction = 1.5", id="fraction-above-one"),
        pytest.param({"zeta2_deg": 18.0}, "zeta2_deg = 18 is outside", id="zeta2-below-zeta1"),
        pytest.param({"gravity_m_s2": float("nan")}, "gravity_m_s2 = nan is not finite", id="nan-gravity"),
    ],
)
def test_invalid_material_is_rejected(changes, message):
    with pytest.raises(ValueError, match=message):
        Material(**changes)


@pytest.mark.parametrize("slope_deg", [18.9, 10.0, 29.0, 35.0, float("inf")])
def test_slopes_outside_the_well_posed_range_raise(slope_deg):
    with pytest.raises(ValueError, match="slope_deg"):
        TABLE1.gamma(slope_deg)
