"""Shared fixtures: one cold run of the workflow on a small config, used by every end-to-end test."""

import os
import time

# As chuteflow sets it for its users: one OpenBLAS thread (threaded BLAS only spins on the
# solvers' small dense blocks). The tests import numpy before chuteflow, so it is set here.
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import pytest  # noqa: E402

from workflow_runs import make_workdir, small_config, snakemake  # noqa: E402


def pytest_collection_modifyitems(items):
    """Tests that use the shared cold run go to one xdist worker, so the run is made once."""
    for item in items:
        if "completed" in item.fixturenames:
            item.add_marker(pytest.mark.xdist_group("completed"))


@pytest.fixture(scope="session")
def completed(tmp_path_factory):
    """A workdir after a complete cold run of the small config, and the seconds it took.

    Tests that change it work on a copy (``shutil.copytree``), or restore what they edit.
    """
    workdir = make_workdir(tmp_path_factory.mktemp("complete"), small_config())
    start = time.perf_counter()
    run = snakemake(workdir)
    assert run.returncode == 0, run.stderr[-3000:]
    return workdir, time.perf_counter() - start
