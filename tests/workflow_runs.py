"""Helpers of the end-to-end tests: copies of the workflow with a small config, and Snakemake runs."""

import contextlib
import io
import json
import shutil
import signal
import subprocess
import sys
import time
from collections import Counter
from dataclasses import dataclass
from pathlib import Path

import yaml
from snakemake.api import SnakemakeApi
from snakemake.cli import main as snakemake_main
from snakemake.settings.types import ConfigSettings, DAGSettings, OutputSettings, Quietness, ResourceSettings

from chuteflow.figures import FIGURES as DECLARED_FIGURES

REPOSITORY = Path(__file__).resolve().parents[1]
SNAKEMAKE = [sys.executable, "-m", "snakemake"]
FIGURES = tuple(sorted(DECLARED_FIGURES))
"""Every figure the workflow draws, from the figures' declarations (:data:`chuteflow.figures.FIGURES`)."""
WORKFLOW_FILES = ("workflow", "config", "data", "src")


def small_config() -> dict:
    """The shipped config with every sweep shrunk, so a run takes seconds."""
    config = yaml.safe_load((REPOSITORY / "config" / "config.yaml").read_text())
    config["fig02"].update(eps=[0.05, 0.5], y_points=21)
    config["fig03"].update(zeta_w_deg=[0.0, 6.0], y_points=21, inset_points=9)
    config["fig04a"]["points"] = 5
    config["fig04b"]["points"] = 5
    config["cross_sections"].update(y_points=21, z_points=11)
    config["depth_averaged_convergence"]["panels"] = [1, 2, 4]
    config["fig09"].update(series=[{"W_mm": 15.0, "slope_deg": 26.0}], points=4)
    config["full_rheology"].update(
        levels=[1, 2, 4], regularisation_study=[1e-3, 1e-4, 1e-5], regularisation_study_level=2
    )
    config["fig10"]["y_points"] = config["fig11"]["y_points"] = 11
    config["x1"].update(
        channels=[{"name": "w100", "W_mm": 100.0, "h0_mm": 4.55, "slope_deg": 26.0, "cells_y": 24, "end_time_s": 2.0}],
        profile_times_s=[0.0, 0.5],
        fit_above_final_factor=3.0,
        output_interval_s=0.02,
    )
    config["x2"].update(
        series=[
            {
                "name": "w100",
                "W_mm": 100.0,
                "M_kg_s": [0.14],
                "length_m": 0.5,
                "cells_x": 16,
                "cells_y": 8,
                "end_time_s": 3.0,
            }
        ],
        stations_m=[0.1],
    )
    config["x3"].update(
        wavelengths_m=[0.03, 0.2],
        cells_per_wavelength=32,
        end_time_s=0.2,
        output_interval_s=0.05,
        dispersion_points=20,
        roll_waves={
            "length_m": 0.5,
            "cells_x": 50,
            "amplitude": 0.02,
            "period_s": 0.5,
            "end_time_s": 1.0,
            "output_interval_s": 0.25,
            "stretches": 8,
        },
    )
    config["x4"].update(length_m=0.5, cells_x=20, cells_y=8, end_time_s=0.4, output_interval_s=0.1)
    config["experiment_fit"].update(theories=["depth-averaged", "full"], resolution=2)
    config["x5"].update(
        fits=[
            {"walls": "common", "model": "constant"},
            {"walls": "common", "model": "constant", "min_static_deg": 3.3},
            {"walls": "depth-averaged", "model": "constant"},
        ],
        constant_sweep={"min_deg": 0.0, "max_deg": 10.0, "points": 2},
        levels=[1, 2],
        y_points=5,
    )
    config["validity_map"].update(
        walls=["no-slip"],
        slope_deg=[26.0, 28.0],
        eps_min=0.1,
        eps_max=1.0,
        eps_per_decade=1,
        levels=[1, 2, 4],
        y_points=11,
    )
    return config


def make_workdir(path: Path, config: dict | None = None) -> Path:
    """A copy of the workflow, package sources, config and data, outside the repository.

    The numba kernels' on-disk cache (``__pycache__/*.nbi``, ``*.nbc``) is copied with the
    sources, their dates kept: numba takes a cache entry whose source file has the date and size
    it was compiled from, so the copy's jobs load the kernels instead of compiling them again
    (about 13 s of CPU in each of the first jobs that run them). Bytecode is not copied.
    """
    path.mkdir(parents=True, exist_ok=True)
    for name in WORKFLOW_FILES:
        source = REPOSITORY / name
        (shutil.copytree if source.is_dir() else shutil.copy)(
            source, path / name, **({"ignore": shutil.ignore_patterns("*.pyc")} if source.is_dir() else {})
        )
    if config is not None:
        (path / "config" / "config.yaml").write_text(yaml.safe_dump(config))
    return path


