"""Scenario checks of chuteflow.unsteady.scenario: each bad key, type or range is named before any step (f)."""

import copy

import pytest

from chuteflow.base.checks import number_as_written
from chuteflow.physics.walls import Wall
from chuteflow.unsteady import grid, load_scenario, scenario_from_mapping, simulate
from chuteflow.unsteady.grid import Grid
from chuteflow.unsteady.scenario import Scenario
from workflow_runs import REPOSITORY

GOOD = {
    "slope_deg": 26.0,
    "basal_friction": "pouliquen",
    "viscous": True,
    "domain": {
        "length_m": 0.1,
        "width_m": 0.05,
        "cells_x": 8,
        "cells_y": 8,
        "x_boundary": "periodic",
        "walls": "no-slip",
    },
    "initial": {"kind": "box", "thickness_m": 0.005, "x0_m": 0.02, "x1_m": 0.06},
    "end_time_s": 0.01,
    "output_interval_s": 0.01,
    "cfl": 0.4,
}


def changed(path: str, value):
    """GOOD with the dotted key ``path`` set to ``value`` (``...`` deletes it)."""
    mapping = copy.deepcopy(GOOD)
    *parents, last = path.split(".")
    target = mapping
    for key in parents:
        target = target[key]
    if value is ...:
        del target[last]
    else:
        target[last] = value
    return mapping


def test_the_good_scenario_is_accepted_and_frozen():
    scenario = scenario_from_mapping(GOOD)
    assert isinstance(scenario, Scenario)
    assert scenario.domain.two_dimensional and scenario.initial.box_y_m == (0.0, 0.05)
    with pytest.raises(AttributeError):
        scenario.cfl = 0.9
    assert scenario.time_stepping == "ssp_rk43"  # the default
    assert scenario_from_mapping(changed("time_stepping", "ssp_rk2")).time_stepping == "ssp_rk2"


@pytest.mark.parametrize(
    ("path", "value", "named"),
    [
        pytest.param("colour", "red", "scenario key colour: unknown key", id="unknown-key"),
        pytest.param("domain.cell_x", 8, "domain.cell_x: unknown key", id="unknown-nested-key"),
        pytest.param("slope_deg", 30.0, "slope_deg", id="slope-above-zeta2-viscous"),
        pytest.param("slope_deg", 18.0, "(18.9, 29)", id="slope-below-zeta1-viscous"),
        pytest.param("initial.thickness_m", -0.001, "initial.thickness_m = -0.001", id="negative-thickness"),
        pytest.param(
            "initial.x1_m", 0.2, "initial.x1_m = 0.2 is outside the valid range (0.02, 0.1]", id="box-outside-domain"
        ),
        pytest.param("initial.y1_m", 0.06, "initial.y1_m", id="box-outside-width"),
        pytest.param("cfl", 1.0, "cfl = 1 is outside the valid range (0, 1)", id="cfl-one"),
        pytest.param("cfl", 1.5, "cfl", id="cfl-above-one"),
        pytest.param("domain.cells_x", 8.5, "domain.cells_x: 8.5 is not an integer", id="float-cells"),
        pytest.param("domain.cells_y", ..., "domain.cells_y: missing", id="missing-cells-y"),
        pytest.param("domain.walls", "sticky", "domain.walls = 'sticky' is not a wall", id="bad-walls"),
        pytest.param("domain.walls", 95.0, "domain.walls", id="wall-angle"),
        pytest.param("domain.walls", {"coulomb_deg": 5.0}, "domain.walls", id="old-wall-form"),
        pytest.param("basal_friction", {"coulomb": 20}, "basal_friction", id="bad-friction"),
        pytest.param("viscous", "yes please", "viscous", id="viscous-not-bool"),
        pytest.param("output_interval_s", 1.0, "output_interval_s", id="interval-beyond-end"),
        pytest.param("material", {"beta": -1.0}, "beta", id="bad-material"),
        pytest.param("domain.length_m", "long", "domain.length_m: 'long' is not a number", id="string-length"),
        pytest.param(
            "time_stepping",
            "rk4",
            "time_stepping: 'rk4' is not one of ssp_rk43, ssp_rk3, ssp_rk2",
            id="unknown-time-stepping",
        ),
    ],
)
def test_bad_scenarios_name_the_key(path, value, named):
    with pytest.raises(ValueError, match="scenario key") as error:
        scenario_from_mapping(changed(path, value))
    assert named in str(error.value)
    assert "\n" not in str(error.value)


def test_inviscid_runs_accept_any_slope_but_not_no_slip_walls():
    inviscid = changed("viscous", False)
    with pytest.raises(ValueError, match="domain.walls: no-slip walls need viscous: true"):
        scenario_from_mapping(inviscid)
    inviscid["domain"]["walls"] = "frictionless"
    inviscid["slope_deg"] = 35.0
    assert scenario_from_mapping(inviscid).viscosity == 0.0


def test_steady_velocity_needs_pouliquen_friction():
    mapping = changed("initial", {"kind": "uniform", "thickness_m": 0.005, "velocity_m_s": "steady"})
    assert scenario_from_mapping(mapping).initial.velocity_m_s == pytest.approx(0.3438137931)
    mapping["basal_friction"] = {"coulomb_deg": 20.0}
    with pytest.raises(ValueError, match="initial.velocity_m_s: 'steady' needs basal_friction: pouliquen"):
        scenario_from_mapping(mapping)


