# Section 6: the full mu(I) cross-section, one job per channel, and the tables of Figures 6-8, 10-11.


rule full_rheology_case:
    input:
        code=table_code("full_rheology_case"),
    output:
        **{name: f"{CASES}/{{case}}/{name}.csv" for name in CASE_TABLES},
    log:
        "logs/cases/{case}.log",
    benchmark:
        benchmark_file("full_rheology_case_{case}")
    wildcard_constraints:
        case="|".join(FULL_CASES),
    conda:
        "../envs/chuteflow.yaml"
    params:
        **job_params(
            "full_rheology_case",
            settings=full_case_settings,
            material=config["material"],
        ),
    shell:
        adapter("make_tables.py")


rule fig06_cross_sections:
    input:
        code=table_code("fig06_cross_sections"),
        fields=case_tables("fields"),
        profiles=case_tables("profiles"),
        cases=case_tables("summary"),
    output:
        fields=f"{TABLES}/fig06_fields.csv",
        profiles=f"{TABLES}/fig06_profiles.csv",
        cases=f"{TABLES}/fig06_cases.csv",
    log:
        "logs/tables/fig06_cross_sections.log",
    benchmark:
        benchmark_file("fig06_cross_sections")
    conda:
        "../envs/chuteflow.yaml"
    params:
        **job_params(
            "fig06_cross_sections",
            settings={},
            material=config["material"],
        ),
    shell:
        adapter("make_tables.py")


rule fig07_depth_averaged:
    input:
        code=table_code("fig07_depth_averaged"),
        full=case_tables("depth_averaged"),
    output:
        profiles=f"{TABLES}/fig07_depth_averaged.csv",
    log:
        "logs/tables/fig07_depth_averaged.log",
    benchmark:
        benchmark_file("fig07_depth_averaged")
    conda:
        "../envs/chuteflow.yaml"
    params:
        **job_params(
            "fig07_depth_averaged",
            settings=config["cross_sections"],
            material=config["material"],
        ),
    shell:
        adapter("make_tables.py")


rule fig08_width_averaged:
    input:
        code=table_code("fig08_width_averaged"),
        full=case_tables("width_averaged"),
    output:
        profiles=f"{TABLES}/fig08_width_averaged.csv",
    log:
        "logs/tables/fig08_width_averaged.log",
    benchmark:
        benchmark_file("fig08_width_averaged")
    conda:
        "../envs/chuteflow.yaml"
    params:
        **job_params(
            "fig08_width_averaged",
            settings=config["cross_sections"],
            material=config["material"],
        ),
    shell:
        adapter("make_tables.py")


rule full_rheology_convergence:
    input:
        code=table_code("full_rheology_convergence"),
        convergence=case_tables("convergence", FULL_CASES),
    output:
        convergence=report(
            f"{TABLES}/full_rheology_convergence.csv",
            caption="../report/convergence.rst",
            category="Tables",
        ),
    log:
        "logs/tables/full_rheology_convergence.log",
    benchmark:
        benchmark_file("full_rheology_convergence")
    conda:
        "../envs/chuteflow.yaml"
    params:
        **job_params(
            "full_rheology_convergence",
            settings={},
            material=config["material"],
        ),
    shell:
        adapter("make_tables.py")


rule surface_velocity:
    input:
        code=table_code("surface_velocity"),
        full=f"{CASES}/{{figure}}/surface.csv",
        measured=rules.measurements.output.surface_velocity,
    output:
        surface=f"{TABLES}/{{figure}}_surface_velocity.csv",
    log:
        "logs/tables/{figure}_surface_velocity.log",
    benchmark:
        benchmark_file("surface_velocity_{figure}")
    wildcard_constraints:
        figure="fig1[01]",
    conda:
        "../envs/chuteflow.yaml"
    params:
        **job_params(
            "surface_velocity",
            settings=lambda wildcards: config[wildcards.figure],
            material=config["material"],
        ),
    shell:
        adapter("make_tables.py")
