"""The sidewall traction of chuteflow.unsteady.wall_traction: the numbers each wall gives the compiled loops."""

import math

import numpy as np
import pytest

from chuteflow.physics.material import TABLE1
from chuteflow.physics.walls import NO_SLIP, Wall
from chuteflow.unsteady import kernels
from chuteflow.unsteady.wall_traction import WallTraction

SLOPE, DY = 26.0, 0.002
G_NORMAL = TABLE1.g_normal(SLOPE)


@pytest.mark.parametrize("viscous", [True, False])
def test_one_dimension_and_frictionless_walls_carry_no_traction(viscous):
    for wall in (None, Wall.frictionless()):
        traction = WallTraction.of(wall, TABLE1, SLOPE, DY, viscous)
        assert traction.kind == kernels.WALL_FRICTIONLESS and traction.inviscid == 0.0


def test_no_slip_walls_are_their_own_kind():
    traction = WallTraction.of(NO_SLIP, TABLE1, SLOPE, DY, True)
    assert traction.kind == kernels.WALL_NO_SLIP and traction.inviscid == 0.0


def test_a_coulomb_wall_bounds_the_viscous_stress_or_stops_the_inviscid_flow():
    """(4.11): μ_w g cos ζ = tan ζ_w g cos ζ in both law entries; without the viscous term the same
    traction per unit h, over the wall cell's width, tan ζ_w g cos ζ/(2Δy), goes to the sources.
    """
    viscous = WallTraction.of(Wall.coulomb(3.3), TABLE1, SLOPE, DY, True)
    inviscid = WallTraction.of(Wall.coulomb(3.3), TABLE1, SLOPE, DY, False)
    expected = math.tan(math.radians(3.3)) * G_NORMAL
    assert viscous.kind == inviscid.kind == kernels.WALL_FRICTION
    np.testing.assert_allclose(viscous.law, [expected, expected, viscous.law[2], 1.0], rtol=1e-15)
    assert viscous.inviscid == 0.0
    assert inviscid.inviscid == pytest.approx(expected / (2 * DY), rel=1e-15)


def test_the_rate_dependent_law_scales_its_speed_by_the_uniform_velocity():
    """μ_w(û) takes û = |ū|/ū₀(h) with ū₀ = law[3] h^{3/2} (4.8)."""
    wall = Wall.of({"static_deg": 3.3, "dynamic_deg": 10.0, "scale": 0.5})
    traction = WallTraction.of(wall, TABLE1, SLOPE, DY, True)
    assert traction.law[0] == pytest.approx(math.tan(math.radians(3.3)) * G_NORMAL, rel=1e-15)
    assert traction.law[1] == pytest.approx(math.tan(math.radians(10.0)) * G_NORMAL, rel=1e-15)
    assert traction.law[2] == 0.5
    h = 0.004
    assert traction.law[3] * h**1.5 == pytest.approx(TABLE1.uniform_velocity_m_s(SLOPE, h), rel=1e-12)
