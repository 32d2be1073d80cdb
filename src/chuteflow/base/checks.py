"""Input checks shared by the models: each error names the parameter, its value and the valid range."""

import math
import re

import numpy as np

NUMBER = re.compile(r"[-+]?(\d+(\.\d*)?|\.\d+)([eE][-+]?\d+)?")
"""A number as users write it, ``5e-3`` and ``1e9`` included (YAML 1.1, which PyYAML reads,
takes exponents without a dot for text)."""


def number_as_written(value):
    """``value`` as a float if it is text that spells a number (``"5e-3"``, ``"1e9"``), else unchanged.

    PyYAML reads ``5e-3`` and ``1e9`` as strings; config files, scenario files and command-line
    overrides pass their values through this so that such numbers are numbers everywhere.
    """
    if isinstance(value, str) and NUMBER.fullmatch(value.strip()):
        return float(value)
    return value


def require_finite(name: str, value: float) -> float:
    """Return ``float(value)``, or raise ``ValueError`` if it is not a finite number."""
    try:
        number = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"{name} = {value!r} is not a number") from None
    if not math.isfinite(number):
        raise ValueError(f"{name} = {number!r} is not finite")
    return number


def require_within(name: str, values, low: float, high: float) -> np.ndarray:
    """Return ``values`` as a float array if every entry is finite and in [``low``, ``high``].

    Otherwise raise ``ValueError`` naming the parameter, the first bad value and the range.
    """
    array = np.asarray(values, dtype=float)
    bad = ~np.isfinite(array) | (array < low) | (array > high)
    if np.any(bad):
        raise ValueError(f"{name} = {array[bad].ravel()[0]:g} is outside the valid range [{low:g}, {high:g}]")
    return array


def require_in_range(
    name: str,
    value: float,
    low: float,
    high: float,
    *,
    low_open: bool = True,
    high_open: bool = True,
    why: str = "",
) -> float:
    """Return ``value`` if it lies in the interval from ``low`` to ``high``, else raise ``ValueError``.

    The interval is open or closed at each end as ``low_open``/``high_open`` say; ``why`` is
    appended to the message to tell the user what goes wrong outside the range.
    """
    number = require_finite(name, value)
    below = number <= low if low_open else number < low
    above = number >= high if high_open else number > high
    if below or above:
        left = "(" if low_open else "["
        right = ")" if high_open else "]"
        reason = f": {why}" if why else ""
        raise ValueError(f"{name} = {number:g} is outside the valid range {left}{low:g}, {high:g}{right}{reason}")
    return number


def check_aspect_ratio(eps: float) -> float:
    """Return ε = h₀/W if it is a positive finite number, else raise ``ValueError``."""
    return require_in_range("eps", eps, 0.0, math.inf)
