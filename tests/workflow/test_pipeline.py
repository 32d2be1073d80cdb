"""End-to-end runs of the Snakemake workflow on a small configuration in temporary directories."""

import contextlib
import json
import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

import matplotlib.image
import numpy as np
import pandas as pd
import pytest
import yaml

from chuteflow.pipeline.figures import draw_figure
from chuteflow.reproducibility.reference import tolerance_for
from workflow_runs import (
    FIGURES,
    REPOSITORY,
    SNAKEMAKE,
    make_workdir,
    parsed_workflow,
    planned,
    planned_jobs,
    small_config,
    snakemake,
    workflow_dag,
)


def tables_of(manifest: dict, figure: str) -> dict[str, str]:
    """The tables figure ``figure`` was drawn from, as the manifest records them."""
    return manifest["artefacts"][f"results/figures/{figure}.png"]["config"]["tables"]


@pytest.fixture
def workdir(tmp_path):
    return make_workdir(tmp_path / "workdir", small_config())


def test_a_cold_run_builds_every_figure_table_and_the_manifest(completed):
    workdir, _ = completed
    manifest = yaml.safe_load((workdir / "results" / "manifest.json").read_text())
    for figure in FIGURES:
        assert (workdir / "results" / "figures" / f"{figure}.pdf").read_bytes()[:5] == b"%PDF-", figure
        image = matplotlib.image.imread(workdir / "results" / "figures" / f"{figure}.png")
        assert image.ndim == 3 and image.std() > 0, figure  # a picture, not a blank canvas
        tables = tables_of(manifest, figure)
        assert tables and all((workdir / path).is_file() for path in tables.values()), figure
    fig07 = draw_figure("fig07", {key: str(workdir / path) for key, path in tables_of(manifest, "fig07").items()})
    profiles = pd.read_csv(workdir / tables_of(manifest, "fig07")["profiles"])
    lines = fig07.axes[0].get_lines()
    for line, (_, group) in zip(lines, profiles.groupby(["case", "theory"], sort=False), strict=True):
        np.testing.assert_array_equal(line.get_xydata(), group[["y_hat", "u_hat"]].to_numpy())
    checks = pd.read_csv(workdir / "results" / "tables" / "uf_checks.csv")
    assert sorted(zip(checks["case"], checks["theory"])) == [
        ("narrow_no_slip", "depth-averaged"),
        ("narrow_no_slip", "full"),
        ("wide_slip", "depth-averaged"),
        ("wide_slip", "full"),
    ]
    assert checks["rounds_to_paper"].dtype == bool
    # The depth-averaged values do not depend on the small config's coarse meshes: 0.982474
    # is one unit off the paper's 0.983, 0.811186 rounds to 0.811 (README).
    depth_averaged = checks[checks["theory"] == "depth-averaged"].set_index("case")["status"].to_dict()
    assert depth_averaged == {"wide_slip": "last digit", "narrow_no_slip": "agree"}
    for row in checks.itertuples():
        unit = 10.0 ** -len(str(row.paper).split(".")[1])
        expected = "agree" if row.rounds_to_paper else "last digit" if row.abs_diff <= unit else "differs"
        assert row.status == expected, row
    entry = manifest["artefacts"]["results/tables/fig02_profiles.csv"]
    assert entry["config"]["settings"]["eps"] == [0.05, 0.5]
    assert entry["wall_seconds"] > 0
    assert "src/chuteflow/steady/depth_averaged.py" in entry["code_files"]
    assert "src/chuteflow/steady/full_rheology/__init__.py" not in entry["code_files"]
    assert len(entry["code_sha256"]) == 64
    assert set(manifest["packages"]) >= {"numpy", "scipy", "xarray", "snakemake"}


