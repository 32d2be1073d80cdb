"""A finished run as an ``xarray.Dataset``, its netCDF file and its summary.

Variables: ``h`` [m], ``u``, ``v`` [m s⁻¹] on (time, y, x), or (time, x) in one
dimension, at cell centres; ``mass`` [kg, or kg m⁻¹ per metre of width in one dimension]
and ``mass_in`` (cumulative mass in through the x-boundaries) on (time).  Attributes: the
scenario (JSON), the package version, the step count and the wall time.
"""

import os
from pathlib import Path

import numpy as np
import xarray as xr
from scipy.io import netcdf_file

from chuteflow.reproducibility.artefacts import write_dataset
from chuteflow.reproducibility.provenance import chuteflow_version
from chuteflow.unsteady.grid import Grid, velocities
from chuteflow.unsteady.scenario import Scenario
from chuteflow.unsteady.solver import Frame, Run

FRONT_THICKNESS_M = 1e-6
"""The front is the largest x with h above this thickness."""


def to_dataset(run: Run, scenario: Scenario) -> xr.Dataset:
    """The fields of ``run`` with coordinates, units and provenance attributes."""
    dataset = _frames_dataset(run.times, run.frames, run.net_inflow, None, run.grid, scenario)
    dataset.attrs.update(steps=run.steps, wall_seconds=run.seconds)
    return dataset


def _frames_dataset(times, frames, net_inflow, steps, grid: Grid, scenario: Scenario) -> xr.Dataset:
    """h, ū, v̄, mass and mass_in of the states ``frames`` (frames, 3, ny, nx) at ``times``, and the
    cumulative ``steps`` at each (left out if ``None``).
    """
    u, v = velocities(frames.transpose(1, 0, 2, 3))
    h = frames[:, 0]
    density = scenario.material.bulk_density_kg_m3
    mass_unit = "kg" if grid.two_dimensional else "kg m-1"
    coords = {
        "time": ("time", times, {"units": "s", "long_name": "time"}),
        "x": ("x", grid.x, {"units": "m", "long_name": "downslope cell-centre position"}),
    }
    if grid.two_dimensional:
        dims = ("time", "y", "x")
        coords["y"] = ("y", grid.y, {"units": "m", "long_name": "cross-slope cell-centre position"})
        fields = {"h": h, "u": u, "v": v}
    else:
        dims = ("time", "x")
        fields = {"h": h[:, 0], "u": u[:, 0], "v": v[:, 0]}
    names = {
        "h": "flow thickness",
        "u": "depth-averaged downslope velocity",
        "v": "depth-averaged cross-slope velocity",
    }
    data = {
        name: (dims, values, {"units": "m" if name == "h" else "m s-1", "long_name": names[name]})
        for name, values in fields.items()
    }
    data["mass"] = (
        "time",
        density * grid.cell_area * h.sum(axis=(1, 2)),
        {"units": mass_unit, "long_name": "mass in the domain"},
    )
    data["mass_in"] = (
        "time",
        density * np.asarray(net_inflow),
        {"units": mass_unit, "long_name": "cumulative mass in through the x-boundaries"},
    )
    if steps is not None:
        data["steps"] = ("time", np.asarray(steps, dtype=np.int32), {"long_name": "time steps taken since t = 0"})
    attrs = {
        "title": "chuteflow time-dependent depth-averaged mu(I) run, equations (3.7)-(3.9)",
        "chuteflow_version": chuteflow_version(),
        "scenario": scenario.mapping_json,
    }
    return xr.Dataset(data, coords=coords, attrs=attrs)


