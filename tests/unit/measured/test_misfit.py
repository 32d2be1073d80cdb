"""Tests of :mod:`chuteflow.measured.misfit`: measurement-file validation and theory misfits.

Every file is written by the test itself into ``tmp_path``; no measured data is used.
"""

import math

import numpy as np
import pandas as pd
import pytest

from chuteflow.measured.misfit import (
    load_mass_flux,
    load_measurements,
    load_optional,
    load_surface_velocity,
    mass_flux_misfit,
    mass_flux_theory,
    rms_relative_misfit,
    surface_velocity_misfit,
    surface_velocity_theory,
)
from chuteflow.measured.schemas import (
    MASS_FLUX_SCHEMA,
    SURFACE_VELOCITY_SCHEMA,
    MeasurementFileError,
    file_problems,
)
from chuteflow.physics.material import TABLE1
from chuteflow.physics.walls import Wall
from chuteflow.steady.channel import Channel

MASS_HEADER = "W_mm,slope_deg,h0_mm,M_kg_s"
SURFACE_HEADER = "W_mm,h0_mm,slope_deg,y_mm,us_m_s"


def write(tmp_path, text: str, name: str = "data.csv"):
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return path


def test_valid_mass_flux_file_loads(tmp_path):
    """Comments and blank lines are skipped; optional columns may be absent or empty; rows are numbered."""
    path = write(
        tmp_path,
        "# digitised from nowhere: a test file\n"
        "W_mm, slope_deg, h0_mm, M_kg_s, M_err_kg_s, note\n"
        "15, 26, 3.0, 0.007, 0.001, run A\n"
        "\n"
        "# second series\n"
        "100, 26, 4.55, 0.19, , run B\n",
    )
    table = load_mass_flux(path)
    assert list(table.columns) == [
        "W_mm",
        "slope_deg",
        "h0_mm",
        "M_kg_s",
        "M_err_kg_s",
        "h0_err_mm",
        "note",
        "data_row",
    ]
    assert table["data_row"].tolist() == [1, 2]
    assert table["M_kg_s"].tolist() == [0.007, 0.19]
    assert table["M_err_kg_s"].iloc[0] == 0.001 and math.isnan(table["M_err_kg_s"].iloc[1])
    assert table["h0_err_mm"].isna().all()
    assert table["note"].tolist() == ["run A", "run B"]
    assert table.attrs["source"] == str(path)


def test_valid_surface_velocity_file_loads(tmp_path):
    path = write(tmp_path, f"{SURFACE_HEADER},us_err_m_s\n15,3.01,28,0,0.0,0.01\n15,3.01,28,15,0.1,\n")
    table = load_surface_velocity(path)
    assert table["y_mm"].tolist() == [0.0, 15.0]
    assert table["us_m_s"].tolist() == [0.0, 0.1]


