"""Measured data of §7 (Figures 9–11): file schemas, loading with validation, and misfits.

Two CSV files may be supplied under ``data/experiments/`` (schemas in its ``README.md``):

* ``mass_flux.csv`` — balance mass flux M against flow thickness h₀ (Figure 9);
* ``surface_velocity.csv`` — PIV surface velocity u_s across the channel (Figures 10–11).

Rules shared by both files:

* a header row names the columns; their order is free;
* blank lines and lines whose first non-blank character is ``#`` are skipped (provenance
  notes);
* every required column must be present and hold a finite number in every row; an
  optional column may be absent, or empty in some rows (read as NaN);
* a column that is neither in the schema nor the free-text ``note`` column is an error, so
  a misspelt column (``M_error_kg_s``) cannot pass silently;
* rows are counted from 1 at the first data row (header, blank and comment lines not
  counted); every error names the file, that data row, its line in the file and the column.

A missing file is not an error here: :func:`load_optional` returns ``None`` and the caller
decides.  The slope ζ is checked against (ζ₁, ζ₂) only when the theory is computed
(:func:`mass_flux_theory`, :func:`surface_velocity_theory`), again naming the row.
"""

import csv
import math
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from chuteflow.channel import MM, Channel
from chuteflow.materials import Material

NOTE_COLUMN = "note"
"""Optional free-text column allowed in every file and kept as text (e.g. the run id)."""

ROW_COLUMN = "data_row"
"""Column added on loading: the 1-based data row of the file each measurement came from."""

MASS_FLUX = "mass_flux"
"""Name of the mass-flux schema and value of the ``quantity`` column of the misfit table."""

SURFACE_VELOCITY = "surface_velocity"
"""Name of the surface-velocity schema and value of the ``quantity`` column of the misfits."""


class MeasurementFileError(ValueError):
    """A measurement file is malformed; the message names the file, row and column."""


@dataclass(frozen=True)
class Column:
    """One numeric column of a measurement file."""

    name: str
    """Header name, with its unit as suffix (``_mm``, ``_deg``, ``_kg_s``, ``_m_s``)."""
    description: str
    """What the column holds, with symbol and unit."""
    required: bool = True
    """Whether the column must be present (and filled in every row)."""
    lower: float = -math.inf
    """Lower bound of the valid values."""
    lower_open: bool = True
    """Whether ``lower`` itself is excluded (``True``: values must exceed it)."""


@dataclass(frozen=True)
class Schema:
    """The columns of one measurement file and how its rows group into series."""

    name: str
    """Short name: ``"mass_flux"`` or ``"surface_velocity"``."""
    filename: str
    """Conventional file name under ``data/experiments/``."""
    columns: tuple[Column, ...]
    """The numeric columns, required first."""
    series: tuple[str, ...]
    """Columns whose values identify one experimental series (one curve of a figure)."""

    @property
    def required(self) -> tuple[str, ...]:
        """Names of the required columns."""
        return tuple(c.name for c in self.columns if c.required)

    @property
    def allowed(self) -> tuple[str, ...]:
        """Every column name the file may contain."""
        return tuple(c.name for c in self.columns) + (NOTE_COLUMN,)


_POSITIVE = {"lower": 0.0, "lower_open": True}
_NON_NEGATIVE = {"lower": 0.0, "lower_open": False}

MASS_FLUX_SCHEMA = Schema(
    name=MASS_FLUX,
    filename="mass_flux.csv",
    columns=(
        Column("W_mm", "W [mm]: channel width", **_POSITIVE),
        Column("zeta_deg", "ζ [deg]: chute inclination"),
        Column("h0_mm", "h₀ [mm]: measured flow thickness", **_POSITIVE),
        Column("M_kg_s", "M [kg s⁻¹]: measured mass flux", **_POSITIVE),
        Column("M_err_kg_s", "uncertainty of M [kg s⁻¹]", required=False, **_NON_NEGATIVE),
        Column("h0_err_mm", "uncertainty of h₀ [mm]", required=False, **_NON_NEGATIVE),
    ),
    series=("W_mm", "zeta_deg"),
)
"""``mass_flux.csv``: one row per experiment of Figure 9."""

SURFACE_VELOCITY_SCHEMA = Schema(
    name=SURFACE_VELOCITY,
    filename="surface_velocity.csv",
    columns=(
        Column("W_mm", "W [mm]: channel width", **_POSITIVE),
        Column("h0_mm", "h₀ [mm]: measured flow thickness", **_POSITIVE),
        Column("zeta_deg", "ζ [deg]: chute inclination"),
        Column("y_mm", "y [mm]: cross-slope position from one sidewall, in [0, W]",
               **_NON_NEGATIVE),
        Column("us_m_s", "u_s [m s⁻¹]: measured surface velocity", **_NON_NEGATIVE),
        Column("us_err_m_s", "uncertainty of u_s [m s⁻¹]", required=False, **_NON_NEGATIVE),
    ),
    series=("W_mm", "zeta_deg", "h0_mm"),
)
"""``surface_velocity.csv``: one row per cross-slope position of Figures 10–11."""