def test_a_cold_run_builds_the_tables_fields_and_animation_beyond_the_paper(completed):
    """Figures X1–X4: their tables with the columns the README names, netCDF runs and the GIF."""
    workdir, _ = completed
    tables = workdir / "results" / "tables"
    fed = pd.read_csv(tables / "x2_fed_chute.csv")
    assert {
        "W_mm",
        "slope_deg",
        "zeta_w_deg",
        "M_kg_s",
        "h_inf_mm",
        "h_inf_error_mm",
        "development_length_m",
        "h0_theory_mm",
        "difference_mm",
    } <= set(fed.columns)
    assert (fed["h_inf_error_mm"] > 0).all() and fed["agrees_within_error"].dtype == bool
    growth = pd.read_csv(tables / "x3_growth_rates.csv")
    assert {"slope_deg", "h0_mm", "wavelength_m", "viscous", "sigma_measured_s", "sigma_theory_s"} <= set(
        growth.columns
    )
    assert sorted(growth["viscous"].unique()) == [False, True]
    relaxation = pd.read_csv(tables / "x1_relaxation.csv")
    assert sorted(relaxation["case"]) == ["w100_coulomb", "w100_no_slip"]
    assert (relaxation["efolding_time_s"] > 0).all()
    assert sorted(pd.read_csv(tables / "x4_front_speeds.csv")["case"]) == [
        "inviscid_coulomb",
        "viscous_coulomb",
        "viscous_no_slip",
    ]
    animation = workdir / "results" / "figures" / "x4.gif"
    assert animation.read_bytes()[:6] == b"GIF89a"
    manifest = yaml.safe_load((workdir / "results" / "manifest.json").read_text())
    run = manifest["artefacts"]["results/unsteady/x2/w100_m1_fine.nc"]
    assert run["config"]["settings"]["w100_m1"]["M_kg_s"] == 0.14
    assert "src/chuteflow/unsteady/solver.py" in run["code_files"]
    assert "results/figures/x4.gif" in manifest["artefacts"]


def test_a_cold_run_builds_the_x5_tables_one_row_per_pair_and_fit(completed):
    """Figure X5: a row per configured pair and fit, the discrepancy with its error estimate,
    its profiles on both channels and the constant sweep.
    """
    workdir, _ = completed
    tables = workdir / "results" / "tables"
    settings = small_config()["x5"]
    cases = pd.read_csv(tables / "x5_wall_law.csv")
    assert cases["fitted"].tolist() == ["none"] * len(settings["pairs"]) + [f["walls"] for f in settings["fits"]]
    assert cases["case"].iloc[: len(settings["pairs"])].tolist() == [p["name"] for p in settings["pairs"]]
    assert (cases["discrepancy"] >= 0).all() and (cases["discrepancy_error"] > 0).all()
    assert {"discrepancy_fig10", "discrepancy_fig11", "at_bounds", "level"} <= set(cases.columns)
    profiles = pd.read_csv(tables / "x5_profiles.csv")
    assert sorted(profiles["channel"].unique()) == ["fig10", "fig11"]
    assert len(profiles) == len(cases) * 2 * settings["y_points"]
    assert len(pd.read_csv(tables / "x5_sweep.csv")) == settings["constant_sweep"]["points"]


def test_a_no_op_run_does_nothing_in_seconds(completed_copy):
    workdir = completed_copy
    start = time.perf_counter()
    run = snakemake(workdir)
    assert run.returncode == 0
    assert "Nothing to be done" in run.stdout + run.stderr
    assert time.perf_counter() - start < 20


def test_two_cold_runs_give_identical_tables_and_figures(completed, tmp_path):
    """Every table entry is the same to the last digit, except the wall times, and figures byte for byte.

    The second cold run builds Figure 7 with all its tables: the full-rheology solves, the
    depth-averaged comparison and a figure in both formats; the first run built everything.
    """
    first, _ = completed
    second = make_workdir(tmp_path / "second", small_config())
    targets = [f"results/figures/fig07.{extension}" for extension in ("png", "pdf")]
    run = snakemake(second, *targets)
    assert run.returncode == 0, run.stdout[-3000:]
    tables = sorted((second / "results").rglob("*.csv"))
    assert len(tables) >= 15
    for table in tables:
        a, b = pd.read_csv(first / table.relative_to(second)), pd.read_csv(table)
        timings = [c for c in a.columns if tolerance_for(c).absolute is None and "seconds" in c]
        pd.testing.assert_frame_equal(a.drop(columns=timings), b.drop(columns=timings), check_exact=True)
    for target in targets:
        assert (first / target).read_bytes() == (second / target).read_bytes(), target


