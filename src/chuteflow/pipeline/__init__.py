"""Glue between the Snakemake rules and the package.

Each table rule ``R`` is built by the function ``R(settings, material, inputs)`` of one module of
this subpackage, grouped by the theory it runs: :mod:`.depth_averaged`, :mod:`.full_rheology`,
:mod:`.comparison` and :mod:`.experiments`; figures are drawn by :mod:`.figures`.  The module of
a rule is found from the sources (:func:`builder_module`), so the workflow can list as each
job's code exactly the modules that job imports (:mod:`chuteflow.import_graph`).

This module itself is light (no pandas, scipy or matplotlib): the workflow imports it when it
is parsed, to validate the config and to plan the jobs.
"""

import ast
import importlib
from collections.abc import Mapping
from functools import cache
from pathlib import Path

import yaml

from chuteflow.materials import Material
from chuteflow.measurements import SCHEMAS, file_problems

CASE_TABLES = ("convergence", "summary", "fields", "profiles", "depth_averaged", "width_averaged", "surface")
"""The tables :func:`chuteflow.comparison.full_rheology_case` writes for each channel."""

BUILDER_MODULES = ("depth_averaged", "full_rheology", "comparison", "experiments")
"""The modules of this subpackage that hold table builders, one function per table rule."""

FIGURE_MODULE = f"{__name__}.figures"
"""The module that draws the figures."""


def material_from_config(overrides: Mapping[str, float]) -> Material:
    """Table 1 with the overrides of the config's ``material`` section."""
    return Material(**overrides)


def coerce_config_values(config: dict) -> dict:
    """Turn the numbers, booleans and nulls that arrived as text back into values, in place.

    ``snakemake --config 'fig03={"zeta_deg": 28.0}'`` hands nested values over as strings
    (``'28.0'``); each string that YAML reads as a number, a boolean or null is replaced by that
    value, so that a command-line override validates like the same value in the config file.
    Other strings (paths, case names) are left alone.  Returns ``config``.
    """

    def coerce(value):
        if isinstance(value, dict):
            return {key: coerce(item) for key, item in value.items()}
        if isinstance(value, list):
            return [coerce(item) for item in value]
        if isinstance(value, str):
            try:
                parsed = yaml.safe_load(value)
            except yaml.YAMLError:
                return value
            return parsed if parsed is None or isinstance(parsed, (bool, int, float)) else value
        return value

    config.update(coerce(dict(config)))
    return config


def measured_data_problems(config: Mapping) -> list[str]:
    """Every bad cell of the measured-data files of the config, one line each; empty if all are valid.

    Absent files are not a problem (no data supplied).  Slopes are checked against the
    configured material.  The first line says which files and rules are affected.
    """
    material = material_from_config(config["material"])
    problems = [
        str(problem)
        for name in SCHEMAS
        for problem in file_problems(config["experiments"][name], name, material)
    ]
    if not problems:
        return []
    heading = (
        f"measured data: {len(problems)} problem(s) in the files of config key experiments "
        "(read by rule measurements for Figures 9-11 and the misfit table); fix every one:"
    )
    return [heading, *problems]


def configured_slopes(config: Mapping) -> dict[str, float]:
    """Every slope angle of the config, keyed by where it is (``"fig03.zeta_deg"``, …)."""
    slopes = {
        f"{section}.{key}": config[section][key]
        for section, keys in {
            "fig02": ["zeta_deg"], "fig03": ["zeta_deg"], "fig04a": ["zeta_deg"],
            "fig04b": ["zeta_min_deg", "zeta_max_deg"], "cross_sections": ["zeta_deg"],
            "fig10": ["zeta_deg"], "fig11": ["zeta_deg"],
        }.items()
        for key in keys
    }
    slopes.update(
        {f"fig09.series[{i}].zeta_deg": s["zeta_deg"] for i, s in enumerate(config["fig09"]["series"])}
    )
    return slopes


def check_config(config: Mapping) -> None:
    """Check what the schema cannot: the material, and every slope within its (ζ₁, ζ₂).

    Raises ``ValueError`` naming the config key, so a bad config stops before any job runs.
    """
    try:
        material = material_from_config(config["material"])
    except ValueError as error:
        raise ValueError(f"config key material: {error}") from None
    for key, slope in configured_slopes(config).items():
        try:
            material.check_slope(slope)
        except ValueError as error:
            raise ValueError(f"config key {key}: {error}") from None


def cross_section_cases(sections: Mapping) -> list[dict]:
    """The channels of Figures 5–8 (config ``cross_sections``), each with its slope."""
    return [{**case, "zeta_deg": sections["zeta_deg"]} for case in sections["cases"]]


def full_rheology_cases(config: Mapping) -> dict[str, dict]:
    """The channels solved with the full rheology: those of Figures 5–8, 10 and 11, by name."""
    cases = {case["name"]: case for case in cross_section_cases(config["cross_sections"])}
    for figure in ("fig10", "fig11"):
        surface = config[figure]
        cases[figure] = {
            "name": figure,
            "eps": surface["h0_mm"] / surface["W_mm"],
            "zeta_deg": surface["zeta_deg"],
            "zeta_w_deg": surface["full_zeta_w_deg"],
        }
    return cases


def _public_functions(module: str) -> set[str]:
    source = Path(__file__).with_name(f"{module}.py").read_text(encoding="utf-8")
    return {
        node.name for node in ast.parse(source).body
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


def build_tables(rule: str, settings: Mapping, material: Mapping, inputs: Mapping[str, str]) -> dict:
    """The tables of the table rule ``rule``, keyed like the rule's named outputs."""
    builder = getattr(importlib.import_module(builder_module(rule)), rule)
    return builder(settings, material_from_config(material), inputs)
