"""Figure X5, beyond the paper: one wall law for both theories? (the open question at the end of §7)."""

import itertools
import re

from chuteflow.figures import captions
from chuteflow.figures.declaration import Figure, tables_of


def draw(wall_law: str, profiles: str, sweep: str):
    """Figure X5: one wall law for both theories? Surface velocities and discrepancies.

    (a), (b): û_s(ŷ) across each channel of Figures 10–11 for the given pairs of walls and the
    first unbounded common fit (full rheology solid, depth-averaged with the Bagnold factor dashed; a full
    curve already drawn for another pair is not repeated), each with its channel's D_c.
    (c): the discrepancy D against the common wall's static angle: the constant sweep (line,
    with its error estimate), the common fits (star; square when ζ_w1 is bounded below), the
    given pairs of one wall for both (diamonds, in their colours), and as horizontal lines the
    rows whose walls differ or are no-slip (rows closer than :data:`COINCIDENT` of the axis as
    one line, whose legend entry names each).  The answer
    computed from the table is the figure's title.
    """
    import numpy as np
    import pandas as pd
    from matplotlib.lines import Line2D

    from chuteflow.figures.style import plt
    from chuteflow.studies.unification import x5_answer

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
            handles.append(
                Line2D([], [], color=colours[row.case], label=f"{_math(row.case)}: $D_c$ = {per_channel[row.case]:.3f}")
            )
        handles += [
            Line2D([], [], color="0.3", label="full μ(I), $\\hat u(\\hat y, 1)$"),
            Line2D([], [], color="0.3", linestyle="--", label="depth-averaged, $\\frac{5}{3}\\hat u$ (5.9)"),
        ]
        axis.set(
            xlabel="$\\hat y$",
            ylabel="$\\hat u_s$",
            xlim=(0, 1),
            ylim=(0, 1.8),
            title=f"({captions.LETTERS[channels.index(channel)]}) channel of {channel.replace('fig', 'Figure ')}",
        )
        axis.legend(handles=handles, loc="lower center", fontsize=7, frameon=True, framealpha=0.9)
    axis = axes["sweep"]
    axis.errorbar(
        constants["zeta_w_deg"],
        constants["discrepancy"],
        yerr=constants["discrepancy_error"],
        color="k",
        marker=".",
        label="common constant $\\zeta_w$",
    )
    common = cases[cases["fitted"] == "common"]
    for row in common.itertuples(index=False):
        bounded = row.min_static_deg > 0.0
        axis.plot(
            row.depth_averaged_static_deg,
            row.discrepancy,
            "s" if bounded else "*",
            color="tab:blue" if bounded else "tab:red",
            markersize=8 if bounded else 12,
            label=_math(row.case),
            clip_on=False,
            zorder=5,
        )
    given = cases[
        (cases["fitted"] == "none") & cases.apply(_common, axis=1) & cases["depth_averaged_static_deg"].notna()
    ]
    for row in given.itertuples(index=False):
        axis.plot(
            row.depth_averaged_static_deg,
            row.discrepancy,
            "D",
            color=colours[row.case],
            markersize=6,
            markeredgecolor="k",
            label=_math(row.case),
            zorder=4,
        )
    lines = cases[~cases.apply(_common, axis=1) | cases["depth_averaged_static_deg"].isna()]
    lines = lines.sort_values("discrepancy")
    low, high = axis.get_ylim()
    styles = itertools.cycle((":", "-.", "--", (0, (1, 3)), (0, (5, 2, 1, 2))))
    for group, style in zip(_coincident(lines["discrepancy"].to_numpy(), COINCIDENT * (high - low)), styles):
        rows = lines.iloc[group]
        label = "\n".join(f"{_math(case)}: D = {value:.4f}" for case, value in zip(rows["case"], rows["discrepancy"]))
        axis.axhline(rows["discrepancy"].mean(), color="0.35", linestyle=style, linewidth=1.0, label=label)
    axis.set(
        xlabel="static wall-friction angle $\\zeta_{w1}$ of the common wall (deg)",
        ylabel="discrepancy D of $\\hat u_s$, both channels",
        ylim=(0, None),
        title=f"({captions.LETTERS[len(channels)]}) discrepancy of the two theories",
    )
    axis.legend(loc="upper center", bbox_to_anchor=(0.5, -0.16), ncols=2, fontsize=7, frameon=False)
    figure.suptitle("Figure X5. One wall law for both theories?  " + _math(x5_answer(cases)), fontsize=9)
    return figure


