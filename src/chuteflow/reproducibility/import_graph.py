"""The package's own import graph, read from the sources without importing them.

The pipeline lists, as the code inputs of each job, the source files of the modules that job
runs: its entry module and every ``chuteflow`` module that module imports, directly or
indirectly, at module level or inside a function.  An edit of one of those files makes
Snakemake re-run the job; an edit elsewhere does not.  Deriving the list from the sources
means it cannot drift from the code.
"""

import ast
from functools import cache
from pathlib import Path

PACKAGE = "chuteflow"


def module_path(module: str, source_root: Path) -> Path:
    """The file of ``module`` (``chuteflow.x`` or ``chuteflow.x.y``) under ``source_root``."""
    parts = module.split(".")
    base = Path(source_root).joinpath(*parts)
    for candidate in (base.with_suffix(".py"), base / "__init__.py"):
        if candidate.is_file():
            return candidate
    raise ValueError(f"module = {module!r} has no source file under {source_root}")


def _is_package(module: str, source_root: Path) -> bool:
    return module_path(module, source_root).name == "__init__.py"


def _resolve(module: str, node: ast.ImportFrom, source_root: Path) -> str:
    """The absolute module name of the relative ``from … import`` ``node`` in ``module``."""
    package = module if _is_package(module, source_root) else module.rpartition(".")[0]
    for _ in range(node.level - 1):
        package = package.rpartition(".")[0]
    return f"{package}.{node.module}" if node.module else package


def _exists(module: str, source_root: Path) -> bool:
    try:
        module_path(module, source_root)
    except ValueError:
        return False
    return True


def _with_parents(module: str) -> list[str]:
    """``module`` and the packages that contain it: importing ``a.b.c`` runs ``a``, ``a.b`` too."""
    parts = module.split(".")
    return [".".join(parts[: k + 1]) for k in range(len(parts))]


def _imports_in(tree: ast.AST, module: str | None, source_root: Path) -> set[str]:
    """The ``chuteflow`` modules imported anywhere in ``tree``, the source of ``module``."""
    found: set[str] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            names = [alias.name for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level and module is None:
                raise ValueError("a relative import needs the importing module's name")
            base = _resolve(module, node, source_root) if node.level else node.module or ""
            # ``from chuteflow import sweeps`` imports the module chuteflow.studies.sweeps.
            names = [base] + [f"{base}.{alias.name}" for alias in node.names]
        else:
            continue
        for name in names:
            if name.split(".")[0] == PACKAGE and _exists(name, source_root):
                found.update(_with_parents(name))
    return found


@cache
def direct_imports(module: str, source_root: Path) -> frozenset[str]:
    """The ``chuteflow`` modules that ``module`` imports anywhere in its source."""
    tree = ast.parse(module_path(module, source_root).read_text(encoding="utf-8"))
    return frozenset(_imports_in(tree, module, source_root) - {module})


@cache
def script_imports(script: str | Path, source_root: str | Path) -> tuple[str, ...]:
    """The ``chuteflow`` modules that the script file ``script`` (not part of the package) imports."""
    tree = ast.parse(Path(script).read_text(encoding="utf-8"))
    return tuple(sorted(_imports_in(tree, None, Path(source_root))))


def imported_modules(entry_modules, source_root: str | Path) -> list[str]:
    """``entry_modules`` and every ``chuteflow`` module they import, directly or indirectly, sorted."""
    root = Path(source_root)
    seen: set[str] = set()
    pending = [name for entry in entry_modules for name in _with_parents(entry)]
    while pending:
        module = pending.pop()
        if module not in seen:
            seen.add(module)
            pending.extend(direct_imports(module, root))
    return sorted(seen)


def module_files(entry_modules, source_root: str | Path) -> list[str]:
    """The source files of :func:`imported_modules`, as paths under ``source_root``."""
    return [str(module_path(m, Path(source_root))) for m in imported_modules(entry_modules, source_root)]
