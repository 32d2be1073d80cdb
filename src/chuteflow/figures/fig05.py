"""Figure 5 of the paper: the Bagnold reconstruction of the depth-averaged solutions over the cross-section."""

from chuteflow.figures import captions
from chuteflow.figures.declaration import Figure, tables_of


def draw(fields: str, profiles: str, cases: str):
    """Figure 5: the Bagnold reconstruction (5.1), (5.3) of the depth-averaged solutions."""
    from chuteflow.figures.style import cross_section_figure

    return cross_section_figure(fields, profiles, cases, theory="depth-averaged")


FIGURE = Figure(
    name="fig05",
    tables=tables_of("fig05_cross_sections", "fields", "profiles", "cases"),
    config=("cross_sections",),
    caption=(
        "Paper Figure 5. Bagnold reconstruction û(ŷ)f(ẑ) (5.1), (5.3) of the depth-averaged solution "
        "at ζ = {cross_sections[slope_deg]}° for the channels {cross_sections[cases]}; black line: "
        "û = û_f (5.5). Right: vertical profiles at ŷ = {cross_sections[profile_y_hat]}."
    ),
    draw=draw,
    words=captions.cross_sections_words,
)
