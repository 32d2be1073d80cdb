"""Figure X1, beyond the paper: the time-dependent equations relaxing onto the steady profile (4.17)."""

from chuteflow.figures import captions
from chuteflow.figures.declaration import Figure, tables_of


def draw(relaxation: str, history: str, profiles: str):
    """X1: (a), (b), … û(ŷ) relaxing onto (4.17), a panel per case; then, a panel per channel,
    max |û − û_(4.17)| against t with τ.
    """
    import numpy as np
    import pandas as pd

    from chuteflow.figures.style import plt

    summary = pd.read_csv(relaxation)
    errors = pd.read_csv(history)
    shapes = pd.read_csv(profiles)
    cases = list(summary["case"])
    figure = plt.figure(figsize=(2.75 * len(cases), 6.2), constrained_layout=True)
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
        axis.set(
            xlabel="$\\hat y$",
            xlim=(0, 1),
            ylim=(0, 1.1),
            title=f"({captions.LETTERS[row.Index]}) {_case_label(row.case)}, $\\zeta = {row.slope_deg:g}^\\circ$",
            ylabel="$\\hat u$",
        )
        axis.title.set_fontsize(8)
        if times != legend_times:  # a legend wherever the times shown change (each channel's first panel)
            axis.legend(frameon=False, fontsize=6, loc="lower center")
            legend_times = times
    for column, channel in enumerate(dict.fromkeys(case.split("_")[0] for case in cases)):
        below = [k for k, case in enumerate(cases) if case.startswith(channel + "_")]  # its cases' columns
        axis = figure.add_subplot(grid[1, below[0] : below[-1] + 1])
        for row in summary[summary["case"].str.startswith(channel + "_")].itertuples():
            group = errors[errors["case"] == row.case]
            axis.semilogy(
                group["time_s"],
                group["error"],
                color=colours[row.case],
                label=(
                    f"{_case_label(row.case)}: $\\tau$ = {row.efolding_time_s:.3f} ± "
                    f"{row.efolding_time_error_s:.3f} s, final {row.final_error:.1e}"
                ),
            )
            axis.semilogy(
                group["time_s"], group["error_coarse"], color=colours[row.case], linestyle="--", linewidth=0.8
            )
            axis.axvspan(row.fit_start_s, row.fit_end_s, color=colours[row.case], alpha=0.08)
        axis.set(
            xlabel="t (s)",
            ylabel="max $|\\hat u - \\hat u_{(4.17)}|$",
            title=f"({captions.LETTERS[len(cases) + column]}) W = {channel[1:]} mm",
        )
        axis.legend(frameon=False, fontsize=7)
    return figure


def _case_label(case: str) -> str:
    channel, _, walls = case.partition("_")
    return f"W = {channel[1:]} mm, {'no-slip' if walls == 'no_slip' else 'Coulomb'} walls"


def _words(config) -> dict:
    """Section ``x1`` with its channels, times, grids and wall in words."""
    x1 = config["x1"]
    channels = "; ".join(
        f"W = {c['W_mm']:g} mm, h₀ = {c['h0_mm']:g} mm, ζ = {c['slope_deg']:g}°" for c in x1["channels"]
    )
    cases = 2 * len(x1["channels"])  # each channel with no-slip and with Coulomb walls
    return {
        "x1": {
            **x1,
            "profile_panels": captions.panel_range(captions.LETTERS[:cases]),
            "history_panels": captions.panel_range(captions.LETTERS[cases : cases + len(x1["channels"])]),
            "profile_times_s": captions.listing(x1["profile_times_s"]),
            "channels": channels,
            "cells_y": " and ".join(f"{c['cells_y']}" for c in x1["channels"]),
            "wall": captions.wall_words(x1["wall"]),
        }
    }


FIGURE = Figure(
    name="x1",
    tables=tables_of("x1_relaxation", "relaxation", "history", "profiles"),
    config=("x1",),
    caption=(
        "Beyond the paper, X1: relaxation to the steady theory (tests §3 against §4). The time-dependent "
        "equations (3.7)–(3.9) in the channels of Figures 10 and 11 ({x1[channels]}), periodic in x, "
        "started from plug flow at ū₀ (4.8), with no-slip walls and {x1[wall]}. "
        "{x1[profile_panels]} û(ŷ) at t = {x1[profile_times_s]} s and the end (points) converging "
        "onto the steady solution of (4.17) (line). {x1[history_panels]} the largest deviation from (4.17), "
        "max over ŷ of abs(û − û_(4.17)), against t on {x1[cells_y]} cells "
        "across (solid) and half as many (dashed), with the e-folding time τ fitted on the exponential "
        "phase (shaded: the fit window); the level it settles at is the grid error "
        "(results/tables/x1_relaxation.csv)."
    ),
    draw=draw,
    words=_words,
)
