"""Figure X2, beyond the paper: the chute fed at the top, its development length and h∞ on Figure 9's M(h₀)."""

from chuteflow.figures import captions
from chuteflow.figures.declaration import Figure, table, tables_of


def draw(fed_chute: str, centreline: str, stations: str, flux: str):
    """X2: a panel of centreline h(x) per width and ū(y) at stations against (4.17) above; the
    development length, h∞ on the Figure 9 curve M(h₀) (5.6) and h∞ − h₀ with the grid error
    below (letters as :func:`_panels`).
    """
    import itertools
    import math

    import numpy as np
    import pandas as pd

    from chuteflow.figures.style import plt

    summary = pd.read_csv(fed_chute)
    lines = pd.read_csv(centreline)
    profiles = pd.read_csv(stations)
    curve = pd.read_csv(flux)
    widths = list(dict.fromkeys(summary["W_mm"]))
    colours = dict(zip(widths, itertools.cycle(plt.rcParams["axes.prop_cycle"].by_key()["color"])))
    upper, lower = _rows(len(widths))
    letter = _panels(len(widths))
    columns = math.lcm(len(upper), len(lower))  # each row's panels of equal width
    figure, axes = plt.subplot_mosaic(
        [[name for name in row for _ in range(columns // len(row))] for row in (upper, lower)],
        figsize=(4.0 * len(upper), 6.8),
        constrained_layout=True,
    )
    for index, width in enumerate(widths):
        axis = axes[f"centreline{index}"]
        rows = summary[summary["W_mm"] == width]
        shades = plt.cm.viridis(np.linspace(0.0, 0.85, len(rows)))
        for shade, row in zip(shades, rows.itertuples()):
            line = lines[lines["case"] == row.case]
            axis.plot(line["x_m"], line["h_mm"], color=shade, label=f"M = {row.M_kg_s:g} kg/s")
            axis.axhline(row.h0_theory_mm, color=shade, linewidth=0.6, linestyle=":")
            if row.development_length_m > 0:
                axis.axvline(row.development_length_m, color=shade, linewidth=0.6, linestyle="--")
        axis.set(
            xlabel="x (m)",
            ylabel="h on the centreline (mm)",
            title=(
                f"{letter[f'centreline{index}']} W = {width:g} mm; dotted: $h_0(M)$ of (5.6), "
                "dashed: development length"
            ),
        )
        axis.title.set_fontsize(8)
        axis.legend(frameon=False, fontsize=6)
    axis = axes["stations"]
    for width in widths:
        case = summary[summary["W_mm"] == width].iloc[-1]["case"]
        group = profiles[profiles["case"] == case]
        stations_x = list(dict.fromkeys(group["x_m"]))
        styles = dict(zip(stations_x, ("o", "s", "^", "v", "d")))
        for station, frame in group.groupby("x_m"):
            axis.plot(
                frame["y_hat"],
                frame["u_m_s"],
                styles[station],
                color=colours[width],
                markersize=3,
                fillstyle="none",
                label=f"W = {width:g} mm, x = {station:g} m",
            )
        axis.plot(frame["y_hat"], frame["u_theory_m_s"], color=colours[width], linewidth=1.0)
    axis.set(
        xlabel="$y/W$",
        ylabel="$\\bar u$ (m s$^{-1}$)",
        xlim=(0, 1),
        ylim=(0, 1.4 * profiles["u_m_s"].max()),  # room for the legend above the profiles
        title=f"{letter['stations']} largest M: points, line (4.17) at $h_0(M)$",
    )
    axis.legend(frameon=False, fontsize=6, loc="upper center", ncols=2)
    for width in widths:
        rows = summary[summary["W_mm"] == width]
        label = f"W = {width:g} mm"
        points = {"color": colours[width], "markersize": 4, "capsize": 2}  # the error-bar style of the lower row
        axes["development"].errorbar(
            rows["M_kg_s"],
            rows["development_length_m"],
            yerr=rows["development_length_error_m"],
            fmt="o-",
            label=label,
            **points,
        )
        series = curve[(curve["W_mm"] == width) & (curve["slope_deg"] == rows["slope_deg"].iloc[0])]
        axes["theory"].plot(series["h0_mm"], series["M_kg_s"], color=colours[width], label=f"{label}, (5.6) Figure 9")
        axes["theory"].errorbar(
            rows["h_inf_mm"],
            rows["M_kg_s"],
            xerr=rows["h_inf_error_mm"],
            fmt="o",
            fillstyle="none",
            label=f"{label}, $h_\\infty$ computed",
            **points,
        )
        axes["difference"].errorbar(
            rows["M_kg_s"], rows["difference_mm"], yerr=rows["h_inf_error_mm"], fmt="o", label=label, **points
        )
    axes["development"].set(
        xscale="log",
        xlabel="M (kg s$^{-1}$)",
        ylabel="development length (m)",
        title=f"{letter['development']} h within 1 % of $h_\\infty$ downstream of it",
    )
    axes["development"].legend(frameon=False, fontsize=7)
    axes["theory"].set(
        xlabel="$h_0$, $h_\\infty$ (mm)",
        ylabel="M (kg s$^{-1}$)",
        yscale="log",
        xlim=(0, None),
        title=f"{letter['theory']} $h_\\infty$ on the steady theory's M($h_0$)",
    )
    axes["theory"].legend(frameon=False, fontsize=6)
    axes["difference"].axhline(0.0, color="k", linewidth=0.8)
    axes["difference"].set(
        xscale="log",
        xlabel="M (kg s$^{-1}$)",
        ylabel="$h_\\infty - h_0(M)$ (mm)",
        title=f"{letter['difference']} difference, bars: grid error of $h_\\infty$",
    )
    axes["difference"].legend(frameon=False, fontsize=7)
    return figure


def _rows(widths: int) -> tuple[list[str], list[str]]:
    """The panels of X2's two rows with ``widths`` series, by name, left to right."""
    return [*(f"centreline{k}" for k in range(widths)), "stations"], ["development", "theory", "difference"]


def _panels(widths: int) -> dict[str, str]:
    """The panel letters of X2 with ``widths`` series, "(a)" …, by panel in reading order."""
    upper, lower = _rows(widths)
    return {name: f"({captions.LETTERS[k]})" for k, name in enumerate(upper + lower)}


def _words(config) -> dict:
    """Section ``x2`` with its wall, stations, series and panel letters in words."""
    x2 = config["x2"]
    letter = _panels(len(x2["series"]))
    series = "; ".join(
        f"W = {s['W_mm']:g} mm with M = {captions.listing(s['M_kg_s'])} kg/s on a {s['length_m']:g} m chute"
        for s in x2["series"]
    )
    return {
        "x2": {
            **x2,
            "wall": captions.wall_words(x2["wall"]),
            "stations_m": captions.listing(x2["stations_m"]),
            "series": series,
            "centreline_panels": captions.panel_range(captions.LETTERS[: len(x2["series"])]),
            **{f"{name}_panel": letter[name] for name in ("stations", "development", "theory", "difference")},
        }
    }


FIGURE = Figure(
    name="x2",
    tables={
        **tables_of("x2_fed_chute", "fed_chute", "centreline", "stations"),
        "flux": table("fig09_mass_flux", "flux"),
    },
    config=("x2",),
    caption=(
        "Beyond the paper, X2: the chute fed at the top (tests Figure 1's 'a steady uniform thickness flow "
        "rapidly develops', and Figure 9). Inflow of mass flux M at x = 0 as plug flow, free outflow, "
        "ζ = {x2[slope_deg]}°, {x2[wall]}, channels {x2[series]}. {x2[centreline_panels]} h(x) on the "
        "centreline at the end, one panel per width; {x2[stations_panel]} ū(y) at x = {x2[stations_m]} m for "
        "the largest M (points) with the (4.17) profile at h₀(M) (line); {x2[development_panel]} the "
        "development length (h within 1 % of h∞) against M; {x2[theory_panel]} h∞ (the width-averaged "
        "far-downstream thickness) against M, with its grid error bar, on the steady theory's M(h₀) of "
        "(5.6)–(5.7); {x2[difference_panel]} h∞ − h₀(M) with the grid error of h∞ "
        "(results/tables/fig09_mass_flux.csv and x2_fed_chute.csv)."
    ),
    draw=draw,
    words=_words,
)
