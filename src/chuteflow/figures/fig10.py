"""Figure 10 of the paper: the surface velocity û_s(ŷ) of a wide channel, theories and measurements."""

from functools import partial

from chuteflow.figures import captions
from chuteflow.figures.declaration import Figure, table


def draw(surface: str):
    """Figure 10: surface velocity û_s(ŷ) of a wide channel, theories and measurements."""
    from chuteflow.figures.style import surface_figure

    return surface_figure(surface)


FIGURE = Figure(
    name="fig10",
    tables={"surface": table("surface_velocity", "surface", figure="fig10")},
    config=("fig10", "experiments"),
    caption=captions.surface_velocity_caption("fig10", 10),
    draw=draw,
    words=partial(captions.surface_velocity_words, "fig10"),
)
