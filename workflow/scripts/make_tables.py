"""Snakemake adapter: build the tables (or netCDF fields) of one rule with chuteflow and write them atomically."""

import sys
from pathlib import Path

sys.stderr = sys.stdout = open(snakemake.log[0], "w")  # tracebacks included
sys.path.insert(0, str(Path(snakemake.scriptdir).resolve().parents[1] / "src"))  # this repository's package

from chuteflow.base.process import frozen_imports, skip_exit_collection  # noqa: E402

with frozen_imports():
    from chuteflow.pipeline import table_builder
    from chuteflow.reproducibility.artefacts import write_artefact

    build_tables = table_builder(snakemake.rule)

tables = build_tables(snakemake.params.settings, snakemake.params.material, dict(snakemake.input.items()))
for name, path in snakemake.output.items():
    write_artefact(tables[name], path)
    print(f"wrote {path}")
skip_exit_collection()
