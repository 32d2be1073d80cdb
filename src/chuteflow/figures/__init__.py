"""Figures 2–11 of the paper and X1–X6 beyond it, drawn from the pipeline's tables only.

Each ``figure_NN`` takes the paths of its tables and returns a matplotlib figure; nothing
here solves an equation.
"""

import itertools

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.colors import LogNorm  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

plt.rcParams.update(
    {
        "font.family": "DejaVu Sans",
        "font.size": 9,
        "axes.labelsize": 10,
        "legend.fontsize": 8,
        "figure.dpi": 100,
        "savefig.bbox": "tight",
        "svg.hashsalt": "chuteflow",
    }
)

INVISCID_STYLE = {"color": "0.4", "linestyle": "--", "linewidth": 1.0}


def _profile_axes(axis, title: str) -> None:
    """Axes of a û(ŷ) plot with the inviscid solution û = 1 dashed and the legend outside."""
    axis.axhline(1.0, label="inviscid, $\\hat u = 1$", **INVISCID_STYLE)
    axis.set(xlabel="$\\hat y$", ylabel="$\\hat u$", xlim=(0, 1), ylim=(0, 1.1), title=title)
    axis.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), frameon=False)


def figure_02(profiles: str):
    """Figure 2: û(ŷ) with no-slip walls for several ε at fixed ζ."""
    table = pd.read_csv(profiles)
    figure, axis = plt.subplots(figsize=(6.0, 3.6))
    colours = plt.cm.viridis(np.linspace(0.0, 0.9, table["eps"].nunique()))
    for colour, (eps, group) in zip(colours, table.groupby("eps")):
        axis.plot(group["y_hat"], group["u_hat"], color=colour, label=f"$\\varepsilon = {eps:g}$")
    _profile_axes(axis, f"no-slip walls, $\\zeta = {table['slope_deg'].iloc[0]:g}^\\circ$")
    return figure


def figure_03(profiles: str, slip_velocity: str):
    """Figure 3: û(ŷ) with Coulomb walls for several ζ_w; inset û_w(ζ_w) with ζ_w* marked."""
    table = pd.read_csv(profiles)
    inset_table = pd.read_csv(slip_velocity)
    figure, axis = plt.subplots(figsize=(6.0, 3.8))
    colours = plt.cm.plasma(np.linspace(0.0, 0.85, table["zeta_w_deg"].nunique()))
    for colour, (angle, group) in zip(colours, table.groupby("zeta_w_deg")):
        axis.plot(
            group["y_hat"], group["u_hat"], color=colour, label=f"$\\zeta_w = {angle:g}^\\circ$"
        )
    _profile_axes(
        axis,
        f"Coulomb walls, $\\varepsilon = {table['eps'].iloc[0]:g}$, "
        f"$\\zeta = {table['slope_deg'].iloc[0]:g}^\\circ$",
    )
    inset = axis.inset_axes([0.33, 0.1, 0.34, 0.4])
    inset.plot(inset_table["zeta_w_deg"], inset_table["u_wall"], color="k", linewidth=1.2)
    critical = inset_table["zeta_w_star_deg"].iloc[0]
    inset.axvline(critical, color="tab:red", linestyle=":", linewidth=1.0)
    inset.annotate(
        f"$\\zeta_w^* = {critical:.2f}^\\circ$",
        xy=(critical, 0.55),
        xytext=(3, 0),
        textcoords="offset points",
        fontsize=7,
        color="tab:red",
    )
    inset.set_xlabel("$\\zeta_w$ (deg)", fontsize=7, labelpad=1)
    inset.set_ylabel("$\\hat u_w$", fontsize=7, labelpad=1)
    inset.tick_params(labelsize=6)
    inset.set_ylim(-0.02, 1.02)
    return figure


def _phase_panel(axis, x, critical, xlabel: str, log_x: bool) -> None:
    top = max(1.25 * np.nanmax(critical), 1.0)
    axis.fill_between(x, critical, top, color="0.8", linewidth=0, label="no slip")
    axis.plot(x, critical, color="k", label="$\\zeta_w = \\zeta_w^*$")
    axis.set(xlabel=xlabel, ylabel="$\\zeta_w$ (deg)", ylim=(0, top), xlim=(x.min(), x.max()))
    if log_x:
        axis.set_xscale("log")
    axis.text(0.5, 0.12, "slip", transform=axis.transAxes, ha="center")
    axis.text(0.5, 0.88, "no slip", transform=axis.transAxes, ha="center")


def figure_04(against_eps: str, against_slope: str):
    """Figure 4: slip (white) and no-slip (shaded) regions bounded by ζ_w*(ε, ζ)."""
    by_eps = pd.read_csv(against_eps).sort_values("eps")
    by_slope = pd.read_csv(against_slope).sort_values("slope_deg")
    figure, (left, right) = plt.subplots(1, 2, figsize=(7.5, 3.2), constrained_layout=True)
    _phase_panel(left, by_eps["eps"].to_numpy(), by_eps["zeta_w_star_deg"].to_numpy(),
                 "$\\varepsilon$", log_x=True)
    left.set_title(f"(a) $\\zeta = {by_eps['slope_deg'].iloc[0]:g}^\\circ$")
    _phase_panel(right, by_slope["slope_deg"].to_numpy(), by_slope["zeta_w_star_deg"].to_numpy(),
                 "$\\zeta$ (deg)", log_x=False)
    right.set_title(f"(b) $\\varepsilon = {by_slope['eps'].iloc[0]:g}$")
    return figure


