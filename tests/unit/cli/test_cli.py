"""The ``chuteflow`` command line: output, JSON keys and exit codes."""

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from chuteflow.cli import main
from chuteflow.physics.walls import NO_SLIP, Wall
from chuteflow.steady.depth_averaged import solve_depth_averaged


def test_json_output_has_the_documented_keys(capsys):
    assert main(["depth-averaged", "--eps", "0.01", "--slope", "26", "--wall", "7", "--json"]) == 0
    result = json.loads(capsys.readouterr().out)
    assert {"wall", "u_f", "u_wall", "wall_condition", "zeta_w_star_deg", "error_estimate"} <= set(result)
    assert result["u_f"] == solve_depth_averaged(0.01, 26, Wall.coulomb(7)).u_f
    assert result["wall"] == "7.0"
    assert result["wall_condition"] == "slip"


@pytest.mark.parametrize(
    ("text", "wall"),
    [
        pytest.param("no-slip", NO_SLIP, id="no-slip"),
        pytest.param("frictionless", Wall.frictionless(), id="frictionless"),
        pytest.param("5e-1", Wall.coulomb(0.5), id="angle"),
        pytest.param("static=2,dynamic=9,scale=0.2", Wall(2.0, 9.0, 0.2), id="law"),
    ],
)
def test_every_wall_form_solves_that_wall(text, wall, capsys):
    assert main(["depth-averaged", "--eps", "0.1", "--slope", "26", "--wall", text, "--json"]) == 0
    result = json.loads(capsys.readouterr().out)
    assert result["wall"] == wall.name
    assert result["u_f"] == solve_depth_averaged(0.1, 26.0, wall).u_f


def test_no_slip_and_sticking_walls_report_no_slip(capsys):
    main(["depth-averaged", "--eps", "0.1", "--slope", "26", "--wall", "no-slip", "--json"])
    no_slip = json.loads(capsys.readouterr().out)
    main(["depth-averaged", "--eps", "0.1", "--slope", "26", "--wall", "30", "--json"])
    sticking = json.loads(capsys.readouterr().out)
    assert no_slip["wall_condition"] == sticking["wall_condition"] == "no-slip"
    assert sticking["u_wall"] == 0.0 and sticking["u_f"] == no_slip["u_f"]


def test_plain_output_is_a_readable_table(capsys):
    assert main(["depth-averaged", "--eps", "0.1", "--slope", "26", "--wall", "no-slip"]) == 0
    out = capsys.readouterr().out
    assert "u_f" in out and "no-slip" in out


@pytest.mark.parametrize(
    ("arguments", "named"),
    [
        pytest.param(["--eps", "0.1", "--slope", "30", "--wall", "no-slip"], "slope_deg", id="slope-out-of-range"),
        pytest.param(["--eps", "-1", "--slope", "26", "--wall", "no-slip"], "eps", id="negative-eps"),
        pytest.param(
            ["--eps", "0.1", "--slope", "26", "--wall", "95"],
            "--wall: '95' is not a wall (zeta_w_deg = 95",
            id="wall-angle",
        ),
        pytest.param(
            ["--eps", "0.1", "--slope", "26", "--wall", "steep"], "--wall: 'steep' is not a wall", id="wall-text"
        ),
        pytest.param(["--eps", "0.1", "--slope", "26"], "--wall", id="no-wall-condition"),
        pytest.param(
            ["--eps", "0.1", "--slope", "26", "--wall", "static=9,dynamic=2,scale=1"],
            "--wall: ",
            id="rate-weakening-law",
        ),
        pytest.param(
            ["--eps", "0.1", "--slope", "26", "--wall", "static=2,dynamic=9,speed=1"], "--wall: ", id="unknown-law-key"
        ),
        pytest.param(["--eps", "wide", "--slope", "26", "--wall", "no-slip"], "--eps", id="not-a-number"),
    ],
)
def test_misuse_exits_2_with_one_line_naming_the_parameter(arguments, named, capsys):
    assert exit_status(["depth-averaged", *arguments]) == 2
    error = capsys.readouterr().err
    assert named in error
    assert error.count("\n") == 1


def exit_status(argv):
    """The exit status of ``chuteflow argv``, whether argparse exits or ``main`` returns."""
    try:
        return main(argv)
    except SystemExit as stop:
        return stop.code


INSTALLED = str(Path(sys.executable).with_name("chuteflow"))  # the script pip put beside python


def test_installed_entry_point_exit_codes():
    ok = subprocess.run(
        [INSTALLED, "depth-averaged", "--eps", "0.1", "--slope", "26", "--wall", "no-slip"],
        capture_output=True,
        text=True,
    )
    assert ok.returncode == 0, ok.stderr
    bad = subprocess.run(
        [INSTALLED, "depth-averaged", "--eps", "0.1", "--slope", "40", "--wall", "no-slip"],
        capture_output=True,
        text=True,
    )
    assert bad.returncode == 2 and "--slope: slope_deg = 40" in bad.stderr
    helped = subprocess.run([INSTALLED, "--help"], capture_output=True, text=True)
    assert helped.returncode == 0 and "depth-averaged" in helped.stdout