SCHEMAS = {MASS_FLUX: MASS_FLUX_SCHEMA, SURFACE_VELOCITY: SURFACE_VELOCITY_SCHEMA}
"""The schemas by name."""


def _schema(schema: Schema | str) -> Schema:
    if isinstance(schema, Schema):
        return schema
    if schema not in SCHEMAS:
        raise ValueError(f"schema = {schema!r} is not one of {sorted(SCHEMAS)}")
    return SCHEMAS[schema]


def _where(path: Path, row: int, line: int, column: str) -> str:
    return f"{path}: data row {row} (line {line}), column {column!r}"


def _read_rows(path: Path) -> tuple[list[str], list[tuple[int, list[str]]]]:
    """Header and (line number, fields) of each data row, skipping blank and ``#`` lines."""
    try:
        with path.open(newline="", encoding="utf-8-sig") as handle:
            lines = [
                (number, text)
                for number, text in enumerate(handle, start=1)
                if text.strip() and not text.lstrip().startswith("#")
            ]
    except UnicodeDecodeError as error:
        raise MeasurementFileError(f"{path}: not a UTF-8 text file ({error})") from None
    if not lines:
        raise MeasurementFileError(f"{path}: no header row (the file is empty)")
    parsed = list(csv.reader([text for _, text in lines], skipinitialspace=True))
    header = [name.strip() for name in parsed[0]]
    return header, [(lines[k][0], parsed[k]) for k in range(1, len(lines))]


def _check_header(path: Path, header: list[str], schema: Schema) -> None:
    duplicates = sorted({name for name in header if header.count(name) > 1})
    if duplicates:
        raise MeasurementFileError(f"{path}: header: duplicate column(s) {duplicates}")
    unknown = [name for name in header if name not in schema.allowed]
    if unknown:
        raise MeasurementFileError(
            f"{path}: header: unknown column(s) {unknown}; "
            f"the {schema.name} schema allows {list(schema.allowed)}"
        )
    missing = [name for name in schema.required if name not in header]
    if missing:
        raise MeasurementFileError(
            f"{path}: header: missing required column(s) {missing}; "
            f"the {schema.name} schema requires {list(schema.required)}"
        )


def _parse_value(text: str, column: Column, where: str) -> float:
    if text == "":
        if column.required:
            raise MeasurementFileError(f"{where}: empty value in a required column")
        return math.nan
    try:
        value = float(text)
    except ValueError:
        raise MeasurementFileError(f"{where}: {text!r} is not a number") from None
    if not math.isfinite(value):
        raise MeasurementFileError(f"{where}: {text!r} is not finite")
    too_low = value <= column.lower if column.lower_open else value < column.lower
    if too_low:
        bound = "> " if column.lower_open else ">= "
        raise MeasurementFileError(
            f"{where}: {value:g} is invalid; {column.description} must be {bound}{column.lower:g}"
        )
    return value


def load_measurements(path: str | Path, schema: Schema | str) -> pd.DataFrame:
    """Read and validate one measurement file against ``schema`` (a :class:`Schema` or its name).

    Returns one row per data row with the schema's columns (absent optional ones as NaN),
    ``note`` if the file has it, and :data:`ROW_COLUMN`; ``attrs["source"]`` is the path.
    Raises ``FileNotFoundError`` if the file does not exist and :class:`MeasurementFileError`
    if it is malformed (see the module docstring).
    """
    schema = _schema(schema)
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"{schema.name} measurement file {path} does not exist")
    header, rows = _read_rows(path)
    _check_header(path, header, schema)
    if not rows:
        raise MeasurementFileError(f"{path}: header but no data rows")
    position = {name: k for k, name in enumerate(header)}
    records = []
    for row, (line, fields) in enumerate(rows, start=1):
        if len(fields) != len(header):
            raise MeasurementFileError(
                f"{path}: data row {row} (line {line}): {len(fields)} fields, "
                f"the header has {len(header)}"
            )
        record: dict[str, float | str | int] = {}
        for column in schema.columns:
            if column.name in position:
                text = fields[position[column.name]].strip()
                where = _where(path, row, line, column.name)
                record[column.name] = _parse_value(text, column, where)
            else:
                record[column.name] = math.nan
        if NOTE_COLUMN in position:
            record[NOTE_COLUMN] = fields[position[NOTE_COLUMN]].strip()
        if "y_mm" in record and record["y_mm"] > record["W_mm"]:
            raise MeasurementFileError(
                f"{_where(path, row, line, 'y_mm')}: y_mm = {record['y_mm']:g} lies outside "
                f"the channel [0, W_mm = {record['W_mm']:g}]"
            )
        record[ROW_COLUMN] = row
        records.append(record)
    frame = pd.DataFrame(records)
    frame.attrs["source"] = str(path)
    return frame


