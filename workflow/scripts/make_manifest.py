"""Snakemake adapter: write results/manifest.json, the provenance of every table and figure."""

import sys

from chuteflow.provenance import write_manifest

sys.stderr = sys.stdout = open(snakemake.log[0], "w")  # tracebacks included

write_manifest(snakemake.output[0], snakemake.params.jobs)
