"""Rebuild dependencies: an edit of any package module re-runs exactly the jobs whose code imports it.

The workflow derives each job's code inputs from the import graph (:mod:`chuteflow.reproducibility.import_graph`,
read with ``ast``).  The expectation here comes from an independent reader of the same graph,
the standard library's bytecode-scanning ``modulefinder``, and from the job graph: editing a
module must re-run the jobs that import it, directly or indirectly, and every job downstream of
them, and nothing else.  Snakemake's own planning is asked in-process (the same computation
as a dry run, without a second of start-up per module); two real dry runs tie it to the CLI.
"""

import contextlib
import re
import shutil
from collections import Counter
from functools import cache
from modulefinder import ModuleFinder
from pathlib import Path

import pytest

from chuteflow.figures import figure
from chuteflow.pipeline import builder_module
from chuteflow.reproducibility.import_graph import module_path
from workflow_runs import FIGURES, REPOSITORY, parsed_workflow, planned, planned_jobs, workflow_dag


class PackageFinder(ModuleFinder):
    """``modulefinder`` restricted to the chuteflow package (numpy and the rest are not followed)."""

    def import_module(self, partname, fqname, parent):
        if fqname.split(".")[0] != "chuteflow":
            return None
        return super().import_module(partname, fqname, parent)


@cache
def modules_run_by(script: Path, entry_module: str | None, source_root: Path) -> frozenset[str]:
    """The chuteflow modules a job runs: its script's imports and its builder module's, by bytecode."""
    finder = PackageFinder(path=[str(source_root)])
    finder.run_script(str(script))
    found = set(finder.modules)
    if entry_module is not None:
        finder.run_script(str(module_path(entry_module, source_root)))
        found |= set(finder.modules) | {entry_module}
    parents = {".".join(m.split(".")[: k + 1]) for m in found for k in range(m.count("."))}
    return frozenset(m for m in found | parents if m.startswith("chuteflow"))


def package_modules(source_root: Path) -> list[str]:
    return sorted(
        ".".join(path.relative_to(source_root).with_suffix("").parts).removesuffix(".__init__")
        for path in (source_root / "chuteflow").rglob("*.py")
    )


def adapter_script(job_rule) -> str | None:
    """The name of the adapter script (workflow/scripts) that a rule's shell command starts
    (``adapter`` of workflow/rules/common.smk), or ``None`` (the rule ``all``).
    """
    started = re.search(r"workflow/scripts/(\w+\.py)\b", job_rule.shellcmd or "")
    return started and started[1]


def expected_after_editing(module: str, dag, workdir: Path) -> Counter:
    """Jobs whose code runs ``module``, and every job downstream of one of them.

    A table job runs its script and its rule's builder module, a figure job its script and the
    module that declares the figure.
    """
    source_root = workdir / "src"
    runs_it = set()
    for job in dag.jobs:
        script = adapter_script(job.rule)
        if script is None:
            continue
        entry = None
        if script == "make_tables.py":
            entry = builder_module(job.rule.name)
        elif script == "make_figure.py":
            entry = figure(job.wildcards_dict["figure"]).module
        if module in modules_run_by(workdir / "workflow" / "scripts" / script, entry, source_root):
            runs_it.add(job)
    pending, affected = list(runs_it), set(runs_it)
    while pending:
        for downstream in dag.depending[pending.pop()]:
            if downstream not in affected:
                affected.add(downstream)
                pending.append(downstream)
    return dict(Counter(job.rule.name for job in affected))


@pytest.fixture(scope="module")
def edited_run(completed, tmp_path_factory):
    """One copy of the completed run for the edits (per test worker), its workflow parsed once
    and its job graph: (workdir, workflow, dag).  Each test undoes its edit; at the end nothing
    may be planned.
    """
    workdir = tmp_path_factory.mktemp("edits") / "completed"
    shutil.copytree(completed[0], workdir, symlinks=True)
    with contextlib.chdir(workdir):
        workflow = parsed_workflow(workdir)
    dag = workflow_dag(workdir, workflow=workflow)
    assert planned(dag) == {}, "the completed run must be up to date"
    yield workdir, workflow, dag
    assert planned(workflow_dag(workdir, workflow=workflow)) == {}, "an undone edit left jobs planned"


@pytest.mark.parametrize("module", package_modules(REPOSITORY / "src"))
def test_a_module_edit_reruns_exactly_the_jobs_that_import_it(module, edited_run):
    """After the edit the job graph is built again, as a dry run would."""
    workdir, workflow, dag = edited_run
    path = module_path(module, workdir / "src")
    original = path.read_text()
    path.write_text(original + "\n# an edit\n")
    try:
        got = planned(workflow_dag(workdir, workflow=workflow))
    finally:
        path.write_text(original)
    assert got == expected_after_editing(module, dag, workdir)


def test_a_dry_run_on_the_command_line_plans_the_same(completed_copy):
    """The in-process planning above is what ``snakemake --dry-run`` prints."""
    workdir = completed_copy
    figures = workdir / "src" / "chuteflow" / "figures" / "__init__.py"
    figures.write_text(figures.read_text() + "\n# an edit\n")
    jobs = planned_jobs(workdir)
    assert jobs == planned(workflow_dag(workdir))
    assert jobs == {"figure": len(FIGURES), "x4_animation": 1, "manifest": 1, "all": 1}
