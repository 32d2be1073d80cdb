"""The compiled time loop stays inside its arrays: every boundary and wall kind, in one and two
dimensions, on one and two threads, run with numba's bounds checks on (``NUMBA_BOUNDSCHECK=1``,
compiled afresh into a cache of its own: about 60 s of CPU, so this is in the second tier).

The kernels index through views (:mod:`chuteflow.unsteady.kernels`); without the checks a
view read one cell too long reads the padded array's next cell and goes unnoticed.
"""

import os
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

pytestmark = pytest.mark.end_to_end

SCENARIOS = Path(__file__).resolve().parents[3] / "config" / "scenarios"

RUNS = textwrap.dedent(
    """
    import sys, yaml
    from chuteflow.unsteady import simulate
    chute = {
        "slope_deg": 26.0, "viscous": True,
        "domain": {"length_m": 0.2, "width_m": 0.04, "cells_x": 20, "cells_y": 6, "x_boundary": "periodic"},
        "initial": {"kind": "uniform", "thickness_m": 0.005, "velocity_m_s": "steady",
                    "perturbation": {"amplitude": 0.01, "wavelength_m": 0.1}},
        "end_time_s": 0.02, "output_interval_s": 0.02,
    }
    for walls in (3.3, "no-slip", "frictionless", {"static_deg": 10.0, "dynamic_deg": 20.0, "scale": 1.0}):
        chute["domain"]["walls"] = walls
        for threads in (1, 2):
            for stepping in ("explicit", "implicit"):  # and the column operator
                simulate({**chute, "viscous_stepping": stepping}, threads=threads)
    for path in sys.argv[1:]:
        scenario = yaml.safe_load(open(path))
        scenario["end_time_s"] = scenario["output_interval_s"] = min(scenario["end_time_s"], 0.05)
        for threads in (1, 2):
            simulate(scenario, threads=threads)
    """
)


def test_every_kernel_stays_inside_its_arrays_under_numbas_bounds_checks(tmp_path):
    environment = dict(os.environ, NUMBA_BOUNDSCHECK="1", NUMBA_CACHE_DIR=str(tmp_path))
    scenarios = sorted(str(path) for path in SCENARIOS.glob("*.yaml"))
    assert len(scenarios) >= 5  # box, channel, inflow, dam break, 1-D periodic
    done = subprocess.run(
        [sys.executable, "-c", RUNS, *scenarios], env=environment, capture_output=True, text=True, timeout=600
    )
    assert done.returncode == 0, done.stderr[-3000:]
