"""chuteflow: a replication of Baker, Barker & Gray (2016), J. Fluid Mech. 787, 367–395."""

import os

# The solvers factorise many small dense blocks; threaded OpenBLAS only spins on them (a level-32
# Newton step of the full rheology took 30 times the CPU of one thread on a loaded 2-core machine).
# Set before numpy is first imported; an explicit setting of the user wins.
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

__version__ = "0.1.0"
"""The package's version (the distribution's too: ``pyproject.toml`` reads it from here)."""

__all__ = ["TABLE1", "Material"]


def __getattr__(name: str):
    """``chuteflow.TABLE1`` and ``chuteflow.Material``, imported on first use (PEP 562).

    Importing a submodule (the command line, say) then does not import numpy.
    """
    if name in __all__:
        from chuteflow.physics import material as materials

        return getattr(materials, name)
    raise AttributeError(f"module 'chuteflow' has no attribute {name!r}")
