"""Tables of Figure X6, beyond the paper: one job per (wall, ζ) column of the map, and the map.

One function per table rule, named like the rule (see :mod:`chuteflow.pipeline`).
"""

import pandas as pd

from chuteflow.studies import validity


def validity_column(settings, material, inputs):
    return {"column": validity.column_table(material=material, **settings)}


def x6_validity_map(settings, material, inputs):
    table = validity.map_table([pd.read_csv(path, dtype={"wall": str, "case": str}) for path in inputs["columns"]])
    validity.check_quoted_cases(table, pd.read_csv(inputs["uf_checks"]))
    channels = pd.DataFrame(settings["channels"])
    return {"validity_map": table, "channels": channels.assign(eps=channels["h0_mm"] / channels["W_mm"])}
