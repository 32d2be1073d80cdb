"""The time-dependent solver at a realistic scale: a 3 m × 0.1 m chute on 1 mm cells, 5 s of viscous flow.

    .venv/bin/python benchmarks/bench_realistic_chute.py [--end-time 5.0] [--cells-x 3000 --cells-y 100] [--threads 1]

3000 × 100 cells, Pouliquen friction with the viscous stress (Table 1, ζ = 26°), Coulomb walls
ζ_w = 3.3°, periodic in x, from the uniform flow h₀ = 5 mm at ū₀ (4.8) with a 1 % roll-wave
perturbation (λ = 0.1 m), frames every 0.5 s.  It runs ``chuteflow simulate`` as a user does
(the frames go to the netCDF file as they are computed) and reports the process's CPU and wall
time, its peak resident memory, the steps and the cell-updates per CPU second, with
``machine_unit_s`` of ``../shared/bench/machine_unit.py`` from the same sitting; the JSON goes
to ``results/benchmarks/realistic_chute.json``.  ``--end-time`` shortens the run (the report
then also gives the CPU extrapolated to 5 s by the steps, which are uniform in time here).
``--threads N`` is ``chuteflow simulate --threads N`` and is recorded in the report; the
speed-up is the wall time of a one-thread run over that of this one.
"""

import argparse
import json
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import yaml

REPOSITORY = Path(__file__).resolve().parents[1]
MACHINE_UNIT = REPOSITORY / ".." / "shared" / "bench" / "machine_unit.py"
OUT = REPOSITORY / "results" / "benchmarks" / "realistic_chute.json"
FULL_TIME_S = 5.0


def scenario(cells_x: int, cells_y: int, end_time: float) -> dict:
    """The chute of the module docstring."""
    return {
        "slope_deg": 26.0,
        "viscous": True,
        "domain": {
            "length_m": 3.0,
            "width_m": 0.1,
            "cells_x": cells_x,
            "cells_y": cells_y,
            "x_boundary": "periodic",
            "walls": 3.3,
        },
        "initial": {
            "kind": "uniform",
            "thickness_m": 0.005,
            "velocity_m_s": "steady",
            "perturbation": {"amplitude": 0.01, "wavelength_m": 0.1},
        },
        "end_time_s": end_time,
        "output_interval_s": min(0.5, end_time),
    }


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--end-time", type=float, default=FULL_TIME_S)
    parser.add_argument("--cells-x", type=int, default=3000)
    parser.add_argument("--cells-y", type=int, default=100)
    parser.add_argument("--threads", type=int, default=1)
    args = parser.parse_args(argv)
    unit = subprocess.run([sys.executable, str(MACHINE_UNIT)], check=True, capture_output=True, text=True).stdout
    work = Path(tempfile.mkdtemp(prefix="realistic_chute_"))
    path = work / "chute.yaml"
    path.write_text(yaml.safe_dump(scenario(args.cells_x, args.cells_y, args.end_time)))
    cli = str(Path(sys.executable).with_name("chuteflow"))
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    wall = time.perf_counter()
    done = subprocess.run(
        [cli, "simulate", str(path), "--out", str(work / "chute.nc"), "--json", "--threads", str(args.threads)],
        check=True,
        capture_output=True,
        text=True,
    )
    wall = time.perf_counter() - wall
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)  # the machine-unit process ran first: its peak is smaller
    cpu = usage.ru_utime + usage.ru_stime - before.ru_utime - before.ru_stime
    result = json.loads(done.stdout)
    report = {
        "cells": args.cells_x * args.cells_y,
        "end_time_s": args.end_time,
        "steps": result["steps"],
        "process_cpu_s": cpu,
        "process_wall_s": wall,
        "threads": args.threads,
        "peak_rss_mb": usage.ru_maxrss / 1024.0,
        "cell_updates_per_cpu_s": args.cells_x * args.cells_y * result["steps"] / cpu,
        "cpu_s_extrapolated_to_5_s_upper_bound": cpu * FULL_TIME_S / args.end_time,  # start-up scaled too
        "mass_relative_change": result["mass_relative_change"],
        "machine_unit": unit.strip(),
    }
    OUT.parent.mkdir(parents=True, exist_ok=True)
    OUT.write_text(json.dumps(report, indent=2) + "\n")
    print(json.dumps(report, indent=2))


if __name__ == "__main__":
    main()
