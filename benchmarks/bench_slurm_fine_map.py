"""The fine map of Figure X6 run once through SLURM with workflow/profiles/slurm (a benchmark, not a test).

    .venv/bin/python benchmarks/bench_slurm_fine_map.py [--map 19x10|slope-26|full] [--partition debug] [--account none]

A fresh copy of the workflow (the shipped config) builds the X6 map through the SLURM profile,
with the validity_map section of ``config/validity_fine.yaml`` (40 aspect ratios ε = 10^(k/17)
in [0.005, 1] by 20 slopes per wall type, on levels 4, 8, 16 with 401 profile points), or part
of it: ``--map 19x10`` (the default) every other aspect ratio (ε = 10^(k/8): every point of the
coarse default map and one between each pair) at ζ = 19, 20, …, 28° (21 columns with the
paper's ζ_w = 7° channel) and the figure; ``--map slope-26`` all 40 aspect ratios at ζ = 26°
only, where the README reads the map's answer off (3 columns; the table, since the figure's
contours need more than one slope); ``--map full`` all 41 columns and the figure, which takes
more than an hour of this shared two-core machine. It prints the wall time,
the SLURM jobs and submissions (from the SLURM logs the profile keeps), each solve's measured
wall time and peak memory (its ``benchmark:`` file), and the map's answer at ζ = 26°: the
largest ε up to which |Δū_f|/ū_f stays within 1, 5 and 10 % for each wall type, against the
same read-off of the coarse default map (``tests/reference/tables/x6_validity_map.csv``).
``--report-only --workdir DIR`` prints the numbers of an earlier run again.

It runs on a live SLURM (``bash ../shared/slurm/start-local-slurm.sh`` makes one on this
machine). Snakemake runs under ``nice -n 10``, and so do the jobs: on the local cluster (run as
root) slurmd is reniced to 10 for the run, since SLURM starts jobs as children of slurmd, and
set back afterwards.
"""

import argparse
import csv
import json
import math
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import pandas as pd
import yaml

REPOSITORY = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPOSITORY / "tests"))

from workflow_runs import SLURM_PROFILE, SNAKEMAKE, make_workdir, slurm_absent, slurm_jobs  # noqa: E402

SUBSETS = {
    "19x10": {"eps_per_decade": 8, "slope_deg": [19.0, 20.0, 21.0, 22.0, 23.0, 24.0, 25.0, 26.0, 27.0, 28.0]},
    "slope-26": {"slope_deg": [26.0]},
    "full": {},
}
"""What each run changes in config/validity_fine.yaml's validity_map section."""
FIGURE = ["results/figures/x6.pdf", "results/figures/x6.png"]
TARGETS = {"19x10": FIGURE, "slope-26": ["results/tables/x6_validity_map.csv"], "full": FIGURE}
THRESHOLDS = (0.01, 0.05, 0.10)
SLOPE_DEG = 26.0
SLURMD_PID = Path("/run/local-slurm/slurmd.pid")


def valid_up_to(table: pd.DataFrame, wall: str, threshold: float, slope_deg: float = SLOPE_DEG) -> float:
    """The largest ε of the map at ``slope_deg`` up to which every |Δū_f|/ū_f of ``wall`` is within ``threshold``.

    As the README reads the map ("within 1 % for ε ≤ …"); the paper's channels (rows with a
    ``case``) are points of their column. NaN if the smallest ε already exceeds it.
    """
    slope = table["slope_deg"] if "slope_deg" in table else table["zeta_deg"]  # the name before 2026-12-16
    column = table[(table["wall"].astype(str) == wall) & (slope == slope_deg)].sort_values("eps")
    if column.empty:
        raise ValueError(f"the map has no column wall = {wall!r}, slope_deg = {slope_deg:g}")
    within = column["rel_diff_u_f"].abs().to_numpy() <= threshold
    if not within[0]:
        return math.nan
    last = len(within) if within.all() else int(within.argmin())
    return float(column["eps"].iloc[last - 1])


def answer(table: pd.DataFrame) -> dict[str, dict[str, float]]:
    """Each wall type's {"1%": ε, "5%": ε, "10%": ε} at ζ = 26° (the map's wall types, not the
    one-point column of the paper's ζ_w = 7° channel).
    """
    walls = [wall for wall, rows in table.groupby(table["wall"].astype(str), sort=False) if len(rows) > 1]
    return {wall: {f"{t:.0%}": valid_up_to(table, wall, t) for t in THRESHOLDS} for wall in walls}


def benchmark_rows(workdir: Path, prefix: str) -> list[dict]:
    rows = []
    for path in sorted((workdir / "logs" / "benchmarks").glob(f"{prefix}*.tsv")):
        with path.open(newline="") as handle:
            row = next(csv.DictReader(handle, delimiter="\t"))
        rows.append(
            {
                "job": path.stem,
                "s": float(row["s"]),
                "max_rss_mb": float(row["max_rss"]),
                "cpu_s": float(row["cpu_time"]),
            }
        )
    return rows


