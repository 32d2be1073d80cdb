r"""The time loop: a Strang splitting of the sources around an SSP-RK3 step of flux and viscous stress.

One step of size Δt is

.. math:: q^{n+1} = S_{\Delta t/2}\,H_{\Delta t}\,S_{\Delta t/2}\,q^n,

S_τ the second-order (implicit-midpoint) gravity-and-friction step of
:mod:`chuteflow.unsteady.sources`, and H_Δt the three-stage, third-order
strong-stability-preserving Runge–Kutta method of Shu & Osher (1988) for
∂_t q = R(q), R the flux divergence of :mod:`chuteflow.unsteady.flux` plus the viscous rate
of :mod:`chuteflow.unsteady.viscous`:

.. math::

    q^{(1)} = q + \Delta t R(q),\quad
    q^{(2)} = \tfrac34 q + \tfrac14\big(q^{(1)} + \Delta t R(q^{(1)})\big),\quad
    H_{\Delta t} q = \tfrac13 q + \tfrac23\big(q^{(2)} + \Delta t R(q^{(2)})\big).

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
    Δt = cfl / (a_x/Δx + a_y/Δy), a_x, a_y bounds of the one-sided speeds |ū| + √(g'h) over
    the two cells of each face (:meth:`Model.time_step`), reduced where needed so that
    the Courant number plus Δt/Δt_ν (the viscous limit of
    :mod:`chuteflow.unsteady.viscous`) is at most 1, and capped by the next output time.
    If a stage produces h < 0, a non-finite value, or speeds for which Δt breaks the
    Courant condition (cfl ≥ 1), the step is retried with half the Δt; after
    :data:`MAX_RETRIES` halvings the run stops with :class:`SolverFailure`, naming the
    time, step and cell.
"""

import math
import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from chuteflow.unsteady import viscous
from chuteflow.unsteady.boundaries import GHOSTS, Boundaries, pad
from chuteflow.unsteady.flux import flux_divergence
from chuteflow.unsteady.grid import Grid, initial_state, velocities
from chuteflow.unsteady.scenario import Scenario
from chuteflow.unsteady.sources import Sources

MAX_RETRIES = 10
"""Δt halvings before a step is given up."""

NEGATIVE_ROUNDOFF = 1e-14
"""h above −NEGATIVE_ROUNDOFF·max h is taken as round-off and set to 0."""


class SolverFailure(RuntimeError):
    """The solver produced NaN or negative thickness it could not recover from."""


@dataclass(frozen=True)
class Model:
    """Everything a time step needs, built from a scenario by :meth:`of`."""

    grid: Grid
    boundaries: Boundaries
    sources: Sources
    nu: float
    walls: str | None
    wall_mu_g: float
    cfl: float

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
            domain.x_boundary, grid.two_dimensional, g_normal, inflow_flux, domain.inflow_thickness_m or 0.0,
            domain.inflow_amplitude, domain.inflow_period_s or math.inf,
        )
        wall_mu_g = 0.0
        if domain.walls == "coulomb":
            wall_mu_g = math.tan(math.radians(domain.wall_friction_deg)) * g_normal
        if scenario.coulomb_deg is None:
            mu1, mu2 = material.mu1, material.mu2
            speed_scale = material.beta * math.sqrt(g_normal) / material.length_scale_m
        else:
            mu1 = mu2 = math.tan(math.radians(scenario.coulomb_deg))
            speed_scale = 0.0
        sources = Sources(
            g_normal=g_normal, g_along=g * math.sin(zeta), mu1=mu1, mu2=mu2,
            speed_scale=speed_scale,
            wall_mu_g_over_2dy=wall_mu_g / (2.0 * grid.dy) if not scenario.viscous else 0.0,
        )
        return cls(grid, boundaries, sources, scenario.viscosity, domain.walls, wall_mu_g, scenario.cfl)

    def rate(self, q: np.ndarray, t: float) -> "Rate":
        """R(q) at time t, with the face speeds and the boundary fluxes (:class:`Rate`)."""
        grid = self.grid
        padded = pad(q, self.boundaries, t)
        u, v = velocities(padded)
        h = padded[0]
        dq, speed_x, speed_y, (left, right) = flux_divergence(
            h, u, v, grid.dx, grid.dy, grid.two_dimensional, self.boundaries.g_normal,
            inflow=self.boundaries.x_boundary == "inflow",
        )
        if self.nu:
            viscous.add_viscous_rate(
                dq, h, u, v, self.nu, grid.dx, grid.dy, grid.two_dimensional, self.walls, self.wall_mu_g
            )
        return Rate(dq, speed_x, speed_y, float((left.sum() - right.sum()) * grid.dy))

    def courant(self, speed_x: float, speed_y: float, dt: float) -> float:
        """Δt (a_x/Δx + a_y/Δy)."""
        return dt * (speed_x / self.grid.dx + speed_y / self.grid.dy)

    def time_step(self, q: np.ndarray, t: float) -> float:
        """The Δt of the Courant number ``cfl``, and with Δt (a_x/Δx + a_y/Δy) + Δt/Δt_ν ≤ 1.

        a_x bounds the one-sided speeds of every x-face: max over its two cells of |ū| plus
        √(g' max h) (the limited face values lie between the two cells' values); a_y the
        same on y-faces.  The second condition is that of a forward-Euler stage of upwind
        advection plus central diffusion (Courant number + 2r ≤ 1): the numerical
        diffusion of the flux adds to the physical one, so each limit alone is not enough
        when both bind.
        """
        grid = self.grid
        padded = pad(q, self.boundaries, t)
        u, v = velocities(padded)
        h = padded[0]
        g = self.boundaries.g_normal
        rows = slice(GHOSTS, -GHOSTS) if grid.two_dimensional else slice(None)
        speed = np.abs(u[rows]) + np.sqrt(g * h[rows])
        rate = float(np.maximum(speed[:, :-1], speed[:, 1:]).max()) / grid.dx
        if grid.two_dimensional:
            cols = slice(GHOSTS, -GHOSTS)
            speed = np.abs(v[:, cols]) + np.sqrt(g * h[:, cols])
            rate += float(np.maximum(speed[:-1], speed[1:]).max()) / grid.dy
        viscous_dt = np.inf
        if self.nu:
            faces = viscous.face_powers(h, grid.two_dimensional)
            viscous_dt = viscous.viscous_time_step(h, faces, self.nu, grid.dx, grid.dy, grid.two_dimensional)
        combined = rate + 1.0 / viscous_dt
        return min(self.cfl / rate if rate > 0.0 else np.inf, 1.0 / combined if combined > 0.0 else np.inf)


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
class Step:
    """The outcome of one accepted time step."""

    q: np.ndarray
    dt: float
    net_inflow: float
    """Volume through the x-boundaries during the step [m³, or m² per metre of width]."""