@pytest.mark.parametrize(
    ("schema", "text", "message"),
    [
        pytest.param(
            MASS_FLUX_SCHEMA,
            "W_mm,slope_deg,h0_mm\n15,26,3\n",
            r"header: missing required column\(s\) \['M_kg_s'\]",
            id="missing-flux-column",
        ),
        pytest.param(
            SURFACE_VELOCITY_SCHEMA,
            "W_mm,h0_mm,slope_deg,us_m_s\n15,3,28,0.5\n",
            r"header: missing required column\(s\) \['y_mm'\]",
            id="missing-position-column",
        ),
        pytest.param(
            MASS_FLUX_SCHEMA,
            f"{MASS_HEADER},M_error_kg_s\n15,26,3,0.01,0.001\n",
            r"header: unknown column\(s\) \['M_error_kg_s'\]",
            id="misspelt-column",
        ),
        pytest.param(
            MASS_FLUX_SCHEMA,
            f"{MASS_HEADER},h0_mm\n15,26,3,0.01,3\n",
            r"header: duplicate column\(s\) \['h0_mm'\]",
            id="duplicate-column",
        ),
        pytest.param(
            MASS_FLUX_SCHEMA,
            f"{MASS_HEADER}\n15,26,3,0.01\n15,26,3 mm,0.02\n",
            r"data row 2 \(line 3\), column 'h0_mm': value '3 mm': is not a number",
            id="non-numeric-thickness",
        ),
        pytest.param(
            MASS_FLUX_SCHEMA,
            f"{MASS_HEADER}\n15,26,3,heavy\n",
            r"data row 1 \(line 2\), column 'M_kg_s': value 'heavy': is not a number",
            id="non-numeric-flux",
        ),
        pytest.param(
            MASS_FLUX_SCHEMA,
            f"{MASS_HEADER}\n15,twenty-six,3,0.01\n",
            r"data row 1 \(line 2\), column 'slope_deg': value 'twenty-six': is not a number",
            id="non-numeric-slope",
        ),
        pytest.param(
            MASS_FLUX_SCHEMA,
            f"{MASS_HEADER}\n15,26,0,0.01\n",
            r"data row 1 \(line 2\), column 'h0_mm': value '0': .* must be > 0",
            id="zero-thickness",
        ),
        pytest.param(
            MASS_FLUX_SCHEMA,
            f"{MASS_HEADER}\n15,26,3,0.01\n15,26,-2,0.01\n",
            r"data row 2 \(line 3\), column 'h0_mm': value '-2': ",
            id="negative-thickness",
        ),
        pytest.param(
            MASS_FLUX_SCHEMA,
            f"{MASS_HEADER}\n0,26,3,0.01\n",
            r"data row 1 \(line 2\), column 'W_mm': value '0': ",
            id="zero-width",
        ),
        pytest.param(
            SURFACE_VELOCITY_SCHEMA,
            f"{SURFACE_HEADER}\n-15,3,28,0,0.5\n",
            r"data row 1 \(line 2\), column 'W_mm': value '-15': ",
            id="negative-width",
        ),
        pytest.param(
            SURFACE_VELOCITY_SCHEMA,
            f"{SURFACE_HEADER}\n15,0,28,0,0.5\n",
            r"data row 1 \(line 2\), column 'h0_mm': value '0': ",
            id="zero-thickness-surface",
        ),
        pytest.param(
            MASS_FLUX_SCHEMA,
            f"{MASS_HEADER}\n15,26,3,0\n",
            r"data row 1 \(line 2\), column 'M_kg_s': value '0': ",
            id="zero-flux",
        ),
        pytest.param(
            MASS_FLUX_SCHEMA,
            f"{MASS_HEADER}\n15,26,3,-0.01\n",
            r"data row 1 \(line 2\), column 'M_kg_s': value '-0.01': ",
            id="negative-flux",
        ),
        pytest.param(
            MASS_FLUX_SCHEMA,
            f"{MASS_HEADER},M_err_kg_s\n15,26,3,0.01,-0.001\n",
            r"column 'M_err_kg_s': value '-0.001': .* must be >= 0",
            id="negative-flux-error",
        ),
        pytest.param(
            MASS_FLUX_SCHEMA,
            f"{MASS_HEADER},h0_err_mm\n15,26,3,0.01,-1\n",
            r"column 'h0_err_mm': value '-1': ",
            id="negative-thickness-error",
        ),
        pytest.param(
            SURFACE_VELOCITY_SCHEMA,
            f"{SURFACE_HEADER}\n15,3,28,7,-0.1\n",
            r"column 'us_m_s': value '-0.1': ",
            id="negative-surface-velocity",
        ),
        pytest.param(
            SURFACE_VELOCITY_SCHEMA,
            f"{SURFACE_HEADER},us_err_m_s\n15,3,28,7,0.5,-0.1\n",
            r"column 'us_err_m_s': value '-0.1': ",
            id="negative-velocity-error",
        ),
        pytest.param(
            SURFACE_VELOCITY_SCHEMA,
            f"{SURFACE_HEADER}\n15,3,28,15.5,0.5\n",
            r"data row 1 \(line 2\), column 'y_mm': value '15.5': lies outside the channel "
            r"\[0, W_mm = 15\]",
            id="position-beyond-wall",
        ),
        pytest.param(
            SURFACE_VELOCITY_SCHEMA,
            f"{SURFACE_HEADER}\n15,3,28,-1,0.5\n",
            r"column 'y_mm': value '-1': ",
            id="negative-position",
        ),
        pytest.param(
            MASS_FLUX_SCHEMA,
            f"{MASS_HEADER}\n15,26,,0.01\n",
            r"data row 1 \(line 2\), column 'h0_mm': value '': empty value in a required column",
            id="empty-required-value",
        ),
        pytest.param(
            MASS_FLUX_SCHEMA,
            f"{MASS_HEADER}\n15,26,inf,0.01\n",
            r"column 'h0_mm': value 'inf': is not finite",
            id="infinite-thickness",
        ),
        pytest.param(
            MASS_FLUX_SCHEMA,
            f"{MASS_HEADER}\n15,26,nan,0.01\n",
            r"column 'h0_mm': value 'nan': is not finite",
            id="nan-thickness",
        ),
        pytest.param(
            MASS_FLUX_SCHEMA,
            f"# comment\n{MASS_HEADER}\n\n15,26,3,0.01\n15,26,3\n",
            r"data row 2 \(line 5\): 3 fields, the header has 4",
            id="short-row",
        ),
        pytest.param(MASS_FLUX_SCHEMA, f"{MASS_HEADER}\n", "header but no data rows", id="header-only"),
        pytest.param(MASS_FLUX_SCHEMA, "# only a comment\n\n", "no header row", id="empty-file"),
    ],
)
def test_malformed_file_is_rejected(tmp_path, schema, text, message):
    """Every error is a MeasurementFileError (a ValueError) naming the file, and row and column."""
    path = write(tmp_path, text, name="bad_measurements.csv")
    with pytest.raises(MeasurementFileError, match=message) as caught:
        load_measurements(path, schema)
    assert str(caught.value).startswith(f"{path}: ")
    assert isinstance(caught.value, ValueError)


