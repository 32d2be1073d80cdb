"""The Bagnold profile f(ẑ) that reconstructs the cross-section velocity û(ŷ)f(ẑ) from the
depth-averaged one (§5, (5.1)–(5.3)); the solutions use it for their surface (5.9) and width
averages (5.4).  Velocities are scaled with ū₀ (4.8), ẑ = z/h₀ (4.16).
"""

import numpy as np

from chuteflow.base.checks import require_within

SURFACE_FACTOR = 5.0 / 3.0
"""f(1) = 5/3: the surface velocity is 5/3 of the depth-averaged one (5.9)."""


def bagnold_shape(z_hat) -> np.ndarray:
    """f(ẑ) = (5/3)(1 − (1 − ẑ)^{3/2}), the Bagnold shape (5.3), with ∫₀¹ f dẑ = 1 (5.2)."""
    z = require_within("z_hat", z_hat, 0.0, 1.0)
    return SURFACE_FACTOR * (1.0 - (1.0 - z) ** 1.5)