@dataclass(frozen=True)
class Run:
    """The exit status and the console output (stdout and stderr together) of a Snakemake run."""

    returncode: int
    stdout: str
    stderr: str = ""


def snakemake_process(workdir, *arguments, cores: int = 2) -> subprocess.CompletedProcess:
    """``snakemake --cores N arguments`` as its own process in ``workdir``, output captured."""
    return subprocess.run([*SNAKEMAKE, "--cores", str(cores), *arguments], cwd=workdir, capture_output=True, text=True)


def snakemake(workdir, *arguments, cores: int = 2) -> Run:
    """``snakemake --cores N arguments`` in ``workdir`` through Snakemake's command-line entry
    point, in this process (a new interpreter costs a second); its jobs run as processes.
    """
    console = io.StringIO()
    search_path = list(sys.path)  # the Snakefile puts the workdir's src/ first; take it off again
    status = 0
    with contextlib.chdir(workdir), contextlib.redirect_stdout(console), contextlib.redirect_stderr(console):
        try:
            snakemake_main(["--cores", str(cores), *arguments])
        except SystemExit as stop:
            status = 0 if stop.code is None else stop.code
        finally:
            sys.path[:] = search_path
    return Run(status, console.getvalue())


def planned_jobs(workdir, *arguments) -> dict[str, int]:
    """Rule → number of jobs that a dry run would execute (from Snakemake's job table)."""
    run = snakemake(workdir, "--dry-run", *arguments)
    assert run.returncode == 0, run.stdout[-3000:]
    return job_counts(run.stdout + run.stderr)


def job_counts(console: str) -> dict[str, int]:
    """Rule → number of jobs in the job table that a (dry) run printed to ``console``."""
    if "Nothing to be done" in console:
        return {}
    lines = console.splitlines()
    start = next(k for k, line in enumerate(lines) if line.split() == ["job", "count"])
    counts = {}
    for line in lines[start + 2 :]:
        fields = line.split()
        if len(fields) != 2 or fields[0] == "total":
            break
        counts[fields[0]] = int(fields[1])
    return counts


def parsed_workflow(workdir: Path, configfile: Path | None = None, targets: list[str] | None = None):
    """The workflow of ``workdir`` parsed in this process (about 0.2 s, against 1.7 s for a
    ``snakemake`` process); errors of the parse-time checks are raised as they are.

    Call it with ``workdir`` as the current directory (:func:`contextlib.chdir`): Snakemake
    reads its records of earlier runs (``.snakemake/``) and the outputs relative to it.
    """
    settings = ConfigSettings(configfiles=[configfile]) if configfile else ConfigSettings()
    search_path = list(sys.path)  # the Snakefile puts the workdir's src/ first; take it off again
    try:
        with SnakemakeApi(OutputSettings(quiet={Quietness.ALL})) as api:
            workflow_api = api.workflow(
                resource_settings=ResourceSettings(cores=1),
                config_settings=settings,
                snakefile=Path(workdir) / "workflow" / "Snakefile",
                workdir=Path(workdir),
            )
            workflow_api.dag(DAGSettings(targets=set(targets or ())))
            return workflow_api._workflow
    finally:
        sys.path[:] = search_path


def workflow_dag(workdir: Path, targets: list[str] | None = None, workflow=None):
    """Snakemake's job graph of ``workdir`` for ``targets`` (default: the default target), built
    in this process as a dry run builds it (about 0.3 s, against 1.3 s for ``snakemake -n``).

    With ``workflow`` (from :func:`parsed_workflow`), the parse is reused and only the graph is
    built again (0.06 s): the files' contents and dates are read anew, so edits are seen.
    """
    with contextlib.chdir(workdir):
        workflow = workflow or parsed_workflow(workdir, targets=targets)
        workflow._prepare_dag(forceall=False, ignore_incomplete=True, lock_warn_only=True, nolock=True)
        workflow._build_dag()
    return workflow.dag


def planned(dag) -> dict[str, int]:
    """Rule → number of jobs that ``dag`` would execute, as :func:`planned_jobs` reports them."""
    return dict(Counter(job.rule.name for job in dag.needrun_jobs()))


