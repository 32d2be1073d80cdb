r"""The time loop: a Strang splitting of the sources around an SSP Runge–Kutta step of flux and viscous stress.

One step of size Δt is

.. math:: q^{n+1} = S_{\Delta t/2}\,H_{\Delta t}\,S_{\Delta t/2}\,q^n,

S_τ the second-order (implicit-midpoint) gravity-and-friction step of
:mod:`chuteflow.unsteady.sources`, and H_Δt a strong-stability-preserving Runge–Kutta step
for ∂_t q = R(q), R the flux divergence of :mod:`chuteflow.unsteady.flux` plus the viscous rate
of :mod:`chuteflow.unsteady.viscous`.  By default (``time_stepping: ssp_rk43``) it is the
four-stage, third-order method of Kraaijevanger (1991) (:data:`.kernels.SSP_RK43`), four
forward-Euler steps of Δt/2:

.. math::

    q^{(1)} = q + \tfrac{\Delta t}{2} R(q),\quad
    q^{(2)} = q^{(1)} + \tfrac{\Delta t}{2} R(q^{(1)}),\quad
    q^{(3)} = \tfrac23 q + \tfrac13\big(q^{(2)} + \tfrac{\Delta t}{2} R(q^{(2)})\big),\quad
    H_{\Delta t} q = q^{(3)} + \tfrac{\Delta t}{2} R(q^{(3)}).

Its SSP coefficient is 2 (:func:`.kernels.ssp_coefficient`): it takes twice the step of the
three-stage SSP-RK3 of Shu & Osher (1988) (``ssp_rk3``) at the same Courant number of each
stage, so 2/3 of its stages per unit time.  ``ssp_rk2`` is Heun's two-stage, second-order
method, with SSP-RK3's step and 2/3 of its cost.  Measured on the peer problems of
``benchmarks/bench_peers.py`` (2026-12-24): on the roll waves (single runs of the peers'
``chuteflow_run.py``) SSP-RK(4,3)'s distance from a 4000-cell SSP-RK3 run is 1.9×, 1.1×,
0.76× and 0.93× SSP-RK3's on 250, 500, 1000 and 2000 cells, for 0.43–0.76 of its CPU (on 2000
cells, 0.25 mm, the viscous limit binds); on the
1-D dam break (interleaved runs) its L1 error is 1.04–1.15 times SSP-RK3's on 200–3200 cells,
for 0.60 of the CPU on 3200 cells.  Heun's method is the most accurate of the
three on the dam break (0.85–0.96 of SSP-RK3's error), but it amplifies smooth waves (its
stability region misses the imaginary axis): on 250- and 2000-cell roll waves its distance
from the reference is 41 and 48 times SSP-RK3's.  Larger SSP coefficients at second order (SSP-RK(3,2),
SSP-RK(4,2)) lost more in dam-break error than they saved in steps.

Strang splitting is second order in time when each part is (Strang 1968), so the sources
(friction, gravity) are now coupled to the flux at second order; the earlier scheme closed
each SSP-RK2 stage with a first-order source update, and on the roll-wave benchmark half
of its error came from that (see ``benchmarks/bench_peers.py``).  The last operation is
the source step, which stops a cell exactly when friction holds it and never reverses a
velocity.  A state with R(q) = 0 and S_τ(q) = q (a steady uniform flow) is a fixed point
for every Δt.  Each RK stage is a convex combination of forward-Euler steps, so positivity
of h carries over from the single stage; the sources conserve h, so mass changes only
through the boundary fluxes (none in periodic and closed runs: there it is conserved to
round-off).

Time step
    Δt = min(C cfl/r, 1/(r/C + 1/Δt_ν)), r = a_x/Δx + a_y/Δy, a_x and a_y bounds of the
    one-sided speeds of the reconstructed face states from the cells around each face
    (:func:`.kernels.time_step_rates`), Δt_ν the viscous limit of
    :mod:`chuteflow.unsteady.viscous` and C the SSP coefficient of the step (2 for
    SSP-RK(4,3), 1 for the others).  So ``cfl`` is the Courant number of each forward-Euler
    stage, of Δt/C, and its positivity bound 0.4 holds for every ``time_stepping``; each
    stage's Courant number plus Δt/Δt_ν is at most 1; Δt is capped by the next output time.
    The viscous limit is not stretched by C.  Where it binds (cells finer than about 0.7 mm),
    a longer step moves the Strang-split steady state next to a no-slip wall away from (4.17):
    on the 0.16 mm cells of the relaxation test, the wall cell's ū was 1.2e-3 ū₀ off with the
    stretched limit, against 8.9e-4 without it and 7.6e-4 with SSP-RK3.  In two-dimensional
    viscous runs, a step for which the column operator allows a Δt more than
    ``kernels.AUTO_GAIN`` times the explicit one is instead W_{Δt/2} H_Δt W_{Δt/2}, W the column operator of
    :mod:`chuteflow.unsteady.viscous` (gravity, friction, the cross-channel stress and the wall
    traction, implicit), and Δt_ν is then the limit of the stress H keeps explicit
    (``viscous_stepping`` of the scenario: ``auto``, ``explicit`` or ``implicit``).
    If a stage produces h < 0, a non-finite value, or speeds for which its forward-Euler step
    breaks the Courant condition (Courant number ≥ 1), the step is retried with half the Δt; after
    :data:`MAX_RETRIES` halvings the run stops with :class:`SolverFailure`, naming the
    time, step and cell.
"""

