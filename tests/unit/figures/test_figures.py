"""The figures draw what their tables hold, and each figure is declared once.

The figures are drawn from the reference tables (``tests/reference/tables/``, a cold run of the
shipped config) and their matplotlib axes are read back: each curve's data must be the
table's columns, in the order and style the caption describes.
"""

from pathlib import Path

import matplotlib
import numpy as np
import pandas as pd
import pytest
import yaml

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402

from chuteflow.figures import FIGURES, figure  # noqa: E402
from chuteflow.figures.declaration import Figure, table  # noqa: E402
from chuteflow.pipeline.figures import draw_figure  # noqa: E402

REPOSITORY = Path(__file__).resolve().parents[3]
TABLES = REPOSITORY / "tests" / "reference" / "tables"


@pytest.fixture
def drawn():
    """draw(name, keyword=file name, …): figure ``name`` drawn from reference tables, closed after the test."""
    figures = []

    def draw(name, **files):
        drawn_figure = draw_figure(name, {key: str(TABLES / file) for key, file in files.items()})
        figures.append(drawn_figure)
        return drawn_figure

    yield draw
    for drawn_figure in figures:
        plt.close(drawn_figure)


def reference(name: str) -> pd.DataFrame:
    return pd.read_csv(TABLES / name)


def assert_line(line, x, y):
    np.testing.assert_array_equal(line.get_xydata(), np.column_stack([np.asarray(x), np.asarray(y)]))


def test_figure_2_draws_each_aspect_ratio_of_its_table_and_the_inviscid_line(drawn):
    profiles = reference("fig02_profiles.csv")
    lines = drawn("fig02", profiles="fig02_profiles.csv").axes[0].get_lines()
    groups = list(profiles.groupby("eps"))
    assert len(groups) == 7 and len(lines) == len(groups) + 1
    for line, (eps, group) in zip(lines, groups):
        assert line.get_label() == f"$\\varepsilon = {eps:g}$"
        assert_line(line, group["y_hat"], group["u_hat"])
    inviscid = lines[-1]
    assert list(inviscid.get_ydata()) == [1.0, 1.0] and inviscid.get_linestyle() == "--"


def test_figure_3_draws_each_wall_angle_and_the_inset_wall_velocity_with_the_critical_angle(drawn):
    profiles = reference("fig03_profiles.csv")
    slip = reference("fig03_slip_velocity.csv")
    axis = drawn("fig03", profiles="fig03_profiles.csv", slip_velocity="fig03_slip_velocity.csv").axes[0]
    for line, (angle, group) in zip(axis.get_lines(), profiles.groupby("zeta_w_deg")):
        assert line.get_label() == f"$\\zeta_w = {angle:g}^\\circ$"
        assert_line(line, group["y_hat"], group["u_hat"])
    assert len(axis.get_lines()) == profiles["zeta_w_deg"].nunique() + 1
    (inset,) = axis.child_axes
    curve, critical = inset.get_lines()
    assert_line(curve, slip["zeta_w_deg"], slip["u_wall"])
    assert list(critical.get_xdata()) == [slip["zeta_w_star_deg"].iloc[0]] * 2


def test_figure_4_bounds_the_no_slip_region_by_the_critical_angle_in_both_panels(drawn):
    left, right = drawn(
        "fig04", against_eps="fig04a_critical_wall_friction.csv", against_slope="fig04b_critical_wall_friction.csv"
    ).axes
    by_eps = reference("fig04a_critical_wall_friction.csv").sort_values("eps")
    by_slope = reference("fig04b_critical_wall_friction.csv").sort_values("slope_deg")
    (boundary,) = left.get_lines()
    assert_line(boundary, by_eps["eps"], by_eps["zeta_w_star_deg"])
    assert left.get_xscale() == "log"
    (boundary,) = right.get_lines()
    assert_line(boundary, by_slope["slope_deg"], by_slope["zeta_w_star_deg"])


