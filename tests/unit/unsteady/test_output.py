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