import math
import time
from collections.abc import Callable, Iterator, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from chuteflow.unsteady import kernels, viscous
from chuteflow.unsteady.boundaries import Boundaries, inflow_face, pad
from chuteflow.unsteady.flux import flux_divergence
from chuteflow.unsteady.grid import Grid, initial_state
from chuteflow.unsteady.scenario import (
    TIME_STEPPING,
    VISCOUS_STEPPING,
    Scenario,
    load_scenario,
    scenario_from_mapping,
)
from chuteflow.unsteady.sources import Sources
from chuteflow.unsteady.wall_traction import WallTraction

if TYPE_CHECKING:
    import xarray as xr

MAX_RETRIES = kernels.MAX_RETRIES
"""Δt halvings before a step is given up."""

NEGATIVE_ROUNDOFF = kernels.NEGATIVE_ROUNDOFF
"""h above −NEGATIVE_ROUNDOFF·max h is taken as round-off and set to 0."""


TABLEAUX = {name: getattr(kernels, name.upper()) for name in TIME_STEPPING}
"""The Runge–Kutta step of each ``time_stepping`` of :data:`.scenario.TIME_STEPPING`: the tableau
of :mod:`.kernels` of that name (``ssp_rk3``: :data:`.kernels.SSP_RK3`), so the names have one home."""


VISCOUS_CODES = {name: getattr(kernels, f"VISCOUS_{name.upper()}") for name in VISCOUS_STEPPING}
"""The kernels' code of each ``viscous_stepping`` of :data:`.scenario.VISCOUS_STEPPING`."""


class SolverFailure(RuntimeError):
    """The solver produced NaN or negative thickness it could not recover from."""


