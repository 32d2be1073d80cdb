"""Figures 2–11 of the paper, drawn from the pipeline's tables only.

Each ``figure_NN`` takes the paths of its tables and returns a matplotlib figure; nothing
here solves an equation.
"""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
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
