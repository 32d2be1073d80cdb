"""Glue between the Snakemake rules and the package.

Each table rule ``R`` is built by the function ``R(settings, material, inputs)`` of one module of
this subpackage, grouped by the theory it runs: :mod:`.depth_averaged`, :mod:`.full_rheology`,
:mod:`.comparison`, :mod:`.experiments`, :mod:`.unsteady_runs` and :mod:`.unsteady` (the runs
and the tables of Figures X1–X4), :mod:`.unification` (X5) and :mod:`.validity` (X6); figures
are drawn by :mod:`.figures`.  The module of a rule is found from the sources
(:func:`builder_module`), so the workflow can list as each job's code exactly the modules that
job imports (:mod:`chuteflow.reproducibility.import_graph`).

This module and :mod:`.config` are light (no pandas, scipy or matplotlib): the workflow
imports them when it is parsed, to check the config and the measured data and to plan the jobs.
"""

import ast
import importlib
import math
from collections.abc import Callable, Mapping
from functools import cache
from pathlib import Path

from chuteflow.base.grids import aspect_ratios
from chuteflow.physics.material import Material
from chuteflow.physics.walls import Wall

CASE_TABLES = ("convergence", "summary", "fields", "profiles", "depth_averaged", "width_averaged", "surface")
"""The tables :func:`chuteflow.studies.comparison.full_rheology_case` writes for each channel."""

BUILDER_MODULES = (
    "depth_averaged",
    "full_rheology",
    "comparison",
    "experiments",
    "unification",
    "validity",
    "unsteady_runs",
    "unsteady",
)
"""The modules of this subpackage that hold table builders, one public function per table rule
(helpers shared between them are private to the subpackage)."""

RESOLUTIONS = (("fine", 1), ("coarse", 2))
"""(name, divisor of the cell counts) of the two runs of every time-dependent case (Figures X1–X4)."""

RESOLUTION_NAMES = tuple(name for name, _ in RESOLUTIONS)
"""The names of :data:`RESOLUTIONS`, fine first."""


def run_name(case: str, resolution: str) -> str:
    """The name of the run of ``case`` at ``resolution``: a run rule's output and its builder's key."""
    return f"{case}_{resolution}"


def material_from_config(overrides: Mapping[str, float]) -> Material:
    """Table 1 with the overrides of the config's ``material`` section."""
    return Material(**overrides)


def cross_section_cases(sections: Mapping) -> list[dict]:
    """The channels of Figures 5–8 (config ``cross_sections``), each with its slope; walls as
    written in the config (the studies read them with :meth:`~chuteflow.physics.walls.Wall.of`).
    """
    return [{**case, "slope_deg": sections["slope_deg"]} for case in sections["cases"]]


def full_rheology_cases(config: Mapping) -> dict[str, dict]:
    """The channels solved with the full rheology: those of Figures 5–8, 10 and 11, by name."""
    cases = {case["name"]: case for case in cross_section_cases(config["cross_sections"])}
    for figure in ("fig10", "fig11"):
        surface = config[figure]
        cases[figure] = {
            "name": figure,
            "eps": surface["h0_mm"] / surface["W_mm"],
            "slope_deg": surface["slope_deg"],
            "wall": surface["full_wall"],
        }
    return cases


def experimental_channels(config: Mapping) -> dict[str, dict]:
    """The measured channels of Figures 10 and 11 by figure: their ``W_mm``, ``h0_mm``, ``slope_deg``."""
    return {
        figure: {key: config[figure][key] for key in ("W_mm", "h0_mm", "slope_deg")} for figure in ("fig10", "fig11")
    }


def x5_settings(config: Mapping) -> dict:
    """The settings of Figure X5: config ``x5`` with the :func:`experimental_channels`.
    Raises ``ValueError`` naming the key of a bad value the schema cannot see.
    """
    settings = {**config["x5"], "channels": experimental_channels(config)}
    coarse, fine = settings["levels"]
    if coarse >= fine:
        raise ValueError(f"x5.levels = {settings['levels']}: the coarse level must be below the fine one")
    sweep = settings["constant_sweep"]
    if sweep["min_deg"] >= sweep["max_deg"]:
        raise ValueError(f"x5.constant_sweep: min_deg = {sweep['min_deg']} must be below max_deg = {sweep['max_deg']}")
    walls = {"x5.full_wall": settings["full_wall"]}
    for index, pair in enumerate(settings["pairs"]):
        walls |= {f"x5.pairs[{index}].{theory}": pair[theory] for theory in ("depth_averaged", "full")}
    for key, wall in walls.items():
        try:
            Wall.of(wall, key)
        except ValueError as error:
            raise ValueError(str(error)) from None
    return settings


