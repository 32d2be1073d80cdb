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
manifest (``tests/workflow/test_add_a_figure.py`` does exactly this).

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
def _module_names() -> list[str]:
    """The modules of this package that declare a figure, by name (read once per process)."""
    folder = Path(__path__[0])
    return sorted(
        module.name
        for module in pkgutil.iter_modules(__path__)
        if not module.ispkg
        and (folder / f"{module.name}.py").is_file()
        and _declares_a_figure(folder / f"{module.name}.py")
    )


@cache
def _declaration(module_name: str) -> Figure:
    """The declaration of the module ``module_name``, imported and checked."""
    declared = getattr(importlib.import_module(f"{__name__}.{module_name}"), DECLARATION)
    if not isinstance(declared, Figure):
        raise TypeError(f"{__name__}.{module_name}.{DECLARATION} is a {type(declared).__name__}, not a Figure")
    if declared.name != module_name:
        raise ValueError(
            f"{__name__}.{module_name} declares the figure {declared.name!r}: a figure is named after its module"
        )
    return declared


def _registry() -> dict[str, Figure]:
    return {name: _declaration(name) for name in _module_names()}


def figure(name: str) -> Figure:
    """The declaration of the figure ``name``, importing its module only (a figure's job runs the
    code of its own module, and no other figure's); raises ``ValueError`` listing the figures otherwise.
    """
    if name not in _module_names():
        raise ValueError(f"figure = {name!r} is not one of {_module_names()}")
    return _declaration(name)


def __getattr__(attribute: str):
    if attribute == "FIGURES":  # built on first use: the figure modules import this package
        return dict(_registry())
    raise AttributeError(f"module {__name__!r} has no attribute {attribute!r}")