def load_optional(path: str | Path, schema: Schema | str) -> pd.DataFrame | None:
    """:func:`load_measurements`, or ``None`` if ``path`` does not exist (no data supplied)."""
    if not Path(path).exists():
        return None
    return load_measurements(path, schema)


def check_slopes(measured: pd.DataFrame, material: Material) -> pd.DataFrame:
    """``measured`` unchanged if every ζ lies in (ζ₁, ζ₂) of ``material``; else raise
    :class:`MeasurementFileError` naming the file, the data row and the column."""
    source = measured.attrs.get("source", "measured table")
    for _, row in measured.iterrows():
        try:
            material.check_slope(row["zeta_deg"])
        except ValueError as error:
            raise MeasurementFileError(
                f"{source}: data row {int(row[ROW_COLUMN])}, column 'zeta_deg': {error}"
            ) from None
    return measured


def empty_measurements(schema: Schema | str) -> pd.DataFrame:
    """A table with the columns :func:`load_measurements` returns and no rows (no data supplied)."""
    schema = _schema(schema)
    return pd.DataFrame({name: pd.Series(dtype=float) for name in (*(c.name for c in schema.columns), ROW_COLUMN)})


def load_mass_flux(path: str | Path) -> pd.DataFrame:
    """Load ``mass_flux.csv`` (:data:`MASS_FLUX_SCHEMA`); see :func:`load_measurements`."""
    return load_measurements(path, MASS_FLUX_SCHEMA)


def load_surface_velocity(path: str | Path) -> pd.DataFrame:
    """Load ``surface_velocity.csv`` (:data:`SURFACE_VELOCITY_SCHEMA`); see :func:`load_measurements`."""
    return load_measurements(path, SURFACE_VELOCITY_SCHEMA)


def _channel_for_row(
    source: str, position: int, row: pd.Series, material: Material, zeta_w_deg: float | None
) -> Channel:
    """The :class:`Channel` of one measured row; a bad ζ (or ζ_w) is reported with its row."""
    try:
        return Channel.from_mm(row["W_mm"], row["h0_mm"], row["zeta_deg"], zeta_w_deg, material)
    except ValueError as error:
        data_row = int(row[ROW_COLUMN]) if ROW_COLUMN in row else position
        raise MeasurementFileError(f"{source}: data row {data_row}: {error}") from None


def _with_theory(
    measured: pd.DataFrame,
    material: Material,
    zeta_w_deg: float | None,
    columns: Callable[[Channel, pd.Series], dict[str, float]],
) -> pd.DataFrame:
    """``measured`` with the theory columns that ``columns(channel, row)`` gives each row."""
    source = measured.attrs.get("source", "measured table")
    cache: dict[tuple[float, float, float], Channel] = {}
    extra = []
    for position, (_, row) in enumerate(measured.iterrows(), start=1):
        key = (float(row["W_mm"]), float(row["h0_mm"]), float(row["zeta_deg"]))
        if key not in cache:
            cache[key] = _channel_for_row(source, position, row, material, zeta_w_deg)
        extra.append(columns(cache[key], row))
    result = pd.concat(
        [measured.reset_index(drop=True), pd.DataFrame(extra)], axis=1
    )
    result.attrs = dict(measured.attrs)
    return result


def mass_flux_theory(
    measured: pd.DataFrame, material: Material, zeta_w_deg: float | None
) -> pd.DataFrame:
    """The measured mass fluxes with the theory at each measured (W, ζ, h₀) added.

    Added columns: ``eps``, ``zeta_w_deg``, ``M_viscous_kg_s`` (M of (5.6)–(5.7), the
    depth-averaged solution with Coulomb walls at ``zeta_w_deg``, ``None`` for no slip),
    ``M_inviscid_kg_s`` (M₀ of (5.8)) and ``u_f_error`` (error estimate of û_f = M/M₀).
    """
    _require_columns(measured, MASS_FLUX_SCHEMA)

    def columns(channel: Channel, _row: pd.Series) -> dict[str, float]:
        return {
            "eps": channel.eps,
            "zeta_w_deg": math.nan if zeta_w_deg is None else channel.zeta_w_deg,
            "M_viscous_kg_s": channel.mass_flux_kg_s,
            "M_inviscid_kg_s": channel.inviscid_mass_flux_kg_s,
            "u_f_error": channel.solution.error_estimate,
        }

    return _with_theory(measured, material, zeta_w_deg, columns)


