"""The inflow boundary: the imposed mass flux passes the x = 0 face exactly, also when forced periodically."""

import math

import pytest

from chuteflow.physics.material import TABLE1
from chuteflow.unsteady import scenario_from_mapping, simulate
from chuteflow.unsteady.grid import initial_state
from chuteflow.unsteady.solver import Model

FLUX = 0.05  # kg s⁻¹ m⁻¹ (one dimension)


def _inflow(thickness_m, forcing=None, initial_thickness=0.008):
    inflow = {"mass_flux_kg_s": FLUX, "thickness_m": thickness_m}
    if forcing is not None:
        inflow["perturbation"] = forcing
    return scenario_from_mapping(
        {
            "slope_deg": 26.0,
            "viscous": True,
            "domain": {"length_m": 0.1, "cells_x": 16, "x_boundary": {"inflow": inflow}},
            "initial": {"kind": "uniform", "thickness_m": initial_thickness},
            "end_time_s": 0.2,
            "output_interval_s": 0.1,
        }
    )


@pytest.mark.parametrize("inflow_thickness", [0.002, 0.0005])  # subcritical, supercritical
def test_the_inflow_face_passes_the_imposed_flux_into_a_different_interior_state(inflow_thickness):
    """At rest, 8 mm thick inside: the face still passes q = M/ρ (the central-upwind blend did not)."""
    scenario = _inflow(inflow_thickness)
    model = Model.of(scenario)
    q = initial_state(model.grid, scenario.initial)
    net_inflow = model.rate(q, 0.0).net_inflow  # the interior is at rest: nothing leaves at x = L
    assert net_inflow == pytest.approx(FLUX / TABLE1.bulk_density_kg_m3, rel=1e-12)


def test_a_periodic_forcing_modulates_the_inflow_flux_and_the_mass_balance_closes():
    period, amplitude = 0.08, 0.3
    scenario = _inflow(0.0005, {"amplitude": amplitude, "period_s": period})
    model = Model.of(scenario)
    q = initial_state(model.grid, scenario.initial)
    for t in (0.0, 0.02, 0.04, 0.06):
        expected = FLUX / TABLE1.bulk_density_kg_m3 * (1.0 + amplitude * math.sin(2.0 * math.pi * t / period))
        assert model.rate(q, t).net_inflow == pytest.approx(expected, rel=1e-12)
    ds = simulate(scenario)
    mass, mass_in = ds["mass"].values, ds["mass_in"].values
    assert abs(mass[-1] - mass[0] - mass_in[-1]) < 1e-12 * mass[0]


@pytest.mark.parametrize(
    "forcing, key",
    [
        ({"amplitude": 1.5, "period_s": 1.0}, "perturbation.amplitude"),
        ({"amplitude": 0.1, "period_s": 0.0}, "perturbation.period_s"),
        ({"amplitude": 0.1}, "perturbation.period_s"),
    ],
)
def test_a_bad_forcing_is_named(forcing, key):
    with pytest.raises(ValueError, match=f"domain.x_boundary.inflow.{key}"):
        _inflow(0.002, forcing)
