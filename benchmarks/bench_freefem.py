"""`chuteflow full` against FreeFem++ on the same two cases, side by side (not a test).

Each repetition runs both codes as whole processes, alternately, and measures their CPU time
(user + sys of the child, from ``getrusage(RUSAGE_CHILDREN)`` deltas). ``chuteflow full`` is the
console script of this Python environment and includes its error estimate (mesh study and
regularisation continuation). FreeFem++ runs the peer script ``muI_cross.edp`` (P2, Newton with
an energy line search) on the meshes its README gives for |û_f error| ≤ 3e-4.

Accuracy: both û_f are compared with a reference computed here, the Richardson extrapolation
of levels 8, 16 and 32 at r = 10⁻⁵ (its own error estimate is printed), and ``chuteflow``'s
|error| is checked against the error estimate it reports.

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

CASES = {
    "A: eps=0.01, zeta_w=7deg": {
        "args": (0.01, 26.0, 7.0),
        "chuteflow": ["--eps", "0.01", "--zeta", "26", "--zeta-w", "7"],
        "freefem": ["-eps", "0.01", "-slip", "1", "-zetaw", "7", "-nY", "80", "-nz", "20",
                    "-aY", "6", "-bz", "0.7", "-delta", "1e-4", "-deltau", "1e-4"],
    },
    "B: eps=0.1, no-slip": {
        "args": (0.1, 26.0, None),
        "chuteflow": ["--eps", "0.1", "--zeta", "26", "--no-slip"],
        "freefem": ["-eps", "0.1", "-slip", "0", "-nY", "40", "-nz", "20",
                    "-aY", "4", "-bz", "0.9", "-delta", "1e-4", "-deltau", "1e-4"],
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


def freefem_uf(stdout: str) -> float:
    """û_f from the ``RESULT`` line of muI_cross.edp."""
    line = next(line for line in stdout.splitlines() if line.startswith("RESULT"))
    return float(re.search(r"\buf=([-+0-9.eE]+)", line).group(1))


def reference(args):
    """Richardson extrapolation of levels 8, 16, 32 at r = 10⁻⁵, with its error estimate."""
    from chuteflow.full_rheology import convergence_study

    study = convergence_study(*args, levels=(8, 16, 32), regularisation=1e-5)
    return study.u_f_extrapolated, study.error_estimate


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
    print(f"{'case':<26}{'rep':>4}{'chuteflow s':>13}{'FreeFem s':>11}{'ratio':>8}")
    results = {}
    for name, case in CASES.items():
        ours, theirs = [], []
        for repetition in range(options.repetitions):
            cpu, out = child_cpu([chuteflow, "full", *case["chuteflow"], "--json"])
            ours.append(cpu)
            summary = json.loads(out)
            cpu, out = child_cpu([FREEFEM, "-v", "0", script.name, *case["freefem"]], cwd=script.parent)
            theirs.append(cpu)
            print(f"{name:<26}{repetition + 1:>4}{ours[-1]:>13.3f}{theirs[-1]:>11.3f}"
                  f"{ours[-1] / theirs[-1]:>8.3f}")
        results[name] = (min(ours), min(theirs), sorted(ours)[len(ours) // 2],
                         sorted(theirs)[len(theirs) // 2], summary, freefem_uf(out))
    print()
    print(f"{'case':<26}{'ratio min':>10}{'ratio med':>10}{'u_f ours':>12}{'estimate':>10}"
          f"{'|error|':>10}{'u_f FreeFem':>13}{'|error|':>10}{'reference':>13}{'ref. est.':>10}")
    for name, (ours_min, theirs_min, ours_med, theirs_med, summary, ff) in results.items():
        value, estimate = reference(CASES[name]["args"])
        error = abs(summary["u_f"] - value)
        bound = "" if error <= summary["error_estimate"] else "  (error exceeds estimate)"
        print(f"{name:<26}{ours_min / theirs_min:>10.3f}{ours_med / theirs_med:>10.3f}"
              f"{summary['u_f']:>12.7f}{summary['error_estimate']:>10.1e}{error:>10.1e}"
              f"{ff:>13.7f}{abs(ff - value):>10.1e}{value:>13.8f}{estimate:>10.1e}{bound}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