def test_one_dimensional_runs_refuse_wall_keys():
    mapping = changed("domain", {"length_m": 0.1, "cells_x": 8, "walls": "no-slip"})
    with pytest.raises(ValueError, match="domain.walls: only for a two-dimensional run"):
        scenario_from_mapping(mapping)


def test_files_are_read_and_errors_name_the_file(tmp_path):
    path = tmp_path / "bad.yaml"
    path.write_text("slope_deg: [26\n")
    with pytest.raises(ValueError, match="bad.yaml: not valid YAML"):
        load_scenario(path)
    with pytest.raises(ValueError, match="missing.yaml"):
        load_scenario(tmp_path / "missing.yaml")


def test_a_bad_scenario_stops_before_any_time_step():
    with pytest.raises(ValueError, match="cfl"):
        simulate(changed("cfl", 1.0))


def test_every_example_scenario_is_valid():
    paths = sorted((REPOSITORY / "config" / "scenarios").glob("*.yaml"))
    kinds = {load_scenario(path).initial.kind for path in paths}
    boundaries = {load_scenario(path).domain.x_boundary for path in paths}
    assert kinds == {"uniform", "dam_break", "box"} and boundaries == {"periodic", "closed", "inflow"}


def test_numbers_written_without_a_dot_are_numbers(tmp_path):
    """PyYAML reads 5e-3 and 1e9 as strings (YAML 1.1); the scenario takes them as numbers."""
    text = """\
slope_deg: 26.0
viscous: false
basal_friction: {coulomb_deg: 2e1}
domain: {length_m: 1e-1, cells_x: 1e1}
initial: {kind: uniform, thickness_m: 5e-3}
end_time_s: 1e-2
output_interval_s: 5e-3
"""
    path = tmp_path / "exponents.yaml"
    path.write_text(text)
    scenario = load_scenario(path)
    assert scenario.initial.thickness_m == 5e-3 and scenario.domain.cells_x == 10
    assert scenario.coulomb_deg == 20.0 and scenario.end_time_s == 1e-2
    assert (
        number_as_written("1e9") == 1e9
        and number_as_written("steady") == "steady"
        and number_as_written("nan") == "nan"
    )
    with pytest.raises(ValueError, match="scenario key initial.thickness_m: 'five' is not a number"):
        scenario_from_mapping({**GOOD, "initial": {**GOOD["initial"], "thickness_m": "five"}})


def test_a_grid_too_large_for_memory_is_refused_before_allocation():
    mapping = copy.deepcopy(GOOD)
    mapping["domain"].update(cells_x=100_000, cells_y=100_000)
    with pytest.raises(ValueError, match=r"100000 × 100000 cells need about [\d.]+ TB of memory, but .* is available"):
        simulate(mapping)


def test_only_grids_above_the_unchecked_size_read_the_available_memory(monkeypatch):
    reads = []

    def nothing_available():
        reads.append(True)
        return 0

    monkeypatch.setattr(grid, "available_memory_bytes", nothing_available)
    small = Grid(nx=200, ny=1, dx=0.015, dy=1.0, two_dimensional=False)
    assert small.working_bytes < grid.UNCHECKED_BYTES
    small.check_memory()
    assert reads == []
    cells = grid.UNCHECKED_BYTES // (grid.WORKING_ARRAYS * 8)  # with its ghost cells, just above
    large = Grid(nx=cells, ny=1, dx=1e-4, dy=1.0, two_dimensional=False)
    assert large.working_bytes >= grid.UNCHECKED_BYTES
    with pytest.raises(ValueError, match=rf"{cells} cells need about [\d.]+ MB of memory, but 0 B is available"):
        large.check_memory()
    assert reads == [True]


def test_walls_are_the_one_wall_type():
    """no-slip, frictionless (Coulomb 0°), an angle (also as text: 5e-1), or the rate-dependent law."""
    for given, expected in [
        ("no-slip", Wall.no_slip()),
        ("frictionless", Wall.frictionless()),
        (3.3, Wall.coulomb(3.3)),
        ("5e-1", Wall.coulomb(0.5)),
        ({"static_deg": 3.0, "dynamic_deg": 12.0, "scale": 0.5}, Wall(3.0, 12.0, 0.5)),
    ]:
        assert scenario_from_mapping(changed("domain.walls", given)).domain.walls == expected
    with pytest.raises(ValueError, match="rate-dependent wall law needs viscous: true"):
        inviscid = changed("domain.walls", {"static_deg": 3.0, "dynamic_deg": 12.0, "scale": 0.5})
        scenario_from_mapping({**inviscid, "viscous": False})


@pytest.mark.parametrize(
    ("change", "reason"),
    [
        ({"viscous": False}, "needs viscous: true"),
        ({"domain": {"length_m": 0.1, "cells_x": 8}}, "needs a two-dimensional domain"),
    ],
)
def test_implicit_viscous_stepping_needs_a_viscous_two_dimensional_run(change, reason):
    mapping = {
        "slope_deg": 26.0,
        "domain": {"length_m": 0.1, "cells_x": 8, "width_m": 0.02, "cells_y": 4, "walls": "frictionless"},
        "initial": {"kind": "uniform", "thickness_m": 0.005},
        "end_time_s": 0.1,
        "output_interval_s": 0.1,
        "viscous_stepping": "implicit",
    }
    assert scenario_from_mapping(mapping).viscous_stepping == "implicit"
    with pytest.raises(ValueError, match=f"scenario key viscous_stepping: 'implicit' {reason}"):
        scenario_from_mapping({**mapping, **change})
    with pytest.raises(ValueError, match="viscous_stepping"):
        scenario_from_mapping({**mapping, "viscous_stepping": "crank_nicolson"})
