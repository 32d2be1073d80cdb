"""End-to-end runs of the Snakemake workflow on a small configuration in temporary directories."""

import os
import re
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import pytest
import yaml

from chuteflow.reference import tolerance_for

REPOSITORY = Path(__file__).resolve().parents[1]
SNAKEMAKE = [sys.executable, "-m", "snakemake"]
FIGURES = ("fig02", "fig03", "fig04", "fig05", "fig06", "fig07", "fig08", "fig09", "fig10", "fig11", "x6")

pytestmark = pytest.mark.pipeline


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
        levels=[1, 2, 4], regularisation_study=[1e-3, 1e-4, 1e-5], regularisation_study_level=2
    )
    config["fig10"]["y_points"] = config["fig11"]["y_points"] = 11
    config["validity_map"].update(
        walls=["no-slip"], zeta_deg=[26.0, 28.0], eps_min=0.1, eps_max=1.0, eps_per_decade=1,
        levels=[1, 2, 4], y_points=11,
    )
    return config


def make_workdir(path: Path, config: dict) -> Path:
    """A copy of the workflow, package sources, config and data, outside the repository."""
    for name in ("Snakefile", "workflow", "config", "data", "src"):
        source = REPOSITORY / name
        (shutil.copytree if source.is_dir() else shutil.copy)(source, path / name)
    (path / "config" / "config.yaml").write_text(yaml.safe_dump(config))
    return path


def snakemake(workdir, *arguments):
    return subprocess.run([*SNAKEMAKE, "--cores", "2", *arguments], cwd=workdir, capture_output=True, text=True)


def planned_rules(workdir, *targets) -> set[str]:
    """The rules a dry run would execute."""
    run = snakemake(workdir, "--dry-run", *targets)
    assert run.returncode == 0, run.stderr
    return {line.split()[1].rstrip(":") for line in run.stdout.splitlines() if line.startswith(("rule ", "localrule "))}


@pytest.fixture(scope="module")
def completed(tmp_path_factory):
    """A workdir after a complete cold run, and the seconds it took."""
    workdir = make_workdir(tmp_path_factory.mktemp("complete"), small_config())
    start = time.perf_counter()
    run = snakemake(workdir)
    assert run.returncode == 0, run.stderr[-3000:]
    return workdir, time.perf_counter() - start


@pytest.fixture
def workdir(tmp_path):
    return make_workdir(tmp_path, small_config())


def test_a_cold_run_builds_every_figure_table_and_the_manifest(completed):
    workdir, _ = completed
    for figure in FIGURES:
        for extension in ("pdf", "png"):
            assert (workdir / "results" / "figures" / f"{figure}.{extension}").stat().st_size > 1000
    checks = pd.read_csv(workdir / "results" / "tables" / "uf_checks.csv")
    assert sorted(zip(checks["case"], checks["theory"])) == [
        ("narrow_no_slip", "depth-averaged"), ("narrow_no_slip", "full"),
        ("wide_slip", "depth-averaged"), ("wide_slip", "full"),
    ]
    assert set(checks["status"]) <= {"agree", "differs"}
    manifest = yaml.safe_load((workdir / "results" / "manifest.json").read_text())
    entry = manifest["artefacts"]["results/tables/fig02_profiles.csv"]
    assert entry["config"]["settings"]["eps"] == [0.05, 0.5]
    assert entry["wall_seconds"] > 0
    assert set(manifest["packages"]) >= {"numpy", "scipy", "scikit-fem", "snakemake"}
    assert all(f"results/figures/{f}.png" in manifest["artefacts"] for f in FIGURES)


def test_a_no_op_run_does_nothing_in_seconds(completed):
    workdir, _ = completed
    start = time.perf_counter()
    run = snakemake(workdir)
    assert run.returncode == 0
    assert "Nothing to be done" in run.stdout + run.stderr
    assert time.perf_counter() - start < 20