def test_non_utf8_file_is_rejected(tmp_path):
    path = tmp_path / "latin1.csv"
    path.write_bytes(f"{MASS_HEADER},note\n15,26,3,0.01,\xe9t\xe9\n".encode("latin-1"))
    with pytest.raises(MeasurementFileError, match="not a UTF-8 text file"):
        load_mass_flux(path)


def test_missing_file_is_explicit(tmp_path):
    """``load_optional`` returns None for a missing file; ``load_measurements`` raises."""
    missing = tmp_path / "mass_flux.csv"
    assert load_optional(missing, "mass_flux") is None
    with pytest.raises(FileNotFoundError, match="mass_flux measurement file .* does not exist"):
        load_measurements(missing, "mass_flux")
    write(tmp_path, f"{MASS_HEADER}\n15,26,3,0.01\n", name="mass_flux.csv")
    assert len(load_optional(missing, "mass_flux")) == 1


def test_unknown_schema_name():
    expected = r"schema = 'flux' is not one of \['mass_flux', 'surface_velocity'\]"
    with pytest.raises(ValueError, match=expected):
        load_measurements("anything.csv", "flux")


@pytest.mark.parametrize(
    ("loader", "theory", "text"),
    [
        pytest.param(load_mass_flux, mass_flux_theory, f"{MASS_HEADER}\n15,26,3,0.01\n15,30,3,0.01\n", id="mass-flux"),
        pytest.param(
            load_surface_velocity,
            surface_velocity_theory,
            f"{SURFACE_HEADER}\n15,3,28,7,0.5\n15,3,18,7,0.5\n",
            id="surface-velocity",
        ),
    ],
)
def test_slope_outside_theory_range_names_row(tmp_path, loader, theory, text):
    """ζ is only required to be finite on loading; the theory rejects it, naming the row."""
    path = write(tmp_path, text)
    measured = loader(path)
    with pytest.raises(MeasurementFileError, match=rf"{path}: data row 2: slope_deg = .* is outside"):
        theory(measured, TABLE1, Wall.coulomb(10.0))


def test_theory_needs_schema_columns():
    with pytest.raises(ValueError, match=r"lacks the mass_flux column\(s\) \['M_kg_s'\]"):
        mass_flux_theory(
            pd.DataFrame({"W_mm": [15.0], "slope_deg": [26.0], "h0_mm": [3.0]}), TABLE1, Wall.coulomb(10.0)
        )


def test_rms_relative_misfit():
    assert rms_relative_misfit([1.1, 0.9], [1.0, 1.0]) == pytest.approx(0.1, rel=1e-12)
    assert rms_relative_misfit([2.0, 2.0, 2.0], [2.0, 2.0, 2.0]) == 0.0


WALLS = [pytest.param(Wall.coulomb(10.0), id="zeta_w-10"), pytest.param(Wall.coulomb(3.3), id="zeta_w-3.3")]
"""ζ_w of Figures 9–11 (walls stick at 26° and 28°) and the reduced 3.3° (walls slip)."""

MASS_SERIES = [(15.0, 26.0, [2.0, 3.0, 4.5]), (100.0, 28.0, [3.0, 6.0])]


