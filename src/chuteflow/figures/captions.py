"""Captions of the figures, filled in with the parameters of the config (for the Snakemake report).

Kept apart from :mod:`chuteflow.figures` so that the workflow can build them when it is parsed
without importing matplotlib.
"""

from chuteflow.physics.walls import Wall

CAPTIONS = {
    "fig02": (
        "Paper Figure 2. Depth-averaged velocity û(ŷ) solving (4.17)–(4.18) with no-slip walls "
        "(4.19) at ζ = {fig02[slope_deg]}°, for ε = {fig02[eps]}; dashed: the inviscid solution û = 1."
    ),
    "fig03": (
        "Paper Figure 3. û(ŷ) solving (4.17) with Coulomb walls (4.20)–(4.21) at ε = {fig03[eps]}, "
        "ζ = {fig03[slope_deg]}°, for ζ_w = {fig03[zeta_w_deg]}°. Inset: wall velocity û_w against ζ_w "
        "on [0°, {fig03[inset_zeta_w_max_deg]}°]; the walls stick (û_w = 0) for ζ_w ≥ ζ_w*, marked."
    ),
    "fig04": (
        "Paper Figure 4. Critical wall friction ζ_w* of (4.17)–(4.21), above which the walls stick "
        "(shaded) and below which they slip (white): (a) against ε in [{fig04a[eps_min]}, "
        "{fig04a[eps_max]}] at ζ = {fig04a[slope_deg]}°; (b) against ζ in [{fig04b[slope_min_deg]}°, "
        "{fig04b[slope_max_deg]}°] at ε = {fig04b[eps]}."
    ),
    "fig05": (
        "Paper Figure 5. Bagnold reconstruction û(ŷ)f(ẑ) (5.1), (5.3) of the depth-averaged solution "
        "at ζ = {cross_sections[slope_deg]}° for the channels {cross_sections[cases]}; black line: "
        "û = û_f (5.5). Right: vertical profiles at ŷ = {cross_sections[profile_y_hat]}."
    ),
    "fig06": (
        "Paper Figure 6. Full μ(I)-rheology solution of (6.24)–(6.30) for the channels of Figure 5, "
        "on the finest of the mesh levels {full_rheology[levels]}, regularisation r = {full_rheology[regularisation]:g}; "
        "black line: û = û_f. Right: vertical profiles at ŷ = {cross_sections[profile_y_hat]}."
    ),
    "fig07": (
        "Paper Figure 7. Depth-averaged velocity û(ŷ): depth-averaged theory (4.17) (solid) against the "
        "depth average of the full μ(I) solution (6.24)–(6.30) (dashed), channels {cross_sections[cases]}."
    ),
    "fig08": (
        "Paper Figure 8. Width-averaged velocity û_w(ẑ) (5.4): reconstructed depth-averaged theory "
        "(solid) against the full μ(I) solution (dashed), channels {cross_sections[cases]}."
    ),
    "fig09": (
        "Paper Figure 9. Mass flux M (5.6)–(5.7) against h₀ in [{fig09[h0_min_mm]}, {fig09[h0_max_mm]}] mm "
        "for the channels {fig09[series]}: viscous theory with {fig09[wall]} "
        "(solid) and inviscid M₀ (5.8) (dashed); (b) log–log with a 5/2 slope. Measured points from "
        "{experiments[mass_flux]} when that file exists."
    ),
    "fig10": (
        "Paper Figure 10. Surface velocity û_s(ŷ) for W = {fig10[W_mm]} mm, h₀ = {fig10[h0_mm]} mm, "
        "ζ = {fig10[slope_deg]}°: depth-averaged theory (5.9) with {fig10[walls]} (solid, dash-dot) "
        "and full μ(I) û(ŷ, 1) with {fig10[full_wall]} (dashed). Measured points from "
        "{experiments[surface_velocity]} when that file exists."
    ),
    "fig11": (
        "Paper Figure 11. Surface velocity û_s(ŷ) for W = {fig11[W_mm]} mm, h₀ = {fig11[h0_mm]} mm, "
        "ζ = {fig11[slope_deg]}°: depth-averaged theory (5.9) with {fig11[walls]} (solid, dash-dot) "
        "and full μ(I) û(ŷ, 1) with {fig11[full_wall]} (dashed). Measured points from "
        "{experiments[surface_velocity]} when that file exists."
    ),
    "x1": (
        "Beyond the paper, X1: relaxation to the steady theory (tests §3 against §4). The time-dependent "
        "equations (3.7)–(3.9) in the channels of Figures 10 and 11 ({x1[channels]}), periodic in x, "
        "started from plug flow at ū₀ (4.8), with no-slip walls and {x1[wall]}. "
        "(a) û(ŷ) at t = {x1[profile_times_s]} s and the end (points) converging "
        "onto the steady solution of (4.17) (line). (b) the largest deviation from (4.17), max over ŷ of abs(û − û_(4.17)), against t on {x1[cells_y]} cells "
        "across (solid) and half as many (dashed), with the e-folding time τ fitted on the exponential "
        "phase; the level it settles at is the grid error (results/tables/x1_relaxation.csv)."
    ),
    "x2": (
        "Beyond the paper, X2: the chute fed at the top (tests Figure 1's 'a steady uniform thickness flow "
        "rapidly develops', and Figure 9). Inflow of mass flux M at x = 0 as plug flow, free outflow, "
        "ζ = {x2[slope_deg]}°, {x2[wall]}, channels {x2[series]}. (a) h(x) on the "
        "centreline at the end; (b) ū(y) at x = {x2[stations_m]} m with the (4.17) profile at h₀(M) (line); "
        "(c) the development length (h within 1 % of h∞) against M; (d) h∞ (the width-averaged far-downstream "
        "thickness) against M, with its grid error bar, on the steady theory's M(h₀) of (5.6)–(5.7) "
        "(results/tables/fig09_mass_flux.csv and x2_fed_chute.csv)."
    ),
    "x3": (
        "Beyond the paper, X3: roll waves and the viscous cut-off (tests §2.2). Steady uniform flow, "
        "h₀ = {x3[h0_mm]} mm, ζ = {x3[slope_deg]}°. (a) Growth rate Re σ of a linear eigenmode against "
        "wavenumber, measured in one-wavelength periodic 1-D runs of {x3[cells_per_wavelength]} cells "
        "(points), against the dispersion relation of (3.7)–(3.8) (lines), viscous and inviscid; the "
        "viscous cut-off k_c is marked. (b) h(x) at the end of a 1-D chute fed with the flux "
        "M(1 + {x3[roll_waves][amplitude]:g} sin 2πt/T), T = {x3[roll_waves][period_s]} s: a nonlinear "
        "roll-wave train; (c) h(x, t) as a space–time plot (results/tables/x3_growth_rates.csv, x3_cutoff.csv)."
    ),
    "x4": (
        "Beyond the paper, X4: an avalanche released between walls (the 2-D equations in use, §8). A box "
        "h = {x4[thickness_mm]} mm, {x4[box_length_m]} m long over the whole width W = {x4[W_mm]} mm, "
        "released at rest at ζ = {x4[slope_deg]}° onto the dry bed. (a) h(x, y) at t = 0, T/4, T/2 and T = {x4[end_time_s]} s, "
        "viscous (top) against inviscid (bottom), {x4[wall]}. (b) Front "
        "position (largest x with h > {x4[front_threshold_mm]} mm) against t: viscous and inviscid, "
        "no-slip walls and {x4[wall]}; dashed: the coarse grid (results/tables/x4_front_speeds.csv)."
    ),
    "x4_animation": (
        "Beyond the paper, X4(c): animation of h(x, y, t) of the box release of Figure X4, viscous (top) "
        "and inviscid (bottom), {x4[wall]}, one frame every "
        "{x4[output_interval_s]} s."
    ),
    "x5": (
        "Beyond the paper, Figure X5: the paper's open question (end of §7), one wall law for both "
        "theories? Surface velocity û_s of the depth-averaged theory with the Bagnold factor (5.9) "
        "(dashed) and of the full μ(I)-rheology (6.24)–(6.30), û(ŷ, 1) (solid), in the channels of "
        "Figures 10 and 11, for the wall pairs {x5[pairs]} and the best common wall; (c) the discrepancy "
        "D (RMS of the difference over both channels and the channel width) against the static angle of "
        "a common wall: constant angles {x5[constant_sweep]}, the least-squares fits {x5[fits]} "
        "(chuteflow.physics.walls's rate-strengthening law; depth-averaged fits against the full "
        "rheology at {x5[full_wall]}), and as lines the pairs of different walls. Full solves on mesh "
        "levels {x5[levels]} (values and error estimates from both). The title states the answer "
        "computed from x5_wall_law.csv. For the shipped config it is that the theories agree only for "
        "frictionless walls: no law of this family with wall friction unifies them."
    ),
    "x6": (
        "Beyond the paper, Figure X6. Where the depth-averaged theory (4.17)–(4.21) agrees with the full "
        "μ(I)-rheology (6.24)–(6.30): relative difference of û_f (5.5), largest difference of the "
        "depth-averaged profile, and of the Bagnold surface velocity (5.9), for {validity_map[walls]}, "
        "ε = 10^(k/{validity_map[eps_per_decade]}) in [{validity_map[eps_min]}, {validity_map[eps_max]}] "
        "and ζ = {validity_map[slope_deg]}°; full solves on mesh levels {validity_map[levels]} (the paper's "
        "channels on {full_rheology[levels]}, as in uf_checks). Black lines: relative û_f difference 1 %, "
        "5 %, 10 %. Grey crosses: differences within the full solution's error estimate (unresolved). "
        "Stars: the channels of §6 (Figures 5–8); triangles: the channels of Figures 10–11."
    ),
}
"""Report caption of each figure, filled in from the config."""


