"""Figure 7 of the paper: depth-averaged û(ŷ), the depth-averaged theory against the full μ(I) rheology."""

from chuteflow.figures import captions
from chuteflow.figures.declaration import Figure, table


def draw(profiles: str):
    """Figure 7: depth-averaged û(ŷ), depth-averaged theory (solid) against full μ(I) (dashed)."""
    from chuteflow.figures.style import theory_comparison

    figure = theory_comparison(profiles, "y_hat", "$\\hat y$", "$\\hat u$", vertical=False)
    figure.axes[0].set(xlim=(0, 1), ylim=(0, 1.1))
    return figure


FIGURE = Figure(
    name="fig07",
    tables={"profiles": table("fig07_depth_averaged", "profiles")},
    config=("cross_sections",),
    caption=(
        "Paper Figure 7. Depth-averaged velocity û(ŷ): depth-averaged theory (4.17) (solid) against the "
        "depth average of the full μ(I) solution (6.24)–(6.30) (dashed), channels {cross_sections[cases]}."
    ),
    draw=draw,
    words=captions.cross_sections_words,
)
