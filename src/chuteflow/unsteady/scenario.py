"""A time-dependent run described in YAML, checked into a frozen :class:`Scenario`.

Every key, type and range is checked before any time step; a bad one raises
``ValueError`` naming the dotted key (``domain.cells_x``), the value and the valid range.

Schema (angles in degrees, lengths in m, times in s; ``[…]`` marks an optional key)::

    slope_deg: 26.0            # ζ in (0, 90); in (ζ₁, ζ₂) when viscous or velocity "steady"
    [material]: {}             # overrides of any Table 1 field of chuteflow.physics.material.Material
    [basal_friction]: pouliquen          # (2.5), the default; or {coulomb_deg: δ in [0, 90)}
    [viscous]: true            # the depth-integrated stress ν h^{3/2} D̄ (3.1) with ν (2.27)
    domain:
      length_m: 1.0            # > 0
      [width_m]: 0.1           # > 0, or null / absent for a one-dimensional run
      cells_x: 400             # integer ≥ 4
      cells_y: 40              # integer ≥ 4, two-dimensional runs only
      [x_boundary]: periodic   # periodic | closed |
                               # {inflow: {mass_flux_kg_s: M > 0, thickness_m: h_in > 0,
                               #           [perturbation]: {amplitude: a, period_s: T}}}
                               # a in [0, 1), T > 0: the inflow flux is M (1 + a sin 2πt/T)
      walls: no-slip           # two-dimensional runs only, one Wall (chuteflow.physics.walls):
                               # no-slip (4.19) | frictionless (Coulomb at 0°) |
                               # ζ_w in [0, 90), a Coulomb wall (4.11), e.g. walls: 3.3 |
                               # {static_deg: ζ_w1, dynamic_deg: ζ_w2, scale: û_r}, the
                               # rate-dependent law μ_w(û), û = |ū|/ū₀(h) with ū₀ of (4.8)
                               # (needs basal_friction: pouliquen and viscous: true)
    initial:
      kind: uniform            # uniform | dam_break | box
      thickness_m: 0.005       # ≥ 0
      [velocity_m_s]: steady   # uniform only: a number, or "steady" = ū₀ of (4.8); default 0
      [perturbation]: {amplitude: 1.0e-3, wavelength_m: 0.1}  # uniform only:
                               # h ← h (1 + a sin 2πx/λ), a in [0, 1), λ > 0, and optionally
                               # velocity_amplitude_m_s: b, velocity_phase_deg: φ
                               # ū ← ū + b sin(2πx/λ + φ) (e.g. a linear eigenmode)
      dam_position_m: 0.3      # dam_break only, in (0, length_m): h = thickness_m for x < it
      x0_m: 0.1                # box only: 0 ≤ x0_m < x1_m ≤ length_m
      x1_m: 0.2
      [y0_m]: 0.0              # box in two dimensions: 0 ≤ y0_m < y1_m ≤ width_m
      [y1_m]: 0.1              #   (default: the whole width)
    end_time_s: 5.0            # > 0
    output_interval_s: 0.05    # in (0, end_time_s]
    [cfl]: 0.4                 # Courant number of each forward-Euler stage, in (0, 1);
                               # ≤ 0.4 guarantees h ≥ 0
    [time_stepping]: ssp_rk43  # ssp_rk43 | ssp_rk3 | ssp_rk2: the Runge–Kutta step of the flux
                               # and viscous stress (chuteflow.unsteady.solver)
    [viscous_stepping]: auto   # auto | explicit | implicit: implicit solves the cross-channel
                               # viscous stress with gravity, basal friction and the wall
                               # traction column by column, so that it does not limit Δt
                               # (two-dimensional viscous runs); auto takes it for the steps
                               # where that doubles Δt or more (chuteflow.unsteady.viscous)

Numbers may be written as YAML 1.1 does not read them, ``5e-3`` or ``1e9`` (see
:func:`~chuteflow.base.checks.number_as_written`).  A grid whose arrays would not fit in the available memory is refused
before anything is allocated (:meth:`chuteflow.unsteady.grid.Grid.check_memory`).

A one-dimensional run is per metre of width: its mass is in kg m⁻¹ and an inflow's
``mass_flux_kg_s`` is per metre of width (kg s⁻¹ m⁻¹).  In two dimensions the inflow mass
flux is spread uniformly over the width.  No-slip walls need the viscous term: without it
the equations carry no shear stress to the walls.
"""

