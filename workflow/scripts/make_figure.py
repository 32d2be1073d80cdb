"""Snakemake adapter: draw one figure from its tables and save it as PDF and PNG."""

from contextlib import redirect_stderr, redirect_stdout

from chuteflow.artefacts import save_figure
from chuteflow.pipeline import draw_figure

with open(snakemake.log[0], "w") as log, redirect_stderr(log), redirect_stdout(log):
    figure = draw_figure(snakemake.wildcards.figure, dict(snakemake.input.items()))
    for path in snakemake.output:
        save_figure(figure, path, commit=snakemake.params.commit)
        print(f"wrote {path}")
