"""Time-dependent two-dimensional depth-averaged μ(I) flow: equations (3.7)–(3.9) with walls.

``simulate(scenario)`` (:func:`chuteflow.unsteady.solver.simulate`) runs a scenario (a
:class:`Scenario`, a mapping in the schema of :mod:`chuteflow.unsteady.scenario`, or the path of
a YAML file) and returns an ``xarray.Dataset``.  The modules, one job each: ``scenario`` (YAML
→ validated frozen dataclass), ``grid`` (cells and state), ``boundaries`` (ghost cells),
``flux`` (central-upwind transport), ``viscous`` (the stress (3.1), the wall traction
(4.11), and the column operator that steps the cross-channel stress implicitly), ``sources``
(gravity and implicit basal friction (2.4)–(2.6)), ``solver`` (the time loop: Strang splitting
of the sources around an SSP Runge–Kutta step), ``output`` (netCDF, Dataset, summary),
``stability`` (the linear dispersion relation) and ``kernels`` (their compiled loops); the
``chuteflow simulate`` command is :mod:`chuteflow.cli.simulate`.

Importing the package loads neither the compiled kernels (numba) nor xarray, so that code
which only reads or analyses runs (the table and figure jobs) does not pay for the compiler.
The solver's names, ``simulate`` among them, are imported from :mod:`.solver` when they are
first used: ``from chuteflow.unsteady import simulate`` loads the compiled time loop, as
importing a Fortran extension loads it, and xarray, whose Dataset it returns, and makes one
tiny run (:func:`.solver.warm_up`), so that the first run of a process costs what the others do.
"""

import importlib

from chuteflow.unsteady.output import summary, write_netcdf
from chuteflow.unsteady.scenario import Scenario, load_scenario, scenario_from_mapping

__all__ = [
    "Scenario",
    "SolverFailure",
    "load_scenario",
    "scenario_from_mapping",
    "simulate",
    "summary",
    "write_netcdf",
]

_SOLVER_NAMES = ("simulate", "SolverFailure", "ProgressCallback")
"""Names of :mod:`.solver` this package gives on first use (module docstring)."""


def __dir__() -> list[str]:
    """The module's names with the solver's it gives on first use (for ``dir`` and completion)."""
    return sorted({*globals(), *_SOLVER_NAMES})


def __getattr__(name: str):
    """A solver name on its first use, kept as the package's own from then on (so that the
    solver is imported, and :func:`.solver.warm_up` run, once).
    """
    if name in _SOLVER_NAMES:
        solver = importlib.import_module("chuteflow.unsteady.solver")
        if name == "simulate":
            solver.warm_up()
        globals()[name] = getattr(solver, name)
        return globals()[name]
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
