# Figure X6, beyond the paper: where the depth-averaged theory agrees with the full mu(I)
# rheology. One job per (wall, slope) column of the map, keyed by its parameter values.


rule validity_column:
    input:
        code=table_code("validity_column"),
    output:
        column=f"{VALIDITY}/wall~{{wall}}/slope~{{slope}}.csv",
    log:
        "logs/validity/wall~{wall}/slope~{slope}.log",
    benchmark:
        benchmark_file("validity_column_wall~{wall}_slope~{slope}")
    wildcard_constraints:
        wall="no-slip|[0-9.]+",
        slope="[0-9.]+",
    conda:
        "../envs/chuteflow.yaml"
    params:
        **job_params(
            "validity_column",
            settings=validity_column_settings,
            material=config["material"],
        ),
    shell:
        adapter("make_tables.py")


rule x6_validity_map:
    input:
        code=table_code("x6_validity_map"),
        columns=validity_column_tables(),
        uf_checks=rules.uf_checks.output.checks,
    output:
        validity_map=report(
            f"{TABLES}/x6_validity_map.csv",
            caption="../report/validity_map.rst",
            category="Tables",
        ),
        channels=f"{TABLES}/x6_channels.csv",
    log:
        "logs/tables/x6_validity_map.log",
    benchmark:
        benchmark_file("x6_validity_map")
    conda:
        "../envs/chuteflow.yaml"
    params:
        **job_params(
            "x6_validity_map",
            settings={"channels": validity_channels()},
            material=config["material"],
        ),
    shell:
        adapter("make_tables.py")
