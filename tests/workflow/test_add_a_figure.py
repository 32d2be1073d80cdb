"""Adding a figure touches its own module, its config section and its schema entry, and nothing else.

In a copy of a completed run, a new figure (X10, past the nine extra figures the workflow once
allowed) is added through that path alone: a module of ``chuteflow.figures`` that draws from an
existing table (Figure 2's), a config section and its schema entry.  A dry run of the default
target then plans that figure's job and the manifest, and nothing else; a real run draws it
from the table, records it in the manifest and captions it from its config section.
"""

import json
import textwrap

import yaml

from workflow_runs import job_counts, snakemake_process

MODULE = textwrap.dedent('''
    """Figure X10 (added by a test): û(ŷ) of the widest channel of Figure 2."""

    from chuteflow.figures.declaration import Figure, table


    def draw(profiles: str):
        """The profile of the smallest ε of Figure 2's table, in the configured colour."""
        import pandas as pd

        from chuteflow.figures.style import plt

        table_ = pd.read_csv(profiles)
        widest = table_[table_["eps"] == table_["eps"].min()]
        figure, axis = plt.subplots(figsize=(4.0, 3.0))
        axis.plot(widest["y_hat"], widest["u_hat"], color="tab:green")
        return figure


    FIGURE = Figure(
        name="x10",
        tables={"profiles": table("fig02_profiles", "profiles")},
        config=("x10",),
        caption="Beyond the paper, X10: the widest channel of Figure 2, {x10[note]}.",
        draw=draw,
    )
''')


def add_figure(workdir) -> list[str]:
    """Add Figure X10 to the copy ``workdir``; the files written, relative to it."""
    module = workdir / "src" / "chuteflow" / "figures" / "x10.py"
    module.write_text(MODULE)
    config_file = workdir / "config" / "config.yaml"
    config = yaml.safe_load(config_file.read_text())
    config["x10"] = {"note": "drawn by an added module"}
    config_file.write_text(yaml.safe_dump(config))
    schema_file = workdir / "workflow" / "schemas" / "config.schema.yaml"
    schema = yaml.safe_load(schema_file.read_text())
    schema["properties"]["x10"] = {
        "type": "object",
        "description": "Figure X10 (added by a test)",
        "additionalProperties": False,
        "required": ["note"],
        "properties": {"note": {"type": "string", "description": "words for the caption", "default": ""}},
    }
    schema_file.write_text(yaml.safe_dump(schema, allow_unicode=True, sort_keys=False))
    return [str(path.relative_to(workdir)) for path in (module, config_file, schema_file)]


def test_a_figure_is_added_by_its_module_config_section_and_schema_entry_alone(completed_copy):
    workdir = completed_copy
    touched = add_figure(workdir)
    assert touched == ["src/chuteflow/figures/x10.py", "config/config.yaml", "workflow/schemas/config.schema.yaml"]
    # Its own processes: this test process has imported chuteflow from the repository, not the copy.
    dry = snakemake_process(workdir, "--dry-run")
    assert dry.returncode == 0, (dry.stdout + dry.stderr)[-3000:]
    assert job_counts(dry.stdout + dry.stderr) == {"figure": 1, "manifest": 1, "all": 1}
    assert "results/figures/x10.png" in dry.stdout
    run = snakemake_process(workdir)
    assert run.returncode == 0, (run.stdout + run.stderr)[-3000:]
    png = workdir / "results" / "figures" / "x10.png"
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and (workdir / "results" / "figures" / "x10.pdf").is_file()
    entry = json.loads((workdir / "results" / "manifest.json").read_text())["artefacts"]["results/figures/x10.png"]
    assert entry["rule"] == "figure"
    assert entry["config"] == {
        "tables": {"profiles": "results/tables/fig02_profiles.csv"},
        "settings": {"x10": {"note": "drawn by an added module"}},
    }
    assert "src/chuteflow/figures/x10.py" in entry["code_files"]
    assert "src/chuteflow/figures/x6.py" not in entry["code_files"]
    rerun = snakemake_process(workdir, "--dry-run")
    assert "Nothing to be done" in rerun.stdout + rerun.stderr
