"""The ``chuteflow simulate SCENARIO.yaml --out RUN.nc [--json] [--resume] [--threads N]`` sub-command.

``add_arguments(parser)`` sets up its options and ``run(args)`` runs the scenario, writing each
frame to the netCDF file as it is computed (:class:`chuteflow.unsteady.output.FrameFile`), and
returns the summary dict that the command line prints.  A bad scenario raises ``ValueError``
(exit status 2); a solver failure raises :class:`~chuteflow.unsteady.solver.SolverFailure`, a
``RuntimeError`` (exit status 1).  SIGINT and SIGTERM stop the run between two calls of the
compiled loop (at most :data:`~chuteflow.unsteady.solver.STEPS_PER_CALL` steps later): the file
then holds every frame so far, one line on stderr names the time reached, and the exit status is
130 or 143.  ``--resume`` continues such a run from the last frame of its file: the frames are
those of an uninterrupted run (to round-off in the state rebuilt from h, ū, v̄).  ``--threads N``
shares each sweep of a two-dimensional run between N threads (default 1; the frames are the
same to the bit).
"""

import argparse
import signal
import sys
import time
from pathlib import Path

from chuteflow.cli.progress import Progress

PROGRESS_DELAY_S = 3.0
"""Runs report progress on stderr once they have lasted this long."""

STOP_SIGNALS = (signal.SIGINT, signal.SIGTERM)
"""The signals that stop a run with its frames kept (exit status 128 + the signal number)."""


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """The options of ``chuteflow simulate``."""
    parser.add_argument("scenario", type=Path, help="YAML scenario (schema: chuteflow.unsteady.scenario)")
    parser.add_argument("--out", type=Path, required=True, help="netCDF file to write (frame by frame)")
    parser.add_argument("--json", action="store_true", help="print one JSON object")
    parser.add_argument("--resume", action="store_true", help="continue the stopped run in --out from its last frame")
    parser.add_argument(
        "--threads",
        type=int,
        default=1,
        metavar="N",
        help="threads of the compiled loop, 1 to numba's NUMBA_NUM_THREADS (default 1; same frames)",
    )


def run(args: argparse.Namespace) -> dict:
    """Run the scenario of ``args`` into ``args.out``; return the summary.

    The solver (numba) is imported here, not with the parser, so ``chuteflow --help`` and the
    other sub-commands do not pay for it; the frames are written and summarised without xarray.
    """
    from chuteflow.unsteady import load_scenario
    from chuteflow.unsteady.grid import Grid
    from chuteflow.unsteady.output import FrameFile
    from chuteflow.unsteady.solver import Stopped, check_threads, frames

    try:
        check_threads(args.threads)
    except ValueError as error:
        raise ValueError(f"--{error}") from None
    scenario = load_scenario(args.scenario)
    reporter = Progress("chuteflow simulate", delay=PROGRESS_DELAY_S, every=2.0)
    received: list[int] = []

    def progress(t: float, steps: int, dt: float) -> None:
        reporter.report(f"t = {t:.4g} / {scenario.end_time_s:.4g} s, {steps} steps, dt = {dt:.3g} s")

    previous = {
        number: signal.signal(number, lambda number, _frame: received.append(number)) for number in STOP_SIGNALS
    }
    clock = time.perf_counter()
    try:
        if args.resume:
            out, start = FrameFile.resume(args.out, scenario)
            computed = frames(scenario, progress, start=start, should_stop=lambda: bool(received), threads=args.threads)
        else:
            computed = frames(scenario, progress, should_stop=lambda: bool(received), threads=args.threads)
            out = FrameFile.create(args.out, next(computed), Grid.of(scenario.domain), scenario)
        for frame in computed:
            out.append(frame)
    except Stopped as stop:
        number = received[0]
        print(
            f"chuteflow simulate: stopped by {signal.Signals(number).name} at t = {stop.t:.6g} s; "
            f"{args.out} holds the frames up to t = {out.last_time():.6g} s (continue with --resume)",
            file=sys.stderr,
        )
        raise SystemExit(128 + number) from None
    finally:
        for number, handler in previous.items():
            signal.signal(number, handler)
    return {"scenario": str(args.scenario), "out": str(args.out), **out.summary(time.perf_counter() - clock)}
