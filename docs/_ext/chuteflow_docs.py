"""Pages of the chuteflow documentation generated from the repository when Sphinx starts.

Nothing here is written by hand twice: the config reference comes from
``workflow/schemas/config.schema.yaml`` (with the shipped values of ``config/config.yaml``),
the CLI reference from the argparse parsers (:data:`chuteflow.cli.COMMANDS`), the output-table
reference from the headers of ``results/tables/*.csv`` (units from the name suffixes, as
CONTRIBUTING.md defines them), and one gallery page per figure of the pipeline from the figure
list, the captions and the manifest of the last run. Each generator is a plain function from
data to Markdown, so ``tests/docs/test_docs.py`` can call it on a modified input.

The figure list is :func:`figure_names`: the names of the registry
:data:`chuteflow.figures.FIGURES` (one declaration per figure module), and before the registry
the names of ``chuteflow.figures.captions.CAPTIONS``; the config sections of a page come from
the declaration too (:func:`config_sections`), its caption from
:func:`chuteflow.figures.captions.caption`.
"""

from __future__ import annotations

import csv
import json
import os
import re
import shutil
from pathlib import Path

import yaml

DOCS = Path(__file__).resolve().parents[1]
REPOSITORY = DOCS.parent
GENERATED = DOCS / "_generated"
FIGURE_NAME = re.compile(r"fig[0-9][0-9]|x[0-9]")
EQUATION = re.compile(r"\(\d\.\d+\)(?:–\(\d\.\d+\))?")
"""An equation number or range of the paper as the captions cite it: (4.17), (6.24)–(6.30)."""

# ----------------------------------------------------------------------------------------------
# The figure list
# ----------------------------------------------------------------------------------------------


def figure_names() -> list[str]:
    """Every figure the pipeline draws (fig02 … fig11, x1 … x6), from the registry of declarations."""
    import chuteflow.figures as figures

    registry = getattr(figures, "FIGURES", None)  # the registry of declarations, once it lands
    if registry is not None:
        names = [getattr(entry, "name", entry) for entry in registry]
    else:
        from chuteflow.figures.captions import CAPTIONS

        names = list(CAPTIONS)
    # The figures drawn as PDF and PNG (the figure rule's wildcard); x4_animation is the GIF of X4.
    return [name for name in names if FIGURE_NAME.fullmatch(name)]


def figure_caption(name: str, config: dict) -> str:
    """The caption of figure ``name`` filled in with ``config`` (the one the report shows)."""
    from chuteflow.figures.captions import caption

    return caption(name, config)


def is_paper_figure(name: str) -> bool:
    """Figures 2–11 of the paper are ``figNN``; the figures beyond the paper are ``xN``."""
    return name.startswith("fig")


# ----------------------------------------------------------------------------------------------
# Config reference
# ----------------------------------------------------------------------------------------------


def _resolve(node: dict, schema: dict) -> dict:
    """``node`` with a ``$ref`` into ``definitions`` replaced by its target (own keys win)."""
    while "$ref" in node:
        target = schema["definitions"][node["$ref"].rsplit("/", 1)[-1]]
        node = {**target, **{k: v for k, v in node.items() if k != "$ref"}}
    return node


def _type_of(node: dict, schema: dict) -> str:
    node = _resolve(node, schema)
    if "enum" in node:
        return " \\| ".join(f"`{value}`" for value in node["enum"])
    if "oneOf" in node or "anyOf" in node:
        return " or ".join(_type_of(option, schema) for option in node.get("oneOf", node.get("anyOf")))
    kind = node.get("type", "")
    if isinstance(kind, list):
        kind = " or ".join(kind)
    if kind == "array":
        items = node.get("items")
        return f"list of {_type_of(items, schema)}" if items else "list"
    return kind


def _range_of(node: dict, schema: dict) -> str:
    node = _resolve(node, schema)
    bounds = []
    for key, sign in (
        ("minimum", "≥"),
        ("exclusiveMinimum", ">"),
        ("maximum", "≤"),
        ("exclusiveMaximum", "<"),
        ("minItems", "items ≥"),
        ("maxItems", "items ≤"),
    ):
        if key in node:
            bounds.append(f"{sign} {node[key]}")
    if node.get("type") == "array" and isinstance(node.get("items"), dict):
        inner = _range_of(node["items"], schema)
        if inner:
            bounds.append(f"each {inner}")
    return ", ".join(bounds)


