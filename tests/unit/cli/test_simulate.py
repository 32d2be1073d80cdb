"""``chuteflow simulate``: the netCDF file, the JSON summary and the exit codes."""

import json
import re
import signal
import subprocess
import sys
import time

import numpy as np
import pytest
import xarray as xr
from numba import config as numba_config

from chuteflow.cli import main
from chuteflow.cli import simulate as simulate_command
from chuteflow.unsteady import SolverFailure, kernels, load_scenario, scenario_from_mapping, simulate, solver, summary
from chuteflow.unsteady.grid import Grid, initial_state
from chuteflow.unsteady.output import FrameFile
from chuteflow.unsteady.solver import Model

SCENARIO = """\
slope_deg: 26.0
basal_friction: pouliquen
viscous: true
domain: {length_m: 0.1, width_m: 0.02, cells_x: 10, cells_y: 4, x_boundary: closed, walls: no-slip}
initial: {kind: dam_break, thickness_m: 0.005, dam_position_m: 0.05}
end_time_s: 0.05
output_interval_s: 0.025
"""

SUMMARY_KEYS = {
    "end_time_s",
    "steps",
    "mass_kg_initial",
    "mass_kg_final",
    "mass_relative_change",
    "min_h_m",
    "max_h_m",
    "front_x_m",
    "seconds",
}


def test_simulate_writes_netcdf_and_one_json_object(tmp_path, capsys):
    scenario = tmp_path / "run.yaml"
    scenario.write_text(SCENARIO)
    out = tmp_path / "run.nc"
    assert main(["simulate", str(scenario), "--out", str(out), "--json"]) == 0
    result = json.loads(capsys.readouterr().out)
    assert SUMMARY_KEYS <= set(result)
    assert result["end_time_s"] == 0.05 and abs(result["mass_relative_change"]) < 1e-12
    with xr.open_dataset(out, engine="scipy") as ds:
        assert ds["h"].dims == ("time", "y", "x") and ds["h"].attrs["units"] == "m"
        assert ds["u"].attrs["units"] == ds["v"].attrs["units"] == "m s-1"
        assert ds["x"].attrs["units"] == "m" and np.allclose(ds["x"].values, 0.005 + 0.01 * np.arange(10))
        assert json.loads(ds.attrs["scenario"])["initial"]["kind"] == "dam_break"
        assert ds.attrs["chuteflow_version"]
        assert ds["time"].values.tolist() == [0.0, 0.025, 0.05]


def test_the_file_holds_the_dataset_simulate_returns(tmp_path, capsys):
    """The file, written without xarray, reads back as the Dataset of the Python API, with each
    frame's step count as a variable instead of the total as an attribute; the summaries agree.
    """
    scenario = tmp_path / "run.yaml"
    scenario.write_text(SCENARIO)
    out = tmp_path / "run.nc"
    assert main(["simulate", str(scenario), "--out", str(out), "--json"]) == 0
    printed = json.loads(capsys.readouterr().out)
    expected = simulate(scenario)
    with xr.open_dataset(out, engine="scipy") as written:
        assert int(written["steps"][-1]) == expected.attrs["steps"] > 0
        bare = expected.copy()
        del bare.attrs["steps"], bare.attrs["wall_seconds"]
        xr.testing.assert_identical(written.drop_vars("steps").load(), bare)
    for key, value in summary(expected).items():
        if key not in ("seconds", "cell_updates_per_s"):
            assert printed[key] == value, key


def test_simulate_imports_neither_xarray_nor_pandas(tmp_path):
    """About half of the start-up of the command was importing them (chuteflow.unsteady.output)."""
    scenario = tmp_path / "run.yaml"
    scenario.write_text(SCENARIO)
    code = (
        "import sys; from chuteflow.cli import main; "
        f"main(['simulate', {str(scenario)!r}, '--out', {str(tmp_path / 'run.nc')!r}]); "
        "print(sorted(name for name in ('numba', 'pandas', 'xarray') if name in sys.modules))"
    )
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert result.stdout.splitlines()[-1] == "['numba']"


def test_the_console_imports_what_simulate_loads_with_the_collector_paused(tmp_path):
    """console() makes the command's declared imports (Command.imports) with the collector paused;
    the run then loads no package but chuteflow's and the standard library's.
    """
    scenario = tmp_path / "run.yaml"
    scenario.write_text(SCENARIO)
    code = (
        "import importlib, sys; from chuteflow.cli import COMMANDS, main; "
        "[importlib.import_module(name) for name in COMMANDS['simulate'].imports]; "
        "before = set(sys.modules); "
        f"main(['simulate', {str(scenario)!r}, '--out', {str(tmp_path / 'run.nc')!r}]); "
        "new = {name.split('.')[0] for name in set(sys.modules) - before}; "
        "print(sorted(new - set(sys.stdlib_module_names) - {'chuteflow'}))"
    )
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert result.stdout.splitlines()[-1] == "[]"


