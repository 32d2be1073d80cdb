"""Figures 2–11 of the paper and X1–X6 beyond it, each drawn from the pipeline's tables only.

Each figure is one module of this package (``fig02`` … ``fig11``, ``x1`` … ``x6``) that draws
it and declares it once, as ``FIGURE =`` a :class:`~chuteflow.figures.declaration.Figure`.
:data:`FIGURES` collects them from the package's listing: adding a module that declares a
figure adds the figure to the workflow, its report and its manifest, with no list to edit.
Shared drawing helpers are in :mod:`.style`, the caption wording helpers in :mod:`.captions`;
:mod:`.fit` is the figure of ``chuteflow fit --plot``, not one of the pipeline's.

To add a figure ``x7``: write ``x7.py`` with a ``draw(**tables)`` function and ``FIGURE =
Figure(name="x7", tables={...}, config=("x7",), caption="...", draw=draw)``, each table the
named output of the rule that makes it (:func:`~chuteflow.figures.declaration.table`); add its
section ``x7`` to ``config/config.yaml`` and to ``workflow/schemas/config.schema.yaml``, and, if it
brings tables of its own, their rules and reference tables.  ``snakemake -j2
results/figures/x7.pdf`` then draws it, and ``snakemake -j2`` includes it in the report and the
manifest (``tests/test_add_a_figure.py`` does exactly this).

Nothing here solves an equation, and nothing here imports matplotlib until a figure is drawn.
"""

import ast
import importlib
import pkgutil
from functools import cache
from pathlib import Path

from chuteflow.figures.declaration import Figure

DECLARATION = "FIGURE"
"""The name a figure module gives its declaration."""


def _declares_a_figure(path: Path) -> bool:
    """Whether the module source ``path`` assigns :data:`DECLARATION` at its top level (read, not imported)."""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    return any(
        isinstance(target, ast.Name) and target.id == DECLARATION
        for node in tree.body
        if isinstance(node, ast.Assign | ast.AnnAssign)
        for target in (node.targets if isinstance(node, ast.Assign) else [node.target])
    )


@cache
def _registry() -> dict[str, Figure]:
    found: dict[str, Figure] = {}
    for module in sorted(pkgutil.iter_modules(__path__), key=lambda m: m.name):
        path = Path(__path__[0]) / f"{module.name}.py"
        if module.ispkg or not path.is_file() or not _declares_a_figure(path):
            continue
        declared = getattr(importlib.import_module(f"{__name__}.{module.name}"), DECLARATION)
        if not isinstance(declared, Figure):
            raise TypeError(f"{__name__}.{module.name}.{DECLARATION} is a {type(declared).__name__}, not a Figure")
        if declared.name != module.name:
            raise ValueError(
                f"{__name__}.{module.name} declares the figure {declared.name!r}: a figure is named after its module"
            )
        found[declared.name] = declared
    return found


def figure(name: str) -> Figure:
    """The declaration of the figure ``name``; raises ``ValueError`` listing the figures otherwise."""
    figures = _registry()
    if name not in figures:
        raise ValueError(f"figure = {name!r} is not one of {sorted(figures)}")
    return figures[name]


def __getattr__(attribute: str):
    if attribute == "FIGURES":  # built on first use: the figure modules import this package
        return dict(_registry())
    raise AttributeError(f"module {__name__!r} has no attribute {attribute!r}")
