"""Figures of the pipeline: each drawn from its declared tables only (:data:`chuteflow.figures.FIGURES`)."""

from collections.abc import Mapping

from chuteflow.figures import figure, style  # noqa: F401 (style: matplotlib and its settings, which every figure draws with)


def draw_figure(name: str, inputs: Mapping[str, str]):
    """The figure ``name`` drawn from the tables it declares, taken from ``inputs`` (keyword → path;
    other inputs, such as the job's code files, are not passed on).
    """
    declared = figure(name)
    missing = sorted(set(declared.tables) - set(inputs))
    if missing:
        raise ValueError(f"figure {name!r} reads the tables {sorted(declared.tables)}; the inputs lack {missing}")
    return declared.draw(**{key: inputs[key] for key in declared.tables})
