"""Provenance of the artefacts: the commit, the package versions, the parameters and wall times."""

import json
import subprocess
from importlib import metadata
from pathlib import Path

import pandas as pd

PACKAGES = ("chuteflow", "numpy", "scipy", "pandas", "matplotlib", "scikit-fem", "snakemake")
"""Distributions whose versions are recorded."""


def git_commit(directory: str | Path = ".") -> str:
    """The commit checked out in ``directory`` (``+dirty`` if it has changes), or ``"unknown"``."""
    try:
        commit = subprocess.run(
            ["git", "rev-parse", "--short=12", "HEAD"], cwd=directory, capture_output=True, text=True, check=True
        ).stdout.strip()
        status = subprocess.run(
            ["git", "status", "--porcelain", "--untracked-files=no"],
            cwd=directory, capture_output=True, text=True, check=True,
        ).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown"
    return commit + ("+dirty" if status else "")


def package_versions() -> dict[str, str]:
    """The installed version of each of :data:`PACKAGES`."""
    versions = {}
    for name in PACKAGES:
        try:
            versions[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            versions[name] = "not installed"
    return versions


def wall_seconds(benchmark_tsv: str | Path) -> float:
    """The wall time [s] that Snakemake's ``benchmark:`` file of a job recorded."""
    return float(pd.read_csv(benchmark_tsv, sep="\t")["s"].iloc[0])


def manifest(jobs: list[dict], directory: str | Path = ".") -> dict:
    """The manifest: commit and versions, then per artefact its rule, parameters and wall time.

    ``jobs`` holds one dict per job with ``rule``, ``outputs`` (paths), ``settings`` (the config
    values the job used) and ``benchmark`` (its benchmark file).
    """
    artefacts = {}
    for job in jobs:
        seconds = wall_seconds(job["benchmark"])
        for output in job["outputs"]:
            artefacts[output] = {"rule": job["rule"], "config": job["settings"], "wall_seconds": seconds}
    return {
        "git_commit": git_commit(directory),
        "packages": package_versions(),
        "artefacts": dict(sorted(artefacts.items())),
    }


def write_manifest(path: str | Path, jobs: list[dict]) -> None:
    """Write :func:`manifest` as indented JSON."""
    Path(path).write_text(json.dumps(manifest(jobs), indent=2, sort_keys=False) + "\n")
