"""Every shell command and Python snippet the README shows works as written.

Each command in a ``bash`` block is run, from a fresh copy of the workflow, in this test's
Python environment (``.venv/bin/`` stands for the directory of the running interpreter).
Commands that take minutes have a fast variant named in :data:`FAST_VARIANTS` (the same
command as a dry run, or only its part after the install); a README command that this file
does not know fails the test, so a new command cannot go untested.
"""

import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from workflow_runs import REPOSITORY, make_workdir

pytestmark = pytest.mark.pipeline

README = (REPOSITORY / "README.md").read_text()
BIN = Path(sys.executable).parent


def code_blocks(language: str) -> list[str]:
    return re.findall(rf"```{language}\n(.*?)```", README, flags=re.S)


def shell_commands() -> list[str]:
    """Each non-empty, non-comment line of the README's bash blocks."""
    return [
        line.strip() for block in code_blocks("bash") for line in block.splitlines()
        if line.strip() and not line.strip().startswith("#")
    ]


INSTALL = re.compile(r"^python3 -m venv \.venv && \.venv/bin/pip install -c constraints\.txt -e (\S+) && ")
"""The install part of the two set-up commands; CI runs them whole on a fresh machine."""


def fast_variant(command: str) -> str | None:
    """The command to run for README ``command``, or ``None`` if this test does not know it.

    * the set-up commands: the part after the install (CI runs them whole);
    * ``snakemake`` runs that build artefacts: the same command as a dry run;
    * ``pytest``: collection only (the suite is this very run);
    * everything else (``chuteflow``, the report, ``python -c``, ``--help``): as written.
    """
    command = INSTALL.sub("", command)
    if command.startswith(".venv/bin/python -m pytest"):
        return command + " --collect-only -q"
    if command.startswith(".venv/bin/snakemake") and "--report" not in command:
        return command + " --dry-run"
    if command.startswith((".venv/bin/chuteflow", ".venv/bin/snakemake --report", ".venv/bin/python -m chuteflow",
                           ".venv/bin/python -c")):
        return command
    return None


@pytest.fixture(scope="module")
def readme_workdir(completed, tmp_path_factory):
    """A completed small-config run (for the report and the commands that read results), plus
    the reference tables, with ``chuteflow check`` pointed at a copy of them as results."""
    workdir = tmp_path_factory.mktemp("readme") / "repo"
    shutil.copytree(completed[0], workdir)
    for name in ("tests", "constraints.txt", "pyproject.toml", "README.md"):
        source = REPOSITORY / name
        (shutil.copytree if source.is_dir() else shutil.copy)(source, workdir / name)
    shutil.rmtree(workdir / "results" / "tables")
    shutil.copytree(REPOSITORY / "tests" / "reference" / "tables", workdir / "results" / "tables")
    return workdir


def test_the_readme_opens_with_the_two_set_up_commands():
    first_block = code_blocks("bash")[0].strip().splitlines()
    assert len(first_block) == 2
    assert all(INSTALL.match(line) for line in first_block)
    assert first_block[0].endswith("&& .venv/bin/snakemake -j2")
    assert first_block[1].endswith("&& .venv/bin/python -m pytest")


@pytest.fixture(scope="module")
def fresh_workdir(tmp_path_factory):
    """A copy of the workflow with the shipped config and no results, as after a fresh clone."""
    return make_workdir(tmp_path_factory.mktemp("fresh") / "repo")


@pytest.mark.parametrize("command", shell_commands())
def test_each_readme_command_works(command, readme_workdir, fresh_workdir):
    """Dry runs on a fresh copy (so nothing is up to date), the rest beside a completed run."""
    variant = fast_variant(command)
    assert variant is not None, f"README command {command!r} is not covered by tests/test_readme.py"
    run = subprocess.run(
        ["bash", "-c", variant.replace(".venv/bin/", f"{BIN}/")],
        cwd=fresh_workdir if variant.endswith("--dry-run") else readme_workdir,
        capture_output=True, text=True, timeout=300,
    )
    assert run.returncode == 0, f"{variant}\n{run.stdout[-2000:]}\n{run.stderr[-2000:]}"


@pytest.mark.parametrize("snippet", code_blocks("python"))
def test_each_readme_python_snippet_runs(snippet, readme_workdir):
    run = subprocess.run([sys.executable, "-c", snippet], cwd=readme_workdir, capture_output=True, text=True)
    assert run.returncode == 0, run.stderr[-2000:]
