"""workflow/profiles/slurm run for real: a slice of the workflow on a live SLURM, and a failing job.

The runs need a SLURM cluster that takes jobs (`.ci/run` starts a one-node one with
``../shared/slurm/start-local-slurm.sh``); without one they are skipped, naming why. Each run
uses the profile as a user would, with the local account and partition on the command line
(:data:`workflow_runs.LOCAL_SLURM`). The profile's own settings are checked without SLURM.
"""

import json
import math
import os
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import pytest
import xarray as xr
import yaml

from chuteflow.reproducibility.reference import tolerance_for
from workflow_runs import (
    REPOSITORY,
    SLURM_PROFILE,
    SNAKEMAKE,
    make_workdir,
    parsed_workflow,
    planned,
    slurm_absent,
    slurm_jobs,
    slurm_snakemake,
    slurm_states,
    small_config,
    workflow_dag,
)

SLICE = [
    *(f"results/figures/{figure}.{extension}" for figure in ("fig02", "fig10", "x1") for extension in ("pdf", "png")),
    "results/validity/wall~no-slip/slope~26.0.csv",
]
"""A depth-averaged table and its figure (Figure 2), a full-rheology case with the table and
figure drawn from it (Figure 10), the two time-dependent runs of Figure X1 with its table and
figure, and one column of the Figure X6 map (the map itself also needs the u_f checks and so
two more full solves: left out to keep the test short)."""

PROFILE = yaml.safe_load((REPOSITORY / SLURM_PROFILE / "config.yaml").read_text())
ABSENT = slurm_absent()


def needs_slurm(test):
    """A test of the end-to-end tier (``-m end_to_end``) that runs jobs on the live SLURM, skipped without one."""
    return pytest.mark.end_to_end(pytest.mark.skipif(ABSENT is not None, reason=str(ABSENT))(test))


def dag_outputs(workdir: Path, targets: list[str]) -> dict[str, str]:
    """Output file → rule of every job that building ``targets`` in ``workdir`` needs."""
    return {str(path): job.rule.name for job in workflow_dag(workdir, targets).needrun_jobs() for path in job.output}


def report_numbers(numbers: dict) -> None:
    """Add ``numbers`` to the JSON file ``$CHUTEFLOW_SLURM_REPORT`` names (.ci/run prints it)."""
    path = os.environ.get("CHUTEFLOW_SLURM_REPORT")
    if path:
        report = json.loads(Path(path).read_text()) if Path(path).exists() else {}
        Path(path).write_text(json.dumps({**report, **numbers}))


def data_files(results: Path) -> list[Path]:
    """The tables (CSV) and fields (netCDF) under ``results``."""
    return sorted(p for p in results.rglob("*") if p.suffix in (".csv", ".nc"))


def assert_identical(first: Path, second: Path) -> None:
    """Every table entry the same to the last digit (wall times aside); netCDF fields identical."""
    if first.suffix == ".nc":
        with xr.open_dataset(first) as a, xr.open_dataset(second) as b:
            a, b = a.load(), b.load()
        for dataset in (a, b):  # the run's wall time is an attribute, like the tables' seconds columns
            dataset.attrs = {key: value for key, value in dataset.attrs.items() if "seconds" not in key}
        xr.testing.assert_identical(a, b)
        return
    a, b = pd.read_csv(first), pd.read_csv(second)
    timings = [c for c in a.columns if tolerance_for(c).absolute is None and "seconds" in c]
    pd.testing.assert_frame_equal(a.drop(columns=timings), b.drop(columns=timings), check_exact=True)


def test_the_profile_sets_runtime_and_memory_for_every_submitted_rule():
    """Every rule that runs as a SLURM job has a runtime and mem_mb of its own, and every
    grouped rule is a rule of the workflow (a misspelt name would be ignored by Snakemake).
    """
    with pytest.MonkeyPatch.context() as patch:
        patch.chdir(REPOSITORY)
        workflow = parsed_workflow(REPOSITORY)
    local = set(workflow._localrules)
    submitted = {rule.name for rule in workflow.rules} - local
    assert submitted >= {"full_rheology_case", "validity_column", "figure", "x1_runs"}
    resources = PROFILE["set-resources"]
    assert sorted(submitted - set(resources)) == [], "rules without limits in the profile"
    assert sorted(set(resources) - submitted) == [], "limits for rules the workflow does not have"
    for name in submitted:
        assert {"runtime", "mem_mb"} <= set(resources[name]), name
    grouped = {entry.split("=")[0] for entry in PROFILE["groups"]}
    assert grouped <= submitted and "full_rheology_case" not in grouped and "validity_column" not in grouped
    assert PROFILE["slurm-status-command"] == "squeue"
    assert PROFILE["retries"] >= 1 and PROFILE["show-failed-logs"] is True
    assert all(
        PROFILE["default-resources"][key].startswith("SET_YOUR_") for key in ("slurm_account", "slurm_partition")
    )


