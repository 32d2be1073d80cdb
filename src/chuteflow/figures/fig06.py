"""Figure 6 of the paper: the full μ(I) solution over the cross-section, laid out as Figure 5."""

from chuteflow.figures import captions
from chuteflow.figures.declaration import Figure, tables_of


def draw(fields: str, profiles: str, cases: str):
    """Figure 6: the full μ(I) solution of (6.24)–(6.30), laid out as Figure 5."""
    from chuteflow.figures.style import cross_section_figure

    return cross_section_figure(fields, profiles, cases, theory="full $\\mu(I)$")


def _words(config) -> dict:
    """Sections ``cross_sections`` and ``full_rheology`` in words."""
    return captions.cross_sections_words(config) | captions.full_rheology_words(config)


FIGURE = Figure(
    name="fig06",
    tables=tables_of("fig06_cross_sections", "fields", "profiles", "cases"),
    config=("cross_sections", "full_rheology"),
    caption=(
        "Paper Figure 6. Full μ(I)-rheology solution of (6.24)–(6.30) for the channels of Figure 5, "
        "on the finest of the mesh levels {full_rheology[levels]}, "
        "regularisation r = {full_rheology[regularisation]:g}; "
        "black line: û = û_f. Right: vertical profiles at ŷ = {cross_sections[profile_y_hat]}."
    ),
    draw=draw,
    words=_words,
)