def _description(node: dict, schema: dict) -> str:
    own = node.get("description")
    return own if own else _resolve(node, schema).get("description", "")


def _shown(value) -> str:
    if value is None:
        return ""
    text = json.dumps(value, ensure_ascii=False)
    return f"`{text}`" if len(text) <= 60 else f"`{text[:57]}…`"


def _escape(text: str) -> str:
    return str(text).replace("|", "\\|").replace("\n", " ")


def _rows(properties: dict, required: list, schema: dict, config: dict | None, prefix: str) -> list[str]:
    rows = []
    for key, raw in properties.items():
        node = _resolve(raw, schema)
        dotted = f"{prefix}.{key}" if prefix else key
        value = config.get(key) if isinstance(config, dict) else None
        rows.append(
            f"| `{dotted}` | {_escape(_type_of(raw, schema))} | {'yes' if key in required else 'no'} | "
            f"{_escape(_range_of(raw, schema))} | {_escape(_shown(value))} | {_escape(_description(raw, schema))} |"
        )
        if node.get("type") == "object" and "properties" in node:
            rows += _rows(node["properties"], node.get("required", []), schema, value, dotted)
        items = node.get("items")
        if node.get("type") == "array" and isinstance(items, dict):
            item = _resolve(items, schema)
            if item.get("type") == "object" and "properties" in item:
                first = value[0] if isinstance(value, list) and value and isinstance(value[0], dict) else None
                rows += _rows(item["properties"], item.get("required", []), schema, first, f"{dotted}[]")
    return rows


def config_reference(schema: dict, config: dict | None = None) -> str:
    """The config keys of ``schema`` as Markdown: one section and table per top-level key.

    ``config`` (the shipped ``config/config.yaml``) supplies the value column.
    """
    config = config or {}
    lines = [
        "# Config keys",
        "",
        "Generated from `workflow/schemas/config.schema.yaml` when the documentation is built; the",
        "*shipped* column is the value in `config/config.yaml` (for a list of sections, its first",
        "entry). Nested keys are dotted; `[]` marks the keys of each entry of a list. Unknown keys",
        "are rejected (`additionalProperties: false`), naming the key, before any job runs.",
        "",
    ]
    top_required = schema.get("required", [])
    for key, raw in schema.get("properties", {}).items():
        node = _resolve(raw, schema)
        lines += [f"## `{key}`", ""]
        if _description(raw, schema):
            lines += [_description(raw, schema) + ("" if key in top_required else " (optional section)"), ""]
        header = ["| key | type | required | range | shipped | meaning |", "|---|---|---|---|---|---|"]
        if node.get("type") == "object" and "properties" in node:
            body = _rows(node["properties"], node.get("required", []), schema, config.get(key), key)
        else:
            body = _rows({key: raw}, top_required, schema, config, "")
        lines += header + body + [""]
    return "\n".join(lines)


# ----------------------------------------------------------------------------------------------
# CLI reference
# ----------------------------------------------------------------------------------------------


def command_names() -> list[str]:
    """The sub-commands of ``chuteflow``, as the CLI declares them."""
    from chuteflow.cli import COMMANDS

    return list(COMMANDS)


def _parser_factory(command: str):
    def parser():
        from chuteflow.cli import build_parser

        return build_parser(command)

    parser.__doc__ = f"The parser of ``chuteflow`` with the arguments of ``{command}`` built."
    return parser


# sphinx-argparse imports a function without arguments; one per sub-command, made from the list.
PARSERS = {}


def _register_parsers() -> None:
    for command in command_names():
        name = "parser_" + command.replace("-", "_")
        PARSERS[command] = name
        globals()[name] = _parser_factory(command)


