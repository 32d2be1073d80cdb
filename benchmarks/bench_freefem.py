"""`chuteflow full` against FreeFem++ on the same two cases, side by side (not a test).

Each repetition runs both codes as whole processes, alternately, and measures their CPU time
(user + sys of the child, from ``getrusage(RUSAGE_CHILDREN)`` deltas). ``chuteflow full`` is the
console script of this Python environment and includes its error estimate (mesh study and
regularisation continuation). FreeFem++ runs the peer script ``muI_cross.edp`` (P2, Newton with
an energy line search) on the meshes its README gives for |û_f error| ≤ 3e-4.

A third column runs the same solve (``solve_with_error_estimate``) as a bare Python process,
to separate the solver from the import cost of the command-line module.

Accuracy: both û_f are compared with a reference computed here, the Richardson extrapolation
of levels 8, 16, 32 at r = 10⁻⁵ (its own error estimate is printed), and ``chuteflow``'s
|error| is checked against the error estimate it reports. The |error| of û_f at r = 10⁻⁴ mixes mesh and
regularisation errors, which can cancel; so both codes are also solved once more (untimed) at
r = δ = 10⁻⁵ on the same meshes, and their distance to the reference, the mesh error alone,
is printed as well.

Run: ``python benchmarks/bench_freefem.py [--repetitions 3] [--freefem-dir DIR]``; the default
directory is ``../shared/peers/freefem`` relative to the repository root. Without
``FreeFem++-nw`` on the PATH the benchmark says so and exits with status 0.
"""

import argparse
import json
import re
import resource
import shutil
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
FREEFEM = "FreeFem++-nw"

A_FREEFEM = [
    "-eps",
    "0.01",
    "-slip",
    "1",
    "-zetaw",
    "7",
    "-nY",
    "80",
    "-nz",
    "20",
    "-aY",
    "6",
    "-bz",
    "0.7",
    "-delta",
    "1e-4",
    "-deltau",
    "1e-4",
]
CASES = {
    "A: eps=0.01, zeta_w=7deg": {
        "args": (0.01, 26.0, 7.0),
        "resolution": 8,
        "reference_levels": (8, 16, 32),
        "chuteflow": ["--eps", "0.01", "--slope", "26", "--wall", "7"],
        "freefem": A_FREEFEM,
    },
    # FreeFem++'s mesh error on A (about 4e-8) is below our default level's (about 1e-7):
    # level 12 matches it.
    "A at --resolution 12": {
        "args": (0.01, 26.0, 7.0),
        "resolution": 12,
        "reference_levels": (8, 16, 32),
        "chuteflow": ["--eps", "0.01", "--slope", "26", "--wall", "7", "--resolution", "12"],
        "freefem": A_FREEFEM,
    },
    "B: eps=0.1, no-slip": {
        "args": (0.1, 26.0, "no-slip"),
        "resolution": 8,
        "reference_levels": (8, 16, 32),
        "chuteflow": ["--eps", "0.1", "--slope", "26", "--wall", "no-slip"],
        "freefem": [
            "-eps",
            "0.1",
            "-slip",
            "0",
            "-nY",
            "40",
            "-nz",
            "20",
            "-aY",
            "4",
            "-bz",
            "0.9",
            "-delta",
            "1e-4",
            "-deltau",
            "1e-4",
        ],
    },
}


