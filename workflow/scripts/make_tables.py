"""Snakemake adapter: build the tables of one rule with chuteflow and write them atomically."""

from contextlib import redirect_stderr, redirect_stdout

from chuteflow.artefacts import write_table
from chuteflow.pipeline import build_tables

with open(snakemake.log[0], "w") as log, redirect_stderr(log), redirect_stdout(log):
    tables = build_tables(
        snakemake.rule, snakemake.params.settings, snakemake.params.material, dict(snakemake.input.items())
    )
    for name, path in snakemake.output.items():
        write_table(tables[name], path)
        print(f"wrote {path}: {len(tables[name])} rows")