class FrameFile:
    """A netCDF 3 file the frames of a run go to as they are computed (memory does not grow with them).

    The file is created by xarray's scipy engine with the first frame and an unlimited time
    dimension; every later frame is appended as one record (the classic format keeps the
    records of all time-dependent variables one after another at the end of the file), then the
    record count in the header is updated, each followed by ``fsync``.  At every moment the file
    is therefore a valid netCDF file of all completed frames, also after a SIGKILL.
    """

    def __init__(self, path: Path, grid: Grid, scenario: Scenario):
        self.path, self.grid, self.scenario = Path(path), grid, scenario
        with netcdf_file(self.path, "r", mmap=False) as reader:
            self.layout = [
                (name, var.data.dtype.newbyteorder(">"), var.data.shape[1:])
                for name, var in reader.variables.items()
                if var.isrec
            ]
            self.records = reader._recs  # noqa: SLF001 (the record count of the header)

    @classmethod
    def create(cls, path: str | Path, frame: Frame, grid: Grid, scenario: Scenario) -> "FrameFile":
        """A new file at ``path`` (replacing any) holding ``frame``."""
        dataset = _frames_dataset(np.array([frame.t]), frame.q[None], [frame.net_inflow], [frame.steps], grid, scenario)
        dataset.to_netcdf(path, engine="scipy", unlimited_dims=["time"])
        return cls(Path(path), grid, scenario)

    @classmethod
    def resume(cls, path: str | Path, scenario: Scenario) -> tuple["FrameFile", Frame]:
        """The file of an earlier, stopped run of ``scenario`` and its last frame (the state to go on from)."""
        grid = Grid.of(scenario.domain)
        with xr.open_dataset(path, engine="scipy") as dataset:
            if dataset.attrs.get("scenario") != scenario.mapping_json:
                raise ValueError(f"--resume: {path} holds a run of another scenario")
            last = dataset.isel(time=-1)
            h, u, v = (np.asarray(last[name].values, dtype=float).reshape(grid.ny, grid.nx) for name in "huv")
            frame = Frame(
                float(last["time"]),
                np.stack([h, h * u, h * v]),
                int(last["steps"]),
                float(last["mass_in"]) / scenario.material.bulk_density_kg_m3,
            )
        return cls(Path(path), grid, scenario), frame

    def append(self, frame: Frame) -> None:
        """Add ``frame`` as the next record: data first, then the record count, each made durable."""
        values = _frames_dataset(
            np.array([frame.t]), frame.q[None], [frame.net_inflow], [frame.steps], self.grid, self.scenario
        )
        padded = len(self.layout) > 1
        record = bytearray()
        for name, dtype, shape in self.layout:
            chunk = np.asarray(values[name].values, dtype=dtype).reshape(shape).tobytes()
            record += chunk + (b"\0" * (-len(chunk) % 4) if padded else b"")
        with open(self.path, "r+b") as stream:
            stream.seek(0, os.SEEK_END)
            stream.write(record)
            stream.flush()
            os.fsync(stream.fileno())
            self.records += 1
            stream.seek(4)  # numrecs, after the magic number: a big-endian 32-bit integer
            stream.write(self.records.to_bytes(4, "big"))
            stream.flush()
            os.fsync(stream.fileno())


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


def summary(dataset: xr.Dataset, seconds: float | None = None) -> dict:
    """The run summary: end time, steps, masses and their change, extreme thickness, front, time.

    ``dataset`` is a run's Dataset or its file opened lazily (one frame is loaded at a time);
    the steps come from the ``steps`` attribute or the last ``steps`` record, the time from the
    ``wall_seconds`` attribute unless ``seconds`` is given.
    """
    mass = dataset["mass"].values
    mass_in = dataset["mass_in"].values
    change = float((mass[-1] - mass[0]) / mass[0]) if mass[0] > 0.0 else None
    balance_scale = max(mass[0], abs(mass_in[-1]), np.finfo(float).tiny)
    low, high = np.inf, -np.inf
    for k in range(dataset.sizes["time"]):
        frame = dataset["h"].isel(time=k).values
        low, high = min(low, float(frame.min())), max(high, float(frame.max()))
    cells = frame.size
    steps = int(dataset.attrs["steps"]) if "steps" in dataset.attrs else int(dataset["steps"].values[-1])
    seconds = float(dataset.attrs["wall_seconds"]) if seconds is None else seconds
    return {
        "end_time_s": float(dataset["time"].values[-1]),
        "steps": steps,
        "cells": cells,
        "mass_kg_initial": float(mass[0]),
        "mass_kg_final": float(mass[-1]),
        "mass_relative_change": change,
        "mass_kg_in_through_boundaries": float(mass_in[-1]),
        "mass_balance_relative_error": float((mass[-1] - mass[0] - mass_in[-1]) / balance_scale),
        "min_h_m": low,
        "max_h_m": high,
        "front_x_m": front_position(dataset),
        "seconds": seconds,
        "cell_updates_per_s": cells * steps / max(seconds, 1e-9),
    }
