# Beyond the paper, Figures X1-X4: the paper's claims tested with the time-dependent solver.
# The runs of a figure are one job (every case, both resolutions) writing netCDF: a case costs
# less CPU than a job's start-up, so editing or adding one case reruns its figure's job. The
# table rules only read them. The run rules of X1, X2 and X4 differ only in their name, cases
# and paths, so one loop defines them.


for run_rule, cases in UNSTEADY_CASES.items():  # x1_runs, x2_runs, x4_runs
    part = run_rule.removesuffix("_runs")

    rule:
        name:
            run_rule
        input:
            code=table_code(run_rule),
        output:
            **{
                run_name(case, level): f"{UNSTEADY}/{part}/{run_name(case, level)}.nc"
                for case in cases
                for level in RESOLUTION_NAMES
            },
        log:
            f"logs/unsteady/{run_rule}.log",
        benchmark:
            benchmark_file(run_rule)
        conda:
            "../envs/chuteflow.yaml"
        params:
            **job_params(
                run_rule,
                settings=cases,
                material=config["material"],
            ),
        shell:
            adapter("make_tables.py")


rule x1_relaxation:
    input:
        **unsteady_runs("x1_runs"),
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
        **job_params(
            "x1_relaxation",
            settings={**config["x1"], "cases": UNSTEADY_CASES["x1_runs"]},
            material=config["material"],
        ),
    shell:
        adapter("make_tables.py")


rule x2_fed_chute:
    input:
        **unsteady_runs("x2_runs"),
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
        **job_params(
            "x2_fed_chute",
            settings={**config["x2"], "cases": UNSTEADY_CASES["x2_runs"]},
            material=config["material"],
        ),
    shell:
        adapter("make_tables.py")


rule x3_roll_waves:
    input:
        code=table_code("x3_roll_waves"),
    output:
        growth=f"{TABLES}/x3_growth_rates.csv",
        dispersion=f"{TABLES}/x3_dispersion.csv",
        cutoff=f"{TABLES}/x3_cutoff.csv",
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
        **job_params(
            "x3_roll_waves",
            settings=config["x3"],
            material=config["material"],
        ),
    shell:
        adapter("make_tables.py")


rule x4_fronts:
    input:
        **unsteady_runs("x4_runs"),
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
        **job_params(
            "x4_fronts",
            settings={**config["x4"], "cases": UNSTEADY_CASES["x4_runs"]},
            material=config["material"],
        ),
    shell:
        adapter("make_tables.py")