def cli_reference(commands: list[str]) -> str:
    """The CLI page: the top-level parser and one section per sub-command, from argparse."""
    lines = [
        "# Command line",
        "",
        "Generated from the argparse parsers (`chuteflow.cli.build_parser`) when the documentation",
        "is built. An out-of-range value prints one line naming the option and its valid range and",
        "exits with status 2; a solver that does not converge exits with status 1.",
        "",
        "```{eval-rst}",
        ".. argparse::",
        "   :module: chuteflow.cli",
        "   :func: build_parser",
        "   :prog: chuteflow",
        "   :nosubcommands:",
        "```",
        "",
    ]
    for command in commands:
        lines += [
            f"## `chuteflow {command}`",
            "",
            "```{eval-rst}",
            ".. argparse::",
            "   :module: chuteflow_docs",
            f"   :func: {PARSERS.get(command, 'parser_' + command.replace('-', '_'))}",
            "   :prog: chuteflow",
            f"   :path: {command}",
            "   :nodescription:",
            "```",
            "",
        ]
    return "\n".join(lines)


# ----------------------------------------------------------------------------------------------
# Output tables
# ----------------------------------------------------------------------------------------------

UNITS = (
    ("_kg_m3", "kg m⁻³"),
    ("_m_s2", "m s⁻²"),
    ("_kg_s", "kg s⁻¹"),
    ("_m_s", "m s⁻¹"),
    ("_s_inv", "s⁻¹"),
    ("_per_m", "m⁻¹"),
    ("_deg", "°"),
    ("_mm", "mm"),
    ("_kg", "kg"),
    ("_m", "m"),
    ("_s", "s"),
    ("_hat", "scaled (hat variable)"),
)
"""Unit of a column from its name (CONTRIBUTING.md: units are in names; none means dimensionless)."""


def unit_of(column: str) -> str:
    """The unit a column name states by its suffix (longest suffix first), or dimensionless."""
    base = column.removesuffix("_error").removesuffix("_err")
    for suffix, unit in UNITS:
        if base.endswith(suffix) or base == suffix[1:]:
            return unit
    return "–"


def output_reference(tables: Path) -> str:
    """One section per table in ``tables`` (``results/tables``) with its columns and units."""
    lines = [
        "# Output tables",
        "",
        "Generated from the headers of `results/tables/*.csv` of the last pipeline run. The unit is",
        "read from the column name (`_deg`, `_mm`, `_m`, `_m_s`, `_kg_s`, `_s`, …; a name without",
        "one is dimensionless, `_hat` marks the paper's scaled variables). `*_error` columns are",
        "error estimates of the column they name. Every table is compared with",
        "`tests/reference/tables/` by `chuteflow check`; `results/manifest.json` records which job",
        "made it.",
        "",
    ]
    for path in sorted(tables.glob("*.csv")):
        with path.open(newline="", encoding="utf-8") as handle:
            header = next(csv.reader(line for line in handle if not line.startswith("#")), [])
            rows = sum(1 for _ in handle)
        lines += [f"## `{path.name}`", "", f"{rows} rows.", "", "| column | unit |", "|---|---|"]
        lines += [f"| `{column}` | {unit_of(column)} |" for column in header]
        lines.append("")
    return "\n".join(lines)


# ----------------------------------------------------------------------------------------------
# Gallery
# ----------------------------------------------------------------------------------------------


def figure_tables(name: str, manifest: dict) -> list[str]:
    """The tables figure ``name`` is drawn from, as the manifest of the last run records them.

    The manifest's entry for ``results/figures/NAME.png`` carries the ``figure`` rule's
    parameters, whose ``tables`` map the figure's inputs to their paths.
    """
    entry = manifest.get("artefacts", {}).get(f"results/figures/{name}.png", {})
    tables = entry.get("config", {}).get("tables", {})
    return sorted({path for path in tables.values() if isinstance(path, str) and path.endswith(".csv")})


def config_sections(name: str, config: dict) -> dict:
    """The config sections figure ``name`` reads: its declaration's ``config`` (the registry), or,
    before the registry, the sections its caption template reads (``{fig10[W_mm]}`` reads ``fig10``).
    """
    import chuteflow.figures as figures

    if hasattr(figures, "figure"):
        used = set(figures.figure(name).config)
    else:
        import string

        from chuteflow.figures.captions import CAPTIONS

        used = {field.split("[")[0] for _, field, _, _ in string.Formatter().parse(CAPTIONS[name]) if field}
    return {section: config[section] for section in config if section in used}


