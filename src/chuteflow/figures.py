"""Figures 2–11 of the paper and Figure X6 beyond it, drawn from the pipeline's tables only.

Each ``figure_NN`` takes the paths of its tables and returns a matplotlib figure; nothing
here solves an equation.
"""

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
    _profile_axes(axis, f"no-slip walls, $\\zeta = {table['zeta_deg'].iloc[0]:g}^\\circ$")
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
        f"$\\zeta = {table['zeta_deg'].iloc[0]:g}^\\circ$",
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
    by_slope = pd.read_csv(against_slope).sort_values("zeta_deg")
    figure, (left, right) = plt.subplots(1, 2, figsize=(7.5, 3.2), constrained_layout=True)
    _phase_panel(left, by_eps["eps"].to_numpy(), by_eps["zeta_w_star_deg"].to_numpy(),
                 "$\\varepsilon$", log_x=True)
    left.set_title(f"(a) $\\zeta = {by_eps['zeta_deg'].iloc[0]:g}^\\circ$")
    _phase_panel(right, by_slope["zeta_deg"].to_numpy(), by_slope["zeta_w_star_deg"].to_numpy(),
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
    series = list(theory.groupby(["W_mm", "zeta_deg"], sort=False))
    colours = plt.cm.tab10(np.arange(len(series)) % 10)
    for colour, ((width, zeta), group) in zip(colours, series):
        label = f"W = {width:g} mm, $\\zeta = {zeta:g}^\\circ$"
        points = data[(data["W_mm"] == width) & (data["zeta_deg"] == zeta)]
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
                    f"($\\varepsilon = {first['eps']:.3g}$), $\\zeta = {first['zeta_deg']:g}^\\circ$"))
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
             if rows["zeta_deg"].nunique() > 1 and rows["eps"].nunique() > 1]
    if not walls:
        raise ValueError(f"{validity_map}: no wall type has two slopes and two aspect ratios to map")
    quoted = table[table["case"].notna()]
    figure, axes = plt.subplots(len(walls), len(VALIDITY_PANELS), figsize=(11.0, 3.2 * len(walls)),
                                squeeze=False, sharex=True, sharey=True, constrained_layout=True)
    for row_axes, wall in zip(axes, walls):
        rows = table[table["wall"] == wall]
        grid = {name: rows.pivot(index="zeta_deg", columns="eps", values=name)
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
                axis.plot(case.eps, case.zeta_deg, "*", color="tab:red", markersize=11,
                          markeredgecolor="w", label="paper's channels (§6), with their value")
                axis.annotate(f"{text}{walls_note}", (case.eps, case.zeta_deg), xytext=(6, 5),
                              textcoords="offset points", fontsize=7, color="tab:red", bbox=LABEL_BOX)
            for channel in marks.itertuples(index=False):
                axis.plot(channel.eps, channel.zeta_deg, "^", color="tab:orange",
                          markeredgecolor="k", markersize=7, label="channels of Figs 10-11")
                axis.annotate(channel.channel.replace("fig", "Fig. "), (channel.eps, channel.zeta_deg),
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


CAPTIONS = {
    "fig02": (
        "Paper Figure 2. Depth-averaged velocity û(ŷ) solving (4.17)–(4.18) with no-slip walls "
        "(4.19) at ζ = {fig02[zeta_deg]}°, for ε = {fig02[eps]}; dashed: the inviscid solution û = 1."
    ),
    "fig03": (
        "Paper Figure 3. û(ŷ) solving (4.17) with Coulomb walls (4.20)–(4.21) at ε = {fig03[eps]}, "
        "ζ = {fig03[zeta_deg]}°, for ζ_w = {fig03[zeta_w_deg]}°. Inset: wall velocity û_w against ζ_w "
        "on [0°, {fig03[inset_zeta_w_max_deg]}°]; the walls stick (û_w = 0) for ζ_w ≥ ζ_w*, marked."
    ),
    "fig04": (
        "Paper Figure 4. Critical wall friction ζ_w* of (4.17)–(4.21), above which the walls stick "
        "(shaded) and below which they slip (white): (a) against ε in [{fig04a[eps_min]}, "
        "{fig04a[eps_max]}] at ζ = {fig04a[zeta_deg]}°; (b) against ζ in [{fig04b[zeta_min_deg]}°, "
        "{fig04b[zeta_max_deg]}°] at ε = {fig04b[eps]}."
    ),
    "fig05": (
        "Paper Figure 5. Bagnold reconstruction û(ŷ)f(ẑ) (5.1), (5.3) of the depth-averaged solution "
        "at ζ = {cross_sections[zeta_deg]}° for the channels {cross_sections[cases]}; black line: "
        "û = û_f (5.5). Right: vertical profiles at ŷ = {cross_sections[profile_y_hat]}."
    ),
    "fig06": (
        "Paper Figure 6. Full μ(I)-rheology solution of (6.24)–(6.30) for the channels of Figure 5, "
        "on the finest of the mesh levels {full_rheology[levels]}, regularisation r = {full_rheology[regularisation]:g}; "
        "black line: û = û_f. Right: vertical profiles at ŷ = {cross_sections[profile_y_hat]}."
    ),
    "fig07": (
        "Paper Figure 7. Depth-averaged velocity û(ŷ): depth-averaged theory (4.17) (solid) against the "
        "depth average of the full μ(I) solution (6.24)–(6.30) (dashed), channels {cross_sections[cases]}."
    ),
    "fig08": (
        "Paper Figure 8. Width-averaged velocity û_w(ẑ) (5.4): reconstructed depth-averaged theory "
        "(solid) against the full μ(I) solution (dashed), channels {cross_sections[cases]}."
    ),
    "fig09": (
        "Paper Figure 9. Mass flux M (5.6)–(5.7) against h₀ in [{fig09[h0_min_mm]}, {fig09[h0_max_mm]}] mm "
        "for the channels {fig09[series]}: viscous theory with Coulomb walls at ζ_w = {fig09[zeta_w_deg]}° "
        "(solid) and inviscid M₀ (5.8) (dashed); (b) log–log with a 5/2 slope. Measured points from "
        "{experiments[mass_flux]} when that file exists."
    ),
    "fig10": (
        "Paper Figure 10. Surface velocity û_s(ŷ) for W = {fig10[W_mm]} mm, h₀ = {fig10[h0_mm]} mm, "
        "ζ = {fig10[zeta_deg]}°: depth-averaged theory (5.9) at ζ_w = {fig10[zeta_w_deg]}° (solid, dash-dot) "
        "and full μ(I) û(ŷ, 1) at ζ_w = {fig10[full_zeta_w_deg]}° (dashed). Measured points from "
        "{experiments[surface_velocity]} when that file exists."
    ),
    "fig11": (
        "Paper Figure 11. Surface velocity û_s(ŷ) for W = {fig11[W_mm]} mm, h₀ = {fig11[h0_mm]} mm, "
        "ζ = {fig11[zeta_deg]}°: depth-averaged theory (5.9) at ζ_w = {fig11[zeta_w_deg]}° (solid, dash-dot) "
        "and full μ(I) û(ŷ, 1) at ζ_w = {fig11[full_zeta_w_deg]}° (dashed). Measured points from "
        "{experiments[surface_velocity]} when that file exists."
    ),
    "x6": (
        "Beyond the paper, Figure X6. Where the depth-averaged theory (4.17)–(4.21) agrees with the full "
        "μ(I)-rheology (6.24)–(6.30): relative difference of û_f (5.5), largest difference of the "
        "depth-averaged profile, and of the Bagnold surface velocity (5.9), for {validity_map[walls]}, "
        "ε = 10^(k/{validity_map[eps_per_decade]}) in [{validity_map[eps_min]}, {validity_map[eps_max]}] "
        "and ζ = {validity_map[zeta_deg]}°; full solves on mesh levels {validity_map[levels]} (the paper's "
        "channels on {full_rheology[levels]}, as in uf_checks). Black lines: relative û_f difference 1 %, "
        "5 %, 10 %. Grey crosses: differences within the full solution's error estimate (unresolved). "
        "Stars: the channels of §6 (Figures 5–8); triangles: the channels of Figures 10–11."
    ),
}
"""Report caption of each figure, filled in from the config."""


def _channels(cases: list[dict]) -> str:
    return "; ".join(
        f"ε = {c['eps']:g}, " + ("no-slip walls" if c["zeta_w_deg"] is None else f"ζ_w = {c['zeta_w_deg']:g}°")
        for c in cases
    )


def _listing(values) -> str:
    return ", ".join(f"{v:g}" if isinstance(v, float | int) else str(v) for v in values)


def _wall_type(wall) -> str:
    return "no-slip walls" if wall == "no-slip" else f"Coulomb walls at ζ_w = {wall:g}°"


def caption(name: str, config: dict) -> str:
    """The caption of figure ``name`` with the parameters of ``config``, lists written out."""
    sections = config["cross_sections"]
    grid = config["validity_map"]
    readable = {
        **config,
        "cross_sections": {**sections, "cases": _channels(sections["cases"]),
                           "profile_y_hat": _listing(sections["profile_y_hat"])},
        "fig02": {**config["fig02"], "eps": _listing(config["fig02"]["eps"])},
        "fig03": {**config["fig03"], "zeta_w_deg": _listing(config["fig03"]["zeta_w_deg"])},
        "fig09": {**config["fig09"], "series": "; ".join(
            f"W = {s['W_mm']:g} mm at ζ = {s['zeta_deg']:g}°" for s in config["fig09"]["series"])},
        "fig10": {**config["fig10"], "zeta_w_deg": _listing(config["fig10"]["zeta_w_deg"])},
        "fig11": {**config["fig11"], "zeta_w_deg": _listing(config["fig11"]["zeta_w_deg"])},
        "full_rheology": {**config["full_rheology"], "levels": _listing(config["full_rheology"]["levels"])},
        "validity_map": {**grid, **{key: _listing(grid[key]) for key in ("zeta_deg", "levels")},
                         "walls": " and ".join(_wall_type(wall) for wall in grid["walls"])},
    }
    return CAPTIONS[name].format(**readable)
