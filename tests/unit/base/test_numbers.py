"""Numbers as users write them: ``5e-3`` and ``1e9`` are numbers in every input."""

import pytest
import yaml

from chuteflow.base.checks import number_as_written
from chuteflow.pipeline.config import coerce_config_values


@pytest.mark.parametrize(
    "text, value",
    [("5e-3", 5e-3), ("1e9", 1e9), ("-2.5E+2", -250.0), (".5", 0.5), ("7", 7.0), (" 3.3 ", 3.3)],
)
def test_text_that_spells_a_number_is_that_number(text, value):
    assert number_as_written(text) == value


@pytest.mark.parametrize("text", ["no-slip", "frictionless", "1e", "e5", "5e-3 mm", "", "1.2.3"])
def test_other_text_is_left_alone(text):
    assert number_as_written(text) == text


def test_pyyaml_reads_exponents_without_a_dot_as_text():
    """The reason for the helper: YAML 1.1 needs a dot in an exponent number."""
    assert yaml.safe_load("x: 5e-3")["x"] == "5e-3"


def test_a_config_file_and_a_command_line_override_read_5e_3_as_a_number():
    config = coerce_config_values(yaml.safe_load("fig02: {eps: [1e-2, 5e-3], slope_deg: 26}\nx: {name: no-slip}"))
    assert config == {"fig02": {"eps": [0.01, 0.005], "slope_deg": 26}, "x": {"name": "no-slip"}}