def theory_mass_flux_file(tmp_path, factor: float, wall: Wall, inviscid: bool = False):
    """A mass_flux.csv whose M is ``factor`` times the theory (viscous, or inviscid M₀)."""
    lines = [MASS_HEADER]
    for width, zeta, thicknesses in MASS_SERIES:
        for h0 in thicknesses:
            channel = Channel.from_mm(width, h0, zeta, wall)
            m = channel.inviscid_mass_flux_kg_s if inviscid else channel.mass_flux_kg_s
            lines.append(f"{width!r},{zeta!r},{h0!r},{factor * m!r}")
    return write(tmp_path, "\n".join(lines) + "\n", name="mass_flux.csv")


@pytest.mark.parametrize(
    ("factor", "expected"),
    [
        pytest.param(1.0, 0.0, id="equal-to-theory"),
        # measured 10 % above: |theory - measured| / measured = 0.1/1.1
        pytest.param(1.1, 0.1 / 1.1, id="10-percent-above"),
        pytest.param(0.9, 0.1 / 0.9, id="10-percent-below"),
    ],
)
@pytest.mark.parametrize("wall", WALLS)
def test_mass_flux_misfit(tmp_path, factor, expected, wall):
    """A file made from the viscous theory has the expected viscous misfit, per series."""
    measured = load_mass_flux(theory_mass_flux_file(tmp_path, factor, wall))
    misfit = mass_flux_misfit(measured, TABLE1, wall)
    assert list(misfit.columns) == [
        "quantity",
        "W_mm",
        "slope_deg",
        "h0_mm",
        "zeta_w_deg",
        "points",
        "points_excluded",
        "rms_rel_misfit_viscous",
        "rms_rel_misfit_inviscid",
    ]
    assert misfit[["W_mm", "slope_deg", "points"]].values.tolist() == [[15.0, 26.0, 3], [100.0, 28.0, 2]]
    assert (misfit["quantity"] == "mass_flux").all()
    assert misfit["h0_mm"].isna().all()
    assert (misfit["zeta_w_deg"] == wall.zeta_w_deg).all()
    np.testing.assert_allclose(misfit["rms_rel_misfit_viscous"], expected, atol=1e-12)
    if factor == 1.0:  # M₀ exceeds M, most in the narrow channel
        inviscid = misfit["rms_rel_misfit_inviscid"]
        assert (inviscid > 0.01).all()
        assert inviscid.iloc[0] > inviscid.iloc[1]


def test_mass_flux_misfit_of_inviscid_file(tmp_path):
    """A file equal to M₀ (5.8) has zero inviscid misfit and a viscous misfit of 1 − û_f scale."""
    measured = load_mass_flux(theory_mass_flux_file(tmp_path, 1.0, Wall.coulomb(10.0), inviscid=True))
    misfit = mass_flux_misfit(measured, TABLE1, Wall.coulomb(10.0))
    np.testing.assert_allclose(misfit["rms_rel_misfit_inviscid"], 0.0, atol=1e-12)
    assert (misfit["rms_rel_misfit_viscous"] > 0.01).all()


SURFACE_SERIES = [(100.0, 4.55, 26.0), (15.0, 3.01, 28.0)]


def theory_surface_file(tmp_path, factor: float, wall: Wall, y_hat):
    """A surface_velocity.csv whose u_s is ``factor`` times the viscous theory (5.9)."""
    lines = [SURFACE_HEADER]
    for width, h0, zeta in SURFACE_SERIES:
        channel = Channel.from_mm(width, h0, zeta, wall)
        for y in y_hat:
            u_s = max(float(channel.surface_velocity_m_s(y * width * 1e-3)), 0.0)
            lines.append(f"{width!r},{h0!r},{zeta!r},{y * width!r},{factor * u_s!r}")
    return write(tmp_path, "\n".join(lines) + "\n", name="surface_velocity.csv")