def _case_title(case: pd.Series) -> str:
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
        len(case_table), 2, figsize=(7.5, 2.9 * len(case_table)), squeeze=False,
        gridspec_kw={"width_ratios": [1.6, 1.0]}, constrained_layout=True,
    )
    for (field_axis, profile_axis), (_, case) in zip(axes, case_table.iterrows()):
        grid = field_table[field_table["case"] == case["case"]].pivot(
            index="z_hat", columns="y_hat", values="u_hat"
        )
        mesh = field_axis.pcolormesh(
            grid.columns, grid.index, grid.to_numpy(), shading="gouraud", cmap="viridis",
            vmin=0.0, rasterized=True,
        )
        field_axis.contour(grid.columns, grid.index, grid.to_numpy(), levels=[case["u_f"]],
                           colors="k", linewidths=1.0)
        figure.colorbar(mesh, ax=field_axis, label="$\\hat u$")
        field_axis.set(xlabel="$\\hat y$", ylabel="$\\hat z$",
                       title=f"{theory}: {_case_title(case)}, $\\hat u_f = {case['u_f']:.3f}$")
        for y_hat, group in profile_table[profile_table["case"] == case["case"]].groupby("y_hat"):
            edge = np.isclose(y_hat, 0.0) or np.isclose(y_hat, 0.5)
            profile_axis.plot(group["u_hat"], group["z_hat"], color="k",
                              linestyle="-" if edge else "--", linewidth=1.8 if edge else 0.8)
        profile_axis.set(xlabel="$\\hat u$", ylabel="$\\hat z$", ylim=(0, 1), xlim=(0, None),
                         title="$\\hat y = 0, 0.05, \\ldots, 0.5$")
    return figure


def figure_05(fields: str, profiles: str, cases: str):
    """Figure 5: the Bagnold reconstruction (5.1), (5.3) of the depth-averaged solutions."""
    return cross_section_figure(fields, profiles, cases, theory="depth-averaged")


NO_DATA_NOTE = "no measured data supplied"


def _no_data_note(axis) -> None:
    axis.text(0.98, 0.02, NO_DATA_NOTE, transform=axis.transAxes, ha="right", va="bottom",
              fontsize=7, color="0.4", style="italic")


def figure_09(flux: str, measured: str):
    """Figure 9: mass flux M against h₀, viscous theory with Coulomb walls (solid, 5.6–5.7) and
    inviscid theory (dashed, 5.8); (a) linear axes, (b) log–log with a 5/2 slope guide."""
    theory = pd.read_csv(flux)
    data = pd.read_csv(measured)
    figure, (linear, logarithmic) = plt.subplots(1, 2, figsize=(8.0, 3.6), constrained_layout=True)
    series = list(theory.groupby(["W_mm", "slope_deg"], sort=False))
    colours = plt.cm.tab10(np.arange(len(series)) % 10)
    for colour, ((width, zeta), group) in zip(colours, series):
        label = f"W = {width:g} mm, $\\zeta = {zeta:g}^\\circ$"
        points = data[(data["W_mm"] == width) & (data["slope_deg"] == zeta)]
        for axis in (linear, logarithmic):
            axis.plot(group["h0_mm"], group["M_kg_s"], color=colour, label=label)
            axis.plot(group["h0_mm"], group["M0_kg_s"], color=colour, linestyle="--", linewidth=0.9)
            if len(points):
                axis.errorbar(points["h0_mm"], points["M_kg_s"], yerr=points.get("M_err_kg_s"),
                              xerr=points.get("h0_err_mm"), fmt="x", color=colour, markersize=4,
                              linewidth=0.8)
    h0 = np.array([theory["h0_mm"].min(), theory["h0_mm"].max()])
    anchor = theory["M0_kg_s"].min()
    logarithmic.plot(h0, anchor * (h0 / h0[0]) ** 2.5 * 0.5, color="k", linewidth=0.8, linestyle=":",
                     label="slope 5/2")
    walls = theory["zeta_w_deg"].iloc[0]
    linear.set(xlabel="$h_0$ (mm)", ylabel="$M$ (kg s$^{-1}$)",
               title=f"(a) solid: $\\zeta_w = {walls:g}^\\circ$, dashed: inviscid (5.8)")
    logarithmic.set(xscale="log", yscale="log", xlabel="$h_0$ (mm)", ylabel="$M$ (kg s$^{-1}$)",
                    title="(b) log–log")
    logarithmic.legend(loc="upper left", frameon=False, fontsize=7)
    if data.empty:
        for axis in (linear, logarithmic):
            _no_data_note(axis)
    return figure


def figure_06(fields: str, profiles: str, cases: str):
    """Figure 6: the full μ(I) solution of (6.24)–(6.30), laid out as Figure 5."""
    return cross_section_figure(fields, profiles, cases, theory="full $\\mu(I)$")


THEORY_STYLE = {"depth-averaged": "-", "full": "--"}


def _theory_comparison(profiles: str, x: str, xlabel: str, ylabel: str, vertical: bool):
    table = pd.read_csv(profiles)
    figure, axis = plt.subplots(figsize=(5.5, 3.8))
    cases = list(dict.fromkeys(table["case"]))
    colours = dict(zip(cases, plt.cm.tab10(np.arange(len(cases)))))
    for (case, theory), group in table.groupby(["case", "theory"], sort=False):
        values = (group["u_hat"], group[x]) if vertical else (group[x], group["u_hat"])
        axis.plot(*values, color=colours[case], linestyle=THEORY_STYLE[theory],
                  label=f"{case.replace('_', ' ')}, {theory}")
    axis.set(xlabel=xlabel, ylabel=ylabel)
    axis.legend(frameon=False, fontsize=7)
    return figure