def test_editing_code_reruns_only_what_depends_on_it(completed):
    """Snakemake compares checksums, so an edit (not a touch) is what triggers a re-run."""
    workdir, _ = completed
    sources = workdir / "src" / "chuteflow"

    def planned_after_editing(name):
        original = (sources / name).read_text()
        (sources / name).write_text(original + "\n# an edit\n")
        try:
            return planned_rules(workdir)
        finally:
            (sources / name).write_text(original)

    assert planned_after_editing("figures.py") == {"figure", "manifest", "all"}
    planned = planned_after_editing("depth_averaged.py")
    assert {"fig02_profiles", "fig05_cross_sections", "fig07_depth_averaged", "uf_checks", "figure"} <= planned
    assert "full_rheology_case" not in planned  # the full solves do not use the depth-averaged solver
    planned = planned_after_editing("full_rheology_fem.py")
    assert "full_rheology_case" in planned and "fig02_profiles" not in planned
    assert planned_rules(workdir) == set()


def test_two_cold_runs_give_identical_tables_and_figures(completed, tmp_path):
    """Every table entry is the same to the last digit, except the wall times (``seconds``)."""
    first, _ = completed
    second = make_workdir(tmp_path, small_config())
    run = snakemake(second)
    assert run.returncode == 0, run.stderr[-3000:]
    for table in (first / "results" / "tables").glob("*.csv"):
        a, b = pd.read_csv(table), pd.read_csv(second / "results" / "tables" / table.name)
        timings = [c for c in a.columns if tolerance_for(c).absolute is None and "seconds" in c]
        pd.testing.assert_frame_equal(a.drop(columns=timings), b.drop(columns=timings), check_exact=True)
    for figure in FIGURES:
        for extension in ("png", "pdf"):
            name = f"{figure}.{extension}"
            assert (first / "results" / "figures" / name).read_bytes() == (
                second / "results" / "figures" / name
            ).read_bytes(), name


def test_one_figure_target_builds_only_what_it_needs(workdir):
    assert planned_rules(workdir, "results/figures/fig03.pdf") == {"fig03_profiles", "figure"}
    assert planned_rules(workdir, "results/figures/fig07.pdf") == {
        "full_rheology_case", "fig07_depth_averaged", "figure"
    }


