"""``chuteflow.unsteady.output`` and the package's imports: reading runs needs no compiler."""

import subprocess
import sys


def test_reading_and_analysing_runs_does_not_load_the_compiled_kernels():
    """The table and figure jobs read runs (front positions, summaries) and never step one; the
    solver, and with it numba, is imported only by ``simulate`` and ``SolverFailure``.
    """
    code = (
        "import sys; import chuteflow.unsteady, chuteflow.unsteady.output, chuteflow.studies.claims; "
        "print('numba' in sys.modules); chuteflow.unsteady.SolverFailure; print('numba' in sys.modules)"
    )
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert result.stdout.split() == ["False", "True"]


def test_importing_simulate_loads_the_compiled_time_loop():
    """As a Fortran extension is loaded at import, so that a run's first step costs what the others do."""
    code = "import sys; from chuteflow.unsteady import simulate; print('numba' in sys.modules, callable(simulate))"
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert result.stdout.split() == ["True", "True"]
