"""Figure 10 of the paper: the surface velocity û_s(ŷ) of a wide channel, theories and measurements."""

from chuteflow.figures import captions
from chuteflow.figures.declaration import Figure, table


def draw(surface: str):
    """Figure 10: surface velocity û_s(ŷ) of a wide channel, theories and measurements."""
    from chuteflow.figures.style import surface_figure

    return surface_figure(surface)


def _words(config) -> dict:
    """Section ``fig10`` with the walls of its curves in words."""
    section = config["fig10"]
    return {
        "fig10": {
            **section,
            "walls": ", ".join(map(captions.wall_words, section["walls"])),
            "full_wall": captions.wall_words(section["full_wall"]),
        }
    }


FIGURE = Figure(
    name="fig10",
    tables={"surface": table("surface_velocity", "surface", figure="fig10")},
    config=("fig10", "experiments"),
    caption=(
        "Paper Figure 10. Surface velocity û_s(ŷ) for W = {fig10[W_mm]} mm, h₀ = {fig10[h0_mm]} mm, "
        "ζ = {fig10[slope_deg]}°: depth-averaged theory (5.9) with {fig10[walls]} (solid, dash-dot) "
        "and full μ(I) û(ŷ, 1) with {fig10[full_wall]} (dashed). Measured points from "
        "{experiments[surface_velocity]} when that file exists."
    ),
    draw=draw,
    words=_words,
)