def unsteady_cases(config: Mapping) -> dict[str, dict[str, dict]]:
    """Rule → case → settings of the time-dependent runs of Figures X1, X2 and X4, a rule (and
    one job) per figure, running all its cases.

    X1: each channel of ``x1.channels`` with no-slip and with Coulomb walls; X2: each mass flux
    of each series of ``x2.series``; X4: viscous and inviscid with Coulomb walls, and viscous
    with no-slip walls (the inviscid equations carry no stress to a no-slip wall).
    """
    x1, x2, x4 = config["x1"], config["x2"], config["x4"]
    shared = {key: x1[key] for key in ("cells_x", "length_m", "output_interval_s")}
    relaxation = {
        f"{channel['name']}_{walls}": {**shared, **channel, "wall": wall}
        for channel in x1["channels"]
        for walls, wall in (("no_slip", "no-slip"), ("coulomb", x1["wall"]))
    }
    fed = {
        f"{series['name']}_m{number}": {
            **{key: value for key, value in series.items() if key != "M_kg_s"},
            "M_kg_s": flux,
            "slope_deg": x2["slope_deg"],
            "wall": x2["wall"],
            "output_interval_s": x2["output_interval_s"],
        }
        for series in x2["series"]
        for number, flux in enumerate(series["M_kg_s"], start=1)
    }
    box = {key: value for key, value in x4.items() if key not in ("wall", "animation_fps")}
    released = {
        name: {**box, "viscous": viscous, "wall": wall}
        for name, viscous, wall in (
            ("viscous_no_slip", True, "no-slip"),
            ("viscous_coulomb", True, x4["wall"]),
            ("inviscid_coulomb", False, x4["wall"]),
        )
    }
    return {"x1_runs": relaxation, "x2_runs": fed, "x4_runs": released}


def validity_columns(config: Mapping) -> dict[tuple[str, str], dict]:
    """The columns of the Figure X6 map, keyed by (wall, ζ) as written in their job paths.

    Each (wall, ζ) of ``validity_map`` holds the ε grid of
    :func:`~chuteflow.base.grids.aspect_ratios`, solved on ``validity_map.levels``. The
    channels of ``cross_sections`` (the cases the paper quotes) are added, or replace the grid
    point they fall on, solved on the ``full_rheology`` levels as in ``uf_checks``; a channel
    whose wall type is not on the map gets a column of its own. The values are the settings of
    each column job.
    """
    grid = config["validity_map"]
    eps = aspect_ratios(grid["eps_min"], grid["eps_max"], grid["eps_per_decade"])
    points = {
        (Wall.of(wall, "validity_map.walls").name, float(slope)): {
            value: {"eps": value, "levels": list(grid["levels"]), "case": ""} for value in eps
        }
        for wall in grid["walls"]
        for slope in grid["slope_deg"]
    }
    for case in cross_section_cases(config["cross_sections"]):
        column = points.setdefault((Wall.of(case["wall"]).name, float(case["slope_deg"])), {})
        on_grid = [value for value in column if math.isclose(value, case["eps"], rel_tol=1e-12)]
        for value in on_grid:
            del column[value]
        column[case["eps"]] = {
            "eps": case["eps"],
            "levels": list(config["full_rheology"]["levels"]),
            "case": case["name"],
        }
    return {
        (wall, str(slope)): {
            "wall": wall,
            "slope_deg": slope,
            "points": sorted(column.values(), key=lambda p: p["eps"]),
            "regularisation": config["full_rheology"]["regularisation"],
            "y_points": grid["y_points"],
        }
        for (wall, slope), column in points.items()
    }


def _public_functions(module: str) -> set[str]:
    source = Path(__file__).with_name(f"{module}.py").read_text(encoding="utf-8")
    return {
        node.name
        for node in ast.parse(source).body
        if isinstance(node, ast.FunctionDef) and not node.name.startswith("_")
    }


@cache
def _builders() -> dict[str, str]:
    """Table rule name → the module of this subpackage that defines its builder."""
    found: dict[str, str] = {}
    for module in BUILDER_MODULES:
        for name in _public_functions(module):
            if name in found:
                raise AssertionError(f"table rule {name!r} is built in both {found[name]} and {module}")
            found[name] = f"{__name__}.{module}"
    return found


def builder_module(rule: str) -> str:
    """The module whose function ``rule`` builds the tables of the table rule ``rule``."""
    builders = _builders()
    if rule not in builders:
        raise ValueError(f"rule = {rule!r} is not one of {sorted(builders)}")
    return builders[rule]


def table_builder(rule: str) -> Callable[[Mapping, Mapping, Mapping[str, str]], dict]:
    """The function that builds the tables of the table rule ``rule``, keyed like the rule's named
    outputs, from its settings, the config's material and its inputs; importing its module.
    """
    builder = getattr(importlib.import_module(builder_module(rule)), rule)
    return lambda settings, material, inputs: builder(settings, material_from_config(material), inputs)
