"""``chuteflow check``: drift reports against the reference tables, and ``--update``."""

import pandas as pd
import pytest

from chuteflow.cli import main
from chuteflow.reproducibility.reference import ROUND_OFF, Tolerance, check, compare_tables, tolerance_for, update

TABLE = pd.DataFrame(
    {
        "case": ["a", "a", "b"],
        "y_hat": [0.0, 0.5, 0.0],
        "u_hat": [0.1, 0.9, 0.2],
        "seconds": [1.0, 2.0, 3.0],
        "error_estimate": [1e-12, 2e-12, 3e-12],
    }
)


@pytest.fixture
def tables(tmp_path):
    results, reference = tmp_path / "results", tmp_path / "reference"
    results.mkdir()
    TABLE.to_csv(results / "profiles.csv", index=False)
    update(results, reference)
    return results, reference


def test_identical_tables_pass(tables):
    assert check(*tables) == []
    assert main(["check", "--results", str(tables[0]), "--reference", str(tables[1])]) == 0


def test_a_changed_reference_value_fails_naming_file_column_and_row(tables, capsys):
    results, reference = tables
    changed = TABLE.copy()
    changed.loc[1, "u_hat"] = 0.9001
    changed.to_csv(reference / "profiles.csv", index=False)
    problems = check(results, reference)
    assert len(problems) == 1
    assert problems[0].startswith("profiles.csv: column 'u_hat', row #2 (case='a', y_hat=0.5)")
    assert "reference 0.9001, new 0.9" in problems[0]
    assert main(["check", "--results", str(results), "--reference", str(reference)]) == 1
    assert "column 'u_hat', row #2" in capsys.readouterr().out


def test_wall_times_are_not_compared_and_error_estimates_by_ratio(tables):
    results, reference = tables
    noisy = TABLE.assign(seconds=[9.0, 9.0, 9.0], error_estimate=[1.9e-12, 1.1e-12, 3e-12])
    noisy.to_csv(results / "profiles.csv", index=False)
    assert check(results, reference) == []
    assert tolerance_for("seconds").absolute is None
    assert tolerance_for("u_f").relative == 1e-7


@pytest.mark.parametrize(
    "changed",
    [
        pytest.param([2.1e-12, 2e-12, 3e-12], id="twice-and-more-larger"),
        pytest.param([1e-12, 0.9e-12, 3e-12], id="more-than-twice-smaller"),
        pytest.param([1e-12, 2e-12, 0.0], id="zero"),
        pytest.param([1e-12, -2e-12, 3e-12], id="sign"),
    ],
)
def test_error_estimates_are_compared_however_small(tables, changed):
    """Error estimates of order 1e-12 are far below any absolute floor; their ratio is compared."""
    results, reference = tables
    TABLE.assign(error_estimate=changed).to_csv(results / "profiles.csv", index=False)
    (problem,) = check(results, reference)
    assert "column 'error_estimate'" in problem and "within a factor 2" in problem


def test_the_relative_tolerance_admits_small_proportional_changes(tables):
    results, reference = tables
    TABLE.assign(u_hat=TABLE["u_hat"] * (1 + 5e-8)).to_csv(results / "profiles.csv", index=False)
    assert check(results, reference) == []
    TABLE.assign(u_hat=TABLE["u_hat"] * (1 + 5e-7)).to_csv(results / "profiles.csv", index=False)
    assert len(check(results, reference)) == 3
    assert tolerance_for("abs_diff") == Tolerance(1e-7)
    assert tolerance_for("error_estimate") == Tolerance(0.0, factor=2.0, round_off=ROUND_OFF)


def test_error_estimates_at_round_off_compare_equal(tables):
    """An estimate of 0 on one machine is 1.1e-16 (half an ulp of 1) on another: both are round-off,
    and 1e-12 against 0 (test above) is not.
    """
    results, reference = tables
    TABLE.assign(error_estimate=[1e-12, 2e-12, 0.0]).to_csv(reference / "profiles.csv", index=False)
    TABLE.assign(error_estimate=[1e-12, 2e-12, 1.1e-16]).to_csv(results / "profiles.csv", index=False)
    assert check(results, reference) == []
    TABLE.assign(error_estimate=[1e-12, 2e-12, 2 * ROUND_OFF]).to_csv(results / "profiles.csv", index=False)
    (problem,) = check(results, reference)
    assert "column 'error_estimate', row #3" in problem


def test_missing_extra_and_reshaped_tables_fail(tables):
    results, reference = tables
    TABLE.to_csv(results / "new.csv", index=False)
    (results / "profiles.csv").unlink()
    problems = check(results, reference)
    assert any("profiles.csv: missing" in line for line in problems)
    assert any("new.csv: extra" in line for line in problems)
    drifts = compare_tables("t.csv", TABLE, TABLE.iloc[:2])
    assert drifts[0].column == "<rows>"
    drifts = compare_tables("t.csv", TABLE, TABLE.drop(columns="seconds"))
    assert drifts[0].column == "<columns>"


def test_text_columns_must_match_exactly(tables):
    results, reference = tables
    TABLE.assign(case=["a", "a", "c"]).to_csv(results / "profiles.csv", index=False)
    (problem,) = check(results, reference)
    assert "column 'case', row #3" in problem and "must be equal" in problem


def test_update_replaces_the_references(tables):
    results, reference = tables
    TABLE.assign(u_hat=0.0).to_csv(results / "profiles.csv", index=False)
    assert check(results, reference) != []
    assert main(["check", "--update", "--results", str(results), "--reference", str(reference)]) == 0
    assert check(results, reference) == []


def test_no_references_is_a_failure(tmp_path):
    (tmp_path / "results").mkdir()
    TABLE.to_csv(tmp_path / "results" / "t.csv", index=False)
    assert check(tmp_path / "results", tmp_path / "none") == [
        f"{tmp_path / 'none'}: holds no reference tables (run chuteflow check --update)"
    ]
