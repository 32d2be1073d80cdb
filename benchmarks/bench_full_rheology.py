"""Timings of the full μ(I) cross-channel solver for the two cases of figure 6 (not a test).

Prints, per case and mesh level, û_f, DOFs, Newton iterations, wall time and its split into
assembly (interpolation + skfem forms), sparse LU solves and the Armijo line search (energy
evaluations); the remainder is mesh/basis set-up and Python overhead. Then a cProfile of the
default solve of case B. Run: ``python benchmarks/bench_full_rheology.py``.
"""

import cProfile
import pstats

from chuteflow.full_rheology import solve_full_rheology

CASES = {
    "A: eps=0.01, slip 7deg": (0.01, 26.0, 7.0),
    "B: eps=0.1, no-slip": (0.1, 26.0, None),
}


def main(levels=(4, 8, 16)):
    print(f"{'case':<24}{'level':>6}{'dofs':>8}{'u_f':>12}{'newton':>8}{'total s':>9}"
          f"{'asm s':>8}{'solve s':>9}{'search s':>9}{'other s':>9}")
    for name, args in CASES.items():
        for level in levels:
            s = solve_full_rheology(*args, resolution=level)
            other = s.seconds - s.assembly_seconds - s.linear_solve_seconds - s.line_search_seconds
            print(f"{name:<24}{level:>6}{s.dofs:>8}{s.u_f:>12.7f}{s.newton_iterations:>8}"
                  f"{s.seconds:>9.2f}{s.assembly_seconds:>8.2f}{s.linear_solve_seconds:>9.2f}"
                  f"{s.line_search_seconds:>9.2f}{other:>9.2f}")
    profiler = cProfile.Profile()
    profiler.runcall(solve_full_rheology, *CASES["B: eps=0.1, no-slip"])
    pstats.Stats(profiler).sort_stats("cumulative").print_stats(15)


if __name__ == "__main__":
    main()