@pytest.mark.parametrize(("option", "status"), [("--help", 0), ("--cfll", 2)])
def test_the_console_answers_help_and_a_bad_option_without_the_solver(tmp_path, option, status):
    """The arguments are parsed before the command's imports: no compiler is loaded for them."""
    code = (
        "import sys; from chuteflow.cli import console; "
        f"sys.argv = ['chuteflow', 'simulate', 'run.yaml', '--out', 'run.nc', {option!r}]\n"
        "try:\n    console()\nexcept SystemExit as stop:\n    print(stop.code, 'numba' in sys.modules)"
    )
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=tmp_path)
    assert result.stdout.split()[-2:] == [str(status), "False"], result.stdout + result.stderr


def test_bad_scenario_exits_2_with_one_line(tmp_path, capsys):
    scenario = tmp_path / "bad.yaml"
    scenario.write_text(SCENARIO.replace("end_time_s", "end_tim_s"))
    assert main(["simulate", str(scenario), "--out", str(tmp_path / "x.nc")]) == 2
    error = capsys.readouterr().err
    assert error.count("\n") == 1 and "scenario key end_tim_s: unknown key" in error
    assert not (tmp_path / "x.nc").exists()


THREADED = """\
slope_deg: 26.0
basal_friction: pouliquen
viscous: true
domain: {length_m: 0.2, width_m: 0.02, cells_x: 40, cells_y: 9, x_boundary: closed, walls: 3.3}
initial: {kind: dam_break, thickness_m: 0.005, dam_position_m: 0.1}
end_time_s: 0.04
output_interval_s: 0.02
"""


@pytest.mark.skipif(numba_config.NUMBA_NUM_THREADS < 2, reason="needs two of numba's threads")
def test_two_threads_give_the_frames_of_one_to_the_bit(tmp_path, capsys):
    """--threads 2 splits the rows and columns of every sweep; each cell's arithmetic is unchanged."""
    scenario = tmp_path / "run.yaml"
    scenario.write_text(THREADED)
    fields = []
    for threads in ("1", "2"):
        out = tmp_path / f"run_{threads}.nc"
        assert main(["simulate", str(scenario), "--out", str(out), "--threads", threads]) == 0
        with xr.open_dataset(out, engine="scipy") as ds:
            assert ds.sizes["time"] == 3
            fields.append(np.stack([ds[name].values for name in "huv"]))
    assert np.array_equal(fields[0], fields[1])
    assert np.any(fields[0][2] != 0.0)  # the flow has moved in y: the column blocks of the y sweep mattered


@pytest.mark.parametrize("threads", ["0", "999", "-1"])
def test_bad_thread_count_exits_2_naming_it_and_its_range(tmp_path, capsys, threads):
    scenario = tmp_path / "run.yaml"
    scenario.write_text(SCENARIO)
    assert main(["simulate", str(scenario), "--out", str(tmp_path / "x.nc"), "--threads", threads]) == 2
    error = capsys.readouterr().err
    assert f"--threads: {threads} is not an integer from 1 to {numba_config.NUMBA_NUM_THREADS}" in error
    assert error.count("\n") == 1
    assert not (tmp_path / "x.nc").exists()


def test_solver_failure_names_where_and_when():
    scenario = scenario_from_mapping(
        {
            "slope_deg": 26.0,
            "domain": {"length_m": 0.1, "cells_x": 64},
            "initial": {"kind": "uniform", "thickness_m": 0.005},
            "end_time_s": 1.0,
            "output_interval_s": 1.0,
        }
    )
    model = Model.of(scenario)
    q = initial_state(model.grid, scenario.initial)
    q[0, 0, 30] = np.nan
    with pytest.raises(SolverFailure, match=r"step 7 at t = 0\.25 s: non-finite value at x = ") as failure:
        model.integrate(q, 0.25, 1.25, 1, 7)
    x = float(str(failure.value).split("x = ")[1].split(" m")[0])
    reach = kernels.GHOSTS * len(model.tableau)  # a stage moves the NaN at most GHOSTS cells
    assert abs(x - model.grid.x[30]) <= reach * model.grid.dx