def figure_07(profiles: str):
    """Figure 7: depth-averaged û(ŷ), depth-averaged theory (solid) against full μ(I) (dashed)."""
    figure = _theory_comparison(profiles, "y_hat", "$\\hat y$", "$\\hat u$", vertical=False)
    figure.axes[0].set(xlim=(0, 1), ylim=(0, 1.1))
    return figure


def figure_08(profiles: str):
    """Figure 8: width-averaged û_w(ẑ) (5.4), depth-averaged theory (solid) against full μ(I) (dashed)."""
    figure = _theory_comparison(profiles, "z_hat", "$\\hat u_w$", "$\\hat z$", vertical=True)
    figure.axes[0].set(ylim=(0, 1), xlim=(0, None))
    return figure


SURFACE_STYLE = {("depth-averaged", 0): "-", ("depth-averaged", 1): "-.", ("full", 0): "--"}


def _surface_figure(surface: str):
    table = pd.read_csv(surface)
    figure, axis = plt.subplots(figsize=(5.5, 3.6))
    for model in ("depth-averaged", "full"):
        rows = table[table["model"] == model]
        for rank, (angle, group) in enumerate(rows.groupby("zeta_w_deg", sort=False)):
            axis.plot(group["y_hat"], group["us_hat"], color="k",
                      linestyle=SURFACE_STYLE.get((model, rank), ":"),
                      label=f"{model}, $\\zeta_w = {angle:g}^\\circ$")
    measured = table[table["model"] == "measured"]
    if len(measured):
        axis.errorbar(measured["y_hat"], measured["us_hat"], yerr=measured["us_err_hat"], fmt="x",
                      color="tab:red", markersize=4, linewidth=0.8, label="measured")
    else:
        _no_data_note(axis)
    first = table.iloc[0]
    axis.set(xlabel="$\\hat y$", ylabel="$\\hat u_s$", xlim=(0, 1), ylim=(0, None),
             title=(f"W = {first['W_mm']:g} mm, $h_0$ = {first['h0_mm']:g} mm "
                    f"($\\varepsilon = {first['eps']:.3g}$), $\\zeta = {first['slope_deg']:g}^\\circ$"))
    axis.legend(frameon=False, fontsize=7, loc="lower center")
    return figure


def figure_10(surface: str):
    """Figure 10: surface velocity û_s(ŷ) of a wide channel, theories and measurements."""
    return _surface_figure(surface)


def figure_11(surface: str):
    """Figure 11: surface velocity û_s(ŷ) of a narrow channel, theories and measurements."""
    return _surface_figure(surface)


VALIDITY_PANELS = (
    ("rel_diff_u_f", "resolved_u_f", "mean velocity",
     "$|\\hat u_{f,DA} - \\hat u_{f,full}|\\,/\\,\\hat u_{f,full}$"),
    ("max_diff_profile", "resolved_profile", "depth-averaged profile",
     "$\\max_{\\hat y}\\,|\\hat u_{DA} - \\int_0^1 \\hat u\\,d\\hat z|$"),
    ("max_diff_surface", "resolved_surface", "surface velocity (5.9)",
     "$\\max_{\\hat y}\\,|\\frac{5}{3}\\hat u_{DA} - \\hat u(\\hat y, 1)|$"),
)
"""(measure, its resolved flag, panel title, colour-bar label) of each column of Figure X6."""

LABEL_BOX = {"boxstyle": "round,pad=0.15", "facecolor": "white", "edgecolor": "none", "alpha": 0.8}

AGREEMENT_LEVELS = {0.01: "1%", 0.05: "5%", 0.1: "10%"}
"""Contours of the relative û_f difference drawn on every panel of Figure X6."""


def _cell_edges(centres: np.ndarray, log: bool) -> np.ndarray:
    """Edges of the cells around sorted ``centres``: midpoints, geometric on a log axis."""
    x = np.log(centres) if log else centres
    inner = 0.5 * (x[1:] + x[:-1])
    edges = np.concatenate([[x[0] - (inner[0] - x[0])], inner, [x[-1] + (x[-1] - inner[-1])]])
    return np.exp(edges) if log else edges


def _wall_title(wall: str) -> str:
    return "no-slip walls" if wall == "no-slip" else f"Coulomb walls, $\\zeta_w = {float(wall):g}^\\circ$"


