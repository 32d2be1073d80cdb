"""Measured points scaled for a fit: each surface velocity as u_s/ū₀ at ŷ = y/W, each mass flux
as M/M₀, with the channel (W, h₀, ζ) it was measured in (§7, (4.8), (5.8)).
"""

import math
from dataclasses import dataclass

import numpy as np
import pandas as pd

from chuteflow.measured.schemas import ROW_COLUMN, MeasurementFileError, Problem
from chuteflow.physics.material import TABLE1, Material
from chuteflow.physics.walls import NO_SLIP
from chuteflow.steady.channel import Channel


@dataclass(frozen=True)
class Observations:
    """Measured points, scaled: one row per point, with the channel (W, h₀, ζ) it belongs to."""

    channels: tuple[Channel, ...]
    """The distinct measured channels (wall friction unset; used for ε, ū₀ and M₀)."""
    channel: np.ndarray
    """Index into ``channels`` of each point."""
    y_hat: np.ndarray
    """ŷ = y/W of a surface-velocity point; NaN for a mass-flux point."""
    value: np.ndarray
    """Measured u_s/ū₀ or M/M₀."""
    sigma: np.ndarray
    """Scaled uncertainty of each point (ones when the data are unweighted)."""
    weighted: bool
    """Whether the residuals are divided by the measured uncertainties."""

    @property
    def points(self) -> int:
        """Number of points."""
        return len(self.value)

    @property
    def is_flux(self) -> np.ndarray:
        """Which points are mass fluxes."""
        return np.isnan(self.y_hat)


def observations(
    surface_velocity: pd.DataFrame | None = None,
    mass_flux: pd.DataFrame | None = None,
    material: Material = TABLE1,
) -> Observations:
    """The points of validated measurement tables (:func:`chuteflow.measured.misfit.load_measurements`).

    A slope outside (ζ₁, ζ₂) of ``material`` raises :class:`MeasurementFileError` naming the
    file and data row.
    """
    channels: dict[tuple[float, float, float], int] = {}
    made: list[Channel] = []
    rows: list[tuple[int, float, float, float]] = []  # channel, ŷ, value, σ (NaN: none given)
    for table, is_flux in ((surface_velocity, False), (mass_flux, True)):
        if table is None:
            continue
        source = table.attrs.get("source", "measured table")
        for position, row in enumerate(table.to_dict("records"), start=1):
            key = (float(row["W_mm"]), float(row["h0_mm"]), float(row["slope_deg"]))
            if key not in channels:
                try:
                    made.append(Channel.from_mm(*key, NO_SLIP, material))
                except ValueError as error:
                    raise MeasurementFileError(
                        [Problem(source, str(error), row=int(row.get(ROW_COLUMN, position)))]
                    ) from None
                channels[key] = len(made) - 1
            channel = made[channels[key]]
            if is_flux:
                scale = channel.inviscid_mass_flux_kg_s
                rows.append((channels[key], math.nan, row["M_kg_s"] / scale, row.get("M_err_kg_s", math.nan) / scale))
            else:
                scale = channel.uniform_velocity_m_s
                rows.append(
                    (
                        channels[key],
                        row["y_mm"] / row["W_mm"],
                        row["us_m_s"] / scale,
                        row.get("us_err_m_s", math.nan) / scale,
                    )
                )
    if not rows:
        raise ValueError("no measurements: give a surface-velocity and/or a mass-flux file")
    index, y_hat, value, sigma = (np.array(column) for column in zip(*rows))
    weighted = bool(np.all(sigma > 0.0))  # NaN compares False
    return Observations(
        channels=tuple(made),
        channel=index.astype(int),
        y_hat=y_hat,
        value=value,
        sigma=sigma if weighted else np.ones_like(value),
        weighted=weighted,
    )
