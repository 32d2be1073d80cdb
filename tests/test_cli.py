"""The ``chuteflow`` command line: output, JSON keys and exit codes."""

import json
import subprocess
import sys
from pathlib import Path

import pytest

from chuteflow.cli import main
from chuteflow.depth_averaged import solve_depth_averaged


def test_json_output_has_the_documented_keys(capsys):
    assert main(["depth-averaged", "--eps", "0.01", "--zeta", "26", "--zeta-w", "7", "--json"]) == 0
    result = json.loads(capsys.readouterr().out)
    assert {"u_f", "u_wall", "wall_condition", "zeta_w_star_deg", "error_estimate"} <= set(result)
    assert result["u_f"] == solve_depth_averaged(0.01, 26, 7).u_f
    assert result["wall_condition"] == "slip"


def test_no_slip_and_sticking_walls_report_no_slip(capsys):
    main(["depth-averaged", "--eps", "0.1", "--zeta", "26", "--no-slip", "--json"])
    no_slip = json.loads(capsys.readouterr().out)
    main(["depth-averaged", "--eps", "0.1", "--zeta", "26", "--zeta-w", "30", "--json"])
    sticking = json.loads(capsys.readouterr().out)
    assert no_slip["wall_condition"] == sticking["wall_condition"] == "no-slip"
    assert sticking["u_wall"] == 0.0 and sticking["u_f"] == no_slip["u_f"]


def test_plain_output_is_a_readable_table(capsys):
    assert main(["depth-averaged", "--eps", "0.1", "--zeta", "26", "--no-slip"]) == 0
    out = capsys.readouterr().out
    assert "u_f" in out and "no-slip" in out


@pytest.mark.parametrize(
    ("arguments", "named"),
    [
        pytest.param(["--eps", "0.1", "--zeta", "30", "--no-slip"], "zeta_deg", id="slope-out-of-range"),
        pytest.param(["--eps", "-1", "--zeta", "26", "--no-slip"], "eps", id="negative-eps"),
        pytest.param(["--eps", "0.1", "--zeta", "26", "--zeta-w", "95"], "zeta_w_deg", id="wall-angle"),
        pytest.param(["--eps", "0.1", "--zeta", "26"], "--no-slip", id="no-wall-condition"),
        pytest.param(["--eps", "0.1", "--zeta", "26", "--no-slip", "--zeta-w", "3"], "--zeta-w", id="both-walls"),
        pytest.param(["--eps", "wide", "--zeta", "26", "--no-slip"], "--eps", id="not-a-number"),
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
        [INSTALLED, "depth-averaged", "--eps", "0.1", "--zeta", "26", "--no-slip"], capture_output=True, text=True
    )
    assert ok.returncode == 0, ok.stderr
    bad = subprocess.run(
        [INSTALLED, "depth-averaged", "--eps", "0.1", "--zeta", "40", "--no-slip"], capture_output=True, text=True
    )
    assert bad.returncode == 2 and "--zeta: zeta_deg = 40" in bad.stderr
    helped = subprocess.run([INSTALLED, "--help"], capture_output=True, text=True)
    assert helped.returncode == 0 and "depth-averaged" in helped.stdout
