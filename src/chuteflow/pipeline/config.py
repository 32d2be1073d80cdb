"""Checks of the pipeline's config and measured data, run when the workflow is parsed, before any job.

The schema (``workflow/schemas/config.schema.yaml``) checks keys, types and ranges; these
functions check what it cannot, and turn command-line overrides into values first.
"""

from collections.abc import Mapping
from dataclasses import dataclass

import yaml

from chuteflow.base.checks import number_as_written
from chuteflow.measured.schemas import SCHEMAS, file_problems
from chuteflow.pipeline import material_from_config, validity_columns, x5_settings


def coerce_config_values(config: dict) -> dict:
    """Turn the numbers, booleans and nulls that arrived as text back into values, in place.

    ``snakemake --config 'fig03={"slope_deg": 28.0}'`` hands nested values over as strings
    (``'28.0'``), and YAML itself reads ``5e-3`` as text; each string that spells a number
    (:func:`~chuteflow.base.checks.number_as_written`), a boolean or null is replaced by that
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
                parsed = number_as_written(yaml.safe_load(value))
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
        str(problem) for name in SCHEMAS for problem in file_problems(config["experiments"][name], name, material)
    ]
    if not problems:
        return []
    heading = (
        f"measured data: {len(problems)} problem(s) in the files of config key experiments "
        "(read by rule measurements for Figures 9-11 and the misfit table); fix every one:"
    )
    return [heading, *problems]


def configured_slopes(config: Mapping) -> dict[str, float]:
    """Every slope angle of the config, keyed by where it is (``"fig03.slope_deg"``, …)."""
    slopes = {
        f"{section}.{key}": config[section][key]
        for section, keys in {
            "fig02": ["slope_deg"],
            "fig03": ["slope_deg"],
            "fig04a": ["slope_deg"],
            "fig04b": ["slope_min_deg", "slope_max_deg"],
            "cross_sections": ["slope_deg"],
            "fig10": ["slope_deg"],
            "fig11": ["slope_deg"],
        }.items()
        for key in keys
    }
    slopes.update({f"fig09.series[{i}].slope_deg": s["slope_deg"] for i, s in enumerate(config["fig09"]["series"])})
    slopes.update({f"x1.channels[{i}].slope_deg": c["slope_deg"] for i, c in enumerate(config["x1"]["channels"])})
    slopes.update({f"{section}.slope_deg": config[section]["slope_deg"] for section in ("x2", "x3", "x4")})
    slopes.update(
        {f"validity_map.slope_deg[{i}]": slope for i, slope in enumerate(config["validity_map"]["slope_deg"])}
    )
    return slopes


@dataclass(frozen=True)
class CheckedConfig:
    """What :func:`check_config` derives from the config to check it, for the workflow to plan with."""

    validity_columns: dict[tuple[str, str], dict]
    """The columns of the Figure X6 map (:func:`~chuteflow.pipeline.validity_columns`)."""
    x5_settings: dict
    """The settings of Figure X5 (:func:`~chuteflow.pipeline.x5_settings`)."""


def check_config(config: Mapping) -> CheckedConfig:
    """Check what the schema cannot: the material, every slope within its (ζ₁, ζ₂), the X6 map
    and the walls and ranges of X5.

    Raises ``ValueError`` naming the config key, so a bad config stops before any job runs.
    Returns the X6 columns and X5 settings built on the way, so they are built once.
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
    try:
        columns = validity_columns(config)
    except ValueError as error:
        raise ValueError(f"config key validity_map: {error}") from None
    try:
        x5 = x5_settings(config)
    except ValueError as error:
        raise ValueError(f"config key {error}") from None
    return CheckedConfig(validity_columns=columns, x5_settings=x5)
