"""Snakemake adapter: draw one figure from its tables and save it as PDF and PNG.

``make_figure.py < JOB``, the shell command of the figure rule (``adapter`` in
workflow/rules/common.smk), with JOB the figure's wildcard, tables, outputs and code version as JSON.
"""

import json
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "src"))  # this repository's package

from chuteflow.base.process import frozen_imports, skip_exit_collection  # noqa: E402

job = json.load(sys.stdin)
with frozen_imports():
    from chuteflow.pipeline.figures import draw_figure
    from chuteflow.reproducibility.artefacts import save_figures

figure = draw_figure(job["wildcards"]["figure"], job["input"])
save_figures(figure, list(job["output"].values()), code_version=job["params"]["code_version"])
print("wrote", *job["output"].values())
skip_exit_collection()
