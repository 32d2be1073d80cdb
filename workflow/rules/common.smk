from pathlib import Path

from snakemake.utils import validate

from chuteflow.figures import caption
from chuteflow.pipeline import (
    CASE_TABLES,
    check_config,
    full_rheology_cases,
    validity_columns,
)

validate(config, schema="../schemas/config.schema.yaml")
check_config(config)

TABLES = "results/tables"
FIGURES = "results/figures"
BENCHMARKS = "logs/benchmarks"
CASES = "results/cases"
VALIDITY = "results/validity"
FULL_CASES = full_rheology_cases(config)
CROSS_SECTION_CASES = [case["name"] for case in config["cross_sections"]["cases"]]
VALIDITY_COLUMNS = validity_columns(config)


def package_code(*modules):
    """Source files of chuteflow modules: a rule that lists them re-runs when they change."""
    return [
        f"src/chuteflow/{module}.py" for module in ("_checks", "materials", *modules)
    ]


DEPTH_AVERAGED_CODE = package_code("friction", "depth_averaged", "bagnold", "sweeps")
EXPERIMENT_CODE = DEPTH_AVERAGED_CODE + package_code("channel", "experiments")
FULL_SOLVER_CODE = package_code("full_rheology", "full_rheology_fem", "comparison")
FULL_RHEOLOGY_CODE = DEPTH_AVERAGED_CODE + FULL_SOLVER_CODE
FIGURE_CODE = package_code("figures", "artefacts")
VALIDITY_CODE = FULL_RHEOLOGY_CODE + package_code("validity")


def case_tables(table, cases=CROSS_SECTION_CASES):
    """The per-case full-rheology table ``table`` of each of ``cases``."""
    return expand(f"{CASES}/{{case}}/{table}.csv", case=cases)


def full_case_settings(wildcards):
    """Parameters of the full-rheology solve of channel ``wildcards.case``."""
    return case_settings(wildcards.case)


def case_settings(case):
    """Parameters of the full-rheology solve of channel ``case``."""
    sections = config["cross_sections"]
    return {
        "case": FULL_CASES[case],
        "numerics": {
            **config["full_rheology"],
            "y_points": sections["y_points"],
            "z_points": sections["z_points"],
            "profile_y_hat": sections["profile_y_hat"],
        },
    }


def validity_column_settings(wildcards):
    """Points and numerics of the Figure X6 column (``wildcards.wall``, ``wildcards.zeta``)."""
    return VALIDITY_COLUMNS[(wildcards.wall, wildcards.zeta)]


def validity_column_tables():
    """The table of every column of the Figure X6 map."""
    return [
        f"{VALIDITY}/wall~{wall}/zeta~{zeta}.csv" for wall, zeta in VALIDITY_COLUMNS
    ]


def validity_channels():
    """The experimental channels of Figures 10-11, marked on Figure X6."""
    return [
        {
            "channel": figure,
            **{key: config[figure][key] for key in ("W_mm", "h0_mm", "zeta_deg")},
        }
        for figure in ("fig10", "fig11")
    ]


def benchmark_file(rule_name):
    """Where Snakemake records the wall time of a job of ``rule_name``."""
    return f"{BENCHMARKS}/{rule_name}.tsv"


def measured_files(wildcards):
    """The measured-data files of the config that exist: {"mass_flux": path, ...}."""
    files = {
        name: config["experiments"][name] for name in ("mass_flux", "surface_velocity")
    }
    return {name: path for name, path in files.items() if Path(path).is_file()}


def figure_tables(wildcards):
    """The named tables that figure `wildcards.figure` is drawn from."""
    return FIGURE_TABLES[wildcards.figure]


def all_outputs():
    """Every figure (PDF and PNG) and the summary tables."""
    figures = expand(
        f"{FIGURES}/{{figure}}.{{ext}}",
        figure=sorted(FIGURE_TABLES),
        ext=["pdf", "png"],
    )
    return figures + SUMMARY_TABLES


WILDCARD_RULES = {"figure", "full_rheology_case", "surface_velocity", "validity_column"}


def table_rules():
    """Names of the table rules without wildcards (one job each)."""
    return sorted(
        job_rule.name
        for job_rule in workflow.rules
        if job_rule.name not in WILDCARD_RULES | {"all", "manifest"}
    )


def manifest_jobs():
    """Rule, outputs, config values and benchmark file of every job behind the artefacts."""
    jobs = [
        {
            "rule": name,
            "outputs": [str(path) for path in getattr(rules, name).output],
            "settings": {
                "settings": getattr(rules, name).params.settings,
                "material": getattr(rules, name).params.material,
            },
            "benchmark": benchmark_file(name),
        }
        for name in table_rules()
    ]
    jobs += [
        {
            "rule": "full_rheology_case",
            "outputs": expand(list(rules.full_rheology_case.output), case=case),
            "settings": case_settings(case),
            "benchmark": benchmark_file(f"full_rheology_case_{case}"),
        }
        for case in FULL_CASES
    ]
    jobs += [
        {
            "rule": "surface_velocity",
            "outputs": expand(list(rules.surface_velocity.output), figure=figure),
            "settings": config[figure],
            "benchmark": benchmark_file(f"surface_velocity_{figure}"),
        }
        for figure in ("fig10", "fig11")
    ]
    jobs += [
        {
            "rule": "validity_column",
            "outputs": expand(list(rules.validity_column.output), wall=wall, zeta=zeta),
            "settings": VALIDITY_COLUMNS[(wall, zeta)],
            "benchmark": benchmark_file(f"validity_column_wall~{wall}_zeta~{zeta}"),
        }
        for wall, zeta in VALIDITY_COLUMNS
    ]
    jobs += [
        {
            "rule": "figure",
            "outputs": expand(f"{FIGURES}/{figure}.{{ext}}", ext=["pdf", "png"]),
            "settings": {
                "tables": {
                    key: str(path) for key, path in FIGURE_TABLES[figure].items()
                }
            },
            "benchmark": benchmark_file(f"figure_{figure}"),
        }
        for figure in sorted(FIGURE_TABLES)
    ]
    return jobs
