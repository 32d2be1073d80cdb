"""Provenance of the artefacts: code hashes, package versions, parameters and wall times.

What the manifest records, exactly:

* per artefact, the rule of the job that made it, the config values it used, its wall time
  (from the job's ``benchmark:`` file), and ``code_sha256``: the SHA-256 of the job's code, that
  is of its script and of every package source its job imports (the code inputs the workflow
  derives from the import graph), with the hash of each file in ``code_files``.  Snakemake
  re-runs a job whenever one of these files changes, so when the manifest is written (after
  every job is up to date) these are the contents the jobs ran;
* ``git_commit``: the commit checked out when the manifest was written (``+dirty`` when
  tracked files differ from it); jobs of earlier runs may have run at other commits, with the
  same code hashes;
* the versions of the installed packages when the manifest was written.
"""

import csv
import hashlib
import json
import subprocess
from importlib import metadata
from pathlib import Path

VERSION = "0.1.0"
"""The version of chuteflow, recorded in its runs' files and printed by ``chuteflow --version``;
``pyproject.toml`` reads the distribution's from here (reading the installed package's metadata
instead cost 0.6 ms, a sixth of a 200-cell dam break's run)."""

PACKAGES = ("chuteflow", "numpy", "scipy", "pandas", "matplotlib", "xarray", "snakemake")
"""Distributions whose versions are recorded."""


def git_commit(directory: str | Path = ".") -> str:
    """The commit checked out in ``directory`` (``+dirty`` if it has changes), or ``"unknown"``."""
    try:
        commit = subprocess.run(
            ["git", "rev-parse", "--short=12", "HEAD"], cwd=directory, capture_output=True, text=True, check=True
        ).stdout.strip()
        status = subprocess.run(
            ["git", "status", "--porcelain", "--untracked-files=no"],
            cwd=directory,
            capture_output=True,
            text=True,
            check=True,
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


def file_sha256(path: str | Path) -> str:
    """The SHA-256 of the bytes of the file at ``path``, as hex."""
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def code_hash(paths) -> tuple[str, dict[str, str]]:
    """(SHA-256 over the files ``paths``, {path: SHA-256 of that file}), independent of their order."""
    files = {str(path): file_sha256(path) for path in sorted(set(map(str, paths)))}
    combined = hashlib.sha256("".join(f"{p}\0{h}\n" for p, h in files.items()).encode()).hexdigest()
    return combined, files


def wall_seconds(benchmark_tsv: str | Path) -> float:
    """The wall time [s] that Snakemake's ``benchmark:`` file of a job recorded."""
    with Path(benchmark_tsv).open(newline="") as handle:
        return float(next(csv.DictReader(handle, delimiter="\t"))["s"])


def manifest(jobs: list[dict], directory: str | Path = ".") -> dict:
    """The manifest: commit and versions, then per artefact its rule, parameters and wall time.

    ``jobs`` holds one dict per job with ``rule``, ``outputs`` (paths), ``settings`` (the config
    values the job used), ``code`` (its script and package sources) and ``benchmark`` (its
    benchmark file).  See the module docstring for what each entry means.
    """
    artefacts = {}
    for job in jobs:
        seconds = wall_seconds(job["benchmark"])
        combined, files = code_hash(job["code"])
        for output in job["outputs"]:
            artefacts[output] = {
                "rule": job["rule"],
                "config": job["settings"],
                "wall_seconds": seconds,
                "code_sha256": combined,
                "code_files": files,
            }
    return {
        "git_commit": git_commit(directory),
        "packages": package_versions(),
        "artefacts": dict(sorted(artefacts.items())),
    }


def write_manifest(path: str | Path, jobs: list[dict]) -> None:
    """Write :func:`manifest` as indented JSON."""
    Path(path).write_text(json.dumps(manifest(jobs), indent=2, sort_keys=False) + "\n")