import json
import math
from collections.abc import Mapping
from dataclasses import dataclass, fields
from pathlib import Path

import yaml

from chuteflow.base.checks import number_as_written, require_in_range
from chuteflow.physics.material import Material
from chuteflow.physics.walls import Wall

INITIAL_KINDS = ("uniform", "dam_break", "box")
TIME_STEPPING = ("ssp_rk43", "ssp_rk3", "ssp_rk2")
"""The values of ``time_stepping``, the default first: the Runge–Kutta step of :mod:`.solver`
(SSP-RK(4,3), SSP-RK3 or SSP-RK2)."""
VISCOUS_STEPPING = ("auto", "explicit", "implicit")
"""The values of ``viscous_stepping``, the default first (:mod:`.viscous`)."""
MIN_CELLS = 4


@dataclass(frozen=True)
class Domain:
    """The rectangle 0 ≤ x ≤ L (downslope), 0 ≤ y ≤ W (across) and its boundaries."""

    length_m: float
    """L [m], the downslope length."""
    width_m: float | None
    """W [m], the distance between the walls; ``None`` in one dimension."""
    cells_x: int
    """Cells along x."""
    cells_y: int
    """Cells along y (1 in one dimension)."""
    x_boundary: str
    """``"periodic"``, ``"closed"`` or ``"inflow"`` (with free outflow at x = L)."""
    walls: Wall | None
    """The sidewalls (:class:`chuteflow.physics.walls.Wall`); ``None`` in one dimension."""
    inflow_mass_flux_kg_s: float | None = None
    """M [kg s⁻¹] entering at x = 0 (per metre of width in one dimension)."""
    inflow_thickness_m: float | None = None
    """h_in [m], the inflow thickness imposed where the inflow is supercritical."""
    inflow_amplitude: float = 0.0
    """a, the relative amplitude of the periodic forcing M (1 + a sin 2πt/T) of the inflow."""
    inflow_period_s: float | None = None
    """T [s], the period of that forcing; ``None``: a steady inflow."""

    @property
    def two_dimensional(self) -> bool:
        """Whether the run resolves y."""
        return self.width_m is not None


@dataclass(frozen=True)
class Initial:
    """The state at t = 0."""

    kind: str
    """``"uniform"``, ``"dam_break"`` or ``"box"``."""
    thickness_m: float
    """h [m] of the uniform layer, of the reservoir behind the dam, or inside the box."""
    velocity_m_s: float = 0.0
    """ū [m s⁻¹] of a uniform layer (resolved from ``"steady"``); the others start at rest."""
    amplitude: float = 0.0
    """a, the relative amplitude of the sinusoidal thickness perturbation."""
    wavelength_m: float | None = None
    """λ [m] of the perturbation."""
    velocity_amplitude_m_s: float = 0.0
    """b [m s⁻¹], the amplitude of the velocity perturbation."""
    velocity_phase_deg: float = 0.0
    """φ [deg], its phase relative to the thickness perturbation."""
    dam_position_m: float | None = None
    """x [m] of the dam."""
    box_x_m: tuple[float, float] | None = None
    """(x0, x1) [m] of the box."""
    box_y_m: tuple[float, float] | None = None
    """(y0, y1) [m] of the box (two dimensions)."""


@dataclass(frozen=True)
class Scenario:
    """A validated time-dependent run: build it with :func:`scenario_from_mapping`."""

    slope_deg: float
    """ζ [deg], the slope of the incline."""
    material: Material
    """Table 1 with the scenario's overrides."""
    coulomb_deg: float | None
    """δ [deg] of a constant Coulomb basal friction μ = tan δ; ``None``: Pouliquen's law (2.5)."""
    viscous: bool
    """Whether the depth-integrated viscous stress (3.1) is included."""
    domain: Domain
    initial: Initial
    end_time_s: float
    output_interval_s: float
    cfl: float
    time_stepping: str
    """The Runge–Kutta step of :mod:`.solver`, one of :data:`TIME_STEPPING`."""
    viscous_stepping: str
    """How the cross-channel viscous stress is stepped, one of :data:`VISCOUS_STEPPING`."""
    mapping_json: str
    """The scenario as given (JSON), recorded in the output."""

    @property
    def viscosity(self) -> float:
        """ν [m^{1/2} s⁻¹] of (2.27), or 0 for an inviscid run."""
        return self.material.viscosity_coefficient(self.slope_deg) if self.viscous else 0.0


