from pathlib import Path

from snakemake.utils import validate

validate(config, schema="../schemas/config.schema.yaml")

TABLES = "results/tables"
FIGURES = "results/figures"
BENCHMARKS = "logs/benchmarks"


def package_code(*modules):
    """Source files of chuteflow modules: a rule that lists them re-runs when they change."""
    return [
        f"src/chuteflow/{module}.py" for module in ("_checks", "materials", *modules)
    ]


DEPTH_AVERAGED_CODE = package_code("friction", "depth_averaged", "bagnold", "sweeps")
EXPERIMENT_CODE = DEPTH_AVERAGED_CODE + package_code("channel", "experiments")
FIGURE_CODE = package_code("figures", "artefacts")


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


def table_rules():
    """Names of the rules that write tables (all but the figure, manifest and target rules)."""
    return sorted(
        job_rule.name
        for job_rule in workflow.rules
        if job_rule.name not in {"all", "figure", "manifest"}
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
