# Figures: each declared once, in its own module of chuteflow.figures (FIGURES): the tables
# it reads, its config sections, its caption and its drawing. Drawn from tables only, and
# written as PDF and PNG.

FIGURE_TABLES = {name: figure_tables(name) for name in FIGURES}
FIGURE_CAPTIONS = {name: figure.caption_for(config) for name, figure in FIGURES.items()}

SUMMARY_TABLES = [
    rules.uf_checks.output.checks,
    rules.depth_averaged_convergence.output.convergence,
    rules.experiment_misfit.output.misfit,
    rules.experiment_fit.output.fit,
    rules.full_rheology_convergence.output.convergence,
]


rule figure:
    input:
        unpack(figure_inputs),
    output:
        pdf=f"{FIGURES_DIR}/{{figure}}.pdf",
        png=report(
            f"{FIGURES_DIR}/{{figure}}.png",
            caption="../report/figure.rst",
            category="Figures",
            labels={"figure": "{figure}"},
        ),
    log:
        "logs/figures/{figure}.log",
    benchmark:
        benchmark_file("figure_{figure}")
    wildcard_constraints:
        figure="|".join(FIGURES),
    conda:
        "../envs/chuteflow.yaml"
    params:
        **job_params(
            "figure",
            code_version=lambda wildcards: code_hash(FIGURE_CODE[wildcards.figure])[0],
        ),
        caption=lambda wildcards: FIGURE_CAPTIONS[wildcards.figure],
    shell:
        adapter("make_figure.py")


rule x4_animation:
    input:
        ANIMATION_CODE,
        viscous=FIGURE_TABLES["x4"]["viscous"],
        inviscid=FIGURE_TABLES["x4"]["inviscid"],
    output:
        gif=report(
            f"{FIGURES_DIR}/x4.gif",
            caption="../report/figure.rst",
            category="Figures",
            labels={"figure": "x4 animation"},
        ),
    log:
        "logs/figures/x4_animation.log",
    benchmark:
        benchmark_file("x4_animation")
    conda:
        "../envs/chuteflow.yaml"
    params:
        **job_params("x4_animation", fps=config["x4"]["animation_fps"]),
        caption=animation_caption(config),
    shell:
        adapter("make_animation.py")


MANIFEST_JOBS = manifest_jobs()


rule manifest:
    input:
        MANIFEST_CODE,
        all_outputs(),
        [job["benchmark"] for job in MANIFEST_JOBS],
    output:
        manifest="results/manifest.json",
    log:
        "logs/manifest.log",
    conda:
        "../envs/chuteflow.yaml"
    params:
        **job_params("manifest", jobs=MANIFEST_JOBS),
    shell:
        adapter("make_manifest.py")
