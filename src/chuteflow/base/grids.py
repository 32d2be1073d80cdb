"""Parameter grids: the aspect ratios of the Figure X6 map, without numerics.

Kept apart from :mod:`chuteflow.studies.validity` (which solves both theories, with pandas) so that the
workflow can plan the map's jobs when it is parsed without importing the solvers.
"""

import math

from chuteflow.base.checks import require_in_range


def aspect_ratios(eps_min: float, eps_max: float, per_decade: int) -> list[float]:
    """ε = 10^(k/``per_decade``) for every integer k with ``eps_min`` ≤ ε ≤ ``eps_max``.

    The grid is anchored at the powers of ten, so it holds ε = 0.01 and 0.1 exactly for every
    ``per_decade``.
    """
    low = require_in_range("eps_min", eps_min, 0.0, math.inf)
    high = require_in_range("eps_max", eps_max, low, math.inf, low_open=False)
    count = int(require_in_range("per_decade", per_decade, 1, 1000, low_open=False))
    first = math.ceil(round(count * math.log10(low), 9))
    last = math.floor(round(count * math.log10(high), 9))
    if first > last:
        raise ValueError(f"no 10^(k/{count}) lies in [eps_min, eps_max] = [{low:g}, {high:g}]")
    return [10.0 ** (k / count) for k in range(first, last + 1)]
