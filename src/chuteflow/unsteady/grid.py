"""The structured grid of cell centres and the conserved state q = (h, hū, hv̄) on it.

The state is one array of shape (3, ny, nx): thickness h [m] and the momenta per unit
area and density hū, hv̄ [m² s⁻¹] of the mass and momentum balances (3.7)–(3.9).  A
one-dimensional run has ny = 1 and v̄ ≡ 0.
"""

import math
import os
from dataclasses import dataclass

import numpy as np

from chuteflow.unsteady.scenario import Domain, Initial

WORKING_ARRAYS = 60
"""Arrays of the padded grid's size the time step holds at its peak (state, stages, ghost-padded
fields, reconstruction and flux temporaries), rounded up from the measured peak resident memory
of the realistic-scale benchmark (``benchmarks/bench_realistic_chute.py``)."""

UNCHECKED_BYTES = 2**24
"""A grid whose arrays need less memory than this (16 MiB: 1-D grids of up to about 35 000 cells,
2-D grids up to about 180 × 180) is not checked against the available memory
(:meth:`Grid.check_memory`).  Reading ``/proc/meminfo`` took 0.09–0.19 ms in a fresh process,
about a twelfth of the whole ``simulate()`` of the peers' 200-cell dam break (2026-12-25,
``machine_unit_s`` 1.3–1.9)."""

DRY_THICKNESS_M = 1e-10
"""Below this thickness a cell is dry: its velocity is zero."""


@dataclass(frozen=True)
class Grid:
    """Cells of size dx × dy covering the domain; in one dimension dy = 1 m (per unit width)."""

    nx: int
    ny: int
    dx: float
    dy: float
    two_dimensional: bool

    @classmethod
    def of(cls, domain: Domain) -> "Grid":
        """The grid of ``domain``."""
        two_d = domain.two_dimensional
        return cls(
            nx=domain.cells_x,
            ny=domain.cells_y,
            dx=domain.length_m / domain.cells_x,
            dy=domain.width_m / domain.cells_y if two_d else 1.0,
            two_dimensional=two_d,
        )

    @property
    def working_bytes(self) -> int:
        """The memory a time step needs: :data:`WORKING_ARRAYS` float64 arrays of the padded grid."""
        from chuteflow.unsteady.kernels import GHOSTS  # the solver's caller has loaded it; a grid alone does not

        padding = 2 * GHOSTS
        rows = self.ny + padding if self.two_dimensional else 1
        return WORKING_ARRAYS * 8 * rows * (self.nx + padding)

    def check_memory(self) -> None:
        """Refuse, before anything is allocated, a grid whose arrays would not fit in the available memory
        (a grid that needs less than :data:`UNCHECKED_BYTES` is run without reading the available memory).
        """
        needed = self.working_bytes
        if needed < UNCHECKED_BYTES:
            return
        available = available_memory_bytes()
        if available is not None and needed > available:
            size = f"{self.nx} × {self.ny}" if self.two_dimensional else f"{self.nx}"
            raise ValueError(
                f"scenario key domain: {size} cells need about {_bytes(needed)} of memory, "
                f"but {_bytes(available)} is available"
            )

    @property
    def x(self) -> np.ndarray:
        """Cell-centre x [m]."""
        return (np.arange(self.nx) + 0.5) * self.dx

    @property
    def y(self) -> np.ndarray:
        """Cell-centre y [m] (two dimensions)."""
        return (np.arange(self.ny) + 0.5) * self.dy

    @property
    def cell_area(self) -> float:
        """Dx dy [m²] (dx [m] per metre of width in one dimension)."""
        return self.dx * self.dy


def available_memory_bytes() -> int | None:
    """MemAvailable of /proc/meminfo (Linux), else the free physical pages, else ``None``."""
    try:
        with open("/proc/meminfo") as meminfo:
            for line in meminfo:
                if line.startswith("MemAvailable:"):
                    return int(line.split()[1]) * 1024
    except OSError:
        pass
    try:
        return os.sysconf("SC_AVPHYS_PAGES") * os.sysconf("SC_PAGE_SIZE")
    except (ValueError, OSError, AttributeError):
        return None


def _bytes(count: float) -> str:
    power = min(int(math.log10(max(count, 1.0)) // 3), 4)
    return f"{count / 1000.0**power:.3g} {('B', 'kB', 'MB', 'GB', 'TB')[power]}"


def velocities(q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(ū, v̄) = (hū/h, hv̄/h), zero in dry cells."""
    inverse = inverse_thickness(q[0])
    return q[1] * inverse, q[2] * inverse


def inverse_thickness(h: np.ndarray) -> np.ndarray:
    """1/h in wet cells, 0 in dry ones."""
    return (h > DRY_THICKNESS_M) / np.maximum(h, DRY_THICKNESS_M)


def initial_state(grid: Grid, initial: Initial) -> np.ndarray:
    """Q at t = 0 for the ``initial`` section of the scenario.

    Filled in place with few numpy calls: on small grids each call, not the arithmetic, is the
    cost (a run's set-up is its first work after the imports, with cold caches).
    """
    q = np.zeros((3, grid.ny, grid.nx))
    h, hu = q[0], q[1]
    x = grid.x
    if initial.kind == "uniform":
        h[:] = initial.thickness_m
        u = initial.velocity_m_s
        if initial.wavelength_m is not None:
            phase = 2.0 * math.pi * x / initial.wavelength_m
            h *= 1.0 + initial.amplitude * np.sin(phase)
            u = u + initial.velocity_amplitude_m_s * np.sin(phase + math.radians(initial.velocity_phase_deg))
        hu[:] = h * u
    elif initial.kind == "dam_break":
        h[:, x < initial.dam_position_m] = initial.thickness_m
    else:
        x0, x1 = initial.box_x_m
        inside = (x >= x0) & (x <= x1)
        if initial.box_y_m is not None:
            y0, y1 = initial.box_y_m
            y = grid.y[:, None]
            inside = inside & (y >= y0) & (y <= y1)
        h[:] = np.where(inside, initial.thickness_m, 0.0)
    return q
