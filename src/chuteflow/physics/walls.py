r"""Sidewalls: no-slip, Coulomb, and a rate-strengthening friction law μ_w(û) (the open question at the end of §7).

The paper takes a constant Coulomb coefficient μ_w = tan ζ_w at the sidewalls (after (4.15)),
remarking that, since the basal coefficient (4.6) depends on the velocity, "one might anticipate
a similar relation for the wall friction coefficient", and it closes §7 suggesting that a
velocity-dependent wall friction "may be necessary to unify the theories".  This module gives
the law used for that question:

.. math::

    \mu_w(\hat u) = \mu_{w1} + \frac{\mu_{w2} - \mu_{w1}}{\hat u_r/|\hat u| + 1}
                  = \mu_{w1} + (\mu_{w2} - \mu_{w1})\,\frac{|\hat u|}{\hat u_r + |\hat u|},
    \qquad \mu_{w1} = \tan\zeta_{w1} \le \mu_{w2} = \tan\zeta_{w2},

where û = ū/ū₀ is the slip velocity scaled with the uniform-flow velocity ū₀ of (4.8) and
û_r > 0 is the law's velocity scale in the same units.  μ_w1 is the static coefficient (the
wall sticks while the wall shear it must carry is below μ_w1 times the pressure), μ_w2 the
dynamic limit at fast slip, and û_r the slip velocity at which half the strengthening is
reached.  The constant Coulomb wall of the paper is the case μ_w1 = μ_w2 = tan ζ_w, for which
û_r drops out.

Why this form
-------------
* **Structure of the basal law.** It is (2.5)/(4.18) with the roles of the velocity scale
  and the two angles taken by (û_r, ζ_w1, ζ_w2): μ_b = μ₁ + (μ₂ − μ₁)/(γ/|û| + 1).  The
  same two-angle, one-scale family keeps the number of new parameters at two beyond the
  paper's ζ_w, and keeps the wall law bounded (μ_w1 ≤ μ_w ≤ μ_w2), as Coulomb friction is.
* **Rate strengthening.** Discrete-element simulations of flows bounded by flat frictional
  walls find that the *effective* wall friction (wall shear stress over wall normal stress,
  averaged over many contacts) is not the grain–wall sliding coefficient f: it falls below f
  where the grains creep along the wall and approaches f where they slide fast (Richard et al.
  2008, *Phys. Rev. Lett.* 101, 248002, on confined flows whose sidewalls control the
  rheology; Artoni & Richard 2015, *Phys. Rev. Lett.* 115, 158001, who correlate μ_w/f with
  χ, the slip velocity over the square root of the granular temperature).  Lin, Artoni, Yang
  & Richard (2023, *J. Fluid Mech.*, "Modelling the wall friction coefficient for a simple
  shear granular flow in view of the degradation mechanism") summarise these results and
  confirm the trend in an annular shear-cell experiment.  The granular temperature is not a
  variable of the paper's theories, so the law here takes the slip velocity alone, scaled
  with ū₀: a simplification of χ, not a model of it.  Jop, Forterre & Pouliquen (2005,
  *J. Fluid Mech.* 541, 167–192) model the sidewalls of their heap flows with a Coulomb
  condition of constant coefficient, the special case μ_w1 = μ_w2 here; the paper's
  ζ_w = 10° is "close to that used by Jop et al. (2005) for glass beads sliding on glass
  walls" (§7).  Only these qualitative statements are used, checked in the abstract and
  introduction of Lin et al. (2023), which state the two letters' findings as above: no number
  of this module comes from these papers, and the functional form is chosen by analogy with
  (2.5), not fitted to their data.
* **Scale independence.** The velocity scale is expressed in units of ū₀ (4.8), so that the
  scaled problems (4.17)–(4.21) and (6.24)–(6.30) still depend only on ε, ζ and dimensionless
  friction parameters, the property the paper stresses after (4.21).  A dimensional scale
  (e.g. a multiple of √(gd), the natural unit of the simulations above) would make the scaled
  problem depend on h₀ through ū₀ ∝ h₀^{3/2}, the loss of scale invariance the paper notes for
  the extended friction law of Pouliquen & Forterre (2002).  Such a scale u_r [m s⁻¹] is
  still representable channel by channel, as û_r = u_r/ū₀.
* **Rate strengthening, not weakening.** A law with μ_w' ≥ 0 keeps the wall energy convex
  (below), which the energy-minimising Newton solver of the full rheology needs, and keeps
  the depth-averaged wall condition a monotone equation (:mod:`chuteflow.steady.depth_averaged`).
  A rate-weakening wall (μ_w2 < μ_w1) is rejected: it would make the wall problem non-convex
  and admit several wall states.

Wall energy and convexity
-------------------------
The Coulomb wall term of the energy minimised by the full-rheology solver is
∫ μ_w p |û| dẑ along the wall, with the wall pressure p ∝ (1 − ẑ) ≥ 0.  With the law it
becomes ∫ p Φ(|û|) dẑ, the wall stress being p μ_w(|û|) sgn û = p dΦ(|û|)/dû, with the
energy density

.. math::

    \Phi(s) = \int_0^s \mu_w(t)\,dt
            = \mu_{w2}\, s - (\mu_{w2} - \mu_{w1})\,\hat u_r \ln\!\Big(1 + \frac{s}{\hat u_r}\Big),
    \qquad s \ge 0

(differentiate: Φ' = μ_w2 − (μ_w2 − μ_w1) û_r/(û_r + s) = μ_w(s)).  Then

.. math::

    \Phi''(s) = \mu_w'(s) = \frac{(\mu_{w2} - \mu_{w1})\,\hat u_r}{(\hat u_r + s)^2} \ge 0,

so Φ is convex on s ≥ 0 exactly when μ_w2 ≥ μ_w1.  Φ is also non-decreasing (Φ' = μ_w ≥ μ_w1
≥ 0), and a convex non-decreasing function of the convex function s = |û| is convex, so
û ↦ Φ(|û|) is convex on the whole line, with its kink at û = 0 of one-sided slopes ±μ_w1:
the static coefficient is the sub-gradient bound of sticking.  Weighted by p ≥ 0 and
integrated, the wall term stays convex, so the total energy of (6.24)–(6.30) stays convex.  For μ_w1 = μ_w2 = tan ζ_w,
Φ(s) = tan ζ_w · s, the Coulomb wall energy.
"""

