"""Figure 8 of the paper: width-averaged û_w(ẑ), the depth-averaged theory against the full μ(I) rheology."""

from chuteflow.figures import captions
from chuteflow.figures.declaration import Figure, table


def draw(profiles: str):
    """Figure 8: width-averaged û_w(ẑ) (5.4), depth-averaged theory (solid) against full μ(I) (dashed)."""
    from chuteflow.figures.style import theory_comparison

    figure = theory_comparison(profiles, "z_hat", "$\\hat u_w$", "$\\hat z$", vertical=True)
    figure.axes[0].set(ylim=(0, 1), xlim=(0, None))
    return figure


FIGURE = Figure(
    name="fig08",
    tables={"profiles": table("fig08_width_averaged", "profiles")},
    config=("cross_sections",),
    caption=(
        "Paper Figure 8. Width-averaged velocity û_w(ẑ) (5.4): reconstructed depth-averaged theory "
        "(solid) against the full μ(I) solution (dashed), channels {cross_sections[cases]}."
    ),
    draw=draw,
    words=captions.cross_sections_words,
)
