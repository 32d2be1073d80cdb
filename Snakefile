# Reproduces the figures and numbers of Baker, Barker & Gray (2016), J. Fluid Mech. 787, 367-395.
# `snakemake -j2` builds everything, with Figure X6 beyond the paper;
# `snakemake -j2 results/figures/fig03.pdf` builds one figure.


configfile: "config/config.yaml"


report: "workflow/report/workflow.rst"


include: "workflow/rules/common.smk"
include: "workflow/rules/depth_averaged.smk"
include: "workflow/rules/experiments.smk"
include: "workflow/rules/full_rheology.smk"
include: "workflow/rules/validity.smk"
include: "workflow/rules/figures.smk"


localrules:
    all,
    manifest,


rule all:
    default_target: True
    input:
        all_outputs(),
        rules.manifest.output,
