"""The thread count of the compiled loop: one thread keeps to one thread, and no result depends on the count."""

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from numba import config

from chuteflow.unsteady import kernels, scenario_from_mapping, simulate
from chuteflow.unsteady.solver import check_threads

G = kernels.GHOSTS
WALL_LAW = np.array([0.05, 0.2, 0.3, 1.5])
"""A rate-dependent wall law (:func:`.kernels._wall_traction`): μ_w g cos ζ from 0.05 to 0.2."""

CHANNEL = {
    "slope_deg": 26.0,
    "viscous": True,
    "domain": {"length_m": 0.1, "width_m": 0.02, "cells_x": 24, "cells_y": 7, "x_boundary": "periodic", "walls": 3.3},
    "initial": {"kind": "uniform", "thickness_m": 0.004, "perturbation": {"amplitude": 0.05, "wavelength_m": 0.05}},
    "end_time_s": 0.02,
    "output_interval_s": 0.01,
}

OS_THREADS_AROUND_A_RUN = f"""
from pathlib import Path
import numpy  # its BLAS may start threads of its own

def os_threads():
    return next(int(line.split()[1]) for line in Path("/proc/self/status").read_text().splitlines()
                if line.startswith("Threads:"))

before = os_threads()
from chuteflow.unsteady import simulate  # loads the kernels and runs one step of each kind
simulate({CHANNEL!r}, threads=1)
print(before, os_threads())
"""


@pytest.mark.skipif(not Path("/proc/self/status").exists(), reason="counts threads in /proc (Linux)")
def test_one_thread_starts_no_thread_pool():
    """A run with threads = 1 never enters a parallel region, not even a hidden one (an array
    reduction written as ``parts.max()`` inside a parallel function is one): numba's thread pool
    is never started, so no worker spins beside the run.
    """
    done = subprocess.run([sys.executable, "-c", OS_THREADS_AROUND_A_RUN], capture_output=True, text=True, check=True)
    before, after = map(int, done.stdout.split())
    assert after == before


def padded_fields(rng, ny, nx, two_dimensional):
    """Random ghost-padded h, ū, v̄ with a fifth of the cells dry."""
    shape = (ny + 2 * G if two_dimensional else 1, nx + 2 * G)
    h = rng.uniform(0.001, 0.01, shape)
    h[rng.random(shape) < 0.2] = 0.0
    return h, rng.normal(0.0, 0.5, shape), rng.normal(0.0, 0.3, shape) if two_dimensional else np.zeros(shape)


def block_results(h, u, v, two_dimensional, kind, walls, nu, threads):
    """Everything the thread blocks split, for one thread count: the rate with its speeds and
    boundary fluxes, the time-step rates, the sources (with inviscid Coulomb walls) and a stage.
    """
    ny = h.shape[0] - 2 * G if two_dimensional else 1
    nx = h.shape[1] - 2 * G
    rate = np.empty((3, ny, nx))
    boundary_flux, speeds_x, speeds_y = np.empty((3, 2, ny)), np.empty(ny), np.empty(ny + 1)
    speeds = kernels.rate(
        h,
        u,
        v,
        two_dimensional,
        9.0,
        0.01,
        0.005,
        kind,
        nu,
        walls,
        WALL_LAW,
        False,
        rate,
        boundary_flux,
        speeds_x,
        speeds_y,
        threads,
    )
    steps = kernels.time_step_rates(h, u, v, two_dimensional, 9.0, 0.01, 0.005, nu, threads)
    rows = slice(G, -G) if two_dimensional else slice(None)
    depth = h[rows, G:-G]
    q = np.stack([depth, depth * u[rows, G:-G], depth * v[rows, G:-G]])
    sourced = np.empty_like(q)
    kernels.sources(q, 1e-3, 9.0, 4.0, 0.38, 0.64, 0.5, 2.0, sourced, threads)
    stage = rate.copy()
    kernels._stage(stage, q, rate, 0.25, 1e-3, threads)
    results = [rate, boundary_flux, speeds_x, np.array(speeds), np.array(steps), sourced, stage]
    if not two_dimensional:
        return results
    results.append(speeds_y)
    if nu > 0.0:  # the column operator, Pouliquen friction, the walls' traction
        params = np.zeros(kernels.WALL + 4)
        names = ("G_NORMAL", "G_ALONG", "MU1", "MU2", "SPEED_SCALE", "DX", "DY", "NU")
        params[[getattr(kernels, name) for name in names]] = [9.0, 4.0, 0.38, 0.64, 0.5, 0.01, 0.005, nu]
        params[kernels.WALL :] = WALL_LAW
        columns = np.empty_like(q)
        status = kernels.columns(q, 1e-3, params, walls, columns, np.zeros(kernels.COLUMN_ITERATIONS + 1), threads)
        results += [columns, np.array(status)]
    return results


@pytest.mark.parametrize(("ny", "nx"), [(4, 4), (5, 9), (7, 3), (13, 17), (2, 40), (450, 4)])
def test_every_block_split_gives_the_serial_result_to_the_bit(ny, nx):
    """1 to 7 blocks (more than the rows or columns, too) on random states with dry cells, every
    x-boundary, every wall kind, with and without viscosity: the blocks of a kernel cover its rows
    or columns exactly once, and each cell's arithmetic is the serial one.  The kernels take more
    blocks than numba has threads, so this runs on a one-core machine as well.
    """
    rng = np.random.default_rng(ny * 100 + nx)
    for kind in (kernels.PERIODIC, kernels.CLOSED, kernels.INFLOW):
        for walls in (kernels.WALL_FRICTIONLESS, kernels.WALL_NO_SLIP, kernels.WALL_FRICTION):
            for nu in (0.0, 0.003):
                fields = padded_fields(rng, ny, nx, two_dimensional=True)
                serial = block_results(*fields, True, kind, walls, nu, 1)
                for threads in range(2, 8):
                    for split, alone in zip(
                        block_results(*fields, True, kind, walls, nu, threads), serial, strict=True
                    ):
                        assert np.array_equal(split, alone, equal_nan=True), (kind, walls, nu, threads)


def test_a_one_dimensional_run_ignores_the_thread_count():
    rng = np.random.default_rng(7)
    fields = padded_fields(rng, 1, 30, two_dimensional=False)
    for nu in (0.0, 0.003):
        serial = block_results(*fields, False, kernels.CLOSED, kernels.WALL_FRICTIONLESS, nu, 1)
        for split, alone in zip(
            block_results(*fields, False, kernels.CLOSED, kernels.WALL_FRICTIONLESS, nu, 3), serial, strict=True
        ):
            assert np.array_equal(split, alone)


@pytest.mark.skipif(config.NUMBA_NUM_THREADS < 2, reason="needs two of numba's threads")
@pytest.mark.parametrize("viscous_stepping", ["auto", "implicit"])
def test_the_frames_do_not_depend_on_the_thread_count(viscous_stepping):
    channel = {**CHANNEL, "viscous_stepping": viscous_stepping}
    runs = [simulate(scenario_from_mapping(channel), threads=n) for n in range(1, config.NUMBA_NUM_THREADS + 1)]
    for run in runs[1:]:
        for name in "huv":
            assert np.array_equal(run[name].values, runs[0][name].values)


@pytest.mark.parametrize("threads", [0, -2, 10**6, 1.0, "2", True])
def test_a_bad_thread_count_is_named_with_its_range(threads):
    with pytest.raises(ValueError, match=r"threads: .* is not an integer from 1 to \d+"):
        check_threads(threads)
