"""Figure 2 of the paper: û(ŷ) of the depth-averaged theory with no-slip walls for several ε."""

from chuteflow.figures import captions
from chuteflow.figures.declaration import Figure, table


def draw(profiles: str):
    """Figure 2: û(ŷ) with no-slip walls for several ε at fixed ζ."""
    import numpy as np
    import pandas as pd

    from chuteflow.figures.style import plt, profile_axes

    table = pd.read_csv(profiles)
    figure, axis = plt.subplots(figsize=(6.0, 3.6))
    colours = plt.cm.viridis(np.linspace(0.0, 0.9, table["eps"].nunique()))
    for colour, (eps, group) in zip(colours, table.groupby("eps")):
        axis.plot(group["y_hat"], group["u_hat"], color=colour, label=f"$\\varepsilon = {eps:g}$")
    profile_axes(axis, f"no-slip walls, $\\zeta = {table['slope_deg'].iloc[0]:g}^\\circ$")
    return figure


def _words(config) -> dict:
    """Section ``fig02`` with its aspect ratios written as a list."""
    return {"fig02": {**config["fig02"], "eps": captions.listing(config["fig02"]["eps"])}}


FIGURE = Figure(
    name="fig02",
    tables={"profiles": table("fig02_profiles", "profiles")},
    config=("fig02",),
    caption=(
        "Paper Figure 2. Depth-averaged velocity û(ŷ) solving (4.17)–(4.18) with no-slip walls "
        "(4.19) at ζ = {fig02[slope_deg]}°, for ε = {fig02[eps]}; dashed: the inviscid solution û = 1."
    ),
    draw=draw,
    words=_words,
)
