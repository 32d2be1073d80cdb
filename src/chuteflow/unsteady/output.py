"""A finished run as an ``xarray.Dataset``, its netCDF file and its summary.

Variables: ``h`` [m], ``u``, ``v`` [m s⁻¹] on (time, y, x), or (time, x) in one
dimension, at cell centres; ``mass`` [kg, or kg m⁻¹ per metre of width in one dimension]
and ``mass_in`` (cumulative mass in through the x-boundaries) on (time).  Attributes: the
scenario (JSON), the package version, the step count and the wall time.
"""

from pathlib import Path

import numpy as np
import xarray as xr

from chuteflow.reproducibility.artefacts import write_dataset
from chuteflow.reproducibility.provenance import chuteflow_version
from chuteflow.unsteady.grid import velocities
from chuteflow.unsteady.scenario import Scenario
from chuteflow.unsteady.solver import Run

FRONT_THICKNESS_M = 1e-6
"""The front is the largest x with h above this thickness."""


def to_dataset(run: Run, scenario: Scenario) -> xr.Dataset:
    """The fields of ``run`` with coordinates, units and provenance attributes."""
    grid = run.grid
    u, v = velocities(run.frames.transpose(1, 0, 2, 3))
    h = run.frames[:, 0]
    density = scenario.material.bulk_density_kg_m3
    mass_unit = "kg" if grid.two_dimensional else "kg m-1"
    coords = {
        "time": ("time", run.times, {"units": "s", "long_name": "time"}),
        "x": ("x", grid.x, {"units": "m", "long_name": "downslope cell-centre position"}),
    }
    if grid.two_dimensional:
        dims = ("time", "y", "x")
        coords["y"] = ("y", grid.y, {"units": "m", "long_name": "cross-slope cell-centre position"})
        fields = {"h": h, "u": u, "v": v}
    else:
        dims = ("time", "x")
        fields = {"h": h[:, 0], "u": u[:, 0], "v": v[:, 0]}
    names = {"h": "flow thickness", "u": "depth-averaged downslope velocity",
             "v": "depth-averaged cross-slope velocity"}
    data = {
        name: (dims, values, {"units": "m" if name == "h" else "m s-1", "long_name": names[name]})
        for name, values in fields.items()
    }
    data["mass"] = ("time", density * grid.cell_area * h.sum(axis=(1, 2)),
                    {"units": mass_unit, "long_name": "mass in the domain"})
    data["mass_in"] = ("time", density * run.net_inflow,
                       {"units": mass_unit, "long_name": "cumulative mass in through the x-boundaries"})
    attrs = {
        "title": "chuteflow time-dependent depth-averaged mu(I) run, equations (3.7)-(3.9)",
        "chuteflow_version": chuteflow_version(),
        "scenario": scenario.mapping_json,
        "steps": run.steps,
        "wall_seconds": run.seconds,
    }
    return xr.Dataset(data, coords=coords, attrs=attrs)


def write_netcdf(dataset: xr.Dataset, path: str | Path) -> Path:
    """Write ``dataset`` with xarray's scipy engine (netCDF 3, no netCDF4 library needed), atomically."""
    write_dataset(dataset, path)
    return Path(path)


def front_position(dataset: xr.Dataset, frame: int = -1, threshold_m: float = FRONT_THICKNESS_M) -> float | None:
    """The largest cell-centre x with h > ``threshold_m`` in ``frame``, or ``None``."""
    h = dataset["h"].isel(time=frame)
    wet = (h > threshold_m).values
    if wet.ndim == 2:
        wet = wet.any(axis=0)
    return float(dataset["x"].values[wet].max()) if wet.any() else None


def summary(dataset: xr.Dataset) -> dict:
    """The run summary: end time, steps, masses and their change, extreme thickness, front, time."""
    mass = dataset["mass"].values
    mass_in = dataset["mass_in"].values
    change = float((mass[-1] - mass[0]) / mass[0]) if mass[0] > 0.0 else None
    balance_scale = max(mass[0], abs(mass_in[-1]), np.finfo(float).tiny)
    h = dataset["h"].values
    cells = h[0].size
    return {
        "end_time_s": float(dataset["time"].values[-1]),
        "steps": int(dataset.attrs["steps"]),
        "cells": cells,
        "mass_kg_initial": float(mass[0]),
        "mass_kg_final": float(mass[-1]),
        "mass_relative_change": change,
        "mass_kg_in_through_boundaries": float(mass_in[-1]),
        "mass_balance_relative_error": float((mass[-1] - mass[0] - mass_in[-1]) / balance_scale),
        "min_h_m": float(h.min()),
        "max_h_m": float(h.max()),
        "front_x_m": front_position(dataset),
        "seconds": float(dataset.attrs["wall_seconds"]),
        "cell_updates_per_s": cells * int(dataset.attrs["steps"]) / max(dataset.attrs["wall_seconds"], 1e-9),
    }
