"""A run's frames as netCDF, as an ``xarray.Dataset``, and its summary.

Variables: ``h`` [m], ``u``, ``v`` [m s⁻¹] on (time, y, x), or (time, x) in one
dimension, at cell centres; ``mass`` [kg, or kg m⁻¹ per metre of width in one dimension]
and ``mass_in`` (cumulative mass in through the x-boundaries) on (time).  Attributes: the
scenario (JSON) and the package version.

A run has one file, which also holds ``steps`` (the steps taken since t = 0) on (time):
:class:`FrameFile` writes it frame by frame as ``chuteflow simulate`` computes them,
:class:`RunFrames` all at once for the pipeline, both with
:mod:`chuteflow.reproducibility.netcdf3` alone (so neither imports xarray and pandas, once
about half of the command's start-up, nor ``scipy.io``), and the bytes are those xarray's
scipy engine writes for the same Dataset.  The Dataset :func:`simulate
<chuteflow.unsteady.solver.simulate>` returns has the total step count and the wall time as
attributes instead.  xarray is imported by the functions that return or take a Dataset.
"""

from __future__ import annotations

import math
import os
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from chuteflow.reproducibility import netcdf3
from chuteflow.reproducibility.artefacts import atomic_write, write_dataset
from chuteflow.reproducibility.provenance import VERSION
from chuteflow.unsteady.grid import Grid, velocities
from chuteflow.unsteady.scenario import Scenario

if TYPE_CHECKING:
    import xarray as xr

    from chuteflow.unsteady.solver import Frame, Run

FRONT_THICKNESS_M = 1e-6
"""The front is the largest x with h above this thickness."""


def to_dataset(run: Run, scenario: Scenario) -> xr.Dataset:
    """The fields of ``run`` with coordinates, units and provenance attributes."""
    dataset = _dataset(*_frame_variables(run.times, run.frames, run.net_inflow, None, run.grid, scenario))
    dataset.attrs.update(steps=int(run.steps[-1]), wall_seconds=run.seconds)
    return dataset


@dataclass(frozen=True)
class RunFrames:
    """A finished run of ``scenario`` as the file :class:`FrameFile` writes, all frames at once.

    ``to_netcdf(path)`` is the method of an ``xarray.Dataset`` that
    :func:`~chuteflow.reproducibility.artefacts.write_dataset` calls, so the pipeline writes a
    run's file as it writes any Dataset (atomically) without importing xarray: the file of a
    pipeline run is the file of ``chuteflow simulate`` (each frame's step count, no wall time,
    so the same run gives the same bytes).
    """

    run: Run
    scenario: Scenario

    def to_netcdf(self, path: str | Path, engine: str = "scipy") -> None:
        """Write the file (netCDF 3; ``engine`` is xarray's name for the writer of these bytes,
        and the only one).
        """
        if engine != "scipy":
            raise ValueError(f"engine = {engine!r}: a run's file is netCDF 3, the bytes of xarray's 'scipy' engine")
        _write_file(path, *self._variables())

    def dataset(self) -> xr.Dataset:
        """The Dataset the file holds (what reading it gives)."""
        return _dataset(*self._variables())

    def _variables(self) -> tuple[dict, dict, dict]:
        run = self.run
        return _frame_variables(run.times, run.frames, run.net_inflow, run.steps, run.grid, self.scenario)


DIRECT_XARRAY = "2026.9."
"""The xarray release (``constraints.txt``) whose ``Dataset._construct_direct`` :func:`_dataset` calls."""


