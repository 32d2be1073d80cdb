"""Comparison of the pipeline's tables with the committed reference tables.

``chuteflow check --reference DIR`` compares every CSV under ``results/tables/`` with its
namesake in the reference folder ``DIR`` (this repository keeps its own in
``tests/reference/tables/``; the package does not assume it), column by column, with the
tolerances of :data:`TOLERANCES`.
A drift, a missing table or an extra table is reported and makes the check fail;
``chuteflow check --update`` copies the new tables over the references after a deliberate
change.
"""

import fnmatch
import shutil
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

RESULTS_DIR = Path("results/tables")


@dataclass(frozen=True)
class Tolerance:
    """|new − reference| ≤ absolute + relative·|reference| passes; ``None`` skips the column.

    With ``factor``, the values are compared by ratio instead: new and reference must have the
    same sign and differ by at most that factor (zero matches only zero), unless both are within
    ``round_off`` of zero.  That is how error estimates are compared: their size matters, however
    small, not their last digits; below ``round_off`` they are the last bits of a difference of
    equal numbers (0 on one machine, 1.1e-16 on another), not an estimate.
    """

    absolute: float | None
    relative: float = 0.0
    factor: float | None = None
    round_off: float = 0.0

    def describe(self) -> str:
        """The tolerance in words, for the drift report."""
        if self.factor is not None:
            return f"within a factor {self.factor:g}"
        return "not compared" if self.absolute is None else f"atol={self.absolute:g}, rtol={self.relative:g}"

    def within(self, reference: np.ndarray, new: np.ndarray) -> np.ndarray:
        """Which entries of ``new`` pass against ``reference`` (NaN passes only against NaN)."""
        both_nan = np.isnan(reference) & np.isnan(new)
        if self.factor is None:
            close = np.abs(new - reference) <= self.absolute + self.relative * np.abs(reference)
        else:
            with np.errstate(divide="ignore", invalid="ignore"):
                ratio = new / reference
            close = ((ratio > 0) & (ratio <= self.factor) & (ratio >= 1.0 / self.factor)) | (
                (np.abs(new) <= self.round_off) & (np.abs(reference) <= self.round_off)
            )
        return close | both_nan


ROUND_OFF = 4 * float(np.finfo(np.float64).eps)
"""Error estimates at most this far from zero are round-off (8.9e-16)."""

TOLERANCES: tuple[tuple[str, Tolerance], ...] = (
    # Wall times differ from run to run and machine to machine.
    ("seconds*", Tolerance(None)),
    ("*_seconds", Tolerance(None)),
    # Error estimates: their size is compared, however small, within a factor of 2, down to a few
    # units of double-precision round-off of O(1) numbers. Observed orders computed from
    # differences near round-off are noise.
    ("error*", Tolerance(0.0, factor=2.0, round_off=ROUND_OFF)),
    ("*_error*", Tolerance(0.0, factor=2.0, round_off=ROUND_OFF)),
    ("observed_order", Tolerance(None)),
    ("abs_diff", Tolerance(1e-7)),
    # Iteration counts may change by one with the last bits of a residual.
    ("newton_iterations", Tolerance(2.0)),
    # X5's fitted walls (chuteflow.studies.unification): scipy's least_squares stops once a step
    # is shorter than xtol = 1e-8 times the norm of the parameter vector (ζ_w1 and ζ_w2 − ζ_w1 in
    # degrees, ln S), at most 60 in the shipped fits, so a fitted angle is determined to about
    # 6e-7 degrees: below that, where it stops follows the last bits of the finite-difference
    # Jacobians (2.8e-9° between two machines with the same packages, 2026-12-24). The
    # discrepancy it minimises keeps the default tolerance. The number of evaluations follows
    # the same path of iterates (52 and 49 there), so its size is compared.
    ("depth_averaged_*_deg", Tolerance(1e-6, 1e-7)),
    ("full_*_deg", Tolerance(1e-6, 1e-7)),
    ("evaluations", Tolerance(0.0, factor=1.5)),
    # Everything else: the solvers converge to ~1e-10; finite-element fields to their
    # linear-solver tolerance. 1e-7 relative catches any change of method or parameter.
    ("*", Tolerance(1e-9, 1e-7)),
)
"""(column pattern, tolerance), first match wins: the one place where tolerances are defined."""


