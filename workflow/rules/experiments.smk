# Section 7: mass flux (Figure 9), surface velocity (Figures 10-11) and measured data.


rule measurements:
    input:
        unpack(measured_files),
    output:
        mass_flux=f"{TABLES}/measured_mass_flux.csv",
        surface_velocity=f"{TABLES}/measured_surface_velocity.csv",
    log:
        "logs/tables/measurements.log",
    conda:
        "../envs/chuteflow.yaml"
    params:
        settings=config["experiments"],
        material=config["material"],
    script:
        "../scripts/make_tables.py"


rule fig09_mass_flux:
    input:
        measured=rules.measurements.output.mass_flux,
    output:
        flux=f"{TABLES}/fig09_mass_flux.csv",
    log:
        "logs/tables/fig09_mass_flux.log",
    conda:
        "../envs/chuteflow.yaml"
    params:
        settings=config["fig09"],
        material=config["material"],
    script:
        "../scripts/make_tables.py"


rule experiment_misfit:
    input:
        **rules.measurements.output,
    output:
        misfit=f"{TABLES}/experiment_misfit.csv",
    log:
        "logs/tables/experiment_misfit.log",
    conda:
        "../envs/chuteflow.yaml"
    params:
        settings=config["experiments"],
        material=config["material"],
    script:
        "../scripts/make_tables.py"
