"""Figure X6, beyond the paper: where the depth-averaged theory agrees with the full μ(I) rheology."""

from chuteflow.figures import captions
from chuteflow.figures.declaration import Figure, tables_of


def draw(validity_map: str, channels: str):
    """Figure X6: where the depth-averaged theory agrees with the full μ(I)-rheology.

    One row per wall type of the map and one column per measure, over (ε, ζ) with ε on a log
    axis. Unresolved points (difference within the error estimate) are grey crosses, not
    colours. Black lines: the relative û_f difference at 1 %, 5 % and 10 %. Stars: the paper's
    two channels (§6), annotated with the panel's value; triangles: the experimental channels
    of Figures 10–11.
    """
    import numpy as np
    import pandas as pd
    from matplotlib.colors import LogNorm

    from chuteflow.figures.style import plt

    table = pd.read_csv(validity_map, dtype={"wall": str, "case": str})
    marks = pd.read_csv(channels)
    walls = [
        wall
        for wall, rows in table.groupby("wall", sort=False)
        if rows["slope_deg"].nunique() > 1 and rows["eps"].nunique() > 1
    ]
    if not walls:
        raise ValueError(f"{validity_map}: no wall type has two slopes and two aspect ratios to map")
    quoted = table[table["case"].notna()]
    figure, axes = plt.subplots(
        len(walls),
        len(VALIDITY_PANELS),
        figsize=(11.0, 3.2 * len(walls)),
        squeeze=False,
        sharex=True,
        sharey=True,
        constrained_layout=True,
    )
    for row, (row_axes, wall) in enumerate(zip(axes, walls)):
        rows = table[table["wall"] == wall]
        grid = {
            name: rows.pivot(index="slope_deg", columns="eps", values=name)
            for name in (
                "rel_diff_u_f",
                *(flag for _, flag, _, _ in VALIDITY_PANELS),
                *(measure for measure, _, _, _ in VALIDITY_PANELS),
            )
        }
        eps, zeta = grid["rel_diff_u_f"].columns.to_numpy(), grid["rel_diff_u_f"].index.to_numpy()
        agreement = np.ma.masked_where(
            ~grid["resolved_u_f"].to_numpy(dtype=bool), np.abs(grid["rel_diff_u_f"].to_numpy())
        )
        for column, (axis, (measure, flag, title, label)) in enumerate(zip(row_axes, VALIDITY_PANELS)):
            resolved = grid[flag].to_numpy(dtype=bool)
            values = np.abs(grid[measure].to_numpy())
            positive = table[measure].abs()
            mesh = axis.pcolormesh(
                _cell_edges(eps, log=True),
                _cell_edges(zeta, log=False),
                np.ma.masked_where(~resolved, values),
                cmap="viridis",
                norm=LogNorm(positive[positive > 0].min(), positive.max()),
            )
            figure.colorbar(mesh, ax=axis, label=label, shrink=0.9)
            ee, zz = np.meshgrid(eps, zeta)
            axis.plot(ee[~resolved], zz[~resolved], "x", color="0.5", markersize=5, label="unresolved")
            lines = axis.contour(ee, zz, agreement, levels=sorted(AGREEMENT_LEVELS), colors="k", linewidths=0.9)
            axis.clabel(lines, fmt=AGREEMENT_LEVELS, fontsize=7)
            for case in quoted.itertuples(index=False):
                same_wall = case.wall == wall or (case.wall not in walls and wall != "no-slip")
                if not same_wall:
                    continue
                walls_note = "" if case.wall == wall else f", $\\zeta_w = {float(case.wall):g}^\\circ$"
                value = getattr(case, measure)
                text = f"{value:+.2%}" if measure == "rel_diff_u_f" else f"{value:.3g}"
                axis.plot(
                    case.eps,
                    case.slope_deg,
                    "*",
                    color="tab:red",
                    markersize=11,
                    markeredgecolor="w",
                    label="paper's channels (§6), with their value",
                )
                axis.annotate(
                    f"{text}{walls_note}",
                    (case.eps, case.slope_deg),
                    xytext=(6, 5),
                    textcoords="offset points",
                    fontsize=7,
                    color="tab:red",
                    bbox=LABEL_BOX,
                )
            for channel in marks.itertuples(index=False):
                axis.plot(
                    channel.eps,
                    channel.slope_deg,
                    "^",
                    color="tab:orange",
                    markeredgecolor="k",
                    markersize=7,
                    label="channels of Figs 10-11",
                )
                axis.annotate(
                    channel.channel.replace("fig", "Fig. "),
                    (channel.eps, channel.slope_deg),
                    xytext=(5, -10),
                    textcoords="offset points",
                    fontsize=7,
                    bbox=LABEL_BOX,
                )
            axis.set_xscale("log")
            axis.set(
                xlim=(_cell_edges(eps, True)[0], _cell_edges(eps, True)[-1]),
                ylim=(_cell_edges(zeta, False)[0], _cell_edges(zeta, False)[-1]),
            )
            letter = captions.LETTERS[row * len(VALIDITY_PANELS) + column]
            axis.set_title(f"({letter}) {_wall_title(wall)}: {title}", fontsize=8)
            if column == 0:
                axis.set_ylabel("$\\zeta$ (deg)")
    for axis in axes[-1]:
        axis.set_xlabel("$\\varepsilon = h_0/W$")
    handles, labels = axes[0, 0].get_legend_handles_labels()
    unique = dict(zip(labels, handles))
    figure.legend(unique.values(), unique.keys(), loc="outside lower center", ncols=len(unique), frameon=False)
    return figure