def test_the_profile_plans_the_shipped_workflow(tmp_path):
    """A dry run of the default target plans every job with the profile's limits, and groups."""
    workdir = make_workdir(tmp_path / "workdir", small_config())
    run = subprocess.run(
        [
            *SNAKEMAKE,
            "--workflow-profile",
            "none",
            "--profile",
            SLURM_PROFILE,
            "--dry-run",
            "--default-resources",
            "slurm_account=none",
            "slurm_partition=debug",
        ],
        cwd=workdir,
        capture_output=True,
        text=True,
    )
    assert run.returncode == 0, (run.stdout + run.stderr)[-3000:]
    assert "Group job gather" in run.stdout
    assert any(line.split() == ["full_rheology_case", "4"] for line in run.stdout.splitlines())
    assert "slurm_partition=debug" in run.stdout and "runtime=30" in run.stdout


def test_the_slurm_profile_plans_the_fine_validity_map(tmp_path):
    """config/validity_fine.yaml: 20 slopes x 2 wall types, and the paper's ζ_w = 7° channel."""
    workdir = make_workdir(tmp_path / "workdir", small_config())
    run = subprocess.run(
        [
            *SNAKEMAKE,
            "results/tables/x6_validity_map.csv",
            "--workflow-profile",
            "none",
            "--profile",
            SLURM_PROFILE,
            "--configfile",
            "config/validity_fine.yaml",
            "--dry-run",
            "--default-resources",
            "slurm_account=none",
            "slurm_partition=debug",
        ],
        cwd=workdir,
        capture_output=True,
        text=True,
    )
    assert run.returncode == 0, (run.stdout + run.stderr)[-3000:]
    assert any(line.split() == ["validity_column", "41"] for line in run.stdout.splitlines()), run.stdout[-2000:]
    for wall, slope in (("no-slip", "19.0"), ("5.0", "28.5"), ("7.0", "26.0")):
        assert f"results/validity/wall~{wall}/slope~{slope}.csv" in run.stdout


@needs_slurm
def test_a_slice_runs_as_slurm_jobs_with_the_tables_of_a_local_run(tmp_path):
    """Every job of the slice runs in a SLURM job that SLURM lists as completed, and every table
    and field equals that of a local ``snakemake -j2`` run of the same slice.
    """
    local = make_workdir(tmp_path / "local", small_config())
    on_slurm = make_workdir(tmp_path / "slurm", small_config())
    dag_jobs = list(workflow_dag(on_slurm, SLICE).needrun_jobs())
    expected = {str(path): job.rule.name for job in dag_jobs for path in job.output}
    reference = subprocess.Popen(
        [*SNAKEMAKE, "-j2", *SLICE], cwd=local, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True
    )
    start = time.perf_counter()
    run = slurm_snakemake(on_slurm, *SLICE)
    seconds = time.perf_counter() - start
    local_console = reference.communicate(timeout=600)[0]
    assert run.returncode == 0, run.stdout[-4000:]
    assert reference.returncode == 0, local_console[-3000:]

    submissions = slurm_jobs(on_slurm)
    ran_in = {output: job.job_id for job in submissions for output in job.outputs}
    assert sorted(set(expected) - set(ran_in)) == [], "outputs no SLURM job made"
    assert sorted(set(ran_in) - set(expected)) == []
    states = slurm_states(job.job_id for job in submissions)
    assert {job.job_id: states.get(job.job_id) for job in submissions} == {
        job.job_id: "COMPLETED" for job in submissions
    }
    jobs = len(dag_jobs)
    grouped = [job for job in submissions if job.log.parent.name.startswith("group_gather")]
    assert grouped and len(submissions) < jobs, "no job was grouped"
    report_numbers(
        {
            "slice_seconds": round(seconds, 1),
            "slice_jobs": jobs,
            "slice_submissions": len(submissions),
            "slice_group_submissions": len(grouped),
        }
    )

    tables = data_files(on_slurm / "results")
    assert [p.relative_to(on_slurm) for p in tables] == [p.relative_to(local) for p in data_files(local / "results")]
    assert len(tables) >= 15
    for folder in sorted({p.parent for p in tables if p.suffix == ".csv"}):
        check = subprocess.run(
            [
                sys.executable,
                "-m",
                "chuteflow",
                "check",
                "--results",
                str(folder),
                "--reference",
                str(local / folder.relative_to(on_slurm)),
            ],
            capture_output=True,
            text=True,
        )
        assert check.returncode == 0, check.stdout + check.stderr
    for table in tables:
        assert_identical(local / table.relative_to(on_slurm), table)
    for target in SLICE:  # the figures are drawn (the column table was compared above)
        assert target.endswith(".csv") or (on_slurm / target).stat().st_size > 1000, target


