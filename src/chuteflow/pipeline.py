"""Glue between the Snakemake rules and the package.

``build_tables(rule, settings, material, inputs)`` runs the sweep behind one table rule and
``draw_figure(name, inputs)`` draws one figure from its tables.  The rules stay a few lines
long and every computation lives in a tested module.
"""

import math
from collections.abc import Callable, Mapping

import pandas as pd

from chuteflow import channel, comparison, experiments, figures, sweeps, validity
from chuteflow.materials import Material

Tables = dict[str, pd.DataFrame]

CASE_TABLES = ("convergence", "summary", "fields", "profiles", "depth_averaged", "width_averaged", "surface")
"""The tables :func:`chuteflow.comparison.full_rheology_case` writes for each channel."""


def material_from_config(overrides: Mapping[str, float]) -> Material:
    """Table 1 with the overrides of the config's ``material`` section."""
    return Material(**overrides)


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
    slopes.update(
        {f"validity_map.zeta_deg[{i}]": zeta for i, zeta in enumerate(config["validity_map"]["zeta_deg"])}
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
    try:
        validity_columns(config)
    except ValueError as error:
        raise ValueError(f"config key validity_map: {error}") from None


def _fig02(settings, material, inputs) -> Tables:
    return {
        "profiles": sweeps.profiles_by_aspect_ratio(
            settings["eps"], settings["zeta_deg"], settings["y_points"], material
        )
    }


def _fig03(settings, material, inputs) -> Tables:
    return {
        "profiles": sweeps.profiles_by_wall_friction(
            settings["eps"], settings["zeta_deg"], settings["zeta_w_deg"], settings["y_points"], material
        ),
        "slip_velocity": sweeps.slip_velocity_curve(
            settings["eps"],
            settings["zeta_deg"],
            settings["inset_zeta_w_max_deg"],
            settings["inset_points"],
            material,
        ),
    }


def _fig04a(settings, material, inputs) -> Tables:
    eps = sweeps.log_spaced(settings["eps_min"], settings["eps_max"], settings["points"])
    return {"critical": sweeps.critical_wall_friction_table(eps, [settings["zeta_deg"]], material)}


def _fig04b(settings, material, inputs) -> Tables:
    slopes = sweeps.evenly_spaced(settings["zeta_min_deg"], settings["zeta_max_deg"], settings["points"])
    return {"critical": sweeps.critical_wall_friction_table([settings["eps"]], slopes, material)}


def _fig05(settings, material, inputs) -> Tables:
    return sweeps.reconstructed_cross_sections(
        settings["cases"],
        settings["zeta_deg"],
        settings["y_points"],
        settings["z_points"],
        settings["profile_y_hat"],
        material,
    )


def _depth_averaged_convergence(settings, material, inputs) -> Tables:
    return {
        "convergence": sweeps.depth_averaged_convergence(
            settings["cases"], settings["zeta_deg"], settings["panels"], material
        )
    }


def _uf_checks(settings, material, inputs) -> Tables:
    quoted = pd.read_csv(inputs["quoted"])
    full = _concat(inputs["full"])
    return {"checks": comparison.uf_checks(quoted, full, material, settings["agreement"])}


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


def _concat(paths) -> pd.DataFrame:
    return pd.concat([pd.read_csv(path) for path in paths], ignore_index=True)


def _full_rheology_case(settings, material, inputs) -> Tables:
    return comparison.full_rheology_case(settings["case"], material=material, **settings["numerics"])


def _fig06(settings, material, inputs) -> Tables:
    return {name: _concat(inputs[name]) for name in ("fields", "profiles", "cases")}


def _fig07(settings, material, inputs) -> Tables:
    full = [pd.read_csv(path) for path in inputs["full"]]
    return {
        "profiles": comparison.depth_averaged_comparison(
            cross_section_cases(settings), full, "y_hat", settings["y_points"], material
        )
    }


def _fig08(settings, material, inputs) -> Tables:
    full = [pd.read_csv(path) for path in inputs["full"]]
    return {
        "profiles": comparison.depth_averaged_comparison(
            cross_section_cases(settings), full, "z_hat", settings["z_points"], material
        )
    }


def _full_rheology_convergence(settings, material, inputs) -> Tables:
    return {"convergence": _concat(inputs["convergence"])}


def _surface_velocity(settings, material, inputs) -> Tables:
    depth_averaged = channel.surface_velocity_table(
        settings["W_mm"], settings["h0_mm"], settings["zeta_deg"], settings["zeta_w_deg"],
        settings["y_points"], material,
    )
    return {
        "surface": comparison.surface_velocity_comparison(
            depth_averaged, pd.read_csv(inputs["full"]), settings["full_zeta_w_deg"],
            pd.read_csv(inputs["measured"]), material,
        )
    }


def _measurements(settings, material, inputs) -> Tables:
    """Validated copies of the measured-data files; empty tables where none is supplied."""
    return {
        name: experiments.check_slopes(experiments.load_measurements(inputs[name], name), material)
        if name in inputs
        else experiments.empty_measurements(name)
        for name in experiments.SCHEMAS
    }


def _fig09(settings, material, inputs) -> Tables:
    measured = pd.read_csv(inputs["measured"])
    series = [(s["W_mm"], s["zeta_deg"]) for s in settings["series"]]
    series += [
        pair for pair in measured[["W_mm", "zeta_deg"]].drop_duplicates().itertuples(index=False, name=None)
        if pair not in series
    ]
    h0_mm = sweeps.evenly_spaced(settings["h0_min_mm"], settings["h0_max_mm"], settings["points"])
    return {"flux": channel.mass_flux_table(series, h0_mm, settings["zeta_w_deg"], material)}


def _experiment_misfit(settings, material, inputs) -> Tables:
    misfits = [
        misfit(table, material, settings["zeta_w_deg"])
        for misfit, table in (
            (experiments.mass_flux_misfit, pd.read_csv(inputs["mass_flux"])),
            (experiments.surface_velocity_misfit, pd.read_csv(inputs["surface_velocity"])),
        )
        if len(table)
    ]
    columns = ["quantity", "W_mm", "zeta_deg", "h0_mm", "zeta_w_deg", "points", "points_excluded",
               "rms_rel_misfit_viscous", "rms_rel_misfit_inviscid"]
    return {"misfit": pd.concat(misfits, ignore_index=True) if misfits else pd.DataFrame(columns=columns)}


def validity_columns(config: Mapping) -> dict[tuple[str, str], dict]:
    """The columns of the Figure X6 map, keyed by (wall, ζ) as written in their job paths.

    Each (wall, ζ) of ``validity_map`` holds the ε grid of :func:`validity.aspect_ratios`,
    solved on ``validity_map.levels``. The channels of ``cross_sections`` (the cases the paper
    quotes) are added, or replace the grid point they fall on, solved on the
    ``full_rheology`` levels as in ``uf_checks``; a channel whose wall type is not on the map
    gets a column of its own. The values are the settings of each column job.
    """
    grid = config["validity_map"]
    eps = validity.aspect_ratios(grid["eps_min"], grid["eps_max"], grid["eps_per_decade"])
    points = {
        (validity.wall_name(validity.wall_angle(str(wall))), float(zeta)): {
            value: {"eps": value, "levels": list(grid["levels"]), "case": ""} for value in eps
        }
        for wall in grid["walls"]
        for zeta in grid["zeta_deg"]
    }
    for case in cross_section_cases(config["cross_sections"]):
        column = points.setdefault((validity.wall_name(case["zeta_w_deg"]), float(case["zeta_deg"])), {})
        on_grid = [value for value in column if math.isclose(value, case["eps"], rel_tol=1e-12)]
        for value in on_grid:
            del column[value]
        column[case["eps"]] = {
            "eps": case["eps"], "levels": list(config["full_rheology"]["levels"]), "case": case["name"]
        }
    return {
        (wall, str(zeta)): {
            "wall": wall, "zeta_deg": zeta, "points": sorted(column.values(), key=lambda p: p["eps"]),
            "regularisation": config["full_rheology"]["regularisation"], "y_points": grid["y_points"],
        }
        for (wall, zeta), column in points.items()
    }


def _validity_column(settings, material, inputs) -> Tables:
    return {"column": validity.column_table(material=material, **settings)}


def _x6_validity_map(settings, material, inputs) -> Tables:
    table = validity.map_table(
        [pd.read_csv(path, dtype={"wall": str, "case": str}) for path in inputs["columns"]]
    )
    validity.check_quoted_cases(table, pd.read_csv(inputs["uf_checks"]))
    channels = pd.DataFrame(settings["channels"])
    return {"validity_map": table, "channels": channels.assign(eps=channels["h0_mm"] / channels["W_mm"])}


TABLE_BUILDERS: dict[str, Callable[..., Tables]] = {
    "fig02_profiles": _fig02,
    "fig03_profiles": _fig03,
    "fig04a_critical_wall_friction": _fig04a,
    "fig04b_critical_wall_friction": _fig04b,
    "fig05_cross_sections": _fig05,
    "depth_averaged_convergence": _depth_averaged_convergence,
    "uf_checks": _uf_checks,
    "measurements": _measurements,
    "full_rheology_case": _full_rheology_case,
    "fig06_cross_sections": _fig06,
    "fig07_depth_averaged": _fig07,
    "fig08_width_averaged": _fig08,
    "full_rheology_convergence": _full_rheology_convergence,
    "surface_velocity": _surface_velocity,
    "fig09_mass_flux": _fig09,
    "experiment_misfit": _experiment_misfit,
    "validity_column": _validity_column,
    "x6_validity_map": _x6_validity_map,
}


FIGURES: dict[str, Callable[..., object]] = {
    "fig02": figures.figure_02,
    "fig03": figures.figure_03,
    "fig04": figures.figure_04,
    "fig05": figures.figure_05,
    "fig06": figures.figure_06,
    "fig07": figures.figure_07,
    "fig08": figures.figure_08,
    "fig09": figures.figure_09,
    "fig10": figures.figure_10,
    "fig11": figures.figure_11,
    "x6": figures.figure_x6,
}


def build_tables(rule: str, settings: Mapping, material: Mapping, inputs: Mapping[str, str]) -> Tables:
    """The tables of the table rule ``rule``, keyed like the rule's named outputs."""
    if rule not in TABLE_BUILDERS:
        raise ValueError(f"rule = {rule!r} is not one of {sorted(TABLE_BUILDERS)}")
    return TABLE_BUILDERS[rule](settings, material_from_config(material), inputs)


def draw_figure(name: str, inputs: Mapping[str, str]):
    """The figure ``name`` drawn from the tables ``inputs`` (keyword → path)."""
    if name not in FIGURES:
        raise ValueError(f"figure = {name!r} is not one of {sorted(FIGURES)}")
    return FIGURES[name](**inputs)
