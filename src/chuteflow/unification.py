"""The paper's open question (end of §7): one wall law for both theories? (work towards Figure X5).

For the channels of Figures 10 and 11 this module compares the surface velocity û_s(ŷ) of
the depth-averaged theory with the Bagnold reconstruction, (5/3) û(ŷ) (5.9), with that of the
full rheology, û(ŷ, 1) (6.24)–(6.30), each with its own wall law, and fits one law used by
both to make them agree in least squares over both channels.

The discrepancy is the RMS over both channels and the ŷ grid of û_s,DA − û_s,full.  It vanishes
trivially for frictionless walls, where both theories give the inviscid û_s = 5/3, so a fit
of an unconstrained common law is pulled to zero friction; :func:`fit_common_law` therefore
takes a lower bound on the static angle, and its result must be read against that bound.
"""

import math

import numpy as np

from chuteflow.bagnold import SURFACE_FACTOR
from chuteflow.depth_averaged import solve_depth_averaged
from chuteflow.full_rheology import solve_full_rheology
from chuteflow.wall_friction import WallLaw

CHANNELS = {"fig10": (100.0, 4.55, 26.0), "fig11": (15.0, 3.01, 28.0)}
"""W [mm], h₀ [mm], ζ [deg] of the channels of Figures 10 and 11."""

Y_HAT = np.linspace(0.0, 0.5, 26)
"""The half-channel grid on which the profiles are compared (both are symmetric)."""


def surface_velocities(law: WallLaw, channel: str, *, full: bool, resolution: int = 8) -> np.ndarray:
    """û_s on :data:`Y_HAT` of one channel: (5/3)û (5.9) or, with ``full``, û(ŷ, 1) of (6.24)."""
    width, thickness, zeta = CHANNELS[channel]
    eps = thickness / width
    if full:
        return solve_full_rheology(eps, zeta, wall_law=law, resolution=resolution).velocity(Y_HAT, 1.0)
    return SURFACE_FACTOR * solve_depth_averaged(eps, zeta, wall_law=law).velocity(Y_HAT)


def discrepancy(depth_averaged: WallLaw, full: WallLaw, *, resolution: int = 8) -> np.ndarray:
    """û_s,DA − û_s,full on :data:`Y_HAT` of both channels, concatenated."""
    return np.concatenate([
        surface_velocities(depth_averaged, name, full=False)
        - surface_velocities(full, name, full=True, resolution=resolution)
        for name in CHANNELS
    ])


def rms(values: np.ndarray) -> float:
    """The root mean square of ``values``."""
    return float(np.sqrt(np.mean(np.square(values))))


def fit_wall(model: str, *, full: WallLaw | None = None, min_static_deg: float = 0.0,
             resolution: int = 8, start: WallLaw | None = None) -> tuple[WallLaw, float, int]:
    """The wall (``model`` ``"constant"`` or ``"law"``) that minimises the discrepancy.

    With ``full=None`` the same wall is used by both theories (a common law; ζ_w1 ≥
    ``min_static_deg``, see the module docstring); otherwise the full rheology keeps the wall
    ``full`` and only the depth-averaged wall is fitted.  ``start`` is the initial wall
    (default ζ_w1 = max(3°, bound), ζ_w2 = ζ_w1 + 5°, scale 0.3).  Returns the wall, the RMS
    discrepancy and the number of evaluations.
    """
    from scipy.optimize import least_squares

    fixed = None if full is None else np.concatenate(
        [surface_velocities(full, name, full=True, resolution=resolution) for name in CHANNELS])

    def law_of(x):
        if model == "constant":
            return WallLaw.constant(x[0])
        return WallLaw.from_fit_parameters(*x)

    def residuals(x):
        law = law_of(x)
        if fixed is None:
            return discrepancy(law, law, resolution=resolution)
        return np.concatenate([surface_velocities(law, name, full=False) for name in CHANNELS]) - fixed

    start = start or WallLaw(max(min_static_deg, 3.0), max(min_static_deg, 3.0) + 5.0, 0.3)
    if model == "constant":
        x0, bounds = [start.static_deg], ([min_static_deg], [60.0])
    else:
        x0 = [start.static_deg, start.dynamic_deg - start.static_deg, math.log(start.scale)]
        bounds = ([min_static_deg, 0.0, math.log(1e-3)], [60.0, 60.0, math.log(1e3)])
    result = least_squares(residuals, x0, bounds=bounds, diff_step=1e-4)
    return law_of(result.x), rms(result.fun), int(result.nfev)