KEY_COLUMNS = (
    "case",
    "theory",
    "model",
    "quantity",
    "wall",
    "eps",
    "slope_deg",
    "zeta_w_deg",
    "W_mm",
    "h0_mm",
    "y_hat",
    "z_hat",
    "y_mm",
    "panels",
    "level",
    "regularisation",
)
"""Columns that identify a row in a drift report."""


def tolerance_for(column: str) -> Tolerance:
    """The tolerance of ``column``: the first pattern of :data:`TOLERANCES` it matches."""
    for pattern, tolerance in TOLERANCES:
        if fnmatch.fnmatchcase(column, pattern):
            return tolerance
    raise AssertionError("the last pattern '*' matches every column")


@dataclass(frozen=True)
class Drift:
    """One difference between a new table and its reference."""

    table: str
    column: str
    row: str
    reference: object
    new: object
    tolerance: str

    def __str__(self) -> str:
        return (
            f"{self.table}: column {self.column!r}, row {self.row}: "
            f"reference {self.reference!r}, new {self.new!r} ({self.tolerance})"
        )


def _plain(value: object) -> object:
    """A numpy scalar as the Python number it holds, for readable reports."""
    return value.item() if isinstance(value, np.generic) else value


def _row_key(frame: pd.DataFrame, index: int) -> str:
    keys = [c for c in KEY_COLUMNS if c in frame.columns]
    if not keys:
        return f"#{index + 1}"
    values = ", ".join(f"{c}={_plain(frame[c].iloc[index])!r}" for c in keys)
    return f"#{index + 1} ({values})"


def compare_tables(name: str, reference: pd.DataFrame, new: pd.DataFrame, limit: int = 20) -> list[Drift]:
    """The drifts of ``new`` from ``reference``: changed shape, columns, or values out of tolerance.

    At most ``limit`` value drifts are listed per column.
    """
    if list(reference.columns) != list(new.columns):
        return [Drift(name, "<columns>", "-", list(reference.columns), list(new.columns), "must be equal")]
    if len(reference) != len(new):
        return [Drift(name, "<rows>", "-", len(reference), len(new), "must be equal")]
    drifts = []
    for column in reference.columns:
        tolerance = tolerance_for(column)
        ref, got = reference[column], new[column]
        if tolerance.absolute is None:
            continue
        if pd.api.types.is_numeric_dtype(ref) and pd.api.types.is_numeric_dtype(got):
            bad = np.flatnonzero(~tolerance.within(ref.to_numpy(float), got.to_numpy(float)))
            description = tolerance.describe()
        else:
            bad = np.flatnonzero(~((ref == got) | (ref.isna() & got.isna())).to_numpy())
            description = "must be equal"
        for index in bad[:limit]:
            drifts.append(
                Drift(
                    name,
                    column,
                    _row_key(reference, index),
                    _plain(ref.iloc[index]),
                    _plain(got.iloc[index]),
                    description,
                )
            )
    return drifts


def check(results: Path, reference: Path) -> list[str]:
    """Report lines for every drift, missing table and extra table; empty when all match."""
    new_names = {p.name for p in Path(results).glob("*.csv")}
    reference_names = {p.name for p in Path(reference).glob("*.csv")}
    if not reference_names:
        return [f"{reference}: holds no reference tables (run chuteflow check --update)"]
    problems = [f"{name}: missing from {results} (it has a reference)" for name in sorted(reference_names - new_names)]
    problems += [
        f"{name}: extra in {results} (no reference; run with --update)" for name in sorted(new_names - reference_names)
    ]
    for name in sorted(new_names & reference_names):
        drifts = compare_tables(name, pd.read_csv(Path(reference) / name), pd.read_csv(Path(results) / name))
        problems += [str(d) for d in drifts]
    return problems


def update(results: Path, reference: Path) -> list[str]:
    """Replace the reference tables by the new ones; return the names written."""
    tables = sorted(Path(results).glob("*.csv"))
    if not tables:
        raise ValueError(f"results = {str(results)!r} holds no tables: run snakemake first")
    Path(reference).mkdir(parents=True, exist_ok=True)
    for stale in Path(reference).glob("*.csv"):
        stale.unlink()
    for table in tables:
        shutil.copyfile(table, Path(reference) / table.name)
    return [t.name for t in tables]