def test_a_column_solve_that_does_not_converge_fails_with_its_residuals():
    scenario = scenario_from_mapping(
        {
            "slope_deg": 26.0,
            "domain": {"length_m": 0.1, "cells_x": 8, "width_m": 0.02, "cells_y": 8, "walls": "no-slip"},
            "initial": {"kind": "uniform", "thickness_m": 0.005},
            "end_time_s": 1.0,
            "output_interval_s": 1.0,
            "viscous_stepping": "implicit",
        }
    )
    model = Model.of(scenario)
    q = initial_state(model.grid, scenario.initial)
    q[1, 3, 4] = np.nan
    expected = r"step 0 at t = 0 s: the implicit column solve did not converge"
    with pytest.raises(SolverFailure, match=expected) as failure:
        model.integrate(q, 0.0, 1.0, 1, 0)
    residuals = re.search(r"by iteration: ([^)]*)\)", str(failure.value)).group(1).split(", ")
    assert len(residuals) == kernels.COLUMN_ITERATIONS + 1 and all(r == "nan" for r in residuals)
    cell = f"x = {model.grid.x[4]:.6g} m, y = {model.grid.y[3]:.6g} m"
    assert f"), from a non-finite value at {cell}" in str(failure.value)


def test_solver_failure_exits_1(tmp_path, capsys, monkeypatch):
    def failing(*_args, **_kwargs):
        raise SolverFailure("step 3 at t = 0.1 s: h = -1 m at x = 0.05 m")

    monkeypatch.setattr(solver, "frames", failing)  # the command imports the solver when it runs
    scenario = tmp_path / "run.yaml"
    scenario.write_text(SCENARIO)
    assert main(["simulate", str(scenario), "--out", str(tmp_path / "x.nc")]) == 1
    assert "t = 0.1 s" in capsys.readouterr().err


def test_progress_goes_to_stderr_once_a_run_is_long(tmp_path, capsys, monkeypatch):
    """With no delay, the run reports simulated time, steps and dt on stderr; --json stays clean."""
    monkeypatch.setattr(simulate_command, "PROGRESS_DELAY_S", 0.0)
    scenario = tmp_path / "run.yaml"
    scenario.write_text(SCENARIO)
    assert main(["simulate", str(scenario), "--out", str(tmp_path / "x.nc"), "--json"]) == 0
    captured = capsys.readouterr()
    json.loads(captured.out)
    assert re.match(r"chuteflow simulate: +[0-9.]+ s, t = [0-9.e-]+ / [0-9.]+ s, \d+ steps, dt = ", captured.err)
    assert captured.err.count("\n") == 1  # then at most one line every 2 s


LONG_RUN = """\
slope_deg: 26.0
viscous: true
domain: {length_m: 0.5, cells_x: 1000, x_boundary: periodic}
initial: {kind: uniform, thickness_m: 5e-3, velocity_m_s: steady, perturbation: {amplitude: 1e-2, wavelength_m: 0.1}}
end_time_s: 1.0
output_interval_s: 0.05
"""


def _frames_in(path) -> int:
    try:
        with xr.open_dataset(path, engine="scipy") as ds:
            return ds.sizes["time"]
    except (OSError, ValueError, TypeError):
        return 0