def test_dimensional_input_reports_si_quantities(capsys, tmp_path):
    """--width-mm/--thickness-mm is --eps = h0/W, and adds u0, the mean velocity, M and u_s in SI units."""
    from chuteflow.steady.channel import Channel

    argv = [
        "depth-averaged",
        "--width-mm",
        "100",
        "--thickness-mm",
        "4.55",
        "--slope",
        "26",
        "--wall",
        "3.3",
        "--json",
        "--profile",
        str(tmp_path / "profile.csv"),
    ]
    assert main(argv) == 0
    result = json.loads(capsys.readouterr().out)
    channel = Channel.from_mm(100.0, 4.55, 26.0, Wall.coulomb(3.3))
    assert result["eps"] == pytest.approx(0.0455, rel=1e-14)
    assert result["u_f"] == channel.solution.u_f
    assert result["u0_m_s"] == channel.uniform_velocity_m_s
    assert result["mass_flux_kg_s"] == pytest.approx(channel.mass_flux_kg_s, rel=1e-14)
    assert result["mean_velocity_m_s"] == pytest.approx(channel.mean_velocity_m_s, rel=1e-14)
    assert result["surface_velocity_centre_m_s"] == pytest.approx(channel.surface_velocity_m_s(0.05), rel=1e-12)
    profile = pd.read_csv(tmp_path / "profile.csv")
    assert list(profile.columns) == ["y_hat", "u_hat", "us_hat", "y_mm", "u_m_s", "us_m_s"]
    assert len(profile) == 101 and profile["y_mm"].iloc[-1] == 100.0
    np.testing.assert_allclose(profile["us_hat"], 5.0 / 3.0 * profile["u_hat"], rtol=1e-11)  # 12 digits written
    np.testing.assert_allclose(profile["u_m_s"], channel.depth_averaged_velocity_m_s(profile["y_mm"] * 1e-3))


def test_material_overrides_change_the_solution_and_bad_ones_name_the_key(capsys):
    from chuteflow.physics.material import Material

    assert (
        main(
            [
                "depth-averaged",
                "--eps",
                "0.1",
                "--slope",
                "26",
                "--wall",
                "no-slip",
                "--json",
                "--material",
                "zeta1_deg=20",
                "--material",
                "zeta2_deg=30",
            ]
        )
        == 0
    )
    result = json.loads(capsys.readouterr().out)
    expected = solve_depth_averaged(0.1, 26.0, NO_SLIP, material=Material(zeta1_deg=20.0, zeta2_deg=30.0))
    assert result["u_f"] == expected.u_f != solve_depth_averaged(0.1, 26.0, NO_SLIP).u_f
    for bad, named in [
        ("bta=0.1", "unknown key(s) ['bta']"),
        ("beta=-1", "--material: beta = -1"),
        ("beta", "is not KEY=VALUE"),
    ]:
        assert (
            exit_status(["depth-averaged", "--eps", "0.1", "--slope", "26", "--wall", "no-slip", "--material", bad])
            == 2
        )
        error = capsys.readouterr().err
        assert named in error and error.count("\n") == 1


@pytest.mark.parametrize(
    ("arguments", "named"),
    [
        pytest.param(["--width-mm", "100"], "--width-mm needs --thickness-mm", id="width-alone"),
        pytest.param(
            ["--eps", "0.1", "--thickness-mm", "3"], "--thickness-mm needs --width-mm", id="thickness-with-eps"
        ),
        pytest.param(["--eps", "0.1", "--width-mm", "100", "--thickness-mm", "3"], "not allowed with", id="both"),
        pytest.param(["--width-mm", "-1", "--thickness-mm", "3"], "--width-mm: width_mm = -1", id="negative-width"),
    ],
)
def test_channel_options_that_do_not_fit_exit_2(arguments, named, capsys):
    assert exit_status(["depth-averaged", *arguments, "--slope", "26", "--wall", "no-slip"]) == 2
    assert named in capsys.readouterr().err


def test_version_and_module_entry_point():
    version = subprocess.run([INSTALLED, "--version"], capture_output=True, text=True)
    assert version.returncode == 0 and version.stdout.startswith("chuteflow ")
    module = subprocess.run([sys.executable, "-m", "chuteflow", "--help"], capture_output=True, text=True)
    assert module.returncode == 0 and "depth-averaged" in module.stdout


def test_the_help_does_not_import_the_solvers():
    probe = (
        "import sys; from chuteflow.cli import build_parser; build_parser(None); "
        "print(sorted(m for m in ('numpy', 'scipy', 'pandas', 'skfem') if m in sys.modules))"
    )
    run = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True)
    assert run.stdout.strip() == "[]", run.stderr


def test_check_json_is_one_object_with_the_verdict(tmp_path, capsys):
    results = tmp_path / "results"
    results.mkdir()
    pd.DataFrame({"u_f": [0.5]}).to_csv(results / "t.csv", index=False)
    assert main(["check", "--update", "--results", str(results), "--reference", str(tmp_path / "ref")]) == 0
    capsys.readouterr()
    assert main(["check", "--json", "--results", str(results), "--reference", str(tmp_path / "ref")]) == 0
    assert json.loads(capsys.readouterr().out)["ok"] is True
    pd.DataFrame({"u_f": [0.6]}).to_csv(results / "t.csv", index=False)
    assert main(["check", "--json", "--results", str(results), "--reference", str(tmp_path / "ref")]) == 1
    report = json.loads(capsys.readouterr().out)
    assert report["ok"] is False and len(report["problems"]) == 1 and "column 'u_f'" in report["problems"][0]
