"""Benchmarks of the depth-averaged solver (not tests).

    .venv/bin/python benchmarks/bench_depth_averaged.py

Prints the median wall time of one BVP solve and one ζ_w* evaluation for a few cases.
Pipeline timings: ``benchmarks/bench_pipeline.py``.
"""

import os
import time
from statistics import median

from chuteflow.physics.walls import NO_SLIP, Wall
from chuteflow.steady.depth_averaged import critical_wall_friction_deg, solve_depth_averaged

CASES = [(0.01, 26.0, Wall.coulomb(7.0)), (0.1, 26.0, NO_SLIP), (0.001, 26.0, NO_SLIP), (10.0, 28.5, Wall.coulomb(3.0))]


def timed(function, repeats: int = 20) -> float:
    """Median wall time of ``function()`` in seconds."""
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        function()
        times.append(time.perf_counter() - start)
    return median(times)


def main() -> None:
    print(f"machine: {os.cpu_count()} cores")
    for eps, slope, wall in CASES:
        solve = timed(lambda eps=eps, slope=slope, wall=wall: solve_depth_averaged(eps, slope, wall))
        critical = timed(lambda eps=eps, slope=slope: critical_wall_friction_deg(eps, slope))
        print(
            f"eps={eps:<6g} slope={slope:<5g} wall={wall.name:<7}  solve {solve * 1e3:6.1f} ms"
            f"   zeta_w* {critical * 1e3:6.1f} ms"
        )


if __name__ == "__main__":
    main()