@pytest.mark.parametrize(
    ("name", "file", "x", "vertical"),
    [("fig07", "fig07_depth_averaged.csv", "y_hat", False), ("fig08", "fig08_width_averaged.csv", "z_hat", True)],
)
def test_figures_7_and_8_draw_both_theories_of_each_channel_solid_and_dashed(drawn, name, file, x, vertical):
    profiles = reference(file)
    lines = drawn(name, profiles=file).axes[0].get_lines()
    groups = list(profiles.groupby(["case", "theory"], sort=False))
    assert len(lines) == len(groups) == 4
    for line, ((case, theory), group) in zip(lines, groups):
        assert line.get_label() == f"{case.replace('_', ' ')}, {theory}"
        assert line.get_linestyle() == {"depth-averaged": "-", "full": "--"}[theory]
        values = (group["u_hat"], group[x]) if vertical else (group[x], group["u_hat"])
        assert_line(line, *values)


def test_figure_9_draws_the_viscous_and_inviscid_flux_of_each_series_on_both_axes(drawn):
    flux = reference("fig09_mass_flux.csv")
    linear, logarithmic = drawn("fig09", flux="fig09_mass_flux.csv", measured="measured_mass_flux.csv").axes
    series = list(flux.groupby(["W_mm", "slope_deg"], sort=False))
    assert len(series) == 5
    for axis in (linear, logarithmic):
        lines = axis.get_lines()
        for k, (_, group) in enumerate(series):
            assert_line(lines[2 * k], group["h0_mm"], group["M_kg_s"])
            assert_line(lines[2 * k + 1], group["h0_mm"], group["M0_kg_s"])
            assert lines[2 * k + 1].get_linestyle() == "--"
        texts = [text.get_text() for text in axis.texts]
        assert texts == ["no measured data supplied"]  # the reference run has no measured file
    assert len(linear.get_lines()) == 2 * len(series)
    assert logarithmic.get_lines()[-1].get_label() == "slope 5/2"


@pytest.mark.parametrize("name", ["fig10", "fig11"])
def test_figures_10_and_11_draw_each_model_and_wall_of_the_surface_table(drawn, name):
    surface = reference(f"{name}_surface_velocity.csv")
    lines = drawn(name, surface=f"{name}_surface_velocity.csv").axes[0].get_lines()
    expected = [
        (model, angle, group)
        for model in ("depth-averaged", "full")
        for angle, group in surface[surface["model"] == model].groupby("zeta_w_deg", sort=False)
    ]
    assert [line.get_label() for line in lines] == [f"{m}, $\\zeta_w = {a:g}^\\circ$" for m, a, _ in expected]
    assert [line.get_linestyle() for line in lines] == ["-", "-.", "--"]
    for line, (_, _, group) in zip(lines, expected):
        assert_line(line, group["y_hat"], group["us_hat"])


def test_figure_x2_draws_the_centreline_of_each_fed_chute_run(drawn):
    summary = reference("x2_fed_chute.csv")
    centreline = reference("x2_centreline.csv")
    figure_x2 = drawn(
        "x2",
        fed_chute="x2_fed_chute.csv",
        centreline="x2_centreline.csv",
        stations="x2_stations.csv",
        flux="fig09_mass_flux.csv",
    )
    panels = [axis for axis in figure_x2.axes if axis.get_title().startswith(("(a) W =", "(b) W ="))]
    assert len(panels) == summary["W_mm"].nunique() == 2
    for axis, (_, rows) in zip(panels, summary.groupby("W_mm", sort=False)):
        lines = [line for line in axis.get_lines() if line.get_label().startswith("M = ")]
        assert len(lines) == len(rows)
        for line, row in zip(lines, rows.itertuples()):
            group = centreline[centreline["case"] == row.case]
            assert_line(line, group["x_m"], group["h_mm"])


