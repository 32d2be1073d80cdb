"""Measured data of §7 (Figures 9–11): the file schemas and their validation.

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
* when a material is given, every slope ζ must lie in its (ζ₁, ζ₂), where the theory is
  well posed;
* rows are counted from 1 at the first data row (header, blank and comment lines not
  counted).

Validation reports every bad cell at once, each with the file, data row, line, column, value
and the rule it breaks, so one run shows everything to fix.  This module needs only the
standard library: the workflow validates the measured files when it is parsed, before any job.
"""

import csv
import math
from dataclasses import dataclass
from pathlib import Path

from chuteflow.physics.material import Material

NOTE_COLUMN = "note"
"""Optional free-text column allowed in every file and kept as text (e.g. the run id)."""

ROW_COLUMN = "data_row"
"""Column added on loading: the 1-based data row of the file each measurement came from."""

MASS_FLUX = "mass_flux"
"""Name of the mass-flux schema and value of the ``quantity`` column of the misfit table."""

SURFACE_VELOCITY = "surface_velocity"
"""Name of the surface-velocity schema and value of the ``quantity`` column of the misfits."""


@dataclass(frozen=True)
class Problem:
    """One thing wrong with a measurement file; ``row``/``column`` are ``None`` for the whole file."""

    path: str
    message: str
    row: int | None = None
    line: int | None = None
    column: str | None = None
    value: str | None = None

    def __str__(self) -> str:
        where = self.path
        if self.row is not None:
            where += f": data row {self.row}" + (f" (line {self.line})" if self.line is not None else "")
        if self.column is not None:
            where += f", column {self.column!r}"
        value = f" value {self.value!r}:" if self.value is not None else ""
        return f"{where}:{value} {self.message}"


class MeasurementFileError(ValueError):
    """A measurement file is malformed; the message lists every problem (file, row, column, value).

    ``problems`` holds the individual :class:`Problem` records.
    """

    def __init__(self, problems: "list[Problem]") -> None:
        self.problems = list(problems)
        super().__init__("\n".join(str(problem) for problem in self.problems))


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
        Column("slope_deg", "ζ [deg]: chute inclination"),
        Column("h0_mm", "h₀ [mm]: measured flow thickness", **_POSITIVE),
        Column("M_kg_s", "M [kg s⁻¹]: measured mass flux", **_POSITIVE),
        Column("M_err_kg_s", "uncertainty of M [kg s⁻¹]", required=False, **_NON_NEGATIVE),
        Column("h0_err_mm", "uncertainty of h₀ [mm]", required=False, **_NON_NEGATIVE),
    ),
    series=("W_mm", "slope_deg"),
)
"""``mass_flux.csv``: one row per experiment of Figure 9."""

SURFACE_VELOCITY_SCHEMA = Schema(
    name=SURFACE_VELOCITY,
    filename="surface_velocity.csv",
    columns=(
        Column("W_mm", "W [mm]: channel width", **_POSITIVE),
        Column("h0_mm", "h₀ [mm]: measured flow thickness", **_POSITIVE),
        Column("slope_deg", "ζ [deg]: chute inclination"),
        Column("y_mm", "y [mm]: cross-slope position from one sidewall, in [0, W]", **_NON_NEGATIVE),
        Column("us_m_s", "u_s [m s⁻¹]: measured surface velocity", **_NON_NEGATIVE),
        Column("us_err_m_s", "uncertainty of u_s [m s⁻¹]", required=False, **_NON_NEGATIVE),
    ),
    series=("W_mm", "slope_deg", "h0_mm"),
)
"""``surface_velocity.csv``: one row per cross-slope position of Figures 10–11."""

SCHEMAS = {MASS_FLUX: MASS_FLUX_SCHEMA, SURFACE_VELOCITY: SURFACE_VELOCITY_SCHEMA}
"""The schemas by name."""


def schema_named(schema: "Schema | str") -> "Schema":
    """``schema`` itself, or the schema of that name."""
    if isinstance(schema, Schema):
        return schema
    if schema not in SCHEMAS:
        raise ValueError(f"schema = {schema!r} is not one of {sorted(SCHEMAS)}")
    return SCHEMAS[schema]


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
        raise MeasurementFileError([Problem(str(path), f"not a UTF-8 text file ({error})")]) from None
    if not lines:
        raise MeasurementFileError([Problem(str(path), "no header row (the file is empty)")])
    parsed = list(csv.reader([text for _, text in lines], skipinitialspace=True))
    header = [name.strip() for name in parsed[0]]
    return header, [(lines[k][0], parsed[k]) for k in range(1, len(lines))]


