"""Figure 9 of the paper: the mass flux M(h₀), viscous and inviscid theory, with measured points if supplied."""

from chuteflow.figures import captions
from chuteflow.figures.declaration import Figure, table


def draw(flux: str, measured: str):
    """Figure 9: mass flux M against h₀, viscous theory with Coulomb walls (solid, 5.6–5.7) and
    inviscid theory (dashed, 5.8); (a) linear axes, (b) log–log with a 5/2 slope guide.
    """
    import numpy as np
    import pandas as pd

    from chuteflow.figures.style import no_data_note, plt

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
                axis.errorbar(
                    points["h0_mm"],
                    points["M_kg_s"],
                    yerr=points.get("M_err_kg_s"),
                    xerr=points.get("h0_err_mm"),
                    fmt="x",
                    color=colour,
                    markersize=4,
                    linewidth=0.8,
                )
    h0 = np.array([theory["h0_mm"].min(), theory["h0_mm"].max()])
    anchor = theory["M0_kg_s"].min()
    logarithmic.plot(h0, anchor * (h0 / h0[0]) ** 2.5 * 0.5, color="k", linewidth=0.8, linestyle=":", label="slope 5/2")
    walls = theory["zeta_w_deg"].iloc[0]
    linear.set(
        xlabel="$h_0$ (mm)",
        ylabel="$M$ (kg s$^{-1}$)",
        title=f"(a) solid: $\\zeta_w = {walls:g}^\\circ$, dashed: inviscid (5.8)",
    )
    logarithmic.set(xscale="log", yscale="log", xlabel="$h_0$ (mm)", ylabel="$M$ (kg s$^{-1}$)", title="(b) log–log")
    logarithmic.legend(loc="upper left", frameon=False, fontsize=7)
    if data.empty:
        no_data_note(linear, upper_left=True)  # the linear plot's curves crowd its lower edge
        no_data_note(logarithmic)
    return figure


def _words(config) -> dict:
    """Section ``fig09`` with its wall and series in words."""
    series = "; ".join(f"W = {s['W_mm']:g} mm at ζ = {s['slope_deg']:g}°" for s in config["fig09"]["series"])
    return {"fig09": {**config["fig09"], "wall": captions.wall_words(config["fig09"]["wall"]), "series": series}}


FIGURE = Figure(
    name="fig09",
    tables={"flux": table("fig09_mass_flux", "flux"), "measured": table("measurements", "mass_flux")},
    config=("fig09", "experiments"),
    caption=(
        "Paper Figure 9. Mass flux M (5.6)–(5.7) against h₀ in [{fig09[h0_min_mm]}, {fig09[h0_max_mm]}] mm "
        "for the channels {fig09[series]}: viscous theory with {fig09[wall]} "
        "(solid) and inviscid M₀ (5.8) (dashed); (b) log–log with a 5/2 slope. Measured points from "
        "{experiments[mass_flux]} when that file exists."
    ),
    draw=draw,
    words=_words,
)
