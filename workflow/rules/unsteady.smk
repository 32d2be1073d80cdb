# Beyond the paper, Figures X1-X4: the paper's claims tested with the time-dependent solver.
# Each run is one job (both resolutions) writing netCDF; the table rules only read them.
# The run rules of X1, X2 and X4 differ only in their name and paths, so one loop defines
# them, one rule per part of unsteady_cases.


for run_rule in UNSTEADY_CASES:  # x1_run, x2_run, x4_run
    part = run_rule.removesuffix("_run")

    rule:
        name:
            run_rule
        input:
            code=table_code(run_rule),
        output:
            fine=f"{UNSTEADY}/{part}/{{case}}_fine.nc",
            coarse=f"{UNSTEADY}/{part}/{{case}}_coarse.nc",
        log:
            f"logs/unsteady/{part}_{{case}}.log",
        benchmark:
            benchmark_file(f"{run_rule}_{{case}}")
        wildcard_constraints:
            case="|".join(UNSTEADY_CASES[run_rule]),
        conda:
            "../envs/chuteflow.yaml"
        params:
            settings=unsteady_case_settings(run_rule),
            material=config["material"],
        script:
            "../scripts/make_tables.py"


rule x1_relaxation:
    input:
        **unsteady_runs("x1_run"),
        code=table_code("x1_relaxation"),
    output:
        relaxation=f"{TABLES}/x1_relaxation.csv",
        history=f"{TABLES}/x1_error_history.csv",
        profiles=f"{TABLES}/x1_profiles.csv",
    log:
        "logs/tables/x1_relaxation.log",
    benchmark:
        benchmark_file("x1_relaxation")
    conda:
        "../envs/chuteflow.yaml"
    params:
        settings={**config["x1"], "cases": UNSTEADY_CASES["x1_run"]},
        material=config["material"],
    script:
        "../scripts/make_tables.py"


rule x2_fed_chute:
    input:
        **unsteady_runs("x2_run"),
        code=table_code("x2_fed_chute"),
    output:
        fed_chute=f"{TABLES}/x2_fed_chute.csv",
        centreline=f"{TABLES}/x2_centreline.csv",
        stations=f"{TABLES}/x2_stations.csv",
    log:
        "logs/tables/x2_fed_chute.log",
    benchmark:
        benchmark_file("x2_fed_chute")
    conda:
        "../envs/chuteflow.yaml"
    params:
        settings={**config["x2"], "cases": UNSTEADY_CASES["x2_run"]},
        material=config["material"],
    script:
        "../scripts/make_tables.py"


rule x3_growth_rates:
    input:
        code=table_code("x3_growth_rates"),
    output:
        growth=f"{TABLES}/x3_growth_rates.csv",
        dispersion=f"{TABLES}/x3_dispersion.csv",
        cutoff=f"{TABLES}/x3_cutoff.csv",
    log:
        "logs/tables/x3_growth_rates.log",
    benchmark:
        benchmark_file("x3_growth_rates")
    conda:
        "../envs/chuteflow.yaml"
    params:
        settings=config["x3"],
        material=config["material"],
    script:
        "../scripts/make_tables.py"


rule x3_roll_waves:
    input:
        code=table_code("x3_roll_waves"),
    output:
        train=f"{UNSTEADY}/x3_roll_waves.nc",
        heights=f"{TABLES}/x3_roll_wave_heights.csv",
        speed=f"{TABLES}/x3_roll_wave_speed.csv",
    log:
        "logs/tables/x3_roll_waves.log",
    benchmark:
        benchmark_file("x3_roll_waves")
    conda:
        "../envs/chuteflow.yaml"
    params:
        settings=config["x3"],
        material=config["material"],
    script:
        "../scripts/make_tables.py"


rule x4_fronts:
    input:
        **unsteady_runs("x4_run"),
        code=table_code("x4_fronts"),
    output:
        fronts=f"{TABLES}/x4_fronts.csv",
        speeds=f"{TABLES}/x4_front_speeds.csv",
    log:
        "logs/tables/x4_fronts.log",
    benchmark:
        benchmark_file("x4_fronts")
    conda:
        "../envs/chuteflow.yaml"
    params:
        settings={**config["x4"], "cases": UNSTEADY_CASES["x4_run"]},
        material=config["material"],
    script:
        "../scripts/make_tables.py"