def test_figure_x5_draws_coincident_discrepancies_as_one_line_naming_each(drawn):
    """Panel (c)'s rows of differing walls: one horizontal line per group within COINCIDENT of the
    axis, at the group's mean, its legend entry one line per row.
    """
    from chuteflow.figures.x5 import COINCIDENT, _coincident, _common, _math

    assert _coincident([0.1180, 0.1180, 0.1182, 0.1966], 0.0015) == [[0, 1, 2], [3]]
    assert _coincident([0.0, 0.001, 0.002], 0.0015) == [[0, 1], [2]]  # within the group's first, not chained
    cases = reference("x5_wall_law.csv")
    sweep = drawn("x5", wall_law="x5_wall_law.csv", profiles="x5_profiles.csv", sweep="x5_sweep.csv").axes[2]
    horizontal = [line for line in sweep.get_lines() if len(set(line.get_ydata())) == 1 and "D =" in line.get_label()]
    entries = [line.get_label().split("\n") for line in horizontal]
    differing = cases[~cases.apply(_common, axis=1) | cases["depth_averaged_static_deg"].isna()]
    expected = [f"{_math(case)}: D = {value:.4f}" for case, value in zip(differing["case"], differing["discrepancy"])]
    assert sorted(row for entry in entries for row in entry) == sorted(expected)
    assert max(len(entry) for entry in entries) == 3  # the shipped config's three rows at D = 0.118
    low, high = sweep.get_ylim()
    heights = sorted(line.get_ydata()[0] for line in horizontal)
    assert all(b - a > COINCIDENT * (high - low) for a, b in zip(heights, heights[1:]))


def test_the_registry_holds_the_sixteen_figures_each_drawn_by_its_own_module():
    assert sorted(FIGURES) == [f"fig{n:02d}" for n in range(2, 12)] + [f"x{n}" for n in range(1, 7)]
    for name, declared in FIGURES.items():
        assert declared.module == f"chuteflow.figures.{name}"
        assert declared.in_paper == name.startswith("fig")
    with pytest.raises(ValueError, match="'fig99' is not one of"):
        figure("fig99")


def test_every_caption_is_filled_from_the_shipped_config():
    config = yaml.safe_load((REPOSITORY / "config" / "config.yaml").read_text())
    for name, declared in FIGURES.items():
        text = declared.caption_for(config)
        assert "{" not in text and "}" not in text, name
        assert text.startswith("Paper Figure" if declared.in_paper else "Beyond the paper"), name


def test_a_caption_reads_only_the_config_sections_its_figure_declares():
    config = yaml.safe_load((REPOSITORY / "config" / "config.yaml").read_text())
    honest = Figure(name="x9", tables={}, config=("fig02",), caption="ζ = {fig02[slope_deg]}°", draw=lambda: None)
    assert honest.caption_for(config) == f"ζ = {config['fig02']['slope_deg']}°"
    undeclared = Figure(name="x9", tables={}, config=("fig02",), caption="{fig03[eps]}", draw=lambda: None)
    with pytest.raises(KeyError, match="fig03"):
        undeclared.caption_for(config)
    with pytest.raises(ValueError, match="reads the config sections \\['fig02'\\], which the config lacks"):
        honest.caption_for({})


def test_a_declaration_whose_drawing_does_not_take_its_tables_is_refused():
    def draw(profiles):
        return None

    with pytest.raises(ValueError, match="draw takes \\['profiles'\\], but the declared tables are \\['surface'\\]"):
        Figure(
            name="x9",
            tables={"surface": table("surface_velocity", "surface", figure="fig10")},
            config=(),
            caption="",
            draw=draw,
        )


def test_a_figure_is_drawn_from_its_declared_tables_only():
    with pytest.raises(ValueError, match="the inputs lack \\['slip_velocity'\\]"):
        draw_figure("fig03", {"profiles": str(TABLES / "fig03_profiles.csv"), "code": "make_figure.py"})


