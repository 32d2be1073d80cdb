"""Figures of the pipeline: each drawn from its tables only (:mod:`chuteflow.figures`)."""

from collections.abc import Mapping

from chuteflow import figures

FIGURES = {f"fig{number:02d}": getattr(figures, f"figure_{number:02d}") for number in range(2, 12)}
"""Figure name → the function that draws it from its tables."""


def draw_figure(name: str, inputs: Mapping[str, str]):
    """The figure ``name`` drawn from the tables ``inputs`` (keyword → path)."""
    if name not in FIGURES:
        raise ValueError(f"figure = {name!r} is not one of {sorted(FIGURES)}")
    return FIGURES[name](**inputs)
