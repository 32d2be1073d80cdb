"""One chute channel: its width, thickness, slope and walls, the steady solutions of both
theories in it, and the quantities measured in §7 (§4, §5, §7).

The theories are solved in scaled variables, ū = ū₀ û and y = W ŷ (4.16), with ū₀ the steady
uniform velocity (4.8).  A :class:`Channel` fixes W, h₀ (or ε alone), ζ and the wall and turns
the scaled solution into the quantities measured in §7: the mass flux M (5.6)–(5.7), its
inviscid value M₀ (5.8) and the surface velocity u_s (5.9).

Scaled surface velocities û_s = u_s/ū₀ are scaled with ū₀, as on the axes of Figures 10–11.
The table functions return long :class:`pandas.DataFrame` objects whose column names carry
their units (``_mm``, ``_m_s``, ``_kg_s``); unsuffixed columns are dimensionless.
"""

import math
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np

from chuteflow.base.checks import check_aspect_ratio, require_in_range
from chuteflow.physics.bagnold import SURFACE_FACTOR
from chuteflow.physics.material import TABLE1, Material
from chuteflow.physics.walls import NO_SLIP, Wall
from chuteflow.steady.depth_averaged import DepthAveragedSolution, solve_depth_averaged

MM = 1.0e-3
"""One millimetre in metres: the tables and measurement files use millimetres."""


