"""Snakemake adapter: draw the animation of Figure X4(c) from its fields and write it as a GIF.

``make_animation.py < JOB``, the shell command of its rule (``adapter`` in
workflow/rules/common.smk), with JOB its fields, output and frame rate as JSON.
"""

import json
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "src"))  # this repository's package

from chuteflow.base.process import frozen_imports, skip_exit_collection  # noqa: E402

job = json.load(sys.stdin)
with frozen_imports():
    from chuteflow.figures import style  # noqa: F401 (matplotlib and its settings, which animate draws with)
    from chuteflow.figures.x4 import animate

animate(job["input"]["viscous"], job["input"]["inviscid"], job["output"]["gif"], job["params"]["fps"])
print("wrote", job["output"]["gif"])
skip_exit_collection()