def _key_error(key: str, message: str) -> ValueError:
    return ValueError(f"scenario key {key}: {message}")


def _check_keys(mapping, where: str, required: set[str], optional: set[str]) -> None:
    if not isinstance(mapping, Mapping):
        raise _key_error(where or "(top level)", f"{mapping!r} is not a mapping")
    prefix = f"{where}." if where else ""
    for key in mapping:
        if key not in required | optional:
            allowed = ", ".join(sorted(required | optional))
            raise _key_error(f"{prefix}{key}", f"unknown key; allowed here: {allowed}")
    for key in sorted(required - set(mapping)):
        raise _key_error(f"{prefix}{key}", "missing")


def _number(key: str, value, low: float, high: float, **interval) -> float:
    value = number_as_written(value)
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise _key_error(key, f"{value!r} is not a number")
    try:
        return require_in_range(key, value, low, high, **interval)
    except ValueError as error:
        raise _key_error(key, str(error)) from None


def _integer(key: str, value, low: int) -> int:
    value = number_as_written(value)
    if isinstance(value, float) and value.is_integer():
        value = int(value)
    if isinstance(value, bool) or not isinstance(value, int):
        raise _key_error(key, f"{value!r} is not an integer")
    if value < low:
        raise _key_error(key, f"{key} = {value} is outside the valid range [{low}, ∞)")
    return value


def _choice(key: str, value, choices: tuple[str, ...]) -> str:
    if value not in choices:
        raise _key_error(key, f"{value!r} is not one of {', '.join(choices)}")
    return value


def _angle(key: str, value) -> float:
    return _number(key, value, 0.0, 90.0, low_open=False)


def _single_key(key: str, value, name: str) -> Mapping:
    """The mapping under ``name`` of a one-key mapping such as ``{coulomb_deg: 20}``."""
    if not isinstance(value, Mapping) or set(value) != {name}:
        raise _key_error(key, f"{value!r} must be a keyword or a mapping with the one key {name}")
    return value[name]


def _material(value) -> Material:
    names = {field.name for field in fields(Material)}
    _check_keys(value, "material", set(), names)
    numbers = {name: _number(f"material.{name}", number, -math.inf, math.inf) for name, number in value.items()}
    try:
        return Material(**numbers)
    except ValueError as error:
        raise _key_error("material", str(error)) from None


def _domain(value) -> Domain:
    _check_keys(value, "domain", {"length_m", "cells_x"}, {"width_m", "cells_y", "x_boundary", "walls"})
    length = _number("domain.length_m", value["length_m"], 0.0, math.inf)
    cells_x = _integer("domain.cells_x", value["cells_x"], MIN_CELLS)
    width = value.get("width_m")
    if width is None:
        for key in ("cells_y", "walls"):
            if value.get(key) is not None:
                raise _key_error(f"domain.{key}", "only for a two-dimensional run (give width_m)")
        cells_y, walls = 1, None
    else:
        width = _number("domain.width_m", width, 0.0, math.inf)
        for key in ("cells_y", "walls"):
            if key not in value:
                raise _key_error(f"domain.{key}", "missing (required with width_m)")
        cells_y = _integer("domain.cells_y", value["cells_y"], MIN_CELLS)
        walls = _wall(value["walls"])
    boundary = value.get("x_boundary", "periodic")
    flux = thickness = period = None
    amplitude = 0.0
    if isinstance(boundary, Mapping):
        inflow = _single_key("domain.x_boundary", boundary, "inflow")
        key = "domain.x_boundary.inflow"
        _check_keys(inflow, key, {"mass_flux_kg_s", "thickness_m"}, {"perturbation"})
        flux = _number(f"{key}.mass_flux_kg_s", inflow["mass_flux_kg_s"], 0.0, math.inf)
        thickness = _number(f"{key}.thickness_m", inflow["thickness_m"], 0.0, math.inf)
        if "perturbation" in inflow:
            forcing = inflow["perturbation"]
            _check_keys(forcing, f"{key}.perturbation", {"amplitude", "period_s"}, set())
            amplitude = _number(f"{key}.perturbation.amplitude", forcing["amplitude"], 0.0, 1.0, low_open=False)
            period = _number(f"{key}.perturbation.period_s", forcing["period_s"], 0.0, math.inf)
        boundary = "inflow"
    else:
        _choice("domain.x_boundary", boundary, ("periodic", "closed"))
    return Domain(
        length_m=length,
        width_m=width,
        cells_x=cells_x,
        cells_y=cells_y,
        x_boundary=boundary,
        walls=walls,
        inflow_mass_flux_kg_s=flux,
        inflow_thickness_m=thickness,
        inflow_amplitude=amplitude,
        inflow_period_s=period,
    )


