"""Figures of the pipeline: each drawn from its tables only (:mod:`chuteflow.figures`)."""

from collections.abc import Mapping

from chuteflow import figures

FIGURES = {
    **{f"fig{number:02d}": getattr(figures, f"figure_{number:02d}") for number in range(2, 12)},
    **{f"x{number}": getattr(figures, f"figure_x{number}") for number in (1, 2, 3, 4, 5, 6)},
}
"""Figure name → the function that draws it from its tables (x1–x6: beyond the paper)."""


def draw_figure(name: str, inputs: Mapping[str, str]):
    """The figure ``name`` drawn from the tables ``inputs`` (keyword → path)."""
    if name not in FIGURES:
        raise ValueError(f"figure = {name!r} is not one of {sorted(FIGURES)}")
    return FIGURES[name](**inputs)


def draw_animation(inputs: Mapping[str, str], path: str, fps: int) -> None:
    """The animation of Figure X4(c) from its netCDF fields ``inputs``, written to ``path`` (GIF)."""
    figures.animation_x4(**inputs, path=path, fps=fps)