def _channels(cases: list[dict]) -> str:
    return "; ".join(
        f"ε = {c['eps']:g}, " + _wall_words(c["wall"])
        for c in cases
    )


def _listing(values) -> str:
    return ", ".join(f"{v:g}" if isinstance(v, float | int) else str(v) for v in values)


def _wall_words(wall) -> str:
    """A config wall (as :meth:`chuteflow.physics.walls.Wall.of` reads it) in words."""
    return Wall.of(wall).words


def caption(name: str, config: dict) -> str:
    """The caption of figure ``name`` with the parameters of ``config``, lists written out."""
    sections = config["cross_sections"]
    readable = {
        **config,
        "cross_sections": {**sections, "cases": _channels(sections["cases"]),
                           "profile_y_hat": _listing(sections["profile_y_hat"])},
        "fig02": {**config["fig02"], "eps": _listing(config["fig02"]["eps"])},
        "fig03": {**config["fig03"], "zeta_w_deg": _listing(config["fig03"]["zeta_w_deg"])},
        "fig09": {**config["fig09"], "wall": _wall_words(config["fig09"]["wall"]), "series": "; ".join(
            f"W = {s['W_mm']:g} mm at ζ = {s['slope_deg']:g}°" for s in config["fig09"]["series"])},
        **{figure: {**config[figure], "walls": ", ".join(map(_wall_words, config[figure]["walls"])),
                    "full_wall": _wall_words(config[figure]["full_wall"])} for figure in ("fig10", "fig11")},
        "x5": {**config["x5"], "pairs": "; ".join(
            f"{p['name']} ({_wall_words(p['depth_averaged'])} / {_wall_words(p['full'])})" for p in config["x5"]["pairs"]),
            "full_wall": _wall_words(config["x5"]["full_wall"]),
            "fits": "; ".join(f"{f['walls']} {f['model']}" + (f" with ζ_w1 ≥ {f['min_static_deg']:g}°"
                                                               if f.get("min_static_deg") else "")
                              for f in config["x5"]["fits"]),
            "constant_sweep": "{min_deg:g}°–{max_deg:g}° ({points} angles)".format(**config["x5"]["constant_sweep"]),
            "levels": _listing(config["x5"]["levels"])},
        "full_rheology": {**config["full_rheology"], "levels": _listing(config["full_rheology"]["levels"])},
        "x1": {**config["x1"], "profile_times_s": _listing(config["x1"]["profile_times_s"]),
               "channels": "; ".join(
                   f"W = {c['W_mm']:g} mm, h₀ = {c['h0_mm']:g} mm, ζ = {c['slope_deg']:g}°"
                   for c in config["x1"]["channels"]),
               "cells_y": " and ".join(f"{c['cells_y']}" for c in config["x1"]["channels"]),
               "wall": _wall_words(config["x1"]["wall"])},
        "x4": {**config["x4"], "wall": _wall_words(config["x4"]["wall"])},
        "x2": {**config["x2"], "wall": _wall_words(config["x2"]["wall"]),
               "stations_m": _listing(config["x2"]["stations_m"]), "series": "; ".join(
            f"W = {s['W_mm']:g} mm with M = {_listing(s['M_kg_s'])} kg/s on a {s['length_m']:g} m chute"
            for s in config["x2"]["series"])},
        "validity_map": {**config["validity_map"],
                         **{key: _listing(config["validity_map"][key]) for key in ("slope_deg", "levels")},
                         "walls": " and ".join(_wall_words(wall) for wall in config["validity_map"]["walls"])},
    }
    return CAPTIONS[name].format(**readable)