def _wall(value) -> Wall:
    """``domain.walls`` as the one wall type of the project (the parsing is :meth:`Wall.of`'s)."""
    try:
        return Wall.of(number_as_written(value), "domain.walls")
    except ValueError as error:
        raise _key_error("domain.walls", str(error)) from None


_INITIAL_KEYS = {
    "uniform": {"velocity_m_s", "perturbation"},
    "dam_break": {"dam_position_m"},
    "box": {"x0_m", "x1_m", "y0_m", "y1_m"},
}


def _initial(value, domain: Domain, steady_velocity) -> Initial:
    if not isinstance(value, Mapping):
        raise _key_error("initial", f"{value!r} is not a mapping")
    kind = _choice("initial.kind", value.get("kind"), INITIAL_KINDS)
    required = {"kind", "thickness_m"} | {"dam_break": {"dam_position_m"}, "box": {"x0_m", "x1_m"}}.get(kind, set())
    _check_keys(value, "initial", required, _INITIAL_KEYS[kind])
    thickness = _number("initial.thickness_m", value["thickness_m"], 0.0, math.inf, low_open=False)
    if kind == "uniform":
        velocity = value.get("velocity_m_s", 0.0)
        if velocity == "steady":
            velocity = steady_velocity(thickness)
        else:
            velocity = _number("initial.velocity_m_s", velocity, -math.inf, math.inf)
        if "perturbation" not in value:
            return Initial(kind, thickness, velocity)
        perturbation = value["perturbation"]
        key = "initial.perturbation"
        _check_keys(perturbation, key, {"amplitude", "wavelength_m"}, {"velocity_amplitude_m_s", "velocity_phase_deg"})
        return Initial(
            kind,
            thickness,
            velocity,
            amplitude=_number(f"{key}.amplitude", perturbation["amplitude"], 0.0, 1.0, low_open=False),
            wavelength_m=_number(f"{key}.wavelength_m", perturbation["wavelength_m"], 0.0, math.inf),
            velocity_amplitude_m_s=_number(
                f"{key}.velocity_amplitude_m_s", perturbation.get("velocity_amplitude_m_s", 0.0), -math.inf, math.inf
            ),
            velocity_phase_deg=_number(
                f"{key}.velocity_phase_deg",
                perturbation.get("velocity_phase_deg", 0.0),
                -360.0,
                360.0,
                low_open=False,
                high_open=False,
            ),
        )
    if kind == "dam_break":
        dam = _number("initial.dam_position_m", value["dam_position_m"], 0.0, domain.length_m)
        return Initial(kind, thickness, dam_position_m=dam)
    x0 = _number("initial.x0_m", value["x0_m"], 0.0, domain.length_m, low_open=False)
    x1 = _number("initial.x1_m", value["x1_m"], x0, domain.length_m, high_open=False)
    box_y = None
    if domain.two_dimensional:
        y0 = _number("initial.y0_m", value.get("y0_m", 0.0), 0.0, domain.width_m, low_open=False)
        y1 = _number("initial.y1_m", value.get("y1_m", domain.width_m), y0, domain.width_m, high_open=False)
        box_y = (y0, y1)
    else:
        for key in ("y0_m", "y1_m"):
            if key in value:
                raise _key_error(f"initial.{key}", "only for a two-dimensional run")
    return Initial(kind, thickness, box_x_m=(x0, x1), box_y_m=box_y)