def surface_velocity_theory(
    measured: pd.DataFrame, material: Material, zeta_w_deg: float | None
) -> pd.DataFrame:
    """The measured surface velocities with the theory at each measured (W, ζ, h₀, y) added.

    Added columns: ``eps``, ``zeta_w_deg``, ``y_hat`` (= y/W), ``us_viscous_m_s`` (u_s of
    (5.9) from the depth-averaged solution with Coulomb walls at ``zeta_w_deg``),
    ``us_inviscid_m_s`` ((5/3) ū₀, the inviscid û ≡ 1) and ``u_f_error``.
    """
    _require_columns(measured, SURFACE_VELOCITY_SCHEMA)

    def columns(channel: Channel, row: pd.Series) -> dict[str, float]:
        return {
            "eps": channel.eps,
            "zeta_w_deg": math.nan if zeta_w_deg is None else channel.zeta_w_deg,
            "y_hat": row["y_mm"] / row["W_mm"],
            "us_viscous_m_s": float(channel.surface_velocity_m_s(row["y_mm"] * MM)),
            "us_inviscid_m_s": channel.inviscid_surface_velocity_m_s,
            "u_f_error": channel.solution.error_estimate,
        }

    return _with_theory(measured, material, zeta_w_deg, columns)


def _require_columns(measured: pd.DataFrame, schema: Schema) -> None:
    missing = [name for name in schema.required if name not in measured.columns]
    if missing:
        raise ValueError(
            f"measured table lacks the {schema.name} column(s) {missing}; "
            f"load it with load_measurements(path, {schema.name!r})"
        )


def rms_relative_misfit(theory, measured) -> float:
    """sqrt(mean(((theory − measured)/measured)²)) [-], the RMS relative misfit."""
    theory = np.asarray(theory, dtype=float)
    measured = np.asarray(measured, dtype=float)
    return float(np.sqrt(np.mean(((theory - measured) / measured) ** 2)))


def _misfit_table(
    table: pd.DataFrame,
    quantity: str,
    series: tuple[str, ...],
    measured_column: str,
    viscous_column: str,
    inviscid_column: str,
    zeta_w_deg: float | None,
) -> pd.DataFrame:
    rows = []
    for key, group in table.groupby(list(series), sort=True):
        values = dict(zip(series, key))
        used = group[group[measured_column] > 0.0]
        rows.append(
            {
                "quantity": quantity,
                "W_mm": values["W_mm"],
                "zeta_deg": values["zeta_deg"],
                "h0_mm": values.get("h0_mm", math.nan),
                "zeta_w_deg": math.nan if zeta_w_deg is None else float(zeta_w_deg),
                "points": len(used),
                "points_excluded": len(group) - len(used),
                "rms_rel_misfit_viscous": rms_relative_misfit(
                    used[viscous_column], used[measured_column]
                ) if len(used) else math.nan,
                "rms_rel_misfit_inviscid": rms_relative_misfit(
                    used[inviscid_column], used[measured_column]
                ) if len(used) else math.nan,
            }
        )
    return pd.DataFrame(rows)


def mass_flux_misfit(
    measured: pd.DataFrame, material: Material, zeta_w_deg: float | None
) -> pd.DataFrame:
    """RMS relative misfit of the viscous (5.7) and inviscid (5.8) mass flux per series (W, ζ).

    One row per series with the columns ``quantity`` (``"mass_flux"``), ``W_mm``,
    ``zeta_deg``, ``h0_mm`` (NaN: a series spans many h₀), ``zeta_w_deg``, ``points``,
    ``points_excluded`` (always 0: M > 0 is enforced on loading),
    ``rms_rel_misfit_viscous`` and ``rms_rel_misfit_inviscid``.
    """
    table = mass_flux_theory(measured, material, zeta_w_deg)
    return _misfit_table(
        table, MASS_FLUX, MASS_FLUX_SCHEMA.series,
        "M_kg_s", "M_viscous_kg_s", "M_inviscid_kg_s", zeta_w_deg,
    )


def surface_velocity_misfit(
    measured: pd.DataFrame, material: Material, zeta_w_deg: float | None
) -> pd.DataFrame:
    """RMS relative misfit of the viscous and inviscid surface velocity (5.9) per series (W, ζ, h₀).

    Columns as :func:`mass_flux_misfit`, with ``quantity`` = ``"surface_velocity"`` and
    ``h0_mm`` the series thickness.  Points measured at u_s = 0 (allowed in the file) have
    no relative misfit; they are left out and counted in ``points_excluded``.
    """
    table = surface_velocity_theory(measured, material, zeta_w_deg)
    return _misfit_table(
        table, SURFACE_VELOCITY, SURFACE_VELOCITY_SCHEMA.series,
        "us_m_s", "us_viscous_m_s", "us_inviscid_m_s", zeta_w_deg,
    )
