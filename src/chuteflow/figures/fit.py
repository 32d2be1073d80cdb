"""The figure of ``chuteflow fit --plot``: measured points and the fitted theory.

Surface velocities are drawn as û_s = u_s/ū₀ against ŷ = y/W, one colour per channel, with
the fitted theory's û_s (the solution's ``surface_velocity``: (5.9), or û(ŷ, 1) of the
full rheology) as a line; mass fluxes as M/M₀ = û_f against h₀, with the fitted
û_f of each measured point.  Nothing here fits or solves beyond evaluating the fitted law.
"""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from chuteflow.measured.fitting import FitResult, predict, solution_for  # noqa: E402
from chuteflow.measured.observations import Observations  # noqa: E402
from chuteflow.steady.channel import MM  # noqa: E402


def _label(channel) -> str:
    return f"W = {channel.width_m / MM:g} mm, h₀ = {channel.thickness_m / MM:g} mm, ζ = {channel.slope_deg:g}°"


def draw_fit(data: Observations, result: FitResult, path) -> None:
    """Write the figure of ``data`` and the fit ``result`` to ``path`` (PNG or PDF)."""
    panels = [kind for kind, present in (("surface", (~data.is_flux).any()), ("flux", data.is_flux.any())) if present]
    figure, axes = plt.subplots(1, len(panels), figsize=(5.2 * len(panels), 3.6), squeeze=False)
    fitted = predict(data, result.law, result.theory)
    for axis, kind in zip(axes[0], panels):
        if kind == "surface":
            _draw_surface(axis, data, result)
        else:
            _draw_flux(axis, data, fitted)
        axis.legend(fontsize=7, frameon=False)
    text = ", ".join(
        f"{name} = {e.value:.4g} [{e.ci_low:.4g}, {e.ci_high:.4g}]"
        if e.identifiable
        else f"{name}: {e.note.split(':')[0]}"
        for name, e in result.parameters.items()
    )
    figure.suptitle(
        f"{result.theory.name} theory, {result.model} wall friction fit: {text}; "
        f"RMS residual {result.residual_rms:.3g}",
        fontsize=8,
    )
    figure.savefig(path, dpi=120, bbox_inches="tight")
    plt.close(figure)


def _draw_surface(axis, data: Observations, result: FitResult) -> None:
    y = np.linspace(0.0, 1.0, 201)
    for k, channel in enumerate(data.channels):
        mine = (data.channel == k) & ~data.is_flux
        if not mine.any():
            continue
        colour = f"C{k % 10}"
        axis.errorbar(
            data.y_hat[mine],
            data.value[mine],
            yerr=data.sigma[mine] if data.weighted else None,
            fmt="x",
            color=colour,
            label=_label(channel),
        )
        solution = solution_for(channel.eps, channel.slope_deg, channel.material, result.law, result.theory)
        axis.plot(y, solution.surface_velocity(y), color=colour)
    axis.set(
        xlabel="$\\hat y = y/W$",
        ylabel="$\\hat u_s = u_s/\\bar u_0$",
        xlim=(0, 1),
        title="surface velocity: data (x), fit (line)",
    )


def _draw_flux(axis, data: Observations, fitted: np.ndarray) -> None:
    """M/M₀ against h₀, one colour per series (W, ζ)."""
    series = sorted({(c.width_m / MM, c.slope_deg) for c in data.channels})
    for s, (width, zeta) in enumerate(series):
        members = [k for k, c in enumerate(data.channels) if (c.width_m / MM, c.slope_deg) == (width, zeta)]
        mine = data.is_flux & np.isin(data.channel, members)
        if not mine.any():
            continue
        h0 = np.array([data.channels[k].thickness_m / MM for k in data.channel[mine]])
        order = np.argsort(h0)
        colour = f"C{s % 10}"
        axis.plot(h0, data.value[mine], "x", color=colour, label=f"W = {width:g} mm, ζ = {zeta:g}°")
        axis.plot(h0[order], fitted[mine][order], "-", color=colour)
    axis.set(xlabel="$h_0$ [mm]", ylabel="$M/M_0 = \\hat u_f$", title="mass flux: data (x), fit (line)")