def _start_and_signal(tmp_path, number, frames_before=3):
    """A long ``chuteflow simulate`` run, sent ``number`` once its file holds ``frames_before`` frames."""
    scenario = tmp_path / "long.yaml"
    scenario.write_text(LONG_RUN)
    out = tmp_path / "long.nc"
    process = subprocess.Popen(
        [sys.executable, "-m", "chuteflow", "simulate", str(scenario), "--out", str(out)],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    deadline = time.monotonic() + 120.0
    while _frames_in(out) < frames_before and process.poll() is None and time.monotonic() < deadline:
        time.sleep(0.05)
    process.send_signal(number)
    _, stderr = process.communicate(timeout=120)
    return process.returncode, stderr, scenario, out


@pytest.mark.parametrize(("number", "status"), [(signal.SIGINT, 130), (signal.SIGTERM, 143)])
def test_a_stopped_run_keeps_its_frames_and_says_when_it_stopped(tmp_path, number, status):
    code, stderr, _, out = _start_and_signal(tmp_path, number)
    assert code == status, stderr
    assert stderr.count("\n") == 1 and f"stopped by {signal.Signals(number).name} at t = " in stderr
    with xr.open_dataset(out, engine="scipy") as ds:
        assert 3 <= ds.sizes["time"] < 21 and np.all(np.diff(ds["time"].values) > 0)
        assert np.isfinite(ds["h"].values).all()


def test_a_resumed_run_gives_the_frames_of_an_uninterrupted_one(tmp_path):
    code, stderr, scenario, out = _start_and_signal(tmp_path, signal.SIGTERM)
    assert code == 143, stderr
    assert main(["simulate", str(scenario), "--out", str(out), "--resume"]) == 0
    whole = tmp_path / "whole.nc"
    assert main(["simulate", str(scenario), "--out", str(whole)]) == 0
    with xr.open_dataset(out, engine="scipy") as resumed, xr.open_dataset(whole, engine="scipy") as reference:
        assert resumed.sizes["time"] == reference.sizes["time"] == 21
        for name in ("h", "u", "mass", "mass_in", "time", "steps"):
            assert np.allclose(resumed[name].values, reference[name].values, rtol=1e-12, atol=0.0), name


def test_after_sigkill_the_file_is_readable_up_to_the_last_completed_frame(tmp_path):
    code, _, _, out = _start_and_signal(tmp_path, signal.SIGKILL, frames_before=2)
    assert code == -signal.SIGKILL
    with xr.open_dataset(out, engine="scipy") as ds:
        assert ds.sizes["time"] >= 2 and np.isfinite(ds["h"].values).all()
        assert np.allclose(ds["time"].values, 0.05 * np.arange(ds.sizes["time"]))


@pytest.mark.parametrize("orphan", ["the next record", "half of it", "100 other bytes"])
def test_resume_overwrites_what_a_kill_left_after_the_counted_records(tmp_path, orphan):
    """A SIGKILL between writing a record and counting it (or in the middle of the record) leaves
    bytes after the records the header counts; --resume writes the next frame over them.
    """
    scenario = tmp_path / "run.yaml"
    scenario.write_text(SCENARIO)
    whole, cut = tmp_path / "whole.nc", tmp_path / "cut.nc"
    assert main(["simulate", str(scenario), "--out", str(whole)]) == 0
    layout = FrameFile(whole, Grid.of(load_scenario(scenario).domain), load_scenario(scenario))
    assert layout.records == 3
    counted = layout.records_start + 2 * layout.record_size
    data = bytearray(whole.read_bytes())
    data[4:8] = (2).to_bytes(4, "big")
    tail = {
        "the next record": data[counted:],
        "half of it": data[counted : counted + layout.record_size // 2],
        "100 other bytes": bytes(range(100)),
    }[orphan]
    cut.write_bytes(bytes(data[:counted]) + bytes(tail))
    with xr.open_dataset(cut, engine="scipy") as ds:
        assert ds["time"].values.tolist() == [0.0, 0.025]
    assert main(["simulate", str(scenario), "--out", str(cut), "--resume"]) == 0
    assert cut.stat().st_size == whole.stat().st_size
    with xr.open_dataset(cut, engine="scipy") as resumed, xr.open_dataset(whole, engine="scipy") as reference:
        assert resumed["time"].values.tolist() == [0.0, 0.025, 0.05]
        for name in ("h", "u", "v", "mass", "mass_in", "steps"):
            assert np.allclose(resumed[name].values, reference[name].values, rtol=1e-12, atol=0.0), name


def test_resume_refuses_a_file_of_another_scenario_or_without_a_complete_frame(tmp_path, capsys):
    scenario, other, out = tmp_path / "run.yaml", tmp_path / "other.yaml", tmp_path / "run.nc"
    scenario.write_text(SCENARIO)
    other.write_text(SCENARIO.replace("end_time_s: 0.05", "end_time_s: 0.075"))
    assert main(["simulate", str(scenario), "--out", str(out)]) == 0
    capsys.readouterr()
    assert main(["simulate", str(other), "--out", str(out), "--resume"]) == 2
    assert f"--resume: {out} holds a run of another scenario" in capsys.readouterr().err
    data = bytearray(out.read_bytes())
    data[4:8] = (0).to_bytes(4, "big")  # the record count: no frame completed
    out.write_bytes(bytes(data))
    assert main(["simulate", str(scenario), "--out", str(out), "--resume"]) == 2
    assert "holds no complete frame; run without --resume" in capsys.readouterr().err


def test_a_file_stopped_while_it_is_created_is_never_seen_in_part(tmp_path, monkeypatch):
    """The first frame and the header are written atomically (FrameFile.create): the old file stays."""
    from chuteflow.unsteady import output

    path = tmp_path / "run.yaml"
    path.write_text(SCENARIO)
    scenario = load_scenario(path)
    first = next(solver.frames(scenario))
    path.unlink()
    out = tmp_path / "run.nc"
    out.write_bytes(b"an earlier file")

    def stopped(path, *variables):
        with open(path, "wb") as stream:
            stream.write(b"CDF\x02\x00\x00")  # a part of a header
        raise KeyboardInterrupt

    monkeypatch.setattr(output, "_write_file", stopped)
    with pytest.raises(KeyboardInterrupt):
        FrameFile.create(out, first, Grid.of(scenario.domain), scenario)
    assert out.read_bytes() == b"an earlier file"
    assert [path.name for path in tmp_path.iterdir()] == ["run.nc"]
