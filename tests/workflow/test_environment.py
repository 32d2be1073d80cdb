"""The environments: the conda env of the rules pins what constraints.txt pins, and the package metadata."""

import re
import tomllib

import yaml

from workflow_runs import REPOSITORY

CONDA_NAMES = {"matplotlib": "matplotlib-base", "pyyaml": "pyyaml"}
"""PyPI name → conda-forge name, where they differ."""


def constraints() -> dict[str, str]:
    pins = {}
    for line in (REPOSITORY / "constraints.txt").read_text().splitlines():
        name, _, version = line.strip().partition("==")
        pins[name.lower()] = version
    return pins


def runtime_dependencies() -> list[str]:
    project = tomllib.loads((REPOSITORY / "pyproject.toml").read_text())["project"]
    return [re.split(r"[<>=!~ ]", requirement)[0].lower() for requirement in project["dependencies"]]


def test_the_conda_env_pins_every_runtime_dependency_at_the_constraints_version():
    env = yaml.safe_load((REPOSITORY / "workflow" / "envs" / "chuteflow.yaml").read_text())
    conda = dict(item.split("=", 1) for item in env["dependencies"] if isinstance(item, str))
    pins = constraints()
    needed = {name for name in runtime_dependencies() if name != "snakemake"}  # snakemake runs the env
    for name in needed:
        assert conda[CONDA_NAMES.get(name, name)] == pins[name], name
    assert conda["python"] == "3.11"
    assert set(conda) == {CONDA_NAMES.get(n, n) for n in needed} | {"python"}


def test_every_dependency_is_pinned_and_the_licence_is_shipped():
    pins = constraints()
    assert all(name in pins for name in runtime_dependencies())
    project = tomllib.loads((REPOSITORY / "pyproject.toml").read_text())["project"]
    assert project["license"] == "MIT" and project["license-files"] == ["LICENSE"]
    assert (REPOSITORY / "LICENSE").read_text().startswith("MIT License")
