# Section 7: mass flux (Figure 9), surface velocity (Figures 10-11) and measured data.


rule measurements:
    input:
        unpack(measured_files),
        code=table_code("measurements"),
    output:
        mass_flux=f"{TABLES}/measured_mass_flux.csv",
        surface_velocity=f"{TABLES}/measured_surface_velocity.csv",
    log:
        "logs/tables/measurements.log",
    benchmark:
        benchmark_file("measurements")
    conda:
        "../envs/chuteflow.yaml"
    params:
        **job_params(
            "measurements",
            settings=config["experiments"],
            material=config["material"],
        ),
    shell:
        adapter("make_tables.py")


rule fig09_mass_flux:
    input:
        code=table_code("fig09_mass_flux"),
        measured=rules.measurements.output.mass_flux,
    output:
        flux=f"{TABLES}/fig09_mass_flux.csv",
    log:
        "logs/tables/fig09_mass_flux.log",
    benchmark:
        benchmark_file("fig09_mass_flux")
    conda:
        "../envs/chuteflow.yaml"
    params:
        **job_params(
            "fig09_mass_flux",
            settings=config["fig09"],
            material=config["material"],
        ),
    shell:
        adapter("make_tables.py")


rule experiment_misfit:
    input:
        **rules.measurements.output,
        code=table_code("experiment_misfit"),
    output:
        misfit=f"{TABLES}/experiment_misfit.csv",
    log:
        "logs/tables/experiment_misfit.log",
    benchmark:
        benchmark_file("experiment_misfit")
    conda:
        "../envs/chuteflow.yaml"
    params:
        **job_params(
            "experiment_misfit",
            settings=config["experiments"],
            material=config["material"],
        ),
    shell:
        adapter("make_tables.py")


rule experiment_fit:
    input:
        **rules.measurements.output,
        code=table_code("experiment_fit"),
    output:
        fit=f"{TABLES}/experiment_fit.csv",
    log:
        "logs/tables/experiment_fit.log",
    benchmark:
        benchmark_file("experiment_fit")
    conda:
        "../envs/chuteflow.yaml"
    params:
        **job_params(
            "experiment_fit",
            settings=config["experiment_fit"],
            material=config["material"],
        ),
    shell:
        adapter("make_tables.py")
