"""Captions of the figures for the Snakemake report: config values written out for a reader.

Each figure's caption template is part of its declaration (``caption=`` of its
:class:`~chuteflow.figures.declaration.Figure`); this module holds the wording that several
figures share (lists, walls, the channels of Figures 5–8) and :func:`caption`, which the
workflow calls when it is parsed (nothing here imports matplotlib).
"""

import string
from collections.abc import Mapping

from chuteflow.physics.walls import Wall

LETTERS = string.ascii_lowercase
"""Panel letters, in reading order."""


def listing(values) -> str:
    """Numbers (``%g``) or names, comma-separated."""
    return ", ".join(f"{v:g}" if isinstance(v, float | int) else str(v) for v in values)


def panel_range(letters: str) -> str:
    """Consecutive panel letters as a caption names them: (a), (a, b) or (a)–(d)."""
    if len(letters) > 2:
        return f"({letters[0]})–({letters[-1]})"
    return f"({', '.join(letters)})"


def channels(cases: list[dict]) -> str:
    """The channels of config ``cross_sections.cases`` in words."""
    return "; ".join(f"ε = {c['eps']:g}, " + wall_words(c["wall"]) for c in cases)


def wall_words(wall) -> str:
    """A config wall (as :meth:`chuteflow.physics.walls.Wall.of` reads it) in words."""
    return Wall.of(wall).words


def cross_sections_words(config: Mapping) -> dict:
    """Section ``cross_sections`` (Figures 5–8) with its channels and profile positions in words."""
    sections = config["cross_sections"]
    return {
        "cross_sections": {
            **sections,
            "cases": channels(sections["cases"]),
            "profile_y_hat": listing(sections["profile_y_hat"]),
        }
    }


def full_rheology_words(config: Mapping) -> dict:
    """Section ``full_rheology`` with its mesh levels written as a list."""
    return {"full_rheology": {**config["full_rheology"], "levels": listing(config["full_rheology"]["levels"])}}


def surface_velocity_words(name: str, config: Mapping) -> dict:
    """Section ``name`` of a surface-velocity figure (Figures 10 and 11) with the walls of its curves in words."""
    section = config[name]
    return {
        name: {
            **section,
            "walls": ", ".join(map(wall_words, section["walls"])),
            "full_wall": wall_words(section["full_wall"]),
        }
    }


def surface_velocity_caption(name: str, number: int) -> str:
    """The caption template of the paper's surface-velocity figure ``name`` (Figure ``number``: 10 or 11)."""
    return (
        f"Paper Figure {number}. Surface velocity û_s(ŷ) for W = {{{name}[W_mm]}} mm, h₀ = {{{name}[h0_mm]}} mm, "
        f"ζ = {{{name}[slope_deg]}}°: depth-averaged theory (5.9) with {{{name}[walls]}} (solid, dash-dot) "
        f"and full μ(I) û(ŷ, 1) with {{{name}[full_wall]}} (dashed). Measured points from "
        "{experiments[surface_velocity]} when that file exists."
    )


def caption(name: str, config: Mapping) -> str:
    """The caption of figure ``name`` (:data:`chuteflow.figures.FIGURES`) with the parameters of ``config``."""
    from chuteflow.figures import figure

    return figure(name).caption_for(config)
