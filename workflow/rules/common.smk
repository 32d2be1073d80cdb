import json
import shlex
import sys
from pathlib import Path

from snakemake.settings.types import DeploymentMethod
from snakemake.utils import validate

# Jobs and the workflow itself run the package from this repository's src/, the same files
# that the rules list as code inputs.
SOURCES = "src"
sys.path.insert(0, str(Path(workflow.basedir).parent / SOURCES))

from chuteflow.figures import FIGURES
from chuteflow.figures.x4 import animation_caption
from chuteflow.reproducibility.import_graph import module_files, script_imports
from chuteflow.reproducibility.provenance import code_hash
from chuteflow.pipeline import (
    CASE_TABLES,
    RESOLUTION_NAMES,
    builder_module,
    experimental_channels,
    full_rheology_cases,
    run_name,
    unsteady_cases,
)
from chuteflow.pipeline.config import (
    check_config,
    coerce_config_values,
    measured_data_problems,
)

coerce_config_values(config)
validate(config, schema="../schemas/config.schema.yaml")
CHECKED_CONFIG = check_config(config)
MEASURED_DATA_PROBLEMS = measured_data_problems(config)
if MEASURED_DATA_PROBLEMS:
    raise ValueError("\n".join(MEASURED_DATA_PROBLEMS))

TABLES = "results/tables"
FIGURES_DIR = "results/figures"
BENCHMARKS = "logs/benchmarks"
CASES = "results/cases"
UNSTEADY = "results/unsteady"
VALIDITY = "results/validity"
SCRIPTS = "workflow/scripts"
FULL_CASES = full_rheology_cases(config)
CROSS_SECTION_CASES = [case["name"] for case in config["cross_sections"]["cases"]]
UNSTEADY_CASES = unsteady_cases(config)
VALIDITY_COLUMNS = CHECKED_CONFIG.validity_columns
X5_SETTINGS = CHECKED_CONFIG.x5_settings


def code(script, *modules):
    """The code a job runs: ``script`` and the package sources it and ``modules`` import, directly or not.

    Derived from the import graph, so a job re-runs exactly when code it runs changes.
    """
    path = f"{SCRIPTS}/{script}"
    return [path] + module_files([*script_imports(path, SOURCES), *modules], SOURCES)


# The Python of the jobs (:func:`adapter`): that of the job's conda environment under
# --use-conda (each job has one), as Snakemake picks it for a script, else Snakemake's own. It
# is given to every job's shell as CHUTEFLOW_JOB_PYTHON, ahead of the command (with Snakemake's
# own prefix, the shell's strict mode): in the command, its path would re-run every job when
# Snakemake is started another way (`.venv/bin/snakemake` runs python3, `python -m snakemake`
# python), since Snakemake re-runs a job whose command changed.
JOB_PYTHON = (
    "python"
    if DeploymentMethod.CONDA in workflow.deployment_settings.deployment_method
    else sys.executable
)
# The commands are bash's (the strict mode, the here-string of :func:`adapter`), the shell
# Snakemake runs them with.
shell.prefix(f"set -euo pipefail; CHUTEFLOW_JOB_PYTHON={shlex.quote(JOB_PYTHON)}; ")


def adapter(script):
    """The shell command of a job run by the adapter ``script`` (workflow/scripts): its
    arguments (the params ``job`` of :func:`job_params`) on its standard input, its output and
    tracebacks to its log.

    A ``shell:`` command, not ``script:``: Snakemake's script preamble imports Snakemake into
    every job to unpickle its arguments, about 0.09 s of CPU a job (twelve empty jobs, four
    interleaved pairs, 2026-12-25: 1.45 s as shell commands against 2.5 s through ``script:``,
    ``machine_unit_s`` 0.9).  On standard input, not as an argument, because an argument holds
    at most 128 KiB (the manifest's are 0.1 MB and grow with the jobs).
    """
    return f'"$CHUTEFLOW_JOB_PYTHON" {SCRIPTS}/{script} <<< {{params.job:q}} > {{log:q}} 2>&1'


def job_params(rule_name, **params):
    """The params of the job of ``rule_name`` that runs an :func:`adapter`: ``params`` (each a
    value or a function of the wildcards), and ``job``, the job's arguments as one JSON text,
    its rule's name (a table job's builder), wildcards, named inputs but ``code`` (the sources
    it runs, inputs so that an edit re-runs it), named outputs, and the values of ``params``.
    """

    def job(wildcards, input, output):
        values = {
            name: value(wildcards) if callable(value) else value
            for name, value in params.items()
        }
        return json.dumps(
            {
                "rule": rule_name,
                "wildcards": dict(wildcards.items()),
                "input": {
                    name: files for name, files in input.items() if name != "code"
                },
                "output": dict(output.items()),
                "params": values,
            }
        )

    return {**params, "job": job}


def table_code(rule_name):
    """The package sources of a job of the table rule ``rule_name``."""
    return code("make_tables.py", builder_module(rule_name))


FIGURE_CODE = {
    name: code("make_figure.py", figure.module) for name, figure in FIGURES.items()
}
"""The code of each figure's job: the adapter and the figure's own module, with their imports."""
MANIFEST_CODE = code("make_manifest.py")
ANIMATION_CODE = code("make_animation.py")