@dataclass(frozen=True)
class Model:
    """Everything a time step needs, built from a scenario by :meth:`of`."""

    grid: Grid
    boundaries: Boundaries
    sources: Sources
    nu: float
    walls: WallTraction
    """The sidewall traction (frictionless also in one dimension)."""
    cfl: float
    tableau: np.ndarray
    """The Runge–Kutta step of H_Δt (:data:`TABLEAUX`)."""
    viscous_stepping: int
    """``kernels.VISCOUS_AUTO``, ``VISCOUS_EXPLICIT`` or ``VISCOUS_IMPLICIT``: when the steps take the
    column operator W (:data:`VISCOUS_CODES`)."""

    @classmethod
    def of(cls, scenario: Scenario) -> "Model":
        """The model of ``scenario``."""
        material = scenario.material
        zeta = math.radians(scenario.slope_deg)
        g = material.gravity_m_s2
        g_normal = material.g_normal(scenario.slope_deg)
        domain = scenario.domain
        grid = Grid.of(domain)
        inflow_flux = 0.0  # q = M/(ρW) [m² s⁻¹]; W = 1 m in one dimension
        if domain.x_boundary == "inflow":
            inflow_flux = domain.inflow_mass_flux_kg_s / (material.bulk_density_kg_m3 * grid.dy * grid.ny)
        boundaries = Boundaries(
            domain.x_boundary,
            grid.two_dimensional,
            g_normal,
            inflow_flux,
            domain.inflow_thickness_m or 0.0,
            domain.inflow_amplitude,
            domain.inflow_period_s or math.inf,
        )
        walls = WallTraction.of(domain.walls, material, scenario.slope_deg, grid.dy, scenario.viscous)
        if scenario.coulomb_deg is None:
            mu1, mu2 = material.mu1, material.mu2
            speed_scale = material.beta * math.sqrt(g_normal) / material.length_scale_m
        else:
            mu1 = mu2 = math.tan(math.radians(scenario.coulomb_deg))
            speed_scale = 0.0
        sources = Sources(
            g_normal=g_normal,
            g_along=g * math.sin(zeta),
            mu1=mu1,
            mu2=mu2,
            speed_scale=speed_scale,
            wall_mu_g_over_2dy=walls.inviscid,
        )
        return cls(
            grid,
            boundaries,
            sources,
            scenario.viscosity,
            walls,
            scenario.cfl,
            TABLEAUX[scenario.time_stepping],
            VISCOUS_CODES[scenario.viscous_stepping],
        )

    def rate(self, q: np.ndarray, t: float) -> "Rate":
        """R(q) at time t, with the face speeds and the boundary fluxes (:class:`Rate`)."""
        grid = self.grid
        h, u, v = pad(q, self.boundaries, t)
        dq, speed_x, speed_y, boundary_flux = flux_divergence(
            h, u, v, grid.dx, grid.dy, grid.two_dimensional, self.boundaries.g_normal
        )
        if self.boundaries.x_boundary == "inflow":
            inflow_face(h, u, grid.dx, dq, boundary_flux, self.boundaries)
        left, right = boundary_flux[0]
        if self.nu:
            viscous.add_viscous_rate(
                dq,
                h,
                u,
                v,
                self.nu,
                grid.dx,
                grid.dy,
                grid.two_dimensional,
                self.walls.kind,
                self.walls.law,
                self.viscous_stepping == kernels.VISCOUS_IMPLICIT,
            )
        return Rate(dq, speed_x, speed_y, float((left.sum() - right.sum()) * grid.dy))

    @property
    def params(self) -> np.ndarray:
        """The numbers of :func:`.kernels.integrate`, in the order of its ``params`` indices."""
        sources, bounds, grid = self.sources, self.boundaries, self.grid
        return np.array(
            [
                sources.g_normal,
                sources.g_along,
                sources.mu1,
                sources.mu2,
                sources.speed_scale,
                sources.wall_mu_g_over_2dy,
                grid.dx,
                grid.dy,
                self.nu,
                self.cfl,
                bounds.inflow_flux,
                bounds.inflow_amplitude,
                bounds.inflow_period,
                bounds.inflow_thickness,
                float(self.viscous_stepping),
                *self.walls.law,
            ]
        )

    def integrate(
        self, q: np.ndarray, t: float, target: float, max_steps: int, step_number: int, threads: int = 1
    ) -> "Advance":
        """Advance q in place from t towards ``target`` by at most ``max_steps`` steps (:func:`.kernels.integrate`).

        The time step is that of the module docstring (each forward-Euler stage at most at the
        Courant number ``cfl``, with its Courant number + Δt/Δt_ν ≤ 1), capped at the target.
        ``threads`` (:func:`check_threads`) share each sweep; the result is the same to the bit.
        Raises :class:`SolverFailure` naming the step, time and cell if a step fails
        :data:`MAX_RETRIES` halvings.
        """
        bounds = self.boundaries
        work = np.empty_like(q)
        history = np.zeros(kernels.COLUMN_ITERATIONS + 1)
        outcome, reached, steps, inflow, dt = kernels.integrate(
            q,
            t,
            target,
            max_steps,
            bounds.kind,
            self.walls.kind,
            self.grid.two_dimensional,
            bool(bounds.inflow_supercritical),
            self.params,
            self.tableau,
            work,
            history,
            threads,
        )
        if outcome != kernels.STEP_OK:
            if outcome == kernels.STEP_COURANT:
                problem = "Courant condition broken in a stage"
            elif outcome == kernels.STEP_COLUMN:
                residuals = ", ".join(f"{r:.3g}" for r in history)
                problem = f"the implicit column solve did not converge (max |residual| by iteration: {residuals})"
                if (bad := _bad_cell(q, self.grid)) is not None:
                    problem += f", from a {bad}"
            else:
                problem = _bad_cell(work, self.grid)
            raise SolverFailure(
                f"step {step_number + steps} at t = {reached:.6g} s: {problem} after {MAX_RETRIES} halvings of the "
                f"time step (last dt = {dt:.3g} s)"
            )
        return Advance(reached, steps, inflow, dt)


