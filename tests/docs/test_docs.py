"""The documentation's generated pages follow their sources: the schema, the parsers, the figure list.

The site itself is built by ``.ci/run`` (``sphinx-build -W -n``); these tests call the generator
of ``docs/_ext/chuteflow_docs.py`` directly, so they need no Sphinx.
"""

import importlib.util
import shutil

import pytest
import yaml

from workflow_runs import FIGURES, REPOSITORY


def load_generator():
    spec = importlib.util.spec_from_file_location("chuteflow_docs", REPOSITORY / "docs" / "_ext" / "chuteflow_docs.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.fixture(scope="module")
def docs():
    return load_generator()


@pytest.fixture
def repository_copy(tmp_path):
    """The files the generator reads, copied: schema, config, and a results folder with stand-in figures."""
    for relative in ("workflow/schemas/config.schema.yaml", "config/config.yaml"):
        (tmp_path / relative).parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(REPOSITORY / relative, tmp_path / relative)
    (tmp_path / "results" / "figures").mkdir(parents=True)
    (tmp_path / "results" / "tables").mkdir(parents=True)
    (tmp_path / "results" / "tables" / "fig02_profiles.csv").write_text(
        "eps,y_hat,u_hat,slope_deg,u_m_s\n0.1,0,0,26,0\n"
    )
    for name in FIGURES:
        (tmp_path / "results" / "figures" / f"{name}.png").write_bytes(b"\x89PNG stand-in")
    return tmp_path


def test_a_key_added_to_the_schema_appears_on_the_config_page_without_editing_it(docs, repository_copy):
    schema_path = repository_copy / "workflow/schemas/config.schema.yaml"
    schema = yaml.safe_load(schema_path.read_text())
    schema["properties"]["fig02"]["properties"]["line_width_pt"] = {
        "type": "number",
        "exclusiveMinimum": 0,
        "description": "width of the profile lines, a key no page mentions",
    }
    schema["properties"]["brand_new_section"] = {
        "type": "object",
        "description": "a section added for this test",
        "properties": {"answer": {"type": "integer", "minimum": 42, "description": "the added leaf"}},
    }
    schema_path.write_text(yaml.safe_dump(schema, sort_keys=False, allow_unicode=True))

    docs.generate(repository_copy, repository_copy / "generated")
    page = (repository_copy / "generated" / "config.md").read_text()

    assert "| `fig02.line_width_pt` | number | no | > 0 |" in page
    assert "width of the profile lines, a key no page mentions" in page
    assert "## `brand_new_section`" in page and "| `brand_new_section.answer` | integer | no | ≥ 42 |" in page


def test_every_schema_key_is_on_the_config_page_with_its_shipped_value(docs):
    schema = yaml.safe_load((REPOSITORY / "workflow/schemas/config.schema.yaml").read_text())
    config = yaml.safe_load((REPOSITORY / "config/config.yaml").read_text())
    page = docs.config_reference(schema, config)
    for section, node in schema["properties"].items():
        assert f"## `{section}`" in page
        for key in node.get("properties", {}):
            assert f"| `{section}.{key}` |" in page, f"{section}.{key}"
    assert "| `fig02.slope_deg` | number | yes | > 0, < 90 | `26.0` |" in page


def test_the_cli_page_has_a_section_for_every_sub_command_the_parser_declares(docs, monkeypatch):
    from chuteflow import cli

    page = docs.cli_reference(docs.command_names())
    for command in cli.COMMANDS:
        assert f"## `chuteflow {command}`" in page and f":path: {command}" in page

    monkeypatch.setitem(cli.COMMANDS, "new-command", cli.COMMANDS["check"])
    assert "## `chuteflow new-command`" in docs.cli_reference(docs.command_names())


def test_the_parsers_the_cli_page_documents_are_the_real_ones(docs):
    docs._register_parsers()
    parser = docs.parser_depth_averaged()
    help_text = parser._subparsers._group_actions[0].choices["depth-averaged"].format_help()
    assert "--slope" in help_text and "--wall" in help_text


def test_every_figure_of_the_pipeline_gets_a_gallery_page(docs, repository_copy):
    assert set(docs.figure_names()) == set(FIGURES)
    docs.generate(repository_copy, repository_copy / "generated")
    gallery = repository_copy / "generated" / "gallery"
    assert sorted(path.stem for path in gallery.glob("*.md")) == sorted(FIGURES)
    page = (gallery / "fig07.md").read_text()
    assert "Paper Figure 7." in page and ".venv/bin/snakemake -j2 results/figures/fig07.png" in page
    assert "cross_sections:" in page  # the config section its caption reads
    assert "Equations of the paper it shows: (4.17), (6.24)–(6.30)." in page
    assert "X1: relaxation to the steady theory" in (gallery / "x1.md").read_text().splitlines()[1]
    assert "## The answer" in (gallery / "x1.md").read_text()  # the moved README text


def test_a_missing_figure_stops_the_build_naming_the_file_and_the_command(docs, repository_copy):
    (repository_copy / "results" / "figures" / "fig03.png").unlink()
    with pytest.raises(RuntimeError, match=r"fig03\.png.*snakemake -j2"):
        docs.generate(repository_copy, repository_copy / "generated")


def test_output_columns_get_their_unit_from_their_name(docs, repository_copy):
    page = docs.output_reference(repository_copy / "results" / "tables")
    assert "| `slope_deg` | ° |" in page and "| `u_m_s` | m s⁻¹ |" in page and "| `eps` | – |" in page


@pytest.mark.parametrize(
    ("line", "escaped"),
    [
        pytest.param("speed |û| of the wall", "speed \\|û\\| of the wall", id="absolute-value"),
        pytest.param("``|x|`` and :math:`|u|`", "``|x|`` and :math:`|u|`", id="literals-kept"),
        pytest.param("| a | b |", "| a | b |", id="table-row-kept"),
    ],
)
def test_absolute_values_in_docstrings_are_not_read_as_substitutions(docs, line, escaped):
    assert docs.escape_bars([line]) == [escaped]
    assert docs.escape_bars([".. math::", "", "   |u| = 1"]) == [".. math::", "", "   |u| = 1"]