def case_tables(table, cases=CROSS_SECTION_CASES):
    """The per-case full-rheology table ``table`` of each of ``cases``."""
    return expand(f"{CASES}/{{case}}/{table}.csv", case=cases)


def unsteady_runs(rule_name):
    """The netCDF files of every case of the time-dependent run rule ``rule_name``, by resolution."""
    outputs = getattr(rules, rule_name).output
    return {
        level: [
            getattr(outputs, run_name(case, level))
            for case in UNSTEADY_CASES[rule_name]
        ]
        for level in RESOLUTION_NAMES
    }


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
    """Points and numerics of the Figure X6 column (``wildcards.wall``, ``wildcards.slope``)."""
    return VALIDITY_COLUMNS[(wildcards.wall, wildcards.slope)]


def validity_column_tables():
    """The table of every column of the Figure X6 map."""
    return [
        path
        for wall, slope in VALIDITY_COLUMNS
        for path in expand(rules.validity_column.output.column, wall=wall, slope=slope)
    ]


def validity_channels():
    """The experimental channels of Figures 10-11, marked on Figure X6."""
    return [
        {"channel": figure, **channel}
        for figure, channel in experimental_channels(config).items()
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


def table_path(figure, table):
    """The path of the ``table`` that ``figure`` declares: the named output of the rule that
    makes it, with its wildcards filled in."""
    if not hasattr(rules, table.rule):
        raise ValueError(
            f"figure {figure!r} reads a table of rule {table.rule!r}, which is no rule"
        )
    outputs = getattr(rules, table.rule).output
    if not hasattr(outputs, table.output):
        raise ValueError(
            f"figure {figure!r} reads output {table.output!r} of rule {table.rule!r}, "
            f"whose outputs are {list(outputs.keys())}"
        )
    return expand(getattr(outputs, table.output), **dict(table.wildcards))[0]


def figure_tables(name):
    """The tables figure ``name`` declares, by keyword: {keyword: path}."""
    return {key: table_path(name, table) for key, table in FIGURES[name].tables.items()}


def figure_inputs(wildcards):
    """The code and the named tables of the job of figure ``wildcards.figure``."""
    return {"code": FIGURE_CODE[wildcards.figure], **FIGURE_TABLES[wildcards.figure]}


def all_outputs():
    """Every figure (PDF and PNG) and the summary tables."""
    figures = expand(
        f"{FIGURES_DIR}/{{figure}}.{{ext}}",
        figure=sorted(FIGURES),
        ext=["pdf", "png"],
    )
    return figures + SUMMARY_TABLES + [str(path) for path in rules.x4_animation.output]


WILDCARD_RULES = {
    "figure",
    "full_rheology_case",
    "surface_velocity",
    "validity_column",
}
NON_TABLE_RULES = {"all", "manifest", "x4_animation"}


def table_rules():
    """Names of the table rules without wildcards (one job each)."""
    return sorted(
        job_rule.name
        for job_rule in workflow.rules
        if job_rule.name not in WILDCARD_RULES | NON_TABLE_RULES
    )


def benchmark_of(job_rule, **wildcards):
    """The benchmark file of the job of ``job_rule`` with ``wildcards``, from the rule itself."""
    return expand(job_rule.benchmark, **wildcards)[0]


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
            "code": table_code(name),
            "benchmark": benchmark_of(getattr(rules, name)),
        }
        for name in table_rules()
    ]
    jobs += [
        {
            "rule": "full_rheology_case",
            "outputs": expand(list(rules.full_rheology_case.output), case=case),
            "settings": case_settings(case),
            "code": table_code("full_rheology_case"),
            "benchmark": benchmark_of(rules.full_rheology_case, case=case),
        }
        for case in FULL_CASES
    ]
    jobs += [
        {
            "rule": "surface_velocity",
            "outputs": expand(list(rules.surface_velocity.output), figure=figure),
            "settings": config[figure],
            "code": table_code("surface_velocity"),
            "benchmark": benchmark_of(rules.surface_velocity, figure=figure),
        }
        for figure in ("fig10", "fig11")
    ]
    jobs.append(
        {
            "rule": "x4_animation",
            "outputs": [str(path) for path in rules.x4_animation.output],
            "settings": {"fps": config["x4"]["animation_fps"]},
            "code": ANIMATION_CODE,
            "benchmark": benchmark_of(rules.x4_animation),
        }
    )
    jobs += [
        {
            "rule": "validity_column",
            "outputs": expand(
                list(rules.validity_column.output), wall=wall, slope=slope
            ),
            "settings": VALIDITY_COLUMNS[(wall, slope)],
            "code": table_code("validity_column"),
            "benchmark": benchmark_of(rules.validity_column, wall=wall, slope=slope),
        }
        for wall, slope in VALIDITY_COLUMNS
    ]
    jobs += [
        {
            "rule": "figure",
            "outputs": expand(f"{FIGURES_DIR}/{figure}.{{ext}}", ext=["pdf", "png"]),
            "settings": {
                "tables": FIGURE_TABLES[figure],
                "settings": FIGURES[figure].settings(config),
            },
            "code": FIGURE_CODE[figure],
            "benchmark": benchmark_of(rules.figure, figure=figure),
        }
        for figure in sorted(FIGURES)
    ]
    return jobs