@pytest.mark.parametrize(
    ("factor", "expected"),
    [pytest.param(1.0, 0.0, id="equal-to-theory"), pytest.param(1.1, 0.1 / 1.1, id="10-percent-above")],
)
@pytest.mark.parametrize("wall", WALLS)
def test_surface_velocity_misfit(tmp_path, factor, expected, wall):
    """A file made from the viscous theory (5.9) has the expected misfit for each profile."""
    y_hat = [0.05, 0.2, 0.35, 0.5, 0.65, 0.9]
    measured = load_surface_velocity(theory_surface_file(tmp_path, factor, wall, y_hat))
    misfit = surface_velocity_misfit(measured, TABLE1, wall)
    assert misfit[["W_mm", "slope_deg", "h0_mm", "points"]].values.tolist() == [
        [15.0, 28.0, 3.01, 6],
        [100.0, 26.0, 4.55, 6],
    ]
    assert (misfit["quantity"] == "surface_velocity").all()
    np.testing.assert_allclose(misfit["rms_rel_misfit_viscous"], expected, atol=1e-12)
    assert (misfit["rms_rel_misfit_inviscid"] > 0.05).all()


def test_surface_velocity_at_stuck_wall_is_excluded(tmp_path):
    """With ζ_w = 10° the walls stick, so u_s(0) = 0: that point has no relative misfit."""
    measured = load_surface_velocity(theory_surface_file(tmp_path, 1.0, Wall.coulomb(10.0), [0.0, 0.25, 0.5]))
    misfit = surface_velocity_misfit(measured, TABLE1, Wall.coulomb(10.0))
    assert misfit["points"].tolist() == [2, 2]
    assert misfit["points_excluded"].tolist() == [1, 1]
    np.testing.assert_allclose(misfit["rms_rel_misfit_viscous"], 0.0, atol=1e-12)


def test_surface_velocity_theory_columns(tmp_path):
    """The per-point theory: inviscid u_s = (5/3) ū₀ everywhere; viscous u_s below it."""
    measured = load_surface_velocity(theory_surface_file(tmp_path, 1.0, Wall.coulomb(3.3), [0.1, 0.5]))
    table = surface_velocity_theory(measured, TABLE1, Wall.coulomb(3.3))
    for column in ("eps", "zeta_w_deg", "y_hat", "us_viscous_m_s", "us_inviscid_m_s", "u_f_error"):
        assert column in table.columns
    u0 = np.array([TABLE1.uniform_velocity_m_s(z, h * 1e-3) for z, h in zip(table["slope_deg"], table["h0_mm"])])
    np.testing.assert_allclose(table["us_inviscid_m_s"], 5.0 / 3.0 * u0, rtol=1e-14)
    assert (table["us_viscous_m_s"] < table["us_inviscid_m_s"]).all()
    np.testing.assert_allclose(table["y_hat"], [0.1, 0.5, 0.1, 0.5], rtol=1e-14)


def test_a_slope_outside_the_theory_is_reported_with_file_row_and_column(tmp_path):
    path = tmp_path / "mass_flux.csv"
    path.write_text("W_mm,slope_deg,h0_mm,M_kg_s\n15,26,2.0,0.01\n15,35,3.0,0.02\n")
    with pytest.raises(
        MeasurementFileError,
        match=r"mass_flux.csv: data row 2 \(line 3\), column 'slope_deg': value '35': slope_deg = 35",
    ):
        load_mass_flux(path, TABLE1)


def test_every_bad_cell_is_reported_at_once(tmp_path):
    """Not only the first problem: every cell, with its row, line, column, value and the rule it breaks."""
    path = write(
        tmp_path,
        f"{MASS_HEADER},M_err_kg_s\n15,26,-2,0.01,\n15,35,3,abc,\n\n15,26,3,0.01,-1\n15,26,3\n",
    )
    problems = [str(p) for p in file_problems(path, MASS_FLUX_SCHEMA, TABLE1)]
    assert problems == [
        f"{path}: data row 1 (line 2), column 'h0_mm': value '-2': h₀ [mm]: measured flow thickness must be > 0",
        f"{path}: data row 2 (line 3), column 'M_kg_s': value 'abc': is not a number",
        f"{path}: data row 2 (line 3), column 'slope_deg': value '35': slope_deg = 35 is outside the valid range "
        "(18.9, 29): outside (ζ₁, ζ₂) the viscosity ν (2.27) is negative and the theory is ill-posed",
        f"{path}: data row 3 (line 5), column 'M_err_kg_s': value '-1': uncertainty of M [kg s⁻¹] must be >= 0",
        f"{path}: data row 4 (line 6): 3 fields, the header has 5",
    ]
    with pytest.raises(MeasurementFileError) as caught:
        load_mass_flux(path, TABLE1)
    assert str(caught.value) == "\n".join(problems)
    assert file_problems(tmp_path / "absent.csv", MASS_FLUX_SCHEMA) == []
