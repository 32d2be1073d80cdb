"""Shared drawing: matplotlib's settings for every figure and the helpers several figures use.

Imported by the drawing functions of the figure modules when they run and by
:mod:`chuteflow.pipeline.figures`, which figure jobs import (it imports matplotlib, numpy and
pandas), never when the workflow is parsed.
"""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

# "axes.titley": titles at the top of their axes, as matplotlib places them when nothing (ticks, a
# label or an offset text) is above the axes, which is so in every figure here (their pixels are
# the same with and without it, all 16, 2026-12-25).  Left to itself, matplotlib measured every
# tick label of every axes at each layout and draw to find out: 9 % of saving Figure X1 (1.08
# against 1.19 s, medians of five interleaved pairs in fresh processes, machine_unit_s about 1.7).
plt.rcParams.update(
    {
        "font.family": "DejaVu Sans",
        "font.size": 9,
        "axes.labelsize": 10,
        "legend.fontsize": 8,
        "figure.dpi": 100,
        "savefig.bbox": "tight",
        "axes.titley": 1.0,
        "svg.hashsalt": "chuteflow",
    }
)

INVISCID_STYLE = {"color": "0.4", "linestyle": "--", "linewidth": 1.0}


def profile_axes(axis, title: str) -> None:
    """Axes of a û(ŷ) plot with the inviscid solution û = 1 dashed and the legend outside."""
    axis.axhline(1.0, label="inviscid, $\\hat u = 1$", **INVISCID_STYLE)
    axis.set(xlabel="$\\hat y$", ylabel="$\\hat u$", xlim=(0, 1), ylim=(0, 1.1), title=title)
    axis.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), frameon=False)


NO_DATA_NOTE = "no measured data supplied"


def no_data_note(axis, upper_left: bool = False) -> None:
    """Note on ``axis`` that no measured data were supplied (Figures 9–11 without measured files), in its
    lower right corner, or its upper left one where curves rising to the right would run under it.
    """
    axis.text(
        0.02 if upper_left else 0.98,
        0.98 if upper_left else 0.02,
        NO_DATA_NOTE,
        transform=axis.transAxes,
        ha="left" if upper_left else "right",
        va="top" if upper_left else "bottom",
        fontsize=7,
        color="0.4",
        style="italic",
    )


def case_title(case: pd.Series) -> str:
    """The channel of a row of a cross-section case table in words, for a panel title."""
    wall = "no slip" if case["wall"] == "no-slip" else f"slip, $\\zeta_w = {case['zeta_w_deg']:g}^\\circ$"
    return f"$\\varepsilon = {case['eps']:g}$, {wall}"


def cross_section_figure(fields: str, profiles: str, cases: str, theory: str):
    """Figures 5 and 6: û(ŷ, ẑ) with the û = û_f contour, and vertical profiles at ŷ = 0 … 0.5.

    One row per case: (left) the field, (right) û(ẑ) at the listed ŷ, the wall ŷ = 0 and the
    centreline ŷ = 0.5 solid and bold, the others dashed.
    """
    field_table = pd.read_csv(fields)
    profile_table = pd.read_csv(profiles)
    case_table = pd.read_csv(cases)
    figure, axes = plt.subplots(
        len(case_table),
        2,
        figsize=(7.5, 2.9 * len(case_table)),
        squeeze=False,
        gridspec_kw={"width_ratios": [1.6, 1.0]},
        constrained_layout=True,
    )
    for (field_axis, profile_axis), (_, case) in zip(axes, case_table.iterrows()):
        grid = field_table[field_table["case"] == case["case"]].pivot(index="z_hat", columns="y_hat", values="u_hat")
        mesh = field_axis.pcolormesh(
            grid.columns,
            grid.index,
            grid.to_numpy(),
            shading="gouraud",
            cmap="viridis",
            vmin=0.0,
            rasterized=True,
        )
        field_axis.contour(grid.columns, grid.index, grid.to_numpy(), levels=[case["u_f"]], colors="k", linewidths=1.0)
        figure.colorbar(mesh, ax=field_axis, label="$\\hat u$")
        field_axis.set(
            xlabel="$\\hat y$",
            ylabel="$\\hat z$",
            title=f"{theory}: {case_title(case)}, $\\hat u_f = {case['u_f']:.3f}$",
        )
        for y_hat, group in profile_table[profile_table["case"] == case["case"]].groupby("y_hat"):
            edge = np.isclose(y_hat, 0.0) or np.isclose(y_hat, 0.5)
            profile_axis.plot(
                group["u_hat"],
                group["z_hat"],
                color="k",
                linestyle="-" if edge else "--",
                linewidth=1.8 if edge else 0.8,
            )
        profile_axis.set(
            xlabel="$\\hat u$",
            ylabel="$\\hat z$",
            ylim=(0, 1),
            xlim=(0, None),
            title="$\\hat y = 0, 0.05, \\ldots, 0.5$",
        )
    return figure


THEORY_STYLE = {"depth-averaged": "-", "full": "--"}


def theory_comparison(profiles: str, x: str, xlabel: str, ylabel: str, vertical: bool):
    """Figures 7 and 8: û against ``x`` (swapped if ``vertical``), one colour per case, solid for the
    depth-averaged theory and dashed for the full rheology.
    """
    table = pd.read_csv(profiles)
    figure, axis = plt.subplots(figsize=(5.5, 3.8))
    cases = list(dict.fromkeys(table["case"]))
    colours = dict(zip(cases, plt.cm.tab10(np.arange(len(cases)))))
    for (case, theory), group in table.groupby(["case", "theory"], sort=False):
        values = (group["u_hat"], group[x]) if vertical else (group[x], group["u_hat"])
        axis.plot(
            *values, color=colours[case], linestyle=THEORY_STYLE[theory], label=f"{case.replace('_', ' ')}, {theory}"
        )
    axis.set(xlabel=xlabel, ylabel=ylabel)
    axis.legend(frameon=False, fontsize=7)
    return figure


SURFACE_STYLE = {("depth-averaged", 0): "-", ("depth-averaged", 1): "-.", ("full", 0): "--"}


def surface_figure(surface: str):
    """Figures 10 and 11: û_s(ŷ) of each model and wall of the surface table, and the measured points."""
    table = pd.read_csv(surface)
    figure, axis = plt.subplots(figsize=(5.5, 3.6))
    for model in ("depth-averaged", "full"):
        rows = table[table["model"] == model]
        for rank, (angle, group) in enumerate(rows.groupby("zeta_w_deg", sort=False)):
            axis.plot(
                group["y_hat"],
                group["us_hat"],
                color="k",
                linestyle=SURFACE_STYLE.get((model, rank), ":"),
                label=f"{model}, $\\zeta_w = {angle:g}^\\circ$",
            )
    measured = table[table["model"] == "measured"]
    if len(measured):
        axis.errorbar(
            measured["y_hat"],
            measured["us_hat"],
            yerr=measured["us_err_hat"],
            fmt="x",
            color="tab:red",
            markersize=4,
            linewidth=0.8,
            label="measured",
        )
    else:
        no_data_note(axis)
    first = table.iloc[0]
    axis.set(
        xlabel="$\\hat y$",
        ylabel="$\\hat u_s$",
        xlim=(0, 1),
        ylim=(0, None),
        title=(
            f"W = {first['W_mm']:g} mm, $h_0$ = {first['h0_mm']:g} mm "
            f"($\\varepsilon = {first['eps']:.3g}$), $\\zeta = {first['slope_deg']:g}^\\circ$"
        ),
    )
    axis.legend(frameon=False, fontsize=7, loc="lower center")
    return figure
