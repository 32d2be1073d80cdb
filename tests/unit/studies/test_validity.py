"""The map of Figure X6: differences between the depth-averaged theory and the full rheology."""

import re

import pandas as pd
import pytest
import yaml

from chuteflow import pipeline
from chuteflow.base import grids as validity_grid
from chuteflow.physics.walls import NO_SLIP, Wall
from chuteflow.pipeline.config import check_config
from chuteflow.studies import comparison, validity
from workflow_runs import REPOSITORY

COARSE = (1, 2, 4)
"""Mesh levels of these tests: each point solves in well under a second."""

NUMERICS = {"regularisation": 1e-4, "y_points": 101}


@pytest.fixture(scope="module")
def narrow_no_slip() -> pd.DataFrame:
    """The paper's narrow channel (ε = 0.1, no-slip walls, ζ = 26°) as a map column."""
    point = {"eps": 0.1, "levels": COARSE, "case": "narrow_no_slip"}
    return validity.column_table(NO_SLIP.name, 26.0, [point], **NUMERICS)


def test_the_mean_velocity_difference_vanishes_as_the_channel_widens(narrow_no_slip):
    """Both theories give û_f = 1 − O(ε): the relative difference falls with ε."""
    narrow = narrow_no_slip.iloc[0]
    wide = validity.compare_point(0.01, 26.0, NO_SLIP, levels=COARSE, **NUMERICS)
    assert narrow["resolved_u_f"] and wide["resolved_u_f"]
    assert narrow["rel_diff_u_f"] > 0 and wide["rel_diff_u_f"] > 0  # the theory is too fast
    assert wide["rel_diff_u_f"] < narrow["rel_diff_u_f"] / 5
    assert wide["rel_diff_u_f"] < 0.01


def test_frictionless_walls_leave_no_resolved_difference():
    """With ζ_w = 0 both theories are the uniform Bagnold flow, û_f = 1 (exactly so in the
    depth-averaged theory), so every difference is discretisation error and is marked.
    """
    row = validity.compare_point(1.0, 26.0, Wall.frictionless(), levels=COARSE, **NUMERICS)
    assert row["u_f_depth_averaged"] == 1.0
    assert row["u_f_full"] == pytest.approx(1.0, abs=1e-5)
    for measure, flag in (
        ("rel_diff_u_f", "resolved_u_f"),
        ("max_diff_profile", "resolved_profile"),
        ("max_diff_surface", "resolved_surface"),
    ):
        assert abs(row[measure]) < row[f"{measure}_error"]
        assert not row[flag]
    assert not row["resolved"]


def test_a_quoted_channel_on_the_map_has_the_differences_of_the_u_f_checks(narrow_no_slip):
    case = {"name": "narrow_no_slip", "eps": 0.1, "slope_deg": 26.0, "wall": "no-slip"}
    full = comparison.full_rheology_case(
        case,
        levels=COARSE,
        regularisation=NUMERICS["regularisation"],
        regularisation_study=[1e-4, 1e-5],
        regularisation_study_level=2,
        y_points=3,
        z_points=3,
        profile_y_hat=[0.5],
    )["summary"]
    quoted = pd.DataFrame(
        [
            {
                "case": "narrow_no_slip",
                "theory": theory,
                "eps": 0.1,
                "slope_deg": 26,
                "wall": "no-slip",
                "paper": paper,
                "source": "test",
            }
            for theory, paper in (("depth-averaged", 0.811), ("full", 0.755))
        ]
    )
    checks = comparison.uf_checks(quoted, full).set_index("theory")["reproduced"]
    row = narrow_no_slip.iloc[0]
    assert row["rel_diff_u_f"] == (checks["depth-averaged"] - checks["full"]) / checks["full"]
    validity.check_quoted_cases(narrow_no_slip, checks.reset_index().assign(case="narrow_no_slip"))


