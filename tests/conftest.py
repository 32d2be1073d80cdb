"""Shared fixtures: one cold run of the workflow on a small config, used by every end-to-end test.

The run is made once per test session, also with several xdist workers: the first worker to
ask builds it in the session's shared temporary folder, the others wait for it. Tests read it
(``completed``) or work on a copy of it (``completed_copy``), never change it.
"""

import json
import os
import shutil
import time

# As chuteflow sets it for its users: one OpenBLAS thread (threaded BLAS only spins on the
# solvers' small dense blocks). The tests import numpy before chuteflow, so it is set here.
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import pytest  # noqa: E402

from workflow_runs import make_workdir, small_config, snakemake_process  # noqa: E402

COLD_RUN_TIMEOUT_S = 900
"""How long a worker waits for another worker's cold run."""


@pytest.fixture(scope="session")
def completed(tmp_path_factory, worker_id):
    """(workdir, seconds): a complete cold run of the small config, made once for all workers."""
    shared = tmp_path_factory.getbasetemp()
    if worker_id != "master":
        shared = shared.parent
    workdir, status = shared / "completed", shared / "completed.json"
    try:
        os.close(os.open(shared / "completed.lock", os.O_CREAT | os.O_EXCL))
    except FileExistsError:
        deadline = time.monotonic() + COLD_RUN_TIMEOUT_S
        while not status.exists():
            assert time.monotonic() < deadline, "another worker's cold run did not finish"
            time.sleep(0.2)
    else:
        make_workdir(workdir, small_config())
        start = time.perf_counter()
        run = snakemake_process(workdir)
        result = {"returncode": run.returncode, "seconds": time.perf_counter() - start,
                  "stderr": run.stderr[-3000:]}
        status.write_text(json.dumps(result))
    result = json.loads(status.read_text())
    assert result["returncode"] == 0, result["stderr"]
    return workdir, result["seconds"]


@pytest.fixture
def completed_copy(completed, tmp_path):
    """A copy of the completed run that a test may change, re-run or edit."""
    copy = tmp_path / "completed"
    shutil.copytree(completed[0], copy, symlinks=True)
    return copy