def figure_page(name: str, caption: str, tables: list[str], sections: dict, image: str, text: str | None) -> str:
    """The gallery page of one figure: the PNG, its caption, parameters, tables and rebuild command."""
    title = caption.split(".", 1)[0]
    number = title.replace("Paper ", "") if is_paper_figure(name) else name.upper()
    heading = f"# {number}" + ("" if is_paper_figure(name) else f": {_subject(caption)}")
    if text is not None and text.startswith("# "):  # the page text names its own title
        heading, _, text = text.partition("\n")
    lines = [
        f"({name})=",
        heading,
        "",
        f"```{{figure}} {image}",
        f":alt: {number}",
        ":width: 100%",
        "",
        caption,
        "```",
        "",
    ]
    equations = list(dict.fromkeys(EQUATION.findall(caption)))
    if equations:
        lines += ["Equations of the paper it shows: " + ", ".join(equations) + ".", ""]
    if text is not None:
        lines += [text.rstrip(), ""]
    lines += ["## Parameters", "", "From `config/config.yaml` (see {doc}`/reference/config`):", "", "```yaml"]
    lines += [yaml.safe_dump(sections, sort_keys=False, allow_unicode=True, width=100).rstrip(), "```", ""]
    lines += ["## Tables", ""]
    if tables:
        lines += [f"- `{table}`" for table in tables]
    else:
        lines.append("The manifest of the last run lists no tables for this figure.")
    lines += [
        "",
        "Columns and units: {doc}`/reference/outputs`.",
        "",
        "## Rebuild",
        "",
        "```bash",
        f".venv/bin/snakemake -j2 results/figures/{name}.png",
        "```",
        "",
    ]
    return "\n".join(lines)


def _subject(caption: str) -> str:
    """``"Beyond the paper, X1: relaxation to the steady theory (tests …). …"`` → its subject."""
    head = caption.split(":", 1)[1] if ":" in caption else caption
    return head.split("(")[0].split(".")[0].strip()


# ----------------------------------------------------------------------------------------------
# Sphinx glue
# ----------------------------------------------------------------------------------------------


def _write(path: Path, text: str) -> None:
    """Write only when the text changed, so Sphinx does not re-read unchanged pages."""
    path.parent.mkdir(parents=True, exist_ok=True)
    if not path.exists() or path.read_text(encoding="utf-8") != text:
        path.write_text(text, encoding="utf-8")


def generate(repository: Path = REPOSITORY, out: Path = GENERATED, results: Path | None = None) -> list[Path]:
    """Write every generated page under ``out``; fail with the command to run if results are missing.

    ``results`` is the pipeline's output folder, ``repository/results`` unless given (or set in
    the environment variable ``CHUTEFLOW_DOCS_RESULTS``, to build against another run).
    """
    results = Path(results or os.environ.get("CHUTEFLOW_DOCS_RESULTS") or repository / "results")
    schema = yaml.safe_load((repository / "workflow/schemas/config.schema.yaml").read_text(encoding="utf-8"))
    config = yaml.safe_load((repository / "config/config.yaml").read_text(encoding="utf-8"))
    written = []

    def emit(relative: str, text: str) -> None:
        _write(out / relative, text)
        written.append(out / relative)

    emit("config.md", config_reference(schema, config))
    emit("cli.md", cli_reference(command_names()))
    emit("outputs.md", output_reference(results / "tables"))

    manifest_path = results / "manifest.json"
    manifest = json.loads(manifest_path.read_text(encoding="utf-8")) if manifest_path.exists() else {}
    missing = []
    for name in figure_names():
        png = results / "figures" / f"{name}.png"
        if not png.exists():
            missing.append(str(png))
            continue
        image = out / "gallery" / "img" / f"{name}.png"
        image.parent.mkdir(parents=True, exist_ok=True)
        if not image.exists() or image.read_bytes() != png.read_bytes():
            shutil.copyfile(png, image)
        text_file = DOCS / "beyond" / "text" / f"{name}.md"
        text = text_file.read_text(encoding="utf-8") if text_file.exists() else None
        emit(
            f"gallery/{name}.md",
            figure_page(
                name,
                figure_caption(name, config),
                figure_tables(name, manifest),
                config_sections(name, config),
                f"img/{name}.png",
                text,
            ),
        )
    if missing:
        raise RuntimeError(
            "the gallery shows the pipeline's figures, and these are missing: "
            + ", ".join(missing)
            + ". Run `.venv/bin/snakemake -j2` first."
        )
    return written


