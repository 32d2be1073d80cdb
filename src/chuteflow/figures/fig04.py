"""Figure 4 of the paper: the slip and no-slip regions bounded by the critical wall friction ζ_w*(ε, ζ)."""

from chuteflow.figures.declaration import Figure, table


def draw(against_eps: str, against_slope: str):
    """Figure 4: slip (white) and no-slip (shaded) regions bounded by ζ_w*(ε, ζ)."""
    import pandas as pd

    from chuteflow.figures.style import plt

    by_eps = pd.read_csv(against_eps).sort_values("eps")
    by_slope = pd.read_csv(against_slope).sort_values("slope_deg")
    figure, (left, right) = plt.subplots(1, 2, figsize=(7.5, 3.2), constrained_layout=True)
    _phase_panel(left, by_eps["eps"].to_numpy(), by_eps["zeta_w_star_deg"].to_numpy(), "$\\varepsilon$", log_x=True)
    left.set_title(f"(a) $\\zeta = {by_eps['slope_deg'].iloc[0]:g}^\\circ$")
    _phase_panel(
        right, by_slope["slope_deg"].to_numpy(), by_slope["zeta_w_star_deg"].to_numpy(), "$\\zeta$ (deg)", log_x=False
    )
    right.set_title(f"(b) $\\varepsilon = {by_slope['eps'].iloc[0]:g}$")
    return figure


def _phase_panel(axis, x, critical, xlabel: str, log_x: bool) -> None:
    import numpy as np

    top = max(1.25 * np.nanmax(critical), 1.0)
    axis.fill_between(x, critical, top, color="0.8", linewidth=0, label="no slip")
    axis.plot(x, critical, color="k", label="$\\zeta_w = \\zeta_w^*$")
    axis.set(xlabel=xlabel, ylabel="$\\zeta_w$ (deg)", ylim=(0, top), xlim=(x.min(), x.max()))
    if log_x:
        axis.set_xscale("log")
    axis.text(0.5, 0.12, "slip", transform=axis.transAxes, ha="center")
    axis.text(0.5, 0.88, "no slip", transform=axis.transAxes, ha="center")


FIGURE = Figure(
    name="fig04",
    tables={
        "against_eps": table("fig04a_critical_wall_friction", "critical"),
        "against_slope": table("fig04b_critical_wall_friction", "critical"),
    },
    config=("fig04a", "fig04b"),
    caption=(
        "Paper Figure 4. Critical wall friction ζ_w* of (4.17)–(4.21), above which the walls stick "
        "(shaded) and below which they slip (white): (a) against ε in [{fig04a[eps_min]}, "
        "{fig04a[eps_max]}] at ζ = {fig04a[slope_deg]}°; (b) against ζ in [{fig04b[slope_min_deg]}°, "
        "{fig04b[slope_max_deg]}°] at ε = {fig04b[eps]}."
    ),
    draw=draw,
)
