"""Snakemake adapter: draw one figure from its tables and save it as PDF and PNG."""

import sys
from pathlib import Path

sys.stderr = sys.stdout = open(snakemake.log[0], "w")  # tracebacks included
sys.path.insert(0, str(Path(snakemake.scriptdir).resolve().parents[1] / "src"))  # this repository's package

from chuteflow.base.process import frozen_imports, skip_exit_collection  # noqa: E402

with frozen_imports():
    from chuteflow.pipeline.figures import draw_figure
    from chuteflow.reproducibility.artefacts import save_figures

figure = draw_figure(snakemake.wildcards.figure, dict(snakemake.input.items()))
save_figures(figure, snakemake.output, code_version=snakemake.params.code_version)
print("wrote", *snakemake.output)
skip_exit_collection()
