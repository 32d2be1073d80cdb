"""Figure X5's comparison of the two theories' surface velocities (chuteflow.studies.unification)."""

import numpy as np
import pytest

from chuteflow.measured.fitting import FitNotConverged
from chuteflow.physics.walls import Wall
from chuteflow.pipeline import x5_settings
from chuteflow.steady.channel import Channel
from chuteflow.studies import unification
from workflow_runs import REPOSITORY

CHANNELS = (Channel.scaled(4.55 / 100.0, 26.0, name="fig10"), Channel.scaled(3.01 / 15.0, 28.0, name="fig11"))


def comparison(level: int, points: int = 11) -> unification.Comparison:
    return unification.Comparison(CHANNELS, unification.wall_grid(points), level)


def test_the_grid_nests_and_its_weights_integrate_linear_functions_exactly():
    fine, coarse = unification.wall_grid(21), unification.wall_grid(11)
    assert fine[::2] == pytest.approx(coarse, abs=1e-15)
    assert fine[0] == 0.0 and fine[-1] == 0.5
    for y in (fine, coarse):
        weights = unification.trapezoid_weights(y)
        assert weights.sum() == pytest.approx(1.0, abs=1e-14)
        assert weights @ (3.0 - 4.0 * np.array(y)) == pytest.approx(2.0, abs=1e-14)  # 2∫(3 − 4y) dy on [0, 1/2]


def test_frictionless_walls_agree_to_the_mesh_error_which_falls_under_refinement():
    """Both theories give û_s = 5/3 without wall friction: D → 0 with the full rheology's mesh."""
    frictionless = Wall.coulomb(0.0)
    values = [comparison(level).discrepancy(frictionless, frictionless) for level in (1, 2, 4)]
    assert values[2] < values[1] < values[0] < 0.05
    assert np.log2(values[1] / values[2]) > 1.0


def test_the_discrepancy_is_the_rms_of_the_channels_and_grows_with_wall_friction():
    compare = comparison(2)
    ten, paper = Wall.coulomb(10.0), Wall.coulomb(3.3)
    each = unification.channel_discrepancies(compare.differences(ten, ten), compare.y_hat)
    assert compare.discrepancy(ten, ten) == pytest.approx(np.sqrt(np.mean(each**2)), rel=1e-14)
    assert compare.discrepancy(paper, ten) < compare.discrepancy(ten, ten)
    assert compare.discrepancy(Wall.coulomb(1.0), Wall.coulomb(1.0)) < compare.discrepancy(ten, ten)


def test_a_depth_averaged_fit_ends_at_a_minimum_inside_its_range():
    compare = comparison(1)
    full = Wall.coulomb(10.0)
    fit = compare.fit("constant", full=full)
    angle = fit.law.static_deg
    assert 0.5 < angle < 10.0 and fit.at_bounds == ()
    assert fit.discrepancy == pytest.approx(compare.discrepancy(fit.law, full), rel=1e-12)
    for step in (-0.3, 0.3):
        assert compare.discrepancy(Wall.coulomb(angle + step), full) > fit.discrepancy


def test_a_bounded_common_fit_honours_its_bound_and_says_when_it_ends_on_it():
    fit = comparison(1).fit("constant", min_static_deg=2.0)
    assert fit.law.static_deg == pytest.approx(2.0, abs=1e-6)
    assert fit.at_bounds == ("zeta_w",)


def test_the_fit_names_a_bad_model():
    with pytest.raises(ValueError, match="model = 'quadratic'"):
        comparison(1).fit("quadratic")


@pytest.mark.parametrize(
    "edit, message",
    [
        ({"levels": [8, 4]}, "x5.levels = \\[8, 4\\]"),
        ({"constant_sweep": {"min_deg": 5.0, "max_deg": 5.0, "points": 3}}, "min_deg = 5.0 must be below"),
        (
            {"full_wall": {"static_deg": 9.0, "dynamic_deg": 2.0, "scale": 0.2}},
            "x5.full_wall = .* is not a wall \\(dynamic_deg = 2",
        ),
        (
            {"pairs": [{"name": "a", "depth_averaged": "sticky", "full": 10.0}]},
            "x5.pairs\\[0\\].depth_averaged = 'sticky' is not a wall",
        ),
    ],
)
def test_bad_x5_settings_name_their_key(edit, message):
    config = {
        "x5": {
            "pairs": [],
            "full_wall": 10.0,
            "min_static_deg": 3.3,
            "constant_sweep": {"min_deg": 0.0, "max_deg": 12.0, "points": 3},
            "levels": [1, 2],
            "y_points": 11,
        }
        | edit,
        **{figure: {"W_mm": 15.0, "h0_mm": 3.0, "slope_deg": 28.0} for figure in ("fig10", "fig11")},
    }
    with pytest.raises(ValueError, match=message):
        x5_settings(config)


def test_the_caption_states_the_answer_of_the_reference_table():
    """The X5 caption states the answer for the shipped config; its reference table (a cold run
    of that config, which `chuteflow check` holds every new run to) must give that answer: the
    unbounded common fit agrees within its error and is frictionless, every common fit with
    wall friction differs by far more than its error.
    """
    import pandas as pd
    import yaml

    from chuteflow.figures.captions import caption

    repository = REPOSITORY
    table = pd.read_csv(repository / "tests" / "reference" / "tables" / "x5_wall_law.csv")
    common = table[table["fitted"] == "common"]
    free, bounded = common[common["min_static_deg"] == 0.0], common[common["min_static_deg"] > 0.0]
    assert len(free) and len(bounded)
    assert (free["discrepancy"] <= free["discrepancy_error"]).all()
    assert (free["depth_averaged_dynamic_deg"] < 0.5).all()
    assert (bounded["discrepancy"] > 10.0 * bounded["discrepancy_error"]).all()
    text = caption("x5", yaml.safe_load((repository / "config" / "config.yaml").read_text()))
    assert "agree only for frictionless walls" in text and "no law of this family" in text


def test_a_fit_that_does_not_converge_raises_with_its_history(monkeypatch):
    import scipy.optimize

    original = scipy.optimize.least_squares
    monkeypatch.setattr(scipy.optimize, "least_squares", lambda *a, **k: original(*a, **k, max_nfev=2))
    with pytest.raises(FitNotConverged, match="last discrepancies: "):
        comparison(1).fit("constant", full=Wall.coulomb(10.0))