def child_cpu(command, cwd=None) -> tuple[float, str]:
    """Run ``command``; return the CPU seconds (user + sys) it used and its stdout."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    run = subprocess.run(command, cwd=cwd, capture_output=True, text=True, check=False)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if run.returncode != 0:
        raise RuntimeError(f"{' '.join(map(str, command))} failed:\n{run.stderr[-2000:]}")
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return cpu, run.stdout


def freefem_result(stdout: str, key: str) -> float:
    """The value of ``key`` (``uf``, ``newton_total``, …) on the ``RESULT`` line of muI_cross.edp."""
    line = next(line for line in stdout.splitlines() if line.startswith("RESULT"))
    return float(re.search(rf"\b{key}=([-+0-9.eE]+)", line).group(1))


SOLVER_ONLY = (
    "import json, sys; from chuteflow.physics.walls import Wall; "
    "from chuteflow.steady.full_rheology import solve_with_error_estimate; "
    "eps, slope, wall = json.loads(sys.argv[1]); "
    "print(json.dumps(solve_with_error_estimate(eps, slope, Wall.of(wall), "
    "resolution=int(sys.argv[2])).summary()))"
)
"""The solve of ``chuteflow full`` without the command-line module."""


def _arguments(case):
    """(eps, slope_deg, Wall) of a case, whose wall is written as on the command line."""
    from chuteflow.physics.walls import Wall

    eps, slope, wall = case["args"]
    return eps, slope, Wall.of(wall)


def reference(case):
    """Richardson extrapolation of the reference levels at r = 10⁻⁵, and its error estimate."""
    from chuteflow.steady.full_rheology import convergence_study

    study = convergence_study(*_arguments(case), levels=case["reference_levels"], regularisation=1e-5)
    return study.u_f_extrapolated, study.error_estimate


def mesh_error_runs(case, script, value):
    """|û_f − reference| of both codes at r = δ = 10⁻⁵ on the benchmarked meshes (untimed)."""
    from chuteflow.steady.full_rheology import CaseSolver

    solver = CaseSolver(*_arguments(case))
    for level in (case["resolution"] // 4, case["resolution"] // 2, case["resolution"]):
        solver.solve(level, 1e-4)
    ours = solver.solve(case["resolution"], 1e-5).u_f
    options = [*case["freefem"][:-4], "-delta", "1e-5", "-deltau", "1e-5"]
    _, out = child_cpu([FREEFEM, "-v", "0", script.name, *options], cwd=script.parent)
    return abs(ours - value), abs(freefem_result(out, "uf") - value)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repetitions", type=int, default=3)
    parser.add_argument("--freefem-dir", type=Path, default=ROOT.parent / "shared" / "peers" / "freefem")
    options = parser.parse_args(argv)
    script = options.freefem_dir / "muI_cross.edp"
    if shutil.which(FREEFEM) is None:
        print(f"skipped: {FREEFEM} is not on the PATH (apt-get install freefem++)")
        return 0
    if not script.is_file():
        print(f"skipped: {script} not found (pass --freefem-dir)")
        return 0
    chuteflow = Path(sys.executable).parent / "chuteflow"
    print("CPU seconds (user + sys) per whole process; ratio = chuteflow full / FreeFem++")
    print(f"{'case':<26}{'rep':>4}{'chuteflow':>11}{'solver only':>13}{'FreeFem++':>11}{'ratio':>8}{'solver/FF':>11}")
    results, references = {}, {}
    for name, case in CASES.items():
        ours, bare, theirs = [], [], []
        for repetition in range(options.repetitions):
            cpu, out = child_cpu([chuteflow, "full", *case["chuteflow"], "--json"])
            ours.append(cpu)
            summary = json.loads(out)
            cpu, _ = child_cpu([sys.executable, "-c", SOLVER_ONLY, json.dumps(case["args"]), str(case["resolution"])])
            bare.append(cpu)
            cpu, out = child_cpu([FREEFEM, "-v", "0", script.name, *case["freefem"]], cwd=script.parent)
            theirs.append(cpu)
            print(
                f"{name:<26}{repetition + 1:>4}{ours[-1]:>11.3f}{bare[-1]:>13.3f}{theirs[-1]:>11.3f}"
                f"{ours[-1] / theirs[-1]:>8.3f}{bare[-1] / theirs[-1]:>11.3f}"
            )
        median = [sorted(values)[len(values) // 2] for values in (ours, bare, theirs)]
        results[name] = (median, summary, freefem_result(out, "uf"))
        solves = zip(summary["levels"], summary["regularisations"], summary["newton_iterations_per_solve"])
        print(
            f"  Newton iterations: chuteflow {', '.join(f'level {lv} r={r:g}: {n}' for lv, r, n in solves)};"
            f" FreeFem++ {freefem_result(out, 'newton_total'):.0f}"
        )
    print()
    print(
        f"{'case':<26}{'ratio':>7}{'solver/FF':>10}{'u_f ours':>12}{'estimate':>10}"
        f"{'|error|':>10}{'u_f FreeFem':>13}{'|error|':>10}{'reference':>13}{'ref. est.':>10}"
        f"{'mesh err ours':>14}{'mesh err FF':>12}"
    )
    print("(ratios of the medians)")
    for name, ((ours_med, bare_med, theirs_med), summary, ff) in results.items():
        key = (CASES[name]["args"], CASES[name]["reference_levels"])
        if key not in references:
            references[key] = reference(CASES[name])
        value, estimate = references[key]
        error = abs(summary["u_f"] - value)
        mesh_ours, mesh_freefem = mesh_error_runs(CASES[name], script, value)
        bound = "" if error <= summary["error_estimate"] else "  (error exceeds estimate)"
        print(
            f"{name:<26}{ours_med / theirs_med:>7.3f}{bare_med / theirs_med:>10.3f}"
            f"{summary['u_f']:>12.7f}{summary['error_estimate']:>10.1e}{error:>10.1e}"
            f"{ff:>13.7f}{abs(ff - value):>10.1e}{value:>13.8f}{estimate:>10.1e}"
            f"{mesh_ours:>14.1e}{mesh_freefem:>12.1e}{bound}"
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
