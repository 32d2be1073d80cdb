"""Figure 3 of the paper: û(ŷ) with Coulomb walls for several ζ_w, and the wall velocity û_w(ζ_w)."""

from chuteflow.figures import captions
from chuteflow.figures.declaration import Figure, tables_of


def draw(profiles: str, slip_velocity: str):
    """Figure 3: û(ŷ) with Coulomb walls for several ζ_w; inset û_w(ζ_w) with ζ_w* marked."""
    import numpy as np
    import pandas as pd

    from chuteflow.figures.style import plt, profile_axes

    table = pd.read_csv(profiles)
    inset_table = pd.read_csv(slip_velocity)
    figure, axis = plt.subplots(figsize=(6.0, 3.8))
    colours = plt.cm.plasma(np.linspace(0.0, 0.85, table["zeta_w_deg"].nunique()))
    for colour, (angle, group) in zip(colours, table.groupby("zeta_w_deg")):
        axis.plot(group["y_hat"], group["u_hat"], color=colour, label=f"$\\zeta_w = {angle:g}^\\circ$")
    profile_axes(
        axis,
        f"Coulomb walls, $\\varepsilon = {table['eps'].iloc[0]:g}$, $\\zeta = {table['slope_deg'].iloc[0]:g}^\\circ$",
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


def _words(config) -> dict:
    """Section ``fig03`` with its wall angles written as a list."""
    return {"fig03": {**config["fig03"], "zeta_w_deg": captions.listing(config["fig03"]["zeta_w_deg"])}}


FIGURE = Figure(
    name="fig03",
    tables=tables_of("fig03_profiles", "profiles", "slip_velocity"),
    config=("fig03",),
    caption=(
        "Paper Figure 3. û(ŷ) solving (4.17) with Coulomb walls (4.20)–(4.21) at ε = {fig03[eps]}, "
        "ζ = {fig03[slope_deg]}°, for ζ_w = {fig03[zeta_w_deg]}°. Inset: wall velocity û_w against ζ_w "
        "on [0°, {fig03[inset_zeta_w_max_deg]}°]; the walls stick (û_w = 0) for ζ_w ≥ ζ_w*, marked."
    ),
    draw=draw,
    words=_words,
)
