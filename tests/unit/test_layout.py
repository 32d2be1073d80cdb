"""The package layout of CONTRIBUTING.md: its folders, and imports that run one way only.

The table of subpackages and layers is read from CONTRIBUTING.md, so the document and the
code cannot drift apart: a folder the table does not list, a listed folder that does not
exist, or an import of a higher layer (or of a sibling on the same layer) fails here.
"""

import ast
import re
from pathlib import Path

REPOSITORY = Path(__file__).resolve().parents[2]  # tests/unit/ -> the repository
PACKAGE = REPOSITORY / "src" / "chuteflow"
ROW = re.compile(r"^\| `(\w+)/` \| (\d+) \|", re.M)


def layers() -> dict[str, int]:
    """Subpackage → layer, from the layout table of CONTRIBUTING.md."""
    found = {name: int(layer) for name, layer in ROW.findall((REPOSITORY / "CONTRIBUTING.md").read_text())}
    assert found, "CONTRIBUTING.md has no layout table"
    return found


def _imported_subpackages(tree: ast.AST) -> set[str]:
    found = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and node.module and node.module.split(".")[0] == "chuteflow":
            targets = [node.module] if node.module != "chuteflow" else [f"chuteflow.{a.name}" for a in node.names]
        elif isinstance(node, ast.Import):
            targets = [alias.name for alias in node.names if alias.name.split(".")[0] == "chuteflow"]
        else:
            continue
        found |= {target.split(".")[1] for target in targets if "." in target}
    return found


def violations(package: Path, rank: dict[str, int]) -> list[str]:
    """Every import in ``package`` of a subpackage on the same or a higher layer, or of none."""
    problems = []
    for path in sorted(package.rglob("*.py")):
        parts = path.relative_to(package).parts
        if len(parts) == 1:
            continue  # the package root (__init__, __main__) sits above every layer
        own = parts[0]
        for other in sorted(_imported_subpackages(ast.parse(path.read_text(encoding="utf-8"))) - {own}):
            if other not in rank:
                problems.append(f"{path.relative_to(package)} imports chuteflow.{other}, not in the layout")
            elif rank[other] >= rank[own]:
                problems.append(
                    f"{path.relative_to(package)} (layer {rank[own]}) imports {other}/ (layer {rank[other]})"
                )
    return problems


def test_the_folders_are_those_contributing_lists():
    folders = {path.name for path in PACKAGE.iterdir() if path.is_dir() and (path / "__init__.py").exists()}
    assert folders == set(layers()), (
        f"in src/chuteflow but not in CONTRIBUTING.md: {sorted(folders - set(layers()))}; "
        f"listed but missing: {sorted(set(layers()) - folders)}"
    )


def test_no_stray_modules_at_the_package_root():
    assert sorted(path.name for path in PACKAGE.glob("*.py")) == ["__init__.py", "__main__.py"]


def test_imports_run_down_the_layers():
    assert violations(PACKAGE, layers()) == []


def test_a_wrong_way_or_sideways_import_is_reported(tmp_path):
    for name, source in {
        "physics": "from chuteflow.figures import captions\n",
        "steady": "import chuteflow.unsteady.flux\n",
        "figures": "from chuteflow.physics import walls\n",
    }.items():
        (tmp_path / name).mkdir()
        (tmp_path / name / "module.py").write_text(source)
    assert violations(tmp_path, layers()) == [
        "physics/module.py (layer 1) imports figures/ (layer 5)",
        "steady/module.py (layer 2) imports unsteady/ (layer 2)",
    ]