COINCIDENT = 0.005
"""Horizontal lines of panel (c) closer than this fraction of its D axis are drawn as one, with
one legend entry naming each (about a line's width: in the pipeline's figure three rows lay
within 2·10⁻⁴ of D ≈ 0.118, and their three line styles merged into one line)."""


def _coincident(values, tolerance: float) -> list[list[int]]:
    """Groups of the indices of ascending ``values``, each within ``tolerance`` of its group's first."""
    groups: list[list[int]] = []
    for index, value in enumerate(values):
        if groups and value - values[groups[-1][0]] <= tolerance:
            groups[-1].append(index)
        else:
            groups.append([index])
    return groups


def _math(text: str) -> str:
    """``text`` with the tables' plain wall angles (``zeta_w = 10 deg``, ``zeta_w1 >= 3.3 deg``) as maths."""

    def angle(match: re.Match) -> str:
        relation = "\\geq" if match["relation"] == ">=" else "="
        return f"$\\zeta_{{w{match['index']}}} {relation} {match['value']}^\\circ$"

    return re.sub(r"zeta_w(?P<index>\d?) (?P<relation>>=|=) (?P<value>[-+\d.e]+) deg", angle, text)


def _common(row) -> bool:
    """Whether both theories have the same wall in a row (a ``pandas.Series``) of the X5 table."""
    import numpy as np

    keys = ("static_deg", "dynamic_deg", "scale")
    return all(np.isclose(row[f"depth_averaged_{k}"], row[f"full_{k}"], equal_nan=True) for k in keys)


def _words(config) -> dict:
    """Section ``x5`` with its pairs, walls, fits, sweep and levels in words."""
    x5 = config["x5"]
    wall = captions.wall_words
    pairs = "; ".join(f"{p['name']} ({wall(p['depth_averaged'])} / {wall(p['full'])})" for p in x5["pairs"])
    fits = "; ".join(
        f"{f['walls']} {f['model']}" + (f" with ζ_w1 ≥ {f['min_static_deg']:g}°" if f.get("min_static_deg") else "")
        for f in x5["fits"]
    )
    sweep = "{min_deg:g}°–{max_deg:g}° ({points} angles)".format(**x5["constant_sweep"])
    return {
        "x5": {
            **x5,
            "pairs": pairs,
            "full_wall": wall(x5["full_wall"]),
            "fits": fits,
            "constant_sweep": sweep,
            "levels": captions.listing(x5["levels"]),
        }
    }


FIGURE = Figure(
    name="x5",
    tables=tables_of("x5_wall_law", "wall_law", "profiles", "sweep"),
    config=("x5",),
    caption=(
        "Beyond the paper, Figure X5: the paper's open question (end of §7), one wall law for both "
        "theories? (a, b) Surface velocity û_s of the depth-averaged theory with the Bagnold factor (5.9) "
        "(dashed) and of the full μ(I)-rheology (6.24)–(6.30), û(ŷ, 1) (solid), in the channels of "
        "Figures 10 and 11, for the wall pairs {x5[pairs]} and the best common wall; (c) the discrepancy "
        "D (RMS of the difference over both channels and the channel width) against the static angle of "
        "a common wall: constant angles {x5[constant_sweep]}, the least-squares fits {x5[fits]} "
        "(chuteflow.physics.walls's rate-strengthening law; depth-averaged fits against the full "
        "rheology at {x5[full_wall]}), and as lines the pairs of different walls, each labelled with its D "
        "(lines whose D differ by less than their width lie on top of each other). Full solves on mesh "
        "levels {x5[levels]} (values and error estimates from both). The title states the answer "
        "computed from x5_wall_law.csv. For the shipped config it is that the theories agree only for "
        "frictionless walls: no law of this family with wall friction unifies them."
    ),
    draw=draw,
    words=_words,
)
