"""Snakemake adapter: write results/manifest.json, the provenance of every table and figure.

``make_manifest.py < JOB``, the shell command of its rule (``adapter`` in
workflow/rules/common.smk), with JOB its output and every job's record as JSON.
"""

import json
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "src"))  # this repository's package

from chuteflow.base.process import skip_exit_collection  # noqa: E402
from chuteflow.reproducibility.provenance import write_manifest  # noqa: E402

job = json.load(sys.stdin)
write_manifest(job["output"]["manifest"], job["params"]["jobs"])
skip_exit_collection()
