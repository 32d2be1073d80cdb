"""The tables that put the full rheology beside the depth-averaged theory, and the û_f checks."""

import json

import numpy as np
import pandas as pd
import pytest

from chuteflow.cli import main
from chuteflow.physics.material import TABLE1
from chuteflow.physics.walls import NO_SLIP, Wall
from chuteflow.steady.depth_averaged import solve_depth_averaged
from chuteflow.steady.full_rheology import SAFETY_FACTOR
from chuteflow.studies.comparison import quoted_agreement, surface_velocity_comparison, uf_checks


def quoted(theory, paper, case="narrow_no_slip"):
    return pd.DataFrame(
        [{"case": case, "theory": theory, "eps": 0.1, "slope_deg": 26.0, "wall": "no-slip", "paper": paper}]
    )


FULL_SUMMARY = pd.DataFrame(
    [
        {
            "case": "narrow_no_slip",
            "eps": 0.1,
            "slope_deg": 26.0,
            "wall": "no-slip",
            "zeta_w_deg": np.nan,
            "u_f": 0.7578,
            "error_estimate": 1e-5,
        }
    ]
)


@pytest.mark.parametrize(
    ("value", "quoted_text", "rounds", "status"),
    [
        pytest.param(0.811186, "0.811", True, "agree", id="rounds-down-to-paper"),
        pytest.param(0.75949, "0.759", True, "agree", id="just-below-half-unit"),
        pytest.param(0.982474, "0.983", False, "last digit", id="rounds-to-0.982"),
        pytest.param(0.9970, "0.998", False, "last digit", id="one-unit-off"),
        pytest.param(0.757781, "0.755", False, "differs", id="three-units-off"),
        pytest.param(0.8106, "0.810", False, "last digit", id="trailing-zero-is-a-digit"),
        pytest.param(0.8106, "0.81", True, "agree", id="same-value-two-digits"),
    ],
)
def test_status_follows_the_digits_the_paper_quotes(value, quoted_text, rounds, status):
    assert quoted_agreement(value, quoted_text) == (rounds, status)


def test_uf_checks_reads_the_paper_digits_from_the_text():
    value = solve_depth_averaged(0.1, 26.0, NO_SLIP).u_f  # 0.811186...
    row = uf_checks(quoted("depth-averaged", "0.811"), FULL_SUMMARY).iloc[0]
    assert (row["reproduced"], row["rounds_to_paper"], row["status"]) == (value, True, "agree")
    assert row["abs_diff"] == pytest.approx(value - 0.811)
    row = uf_checks(quoted("depth-averaged", "0.8120"), FULL_SUMMARY).iloc[0]
    assert (row["rounds_to_paper"], row["status"]) == (False, "differs")  # 0.8112 is 8 units of 1e-4 off


def test_full_rows_come_from_the_solved_case_and_must_match_its_parameters():
    row = uf_checks(quoted("full", "0.755"), FULL_SUMMARY).iloc[0]
    assert (row["reproduced"], row["error_estimate"], row["status"]) == (0.7578, 1e-5, "differs")
    mismatched = FULL_SUMMARY.assign(eps=0.2)
    with pytest.raises(ValueError, match="differ from the solved ones"):
        uf_checks(quoted("full", 0.755), mismatched)
    with pytest.raises(ValueError, match="theory = 'dem'"):
        uf_checks(quoted("dem", 0.755), FULL_SUMMARY)


def test_surface_comparison_scales_only_the_matching_measurements():
    depth_averaged = pd.DataFrame(
        {
            "y_hat": [0.0, 0.5],
            "model": "depth-averaged",
            "zeta_w_deg": 10.0,
            "us_hat": [0.0, 1.6],
            "W_mm": 100.0,
            "h0_mm": 4.55,
            "slope_deg": 26.0,
        }
    )
    full = pd.DataFrame({"case": "fig10", "y_hat": [0.0, 0.5], "us_hat": [0.3, 1.6]})
    measured = pd.DataFrame(
        {
            "W_mm": [100.0, 15.0],
            "h0_mm": [4.55, 3.01],
            "slope_deg": [26.0, 28.0],
            "y_mm": [50.0, 7.5],
            "us_m_s": [0.4, 0.2],
            "us_err_m_s": [0.02, 0.01],
        }
    )
    table = surface_velocity_comparison(depth_averaged, full, Wall.coulomb(10.0), measured, TABLE1)
    points = table[table["model"] == "measured"]
    scale = TABLE1.uniform_velocity_m_s(26.0, 4.55e-3)
    np.testing.assert_allclose(points[["y_hat", "us_hat", "us_err_hat"]].to_numpy(), [[0.5, 0.4 / scale, 0.02 / scale]])
    assert list(table["model"]) == ["depth-averaged"] * 2 + ["full"] * 2 + ["measured"]


def test_cli_full_reports_a_converged_value_with_its_error_estimate(capsys):
    assert main(["full", "--eps", "0.1", "--slope", "26", "--wall", "no-slip", "--resolution", "4", "--json"]) == 0
    result = json.loads(capsys.readouterr().out)
    keys = {"u_f", "u_surface_centre", "u_wall_surface", "error_estimate", "dofs", "newton_iterations", "seconds"}
    assert keys <= set(result)
    assert result["u_wall_surface"] == 0.0
    assert 0 < result["error_estimate"] < 1e-2
    assert SAFETY_FACTOR * abs(result["u_f"] - result["u_f_extrapolated"]) == pytest.approx(
        result["mesh_error_estimate"]
    )
    assert result["error_estimate"] == pytest.approx(
        result["mesh_error_estimate"] + result["regularisation_error_estimate"]
    )
