"""Tables of the full μ(I) cross-section, §6: one job per channel, and the tables gathered from them.

One function per table rule, named like the rule (see :mod:`chuteflow.pipeline`).
"""

from chuteflow.reproducibility.artefacts import read_tables
from chuteflow.studies import comparison


def full_rheology_case(settings, material, inputs):
    return comparison.full_rheology_case(settings["case"], material=material, **settings["numerics"])


def fig06_cross_sections(settings, material, inputs):
    return {name: read_tables(inputs[name]) for name in ("fields", "profiles", "cases")}


def full_rheology_convergence(settings, material, inputs):
    return {"convergence": read_tables(inputs["convergence"])}
