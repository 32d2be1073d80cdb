"""Surface velocities generated from a theory, with noise: data for testing the fits, never measurements."""

import numpy as np
import pandas as pd

from chuteflow.measured.fitting import Theory, solution_for
from chuteflow.physics.material import TABLE1, Material
from chuteflow.physics.walls import NO_SLIP, Wall
from chuteflow.steady.channel import Channel
from chuteflow.steady.full_rheology import DEFAULT_RESOLUTION
from chuteflow.steady.theory import DEPTH_AVERAGED


def surface_velocity(
    law: Wall,
    channels_mm: list[tuple[float, float, float]],
    points_per_channel: int,
    noise_m_s: float,
    rng: np.random.Generator,
    material: Material = TABLE1,
    theory: str = DEPTH_AVERAGED,
    resolution: int = DEFAULT_RESOLUTION,
) -> pd.DataFrame:
    """Surface velocities generated from ``theory`` with ``law`` plus Gaussian noise, for tests.

    Not measurements: rows in the ``surface_velocity`` schema for each (W, h₀, ζ) of
    ``channels_mm``, at ``points_per_channel`` evenly spaced y, with noise of standard
    deviation ``noise_m_s`` and that value in ``us_err_m_s``.  ``resolution`` is the mesh level
    of the full theory.
    """
    generating = Theory(theory, resolution)
    rows = []
    for width, thickness, zeta in channels_mm:
        channel = Channel.from_mm(width, thickness, zeta, NO_SLIP, material)
        solution = solution_for(channel.eps, zeta, material, law, generating)
        y = np.linspace(0.0, width, points_per_channel)
        us = channel.uniform_velocity_m_s * solution.surface_velocity(y / width)
        noisy = np.maximum(us + noise_m_s * rng.standard_normal(len(y)), 0.0)
        rows += [
            {"W_mm": width, "h0_mm": thickness, "slope_deg": zeta, "y_mm": yk, "us_m_s": uk, "us_err_m_s": noise_m_s}
            for yk, uk in zip(y, noisy)
        ]
    return pd.DataFrame(rows)
