"""Tables of §7 with measured data: validated copies of the measured files, Figure 9 and the misfits.

One function per table rule, named like the rule (see :mod:`chuteflow.pipeline`).
"""

import pandas as pd

from chuteflow.measured import misfit as experiments
from chuteflow.measured.observations import observations
from chuteflow.measured.schemas import MASS_FLUX, SCHEMAS, SURFACE_VELOCITY
from chuteflow.physics.walls import Wall
from chuteflow.studies import sweeps

MISFIT_COLUMNS = [
    "quantity",
    "W_mm",
    "slope_deg",
    "h0_mm",
    "zeta_w_deg",
    "points",
    "points_excluded",
    "rms_rel_misfit_viscous",
    "rms_rel_misfit_inviscid",
]
"""The columns of the misfit table, also when it has no rows."""

FIT_COLUMNS = [
    "theory",
    "model",
    "parameter",
    "value",
    "ci_low",
    "ci_high",
    "identifiable",
    "mesh_error",
    "note",
    "residual_rms",
    "points",
    "weighted",
    "sticking_deg",
    "resolution",
]
"""The columns of the wall-friction fit table: one row per fitted parameter of each theory and
model; ``sticking_deg`` is the angle from which every measured channel's walls stick (ζ_w*_max
of the depth-averaged theory, ζ₂ of the full one), ``mesh_error`` and ``resolution`` are the
full theory's (empty for the depth-averaged one)."""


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
    series = [(s["W_mm"], s["slope_deg"]) for s in settings["series"]]
    series += [
        pair
        for pair in measured[["W_mm", "slope_deg"]].drop_duplicates().itertuples(index=False, name=None)
        if pair not in series
    ]
    h0_mm = sweeps.evenly_spaced(settings["h0_min_mm"], settings["h0_max_mm"], settings["points"])
    return {"flux": sweeps.mass_flux_table(series, h0_mm, Wall.of(settings["wall"], "fig09.wall"), material)}


def experiment_misfit(settings, material, inputs):
    misfits = [
        misfit(table, material, Wall.of(settings["wall"], "experiments.wall"))
        for misfit, table in (
            (experiments.mass_flux_misfit, pd.read_csv(inputs[MASS_FLUX])),
            (experiments.surface_velocity_misfit, pd.read_csv(inputs[SURFACE_VELOCITY])),
        )
        if len(table)
    ]
    return {"misfit": pd.concat(misfits, ignore_index=True) if misfits else pd.DataFrame(columns=MISFIT_COLUMNS)}


def experiment_fit(settings, material, inputs):
    """The wall friction fitted to the measured files (:func:`chuteflow.measured.fitting.fit_wall_friction`)
    for each theory of ``settings["theories"]`` and model of ``settings["models"]``; no rows
    when no file is supplied.
    """
    tables = {}
    for name in (MASS_FLUX, SURFACE_VELOCITY):
        table = pd.read_csv(inputs[name])
        table.attrs["source"] = inputs[name]
        tables[name] = table if len(table) else None
    if all(table is None for table in tables.values()):
        return {"fit": pd.DataFrame(columns=FIT_COLUMNS)}
    from chuteflow.measured import fitting  # the full-rheology solver: loaded by this job only, not by the others here

    data = observations(tables[SURFACE_VELOCITY], tables[MASS_FLUX], material)
    rows = []
    for theory in settings["theories"]:
        full = theory == "full"
        for model in settings["models"]:
            result = fitting.fit_wall_friction(data, model, theory, settings["resolution"])
            for name, estimate in result.parameters.items():
                rows.append(
                    {
                        "theory": theory,
                        "model": model,
                        "parameter": name,
                        **estimate.as_dict(),
                        "mesh_error": estimate.mesh_error,
                        "note": estimate.note,
                        "residual_rms": result.residual_rms,
                        "points": result.points,
                        "weighted": result.weighted,
                        "sticking_deg": result.critical_deg,
                        "resolution": settings["resolution"] if full else None,
                    }
                )
    return {"fit": pd.DataFrame(rows, columns=FIT_COLUMNS)}