def test_a_quoted_channel_solved_differently_stops_the_map(narrow_no_slip):
    checks = pd.DataFrame(
        {
            "case": "narrow_no_slip",
            "theory": ["depth-averaged", "full"],
            "reproduced": [narrow_no_slip["u_f_depth_averaged"].iloc[0], 0.757781453584],
        }
    )
    with pytest.raises(ValueError, match="case = 'narrow_no_slip': u_f_full = "):
        validity.check_quoted_cases(narrow_no_slip, checks)


@pytest.mark.parametrize(
    ("per_decade", "expected"),
    [
        pytest.param(1, [0.01, 0.1, 1.0], id="decades"),
        pytest.param(4, [10 ** (k / 4) for k in range(-9, 1)], id="four-per-decade"),
    ],
)
def test_the_aspect_ratio_grid_holds_the_quoted_channels_exactly(per_decade, expected):
    eps = validity_grid.aspect_ratios(0.005, 1.0, per_decade)
    assert eps == pytest.approx(expected, rel=1e-15)
    assert 0.01 in eps and 0.1 in eps


@pytest.mark.parametrize(
    ("call", "message"),
    [
        pytest.param(lambda: validity_grid.aspect_ratios(0.2, 0.3, 1), r"no 10\^\(k/1\) lies in", id="empty-grid"),
        pytest.param(lambda: validity_grid.aspect_ratios(0.3, 0.2, 1), "eps_max = 0.2 is outside", id="reversed"),
        pytest.param(
            lambda: validity.column_table("slippery", 26.0, [], **NUMERICS),
            "wall = 'slippery' is not a wall",
            id="wall",
        ),
    ],
)
def test_bad_map_settings_name_the_parameter(call, message):
    with pytest.raises(ValueError, match=message):
        call()


def test_wall_names_round_trip():
    assert NO_SLIP.name == "no-slip" and Wall.of("no-slip") == NO_SLIP
    assert Wall.coulomb(5).name == "5.0" and Wall.of("5.0") == Wall.coulomb(5.0)


def shipped_config() -> dict:
    return yaml.safe_load((REPOSITORY / "config" / "config.yaml").read_text())


def test_the_shipped_map_has_one_column_per_wall_and_slope_and_the_quoted_channels():
    config = shipped_config()
    columns = pipeline.validity_columns(config)
    grid = config["validity_map"]
    walls = [Wall.of(wall).name for wall in grid["walls"]]
    assert walls == ["no-slip", "5.0"]
    assert set(columns) == {(wall, str(slope)) for wall in walls for slope in grid["slope_deg"]} | {("7.0", "26.0")}
    narrow = columns[("no-slip", "26.0")]["points"]
    assert [p["eps"] for p in narrow] == validity_grid.aspect_ratios(
        grid["eps_min"], grid["eps_max"], grid["eps_per_decade"]
    )
    quoted = [(p["eps"], p["levels"], p["case"]) for p in narrow if p["case"]]
    assert quoted == [(0.1, config["full_rheology"]["levels"], "narrow_no_slip")]
    assert columns[("7.0", "26.0")]["points"] == [
        {"eps": 0.01, "levels": config["full_rheology"]["levels"], "case": "wide_slip"}
    ]
    assert all(p["levels"] == grid["levels"] for p in columns[("5.0", str(grid["slope_deg"][0]))]["points"])


@pytest.mark.parametrize(
    ("change", "message"),
    [
        pytest.param(
            {"slope_deg": [26.0, 29.5]}, "config key validity_map.slope_deg[1]: slope_deg = 29.5", id="ill-posed-slope"
        ),
        pytest.param({"eps_min": 0.2, "eps_max": 0.3}, "config key validity_map: no 10^(k/4) lies in", id="empty-grid"),
    ],
)
def test_a_bad_map_config_is_refused_naming_the_key(change, message):
    config = shipped_config()
    config["validity_map"].update(change)
    with pytest.raises(ValueError, match=re.escape(message)):
        check_config(config)