def _dataset(coords: dict, data: dict, attrs: dict) -> xr.Dataset:
    """``xarray.Dataset(data, coords=coords, attrs=attrs)`` of the variables of :func:`_frame_variables`.

    The public constructor merges and aligns its arguments and builds each coordinate's index
    through that machinery: 0.45 ms in a warm process, and 1.4–1.6 ms after 50 ms of idling, as
    in the first run of a process (2026-12-25, ``machine_unit_s`` 1.5–2.0, the 200-cell dam break
    of ``benchmarks/bench_peers.py``).  These variables agree by construction (one length per
    dimension, each dimension a coordinate), so with the xarray release :data:`DIRECT_XARRAY`
    they are joined as xarray joins the Datasets it derives: public ``Variable``,
    ``IndexVariable`` and ``PandasIndex`` objects, put together by the private
    ``Dataset._construct_direct`` (0.6–0.85 ms after the same idling).  In the peers' own
    ``chuteflow_run.py`` on 200 cells, :func:`~chuteflow.unsteady.solver.simulate` then took
    2.03 ms against 2.64 ms, medians of 16 interleaved processes.  Each coordinate variable is
    made by its index (``Index.create_variables``), so that the two share one ``pandas.Index``
    as in the Datasets xarray builds, instead of each building its own: at 200 cells 1.06
    against 1.12 ms, medians of 30 interleaved processes, faster in 22 of the 30 pairs
    (2026-12-25, ``machine_unit_s`` about 0.95).  Each index wraps the named ``pandas.Index`` of
    the values, with their dtype, as ``PandasIndex(values, name)`` derives them
    (``fastpath=True``), not through that derivation's casts and copy: at 200 cells 1.23 against
    1.27 ms, 30 interleaved pairs, faster in 21 (2026-12-25, ``machine_unit_s`` 1.15).  With any other release the
    public constructor builds the Dataset, and ``tests/unit/unsteady/test_output.py`` fails until
    the two have been checked identical there (variables, their order, indexes and attributes).
    """
    import xarray as xr

    if not xr.__version__.startswith(DIRECT_XARRAY):
        return xr.Dataset(data, coords=coords, attrs=attrs)
    import pandas as pd
    from xarray.indexes import PandasIndex

    variables = {name: xr.Variable(dims, values, meta) for name, (dims, values, meta) in data.items()}
    indexes = {  # the named pandas.Index and dtype that PandasIndex(values, name) derives from float values
        name: PandasIndex(pd.Index(values, name=name), name, values.dtype, fastpath=True)
        for name, (_, values, _) in coords.items()
    }
    for name, (dims, values, meta) in coords.items():  # each wraps its index's pandas.Index, as xarray's own do
        variables.update(indexes[name].create_variables({name: xr.Variable(dims, values, meta)}))
    sizes = {}  # in the order the variables first use them, as the constructor orders them
    for variable in variables.values():
        sizes.update(zip(variable.dims, variable.shape, strict=True))
    return xr.Dataset._construct_direct(variables, set(coords), sizes, dict(attrs), indexes)  # noqa: SLF001


def _frame_variables(times, frames, net_inflow, steps, grid: Grid, scenario: Scenario) -> tuple[dict, dict, dict]:
    """(coordinates, data variables, global attributes) of the states ``frames`` (frames, 3, ny,
    nx) at ``times``, each variable as xarray takes it, (dims, values, attributes): h, ū, v̄,
    mass, mass_in, and the cumulative ``steps`` at each time (left out if ``None``).
    """
    u, v = velocities(frames.transpose(1, 0, 2, 3))
    h = frames[:, 0]
    density = scenario.material.bulk_density_kg_m3
    mass_unit = "kg" if grid.two_dimensional else "kg m-1"
    coords = {
        "time": ("time", np.asarray(times, dtype=float), {"units": "s", "long_name": "time"}),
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
        density * np.asarray(net_inflow, dtype=float),
        {"units": mass_unit, "long_name": "cumulative mass in through the x-boundaries"},
    )
    if steps is not None:
        data["steps"] = ("time", np.asarray(steps, dtype=np.int32), {"long_name": "time steps taken since t = 0"})
    attrs = {
        "title": "chuteflow time-dependent depth-averaged mu(I) run, equations (3.7)-(3.9)",
        "chuteflow_version": VERSION,
        "scenario": scenario.mapping_json,
    }
    return coords, data, attrs