@dataclass(frozen=True)
class Advance:
    """What :meth:`Model.integrate` did."""

    t: float
    steps: int
    net_inflow: float
    """Volume through the x-boundaries [m³, or m² per metre of width]."""
    last_dt: float


@dataclass(frozen=True)
class Rate:
    """R(q) and what the time loop needs from the same flux evaluation."""

    dq: np.ndarray
    """∂q/∂t of the flux divergence and the viscous stress on the interior cells."""
    speed_x: float
    """Largest one-sided speed on the x-faces [m s⁻¹]."""
    speed_y: float
    """Largest one-sided speed on the y-faces [m s⁻¹] (0 in one dimension)."""
    net_inflow: float
    """Volume flux in through the x-boundaries [m³ s⁻¹, or m² s⁻¹ per metre of width]."""


def _bad_cell(q: np.ndarray, grid: Grid) -> str | None:
    """Where q is non-finite or h is negative beyond round-off, or ``None``."""
    finite = np.isfinite(q).all(axis=0)
    scale = float(np.max(q[0], where=finite, initial=0.0))
    bad = ~finite | (q[0] < -NEGATIVE_ROUNDOFF * scale)
    if not bad.any():
        return None
    j, i = np.argwhere(bad)[0]
    where = f"x = {grid.x[i]:.6g} m" + (f", y = {grid.y[j]:.6g} m" if grid.two_dimensional else "")
    kind = "non-finite value" if not np.isfinite(q[:, j, i]).all() else f"h = {q[0, j, i]:.3g} m"
    return f"{kind} at {where}"


@dataclass
class Frame:
    """The state at one output time."""

    t: float
    q: np.ndarray
    """(h, hū, hv̄), shape (3, ny, nx)."""
    steps: int
    """Steps taken since t = 0."""
    net_inflow: float
    """Cumulative volume in through the x-boundaries since t = 0."""


@dataclass
class Run:
    """Frames of a finished run and its statistics."""

    times: np.ndarray
    frames: np.ndarray
    """q at each output time, shape (frames, 3, ny, nx)."""
    net_inflow: np.ndarray
    """Cumulative volume in through the x-boundaries at each output time."""
    steps: np.ndarray
    """Steps taken since t = 0 at each output time."""
    seconds: float
    grid: Grid


def output_times(scenario: Scenario) -> np.ndarray:
    """0, Δ, 2Δ, … up to and including ``end_time_s``."""
    count = int(math.floor(scenario.end_time_s / scenario.output_interval_s * (1.0 + 1e-12)))
    times = scenario.output_interval_s * np.arange(count + 1)
    if scenario.end_time_s - times[-1] > 1e-9 * scenario.end_time_s:
        times = np.append(times, scenario.end_time_s)
    return times


ProgressCallback = Callable[[float, int, float], None]


STEPS_PER_CALL = 200
"""Steps the compiled loop takes between two calls of the progress callback."""


def check_threads(threads) -> None:
    """Raise ``ValueError`` unless ``threads`` is an integer from 1 to numba's ``NUMBA_NUM_THREADS``
    (the machine's cores unless that environment variable sets fewer or more).
    """
    from numba import config

    if (
        isinstance(threads, bool)
        or not isinstance(threads, int | np.integer)
        or not 1 <= threads <= config.NUMBA_NUM_THREADS
    ):
        raise ValueError(
            f"threads: {threads!r} is not an integer from 1 to {config.NUMBA_NUM_THREADS} "
            "(numba's NUMBA_NUM_THREADS, the cores of this machine unless set)"
        )


class Stopped(Exception):  # noqa: N818 (not an error: the run was asked to stop)
    """The run was asked to stop (``should_stop``) between two calls of the compiled loop."""

    def __init__(self, t: float):
        super().__init__(f"stopped at t = {t:.6g} s")
        self.t = t


