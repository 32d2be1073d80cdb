"""Builders of the time-dependent runs of Figures X1, X2 and X4 (beyond the paper), all cases of a figure each.

Each builder runs every case's scenario at the two :data:`~chuteflow.pipeline.RESOLUTIONS` and
returns the runs as :class:`~chuteflow.unsteady.output.RunFrames` keyed ``{case}_{resolution}``,
written as the netCDF files of ``chuteflow simulate``.  One job runs all the cases of a figure:
on the shipped grids a case takes less CPU (0.4–0.8 s) than a job's start-up (about 1.3 s,
most of it loading the compiled solver), so the cases of a figure share one.  The tables that read them are built by
:mod:`chuteflow.pipeline.unsteady`; kept apart, a run job imports neither pandas nor xarray,
and editing a table's code does not rerun the runs (a job's code is the modules it imports).
The scenarios come from :mod:`chuteflow.studies.claims`.
"""

from collections.abc import Callable, Mapping
from functools import partial

from chuteflow.physics.material import Material
from chuteflow.physics.walls import Wall
from chuteflow.pipeline import RESOLUTIONS, run_name
from chuteflow.steady.channel import MM, Channel
from chuteflow.studies import claims
from chuteflow.unsteady.output import RunFrames
from chuteflow.unsteady.scenario import scenario_from_mapping


def _runs_at_both_resolutions(scenario: Callable[[int], dict]) -> dict[str, RunFrames]:
    """{resolution name: the run of the scenario mapping ``scenario(divisor)``} for the
    :data:`~chuteflow.pipeline.RESOLUTIONS`.
    """
    from chuteflow.unsteady.solver import run  # the compiled solver: loaded by the jobs that run cases only

    runs = {}
    for name, divisor in RESOLUTIONS:
        case = scenario_from_mapping(scenario(divisor))
        runs[name] = RunFrames(run(case), case)
    return runs


def _relaxation_channel(settings: Mapping, material: Material) -> Channel:
    """X1's channel of a case (its width, thickness, slope and wall), as its run and its table take it."""
    return Channel.from_mm(
        settings["W_mm"], settings["h0_mm"], settings["slope_deg"], Wall.of(settings["wall"]), material
    )


def _every_case(cases: Mapping[str, Mapping], scenario: Callable[[Mapping, int], dict]) -> dict[str, RunFrames]:
    """{``{case}_{resolution}``: its run} of each of ``cases`` (name → settings), the scenario
    mapping of a case at a resolution being ``scenario(settings, divisor)``.
    """
    return {
        run_name(case, level): frames
        for case, settings in cases.items()
        for level, frames in _runs_at_both_resolutions(partial(scenario, settings)).items()
    }


def x1_runs(settings: Mapping, material: Material, inputs: Mapping) -> dict:
    """X1: each channel and wall condition relaxing from plug flow (``settings``: case → its settings)."""

    def relaxation(case: Mapping, divisor: int) -> dict:
        return claims.relaxation_scenario(
            _relaxation_channel(case, material),
            case["cells_y"] // divisor,
            case["cells_x"],
            case["length_m"],
            case["end_time_s"],
            case["output_interval_s"],
        )

    return _every_case(settings, relaxation)


def x2_runs(settings: Mapping, material: Material, inputs: Mapping) -> dict:
    """X2: each width and mass flux fed at the top of the chute (``settings``: case → its settings)."""

    def fed_chute(case: Mapping, divisor: int) -> dict:
        return claims.fed_chute_scenario(
            case["W_mm"] * MM,
            case["M_kg_s"],
            case["slope_deg"],
            Wall.of(case["wall"]),
            case["length_m"],
            case["cells_x"] // divisor,
            case["cells_y"] // divisor,
            case["end_time_s"],
            case["output_interval_s"],
            material,
        )

    return _every_case(settings, fed_chute)


def x4_runs(settings: Mapping, material: Material, inputs: Mapping) -> dict:
    """X4: each box release, viscous or not and by wall condition (``settings``: case → its settings)."""

    def box(case: Mapping, divisor: int) -> dict:
        return claims.box_scenario(
            case["W_mm"] * MM,
            case["slope_deg"],
            case["viscous"],
            Wall.of(case["wall"]),
            case["thickness_mm"] * MM,
            case["box_length_m"],
            case["length_m"],
            case["cells_x"] // divisor,
            case["cells_y"] // divisor,
            case["end_time_s"],
            case["output_interval_s"],
            material,
        )

    return _every_case(settings, box)
