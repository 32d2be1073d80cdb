"""Measured data of §7 (Figures 9–11) against the theory: loading, theory columns and misfits.

The file schemas and their validation are in :mod:`chuteflow.measured.schemas`; this module loads
validated files as tables, adds the depth-averaged theory at each measured channel and
computes the misfits of the viscous and inviscid theories.
"""

import math
from collections.abc import Callable
from pathlib import Path

import numpy as np
import pandas as pd

from chuteflow.measured.schemas import (
    MASS_FLUX,
    MASS_FLUX_SCHEMA,
    ROW_COLUMN,
    SURFACE_VELOCITY,
    SURFACE_VELOCITY_SCHEMA,
    MeasurementFileError,
    Problem,
    Schema,
    read_measurements,
    schema_named,
)
from chuteflow.physics.material import Material
from chuteflow.physics.walls import Wall
from chuteflow.steady.channel import MM, Channel


def load_measurements(path: str | Path, schema: Schema | str, material: Material | None = None) -> pd.DataFrame:
    """The validated measurement file at ``path`` as a table.

    See :func:`~chuteflow.measured.schemas.read_measurements`.

    One row per data row; ``attrs["source"]`` is the path.
    """
    frame = pd.DataFrame(read_measurements(path, schema, material))
    frame.attrs["source"] = str(path)
    return frame


def load_optional(path: str | Path, schema: Schema | str, material: Material | None = None) -> pd.DataFrame | None:
    """:func:`load_measurements`, or ``None`` if ``path`` does not exist (no data supplied)."""
    if not Path(path).exists():
        return None
    return load_measurements(path, schema, material)


def empty_measurements(schema: Schema | str) -> pd.DataFrame:
    """A table with the columns :func:`load_measurements` returns and no rows (no data supplied)."""
    schema = schema_named(schema)
    return pd.DataFrame({name: pd.Series(dtype=float) for name in (*(c.name for c in schema.columns), ROW_COLUMN)})


def load_mass_flux(path: str | Path, material: Material | None = None) -> pd.DataFrame:
    """Load ``mass_flux.csv`` (:data:`~chuteflow.measured.schemas.MASS_FLUX_SCHEMA`)."""
    return load_measurements(path, MASS_FLUX_SCHEMA, material)


def load_surface_velocity(path: str | Path, material: Material | None = None) -> pd.DataFrame:
    """Load ``surface_velocity.csv`` (:data:`~chuteflow.measured.schemas.SURFACE_VELOCITY_SCHEMA`)."""
    return load_measurements(path, SURFACE_VELOCITY_SCHEMA, material)


def _channel_for_row(source: str, position: int, row: pd.Series, material: Material, wall: Wall) -> Channel:
    """The :class:`Channel` of one measured row; a bad ζ (or ζ_w) is reported with its row."""
    try:
        return Channel.from_mm(row["W_mm"], row["h0_mm"], row["slope_deg"], wall, material)
    except ValueError as error:
        data_row = int(row[ROW_COLUMN]) if ROW_COLUMN in row else position
        raise MeasurementFileError([Problem(source, str(error), row=data_row)]) from None


def _with_theory(
    measured: pd.DataFrame,
    material: Material,
    wall: Wall,
    columns: Callable[[Channel, pd.Series], dict[str, float]],
) -> pd.DataFrame:
    """``measured`` with the theory columns that ``columns(channel, row)`` gives each row."""
    source = measured.attrs.get("source", "measured table")
    cache: dict[tuple[float, float, float], Channel] = {}
    extra = []
    for position, (_, row) in enumerate(measured.iterrows(), start=1):
        key = (float(row["W_mm"]), float(row["h0_mm"]), float(row["slope_deg"]))
        if key not in cache:
            cache[key] = _channel_for_row(source, position, row, material, wall)
        extra.append(columns(cache[key], row))
    result = pd.concat([measured.reset_index(drop=True), pd.DataFrame(extra)], axis=1)
    result.attrs = dict(measured.attrs)
    return result


