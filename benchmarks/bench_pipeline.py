"""Wall time of cold ``snakemake -j2`` runs of the pipeline, by part (a benchmark, not a test).

    .venv/bin/python benchmarks/bench_pipeline.py

Each part is built from clean in its own temporary copy of the workflow: the depth-averaged
figures (2–5) with their tables, the full-rheology tables (per-channel solves and Figures 6–8,
10–11 tables), and everything. Per-job wall times are in ``logs/benchmarks/`` of a normal run.
"""

import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPOSITORY = Path(__file__).resolve().parents[1]
PARTS = {
    "depth-averaged (Figures 2-5, uf checks, convergence)": [
        *(f"results/figures/fig0{n}.pdf" for n in range(2, 6)),
        "results/tables/depth_averaged_convergence.csv",
    ],
    "full rheology (Figures 6-8, 10-11 tables, convergence)": [
        "results/tables/fig06_fields.csv", "results/tables/fig07_depth_averaged.csv",
        "results/tables/fig08_width_averaged.csv", "results/tables/fig10_surface_velocity.csv",
        "results/tables/fig11_surface_velocity.csv", "results/tables/full_rheology_convergence.csv",
    ],
    "everything": [],
}


def cold_run_seconds(targets: list[str]) -> float:
    """Seconds of ``snakemake -j2 targets`` in a fresh copy of the workflow."""
    with tempfile.TemporaryDirectory() as scratch:
        for name in ("workflow", "config", "data", "src"):
            source = REPOSITORY / name
            (shutil.copytree if source.is_dir() else shutil.copy)(source, Path(scratch) / name)
        start = time.perf_counter()
        subprocess.run([sys.executable, "-m", "snakemake", "-j2", *targets], cwd=scratch, check=True,
                       capture_output=True)
        return time.perf_counter() - start


def main() -> None:
    print(f"machine: {os.cpu_count()} cores")
    for part, targets in PARTS.items():
        print(f"cold snakemake -j2, {part}: {cold_run_seconds(targets):.1f} s")


if __name__ == "__main__":
    main()