class FrameFile:
    """A netCDF 3 file the frames of a run go to as they are computed (memory does not grow with them).

    The file is created with the first frame and an unlimited time dimension, byte for byte
    the file xarray's scipy engine writes for the Dataset of those variables (the Dataset
    :meth:`RunFrames.dataset` gives: each frame's step count as a variable, no wall time).
    Every later frame is written as one record after the records the header counts (the classic
    format keeps the records of all time-dependent variables one after another at the end of
    the file), any bytes beyond it are cut, and then the record count in the header is updated,
    each followed by ``fsync``.  At every moment the file is therefore a valid netCDF file of all
    completed frames, also after a SIGKILL, and a record written but not yet counted when the
    run was killed is overwritten by the next one after ``--resume``.
    """

    def __init__(self, path: Path, grid: Grid, scenario: Scenario):
        self.path, self.grid, self.scenario = Path(path), grid, scenario
        header = netcdf3.header(self.path)
        self.layout = [(name, var.dtype, var.shape) for name, var in header.variables.items() if var.is_record]
        self.records, self.record_size, self.records_start = header.records, header.record_size, header.records_start
        if sum(dtype.itemsize * math.prod(shape) for _, dtype, shape in self.layout) != self.record_size:
            raise ValueError(f"{self.path}: its records are padded; a run's file has 8- and 4-byte values only")

    @classmethod
    def create(cls, path: str | Path, frame: Frame, grid: Grid, scenario: Scenario) -> FrameFile:
        """A new file at ``path`` (replacing any; its folder made if missing) holding ``frame``,
        written atomically: a run stopped, or killed, while it is written leaves no file or the
        old one, never a part of a header.
        """
        atomic_write(Path(path), lambda temporary: _write_file(temporary, *_one_frame(frame, grid, scenario)))
        return cls(Path(path), grid, scenario)

    @classmethod
    def resume(cls, path: str | Path, scenario: Scenario) -> tuple[FrameFile, Frame]:
        """The file of an earlier, stopped run of ``scenario`` and its last frame (the state to go on from)."""
        from chuteflow.unsteady.solver import Frame

        grid = Grid.of(scenario.domain)
        header = netcdf3.header(path)
        if header.attributes.get("scenario") != scenario.mapping_json:
            raise ValueError(f"--resume: {path} holds a run of another scenario")
        frames = netcdf3.records(path, header)  # mapped: only the last frame is read
        if not len(frames):
            raise ValueError(f"--resume: {path} holds no complete frame; run without --resume to start again")
        last = frames[-1]
        h, u, v = (np.asarray(last[name], dtype=float).reshape(grid.ny, grid.nx) for name in "huv")
        frame = Frame(
            float(last["time"]),
            np.stack([h, h * u, h * v]),
            int(last["steps"]),
            float(last["mass_in"]) / scenario.material.bulk_density_kg_m3,
        )
        return cls(Path(path), grid, scenario), frame

    def append(self, frame: Frame) -> None:
        """Add ``frame`` as the next record: data first, then the record count, each made durable."""
        coords, data, _ = _one_frame(frame, self.grid, self.scenario)
        variables = {**coords, **data}
        record = b"".join(
            np.asarray(variables[name][1], dtype=dtype).reshape(shape).tobytes() for name, dtype, shape in self.layout
        )
        with open(self.path, "r+b") as stream:
            stream.seek(self.records_start + self.records * self.record_size)
            stream.write(record)
            stream.truncate()
            stream.flush()
            os.fsync(stream.fileno())
            self.records += 1
            stream.seek(4)  # numrecs, after the magic number: a big-endian 32-bit integer
            stream.write(self.records.to_bytes(4, "big"))
            stream.flush()
            os.fsync(stream.fileno())

    def last_time(self) -> float:
        """The time of the last frame in the file."""
        return float(netcdf3.records(self.path)["time"][-1])

    def summary(self, seconds: float) -> dict:
        """:func:`summary` of the frames in the file, read one at a time, with ``seconds`` as the run time."""
        header = netcdf3.header(self.path)
        frames = netcdf3.records(self.path, header)  # mapped: a frame is read when it is used
        return _summary(
            frames["time"][-1],
            int(frames["steps"][-1]),
            frames["mass"],
            frames["mass_in"],
            (frames["h"][k] for k in range(len(frames))),
            netcdf3.fixed(self.path, header, "x"),
            seconds,
        )


