"""The thread count of the compiled loop: one thread keeps to one core, and the result does not depend on the count."""

import subprocess
import sys

import numpy as np
import pytest

from chuteflow.unsteady import scenario_from_mapping, simulate
from chuteflow.unsteady.solver import check_threads

CHANNEL = {
    "slope_deg": 26.0,
    "viscous": True,
    "domain": {"length_m": 0.1, "width_m": 0.02, "cells_x": 24, "cells_y": 7, "x_boundary": "periodic", "walls": 3.3},
    "initial": {"kind": "uniform", "thickness_m": 0.004, "perturbation": {"amplitude": 0.05, "wavelength_m": 0.05}},
    "end_time_s": 0.02,
    "output_interval_s": 0.01,
}

ONE_THREAD_RUN = f"""
import time
from chuteflow.unsteady import scenario_from_mapping
from chuteflow.unsteady.grid import initial_state
from chuteflow.unsteady.solver import Model
scenario = scenario_from_mapping({CHANNEL!r})
model = Model.of(scenario)
q = initial_state(model.grid, scenario.initial)
model.integrate(q, 0.0, 1e-3, 10**9, 0)  # the first call
cpu, wall = time.process_time(), time.perf_counter()
model.integrate(q, 1e-3, 0.5, 10**9, 0, threads=1)
print((time.process_time() - cpu) / (time.perf_counter() - wall))
"""


def test_one_thread_keeps_to_one_core():
    """A run with threads = 1 never enters a parallel region, not even a hidden one (an array
    reduction written as ``parts.max()`` inside a parallel function is one, and the thread pool's
    workers then spin after each): its CPU time is its wall time, not up to twice it.
    """
    done = subprocess.run([sys.executable, "-c", ONE_THREAD_RUN], capture_output=True, text=True, check=True)
    assert float(done.stdout) < 1.2


def test_the_frames_do_not_depend_on_the_thread_count():
    from numba import config

    runs = [simulate(scenario_from_mapping(CHANNEL), threads=n) for n in range(1, config.NUMBA_NUM_THREADS + 1)]
    for run in runs[1:]:
        for name in "huv":
            assert np.array_equal(run[name].values, runs[0][name].values)


@pytest.mark.parametrize("threads", [0, -2, 10**6, 1.0, "2", True])
def test_a_bad_thread_count_is_named_with_its_range(threads):
    with pytest.raises(ValueError, match=r"threads: .* is not an integer from 1 to \d+"):
        check_threads(threads)