def _header_problems(path: Path, header: list[str], schema: Schema) -> list[Problem]:
    problems = []
    duplicates = sorted({name for name in header if header.count(name) > 1})
    if duplicates:
        problems.append(Problem(str(path), f"header: duplicate column(s) {duplicates}"))
    unknown = [name for name in header if name not in schema.allowed]
    if unknown:
        problems.append(
            Problem(
                str(path),
                f"header: unknown column(s) {unknown}; the {schema.name} schema allows {list(schema.allowed)}",
            )
        )
    missing = [name for name in schema.required if name not in header]
    if missing:
        problems.append(
            Problem(
                str(path),
                f"header: missing required column(s) {missing}; "
                f"the {schema.name} schema requires {list(schema.required)}",
            )
        )
    return problems


def _parse_value(text: str, column: Column) -> tuple[float, str | None]:
    """The value of one cell and, if it breaks a rule of ``column``, the rule it breaks."""
    if text == "":
        return math.nan, ("empty value in a required column" if column.required else None)
    try:
        value = float(text)
    except ValueError:
        return math.nan, "is not a number"
    if not math.isfinite(value):
        return math.nan, "is not finite"
    too_low = value <= column.lower if column.lower_open else value < column.lower
    if too_low:
        bound = "> " if column.lower_open else ">= "
        return value, f"{column.description} must be {bound}{column.lower:g}"
    return value, None


def _row_problems(record: dict, material: Material | None, where: dict) -> list[Problem]:
    """Rules across the cells of one row: y within [0, W], ζ within (ζ₁, ζ₂) of ``material``."""
    problems = []
    y, width = record.get("y_mm", math.nan), record.get("W_mm", math.nan)
    if y > width:
        problems.append(
            Problem(**where, column="y_mm", value=f"{y:g}", message=f"lies outside the channel [0, W_mm = {width:g}]")
        )
    zeta = record.get("slope_deg", math.nan)
    if material is not None and math.isfinite(zeta):
        try:
            material.check_slope(zeta)
        except ValueError as error:
            problems.append(Problem(**where, column="slope_deg", value=f"{zeta:g}", message=str(error)))
    return problems


def read_measurements(path: str | Path, schema: "Schema | str", material: Material | None = None) -> list[dict]:
    """The validated records of one measurement file, one dict per data row.

    Each record has the schema's columns (absent optional ones as NaN), ``note`` if the file
    has it, and :data:`ROW_COLUMN`.  With ``material``, slopes must lie in its (ζ₁, ζ₂).
    Raises ``FileNotFoundError`` if the file does not exist, and :class:`MeasurementFileError`
    listing every problem (see the module docstring) if it is malformed.
    """
    schema = schema_named(schema)
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"{schema.name} measurement file {path} does not exist")
    header, rows = _read_rows(path)
    problems = _header_problems(path, header, schema)
    if problems:
        raise MeasurementFileError(problems)
    if not rows:
        raise MeasurementFileError([Problem(str(path), "header but no data rows")])
    position = {name: k for k, name in enumerate(header)}
    records = []
    for row, (line, fields) in enumerate(rows, start=1):
        where = {"path": str(path), "row": row, "line": line}
        if len(fields) != len(header):
            problems.append(Problem(**where, message=f"{len(fields)} fields, the header has {len(header)}"))
            continue
        record: dict[str, float | str | int] = {}
        for column in schema.columns:
            if column.name not in position:
                record[column.name] = math.nan
                continue
            text = fields[position[column.name]].strip()
            record[column.name], broken = _parse_value(text, column)
            if broken:
                problems.append(Problem(**where, column=column.name, value=text, message=broken))
        if NOTE_COLUMN in position:
            record[NOTE_COLUMN] = fields[position[NOTE_COLUMN]].strip()
        problems += _row_problems(record, material, where)
        record[ROW_COLUMN] = row
        records.append(record)
    if problems:
        raise MeasurementFileError(problems)
    return records


def file_problems(path: str | Path, schema: "Schema | str", material: Material | None = None) -> list[Problem]:
    """Every problem of the measurement file at ``path`` (empty if it is valid or absent)."""
    if not Path(path).is_file():
        return []
    try:
        read_measurements(path, schema, material)
    except MeasurementFileError as error:
        return error.problems
    return []