def figure_x6(validity_map: str, channels: str):
    """Figure X6: where the depth-averaged theory agrees with the full μ(I)-rheology.

    One row per wall type of the map and one column per measure, over (ε, ζ) with ε on a log
    axis. Unresolved points (difference within the error estimate) are grey crosses, not
    colours. Black lines: the relative û_f difference at 1 %, 5 % and 10 %. Stars: the paper's
    two channels (§6), annotated with the panel's value; triangles: the experimental channels
    of Figures 10–11.
    """
    table = pd.read_csv(validity_map, dtype={"wall": str, "case": str})
    marks = pd.read_csv(channels)
    walls = [wall for wall, rows in table.groupby("wall", sort=False)
             if rows["slope_deg"].nunique() > 1 and rows["eps"].nunique() > 1]
    if not walls:
        raise ValueError(f"{validity_map}: no wall type has two slopes and two aspect ratios to map")
    quoted = table[table["case"].notna()]
    figure, axes = plt.subplots(len(walls), len(VALIDITY_PANELS), figsize=(11.0, 3.2 * len(walls)),
                                squeeze=False, sharex=True, sharey=True, constrained_layout=True)
    for row_axes, wall in zip(axes, walls):
        rows = table[table["wall"] == wall]
        grid = {name: rows.pivot(index="slope_deg", columns="eps", values=name)
                for name in ("rel_diff_u_f", *(flag for _, flag, _, _ in VALIDITY_PANELS),
                             *(measure for measure, _, _, _ in VALIDITY_PANELS))}
        eps, zeta = grid["rel_diff_u_f"].columns.to_numpy(), grid["rel_diff_u_f"].index.to_numpy()
        agreement = np.ma.masked_where(~grid["resolved_u_f"].to_numpy(dtype=bool),
                                       np.abs(grid["rel_diff_u_f"].to_numpy()))
        for column, (axis, (measure, flag, title, label)) in enumerate(zip(row_axes, VALIDITY_PANELS)):
            resolved = grid[flag].to_numpy(dtype=bool)
            values = np.abs(grid[measure].to_numpy())
            positive = table[measure].abs()
            mesh = axis.pcolormesh(_cell_edges(eps, log=True), _cell_edges(zeta, log=False),
                                   np.ma.masked_where(~resolved, values), cmap="viridis",
                                   norm=LogNorm(positive[positive > 0].min(), positive.max()))
            figure.colorbar(mesh, ax=axis, label=label, shrink=0.9)
            ee, zz = np.meshgrid(eps, zeta)
            axis.plot(ee[~resolved], zz[~resolved], "x", color="0.5", markersize=5,
                      label="unresolved")
            lines = axis.contour(ee, zz, agreement, levels=sorted(AGREEMENT_LEVELS), colors="k",
                                 linewidths=0.9)
            axis.clabel(lines, fmt=AGREEMENT_LEVELS, fontsize=7)
            for case in quoted.itertuples(index=False):
                same_wall = case.wall == wall or (case.wall not in walls and wall != "no-slip")
                if not same_wall:
                    continue
                walls_note = "" if case.wall == wall else f", $\\zeta_w = {float(case.wall):g}^\\circ$"
                value = getattr(case, measure)
                text = f"{value:+.2%}" if measure == "rel_diff_u_f" else f"{value:.3g}"
                axis.plot(case.eps, case.slope_deg, "*", color="tab:red", markersize=11,
                          markeredgecolor="w", label="paper's channels (§6), with their value")
                axis.annotate(f"{text}{walls_note}", (case.eps, case.slope_deg), xytext=(6, 5),
                              textcoords="offset points", fontsize=7, color="tab:red", bbox=LABEL_BOX)
            for channel in marks.itertuples(index=False):
                axis.plot(channel.eps, channel.slope_deg, "^", color="tab:orange",
                          markeredgecolor="k", markersize=7, label="channels of Figs 10-11")
                axis.annotate(channel.channel.replace("fig", "Fig. "), (channel.eps, channel.slope_deg),
                              xytext=(5, -10), textcoords="offset points", fontsize=7, bbox=LABEL_BOX)
            axis.set_xscale("log")
            axis.set(xlim=(_cell_edges(eps, True)[0], _cell_edges(eps, True)[-1]),
                     ylim=(_cell_edges(zeta, False)[0], _cell_edges(zeta, False)[-1]))
            axis.set_title(f"{_wall_title(wall)}: {title}", fontsize=8)
            if column == 0:
                axis.set_ylabel("$\\zeta$ (deg)")
    for axis in axes[-1]:
        axis.set_xlabel("$\\varepsilon = h_0/W$")
    handles, labels = axes[0, 0].get_legend_handles_labels()
    unique = dict(zip(labels, handles))
    figure.legend(unique.values(), unique.keys(), loc="outside lower center", ncols=len(unique),
                  frameon=False)
    return figure


def _wall_label(row: pd.Series, theory: str) -> str:
    """A wall of the X5 table in words (columns ``{theory}_static_deg``, …)."""
    static, dynamic, scale = (row[f"{theory}_{key}"] for key in ("static_deg", "dynamic_deg", "scale"))
    if np.isnan(static):
        return "no-slip"
    if np.isnan(scale):
        return f"$\\zeta_w$ = {static:.3g}°"
    return f"$\\zeta_{{w1}}$ = {static:.2g}°, $\\zeta_{{w2}}$ = {dynamic:.2g}°, $\\hat u_r$ = {scale:.2g}"


def _common(row: pd.Series) -> bool:
    """Whether both theories have the same wall in a row of the X5 table."""
    keys = ("static_deg", "dynamic_deg", "scale")
    return all(np.isclose(row[f"depth_averaged_{k}"], row[f"full_{k}"], equal_nan=True) for k in keys)


def x5_answer(cases: pd.DataFrame) -> str:
    """The answer of Figure X5 in words, from its table: whether each fitted common wall makes
    the two theories agree within the error estimate, and the discrepancy of each given pair."""
    def verdict(row: pd.Series) -> str:
        agree = row["discrepancy"] <= row["discrepancy_error"]
        frictionless = row["depth_averaged_dynamic_deg"] < 0.5
        return (f"({_wall_label(row, 'depth_averaged')}) D = {row['discrepancy']:.3g} ± "
                f"{row['discrepancy_error']:.1g}: "
                + ("agreement within the error" if agree else "the theories differ")
                + (", frictionless walls (both give 5/3)" if agree and frictionless else ""))

    common = cases[cases["fitted"] == "common"]
    fits = "\n".join(f"Best {row['case']} {verdict(row)}." for _, row in common.iterrows())
    pairs = "; ".join(f"{row.case}: D = {row.discrepancy:.3f}"
                      for row in cases[cases["fitted"] == "none"].itertuples(index=False))
    return f"{fits or 'No common wall fitted (config x5.fits).'}\nGiven pairs: {pairs}."


