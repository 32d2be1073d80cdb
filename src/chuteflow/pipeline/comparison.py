"""Tables that compare the two theories, and each with the paper: Figures 7, 8, 10, 11 and the û_f checks.

One function per table rule, named like the rule (see :mod:`chuteflow.pipeline`).
"""

import pandas as pd

from chuteflow.physics.walls import Wall
from chuteflow.pipeline import cross_section_cases
from chuteflow.reproducibility.artefacts import read_tables
from chuteflow.studies import comparison, sweeps


def uf_checks(settings, material, inputs):
    quoted = pd.read_csv(inputs["quoted"], dtype={"paper": str})
    return {"checks": comparison.uf_checks(quoted, read_tables(inputs["full"]), material)}


def fig07_depth_averaged(settings, material, inputs):
    full = [pd.read_csv(path) for path in inputs["full"]]
    return {
        "profiles": comparison.depth_averaged_comparison(
            cross_section_cases(settings), full, "y_hat", settings["y_points"], material
        )
    }


def fig08_width_averaged(settings, material, inputs):
    full = [pd.read_csv(path) for path in inputs["full"]]
    return {
        "profiles": comparison.depth_averaged_comparison(
            cross_section_cases(settings), full, "z_hat", settings["z_points"], material
        )
    }


def surface_velocity(settings, material, inputs):
    depth_averaged = sweeps.surface_velocity_table(
        settings["W_mm"],
        settings["h0_mm"],
        settings["slope_deg"],
        [Wall.of(wall, f"walls[{i}]") for i, wall in enumerate(settings["walls"])],
        settings["y_points"],
        material,
    )
    return {
        "surface": comparison.surface_velocity_comparison(
            depth_averaged,
            pd.read_csv(inputs["full"]),
            Wall.of(settings["full_wall"], "full_wall"),
            pd.read_csv(inputs["measured"]),
            material,
        )
    }
