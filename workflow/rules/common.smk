import subprocess
from pathlib import Path

from snakemake.utils import validate

validate(config, schema="../schemas/config.schema.yaml")

TABLES = "results/tables"
FIGURES = "results/figures"


def git_commit():
    """The commit being built, or 'unknown' outside a git checkout."""
    try:
        return subprocess.run(
            ["git", "rev-parse", "--short", "HEAD"],
            capture_output=True,
            text=True,
            check=True,
        ).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def measured_files(wildcards):
    """The measured-data files of the config that exist: {"mass_flux": path, ...}."""
    files = {
        name: config["experiments"][name] for name in ("mass_flux", "surface_velocity")
    }
    return {name: path for name, path in files.items() if Path(path).is_file()}


def figure_tables(wildcards):
    """The named tables that figure `wildcards.figure` is drawn from."""
    return FIGURE_TABLES[wildcards.figure]


def all_outputs():
    """Every figure (PDF and PNG) and the summary tables."""
    figures = expand(
        f"{FIGURES}/{{figure}}.{{ext}}",
        figure=sorted(FIGURE_TABLES),
        ext=["pdf", "png"],
    )
    return figures + SUMMARY_TABLES