def _write_file(path: str | Path, coords: dict, data: dict, attrs: dict) -> None:
    """The netCDF file of :func:`_frame_variables`' variables at ``path``, with an unlimited time
    dimension: the bytes xarray's scipy engine writes for their Dataset (dimensions in the order
    the variables use them, each float variable's ``_FillValue`` NaN of its own type after its
    other attributes).
    """
    variables = {}
    dimensions = {}
    for name, (dims, values, variable_attrs) in {**data, **coords}.items():
        dims = (dims,) if isinstance(dims, str) else dims
        values = np.asarray(values)
        for axis, dim in enumerate(dims):
            dimensions.setdefault(dim, None if dim == "time" else values.shape[axis])
        if values.dtype.kind == "f":  # as xarray writes floats
            variable_attrs = {**variable_attrs, "_FillValue": values.dtype.type(np.nan)}
        variables[name] = (dims, values, variable_attrs)
    netcdf3.write(path, dimensions, variables, attrs)


def _one_frame(frame: Frame, grid: Grid, scenario: Scenario) -> tuple[dict, dict, dict]:
    """:func:`_frame_variables` of the single ``frame``."""
    return _frame_variables([frame.t], frame.q[None], [frame.net_inflow], [frame.steps], grid, scenario)


def write_netcdf(dataset: xr.Dataset, path: str | Path) -> Path:
    """Write ``dataset`` with xarray's scipy engine (netCDF 3, no netCDF4 library needed), atomically."""
    write_dataset(dataset, path)
    return Path(path)


def front_position(dataset: xr.Dataset, frame: int = -1, threshold_m: float = FRONT_THICKNESS_M) -> float | None:
    """The largest cell-centre x with h > ``threshold_m`` in ``frame``: ``None`` if no cell is that
    thick, or if the last cell is (the flow fills the domain to its downstream end, as in a
    periodic or fed chute, so there is no front inside it).
    """
    return _front(dataset["h"].isel(time=frame).values, dataset["x"].values, threshold_m)


def _front(h: np.ndarray, x: np.ndarray, threshold_m: float = FRONT_THICKNESS_M) -> float | None:
    """:func:`front_position` of ``h`` on ([y,] x) at the cell centres ``x``."""
    wet = h > threshold_m
    if wet.ndim == 2:
        wet = wet.any(axis=0)
    return float(x[wet].max()) if wet.any() and not wet[-1] else None


def summary(dataset: xr.Dataset, seconds: float | None = None) -> dict:
    """The run summary: end time, steps, masses and their change, extreme thickness, front, time.

    ``dataset`` is a run's Dataset or its file opened lazily (one frame is loaded at a time);
    the steps come from the ``steps`` attribute or the last ``steps`` record, the time from the
    ``wall_seconds`` attribute unless ``seconds`` is given.
    """
    h = dataset["h"]
    return _summary(
        dataset["time"].values[-1],
        int(dataset.attrs["steps"]) if "steps" in dataset.attrs else int(dataset["steps"].values[-1]),
        dataset["mass"].values,
        dataset["mass_in"].values,
        (h.isel(time=k).values for k in range(dataset.sizes["time"])),
        dataset["x"].values,
        float(dataset.attrs["wall_seconds"]) if seconds is None else seconds,
    )


def _summary(end_time, steps: int, mass, mass_in, frames: Iterable[np.ndarray], x, seconds: float) -> dict:
    """:func:`summary` of the masses and cumulative inflow on (time) and the h of each frame, in order."""
    change = float((mass[-1] - mass[0]) / mass[0]) if mass[0] > 0.0 else None
    balance_scale = max(mass[0], abs(mass_in[-1]), np.finfo(float).tiny)
    low, high = np.inf, -np.inf
    for frame in frames:
        low, high = min(low, float(frame.min())), max(high, float(frame.max()))
    cells = frame.size
    return {
        "end_time_s": float(end_time),
        "steps": steps,
        "cells": cells,
        "mass_kg_initial": float(mass[0]),
        "mass_kg_final": float(mass[-1]),
        "mass_relative_change": change,
        "mass_kg_in_through_boundaries": float(mass_in[-1]),
        "mass_balance_relative_error": float((mass[-1] - mass[0] - mass_in[-1]) / balance_scale),
        "min_h_m": low,
        "max_h_m": high,
        "front_x_m": _front(np.asarray(frame), x),
        "seconds": seconds,
        "cell_updates_per_s": cells * steps / max(seconds, 1e-9),
    }