def frames(
    scenario: Scenario,
    progress: ProgressCallback | None = None,
    start: Frame | None = None,
    should_stop: Callable[[], bool] | None = None,
    threads: int = 1,
) -> Iterator[Frame]:
    """The frames of ``scenario`` as they are computed: t = 0 first, or, from ``start`` (a frame of
    an earlier run of the same scenario), the frames after it.

    ``progress(t, steps, dt)`` is called every :data:`STEPS_PER_CALL` steps and at each frame;
    ``should_stop()`` is asked as often, and raises :class:`Stopped` when true.  ``threads``
    is the number of threads of the compiled loop (:func:`check_threads`).
    """
    check_threads(threads)
    model = Model.of(scenario)
    grid = model.grid
    grid.check_memory()
    times = output_times(scenario)
    if start is None:
        q = initial_state(grid, scenario.initial)
        if not np.any(q[0] > 0.0) and scenario.domain.x_boundary != "inflow":
            raise ValueError("scenario key initial: the initial state has no material in any cell")
        t, steps, total_inflow = 0.0, 0, 0.0
        yield Frame(t, q.copy(), steps, total_inflow)
    else:
        q, t, steps, total_inflow = start.q.copy(), start.t, start.steps, start.net_inflow
    for target in times[times > t * (1.0 + 1e-12)]:
        while target - t > 1e-12 * target:
            result = model.integrate(q, t, target, STEPS_PER_CALL, steps, threads)
            t, steps = result.t, steps + result.steps
            total_inflow += result.net_inflow
            if progress is not None:
                progress(t, steps, result.last_dt)
            if should_stop is not None and should_stop():
                raise Stopped(t)
        yield Frame(t, q.copy(), steps, total_inflow)


def simulate(
    scenario: Scenario | Mapping | str | Path, progress: ProgressCallback | None = None, threads: int = 1
) -> "xr.Dataset":
    """Run ``scenario`` (a :class:`Scenario`, a mapping in its schema or the path of a YAML file)
    and return its frames as an ``xarray.Dataset`` (:func:`.output.to_dataset`).

    ``threads`` share the rows and columns of each sweep of a two-dimensional run (1 to
    numba's ``NUMBA_NUM_THREADS``); the frames do not depend on it.
    """
    from chuteflow.unsteady.output import to_dataset

    if isinstance(scenario, str | Path):
        scenario = load_scenario(scenario)
    elif not isinstance(scenario, Scenario):
        scenario = scenario_from_mapping(scenario)
    return to_dataset(run(scenario, progress, threads), scenario)


def run(scenario: Scenario, progress: ProgressCallback | None = None, threads: int = 1) -> Run:
    """Integrate ``scenario`` to its end time, keeping every frame (:func:`frames`)."""
    clock = time.perf_counter()
    kept = list(frames(scenario, progress, threads=threads))
    return Run(
        np.array([f.t for f in kept]),
        np.array([f.q for f in kept]),
        np.array([f.net_inflow for f in kept]),
        np.array([f.steps for f in kept]),
        time.perf_counter() - clock,
        Grid.of(scenario.domain),
    )


WARM_UP = {
    "slope_deg": 26.0,
    "basal_friction": {"coulomb_deg": 20.0},
    "viscous": False,
    "domain": {"length_m": 0.08, "cells_x": 8, "x_boundary": "closed"},
    "initial": {"kind": "dam_break", "thickness_m": 0.01, "dam_position_m": 0.04},
    "end_time_s": 1e-3,
    "output_interval_s": 1e-3,
}
"""A run of one step (two frames), a 1-D dam break on 8 cells, which :func:`warm_up` makes once."""


def warm_up() -> None:
    """Run :data:`WARM_UP` through :func:`simulate` once, so that the first run of a process costs
    what the others do: the set-up that numpy, xarray and Python leave to a first call (xarray,
    for one, looks for its optional array libraries, such as dask, when it builds its first
    Dataset) otherwise falls on it.  At 200 cells of the peers' dam break the first
    :func:`simulate` of a process took 2.5–2.9 ms against 1.6–2.2 ms for the second, and after
    this run 1.6–2.2 ms against 1.4–2.0 (2026-12-25, four processes each); the run itself costs
    about 2 ms of the start-up.
    """
    simulate(WARM_UP)
