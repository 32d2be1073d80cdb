"""The peers' 1-D dam break, with chuteflow timed as PyClaw's ``dam_break_1d.py`` times itself: the time loop alone.

    .venv/bin/python benchmarks/time_loop_1d.py --cells 200

PyClaw's ``cpu_loop`` is the CPU of ``solver.evolve_to_time`` alone, without imports, set-up or
output.  The peers' ``chuteflow_run.py`` times the public ``simulate()``, which also builds the
model and the initial state and, at the end, the returned ``xarray.Dataset``: on 200 cells that
is most of its time.  This script times what corresponds to PyClaw's number, the frames of
:func:`chuteflow.unsteady.solver.frames` after the first one (which is the set-up), in a fresh
process as the peer's script runs, and scores the final thickness with the peers' ``ritter.py``
(imported from ``../shared/peers/clawpack``, not copied).  It prints their ``RESULT`` line;
``benchmarks/bench_peers.py`` (problem ``steps``) runs it beside them.
"""

import argparse
import sys
import time
from pathlib import Path

import numpy as np
import yaml

PEERS = Path(__file__).resolve().parents[1] / ".." / "shared" / "peers" / "clawpack"
sys.path.insert(0, str(PEERS))

from ritter import Ritter, result_line, score  # noqa: E402

from chuteflow.unsteady.scenario import scenario_from_mapping  # noqa: E402
from chuteflow.unsteady.solver import frames  # noqa: E402


def main(argv=None) -> dict:
    """Run the dam break on ``--cells`` cells, time its loop, score it and print the RESULT line."""
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--cells", type=int, required=True)
    args = parser.parse_args(argv)
    mapping = yaml.safe_load((PEERS / "scenarios" / "dam_break_1d.yaml").read_text())
    mapping["domain"]["cells_x"] = args.cells
    scenario = scenario_from_mapping(mapping)
    run = frames(scenario)
    first = next(run)  # the set-up: the model, the grid, the initial state
    cpu0 = time.process_time()
    *_, last = run
    cpu = time.process_time() - cpu0
    g_normal = scenario.material.g_normal(scenario.slope_deg)
    exact = Ritter(scenario.initial.thickness_m, scenario.initial.dam_position_m, g_normal)
    edges = np.linspace(0.0, scenario.domain.length_m, args.cells + 1)
    fields = {
        "code": "chuteflow-time-loop",
        "cells": args.cells,
        "steps": last.steps,
        "cpu_loop": cpu,
        **score(exact, edges, last.q[0, 0], last.t),
        "mass_err": float(last.q[0].sum() / first.q[0].sum() - 1.0),
    }
    print(result_line(fields), flush=True)
    return fields


if __name__ == "__main__":
    main()
