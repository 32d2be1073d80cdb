"""Every shell command and Python snippet the README shows works as written.

Each command in a ``bash`` block is run, from a fresh copy of the workflow, in this test's
Python environment (``.venv/bin/`` stands for the directory of the running interpreter).
Commands that take minutes have a fast variant (:func:`fast_variant`: the same command as a dry
run, or only its part after the install); a README command that this file does not know fails
the test, so a new command cannot go untested. ``snakemake`` and ``chuteflow`` commands are
split as the shell splits them and handed to the function their console script calls
(``snakemake.cli.main``, ``chuteflow.cli.main``) in this process, since a new interpreter per
command would cost a second; the others run in ``bash``.
"""

import contextlib
import re
import shlex
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
from snakemake.cli import main as snakemake_main

from chuteflow.cli import main as chuteflow_main
from workflow_runs import REPOSITORY, make_workdir

README = (REPOSITORY / "README.md").read_text()
BIN = Path(sys.executable).parent


def code_blocks(language: str) -> list[str]:
    return re.findall(rf"```{language}\n(.*?)```", README, flags=re.S)


def shell_commands() -> list[str]:
    """Each non-empty, non-comment line of the README's bash blocks."""
    return [
        line.strip()
        for block in code_blocks("bash")
        for line in block.splitlines()
        if line.strip() and not line.strip().startswith("#")
    ]


INSTALL = re.compile(r"^python3 -m venv \.venv && \.venv/bin/pip install -c constraints\.txt -e (\S+) && ")
"""The install part of the two set-up commands; CI runs them whole on a fresh machine."""


def fast_variant(command: str) -> str | None:
    """The command to run for README ``command``, or ``None`` if this test does not know it.

    * the set-up commands: the part after the install (CI runs them whole);
    * ``snakemake`` runs that build artefacts: the same command as a dry run;
    * ``pytest``: the collection of this module only, in one process (the whole suite is this
      very run, and CI runs the command whole);
    * everything else (``chuteflow``, the report, ``python -c``, ``--help``): as written.
    """
    command = INSTALL.sub("", command)
    if command.startswith(".venv/bin/python -m pytest"):
        return command + " --collect-only -q -n 0 tests/docs/test_readme.py"
    if command.startswith(".venv/bin/snakemake") and "--report" not in command:
        return command + " --dry-run"
    if command.startswith(
        (".venv/bin/chuteflow", ".venv/bin/snakemake --report", ".venv/bin/python -m chuteflow", ".venv/bin/python -c")
    ):
        return command
    return None


ENTRY_POINTS = {".venv/bin/snakemake": snakemake_main, ".venv/bin/chuteflow": chuteflow_main}
"""The console scripts of the README's commands and the functions they call."""


def run_in_process(command: list[str], workdir: Path) -> int:
    """The exit status of the console-script ``command`` in ``workdir``, called in this process."""
    search_path = list(sys.path)
    try:
        with contextlib.chdir(workdir):
            status = ENTRY_POINTS[command[0]](command[1:])
    except SystemExit as stop:
        status = stop.code
    finally:
        sys.path[:] = search_path  # the Snakefile puts the workdir's src/ first
    return 0 if status is None else status


@pytest.fixture(scope="module")
def readme_workdir(tmp_path_factory):
    """A fresh copy of the repository's workflow, tests and metadata (as after a clone), with the
    reference tables as its results so that ``chuteflow check`` has something to check.
    """
    workdir = make_workdir(tmp_path_factory.mktemp("readme") / "repo")
    for name in ("tests", "constraints.txt", "pyproject.toml", "README.md"):
        source = REPOSITORY / name
        (shutil.copytree if source.is_dir() else shutil.copy)(source, workdir / name)
    shutil.copytree(REPOSITORY / "tests" / "reference" / "tables", workdir / "results" / "tables")
    return workdir


def test_the_readme_opens_with_the_two_set_up_commands():
    first_block = code_blocks("bash")[0].strip().splitlines()
    assert len(first_block) == 2
    assert all(INSTALL.match(line) for line in first_block)
    assert first_block[0].endswith("&& .venv/bin/snakemake -j2")
    assert first_block[1].endswith("&& .venv/bin/python -m pytest")


def check_command(command: str, workdir: Path, capfd) -> None:
    """Run the README ``command`` (its fast variant) in ``workdir``; it must exit with status 0."""
    variant = fast_variant(command)
    assert variant is not None, f"README command {command!r} is not covered by tests/docs/test_readme.py"
    command = shlex.split(variant)
    if command[0] in ENTRY_POINTS and not {"&&", "|", ";"} & set(command):
        status = run_in_process(command, workdir)
        output = capfd.readouterr()
        assert status == 0, f"{variant}\n{output.out[-2000:]}\n{output.err[-2000:]}"
        return
    run = subprocess.run(
        ["bash", "-c", variant.replace(".venv/bin/", f"{BIN}/")],
        cwd=workdir,
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert run.returncode == 0, f"{variant}\n{run.stdout[-2000:]}\n{run.stderr[-2000:]}"


@pytest.mark.parametrize("command", [c for c in shell_commands() if "--report" not in c])
def test_each_readme_command_works(command, readme_workdir, capfd):
    """In a fresh copy, so that no dry run finds anything up to date."""
    check_command(command, readme_workdir, capfd)


@pytest.mark.parametrize("command", [c for c in shell_commands() if "--report" in c])
def test_each_readme_report_command_works(command, completed_copy, capfd):
    """In a copy of a completed run, since the report reports on the results."""
    check_command(command, completed_copy, capfd)


@pytest.mark.parametrize("snippet", code_blocks("python"))
def test_each_readme_python_snippet_runs(snippet, readme_workdir):
    run = subprocess.run([sys.executable, "-c", snippet], cwd=readme_workdir, capture_output=True, text=True)
    assert run.returncode == 0, run.stderr[-2000:]
