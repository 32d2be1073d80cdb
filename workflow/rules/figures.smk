# Figures: each is drawn from tables only, and written as PDF and PNG.

FIGURE_TABLES = {
    "fig02": {"profiles": rules.fig02_profiles.output.profiles},
    "fig03": dict(rules.fig03_profiles.output.items()),
    "fig04": {
        "against_eps": rules.fig04a_critical_wall_friction.output.critical,
        "against_slope": rules.fig04b_critical_wall_friction.output.critical,
    },
    "fig05": dict(rules.fig05_cross_sections.output.items()),
    "fig06": dict(rules.fig06_cross_sections.output.items()),
    "fig07": {"profiles": rules.fig07_depth_averaged.output.profiles},
    "fig08": {"profiles": rules.fig08_width_averaged.output.profiles},
    "fig10": {"surface": f"{TABLES}/fig10_surface_velocity.csv"},
    "fig11": {"surface": f"{TABLES}/fig11_surface_velocity.csv"},
    "fig09": {
        "flux": rules.fig09_mass_flux.output.flux,
        "measured": rules.measurements.output.mass_flux,
    },
    **UNSTEADY_FIGURE_TABLES,
    "x5": dict(rules.x5_wall_law.output.items()),
    "x6": dict(rules.x6_validity_map.output.items()),
}

SUMMARY_TABLES = [
    rules.uf_checks.output.checks,
    rules.depth_averaged_convergence.output.convergence,
    rules.experiment_misfit.output.misfit,
    rules.experiment_fit.output.fit,
    rules.full_rheology_convergence.output.convergence,
]


rule figure:
    input:
        FIGURE_CODE,
        unpack(figure_tables),
    output:
        pdf=f"{FIGURES}/{{figure}}.pdf",
        png=report(
            f"{FIGURES}/{{figure}}.png",
            caption="../report/figure.rst",
            category="Figures",
            labels={"figure": "{figure}"},
        ),
    log:
        "logs/figures/{figure}.log",
    benchmark:
        benchmark_file("figure_{figure}")
    wildcard_constraints:
        figure="fig[0-9][0-9]|x[0-9]",
    conda:
        "../envs/chuteflow.yaml"
    params:
        caption=lambda wildcards: caption(wildcards.figure, config),
        code_version=code_hash(FIGURE_CODE)[0],
    script:
        "../scripts/make_figure.py"


MANIFEST_JOBS = manifest_jobs()


rule manifest:
    input:
        MANIFEST_CODE,
        all_outputs(),
        [job["benchmark"] for job in MANIFEST_JOBS],
    output:
        "results/manifest.json",
    log:
        "logs/manifest.log",
    conda:
        "../envs/chuteflow.yaml"
    params:
        jobs=MANIFEST_JOBS,
    script:
        "../scripts/make_manifest.py"