def renice(pid_file: Path, value: int) -> bool:
    """Set the nice value of the process in ``pid_file`` (slurmd: the jobs inherit it)."""
    if not pid_file.exists() or os.geteuid() != 0:
        return False
    return (
        subprocess.run(["renice", "-n", str(value), "-p", pid_file.read_text().strip()], capture_output=True).returncode
        == 0
    )


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--map", choices=sorted(SUBSETS), default="19x10", help="which part of the fine map")
    parser.add_argument("--partition", default="debug")
    parser.add_argument("--account", default="none")
    parser.add_argument("--workdir", type=Path, help="where to build (default: a new temporary folder)")
    parser.add_argument("--json", type=Path, help="also write the numbers to this file")
    parser.add_argument(
        "--report-only",
        action="store_true",
        help="only read off the numbers of an earlier run in --workdir (its wall time from Snakemake's log)",
    )
    args = parser.parse_args()
    if args.report_only:
        logs = sorted((args.workdir / ".snakemake" / "log").glob("*.snakemake.log"))
        started = time.mktime(time.strptime(logs[-1].name.split(".")[0], "%Y-%m-%dT%H%M%S"))
        return report(args, args.workdir, logs[-1].stat().st_mtime - started, reniced=None)
    absent = slurm_absent()
    if absent:
        print(absent, file=sys.stderr)
        return 2
    workdir = make_workdir(args.workdir or Path(tempfile.mkdtemp(prefix="chuteflow-fine-map-")) / "repo")
    fine = yaml.safe_load((REPOSITORY / "config" / "validity_fine.yaml").read_text())
    fine["validity_map"].update(SUBSETS[args.map])
    (workdir / "config" / "fine_map.yaml").write_text(yaml.safe_dump(fine))
    command = [
        "nice",
        "-n",
        "10",
        *SNAKEMAKE,
        *TARGETS[args.map],
        "--workflow-profile",
        "none",
        "--profile",
        SLURM_PROFILE,
        "--configfile",
        "config/fine_map.yaml",
        "--default-resources",
        f"slurm_account={args.account}",
        f"slurm_partition={args.partition}",
    ]
    print("in", workdir, ":", " ".join(command[3:]), flush=True)
    reniced = renice(SLURMD_PID, 10)
    start = time.perf_counter()
    try:
        run = subprocess.run(command, cwd=workdir, capture_output=True, text=True)
    finally:
        seconds = time.perf_counter() - start
        if reniced:
            renice(SLURMD_PID, 0)
    (workdir / "console.log").write_text(run.stdout + run.stderr)
    if run.returncode != 0:
        print((run.stdout + run.stderr)[-4000:], file=sys.stderr)
        return run.returncode
    return report(args, workdir, seconds, reniced)


def report(args, workdir: Path, seconds: float, reniced: bool | None) -> int:
    """Print (and with ``--json`` write) the numbers of the run in ``workdir``."""
    submissions = slurm_jobs(workdir)
    snakemake_jobs = sum(
        1 for s in submissions for line in s.log.read_text().splitlines() if line.startswith("localrule ")
    )
    fine_table = pd.read_csv(workdir / "results" / "tables" / "x6_validity_map.csv")
    coarse_table = pd.read_csv(REPOSITORY / "tests" / "reference" / "tables" / "x6_validity_map.csv")
    columns = benchmark_rows(workdir, "validity_column")
    result = {
        "map": {
            "full": "config/validity_fine.yaml",
            "19x10": "19 x 10 subset of config/validity_fine.yaml",
            "slope-26": "config/validity_fine.yaml at slope 26 deg",
        }[args.map],
        "points": len(fine_table),
        "columns": len(columns),
        "wall_seconds": round(seconds, 1),
        "snakemake_jobs": snakemake_jobs,
        "slurm_submissions": len(submissions),
        "group_submissions": sum(
            1
            for s in submissions
            if s.log.parent.name.startswith("group_") or s.log.parent.parent.name.startswith("group_")
        ),
        "column_seconds_max": max(c["s"] for c in columns),
        "column_seconds_median": sorted(c["s"] for c in columns)[len(columns) // 2],
        "column_cpu_seconds_total": round(sum(c["cpu_s"] for c in columns), 1),
        "column_max_rss_mb": max(c["max_rss_mb"] for c in columns),
        "unresolved_points": int((~fine_table["resolved"].astype(bool)).sum()),
        "answer_fine": answer(fine_table),
        "answer_coarse": answer(coarse_table),
        "reniced_jobs": reniced,
    }
    print(json.dumps(result, indent=1))
    if args.json:
        args.json.write_text(json.dumps(result, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
