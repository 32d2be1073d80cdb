"""Figure 11 of the paper: the surface velocity û_s(ŷ) of a narrow channel, theories and measurements."""

from chuteflow.figures import captions
from chuteflow.figures.declaration import Figure, table


def draw(surface: str):
    """Figure 11: surface velocity û_s(ŷ) of a narrow channel, theories and measurements."""
    from chuteflow.figures.style import surface_figure

    return surface_figure(surface)


def _words(config) -> dict:
    """Section ``fig11`` with the walls of its curves in words."""
    section = config["fig11"]
    return {
        "fig11": {
            **section,
            "walls": ", ".join(map(captions.wall_words, section["walls"])),
            "full_wall": captions.wall_words(section["full_wall"]),
        }
    }


FIGURE = Figure(
    name="fig11",
    tables={"surface": table("surface_velocity", "surface", figure="fig11")},
    config=("fig11", "experiments"),
    caption=(
        "Paper Figure 11. Surface velocity û_s(ŷ) for W = {fig11[W_mm]} mm, h₀ = {fig11[h0_mm]} mm, "
        "ζ = {fig11[slope_deg]}°: depth-averaged theory (5.9) with {fig11[walls]} (solid, dash-dot) "
        "and full μ(I) û(ŷ, 1) with {fig11[full_wall]} (dashed). Measured points from "
        "{experiments[surface_velocity]} when that file exists."
    ),
    draw=draw,
    words=_words,
)
