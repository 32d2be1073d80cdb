"""Tables of §7 with measured data: validated copies of the measured files, Figure 9 and the misfits.

One function per table rule, named like the rule (see :mod:`chuteflow.pipeline`).
"""

import pandas as pd

from chuteflow import experiments, sweeps
from chuteflow.measurements import MASS_FLUX, SCHEMAS, SURFACE_VELOCITY

MISFIT_COLUMNS = ["quantity", "W_mm", "zeta_deg", "h0_mm", "zeta_w_deg", "points", "points_excluded",
                  "rms_rel_misfit_viscous", "rms_rel_misfit_inviscid"]
"""The columns of the misfit table, also when it has no rows."""


def measurements(settings, material, inputs):
    """Validated copies of the measured-data files; empty tables where none is supplied."""
    return {
        name: experiments.load_measurements(inputs[name], name, material)
        if name in inputs
        else experiments.empty_measurements(name)
        for name in SCHEMAS
    }


def fig09_mass_flux(settings, material, inputs):
    measured = pd.read_csv(inputs["measured"])
    series = [(s["W_mm"], s["zeta_deg"]) for s in settings["series"]]
    series += [
        pair for pair in measured[["W_mm", "zeta_deg"]].drop_duplicates().itertuples(index=False, name=None)
        if pair not in series
    ]
    h0_mm = sweeps.evenly_spaced(settings["h0_min_mm"], settings["h0_max_mm"], settings["points"])
    return {"flux": sweeps.mass_flux_table(series, h0_mm, settings["zeta_w_deg"], material)}


def experiment_misfit(settings, material, inputs):
    misfits = [
        misfit(table, material, settings["zeta_w_deg"])
        for misfit, table in (
            (experiments.mass_flux_misfit, pd.read_csv(inputs[MASS_FLUX])),
            (experiments.surface_velocity_misfit, pd.read_csv(inputs[SURFACE_VELOCITY])),
        )
        if len(table)
    ]
    return {"misfit": pd.concat(misfits, ignore_index=True) if misfits else pd.DataFrame(columns=MISFIT_COLUMNS)}
