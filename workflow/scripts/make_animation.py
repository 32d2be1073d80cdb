"""Snakemake adapter: draw the animation of Figure X4(c) from its fields and write it as a GIF."""

import sys
from pathlib import Path

sys.stderr = sys.stdout = open(snakemake.log[0], "w")  # tracebacks included
sys.path.insert(0, str(Path(snakemake.scriptdir).resolve().parents[1] / "src"))  # this repository's package

from chuteflow.base.process import frozen_imports, skip_exit_collection  # noqa: E402

with frozen_imports():
    from chuteflow.figures import style  # noqa: F401 (matplotlib and its settings, which animate draws with)
    from chuteflow.figures.x4 import animate

animate(snakemake.input.viscous, snakemake.input.inviscid, snakemake.output[0], snakemake.params.fps)
print("wrote", *snakemake.output)
skip_exit_collection()
