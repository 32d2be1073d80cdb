"""Shared fixtures: one cold run of the workflow on a small config, used by every end-to-end test.

The tests come in two tiers. ``python -m pytest`` runs the developer suite: every unit,
verification and docs test and the workflow tests that need no complete run (dry runs, parse
checks, single failing jobs). ``python -m pytest -m end_to_end`` runs the other tier: the tests
that read the results of a complete cold run of the workflow, those that need a live SLURM,
and the bounds-checked run of the compiled kernels (a fresh compile). They are marked
``end_to_end`` here (the cold-run users) or in their module (SLURM, the kernels); CI runs
both tiers.

The cold run is made once per test session, also with several xdist workers, and only if a
selected test needs it. It starts in the background as soon as the tests are collected, in a
folder shared by the workers; the tests that need it are run last, so the workers run the
others meanwhile. Tests read it (``completed``) or work on a copy of it (``completed_copy``),
never change it.
"""

import json
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

# As chuteflow sets it for its users: one OpenBLAS thread (threaded BLAS only spins on the
# solvers' small dense blocks). The tests import numpy before chuteflow, so it is set here.
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import pytest  # noqa: E402

# The tests live in folders by kind (unit/<subpackage>, verification, workflow, docs) and are
# imported by path (``--import-mode=importlib``); their shared helpers (workflow_runs) sit here.
sys.path.insert(0, str(Path(__file__).resolve().parent))

SHARED = "CHUTEFLOW_TEST_SHARED"
"""Environment variable naming the folder the cold run is made in, shared by the workers."""

COLD_RUN_TIMEOUT_S = 900
"""How long a test waits for the cold run."""


def pytest_configure(config):
    """The controlling process (or a run without workers) makes the shared folder, and compiles the
    time-dependent solver's numba kernels into their on-disk cache once, before the workers and the
    cold run start (each would compile them again, at once, on a fresh clone).
    """
    if not hasattr(config, "workerinput"):
        if not config.option.collectonly:
            import chuteflow.unsteady.kernels  # noqa: F401, PLC0415

        shared = Path(tempfile.mkdtemp(prefix="chuteflow-tests-"))
        os.environ[SHARED] = str(shared)
        config.stash[_SHARED_KEY] = shared


def pytest_unconfigure(config):
    """The controlling process stops a cold run still going and removes the shared folder."""
    shared = config.stash.get(_SHARED_KEY, None)
    if shared is None:
        return
    pid_file = shared / "cold_run.pid"
    if pid_file.exists() and not (shared / "cold_run.json").exists():
        try:
            os.killpg(int(pid_file.read_text()), signal.SIGKILL)
        except (ProcessLookupError, ValueError):
            pass
    shutil.rmtree(shared, ignore_errors=True)


_SHARED_KEY = pytest.StashKey[Path]()


def _uses_the_cold_run(item) -> bool:
    return bool({"completed", "completed_copy"} & set(item.fixturenames))


@pytest.hookimpl(tryfirst=True)
def pytest_collection_modifyitems(config, items):
    """Mark the tests that use the cold run ``end_to_end`` (before ``-m`` selects), and run them last."""
    for item in items:
        if _uses_the_cold_run(item):
            item.add_marker(pytest.mark.end_to_end)
    items.sort(key=_uses_the_cold_run)  # stable: the others keep their order


def pytest_collection_finish(session):
    """Start the cold run if a selected test needs it (and the tests are to run, not only be listed)."""
    if not session.config.option.collectonly and any(_uses_the_cold_run(item) for item in session.items):
        shared = Path(os.environ[SHARED])
        try:
            os.close(os.open(shared / "cold_run.lock", os.O_CREAT | os.O_EXCL))
        except FileExistsError:
            pass  # another worker started it
        else:
            log = open(shared / "cold_run.log", "w")
            process = subprocess.Popen(
                [sys.executable, str(Path(__file__).with_name("workflow_runs.py")), str(shared)],
                stdout=log,
                stderr=subprocess.STDOUT,
                start_new_session=True,
            )
            (shared / "cold_run.pid").write_text(str(process.pid))


@pytest.fixture(scope="session")
def completed():
    """(workdir, seconds): the complete cold run of the small config, once for all workers."""
    shared = Path(os.environ[SHARED])
    status = shared / "cold_run.json"
    deadline = time.monotonic() + COLD_RUN_TIMEOUT_S
    while not status.exists():
        assert time.monotonic() < deadline, f"the cold run did not finish; see {shared / 'cold_run.log'}"
        time.sleep(0.2)
    result = json.loads(status.read_text())
    assert result["returncode"] == 0, result["console"]
    return shared / "completed", result["seconds"]


@pytest.fixture
def completed_copy(completed, tmp_path):
    """A copy of the completed run that a test may change, re-run or edit."""
    copy = tmp_path / "completed"
    shutil.copytree(completed[0], copy, symlinks=True)
    return copy