import math
from dataclasses import dataclass

from chuteflow.base.checks import require_finite, require_in_range, require_within
from chuteflow.physics.friction import saturating_coefficient, saturating_energy, saturating_slope

NO_SLIP_NAME = "no-slip"
"""The name of the no-slip wall (4.9), (4.19), (6.28) in config files, scenarios, tables and job paths."""
FRICTIONLESS_NAME = "frictionless"
"""Accepted in config files and scenarios for the Coulomb wall at 0° (the slip wall)."""
LAW_KEYS = ("static", "dynamic", "scale")
"""The keys of the text form ``static=DEG,dynamic=DEG,scale=S`` (:meth:`Wall.parse`)."""
LAW_FIELDS = ("static_deg", "dynamic_deg", "scale")
"""The keys of the mapping form ``{static_deg, dynamic_deg, scale}`` (:meth:`Wall.of`)."""


@dataclass(frozen=True)
class Wall:
    """A sidewall: no-slip, or the friction μ_w(û) = μ_w1 + (μ_w2 − μ_w1) |û|/(û_r + |û|).

    The one wall type of every theory, scenario, config section, study and fit:

    * :meth:`no_slip` (``static_deg`` is ``None``): û = 0 at the wall, (4.9), (4.19), (6.28);
    * :meth:`coulomb` (ζ_w1 = ζ_w2 = ζ_w): the paper's constant Coulomb wall μ_w = tan ζ_w,
      (4.11), (4.14)–(4.15), (6.29)–(6.30); :meth:`frictionless` is its 0° case;
    * the rate-strengthening law (module docstring), ζ_w1 ≤ ζ_w2, û_r > 0.

    Velocities û are scaled with ū₀ (4.8).  Validated on construction: ζ_w1 in [0°, 90°),
    ζ_w2 in [ζ_w1, 90°), û_r in (0, ∞).
    """

    static_deg: float | None
    """ζ_w1 [deg]: the static wall-friction angle, μ_w1 = tan ζ_w1 = μ_w(0); ``None`` for no slip."""
    dynamic_deg: float | None = None
    """ζ_w2 [deg]: the dynamic limit, μ_w2 = tan ζ_w2 = μ_w(∞) ≥ μ_w1 (``None`` for no slip)."""
    scale: float = 1.0
    """û_r [-]: the velocity scale, in units of ū₀ (4.8); μ_w(û_r) = (μ_w1 + μ_w2)/2."""

    def __post_init__(self) -> None:
        if self.static_deg is None:
            if self.dynamic_deg is not None:
                raise ValueError(f"dynamic_deg = {self.dynamic_deg!r} needs a static_deg (a no-slip wall has neither)")
            return
        object.__setattr__(
            self,
            "static_deg",
            require_in_range("static_deg", self.static_deg, 0.0, 90.0, low_open=False),
        )
        dynamic = self.static_deg if self.dynamic_deg is None else self.dynamic_deg
        object.__setattr__(
            self,
            "dynamic_deg",
            require_in_range(
                "dynamic_deg",
                dynamic,
                self.static_deg,
                90.0,
                low_open=False,
                why="the law must be rate-strengthening, ζ_w2 ≥ ζ_w1 (the static angle)",
            ),
        )
        object.__setattr__(
            self,
            "scale",
            require_in_range(
                "scale", self.scale, 0.0, math.inf, why="the velocity scale û_r is a positive multiple of ū₀"
            ),
        )

    @classmethod
    def no_slip(cls) -> "Wall":
        """The no-slip wall û = 0 (4.9), (4.19), (6.28)."""
        return cls(None)

    @classmethod
    def coulomb(cls, zeta_w_deg: float) -> "Wall":
        """The constant Coulomb wall μ_w = tan ζ_w of the paper (4.14)–(4.15), (6.29)–(6.30)."""
        return cls(require_in_range("zeta_w_deg", zeta_w_deg, 0.0, 90.0, low_open=False))

    @classmethod
    def frictionless(cls) -> "Wall":
        """The Coulomb wall at 0°: free slip, no wall shear."""
        return cls.coulomb(0.0)

    @classmethod
    def from_fit_parameters(cls, static_deg: float, strengthening_deg: float, log_scale: float) -> "Wall":
        """The law of a least-squares parameter vector: ζ_w1, ζ_w2 − ζ_w1 ≥ 0 and ln û_r (so the
        fit's bounds keep ζ_w2 ≥ ζ_w1 and û_r > 0); ζ_w2 is capped below 90°.
        """
        return cls(static_deg, min(static_deg + strengthening_deg, 89.0), math.exp(log_scale))

    @classmethod
    def of(cls, value, key: str = "wall") -> "Wall":
        """The wall written as users write it, in config files, scenarios and on the command line.

        ``"no-slip"``; ``"frictionless"``; an angle ζ_w [deg] (a number, or text such as ``"7"``
        or ``"5e-1"``: the constant Coulomb wall); a mapping ``{static_deg, dynamic_deg, scale}``
        or the text ``static=DEG,dynamic=DEG,scale=S`` (the law); or a :class:`Wall`, returned
        as it is.  Raises ``ValueError`` naming ``key`` and the bad value.
        """
        if isinstance(value, Wall):
            return value
        try:
            if value == NO_SLIP_NAME:
                return cls.no_slip()
            if value == FRICTIONLESS_NAME:
                return cls.frictionless()
            if isinstance(value, dict):
                if set(value) != set(LAW_FIELDS):
                    raise ValueError(
                        f"a law has exactly the keys {', '.join(LAW_FIELDS)}, not {', '.join(map(str, value))}"
                    )
                return cls(*(require_finite(name, value[name]) for name in LAW_FIELDS))
            if isinstance(value, str) and "=" in value:
                return cls.parse(value)
            if isinstance(value, bool) or value is None:
                raise ValueError("not a wall")
            return cls.coulomb(require_finite("zeta_w_deg", value))
        except ValueError as error:
            raise ValueError(
                f"{key} = {value!r} is not a wall ({error}); a wall is {NO_SLIP_NAME!r}, "
                f"{FRICTIONLESS_NAME!r}, an angle in degrees in [0, 90), or a law "
                "{static_deg: DEG, dynamic_deg: DEG, scale: S}"
            ) from None

    @classmethod
    def parse(cls, text: str) -> "Wall":
        """The law of the text ``static=DEG,dynamic=DEG,scale=S`` (keys in any order).

        ``scale`` may be left out when static = dynamic (a constant wall).  Raises
        ``ValueError`` naming the bad key or value.
        """
        values: dict[str, float] = {}
        for item in text.split(","):
            key, separator, value = item.partition("=")
            key = key.strip()
            if not separator or key not in LAW_KEYS:
                raise ValueError(f"{item.strip()!r} is not one of {', '.join(k + '=…' for k in LAW_KEYS)}")
            if key in values:
                raise ValueError(f"{key} is given twice")
            try:
                values[key] = float(value)
            except ValueError:
                raise ValueError(f"{key} = {value.strip()!r} is not a number") from None
        missing = [key for key in ("static", "dynamic") if key not in values]
        if missing:
            raise ValueError(f"missing {', '.join(missing)} (give static=DEG,dynamic=DEG,scale=S)")
        if "scale" not in values and values["static"] != values["dynamic"]:
            raise ValueError("missing scale (needed when dynamic differs from static)")
        return cls(values["static"], values["dynamic"], values.get("scale", 1.0))

    @property
    def is_no_slip(self) -> bool:
        """Whether the wall is no-slip (û = 0)."""
        return self.static_deg is None

    @property
    def is_constant(self) -> bool:
        """Whether μ_w1 = μ_w2 (a Coulomb wall; the scale û_r plays no part).  False for no slip."""
        return not self.is_no_slip and self.static_deg == self.dynamic_deg

    @property
    def zeta_w_deg(self) -> float:
        """ζ_w [deg] of a Coulomb wall (NaN for no-slip walls and laws, as in the tables)."""
        return self.static_deg if self.is_constant else math.nan

    @property
    def name(self) -> str:
        """The wall in words, as in tables, job paths and config: ``"no-slip"``, the Coulomb angle
        (``"5.0"``), or ``"static=…,dynamic=…,scale=…"`` for a law (read back by :meth:`of`).
        """
        if self.is_no_slip:
            return NO_SLIP_NAME
        if self.is_constant:
            return str(float(self.static_deg))
        return f"static={_exact(self.static_deg)},dynamic={_exact(self.dynamic_deg)},scale={_exact(self.scale)}"

    @property
    def words(self) -> str:
        """The wall in words for captions: ``no-slip walls``, ``Coulomb walls at ζ_w = 5°`` or
        ``wall law ζ_w1 = 2°, ζ_w2 = 9°, û_r = 0.2``.
        """
        if self.is_no_slip:
            return "no-slip walls"
        if self.is_constant:
            return f"Coulomb walls at ζ_w = {self.static_deg:g}°"
        return f"wall law ζ_w1 = {self.static_deg:g}°, ζ_w2 = {self.dynamic_deg:g}°, û_r = {self.scale:g}"

    def _friction(self) -> None:
        if self.is_no_slip:
            raise ValueError("a no-slip wall has no friction coefficient")

    @property
    def mu_static(self) -> float:
        """μ_w1 = tan ζ_w1 (``inf`` for a no-slip wall, the limit of infinite wall friction)."""
        return math.inf if self.is_no_slip else math.tan(math.radians(self.static_deg))

    @property
    def mu_dynamic(self) -> float:
        """μ_w2 = tan ζ_w2 (``inf`` for a no-slip wall)."""
        return math.inf if self.is_no_slip else math.tan(math.radians(self.dynamic_deg))

    def coefficient(self, speed):
        """μ_w(|û|) at the slip speeds ``speed`` ≥ 0 (scaled with ū₀)."""
        self._friction()
        return self.unchecked_coefficient(require_within("speed", speed, 0.0, math.inf))

    def unchecked_coefficient(self, speed):
        """:meth:`coefficient` without the range check, for a solver's inner loop (``speed`` ≥ 0)."""
        return saturating_coefficient(speed, self.mu_static, self.mu_dynamic, self.scale)

    def slope(self, speed):
        """μ_w'(s) = (μ_w2 − μ_w1) û_r/(û_r + s)² ≥ 0 = Φ''(s): the convexity of the wall energy."""
        self._friction()
        return saturating_slope(
            require_within("speed", speed, 0.0, math.inf), self.mu_static, self.mu_dynamic, self.scale
        )

    def energy(self, speed):
        """Φ(s) = ∫₀^s μ_w = μ_w2 s − (μ_w2 − μ_w1) û_r ln(1 + s/û_r), the wall energy density."""
        self._friction()
        return saturating_energy(
            require_within("speed", speed, 0.0, math.inf), self.mu_static, self.mu_dynamic, self.scale
        )

    def as_dict(self) -> dict[str, float]:
        """``{"static_deg", "dynamic_deg", "scale"}``: the wall as plain numbers (JSON, tables;
        NaN angles for no slip).
        """
        if self.is_no_slip:
            return {"static_deg": math.nan, "dynamic_deg": math.nan, "scale": math.nan}
        return {"static_deg": self.static_deg, "dynamic_deg": self.dynamic_deg, "scale": self.scale}


def _exact(number: float) -> str:
    """``number`` in the fewest digits that read back as the same float (``2``, ``8.423456789``)."""
    short = f"{number:g}"
    return short if float(short) == number else repr(float(number))


NO_SLIP = Wall.no_slip()
"""The no-slip wall, the default of the steady solvers."""
