# Tables of the depth-averaged theory, Sections 4-5: Figures 2-5 and the u_f checks.


rule fig02_profiles:
    input:
        code=table_code("fig02_profiles"),
    output:
        profiles=f"{TABLES}/fig02_profiles.csv",
    log:
        "logs/tables/fig02_profiles.log",
    benchmark:
        benchmark_file("fig02_profiles")
    conda:
        "../envs/chuteflow.yaml"
    params:
        **job_params(
            "fig02_profiles",
            settings=config["fig02"],
            material=config["material"],
        ),
    shell:
        adapter("make_tables.py")


rule fig03_profiles:
    input:
        code=table_code("fig03_profiles"),
    output:
        profiles=f"{TABLES}/fig03_profiles.csv",
        slip_velocity=f"{TABLES}/fig03_slip_velocity.csv",
    log:
        "logs/tables/fig03_profiles.log",
    benchmark:
        benchmark_file("fig03_profiles")
    conda:
        "../envs/chuteflow.yaml"
    params:
        **job_params(
            "fig03_profiles",
            settings=config["fig03"],
            material=config["material"],
        ),
    shell:
        adapter("make_tables.py")


rule fig04a_critical_wall_friction:
    input:
        code=table_code("fig04a_critical_wall_friction"),
    output:
        critical=f"{TABLES}/fig04a_critical_wall_friction.csv",
    log:
        "logs/tables/fig04a_critical_wall_friction.log",
    benchmark:
        benchmark_file("fig04a_critical_wall_friction")
    conda:
        "../envs/chuteflow.yaml"
    params:
        **job_params(
            "fig04a_critical_wall_friction",
            settings=config["fig04a"],
            material=config["material"],
        ),
    shell:
        adapter("make_tables.py")


rule fig04b_critical_wall_friction:
    input:
        code=table_code("fig04b_critical_wall_friction"),
    output:
        critical=f"{TABLES}/fig04b_critical_wall_friction.csv",
    log:
        "logs/tables/fig04b_critical_wall_friction.log",
    benchmark:
        benchmark_file("fig04b_critical_wall_friction")
    conda:
        "../envs/chuteflow.yaml"
    params:
        **job_params(
            "fig04b_critical_wall_friction",
            settings=config["fig04b"],
            material=config["material"],
        ),
    shell:
        adapter("make_tables.py")


rule fig05_cross_sections:
    input:
        code=table_code("fig05_cross_sections"),
    output:
        fields=f"{TABLES}/fig05_fields.csv",
        profiles=f"{TABLES}/fig05_profiles.csv",
        cases=f"{TABLES}/fig05_cases.csv",
    log:
        "logs/tables/fig05_cross_sections.log",
    benchmark:
        benchmark_file("fig05_cross_sections")
    conda:
        "../envs/chuteflow.yaml"
    params:
        **job_params(
            "fig05_cross_sections",
            settings=config["cross_sections"],
            material=config["material"],
        ),
    shell:
        adapter("make_tables.py")


rule depth_averaged_convergence:
    input:
        code=table_code("depth_averaged_convergence"),
    output:
        convergence=f"{TABLES}/depth_averaged_convergence.csv",
    log:
        "logs/tables/depth_averaged_convergence.log",
    benchmark:
        benchmark_file("depth_averaged_convergence")
    conda:
        "../envs/chuteflow.yaml"
    params:
        **job_params(
            "depth_averaged_convergence",
            settings={
                **config["depth_averaged_convergence"],
                **config["cross_sections"],
            },
            material=config["material"],
        ),
    shell:
        adapter("make_tables.py")


rule uf_checks:
    input:
        code=table_code("uf_checks"),
        quoted="data/paper/quoted_uf.csv",
        full=case_tables("summary"),
    output:
        checks=report(
            f"{TABLES}/uf_checks.csv",
            caption="../report/uf_checks.rst",
            category="Tables",
        ),
    log:
        "logs/tables/uf_checks.log",
    benchmark:
        benchmark_file("uf_checks")
    conda:
        "../envs/chuteflow.yaml"
    params:
        **job_params(
            "uf_checks",
            settings={},
            material=config["material"],
        ),
    shell:
        adapter("make_tables.py")
