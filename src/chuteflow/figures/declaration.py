"""The declaration of a figure: one :class:`Figure` per module of :mod:`chuteflow.figures`.

A figure module (``chuteflow/figures/fig07.py``, ``x6.py``, …) holds the figure's drawing code
and, at its top level, ``FIGURE = Figure(...)``: the figure's name (the module's name), the
tables it reads (each the named output of the rule that makes it), the config sections its
caption reads, the caption template and the drawing function.  The workflow's figure rule,
the report captions, the manifest, the default targets and the end-to-end test list all come
from these declarations (:data:`chuteflow.figures.FIGURES`).

The workflow imports every figure module when it is parsed, so a figure module imports
nothing heavy at its top level: its drawing functions import numpy, pandas and matplotlib
(through :mod:`chuteflow.figures.style`) when they run.
"""

import inspect
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from types import MappingProxyType


@dataclass(frozen=True)
class Table:
    """A table a figure reads: the output ``output`` of the rule ``rule``, with ``wildcards`` filled in."""

    rule: str
    output: str
    wildcards: tuple[tuple[str, str], ...] = ()


def table(rule: str, output: str, **wildcards: str) -> Table:
    """The output ``output`` of the rule ``rule`` (with the values of its ``wildcards``)."""
    return Table(rule, output, tuple(sorted(wildcards.items())))


def tables_of(rule: str, *outputs: str) -> dict[str, Table]:
    """The outputs ``outputs`` of the rule ``rule``, each read under its own name."""
    return {output: table(rule, output) for output in outputs}


@dataclass(frozen=True)
class Figure:
    """One figure, declared once.

    ``draw(**tables)`` draws it from the paths of its ``tables`` (keyword → :class:`Table`) and
    returns the matplotlib figure.  ``caption`` is a :meth:`str.format` template over the config
    sections ``config`` (``{fig03[eps]}``); ``words``, if given, returns some of those sections
    written out for a reader (lists as text), which replace the raw sections.
    """

    name: str
    tables: Mapping[str, Table]
    config: tuple[str, ...]
    caption: str
    draw: Callable = field(repr=False)
    words: Callable[[Mapping], Mapping] | None = field(default=None, repr=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "tables", MappingProxyType(dict(self.tables)))
        object.__setattr__(self, "config", tuple(self.config))
        parameters = list(inspect.signature(self.draw).parameters)
        if sorted(parameters) != sorted(self.tables):
            raise ValueError(
                f"figure {self.name!r}: draw takes {parameters}, but the declared tables are {sorted(self.tables)}"
            )

    @property
    def module(self) -> str:
        """The module that declares and draws the figure."""
        return self.draw.__module__

    @property
    def in_paper(self) -> bool:
        """Whether it is a figure of the paper (named ``figNN``) rather than one beyond it."""
        return self.name.startswith("fig")

    def caption_for(self, config: Mapping) -> str:
        """The caption filled in with the values of ``config``."""
        missing = [section for section in self.config if section not in config]
        if missing:
            raise ValueError(f"figure {self.name!r} reads the config sections {missing}, which the config lacks")
        sections = {section: config[section] for section in self.config}
        if self.words is not None:
            sections |= self.words(config)
        return self.caption.format(**sections)

    def settings(self, config: Mapping) -> dict:
        """The config sections the figure reads, as the manifest records them."""
        return {section: config[section] for section in self.config}