def test_the_x4_animation_palette_holds_white_black_and_the_colour_scale():
    """Every frame of the GIF maps onto one palette: the background and text exactly, and each
    colour of the strips' scale to within 5 of 255 per channel (224 of its 256 shades).
    """
    from PIL import Image

    from chuteflow.figures.x4 import _palette

    colormap = matplotlib.colormaps["magma_r"]
    palette = _palette(colormap)
    colours = np.array(palette.getpalette()).reshape(-1, 3)
    assert len(colours) == 256
    assert {(255, 255, 255), (0, 0, 0)} <= set(map(tuple, colours))
    scale = np.round(255 * colormap(np.linspace(0.0, 1.0, 256))[:, :3]).astype(np.uint8)[None]
    mapped = Image.fromarray(scale).quantize(palette=palette, dither=Image.Dither.NONE).convert("RGB")
    assert np.abs(np.asarray(mapped, dtype=int) - scale).max() <= 5


def _drawn_with_a_third_width(tmp_path, name: str, **files: str):
    """Figure ``name`` drawn from the reference tables ``files`` (keyword=file name), the W = 15 mm
    cases of each table with a ``case`` column copied as a third width, W = 30 mm (cases ``w30_…``),
    as a config with a third channel or series would give.
    """
    inputs = {}
    for key, file in files.items():
        frame = reference(file)
        inputs[key] = str(TABLES / file)
        if "case" in frame:
            extra = frame[frame["case"].str.startswith("w15_")].assign(case=lambda f: "w30" + f["case"].str[3:])
            if "W_mm" in extra:
                extra = extra.assign(W_mm=30.0)
            inputs[key] = str(tmp_path / file)
            pd.concat([frame, extra]).to_csv(inputs[key], index=False)
    return draw_figure(name, inputs)


def test_figure_x1_draws_the_cases_and_the_history_of_each_of_three_channels(tmp_path):
    drawn_figure = _drawn_with_a_third_width(
        tmp_path, "x1", relaxation="x1_relaxation.csv", history="x1_error_history.csv", profiles="x1_profiles.csv"
    )
    titles = [axis.get_title() for axis in drawn_figure.axes]
    assert [title[:3] for title in titles] == [f"({letter})" for letter in "abcdefghi"]
    assert [title[4:] for title in titles[6:]] == ["W = 100 mm", "W = 15 mm", "W = 30 mm"]
    for axis, channel in zip(drawn_figure.axes[6:], ("w100", "w15", "w30")):  # each below its own cases
        above = [a for a in drawn_figure.axes[:6] if a.get_title()[4:].startswith(f"W = {channel[1:]} mm")]
        assert axis.get_position().x0 == pytest.approx(above[0].get_position().x0, abs=0.05)
    plt.close(drawn_figure)


def test_figure_x2_draws_a_centreline_panel_for_each_of_three_widths(tmp_path):
    """A config with a third series of X2 gets a third centreline panel and shifted letters."""
    drawn_figure = _drawn_with_a_third_width(
        tmp_path,
        "x2",
        fed_chute="x2_fed_chute.csv",
        centreline="x2_centreline.csv",
        stations="x2_stations.csv",
        flux="fig09_mass_flux.csv",
    )
    titles = [axis.get_title() for axis in drawn_figure.axes]
    assert [title[:12] for title in titles[:3]] == ["(a) W = 15 m", "(b) W = 100 ", "(c) W = 30 m"]
    assert [title[:3] for title in titles[3:]] == ["(d)", "(e)", "(f)", "(g)"]
    plt.close(drawn_figure)
    x2 = yaml.safe_load((REPOSITORY / "config" / "config.yaml").read_text())["x2"]
    words = figure("x2").words({"x2": {**x2, "series": [*x2["series"], {**x2["series"][0], "W_mm": 30.0}]}})
    assert words["x2"]["centreline_panels"] == "(a)–(c)" and words["x2"]["difference_panel"] == "(g)"
