"""Snakemake adapter: draw one figure from its tables and save it as PDF and PNG."""

import sys

from chuteflow.artefacts import save_figure
from chuteflow.pipeline import draw_figure
from chuteflow.provenance import git_commit

sys.stderr = sys.stdout = open(snakemake.log[0], "w")  # tracebacks included

figure = draw_figure(snakemake.wildcards.figure, dict(snakemake.input.items()))
commit = git_commit()
for path in snakemake.output:
    save_figure(figure, path, commit=commit)
    print(f"wrote {path}")
