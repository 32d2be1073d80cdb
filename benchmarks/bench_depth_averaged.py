"""Benchmarks of the depth-averaged solver and of a cold pipeline run (not tests).

    .venv/bin/python benchmarks/bench_depth_averaged.py [--pipeline]

Prints the median wall time of one BVP solve and one ζ_w* evaluation for a few cases, and,
with ``--pipeline``, the wall time of a cold ``snakemake -j2`` of the depth-averaged
targets (Figures 2–5 and the summary tables) in a temporary copy of the workflow.
"""

import argparse
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from statistics import median

from chuteflow.depth_averaged import critical_wall_friction_deg, solve_depth_averaged

CASES = [(0.01, 26.0, 7.0), (0.1, 26.0, None), (0.001, 26.0, None), (10.0, 28.5, 3.0)]
DEPTH_AVERAGED_TARGETS = [
    *(f"results/figures/fig0{n}.pdf" for n in range(2, 6)),
    "results/tables/depth_averaged_convergence.csv",
]


def timed(function, repeats: int = 20) -> float:
    """Median wall time of ``function()`` in seconds."""
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        function()
        times.append(time.perf_counter() - start)
    return median(times)


def pipeline_seconds() -> float:
    repository = Path(__file__).resolve().parents[1]
    with tempfile.TemporaryDirectory() as scratch:
        for name in ("Snakefile", "workflow", "config", "data", "src"):
            source = repository / name
            (shutil.copytree if source.is_dir() else shutil.copy)(source, Path(scratch) / name)
        start = time.perf_counter()
        subprocess.run(
            [sys.executable, "-m", "snakemake", "-j2", *DEPTH_AVERAGED_TARGETS],
            cwd=scratch, check=True, capture_output=True,
        )
        return time.perf_counter() - start


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--pipeline", action="store_true", help="also time a cold snakemake -j2")
    args = parser.parse_args()
    print(f"machine: {os.cpu_count()} cores")
    for eps, zeta, zeta_w in CASES:
        solve = timed(lambda: solve_depth_averaged(eps, zeta, zeta_w))
        critical = timed(lambda: critical_wall_friction_deg(eps, zeta))
        print(f"eps={eps:<6g} zeta={zeta:<5g} zeta_w={zeta_w!s:<5}  solve {solve * 1e3:6.1f} ms"
              f"   zeta_w* {critical * 1e3:6.1f} ms")
    if args.pipeline:
        print(f"cold snakemake -j2, depth-averaged targets: {pipeline_seconds():.1f} s")


if __name__ == "__main__":
    main()
