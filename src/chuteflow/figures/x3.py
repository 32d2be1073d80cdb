"""Figure X3, beyond the paper: roll waves, their growth rates and the viscous cut-off."""

from chuteflow.figures.declaration import Figure, tables_of


def draw(growth: str, dispersion: str, cutoff: str, train: str):
    """X3: (a) growth rate against k, measured and the dispersion relation, with k_c; (b) the
    roll-wave train h(x) at the end; (c) h(x, t).
    """
    import pandas as pd

    from chuteflow.figures.style import plt
    from chuteflow.reproducibility.artefacts import read_dataset

    measured = pd.read_csv(growth)
    curve = pd.read_csv(dispersion)
    cut = pd.read_csv(cutoff).iloc[0]
    waves = read_dataset(train)
    figure, axes = plt.subplot_mosaic([["a", "b"], ["c", "c"]], figsize=(10.0, 7.0), constrained_layout=True)
    axis = axes["a"]
    for viscous, colour, label in ((True, "tab:blue", "viscous"), (False, "tab:red", "inviscid")):
        axis.plot(
            curve["wavenumber_per_m"], curve[f"sigma_{label}_s"], color=colour, label=f"{label}, dispersion relation"
        )
        points = measured[measured["viscous"] == viscous]
        axis.plot(
            points["wavenumber_per_m"],
            points["sigma_measured_s"],
            "o",
            color=colour,
            fillstyle="none",
            markersize=5,
            label=f"{label}, measured (max |difference| "
            f"{points['difference_relative_to_peak'].abs().max() * 100:.1f} % of peak)",
        )
    axis.axhline(0.0, color="k", linewidth=0.6)
    axis.set_ylim(1.3 * min(measured["sigma_measured_s"].min(), 0.0), 1.3 * curve["sigma_inviscid_s"].max())
    axis.axvline(
        cut["cutoff_wavenumber_per_m"],
        color="0.4",
        linestyle=":",
        label=f"$k_c$ = {cut['cutoff_wavenumber_per_m']:.0f} m$^{{-1}}$ "
        f"($\\lambda_c$ = {cut['cutoff_wavelength_m'] * 1e3:.1f} mm)",
    )
    axis.set(
        xscale="log",
        xlabel="k (m$^{-1}$)",
        ylabel="Re $\\sigma$ (s$^{-1}$)",
        title=f"(a) $h_0$ = {cut['h0_mm']:g} mm, $\\zeta = {cut['slope_deg']:g}^\\circ$, Fr = {cut['froude']:.2f}",
    )
    axis.legend(fontsize=7, loc="lower left", framealpha=0.95, edgecolor="none")  # over the k_c line
    x = waves["x"].values
    time = waves["time"].values
    h_mm = waves["h"].values * 1e3
    axes["b"].plot(x, h_mm[-1], color="k", linewidth=0.8)
    axes["b"].set(
        xlabel="x (m)", ylabel="h (mm)", xlim=(0, x[-1] + x[0]), title=f"(b) roll-wave train at t = {time[-1]:g} s"
    )
    mesh = axes["c"].pcolormesh(x, time, h_mm, shading="auto", cmap="viridis", rasterized=True)
    figure.colorbar(mesh, ax=axes["c"], label="h (mm)")
    axes["c"].set(xlabel="x (m)", ylabel="t (s)", title="(c) h(x, t)")
    return figure


FIGURE = Figure(
    name="x3",
    tables=tables_of("x3_roll_waves", "growth", "dispersion", "cutoff", "train"),
    config=("x3",),
    caption=(
        "Beyond the paper, X3: roll waves and the viscous cut-off (tests §2.2). Steady uniform flow, "
        "h₀ = {x3[h0_mm]} mm, ζ = {x3[slope_deg]}°. (a) Growth rate Re σ of a linear eigenmode against "
        "wavenumber, measured in one-wavelength periodic 1-D runs of {x3[cells_per_wavelength]} cells "
        "(points), against the dispersion relation of (3.7)–(3.8) (lines), viscous and inviscid; the "
        "viscous cut-off k_c is marked. (b) h(x) at the end of a 1-D chute fed with the flux "
        "M(1 + {x3[roll_waves][amplitude]:g} sin 2πt/T), T = {x3[roll_waves][period_s]} s: a nonlinear "
        "roll-wave train; (c) h(x, t) as a space–time plot (results/tables/x3_growth_rates.csv, x3_cutoff.csv)."
    ),
    draw=draw,
)
