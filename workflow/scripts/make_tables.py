"""Snakemake adapter: build the tables of one rule with chuteflow and write them atomically."""

import sys

from chuteflow.artefacts import write_table
from chuteflow.pipeline import build_tables

sys.stderr = sys.stdout = open(snakemake.log[0], "w")  # tracebacks included

tables = build_tables(
    snakemake.rule, snakemake.params.settings, snakemake.params.material, dict(snakemake.input.items())
)
for name, path in snakemake.output.items():
    write_table(tables[name], path)
    print(f"wrote {path}: {len(tables[name])} rows")