FAILING = "fig11"
"""The full-rheology case made to fail, by an environment variable the test's copy of the code reads."""
FAIL_SWITCH = "CHUTEFLOW_TEST_FAIL_CASE"


def make_one_solve_fail_when_asked(workdir: Path) -> None:
    """The workdir's full-rheology job raises for case ``$CHUTEFLOW_TEST_FAIL_CASE``: a plain
    rerun without the variable runs the same code, so nothing is out of date but the failed job.
    """
    header = "def full_rheology_case(settings, material, inputs):\n"
    sources = [p for p in (workdir / "src").rglob("*.py") if header in p.read_text()]
    assert len(sources) == 1, f"the builder of full_rheology_case: {sources}"
    guard = (
        f"    if settings['case']['name'] == __import__('os').environ.get({FAIL_SWITCH!r}):\n"
        "        raise RuntimeError('a deliberate failure of ' + settings['case']['name'])\n"
    )
    source = sources[0]
    source.write_text(source.read_text().replace(header, header + guard))


@needs_slurm
def test_a_failing_slurm_job_stops_the_run_names_its_log_keeps_the_rest_and_a_rerun_resumes(tmp_path):
    workdir = make_workdir(tmp_path / "workdir", small_config())
    make_one_solve_fail_when_asked(workdir)
    targets = [f"results/cases/{FAILING}/summary.csv", "results/validity/wall~no-slip/slope~26.0.csv"]
    expected = dag_outputs(workdir, targets)
    failing = sorted(o for o, r in expected.items() if r == "full_rheology_case")
    assert failing and all(f"/{FAILING}/" in o for o in failing)

    run = slurm_snakemake(workdir, *targets, env={**os.environ, FAIL_SWITCH: FAILING})
    console = run.stdout
    assert run.returncode != 0, console[-3000:]
    assert "Error in rule full_rheology_case" in console
    attempts = [job for job in slurm_jobs(workdir) if f"rule_full_rheology_case/{FAILING}" in str(job.log)]
    assert len(attempts) == 1 + PROFILE["retries"], "the profile's retry was not made"
    for job in attempts:
        assert str(job.log.relative_to(workdir)) in console, console[-3000:]
        log = job.log.read_text()
        assert "CalledProcessError" in log and "log: logs/cases/fig11.log" in log, log[-2000:]
    # The job's own log (its traceback; the SLURM log holds Snakemake's output), printed:
    assert "RuntimeError: a deliberate failure of fig11" in console
    listed = subprocess.run(
        [
            "squeue",
            "--noheader",
            "--states=all",
            "--format=%i %T %m",
            "--sort=i",
            "--jobs=" + ",".join(str(job.job_id) for job in attempts),
        ],
        capture_output=True,
        text=True,
        check=True,
    ).stdout.split()
    assert listed[1::3] == ["FAILED"] * len(attempts)
    assert [listed[3 * k + 2] for k in range(len(attempts))] == [f"{1000 * k}M" for k in range(1, len(attempts) + 1)], (
        "memory does not grow on retry"
    )
    assert not any((workdir / o).exists() for o in failing), "partial output of the failed job"
    assert not (workdir / targets[0]).exists()
    finished = {o: (workdir / o).stat().st_mtime_ns for o in expected if (workdir / o).exists()}
    assert targets[1] in finished, "the job beside the failing one was not kept"

    plan = planned(workflow_dag(workdir, targets))
    assert plan.pop("full_rheology_case") == 1
    assert plan == {}, "jobs that had finished would run again"
    rerun = slurm_snakemake(workdir, *targets)
    assert rerun.returncode == 0, rerun.stdout[-3000:]
    assert all((workdir / o).exists() for o in expected)
    assert {o: (workdir / o).stat().st_mtime_ns for o in finished} == finished, "finished tables were made again"
    assert not math.isnan(pd.read_csv(workdir / failing[0]).select_dtypes("number").iloc[0, 0])
