"""Tables of Figure X5, beyond the paper: is there one wall law for both theories.

One function per table rule, named like the rule (see :mod:`chuteflow.pipeline`).
"""

import numpy as np

from chuteflow.physics.walls import Wall
from chuteflow.steady.channel import Channel
from chuteflow.studies import unification


def x5_wall_law(settings, material, inputs):
    channels = [
        Channel.scaled(channel["h0_mm"] / channel["W_mm"], channel["slope_deg"], material=material, name=name)
        for name, channel in settings["channels"].items()
    ]
    pairs = [
        {"name": pair["name"], "depth_averaged": Wall.of(pair["depth_averaged"]), "full": Wall.of(pair["full"])}
        for pair in settings["pairs"]
    ]
    sweep = settings["constant_sweep"]
    tables = unification.wall_law_tables(
        channels,
        pairs,
        settings["fits"],
        Wall.of(settings["full_wall"]),
        np.linspace(sweep["min_deg"], sweep["max_deg"], sweep["points"]).tolist(),
        settings["levels"],
        settings["y_points"],
        material,
    )
    return {"wall_law": tables["cases"], "profiles": tables["profiles"], "sweep": tables["sweep"]}