def test_one_figure_target_builds_only_what_it_needs(workdir):
    assert planned_jobs(workdir, "results/figures/fig03.pdf") == {"fig03_profiles": 1, "figure": 1}
    assert planned(workflow_dag(workdir, ["results/figures/fig07.pdf"])) == {
        "full_rheology_case": 2,
        "fig07_depth_averaged": 1,
        "figure": 1,
    }


def test_a_killed_solve_leaves_nothing_a_rerun_accepts(workdir):
    """Killed with SIGKILL as soon as the job has started (its log exists; imports alone take longer)."""
    small = small_config()
    config = small_config()
    config["full_rheology"].update(levels=[4, 8, 16])
    (workdir / "config" / "config.yaml").write_text(yaml.safe_dump(config))
    target = "results/cases/narrow_no_slip/summary.csv"
    process = subprocess.Popen(
        [*SNAKEMAKE, "--cores", "1", target],
        cwd=workdir,
        start_new_session=True,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    log = workdir / "logs" / "cases" / "narrow_no_slip.log"
    deadline = time.monotonic() + 60
    while not log.exists() and time.monotonic() < deadline:
        time.sleep(0.02)
    assert process.poll() is None, "the solve finished before it could be killed"
    os.killpg(process.pid, signal.SIGKILL)
    process.wait()
    case_dir = workdir / "results" / "cases" / "narrow_no_slip"
    assert case_dir.is_dir(), "Snakemake makes the output folder before the job starts"
    assert not any(case_dir.glob("*.csv")), "a killed solve left a partial table"
    assert "full_rheology_case" in planned(workflow_dag(workdir, [target]))
    assert snakemake(workdir, "--unlock").returncode == 0  # a hard kill leaves the lock behind
    (workdir / "config" / "config.yaml").write_text(yaml.safe_dump(small))  # a quicker re-run
    rerun = snakemake(workdir, target)
    assert rerun.returncode == 0, rerun.stdout[-3000:]
    summary = pd.read_csv(workdir / target)
    assert summary["u_f"].iloc[0] == pytest.approx(0.7578, abs=5e-4)


@pytest.mark.parametrize(
    ("change", "named"),
    [
        pytest.param(lambda c: c.update(fig99={}), "fig99", id="unknown-section"),
        pytest.param(lambda c: c["fig03"].update(eps="wide"), "wide", id="wrong-type"),
        pytest.param(lambda c: c["fig03"].update(zeta_w_deg=[95.0]), "95.0", id="angle-out-of-range"),
        pytest.param(lambda c: c["material"].update(bta=0.1), "bta", id="misspelled-material"),
        pytest.param(
            lambda c: c["fig03"].update(slope_deg=30.0),
            "config key fig03.slope_deg: slope_deg = 30",
            id="ill-posed-slope",
        ),
        pytest.param(
            lambda c: c["fig09"]["series"][0].update(slope_deg=18.0),
            "fig09.series[0].slope_deg",
            id="ill-posed-series-slope",
        ),
        pytest.param(
            lambda c: c["material"].update(solid_fraction=1.5),
            "config key material: solid_fraction",
            id="material-out-of-range",
        ),
    ],
)
def test_invalid_config_fails_when_the_workflow_is_parsed_naming_the_key(workdir, change, named):
    """The workflow is parsed in-process here; the console of a real run is checked below."""
    config = small_config()
    change(config)
    (workdir / "config" / "config.yaml").write_text(yaml.safe_dump(config))
    with contextlib.chdir(workdir), pytest.raises(Exception, match=re.escape(named)):
        parsed_workflow(workdir)


def test_an_invalid_config_stops_a_run_before_any_job_naming_the_key(workdir):
    config = small_config()
    config["fig03"]["slope_deg"] = 30.0
    (workdir / "config" / "config.yaml").write_text(yaml.safe_dump(config))
    run = snakemake(workdir)
    assert run.returncode != 0
    assert "config key fig03.slope_deg: slope_deg = 30" in run.stdout + run.stderr
    assert not (workdir / "results").exists()


MASS_FLUX_ROWS = "W_mm,slope_deg,h0_mm,M_kg_s,M_err_kg_s\n50,27,3.0,0.02,0.001\n50,27,5.0,0.07,0.002\n"


def test_a_measured_file_adds_points_theory_and_misfit(completed_copy):
    workdir = completed_copy
    empty = pd.read_csv(workdir / "results" / "tables" / "experiment_misfit.csv")
    assert empty.empty
    empty_fit = pd.read_csv(workdir / "results" / "tables" / "experiment_fit.csv")
    assert empty_fit.empty and "ci_low" in empty_fit.columns
    (workdir / "data" / "experiments" / "mass_flux.csv").write_text(MASS_FLUX_ROWS)
    run = snakemake(
        workdir,
        "results/tables/experiment_misfit.csv",
        "results/tables/fig09_mass_flux.csv",
        "results/tables/experiment_fit.csv",
    )
    assert run.returncode == 0, run.stdout[-3000:]
    fit = pd.read_csv(workdir / "results" / "tables" / "experiment_fit.csv")
    assert fit[["theory", "model", "parameter", "points"]].values.tolist() == [
        ["depth-averaged", "constant", "zeta_w_deg", 2],
        ["full", "constant", "zeta_w_deg", 2],
    ]
    assert fit["resolution"].isna().tolist() == [True, False] and fit["resolution"].iloc[1] == 2
    assert np.isnan(fit["mesh_error"].iloc[0])  # the depth-averaged theory has no mesh
    misfit = pd.read_csv(workdir / "results" / "tables" / "experiment_misfit.csv")
    assert misfit[["quantity", "W_mm", "slope_deg", "points"]].values.tolist() == [["mass_flux", 50.0, 27.0, 2]]
    assert misfit["rms_rel_misfit_viscous"].iloc[0] > 0
    flux = pd.read_csv(workdir / "results" / "tables" / "fig09_mass_flux.csv")
    assert ((flux["W_mm"] == 50.0) & (flux["slope_deg"] == 27.0)).any()  # theory for the measured series


def test_a_malformed_measured_file_stops_every_run_naming_every_bad_cell(completed_copy):
    """Checked when the workflow is parsed: every run fails, the console lists every bad cell,
    no job runs, and the tables of the last good run stay; a fixed file runs again.
    """
    workdir = completed_copy
    bad = MASS_FLUX_ROWS.replace("5.0,0.07", "-5.0,0.07").replace("50,27,3.0", "50,35,3.0")
    (workdir / "data" / "experiments" / "mass_flux.csv").write_text(bad)
    for attempt in ("first", "second"):
        run = snakemake(workdir)
        assert run.returncode != 0, attempt
        console = run.stdout + run.stderr
        assert "mass_flux.csv: data row 1 (line 2), column 'slope_deg': value '35'" in console, attempt
        assert "mass_flux.csv: data row 2 (line 3), column 'h0_mm': value '-5.0'" in console, attempt
        assert "2 problem(s)" in console
    assert (workdir / "results" / "tables" / "measured_mass_flux.csv").exists()
    (workdir / "data" / "experiments" / "mass_flux.csv").write_text(MASS_FLUX_ROWS)
    assert "measurements" in planned(workflow_dag(workdir))


def test_a_run_started_through_the_console_script_finds_the_cold_run_up_to_date(completed_copy):
    """The cold run was made by ``python -m snakemake``; the console script ``snakemake`` (the
    README's command) runs Snakemake under ``python3``.  The jobs' commands name no
    interpreter (``adapter`` of workflow/rules/common.smk), so nothing is re-run: a job whose
    command text changed would be.
    """
    console_script = Path(sys.executable).with_name("snakemake")
    run = subprocess.run([str(console_script), "--dry-run"], cwd=completed_copy, capture_output=True, text=True)
    assert run.returncode == 0, run.stderr[-3000:]
    assert "Nothing to be done" in run.stdout + run.stderr, (run.stdout + run.stderr)[-3000:]


def test_a_failing_jobs_log_reaches_the_console(workdir):
    """The default profile sets show-failed-logs: the traceback is printed, not only the log's path."""
    builders = workdir / "src" / "chuteflow" / "pipeline" / "depth_averaged.py"
    header = "def fig02_profiles(settings, material, inputs):\n"
    builders.write_text(
        builders.read_text().replace(header, header + "    raise RuntimeError('a deliberate failure')\n")
    )
    run = snakemake(workdir, "results/tables/fig02_profiles.csv")
    assert run.returncode != 0
    assert "RuntimeError: a deliberate failure" in run.stdout + run.stderr


def test_the_report_builds_with_every_figure_captioned(completed_copy):
    workdir = completed_copy
    run = snakemake(workdir, "--report", "results/report.html")
    assert run.returncode == 0, run.stdout[-3000:]
    html = (workdir / "results" / "report.html").read_text()
    for number in range(2, 12):
        assert f"Paper Figure {number}." in html
    assert "Beyond the paper, Figure X6." in html


def test_every_jobs_arguments_name_its_own_rule(workdir):
    """A table job's adapter builds the tables of the rule its arguments name (``job_params`` of
    workflow/rules/common.smk takes the name apart from the rule's header): each job of the
    default target names its own, and its inputs and outputs are the job's, by name.
    """
    jobs = [job for job in workflow_dag(workdir).jobs if "job" in job.rule.params.keys()]
    assert {job.rule.name for job in jobs} >= {"fig02_profiles", "x1_runs", "figure", "x4_animation", "manifest"}
    for job in jobs:
        arguments = json.loads(job.params.job)
        assert arguments["rule"] == job.rule.name
        assert arguments["output"] == dict(job.output.items())
        assert arguments["input"] == {name: files for name, files in job.input.items() if name != "code"}


LONG_ARGUMENTS_WORKFLOW = """configfile: "config/config.yaml"


include: "rules/common.smk"


rule long_arguments:
    output:
        tally="tally.txt",
    log:
        "tally.log",
    params:
        **job_params("long_arguments", entries=["an entry of a long list"] * 10000),
    shell:
        adapter("count_entries.py")
"""
COUNT_ENTRIES = """import json, sys
job = json.load(sys.stdin)
open(job["output"]["tally"], "w").write(str(len(job["params"]["entries"])))
"""


def test_a_job_takes_arguments_longer_than_a_command_line_may_be(workdir):
    """A job's arguments reach its adapter on standard input (``adapter`` of
    workflow/rules/common.smk): 0.26 MB of them, twice what one argument may hold.
    """
    (workdir / "workflow" / "Long.smk").write_text(LONG_ARGUMENTS_WORKFLOW)
    (workdir / "workflow" / "scripts" / "count_entries.py").write_text(COUNT_ENTRIES)
    run = snakemake(workdir, "--snakefile", "workflow/Long.smk", "tally.txt")
    assert run.returncode == 0, run.stdout[-3000:]
    assert (workdir / "tally.txt").read_text() == "10000"


def test_workflow_is_lint_clean_and_formatted():
    lint = snakemake(REPOSITORY, "--lint")
    assert lint.returncode == 0, lint.stdout
    formatted = subprocess.run(
        [sys.executable, "-m", "snakefmt", "--check", "workflow"],
        cwd=REPOSITORY,
        capture_output=True,
        text=True,
    )
    assert formatted.returncode == 0, formatted.stderr


def test_nested_command_line_overrides_are_read_as_values(workdir):
    """``--config`` hands nested values over as text; they validate like the same values in the file."""
    override = (
        'fig03={"slope_deg": 28.0, "eps": 0.2, "zeta_w_deg": [0, 3, 6], "y_points": 21, '
        '"inset_zeta_w_max_deg": 20, "inset_points": 9}'
    )
    assert planned_jobs(workdir, "results/tables/fig03_profiles.csv", "--config", override) == {"fig03_profiles": 1}
    bad = snakemake(workdir, "--dry-run", "--config", override.replace("28.0", "31.0"))
    assert bad.returncode != 0 and "config key fig03.slope_deg: slope_deg = 31" in bad.stdout + bad.stderr
    config = small_config()
    config["material"] = {"beta": "steep"}  # text that is no number stays text, and fails
    (workdir / "config" / "config.yaml").write_text(yaml.safe_dump(config))
    with contextlib.chdir(workdir), pytest.raises(Exception, match="steep"):
        parsed_workflow(workdir)
