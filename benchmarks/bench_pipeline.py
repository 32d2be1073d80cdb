"""Wall and CPU time of cold and no-op ``snakemake -j2`` runs of the pipeline (a benchmark, not a test).

    .venv/bin/python benchmarks/bench_pipeline.py [--parts] [--part KEY ...] [--against CHECKOUT] [--repeats N] [--jobs]

A fresh copy of the workflow (as after a clone) is built from clean: everything, and then a
no-op re-run of the same copy; with ``--parts`` also each part on its own: the paper's Figures
2–11 with the summary tables, the depth-averaged figures (2–5) with their tables, the
full-rheology tables, Figures X1–X4 (with the Figure 9 table X2 draws on), Figure X5 and
Figure X6 (with the u_f checks it is checked against). CPU time is user + system time of Snakemake and all its
jobs. Per-job wall times are in ``logs/benchmarks/`` of a normal run; ``--jobs`` prints each job's
CPU and wall time from those files after every timed run.  Snakemake samples a job's processes
from time to time, so CPU spent by processes that end between two samples is missed and a
job's CPU there can be under-counted; the totals above are exact.

``--part KEY`` (repeatable; keys in :data:`PARTS`) times only those parts, and ``--against
CHECKOUT`` times the same parts in fresh copies of another checkout too (an older commit, made
with ``git worktree add``), the two alternating ``--repeats`` times, so that both see the same
machine load.  A fresh copy keeps the checkout's numba cache (``__pycache__`` of the compiled
kernels, file dates kept): it times the pipeline as a user reruns it after the one-off
compilation of an install, which the cold run of a new clone adds once (about 90 s of CPU).
"""

import argparse
import os
import resource
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from chuteflow.figures import FIGURES

REPOSITORY = Path(__file__).resolve().parents[1]
PAPER_FIGURES = [
    f"results/figures/{name}.{ext}"
    for name, figure in sorted(FIGURES.items())
    if figure.in_paper
    for ext in ("pdf", "png")
]
PARTS = {
    "paper": [
        *PAPER_FIGURES,
        "results/tables/uf_checks.csv",
        "results/tables/depth_averaged_convergence.csv",
        "results/tables/full_rheology_convergence.csv",
        "results/tables/experiment_misfit.csv",
        "results/tables/experiment_fit.csv",
    ],
    "depth-averaged": [
        *(f"results/figures/fig0{n}.pdf" for n in range(2, 6)),
        "results/tables/depth_averaged_convergence.csv",
    ],
    "full-rheology": [
        "results/tables/fig06_fields.csv",
        "results/tables/fig07_depth_averaged.csv",
        "results/tables/fig08_width_averaged.csv",
        "results/tables/fig10_surface_velocity.csv",
        "results/tables/fig11_surface_velocity.csv",
        "results/tables/full_rheology_convergence.csv",
    ],
    "x1-x4": [
        *(f"results/figures/x{n}.pdf" for n in range(1, 5)),
        "results/figures/x4.gif",
    ],
    "x5": ["results/figures/x5.pdf"],
    "x6": ["results/figures/x6.pdf"],
}
"""Targets of each part: the paper's Figures 2–11 with the summary tables; the depth-averaged
Figures 2–5 with their convergence table; the full-rheology tables of Figures 6–8, 10 and 11;
Figures X1–X4 (the time-dependent runs); Figure X5 (one wall law for both theories); Figure X6
(the validity map)."""


def timed_run(workdir: Path, targets: list[str]) -> tuple[float, float]:
    """(wall seconds, CPU seconds) of ``snakemake -j2 targets`` in ``workdir``."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    subprocess.run([sys.executable, "-m", "snakemake", "-j2", *targets], cwd=workdir, check=True, capture_output=True)
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return wall, (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def job_times(workdir: Path) -> list[tuple[str, float, float]]:
    """(job, CPU seconds, wall seconds) of each job of the run in ``workdir``, from its benchmark
    files (``logs/benchmarks/*.tsv``, Snakemake's ``cpu_time`` and ``s``), the costliest first.
    """
    rows = []
    for path in sorted((workdir / "logs" / "benchmarks").glob("*.tsv")):
        header, values = (line.split("\t") for line in path.read_text().splitlines()[:2])
        record = dict(zip(header, values))
        rows.append((path.stem, float(record["cpu_time"]), float(record["s"])))
    return sorted(rows, key=lambda row: -row[1])


def print_jobs(jobs: list[tuple[str, float, float]]) -> None:
    """Print :func:`job_times` rows, one job a line."""
    for job, cpu, wall in jobs:
        print(f"    {job:40s} {cpu:6.2f} s CPU {wall:6.2f} s wall")


def fresh_copy(scratch: Path, checkout: Path = REPOSITORY) -> Path:
    """The workflow of ``checkout`` in ``scratch`` as after a clone, with its numba cache (module docstring)."""
    for name in ("workflow", "config", "data", "src"):
        shutil.copytree(checkout / name, scratch / name, ignore=shutil.ignore_patterns("*.pyc"))
    return scratch


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--parts", action="store_true", help="also time each part on its own")
    parser.add_argument("--part", action="append", choices=sorted(PARTS), help="time only this part (repeatable)")
    parser.add_argument("--against", type=Path, help="another checkout to time side by side with this one")
    parser.add_argument("--repeats", type=int, default=1, help="alternating runs of each part and checkout")
    parser.add_argument("--jobs", action="store_true", help="also print each job's CPU and wall time")
    args = parser.parse_args()
    print(f"machine: {os.cpu_count()} cores, load average {os.getloadavg()[0]:.2f}")
    if not args.part:
        with tempfile.TemporaryDirectory() as scratch:
            workdir = fresh_copy(Path(scratch))
            print("cold snakemake -j2, everything: {:.1f} s wall, {:.1f} s CPU".format(*timed_run(workdir, [])))
            print_jobs(job_times(workdir) if args.jobs else [])
            print("no-op snakemake -j2:            {:.2f} s wall, {:.2f} s CPU".format(*timed_run(workdir, [])))
    checkouts = {"this checkout": REPOSITORY, **({str(args.against): args.against} if args.against else {})}
    for part in args.part or (PARTS if args.parts else []):
        for repeat in range(args.repeats):
            for name, checkout in checkouts.items():
                with tempfile.TemporaryDirectory() as scratch:
                    workdir = fresh_copy(Path(scratch), checkout)
                    wall, cpu = timed_run(workdir, PARTS[part])
                    jobs = job_times(workdir) if args.jobs else []
                print(f"cold snakemake -j2, {part}, {name}, run {repeat + 1}: {wall:.1f} s wall, {cpu:.1f} s CPU")
                print_jobs(jobs)


if __name__ == "__main__":
    main()