def scenario_from_mapping(mapping: Mapping) -> Scenario:
    """Check ``mapping`` (the parsed YAML) against the schema of this module; return the scenario."""
    _check_keys(
        mapping,
        "",
        {"slope_deg", "domain", "initial", "end_time_s", "output_interval_s"},
        {"material", "basal_friction", "viscous", "cfl", "time_stepping", "viscous_stepping"},
    )
    material = _material(mapping.get("material", {}) or {})
    slope = _number("slope_deg", mapping["slope_deg"], 0.0, 90.0)
    viscous = mapping.get("viscous", True)
    if not isinstance(viscous, bool):
        raise _key_error("viscous", f"{viscous!r} is not true or false")
    basal = mapping.get("basal_friction", "pouliquen")
    coulomb = None
    if basal != "pouliquen":
        coulomb = _angle("basal_friction.coulomb_deg", _single_key("basal_friction", basal, "coulomb_deg"))
    if viscous:
        try:
            material.check_slope(slope)
        except ValueError as error:
            raise _key_error("slope_deg", f"{error}; with viscous: true ζ must lie in (ζ₁, ζ₂)") from None
    domain = _domain(mapping["domain"])
    if domain.walls is not None and domain.walls.is_no_slip and not viscous:
        raise _key_error("domain.walls", "no-slip walls need viscous: true (no shear stress without it)")
    if domain.walls is not None and not domain.walls.is_no_slip and not domain.walls.is_constant:
        if not viscous or coulomb is not None:
            raise _key_error(
                "domain.walls",
                "a rate-dependent wall law needs viscous: true and basal_friction: "
                "pouliquen (its û = |ū|/ū₀(h) is scaled with the uniform velocity (4.8))",
            )

    def steady_velocity(thickness: float) -> float:
        if coulomb is not None:
            raise _key_error("initial.velocity_m_s", "'steady' needs basal_friction: pouliquen")
        try:
            return material.uniform_velocity_m_s(slope, thickness)
        except ValueError as error:
            raise _key_error("initial.velocity_m_s", f"'steady': {error}") from None

    initial = _initial(mapping["initial"], domain, steady_velocity)
    end_time = _number("end_time_s", mapping["end_time_s"], 0.0, math.inf)
    interval = _number("output_interval_s", mapping["output_interval_s"], 0.0, end_time, high_open=False)
    cfl = _number("cfl", mapping.get("cfl", 0.4), 0.0, 1.0)
    time_stepping = _choice("time_stepping", mapping.get("time_stepping", TIME_STEPPING[0]), TIME_STEPPING)
    viscous_stepping = _choice(
        "viscous_stepping", mapping.get("viscous_stepping", VISCOUS_STEPPING[0]), VISCOUS_STEPPING
    )
    if viscous_stepping == "implicit" and not viscous:
        raise _key_error("viscous_stepping", "'implicit' needs viscous: true (it steps the viscous stress)")
    if viscous_stepping == "implicit" and not domain.two_dimensional:
        raise _key_error(
            "viscous_stepping", "'implicit' needs a two-dimensional domain (it steps the cross-channel stress)"
        )
    return Scenario(
        slope_deg=slope,
        material=material,
        coulomb_deg=coulomb,
        viscous=viscous,
        domain=domain,
        initial=initial,
        end_time_s=end_time,
        output_interval_s=interval,
        cfl=cfl,
        time_stepping=time_stepping,
        viscous_stepping=viscous_stepping,
        mapping_json=json.dumps(mapping, sort_keys=True),
    )


def load_scenario(path: str | Path) -> Scenario:
    """Read and check the YAML scenario file at ``path``."""
    try:
        mapping = yaml.safe_load(Path(path).read_text())
    except yaml.YAMLError as error:
        raise ValueError(f"scenario file {path}: not valid YAML: {error}".replace("\n", " ")) from None
    except OSError as error:
        raise ValueError(f"scenario file {path}: {error.strerror}") from None
    return scenario_from_mapping(mapping)
