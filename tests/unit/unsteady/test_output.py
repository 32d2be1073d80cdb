"""``chuteflow.unsteady.output``: one file for a run, and the imports (reading runs needs no compiler)."""

import subprocess
import sys

import pytest
import xarray as xr
import yaml

from chuteflow.cli import main
from chuteflow.unsteady import scenario_from_mapping
from chuteflow.unsteady.output import DIRECT_XARRAY, RunFrames, _frame_variables, to_dataset
from chuteflow.unsteady.solver import run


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


def test_the_first_use_of_simulate_warms_up_once():
    code = (
        "import chuteflow.unsteady as package, chuteflow.unsteady.solver as solver\n"
        "calls = []\n"
        "warm_up = solver.warm_up\n"
        "solver.warm_up = lambda: calls.append(1) or warm_up()\n"
        "package.simulate; package.simulate\n"
        "from chuteflow.unsteady import simulate\n"
        "print(len(calls), simulate is solver.simulate)"
    )
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert result.stdout.split() == ["1", "True"]


SCENARIO = {
    "slope_deg": 26.0,
    "basal_friction": "pouliquen",
    "viscous": True,
    "domain": {
        "length_m": 0.1,
        "width_m": 0.02,
        "cells_x": 10,
        "cells_y": 4,
        "x_boundary": "closed",
        "walls": "no-slip",
    },
    "initial": {"kind": "dam_break", "thickness_m": 0.005, "dam_position_m": 0.05},
    "end_time_s": 0.05,
    "output_interval_s": 0.025,
}


def test_a_run_written_at_once_is_the_file_chuteflow_simulate_writes_frame_by_frame(tmp_path):
    """The pipeline's run files (RunFrames) and the command's (FrameFile): the same bytes, those
    xarray writes for the Dataset, and no wall time in them, so a rerun gives the same file.
    """
    path = tmp_path / "run.yaml"
    path.write_text(yaml.safe_dump(SCENARIO))
    scenario = scenario_from_mapping(SCENARIO)
    frames = RunFrames(run(scenario), scenario)
    frames.to_netcdf(tmp_path / "at_once.nc")
    RunFrames(run(scenario), scenario).to_netcdf(tmp_path / "again.nc")
    assert main(["simulate", str(path), "--out", str(tmp_path / "command.nc")]) == 0
    frames.dataset().to_netcdf(tmp_path / "xarray.nc", engine="scipy", unlimited_dims=["time"])
    written = (tmp_path / "at_once.nc").read_bytes()
    assert written == (tmp_path / "again.nc").read_bytes() == (tmp_path / "command.nc").read_bytes()
    assert written == (tmp_path / "xarray.nc").read_bytes()  # what xarray's scipy engine writes
    xr.testing.assert_identical(xr.load_dataset(tmp_path / "at_once.nc", engine="scipy"), frames.dataset())
    with pytest.raises(ValueError, match="engine = 'netcdf4'"):
        frames.to_netcdf(tmp_path / "other.nc", engine="netcdf4")


ONE_DIMENSIONAL = {"length_m": 0.1, "cells_x": 10, "x_boundary": "closed"}


@pytest.mark.parametrize("domain", [ONE_DIMENSIONAL, SCENARIO["domain"]], ids=["1-D", "2-D"])
def test_a_runs_dataset_is_the_one_xarrays_constructor_builds(domain):
    """``_dataset`` joins the variables through xarray's private ``Dataset._construct_direct`` for
    the release pinned in constraints.txt: the result, its indexes included, is the Dataset of
    the public constructor, and a new release fails here until that has been checked again.
    """
    mapping = {**SCENARIO, "domain": domain}
    scenario = scenario_from_mapping(mapping)
    result = run(scenario)
    coords, data, attrs = _frame_variables(result.times, result.frames, result.net_inflow, None, result.grid, scenario)
    public = xr.Dataset(data, coords=coords, attrs=attrs)
    public.attrs.update(steps=int(result.steps[-1]), wall_seconds=result.seconds)
    dataset = to_dataset(result, scenario)
    xr.testing.assert_identical(dataset, public)
    assert list(dataset.variables) == list(public.variables) and list(dataset.dims) == list(public.dims)
    for name, index in public.xindexes.items():
        made = dataset.xindexes[name]
        assert type(made) is type(index) and made.equals(index) and made.dim == index.dim
        assert type(made.index) is type(index.index) and made.index.name == index.index.name == name
        assert made.index.dtype == index.index.dtype and made.coord_dtype == index.coord_dtype
    assert "x" not in dataset.sel(x=0.05, method="nearest").h.dims  # the index selects by label
    assert xr.__version__.startswith(DIRECT_XARRAY), f"xarray {xr.__version__}: check _dataset against it, then pin"


def test_the_solver_names_are_listed_before_they_are_loaded():
    code = (
        "import sys, chuteflow.unsteady as u; "
        "print({'simulate', 'SolverFailure'} <= set(dir(u)), 'numba' in sys.modules)"
    )
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert result.stdout.split() == ["True", "False"]