def _on_builder_inited(app) -> None:
    generate()


def _resolve_short_reference(app, env, node, contnode):
    """Resolve ``Wall.of`` or ``convergence_study`` in a docstring when it names one documented object.

    Docstrings name objects the way their module imports them; Sphinx looks them up only in the
    current module and at the top level. Here a reference is linked to the one documented object
    it is a suffix of, looked for first in the current class, then the current module, then
    anywhere; ``package.name`` also finds ``package.module.name``. An ambiguous or unknown
    reference stays unresolved, and ``-n`` reports it.
    """
    if node.get("refdomain") != "py":
        return None
    target = node.get("reftarget", "").lstrip("~.")
    objects = env.get_domain("py").objects
    module, cls = node.get("py:module") or "", node.get("py:class") or ""
    prefix, _, last = target.rpartition(".")
    scopes = [f"{module}.{cls}." if module and cls else None, f"{module}." if module else None, ""]
    for scope in filter(lambda s: s is not None, scopes):
        matches = [name for name in objects if name.startswith(scope) and name.endswith("." + target)]
        if not matches and prefix and not scope:
            matches = [
                name
                for name in objects
                if name.startswith(prefix + ".")
                and name.endswith("." + last)
                and name.count(".") == target.count(".") + 1
            ]
        if len(matches) == 1:
            from sphinx.util.nodes import make_refnode

            entry = objects[matches[0]]
            return make_refnode(app.builder, node["refdoc"], entry.docname, entry.node_id, contnode, matches[0])
        if matches:
            return None
    return None


_LITERAL = re.compile(r"(``.*?``|:[a-z:]+:`[^`]*`|`[^`]*`_?)")


def escape_bars(lines: list[str]) -> list[str]:
    """``|û|`` is an absolute value in these docstrings, not an RST substitution: escape the bars.

    Bars inside inline literals and roles (``:math:``), in a directive (``.. math:: |u|``) and the
    indented body of a directive or a ``::`` block are left alone, and so are table rows (lines
    that start and end with ``|``) and grid-table borders.
    """
    out, block_indent = [], None
    for line in lines:
        stripped = line.strip()
        indent = len(line) - len(line.lstrip())
        if block_indent is not None:
            if not stripped or indent > block_indent:
                out.append(line)
                continue
            block_indent = None
        directive = stripped.startswith(".. ") and "::" in stripped
        table = (
            stripped.startswith("|") and stripped.endswith("|") and stripped.count("|") > 2
        ) or stripped.startswith(("+-", "+="))
        if directive or table or "|" not in line:
            out.append(line)
        else:
            parts = _LITERAL.split(line)
            out.append("".join(part if i % 2 else part.replace("|", "\\|") for i, part in enumerate(parts)))
        if directive or stripped.endswith("::"):
            block_indent = indent
    return out


def _escape_help(data):
    """The parsed parser of sphinx-argparse with the bars of every help text escaped (``|û|``)."""
    if isinstance(data, dict):
        return {
            key: escape_bars([value])[0] if key == "help" and isinstance(value, str) else _escape_help(value)
            for key, value in data.items()
        }
    if isinstance(data, list):
        return [_escape_help(item) for item in data]
    return data


def _patch_sphinx_argparse() -> None:
    """Help texts are RST to sphinx-argparse; the CLI's ``|û|`` must not become a substitution."""
    import sphinxarg.ext

    parse = sphinxarg.ext.parse_parser
    if getattr(parse, "escapes_bars", False):
        return

    def parse_parser(*args, **kwargs):
        return _escape_help(parse(*args, **kwargs))

    parse_parser.escapes_bars = True
    sphinxarg.ext.parse_parser = parse_parser


def _on_docstring(app, what, name, obj, options, lines) -> None:
    lines[:] = escape_bars(lines)


def setup(app):
    """Register the generation step (runs before Sphinx reads any page) and the reference resolver."""
    _register_parsers()
    _patch_sphinx_argparse()
    app.connect("builder-inited", _on_builder_inited)
    app.connect("missing-reference", _resolve_short_reference)
    app.connect("autodoc-process-docstring", _on_docstring, priority=400)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