@dataclass(frozen=True)
class Channel:
    """A steady uniform flow of thickness h₀ in a channel of width W inclined at ζ (§4, §5).

    The one channel type of the package: the steady theories solve it
    (:func:`chuteflow.steady.solve.solve`; :attr:`solution` is the depth-averaged one), the
    studies and fits compare and fit it, and the command line builds it.  A *scaled* channel
    (:meth:`scaled`) is known by its aspect ratio ε alone, which is all the scaled problems
    (4.17)–(4.21) and (6.24)–(6.30) need; its dimensional quantities then raise.  The
    depth-averaged solution is computed on first use and cached on the instance.
    """

    width_m: float | None
    """W [m]: the distance between the sidewalls (> 0); ``None`` for a scaled channel."""
    thickness_m: float | None
    """h₀ [m]: the uniform flow thickness (> 0); ``None`` for a scaled channel."""
    slope_deg: float
    """ζ [deg]: the chute inclination, in (ζ₁, ζ₂) of ``material``."""
    wall: Wall = NO_SLIP
    """The sidewalls: no-slip (4.9), Coulomb (4.14)–(4.15), or the rate-strengthening law."""
    material: Material = field(default=TABLE1, repr=False)
    """The granular material and base (Table 1)."""
    name: str = ""
    """A label (the figure or case it belongs to), for tables."""
    aspect_ratio: float | None = field(default=None, repr=False)
    """ε of a scaled channel (:meth:`scaled`); derived from W and h₀ otherwise."""

    def __post_init__(self) -> None:
        if self.width_m is None and self.thickness_m is None:
            if self.aspect_ratio is None:
                raise ValueError("a channel needs width_m and thickness_m, or an aspect ratio eps (Channel.scaled)")
            object.__setattr__(self, "aspect_ratio", check_aspect_ratio(self.aspect_ratio))
        else:
            object.__setattr__(self, "width_m", require_in_range("width_m", self.width_m, 0.0, math.inf))
            object.__setattr__(self, "thickness_m", require_in_range("thickness_m", self.thickness_m, 0.0, math.inf))
            object.__setattr__(self, "aspect_ratio", self.thickness_m / self.width_m)
        object.__setattr__(self, "slope_deg", self.material.check_slope(self.slope_deg))
        if not isinstance(self.wall, Wall):
            raise ValueError(
                f"wall = {self.wall!r} is not a chuteflow.physics.walls.Wall (Wall.of reads the usual forms)"
            )

    @classmethod
    def from_mm(
        cls,
        width_mm: float,
        thickness_mm: float,
        slope_deg: float,
        wall: Wall = NO_SLIP,
        material: Material = TABLE1,
        name: str = "",
    ) -> "Channel":
        """The channel of width W = ``width_mm`` [mm] and thickness h₀ = ``thickness_mm`` [mm]."""
        width = require_in_range("width_mm", width_mm, 0.0, math.inf)
        thickness = require_in_range("thickness_mm", thickness_mm, 0.0, math.inf)
        return cls(width * MM, thickness * MM, slope_deg, wall, material, name)

    @classmethod
    def scaled(
        cls, eps: float, slope_deg: float, wall: Wall = NO_SLIP, material: Material = TABLE1, name: str = ""
    ) -> "Channel":
        """The channel of aspect ratio ε = h₀/W alone (no dimensional quantities)."""
        return cls(None, None, slope_deg, wall, material, name, aspect_ratio=eps)

    @property
    def is_dimensional(self) -> bool:
        """Whether W and h₀ are known (so ū₀, M and u_s in SI units are)."""
        return self.width_m is not None

    def with_wall(self, wall: Wall) -> "Channel":
        """The same channel between other walls."""
        return Channel(
            self.width_m,
            self.thickness_m,
            self.slope_deg,
            wall,
            self.material,
            self.name,
            aspect_ratio=self.aspect_ratio,
        )

    def _dimensional(self) -> None:
        if not self.is_dimensional:
            raise ValueError(f"the scaled channel eps = {self.eps:g} has no width or thickness (give W and h0)")

    @property
    def eps(self) -> float:
        """ε = h₀/W [-], the channel aspect ratio (§4.1)."""
        return self.aspect_ratio

    @property
    def uniform_velocity_m_s(self) -> float:
        """ū₀ = β√(g cos ζ) h₀^{3/2}/(𝓛γ) [m s⁻¹], the inviscid depth-averaged velocity (4.8)."""
        self._dimensional()
        return self.material.uniform_velocity_m_s(self.slope_deg, self.thickness_m)

    @cached_property
    def solution(self) -> DepthAveragedSolution:
        """The scaled depth-averaged solution û(ŷ) of (4.17)–(4.21) at ε, ζ and ζ_w."""
        return solve_depth_averaged(self.eps, self.slope_deg, self.wall, material=self.material)

    def _y_hat(self, y_m) -> np.ndarray:
        """ŷ = y/W (4.16b), after checking that every y lies in [0, W]."""
        y = np.asarray(y_m, dtype=float)
        if not np.all(np.isfinite(y)) or np.any((y < 0.0) | (y > self.width_m)):
            bad = y[~(np.isfinite(y) & (y >= 0.0) & (y <= self.width_m))].ravel()[0]
            raise ValueError(f"y_m = {bad:g} is outside the channel [0, W = {self.width_m:g} m]")
        return y / self.width_m

    def depth_averaged_velocity_m_s(self, y_m) -> np.ndarray:
        """ū(y) = ū₀ û(y/W) [m s⁻¹] at the cross-slope positions ``y_m`` [m] in [0, W] (4.16)."""
        return self.uniform_velocity_m_s * self.solution.depth_averaged_velocity(self._y_hat(y_m))

    def surface_velocity_hat(self, y_hat) -> np.ndarray:
        """û_s(ŷ) = (5/3) û(ŷ) = u_s/ū₀ [-], the scaled surface velocity (5.9) at ŷ in [0, 1]."""
        return self.solution.surface_velocity(y_hat)

    def surface_velocity_m_s(self, y_m) -> np.ndarray:
        """u_s(y) = ū(y) f(1) = (5/3) ū(y) [m s⁻¹], the surface velocity (5.9) at ``y_m`` [m]."""
        return SURFACE_FACTOR * self.depth_averaged_velocity_m_s(y_m)

    @property
    def inviscid_surface_velocity_m_s(self) -> float:
        """(5/3) ū₀ [m s⁻¹]: the surface velocity (5.9) of the inviscid solution û ≡ 1."""
        return SURFACE_FACTOR * self.uniform_velocity_m_s

    @property
    def mean_velocity_m_s(self) -> float:
        """u_f = ū₀ û_f [m s⁻¹], the width- and depth-averaged velocity (5.5)."""
        return self.uniform_velocity_m_s * self.solution.u_f

    @property
    def volume_flux_m3_s(self) -> float:
        """Q = h₀ W u_f = h₀ W ū₀ û_f [m³ s⁻¹], the volume flux (5.6)."""
        return self.volume_flux_of(self.solution.u_f)

    @property
    def mass_flux_kg_s(self) -> float:
        """M = ρ*Φ Q [kg s⁻¹], the mass flux (5.7)."""
        return self.mass_flux_of(self.solution.u_f)

    def volume_flux_of(self, u_f: float) -> float:
        """Q = h₀ W ū₀ û_f [m³ s⁻¹] (5.6) of a scaled mean velocity ``u_f`` of either theory."""
        self._dimensional()
        return self.thickness_m * self.width_m * self.uniform_velocity_m_s * u_f

    def mass_flux_of(self, u_f: float) -> float:
        """M = ρ*Φ h₀ W ū₀ û_f [kg s⁻¹] (5.7) of a scaled mean velocity ``u_f`` of either theory."""
        return self.material.bulk_density_kg_m3 * self.volume_flux_of(u_f)

    @property
    def inviscid_mass_flux_kg_s(self) -> float:
        """M₀ = ρ*Φ W β√(g cos ζ) h₀^{5/2}/(𝓛γ) [kg s⁻¹], the inviscid mass flux (5.8).

        Evaluated from the closed form of (5.8), not from ū₀, so that M₀ = ρ*Φ h₀ W ū₀ is a
        check of (4.8); M/M₀ = û_f.
        """
        self._dimensional()
        m = self.material
        return (
            m.grain_density_kg_m3
            * m.solid_fraction
            * self.width_m
            * m.beta
            * math.sqrt(m.g_normal(self.slope_deg))
            * self.thickness_m**2.5
            / (m.length_scale_m * m.gamma(self.slope_deg))
        )
