"""Reconstruction of the cross-section velocity from the depth-averaged solution (§5).

Velocities are scaled with ū₀ (4.8), ŷ = y/W and ẑ = z/h₀ (4.16), as in Figure 5.
Dimensional fluxes (5.6)–(5.8) live in :mod:`chuteflow.physics.channel`.
"""

import numpy as np

from chuteflow.base.checks import require_within
from chuteflow.steady.depth_averaged import DepthAveragedSolution

SURFACE_FACTOR = 5.0 / 3.0
"""f(1) = 5/3: the surface velocity is 5/3 of the depth-averaged one (5.9)."""


def bagnold_shape(z_hat) -> np.ndarray:
    """f(ẑ) = (5/3)(1 − (1 − ẑ)^{3/2}), the Bagnold shape (5.3), with ∫₀¹ f dẑ = 1 (5.2)."""
    z = require_within("z_hat", z_hat, 0.0, 1.0)
    return SURFACE_FACTOR * (1.0 - (1.0 - z) ** 1.5)


def reconstructed_velocity(solution: DepthAveragedSolution, y_hat, z_hat) -> np.ndarray:
    """û(ŷ, ẑ) = û(ŷ) f(ẑ) (5.1) on the grid ``y_hat`` × ``z_hat`` (shape (len z, len y))."""
    u = solution.velocity(np.asarray(y_hat, dtype=float))
    return bagnold_shape(np.asarray(z_hat, dtype=float))[:, None] * u[None, :]


def width_averaged_velocity(solution: DepthAveragedSolution, z_hat) -> np.ndarray:
    """û_w(ẑ) = f(ẑ) ∫₀¹ û dŷ = û_f f(ẑ), the width average (5.4)."""
    return solution.u_f * bagnold_shape(z_hat)


def surface_velocity(solution: DepthAveragedSolution, y_hat) -> np.ndarray:
    """û_s(ŷ) = f(1) û(ŷ) = (5/3) û(ŷ), the surface velocity (5.9)."""
    return SURFACE_FACTOR * solution.velocity(y_hat)
