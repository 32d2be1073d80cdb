"""Captions of the figures for the Snakemake report: config values written out for a reader.

Each figure's caption template is part of its declaration (``caption=`` of its
:class:`~chuteflow.figures.declaration.Figure`); this module holds the wording that several
figures share (lists, walls, the channels of Figures 5–8) and :func:`caption`, which the
workflow calls when it is parsed (nothing here imports matplotlib).
"""

from collections.abc import Mapping


def listing(values) -> str:
    """Numbers (``%g``) or names, comma-separated."""
    return ", ".join(f"{v:g}" if isinstance(v, float | int) else str(v) for v in values)


def channels(cases: list[dict]) -> str:
    """The channels of config ``cross_sections.cases`` in words."""
    return "; ".join(
        f"ε = {c['eps']:g}, " + ("no-slip walls" if c["zeta_w_deg"] is None else f"ζ_w = {c['zeta_w_deg']:g}°")
        for c in cases
    )


def wall_words(wall) -> str:
    """A config wall (:func:`chuteflow.physics.walls.wall_of`) in words."""
    if isinstance(wall, dict):
        return f"law ζ_w1 = {wall['static_deg']:g}°, ζ_w2 = {wall['dynamic_deg']:g}°, û_r = {wall['scale']:g}"
    return "no-slip" if wall == "no-slip" else f"ζ_w = {wall:g}°"


def wall_type(wall) -> str:
    """A wall type of config ``validity_map.walls`` in words."""
    return "no-slip walls" if wall == "no-slip" else f"Coulomb walls at ζ_w = {wall:g}°"


def cross_sections_words(config: Mapping) -> dict:
    """Section ``cross_sections`` (Figures 5–8) with its channels and profile positions in words."""
    sections = config["cross_sections"]
    return {"cross_sections": {**sections, "cases": channels(sections["cases"]),
                               "profile_y_hat": listing(sections["profile_y_hat"])}}


def full_rheology_words(config: Mapping) -> dict:
    """Section ``full_rheology`` with its mesh levels written as a list."""
    return {"full_rheology": {**config["full_rheology"], "levels": listing(config["full_rheology"]["levels"])}}


def caption(name: str, config: Mapping) -> str:
    """The caption of figure ``name`` (:data:`chuteflow.figures.FIGURES`) with the parameters of ``config``."""
    from chuteflow.figures import figure

    return figure(name).caption_for(config)
