"""Figure 11 of the paper: the surface velocity û_s(ŷ) of a narrow channel, theories and measurements."""

from functools import partial

from chuteflow.figures import captions
from chuteflow.figures.declaration import Figure, table


def draw(surface: str):
    """Figure 11: surface velocity û_s(ŷ) of a narrow channel, theories and measurements."""
    from chuteflow.figures.style import surface_figure

    return surface_figure(surface)


FIGURE = Figure(
    name="fig11",
    tables={"surface": table("surface_velocity", "surface", figure="fig11")},
    config=("fig11", "experiments"),
    caption=captions.surface_velocity_caption("fig11", 11),
    draw=draw,
    words=partial(captions.surface_velocity_words, "fig11"),
)
