"""Snakemake adapter: build the tables (or netCDF fields) of one rule with chuteflow and write them atomically.

``make_tables.py < JOB``, the shell command of its rule (``adapter`` in workflow/rules/common.smk),
with JOB the rule's name, its named inputs and outputs and its params as JSON.
"""

import json
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "src"))  # this repository's package

from chuteflow.base.process import frozen_imports, skip_exit_collection  # noqa: E402

job = json.load(sys.stdin)
with frozen_imports():
    from chuteflow.pipeline import table_builder
    from chuteflow.reproducibility.artefacts import write_artefact

    build_tables = table_builder(job["rule"])

tables = build_tables(job["params"]["settings"], job["params"]["material"], job["input"])
for name, path in job["output"].items():
    write_artefact(tables[name], path)
    print(f"wrote {path}")
skip_exit_collection()