VALIDITY_PANELS = (
    ("rel_diff_u_f", "resolved_u_f", "mean velocity", "$|\\hat u_{f,DA} - \\hat u_{f,full}|\\,/\\,\\hat u_{f,full}$"),
    (
        "max_diff_profile",
        "resolved_profile",
        "depth-averaged profile",
        "$\\max_{\\hat y}\\,|\\hat u_{DA} - \\int_0^1 \\hat u\\,d\\hat z|$",
    ),
    (
        "max_diff_surface",
        "resolved_surface",
        "surface velocity (5.9)",
        "$\\max_{\\hat y}\\,|\\frac{5}{3}\\hat u_{DA} - \\hat u(\\hat y, 1)|$",
    ),
)
"""(measure, its resolved flag, panel title, colour-bar label) of each column of Figure X6."""


LABEL_BOX = {"boxstyle": "round,pad=0.15", "facecolor": "white", "edgecolor": "none", "alpha": 0.8}


AGREEMENT_LEVELS = {0.01: "1%", 0.05: "5%", 0.1: "10%"}
"""Contours of the relative û_f difference drawn on every panel of Figure X6."""


def _cell_edges(centres, log: bool):
    """Edges of the cells around the sorted array ``centres``: midpoints, geometric on a log axis."""
    import numpy as np

    x = np.log(centres) if log else centres
    inner = 0.5 * (x[1:] + x[:-1])
    edges = np.concatenate([[x[0] - (inner[0] - x[0])], inner, [x[-1] + (x[-1] - inner[-1])]])
    return np.exp(edges) if log else edges


def _wall_title(wall: str) -> str:
    return "no-slip walls" if wall == "no-slip" else f"Coulomb walls, $\\zeta_w = {float(wall):g}^\\circ$"


def _words(config) -> dict:
    """Sections ``validity_map`` and ``full_rheology`` in words."""
    grid = config["validity_map"]
    walls = " and ".join(captions.wall_words(wall) for wall in grid["walls"])
    return {
        "validity_map": {
            **grid,
            **{key: captions.listing(grid[key]) for key in ("slope_deg", "levels")},
            "walls": walls,
        },
        **captions.full_rheology_words(config),
    }


FIGURE = Figure(
    name="x6",
    tables=tables_of("x6_validity_map", "validity_map", "channels"),
    config=("validity_map", "full_rheology"),
    caption=(
        "Beyond the paper, Figure X6. Where the depth-averaged theory (4.17)–(4.21) agrees with the full "
        "μ(I)-rheology (6.24)–(6.30): relative difference of û_f (5.5), largest difference of the "
        "depth-averaged profile, and of the Bagnold surface velocity (5.9), in one row for each of "
        "{validity_map[walls]} (panels lettered in reading order), "
        "ε = 10^(k/{validity_map[eps_per_decade]}) in [{validity_map[eps_min]}, {validity_map[eps_max]}] "
        "and ζ = {validity_map[slope_deg]}°; full solves on mesh levels {validity_map[levels]} (the paper's "
        "channels on {full_rheology[levels]}, as in uf_checks). Black lines: relative û_f difference 1 %, "
        "5 %, 10 %. Grey crosses: differences within the full solution's error estimate (unresolved). "
        "Stars: the channels of §6 (Figures 5–8); triangles: the channels of Figures 10–11."
    ),
    draw=draw,
    words=_words,
)