def mass_flux_theory(measured: pd.DataFrame, material: Material, wall: Wall) -> pd.DataFrame:
    """The measured mass fluxes with the theory at each measured (W, ζ, h₀) added.

    Added columns: ``eps``, ``zeta_w_deg``, ``M_viscous_kg_s`` (M of (5.6)–(5.7), the
    depth-averaged solution with walls ``wall``),
    ``M_inviscid_kg_s`` (M₀ of (5.8)) and ``u_f_error`` (error estimate of û_f = M/M₀).
    """
    _require_columns(measured, MASS_FLUX_SCHEMA)

    def columns(channel: Channel, _row: pd.Series) -> dict[str, float]:
        return {
            "eps": channel.eps,
            "zeta_w_deg": wall.zeta_w_deg,
            "M_viscous_kg_s": channel.mass_flux_kg_s,
            "M_inviscid_kg_s": channel.inviscid_mass_flux_kg_s,
            "u_f_error": channel.solution.error_estimate,
        }

    return _with_theory(measured, material, wall, columns)


def surface_velocity_theory(measured: pd.DataFrame, material: Material, wall: Wall) -> pd.DataFrame:
    """The measured surface velocities with the theory at each measured (W, ζ, h₀, y) added.

    Added columns: ``eps``, ``zeta_w_deg``, ``y_hat`` (= y/W), ``us_viscous_m_s`` (u_s of
    (5.9) from the depth-averaged solution with walls ``wall``),
    ``us_inviscid_m_s`` ((5/3) ū₀, the inviscid û ≡ 1) and ``u_f_error``.
    """
    _require_columns(measured, SURFACE_VELOCITY_SCHEMA)

    def columns(channel: Channel, row: pd.Series) -> dict[str, float]:
        return {
            "eps": channel.eps,
            "zeta_w_deg": wall.zeta_w_deg,
            "y_hat": row["y_mm"] / row["W_mm"],
            "us_viscous_m_s": float(channel.surface_velocity_m_s(row["y_mm"] * MM)),
            "us_inviscid_m_s": channel.inviscid_surface_velocity_m_s,
            "u_f_error": channel.solution.error_estimate,
        }

    return _with_theory(measured, material, wall, columns)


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
    wall: Wall,
) -> pd.DataFrame:
    rows = []
    for key, group in table.groupby(list(series), sort=True):
        values = dict(zip(series, key))
        used = group[group[measured_column] > 0.0]
        rows.append(
            {
                "quantity": quantity,
                "W_mm": values["W_mm"],
                "slope_deg": values["slope_deg"],
                "h0_mm": values.get("h0_mm", math.nan),
                "zeta_w_deg": wall.zeta_w_deg,
                "points": len(used),
                "points_excluded": len(group) - len(used),
                "rms_rel_misfit_viscous": rms_relative_misfit(used[viscous_column], used[measured_column])
                if len(used)
                else math.nan,
                "rms_rel_misfit_inviscid": rms_relative_misfit(used[inviscid_column], used[measured_column])
                if len(used)
                else math.nan,
            }
        )
    return pd.DataFrame(rows)


def mass_flux_misfit(measured: pd.DataFrame, material: Material, wall: Wall) -> pd.DataFrame:
    """RMS relative misfit of the viscous (5.7) and inviscid (5.8) mass flux per series (W, ζ).

    One row per series with the columns ``quantity`` (``"mass_flux"``), ``W_mm``,
    ``slope_deg``, ``h0_mm`` (NaN: a series spans many h₀), ``zeta_w_deg``, ``points``,
    ``points_excluded`` (always 0: M > 0 is enforced on loading),
    ``rms_rel_misfit_viscous`` and ``rms_rel_misfit_inviscid``.
    """
    table = mass_flux_theory(measured, material, wall)
    return _misfit_table(
        table,
        MASS_FLUX,
        MASS_FLUX_SCHEMA.series,
        "M_kg_s",
        "M_viscous_kg_s",
        "M_inviscid_kg_s",
        wall,
    )


def surface_velocity_misfit(measured: pd.DataFrame, material: Material, wall: Wall) -> pd.DataFrame:
    """RMS relative misfit of the viscous and inviscid surface velocity (5.9) per series (W, ζ, h₀).

    Columns as :func:`mass_flux_misfit`, with ``quantity`` = ``"surface_velocity"`` and
    ``h0_mm`` the series thickness.  Points measured at u_s = 0 (allowed in the file) have
    no relative misfit; they are left out and counted in ``points_excluded``.
    """
    table = surface_velocity_theory(measured, material, wall)
    return _misfit_table(
        table,
        SURFACE_VELOCITY,
        SURFACE_VELOCITY_SCHEMA.series,
        "us_m_s",
        "us_viscous_m_s",
        "us_inviscid_m_s",
        wall,
    )
