"""chuteflow: a replication of Baker, Barker & Gray (2016), J. Fluid Mech. 787, 367–395."""

import os

# The solvers factorise many small dense blocks; threaded OpenBLAS only spins on them (a level-32
# Newton step of the full rheology took 30 times the CPU of one thread on a loaded 2-core machine).
# Set before numpy is first imported; an explicit setting of the user wins.
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

__all__ = ["TABLE1", "Material"]


def __getattr__(name: str):
    """``chuteflow.TABLE1``, ``chuteflow.Material`` and ``chuteflow.__version__``
    (:data:`chuteflow.reproducibility.provenance.VERSION`), imported on first use (PEP 562).

    Importing a submodule (the command line, say) then does not import numpy.
    """
    if name == "__version__":
        from chuteflow.reproducibility.provenance import VERSION

        return VERSION
    if name in __all__:
        from chuteflow.physics import material as materials

        return getattr(materials, name)
    raise AttributeError(f"module 'chuteflow' has no attribute {name!r}")
