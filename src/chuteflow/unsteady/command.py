"""The ``chuteflow simulate SCENARIO.yaml --out RUN.nc [--json]`` sub-command.

``add_arguments(parser)`` sets up its options and ``run(args)`` runs the scenario, writes
the netCDF file and returns the summary dict that the command line prints.  A bad
scenario raises ``ValueError`` (exit status 2); a solver failure raises
:class:`~chuteflow.unsteady.solver.SolverFailure`, a ``RuntimeError`` (exit status 1).
"""

import argparse
import sys
import time
from pathlib import Path

from chuteflow.unsteady import load_scenario, simulate, summary, write_netcdf

PROGRESS_AFTER_S = 3.0
"""Progress lines start after this much wall time, then follow every :data:`PROGRESS_EVERY_S`."""
PROGRESS_EVERY_S = 2.0

HELP = "run a time-dependent scenario of (3.7)-(3.9) and write its fields as netCDF"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """The options of ``chuteflow simulate``."""
    parser.add_argument("scenario", type=Path, help="YAML scenario (schema: chuteflow.unsteady.scenario)")
    parser.add_argument("--out", type=Path, required=True, help="netCDF file to write")
    parser.add_argument("--json", action="store_true", help="print one JSON object")


class _Progress:
    """Prints simulated time, steps and Δt to stderr once a run has lasted a few seconds."""

    def __init__(self, end_time: float) -> None:
        self.end_time = end_time
        self.start = time.perf_counter()
        self.next_report = self.start + PROGRESS_AFTER_S

    def __call__(self, t: float, steps: int, dt: float) -> None:
        now = time.perf_counter()
        if now >= self.next_report:
            self.next_report = now + PROGRESS_EVERY_S
            print(
                f"simulate: t = {t:.4g} / {self.end_time:.4g} s, {steps} steps, dt = {dt:.3g} s",
                file=sys.stderr, flush=True,
            )


def run(args: argparse.Namespace) -> dict:
    """Run the scenario of ``args``, write ``args.out``; return the summary."""
    scenario = load_scenario(args.scenario)
    dataset = simulate(scenario, progress=_Progress(scenario.end_time_s))
    path = write_netcdf(dataset, args.out)
    return {"scenario": str(args.scenario), "out": str(path), **summary(dataset)}
