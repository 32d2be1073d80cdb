"""Timings of the full μ(I) cross-channel solver for the two cases of figure 6 (not a test).

Prints, per case, the solves of ``chuteflow full`` at the default resolution (levels 2, 4, 8
at r = 10⁻⁴, then level 8 continued to r = 10⁻⁵), each with its own Newton iterations, wall
time and its split into assembly (point values, gradient and Hessian), sparse solves and the
Armijo line search (energy evaluations); the remainder is mesh set-up and interpolation of the
start. Then a cProfile of the whole estimate for case B. Run:
``python benchmarks/bench_full_rheology.py`` (``chuteflow`` is imported first, so BLAS runs on
one thread as in the command line).
"""

import cProfile
import pstats

from chuteflow.physics.walls import NO_SLIP, Wall
from chuteflow.steady.full_rheology import (
    DEFAULT_REGULARISATION,
    DEFAULT_RESOLUTION,
    CaseSolver,
    solve_with_error_estimate,
)

CASES = {
    "A: eps=0.01, slip 7deg": (0.01, 26.0, Wall.coulomb(7.0)),
    "B: eps=0.1, no-slip": (0.1, 26.0, NO_SLIP),
}


def main():
    print(
        f"{'case':<24}{'level':>6}{'r':>8}{'dofs':>8}{'u_f':>12}{'newton':>8}{'total s':>9}"
        f"{'asm s':>8}{'solve s':>9}{'search s':>9}{'other s':>9}"
    )
    solves = [
        (level, DEFAULT_REGULARISATION)
        for level in (DEFAULT_RESOLUTION // 4, DEFAULT_RESOLUTION // 2, DEFAULT_RESOLUTION)
    ]
    solves.append((DEFAULT_RESOLUTION, DEFAULT_REGULARISATION / 10))
    for name, args in CASES.items():
        solver = CaseSolver(*args)
        for level, r in solves:
            s = solver.solve(level, r)
            other = s.seconds - s.assembly_seconds - s.linear_solve_seconds - s.line_search_seconds
            print(
                f"{name:<24}{level:>6}{r:>8.0e}{s.dofs:>8}{s.u_f:>12.7f}{s.newton_iterations:>8}"
                f"{s.seconds:>9.3f}{s.assembly_seconds:>8.3f}{s.linear_solve_seconds:>9.3f}"
                f"{s.line_search_seconds:>9.3f}{other:>9.3f}"
            )
    profiler = cProfile.Profile()
    profiler.runcall(solve_with_error_estimate, *CASES["B: eps=0.1, no-slip"])
    pstats.Stats(profiler).sort_stats("tottime").print_stats(15)


if __name__ == "__main__":
    main()