def figure_x5(wall_law: str, profiles: str, sweep: str):
    """Figure X5: one wall law for both theories? Surface velocities and discrepancies.

    (a), (b): û_s(ŷ) across each channel of Figures 10–11 for the given pairs of walls and the
    first unbounded common fit (full rheology solid, depth-averaged with the Bagnold factor dashed; a full
    curve already drawn for another pair is not repeated), each with its channel's D_c.
    (c): the discrepancy D against the common wall's static angle: the constant sweep (line,
    with its error estimate), the common fits (star; square when ζ_w1 is bounded below), the
    given pairs of one wall for both (diamonds, in their colours), and as horizontal lines the
    rows whose walls differ or are no-slip.  The answer
    computed from the table is the figure's title.
    """
    from matplotlib.lines import Line2D

    cases = pd.read_csv(wall_law)
    curves = pd.read_csv(profiles)
    constants = pd.read_csv(sweep)
    channels = list(dict.fromkeys(curves["channel"]))
    common = cases[cases["fitted"] == "common"]
    shown = pd.concat([cases[cases["fitted"] == "none"], common[common["min_static_deg"] == 0.0].head(1)])
    figure, axes = plt.subplot_mosaic([[*channels, "sweep"]], figsize=(12.5, 4.6), constrained_layout=True)
    colours = dict(zip(shown["case"], plt.rcParams["axes.prop_cycle"].by_key()["color"]))
    for channel in channels:
        axis = axes[channel]
        drawn, handles = [], []
        per_channel = cases.set_index("case")[f"discrepancy_{channel}"]
        for row in shown.itertuples(index=False):
            rows = curves[(curves["case"] == row.case) & (curves["channel"] == channel)]
            y = np.concatenate([rows["y_hat"], 1.0 - rows["y_hat"].to_numpy()[::-1]])
            full_wall = tuple(getattr(row, f"full_{k}") for k in ("static_deg", "dynamic_deg", "scale"))
            if not any(np.allclose(full_wall, other, equal_nan=True) for other in drawn):
                us = rows["us_full"].to_numpy()
                axis.plot(y, np.concatenate([us, us[::-1]]), color=colours[row.case], linewidth=1.6)
                drawn.append(full_wall)
            us = rows["us_depth_averaged"].to_numpy()
            axis.plot(y, np.concatenate([us, us[::-1]]), color=colours[row.case], linestyle="--", linewidth=1.3)
            handles.append(Line2D([], [], color=colours[row.case],
                                  label=f"{row.case}: $D_c$ = {per_channel[row.case]:.3f}"))
        handles += [Line2D([], [], color="0.3", label="full μ(I), $\\hat u(\\hat y, 1)$"),
                    Line2D([], [], color="0.3", linestyle="--", label="depth-averaged, $\\frac{5}{3}\\hat u$ (5.9)")]
        axis.set(xlabel="$\\hat y$", ylabel="$\\hat u_s$", xlim=(0, 1), ylim=(0, 1.8),
                 title=f"channel of {channel.replace('fig', 'Figure ')}")
        axis.legend(handles=handles, loc="lower center", fontsize=7, frameon=True, framealpha=0.9)
    axis = axes["sweep"]
    axis.errorbar(constants["zeta_w_deg"], constants["discrepancy"], yerr=constants["discrepancy_error"],
                  color="k", marker=".", label="common constant $\\zeta_w$")
    common = cases[cases["fitted"] == "common"]
    for row in common.itertuples(index=False):
        bounded = row.min_static_deg > 0.0
        axis.plot(row.depth_averaged_static_deg, row.discrepancy, "s" if bounded else "*",
                  color="tab:blue" if bounded else "tab:red", markersize=8 if bounded else 12, label=row.case,
                  clip_on=False, zorder=5)
    given = cases[(cases["fitted"] == "none") & cases.apply(_common, axis=1) & cases["depth_averaged_static_deg"].notna()]
    for row in given.itertuples(index=False):
        axis.plot(row.depth_averaged_static_deg, row.discrepancy, "D", color=colours[row.case], markersize=6,
                  markeredgecolor="k", label=row.case, zorder=4)
    lines = cases[~cases.apply(_common, axis=1) | cases["depth_averaged_static_deg"].isna()]
    styles = itertools.cycle((":", "-.", "--", (0, (1, 3)), (0, (5, 2, 1, 2))))
    for row, style in zip(lines.itertuples(index=False), styles):
        axis.axhline(row.discrepancy, color="0.35", linestyle=style, linewidth=1.0, label=row.case)
    axis.set(xlabel="static wall-friction angle $\\zeta_{w1}$ of the common wall (deg)",
             ylabel="discrepancy D of $\\hat u_s$, both channels", ylim=(0, None),
             title="discrepancy of the two theories")
    axis.legend(loc="upper center", bbox_to_anchor=(0.5, -0.16), ncols=2, fontsize=7, frameon=False)
    figure.suptitle("Figure X5. One wall law for both theories?  " + x5_answer(cases), fontsize=9)
    return figure


# Beyond the paper: Figures X1–X4, the claims tested with the time-dependent solver. Their fields
# are netCDF files, read with xarray (imported where needed, so that Figures 2–11 do not pay for it).

