"""Builders of the time-dependent runs of Figures X1, X2 and X4 (beyond the paper), one case each.

Each builder runs its case's scenario at the two :data:`RESOLUTIONS` and returns the runs as
:class:`~chuteflow.unsteady.output.RunFrames`, written as the netCDF files of
``chuteflow simulate``.  The tables that read them are built by
:mod:`chuteflow.pipeline.unsteady`; kept apart, a run job imports neither pandas nor xarray,
and editing a table's code does not rerun the runs (a job's code is the modules it imports).
The scenarios come from :mod:`chuteflow.studies.claims`.
"""

from collections.abc import Callable, Mapping

from chuteflow.physics.material import Material
from chuteflow.physics.walls import Wall
from chuteflow.steady.channel import MM, Channel
from chuteflow.studies import claims
from chuteflow.unsteady.output import RunFrames
from chuteflow.unsteady.scenario import scenario_from_mapping

RESOLUTIONS = (("fine", 1), ("coarse", 2))
"""(name, divisor of the cell counts) of the two runs of every case."""


def _runs_at_both_resolutions(scenario: Callable[[int], dict]) -> dict[str, RunFrames]:
    """{resolution name: the run of the scenario mapping ``scenario(divisor)``} for the :data:`RESOLUTIONS`."""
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


def x1_run(settings: Mapping, material: Material, inputs: Mapping) -> dict:
    """X1: one channel and wall condition relaxing from plug flow, at two resolutions."""
    channel = _relaxation_channel(settings, material)
    return _runs_at_both_resolutions(
        lambda divisor: claims.relaxation_scenario(
            channel,
            settings["cells_y"] // divisor,
            settings["cells_x"],
            settings["length_m"],
            settings["end_time_s"],
            settings["output_interval_s"],
        )
    )


def x2_run(settings: Mapping, material: Material, inputs: Mapping) -> dict:
    """X2: one width and mass flux fed at the top of the chute, at two resolutions."""
    return _runs_at_both_resolutions(
        lambda divisor: claims.fed_chute_scenario(
            settings["W_mm"] * MM,
            settings["M_kg_s"],
            settings["slope_deg"],
            Wall.of(settings["wall"]),
            settings["length_m"],
            settings["cells_x"] // divisor,
            settings["cells_y"] // divisor,
            settings["end_time_s"],
            settings["output_interval_s"],
            material,
        )
    )


def x4_run(settings: Mapping, material: Material, inputs: Mapping) -> dict:
    """X4: one box release (viscous or not, wall condition), at two resolutions."""
    return _runs_at_both_resolutions(
        lambda divisor: claims.box_scenario(
            settings["W_mm"] * MM,
            settings["slope_deg"],
            settings["viscous"],
            Wall.of(settings["wall"]),
            settings["thickness_mm"] * MM,
            settings["box_length_m"],
            settings["length_m"],
            settings["cells_x"] // divisor,
            settings["cells_y"] // divisor,
            settings["end_time_s"],
            settings["output_interval_s"],
            material,
        )
    )
