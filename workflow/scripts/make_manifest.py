"""Snakemake adapter: write results/manifest.json, the provenance of every table and figure."""

import sys
from pathlib import Path

sys.stderr = sys.stdout = open(snakemake.log[0], "w")  # tracebacks included
sys.path.insert(0, str(Path(snakemake.scriptdir).resolve().parents[1] / "src"))  # this repository's package

from chuteflow.base.process import skip_exit_collection  # noqa: E402
from chuteflow.reproducibility.provenance import write_manifest  # noqa: E402

write_manifest(snakemake.output[0], snakemake.params.jobs)
skip_exit_collection()
