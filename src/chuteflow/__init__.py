"""chuteflow: a replication of Baker, Barker & Gray (2016), J. Fluid Mech. 787, 367–395."""

__all__ = ["TABLE1", "Material"]


def __getattr__(name: str):
    """``chuteflow.TABLE1`` and ``chuteflow.Material``, imported on first use (PEP 562).

    Importing a submodule (the command line, say) then does not import numpy.
    """
    if name in __all__:
        from chuteflow import materials

        return getattr(materials, name)
    raise AttributeError(f"module 'chuteflow' has no attribute {name!r}")
