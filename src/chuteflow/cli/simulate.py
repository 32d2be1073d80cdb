"""The ``chuteflow simulate SCENARIO.yaml --out RUN.nc [--json]`` sub-command.

``add_arguments(parser)`` sets up its options and ``run(args)`` runs the scenario, writes
the netCDF file and returns the summary dict that the command line prints.  A bad
scenario raises ``ValueError`` (exit status 2); a solver failure raises
:class:`~chuteflow.unsteady.solver.SolverFailure`, a ``RuntimeError`` (exit status 1).
"""

import argparse
from pathlib import Path

from chuteflow.cli.progress import Progress
from chuteflow.unsteady import load_scenario, simulate, summary, write_netcdf

PROGRESS_DELAY_S = 3.0
"""Runs report progress on stderr once they have lasted this long."""


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """The options of ``chuteflow simulate``."""
    parser.add_argument("scenario", type=Path, help="YAML scenario (schema: chuteflow.unsteady.scenario)")
    parser.add_argument("--out", type=Path, required=True, help="netCDF file to write")
    parser.add_argument("--json", action="store_true", help="print one JSON object")


def run(args: argparse.Namespace) -> dict:
    """Run the scenario of ``args``, write ``args.out``; return the summary."""
    scenario = load_scenario(args.scenario)
    reporter = Progress("chuteflow simulate", delay=PROGRESS_DELAY_S, every=2.0)

    def progress(t: float, steps: int, dt: float) -> None:
        reporter.report(f"t = {t:.4g} / {scenario.end_time_s:.4g} s, {steps} steps, dt = {dt:.3g} s")

    dataset = simulate(scenario, progress=progress)
    path = write_netcdf(dataset, args.out)
    return {"scenario": str(args.scenario), "out": str(path), **summary(dataset)}
