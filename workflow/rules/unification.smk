# Figure X5, beyond the paper: one wall law for the depth-averaged theory and the full mu(I)
# rheology? (the open question at the end of Section 7), in the channels of Figures 10 and 11.


rule x5_wall_law:
    input:
        code=table_code("x5_wall_law"),
    output:
        wall_law=report(
            f"{TABLES}/x5_wall_law.csv",
            caption="../report/wall_law.rst",
            category="Tables",
        ),
        profiles=f"{TABLES}/x5_profiles.csv",
        sweep=f"{TABLES}/x5_sweep.csv",
    log:
        "logs/tables/x5_wall_law.log",
    benchmark:
        benchmark_file("x5_wall_law")
    conda:
        "../envs/chuteflow.yaml"
    params:
        **job_params(
            "x5_wall_law",
            settings=X5_SETTINGS,
            material=config["material"],
        ),
    shell:
        adapter("make_tables.py")