def cold_run(shared: Path) -> None:
    """Build ``shared/completed`` from clean with the small config and write ``cold_run.json``
    (exit status, seconds, the end of the console output) when done.
    """
    workdir = make_workdir(shared / "completed", small_config())
    start = time.perf_counter()
    run = snakemake_process(workdir)
    result = {
        "returncode": run.returncode,
        "seconds": time.perf_counter() - start,
        "console": (run.stdout + run.stderr)[-3000:],
    }
    partial = shared / "cold_run.json.partial"
    partial.write_text(json.dumps(result))
    partial.replace(shared / "cold_run.json")


if __name__ == "__main__":  # started in the background by tests/conftest.py
    cold_run(Path(sys.argv[1]))


SLURM_PROFILE = "workflow/profiles/slurm"
LOCAL_SLURM = (
    "--workflow-profile",
    "none",
    "--default-resources",
    "slurm_account=none",
    "slurm_partition=debug",
    "--slurm-init-seconds-before-status-checks",
    "3",
)
"""What a run on the local one-node SLURM adds to the profile, as the README's "Running on a
cluster" does: no workflow profile (workflow/profiles/default is for local runs), the local
account and partition, and a first status check after 3 s instead of 20 s."""


def slurm_absent() -> str | None:
    """Why no SLURM cluster can take jobs here (``sinfo`` missing, failing or silent), or ``None``."""
    if shutil.which("sinfo") is None or shutil.which("sbatch") is None:
        return "SLURM is absent: no sinfo/sbatch on PATH (.ci/run starts a local one)"
    try:
        probe = subprocess.run(
            ["sinfo", "--noheader", "--responding", "--format=%a %t"], capture_output=True, text=True, timeout=20
        )
    except subprocess.TimeoutExpired:
        return "SLURM is absent: sinfo did not answer within 20 s"
    if probe.returncode != 0:
        return f"SLURM is absent: sinfo failed ({probe.stderr.strip()[:200]})"
    if not any(line.split()[:1] == ["up"] for line in probe.stdout.splitlines()):
        return f"SLURM is absent: no responding partition is up (sinfo: {probe.stdout.strip()[:200]!r})"
    return None


def slurm_snakemake(workdir, *arguments, timeout_s: float = 900, env: dict | None = None) -> Run:
    """``snakemake --profile workflow/profiles/slurm`` on the local SLURM in ``workdir``, as its own
    process. On timeout it gets SIGINT (SIGTERM only makes Snakemake wait for its jobs).
    """
    process = subprocess.Popen(
        [*SNAKEMAKE, "--profile", SLURM_PROFILE, *LOCAL_SLURM, *arguments],
        cwd=workdir,
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
        env=env,
    )
    try:
        console, _ = process.communicate(timeout=timeout_s)
    except subprocess.TimeoutExpired:
        process.send_signal(signal.SIGINT)
        console, _ = process.communicate(timeout=60)
        raise AssertionError(f"snakemake on SLURM took more than {timeout_s} s:\n{console[-3000:]}") from None
    return Run(process.returncode, console)


@dataclass(frozen=True)
class SlurmJob:
    """One submission: its SLURM job id, its log, and the outputs of the Snakemake jobs it ran."""

    job_id: int
    log: Path
    outputs: tuple[str, ...]


def slurm_jobs(workdir: Path) -> list[SlurmJob]:
    """The submissions of the runs in ``workdir``, from the SLURM logs the profile keeps
    (``.snakemake/slurm_logs/<rule_or_group>/<wildcards>/<job id>.log``). A log holds what
    Snakemake printed in the job: each job it ran, as ``rule <name>:`` and ``output: ...``.
    """
    jobs = []
    for log in sorted((Path(workdir) / ".snakemake" / "slurm_logs").rglob("*.log")):
        outputs, in_rule = [], False
        for line in log.read_text(errors="replace").splitlines():
            if line.startswith(("rule ", "localrule ")):
                in_rule = True
            elif in_rule and line.strip().startswith("output: "):
                outputs += [path.strip() for path in line.strip().removeprefix("output: ").split(",")]
                in_rule = False
        jobs.append(SlurmJob(int(log.stem), log, tuple(dict.fromkeys(outputs))))
    return jobs


def slurm_states(job_ids) -> dict[int, str]:
    """SLURM job id → state (``COMPLETED``, ``FAILED``, ...) as ``squeue --states=all`` lists it
    (finished jobs stay listed for MinJobAge seconds).
    """
    listing = subprocess.run(
        [
            "squeue",
            "--noheader",
            "--states=all",
            "--format=%i %T",
            "--sort=i",
            "--jobs=" + ",".join(str(j) for j in job_ids),
        ],
        capture_output=True,
        text=True,
        timeout=30,
        check=True,
    )
    return {int(i): state for i, state in (line.split() for line in listing.stdout.splitlines())}