SSP_RK3 = (
    # (c_k, the stage's time as a fraction of Δt, its weight b_k in q^{n+1} = q + Δt Σ b_k R_k)
    (1.0, 0.0, 1.0 / 6.0),
    (0.25, 1.0, 1.0 / 6.0),
    (2.0 / 3.0, 0.5, 2.0 / 3.0),
)
"""Shu–Osher form of SSP-RK3: stage k is q + c_k (q^{(k−1)} − q + Δt R(q^{(k−1)})), which is
(1 − c_k) q + c_k (q^{(k−1)} + Δt R(q^{(k−1)})) written so that R = 0 leaves q bit for bit."""


def advance(model: Model, q: np.ndarray, t: float, max_dt: float, step_number: int) -> Step:
    """One step S_{Δt/2} H_Δt S_{Δt/2} of at most ``max_dt`` (module docstring), retried with half Δt on failure."""
    dt = min(model.time_step(q, t), max_dt)
    for _ in range(MAX_RETRIES + 1):
        problem = None
        with np.errstate(invalid="ignore"):  # h < 0 from a too-long step: caught below as NaN
            start = model.sources.step(q, 0.5 * dt)
            stage, inflow = start, 0.0
            for weight, offset, final_weight in SSP_RK3:
                rate = model.rate(stage, t + offset * dt)
                if model.courant(rate.speed_x, rate.speed_y, dt) >= 1.0:
                    problem = "Courant condition broken in a stage"
                    break
                stage = start + weight * (stage - start + dt * rate.dq)
                inflow += final_weight * rate.net_inflow
            if problem is None:
                new = model.sources.step(stage, 0.5 * dt)
                problem = _bad_cell(new, model.grid)
        if problem is None:
            np.maximum(new[0], 0.0, out=new[0])
            return Step(new, dt, dt * inflow)
        dt *= 0.5
    raise SolverFailure(
        f"step {step_number} at t = {t:.6g} s: {problem} after {MAX_RETRIES} halvings of the time "
        f"step (last dt = {2.0 * dt:.3g} s)"
    )


@dataclass
class Run:
    """Frames of a finished run and its statistics."""

    times: np.ndarray
    frames: np.ndarray
    """q at each output time, shape (frames, 3, ny, nx)."""
    net_inflow: np.ndarray
    """Cumulative volume in through the x-boundaries at each output time."""
    steps: int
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


def run(scenario: Scenario, progress: ProgressCallback | None = None) -> Run:
    """Integrate ``scenario`` to its end time; ``progress(t, steps, dt)`` is called after each step."""
    model = Model.of(scenario)
    grid = model.grid
    grid.check_memory()
    q = initial_state(grid, scenario.initial)
    if not np.any(q[0] > 0.0) and scenario.domain.x_boundary != "inflow":
        raise ValueError("scenario key initial: the initial state has no material in any cell")
    times = output_times(scenario)
    frames = [q.copy()]
    inflow = [0.0]
    total_inflow, t, steps = 0.0, 0.0, 0
    start = time.perf_counter()
    for target in times[1:]:
        while target - t > 1e-12 * target:
            result = advance(model, q, t, target - t, steps)
            q, steps = result.q, steps + 1
            total_inflow += result.net_inflow
            t = target if target - (t + result.dt) <= 1e-12 * target else t + result.dt
            if progress is not None:
                progress(t, steps, result.dt)
        frames.append(q.copy())
        inflow.append(total_inflow)
    return Run(times, np.array(frames), np.array(inflow), steps, time.perf_counter() - start, grid)