def _case_label(case: str) -> str:
    channel, _, walls = case.partition("_")
    return f"W = {channel[1:]} mm, {'no-slip' if walls == 'no_slip' else 'Coulomb'} walls"


def figure_x1(relaxation: str, history: str, profiles: str):
    """X1: (a) û(ŷ) relaxing onto (4.17) per case; (b) max |û − û_(4.17)| against t with τ."""
    summary = pd.read_csv(relaxation)
    errors = pd.read_csv(history)
    shapes = pd.read_csv(profiles)
    cases = list(summary["case"])
    figure = plt.figure(figsize=(11.0, 6.2), constrained_layout=True)
    grid = figure.add_gridspec(2, len(cases))
    colours = dict(zip(cases, plt.cm.tab10(np.arange(len(cases)))))
    legend_times = None
    for row in summary.itertuples():
        axis = figure.add_subplot(grid[0, row.Index])
        group = shapes[shapes["case"] == row.case]
        times = sorted(group["time_s"].unique())
        shades = plt.cm.viridis(np.linspace(0.0, 0.85, len(times)))
        for shade, (t, frame) in zip(shades, group.groupby("time_s")):
            axis.plot(frame["y_hat"], frame["u_hat"], ".", color=shade, markersize=3, label=f"t = {t:g} s")
        frame = group[group["time_s"] == times[-1]]
        axis.plot(frame["y_hat"], frame["u_hat_theory"], "k-", linewidth=1.0, label="(4.17)")
        axis.set(xlabel="$\\hat y$", xlim=(0, 1), ylim=(0, 1.1),
                 title=f"(a) {_case_label(row.case)}, $\\zeta = {row.slope_deg:g}^\\circ$", ylabel="$\\hat u$")
        axis.title.set_fontsize(8)
        if times != legend_times:  # a legend wherever the times shown change (each channel's first panel)
            axis.legend(frameon=False, fontsize=6, loc="lower center")
            legend_times = times
    for column, channel in enumerate(dict.fromkeys(case.split("_")[0] for case in cases)):
        axis = figure.add_subplot(grid[1, column * len(cases) // 2:(column + 1) * len(cases) // 2])
        for row in summary[summary["case"].str.startswith(channel + "_")].itertuples():
            group = errors[errors["case"] == row.case]
            axis.semilogy(group["time_s"], group["error"], color=colours[row.case],
                          label=(f"{_case_label(row.case)}: $\\tau$ = {row.efolding_time_s:.3f} ± "
                                 f"{row.efolding_time_error_s:.3f} s, final {row.final_error:.1e}"))
            axis.semilogy(group["time_s"], group["error_coarse"], color=colours[row.case], linestyle="--",
                          linewidth=0.8)
            axis.axvspan(row.fit_start_s, row.fit_end_s, color=colours[row.case], alpha=0.08)
        axis.set(xlabel="t (s)", ylabel="max $|\\hat u - \\hat u_{(4.17)}|$",
                 title=f"(b) W = {channel[1:]} mm: solid fine, dashed coarse grid; shaded: fit window")
        axis.legend(frameon=False, fontsize=7)
    return figure


def figure_x2(fed_chute: str, centreline: str, stations: str, flux: str):
    """X2: (a) centreline h(x); (b) ū(y) at stations against (4.17); (c) development length;
    (d) h∞ on the Figure 9 curve M(h₀) (5.6); (e) h∞ − h₀ with the grid error."""
    summary = pd.read_csv(fed_chute)
    lines = pd.read_csv(centreline)
    profiles = pd.read_csv(stations)
    curve = pd.read_csv(flux)
    widths = list(dict.fromkeys(summary["W_mm"]))
    colours = dict(zip(widths, ("tab:blue", "tab:orange", "tab:green", "tab:red")))
    figure, axes = plt.subplot_mosaic([["a0", "a1", "b"], ["c", "d", "e"]], figsize=(12.0, 6.8),
                                      constrained_layout=True)
    for index, width in enumerate(widths):
        axis = axes[f"a{index}"]
        rows = summary[summary["W_mm"] == width]
        shades = plt.cm.viridis(np.linspace(0.0, 0.85, len(rows)))
        for shade, row in zip(shades, rows.itertuples()):
            line = lines[lines["case"] == row.case]
            axis.plot(line["x_m"], line["h_mm"], color=shade, label=f"M = {row.M_kg_s:g} kg/s")
            axis.axhline(row.h0_theory_mm, color=shade, linewidth=0.6, linestyle=":")
            if row.development_length_m > 0:
                axis.axvline(row.development_length_m, color=shade, linewidth=0.6, linestyle="--")
        axis.set(xlabel="x (m)", ylabel="h on the centreline (mm)",
                 title=f"(a) W = {width:g} mm; dotted: $h_0(M)$ of (5.6), dashed: development length")
        axis.title.set_fontsize(8)
        axis.legend(frameon=False, fontsize=6)
    axis = axes["b"]
    for width in widths:
        case = summary[summary["W_mm"] == width].iloc[-1]["case"]
        group = profiles[profiles["case"] == case]
        stations_x = list(dict.fromkeys(group["x_m"]))
        styles = dict(zip(stations_x, ("o", "s", "^", "v", "d")))
        for station, frame in group.groupby("x_m"):
            axis.plot(frame["y_hat"], frame["u_m_s"], styles[station], color=colours[width], markersize=3,
                      fillstyle="none", label=f"W = {width:g} mm, x = {station:g} m")
        axis.plot(frame["y_hat"], frame["u_theory_m_s"], color=colours[width], linewidth=1.0)
    axis.set(xlabel="$y/W$", ylabel="$\\bar u$ (m s$^{-1}$)", xlim=(0, 1),
             ylim=(0, 1.4 * profiles["u_m_s"].max()),  # room for the legend above the profiles
             title="(b) largest M: points computed, line (4.17) at $h_0(M)$")
    axis.legend(frameon=False, fontsize=6, loc="upper center", ncols=2)
    for width in widths:
        rows = summary[summary["W_mm"] == width]
        label = f"W = {width:g} mm"
        axes["c"].errorbar(rows["M_kg_s"], rows["development_length_m"], yerr=rows["development_length_error_m"],
                           fmt="o-", color=colours[width], markersize=4, capsize=2, label=label)
        series = curve[(curve["W_mm"] == width) & (curve["slope_deg"] == rows["slope_deg"].iloc[0])]
        axes["d"].plot(series["h0_mm"], series["M_kg_s"], color=colours[width], label=f"{label}, (5.6) Figure 9")
        axes["d"].errorbar(rows["h_inf_mm"], rows["M_kg_s"], xerr=rows["h_inf_error_mm"], fmt="o",
                           color=colours[width], markersize=4, fillstyle="none", capsize=2,
                           label=f"{label}, $h_\\infty$ computed")
        axes["e"].errorbar(rows["M_kg_s"], rows["difference_mm"], yerr=rows["h_inf_error_mm"], fmt="o",
                           color=colours[width], markersize=4, capsize=2, label=label)
    axes["c"].set(xscale="log", xlabel="M (kg s$^{-1}$)", ylabel="development length (m)",
                  title="(c) h within 1 % of $h_\\infty$ downstream of it")
    axes["c"].legend(frameon=False, fontsize=7)
    axes["d"].set(xlabel="$h_0$, $h_\\infty$ (mm)", ylabel="M (kg s$^{-1}$)", yscale="log", xlim=(0, None),
                  title="(d) $h_\\infty$ on the steady theory's M($h_0$)")
    axes["d"].legend(frameon=False, fontsize=6)
    axes["e"].axhline(0.0, color="k", linewidth=0.8)
    axes["e"].set(xscale="log", xlabel="M (kg s$^{-1}$)", ylabel="$h_\\infty - h_0(M)$ (mm)",
                  title="(e) difference, bars: grid error of $h_\\infty$")
    axes["e"].legend(frameon=False, fontsize=7)
    return figure


def figure_x3(growth: str, dispersion: str, cutoff: str, train: str):
    """X3: (a) growth rate against k, measured and the dispersion relation, with k_c; (b) the
    roll-wave train h(x) at the end; (c) h(x, t)."""
    from chuteflow.reproducibility.artefacts import read_dataset

    measured = pd.read_csv(growth)
    curve = pd.read_csv(dispersion)
    cut = pd.read_csv(cutoff).iloc[0]
    waves = read_dataset(train)
    figure, axes = plt.subplot_mosaic([["a", "b"], ["c", "c"]], figsize=(10.0, 7.0), constrained_layout=True)
    axis = axes["a"]
    for viscous, colour, label in ((True, "tab:blue", "viscous"), (False, "tab:red", "inviscid")):
        axis.plot(curve["wavenumber_per_m"], curve[f"sigma_{label}_s"], color=colour,
                  label=f"{label}, dispersion relation")
        points = measured[measured["viscous"] == viscous]
        axis.plot(points["wavenumber_per_m"], points["sigma_measured_s"], "o", color=colour, fillstyle="none",
                  markersize=5, label=f"{label}, measured (max |difference| "
                  f"{points['difference_relative_to_peak'].abs().max() * 100:.1f} % of peak)")
    axis.axhline(0.0, color="k", linewidth=0.6)
    axis.set_ylim(1.3 * min(measured["sigma_measured_s"].min(), 0.0), 1.3 * curve["sigma_inviscid_s"].max())
    axis.axvline(cut["cutoff_wavenumber_per_m"], color="0.4", linestyle=":",
                 label=f"$k_c$ = {cut['cutoff_wavenumber_per_m']:.0f} m$^{{-1}}$ "
                       f"($\\lambda_c$ = {cut['cutoff_wavelength_m'] * 1e3:.1f} mm)")
    axis.set(xscale="log", xlabel="k (m$^{-1}$)", ylabel="Re $\\sigma$ (s$^{-1}$)",
             title=f"(a) $h_0$ = {cut['h0_mm']:g} mm, $\\zeta = {cut['slope_deg']:g}^\\circ$, "
                   f"Fr = {cut['froude']:.2f}")
    axis.legend(fontsize=7, loc="lower left", framealpha=0.95, edgecolor="none")  # over the k_c line
    x = waves["x"].values
    time = waves["time"].values
    h_mm = waves["h"].values * 1e3
    axes["b"].plot(x, h_mm[-1], color="k", linewidth=0.8)
    axes["b"].set(xlabel="x (m)", ylabel="h (mm)", xlim=(0, x[-1] + x[0]),
                  title=f"(b) roll-wave train at t = {time[-1]:g} s")
    mesh = axes["c"].pcolormesh(x, time, h_mm, shading="auto", cmap="viridis", rasterized=True)
    figure.colorbar(mesh, ax=axes["c"], label="h (mm)")
    axes["c"].set(xlabel="x (m)", ylabel="t (s)", title="(c) h(x, t)")
    return figure


def _thickness_strip(axis, dataset, frame: int, limit_mm: float):
    """h(x, y) of one frame as a strip, x along and y across (stretched), in mm."""
    x = dataset["x"].values
    y = dataset["y"].values
    extent = (0.0, x[-1] + x[0], 0.0, (y[-1] + y[0]) * 1e3)
    return axis.imshow(dataset["h"].isel(time=frame).values * 1e3, origin="lower", extent=extent,
                       aspect="auto", cmap="magma_r", vmin=0.0, vmax=limit_mm, interpolation="nearest")


def _x4_runs(viscous: str, inviscid: str):
    """The two X4 runs by name, their times, the colour limit (the largest h [mm] a quarter of the
    way through) and the x extent reached by any front at any time."""
    from chuteflow.reproducibility.artefacts import read_dataset
    from chuteflow.unsteady.output import FRONT_THICKNESS_M

    runs = {"viscous": read_dataset(viscous), "inviscid": read_dataset(inviscid)}
    time = runs["viscous"]["time"].values
    limit = max(float(run["h"].isel(time=len(time) // 4).max()) for run in runs.values()) * 1e3

    def extent(run) -> float:
        wet = (run["h"].values > FRONT_THICKNESS_M).any(axis=(0, 1))
        x = run["x"].values
        return float(x[wet].max() + x[0]) if wet.any() else float(x[-1])

    return runs, time, limit, max(extent(run) for run in runs.values())


def figure_x4(speeds: str, fronts: str, viscous: str, inviscid: str):
    """X4: (a) h(x, y) maps at four times, viscous against inviscid; (b) front position against t."""
    summary = pd.read_csv(speeds)
    positions = pd.read_csv(fronts)
    runs, time, limit, x_max = _x4_runs(viscous, inviscid)
    chosen = [0, len(time) // 4, len(time) // 2, len(time) - 1]
    layout = [[f"{name}{k}", "b"] for k in range(len(chosen)) for name in runs]
    figure, axes = plt.subplot_mosaic(layout, figsize=(12.0, 7.0), constrained_layout=True,
                                      width_ratios=[1.6, 1.0])
    for k, frame in enumerate(chosen):
        for name, run in runs.items():
            axis = axes[f"{name}{k}"]
            mesh = _thickness_strip(axis, run, frame, limit)
            axis.set(xlim=(0, x_max), ylabel="y (mm)")
            axis.text(0.99, 0.8, f"{name}, t = {time[frame]:g} s", transform=axis.transAxes, ha="right",
                      fontsize=7, color="k")
            if not (k == len(chosen) - 1 and name == "inviscid"):
                axis.tick_params(labelbottom=False)
    axes[f"inviscid{len(chosen) - 1}"].set_xlabel("x (m)")
    axes["viscous0"].set_title("(a) h(x, y), Coulomb walls (y stretched)")
    figure.colorbar(mesh, ax=[axes[f"{name}{k}"] for k in range(len(chosen)) for name in runs],
                    label=f"h (mm); the scale ends at the largest h at t = {time[chosen[1]]:g} s, "
                    "thicker is shown black", shrink=0.6, location="bottom", extend="max")
    axis = axes["b"]
    styles = {"viscous_no_slip": ("tab:blue", "viscous, no-slip"), "viscous_coulomb": ("tab:green", "viscous, Coulomb"),
              "inviscid_coulomb": ("tab:red", "inviscid, Coulomb")}
    for row in summary.itertuples():
        colour, label = styles.get(row.case, ("k", row.case))
        group = positions[positions["case"] == row.case]
        axis.plot(group["time_s"], group["front_m"], color=colour,
                  label=f"{label}: {row.front_speed_m_s:.3f} ± {row.front_speed_error_m_s:.3f} m/s")
        axis.plot(group["time_s"], group["front_coarse_m"], color=colour, linestyle="--", linewidth=0.8)
    axis.set(xlabel="t (s)", ylabel="front position (m)",
             title="(b) front; dashed: coarse grid; speeds over the run's second half")
    axis.legend(frameon=False, fontsize=7, loc="upper left")
    return figure


def animation_x4(viscous: str, inviscid: str, path: str, fps: int) -> None:
    """X4(c): every frame of h(x, y, t), viscous above inviscid, written as a GIF with fixed bytes.

    The frames are the output times of the runs, in order; Pillow's GIF writer records no
    date or software version, so the same fields give the same file.
    """
    from matplotlib.animation import PillowWriter

    runs, time, limit, x_max = _x4_runs(viscous, inviscid)
    figure, axes = plt.subplots(2, 1, figsize=(8.0, 3.0), sharex=True, constrained_layout=True)
    meshes = []
    for axis, (name, run) in zip(axes, runs.items()):
        meshes.append(_thickness_strip(axis, run, 0, limit))
        axis.set(xlim=(0, x_max), ylabel="y (mm)")
        axis.set_title(name, fontsize=8, loc="left")
    axes[-1].set_xlabel("x (m)")
    figure.colorbar(meshes[0], ax=list(axes), label="h (mm)")
    label = figure.suptitle(f"t = {time[0]:.2f} s")
    figure.draw_without_rendering()  # lay out once: constrained layout on every frame is most of the time
    figure.set_layout_engine("none")

    writer = PillowWriter(fps=fps)
    with writer.saving(figure, path, dpi=100):  # one draw per frame (FuncAnimation makes three)
        for frame in range(len(time)):
            for mesh, run in zip(meshes, runs.values()):
                mesh.set_data(run["h"].isel(time=frame).values * 1e3)
            label.set_text(f"t = {time[frame]:.2f} s")
            writer.grab_frame()
    plt.close(figure)
