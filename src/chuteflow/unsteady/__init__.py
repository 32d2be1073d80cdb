"""Time-dependent two-dimensional depth-averaged μ(I) flow: equations (3.7)–(3.9) with walls.

``simulate(scenario)`` runs a scenario (a :class:`Scenario`, a mapping in the schema of
:mod:`chuteflow.unsteady.scenario`, or the path of a YAML file) and returns an
``xarray.Dataset``.  The modules, one job each: ``scenario`` (YAML → validated frozen
dataclass), ``grid`` (cells and state), ``boundaries`` (ghost cells), ``flux``
(central-upwind transport), ``viscous`` (the stress (3.1) and the wall traction (4.11)),
``sources`` (gravity and implicit basal friction (2.4)–(2.6)), ``solver`` (the time
loop: Strang splitting of the sources around SSP-RK3), ``output`` (Dataset, netCDF, summary),
``stability`` (the linear dispersion
relation) and ``command`` (the ``chuteflow simulate`` sub-command).

Importing the package loads neither the compiled kernels (numba) nor xarray: the solver is
imported by :func:`simulate` and by the first use of :class:`SolverFailure`, so that code
which only reads or analyses runs (the table and figure jobs) does not pay for the compiler.
"""

from __future__ import annotations

import importlib
from collections.abc import Mapping
from pathlib import Path
from typing import TYPE_CHECKING

from chuteflow.unsteady.output import summary, write_netcdf
from chuteflow.unsteady.scenario import Scenario, load_scenario, scenario_from_mapping

if TYPE_CHECKING:
    import xarray as xr

    from chuteflow.unsteady.solver import ProgressCallback, SolverFailure  # noqa: F401

__all__ = [
    "Scenario",
    "SolverFailure",
    "load_scenario",
    "scenario_from_mapping",
    "simulate",
    "summary",
    "write_netcdf",
]


def simulate(
    scenario: Scenario | Mapping | str | Path, progress: ProgressCallback | None = None, threads: int = 1
) -> xr.Dataset:
    """Run ``scenario`` and return its frames as an ``xarray.Dataset`` (see :mod:`.output`).

    ``threads`` share the rows and columns of each sweep of a two-dimensional run (1 to
    numba's ``NUMBA_NUM_THREADS``); the frames do not depend on it.
    """
    from chuteflow.unsteady.output import to_dataset
    from chuteflow.unsteady.solver import run

    if isinstance(scenario, str | Path):
        scenario = load_scenario(scenario)
    elif not isinstance(scenario, Scenario):
        scenario = scenario_from_mapping(scenario)
    return to_dataset(run(scenario, progress, threads), scenario)


def __getattr__(name: str):
    """The solver's names of ``__all__``, imported on first use (module docstring)."""
    if name in ("SolverFailure", "ProgressCallback"):
        return getattr(importlib.import_module("chuteflow.unsteady.solver"), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