def test_a_killed_solve_leaves_nothing_a_rerun_accepts(workdir):
    config = small_config()
    config["full_rheology"].update(levels=[4, 8, 16])  # seconds long, so it can be killed mid-solve
    (workdir / "config" / "config.yaml").write_text(yaml.safe_dump(config))
    target = "results/cases/narrow_no_slip/summary.csv"
    process = subprocess.Popen([*SNAKEMAKE, "--cores", "1", target], cwd=workdir, start_new_session=True,
                               stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    log = workdir / "logs" / "cases" / "narrow_no_slip.log"
    deadline = time.monotonic() + 60
    while not log.exists() and time.monotonic() < deadline:
        time.sleep(0.1)
    time.sleep(1.0)
    assert process.poll() is None, "the solve finished before it could be killed"
    os.killpg(process.pid, signal.SIGKILL)
    process.wait()
    case_dir = workdir / "results" / "cases" / "narrow_no_slip"
    assert not any(case_dir.glob("*.csv")) if case_dir.exists() else True
    assert "full_rheology_case" in planned_rules(workdir, target)
    assert snakemake(workdir, "--unlock").returncode == 0  # a hard kill leaves the lock behind
    rerun = snakemake(workdir, target)
    assert rerun.returncode == 0, rerun.stderr[-3000:]
    summary = pd.read_csv(workdir / target)
    assert summary["u_f"].iloc[0] == pytest.approx(0.7578, abs=5e-4)


@pytest.mark.parametrize(
    ("change", "named"),
    [
        pytest.param(lambda c: c.update(fig99={}), "fig99", id="unknown-section"),
        pytest.param(lambda c: c["fig03"].update(eps="wide"), "wide", id="wrong-type"),
        pytest.param(lambda c: c["fig03"].update(zeta_w_deg=[95.0]), "95.0", id="angle-out-of-range"),
        pytest.param(lambda c: c["material"].update(bta=0.1), "bta", id="misspelled-material"),
        pytest.param(lambda c: c["fig03"].update(zeta_deg=30.0), "config key fig03.zeta_deg: zeta_deg = 30",
                     id="ill-posed-slope"),
        pytest.param(lambda c: c["fig09"]["series"][0].update(zeta_deg=18.0), "fig09.series[0].zeta_deg",
                     id="ill-posed-series-slope"),
        pytest.param(lambda c: c["material"].update(solid_fraction=1.5), "config key material: solid_fraction",
                     id="material-out-of-range"),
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


MASS_FLUX_ROWS = "W_mm,zeta_deg,h0_mm,M_kg_s,M_err_kg_s\n50,27,3.0,0.02,0.001\n50,27,5.0,0.07,0.002\n"


def test_a_measured_file_adds_points_theory_and_misfit(completed, tmp_path):
    workdir = tmp_path / "copy"
    shutil.copytree(completed[0], workdir)
    empty = pd.read_csv(workdir / "results" / "tables" / "experiment_misfit.csv")
    assert empty.empty
    (workdir / "data" / "experiments" / "mass_flux.csv").write_text(MASS_FLUX_ROWS)
    run = snakemake(workdir)
    assert run.returncode == 0, run.stderr[-3000:]
    misfit = pd.read_csv(workdir / "results" / "tables" / "experiment_misfit.csv")
    assert misfit[["quantity", "W_mm", "zeta_deg", "points"]].values.tolist() == [["mass_flux", 50.0, 27.0, 2]]
    assert misfit["rms_rel_misfit_viscous"].iloc[0] > 0
    flux = pd.read_csv(workdir / "results" / "tables" / "fig09_mass_flux.csv")
    assert ((flux["W_mm"] == 50.0) & (flux["zeta_deg"] == 27.0)).any()  # theory for the measured series


def test_a_malformed_measured_file_stops_the_pipeline_naming_row_and_column(workdir):
    bad = MASS_FLUX_ROWS.replace("5.0,0.07", "-5.0,0.07")
    (workdir / "data" / "experiments" / "mass_flux.csv").write_text(bad)
    run = snakemake(workdir, "results/tables/experiment_misfit.csv")
    assert run.returncode != 0
    log = (workdir / "logs" / "tables" / "measurements.log").read_text()
    assert "mass_flux.csv: data row 2" in log and "'h0_mm'" in log
    assert not (workdir / "results" / "tables" / "measured_mass_flux.csv").exists()


def test_the_report_builds_with_every_figure_captioned(completed):
    workdir, _ = completed
    run = snakemake(workdir, "--report", "results/report.html")
    assert run.returncode == 0, run.stderr[-3000:]
    html = (workdir / "results" / "report.html").read_text()
    for number in range(2, 12):
        assert f"Paper Figure {number}." in html
    assert "Beyond the paper, Figure X6." in html


def test_the_slurm_profile_plans_every_job_with_its_resources(workdir):
    run = subprocess.run(
        [*SNAKEMAKE, "--profile", "workflow/profiles/slurm", "--dry-run"],
        cwd=workdir, capture_output=True, text=True,
    )
    assert run.returncode == 0, run.stderr[-3000:]
    assert "full_rheology_case                   4" in run.stdout
    assert "mem_mb=8000" in run.stdout


def test_the_slurm_profile_plans_the_fine_validity_map(workdir):
    """config/validity_fine.yaml: 20 slopes x 2 wall types, and the paper's ζ_w = 7° channel."""
    run = subprocess.run(
        [*SNAKEMAKE, "--profile", "workflow/profiles/slurm", "--configfile", "config/validity_fine.yaml",
         "--dry-run", "results/tables/x6_validity_map.csv"],
        cwd=workdir, capture_output=True, text=True,
    )
    assert run.returncode == 0, run.stderr[-3000:]
    assert re.search(r"^validity_column +41$", run.stdout, re.MULTILINE), run.stdout[-2000:]
    for wall, zeta in (("no-slip", "19.0"), ("5.0", "28.5"), ("7.0", "26.0")):
        assert f"results/validity/wall~{wall}/zeta~{zeta}.csv" in run.stdout


def test_workflow_is_lint_clean_and_formatted():
    lint = subprocess.run([*SNAKEMAKE, "--lint"], cwd=REPOSITORY, capture_output=True, text=True)
    assert lint.returncode == 0, lint.stdout + lint.stderr
    formatted = subprocess.run(
        [sys.executable, "-m", "snakefmt", "--check", "Snakefile", "workflow"],
        cwd=REPOSITORY, capture_output=True, text=True,
    )
    assert formatted.returncode == 0, formatted.stderr
