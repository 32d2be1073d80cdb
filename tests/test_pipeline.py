"""End-to-end runs of the Snakemake workflow on a small configuration in a temporary directory."""

import shutil
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest
import yaml

REPOSITORY = Path(__file__).resolve().parents[1]
SNAKEMAKE = [sys.executable, "-m", "snakemake"]


def small_config() -> dict:
    """The shipped config with every sweep shrunk, so a run takes seconds."""
    config = yaml.safe_load((REPOSITORY / "config" / "config.yaml").read_text())
    config["fig02"].update(eps=[0.05, 0.5], y_points=21)
    config["fig03"].update(zeta_w_deg=[0.0, 6.0], y_points=21, inset_points=9)
    config["fig04a"]["points"] = 5
    config["fig04b"]["points"] = 5
    config["cross_sections"].update(y_points=21, z_points=11)
    config["depth_averaged_convergence"]["panels"] = [1, 2, 4]
    config["fig09"].update(series=[{"W_mm": 15.0, "zeta_deg": 26.0}], points=4)
    config["full_rheology"].update(
        levels=[1, 2, 4], regularisation_study=[1e-2, 1e-4], regularisation_study_level=2
    )
    config["fig10"]["y_points"] = config["fig11"]["y_points"] = 11
    return config


@pytest.fixture
def workdir(tmp_path):
    """A copy of the workflow, its config (shrunk) and data, outside the repository."""
    for name in ("Snakefile", "workflow", "config", "data", "src"):
        source = REPOSITORY / name
        target = tmp_path / name
        (shutil.copytree if source.is_dir() else shutil.copy)(source, target)
    (tmp_path / "config" / "config.yaml").write_text(yaml.safe_dump(small_config()))
    return tmp_path


def snakemake(workdir, *arguments):
    return subprocess.run(
        [*SNAKEMAKE, "--cores", "2", *arguments], cwd=workdir, capture_output=True, text=True
    )


@pytest.mark.pipeline
def test_full_run_builds_every_figure_and_the_uf_checks(workdir):
    run = snakemake(workdir)
    assert run.returncode == 0, run.stderr[-3000:]
    for figure in ("fig02", "fig03", "fig04", "fig05", "fig06", "fig07", "fig08", "fig09", "fig10", "fig11"):
        for extension in ("pdf", "png"):
            assert (workdir / "results" / "figures" / f"{figure}.{extension}").stat().st_size > 1000
    checks = pd.read_csv(workdir / "results" / "tables" / "uf_checks.csv")
    assert sorted(zip(checks["case"], checks["theory"])) == [
        ("narrow_no_slip", "depth-averaged"), ("narrow_no_slip", "full"),
        ("wide_slip", "depth-averaged"), ("wide_slip", "full"),
    ]
    assert set(checks["status"]) <= {"agree", "differs"}
    assert all((workdir / "logs" / "tables").glob("*.log"))
    again = snakemake(workdir, "--dry-run")
    assert "Nothing to be done" in again.stdout + again.stderr


@pytest.mark.pipeline
def test_one_figure_target_builds_only_what_it_needs(workdir):
    run = snakemake(workdir, "--dry-run", "results/figures/fig03.pdf")
    assert run.returncode == 0, run.stderr
    names = {line.split()[1].rstrip(":") for line in run.stdout.splitlines() if line.startswith("rule ")}
    assert names == {"fig03_profiles", "figure"}


@pytest.mark.parametrize(
    ("change", "named"),
    [
        pytest.param(lambda c: c.update(fig99={}), "fig99", id="unknown-section"),
        pytest.param(lambda c: c["fig03"].update(eps="wide"), "wide", id="wrong-type"),
        pytest.param(lambda c: c["fig03"].update(zeta_w_deg=[95.0]), "95.0", id="angle-out-of-range"),
        pytest.param(lambda c: c["material"].update(bta=0.1), "bta", id="misspelled-material"),
    ],
)
def test_invalid_config_fails_before_any_job_naming_the_key(workdir, change, named):
    config = small_config()
    change(config)
    (workdir / "config" / "config.yaml").write_text(yaml.safe_dump(config))
    run = snakemake(workdir)
    assert run.returncode != 0
    assert named in run.stderr
    assert not (workdir / "results").exists()


def test_workflow_is_lint_clean_and_formatted():
    lint = subprocess.run([*SNAKEMAKE, "--lint"], cwd=REPOSITORY, capture_output=True, text=True)
    assert lint.returncode == 0, lint.stdout + lint.stderr
    formatted = subprocess.run(
        [sys.executable, "-m", "snakefmt", "--check", "Snakefile", "workflow"],
        cwd=REPOSITORY, capture_output=True, text=True,
    )
    assert formatted.returncode == 0, formatted.stderr


MASS_FLUX_ROWS = "W_mm,zeta_deg,h0_mm,M_kg_s,M_err_kg_s\n50,27,3.0,0.02,0.001\n50,27,5.0,0.07,0.002\n"


@pytest.mark.pipeline
def test_a_measured_file_adds_points_theory_and_misfit(workdir):
    assert snakemake(workdir, "results/tables/experiment_misfit.csv").returncode == 0
    empty = pd.read_csv(workdir / "results" / "tables" / "experiment_misfit.csv")
    assert empty.empty
    (workdir / "data" / "experiments" / "mass_flux.csv").write_text(MASS_FLUX_ROWS)
    run = snakemake(workdir, "results/tables/experiment_misfit.csv", "results/figures/fig09.pdf")
    assert run.returncode == 0, run.stderr[-3000:]
    misfit = pd.read_csv(workdir / "results" / "tables" / "experiment_misfit.csv")
    assert misfit[["quantity", "W_mm", "zeta_deg", "points"]].values.tolist() == [["mass_flux", 50.0, 27.0, 2]]
    assert misfit["rms_rel_misfit_viscous"].iloc[0] > 0
    flux = pd.read_csv(workdir / "results" / "tables" / "fig09_mass_flux.csv")
    assert ((flux["W_mm"] == 50.0) & (flux["zeta_deg"] == 27.0)).any()  # theory for the measured series


@pytest.mark.pipeline
def test_a_malformed_measured_file_stops_the_pipeline_naming_row_and_column(workdir):
    bad = MASS_FLUX_ROWS.replace("5.0,0.07", "-5.0,0.07")
    (workdir / "data" / "experiments" / "mass_flux.csv").write_text(bad)
    run = snakemake(workdir, "results/tables/experiment_misfit.csv")
    assert run.returncode != 0
    log = (workdir / "logs" / "tables" / "measurements.log").read_text()
    assert "mass_flux.csv: data row 2" in log and "'h0_mm'" in log
    assert not (workdir / "results" / "tables" / "measured_mass_flux.csv").exists()
