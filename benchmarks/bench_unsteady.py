"""Benchmarks and convergence studies of the time-dependent solver (not tests).

    .venv/bin/python benchmarks/bench_unsteady.py [--quick]

Prints, and writes to ``results/benchmarks/unsteady.json``:

* throughput: cell-updates per CPU second (one process; numpy runs on one core, so this
  is per core) of a 2-D run with and without the viscous term, its wall time, and the
  advective and viscous Δt limits;
* each verification case of issue 9 on a sequence of grids, with its wall time, error
  against the exact or analytic answer, the observed order between successive grids and
  the mass conservation error (``seconds`` are CPU seconds):
  (a) the Coulomb dam break (L1 error of h; front position as the h = 1 % h₀ contour, and
      the summary's h > 1e-6 m front against the exact tip),
  (c) growth rates against the dispersion relation (unstable, stable, short wave),
  (d) relaxation of a channel flow to (4.17) with no-slip and Coulomb walls, with the Δt
      limits of its initial plug flow (advective, viscous, and viscous for the part the column
      operator leaves explicit) and ``steps_over_advective``, the steps taken over those of the
      advective limit alone: the default ``viscous_stepping: auto``, and with no-slip walls
      also ``explicit``, which shows what the explicit viscous term costs there.

``--quick`` drops the finest grid of each study.
"""

import argparse
import json
import math
import os
import time
from pathlib import Path

import numpy as np

from chuteflow import TABLE1
from chuteflow.physics.walls import Wall
from chuteflow.steady.depth_averaged import solve_depth_averaged
from chuteflow.unsteady import kernels, simulate, summary
from chuteflow.unsteady.boundaries import pad
from chuteflow.unsteady.exact import CoulombDamBreak
from chuteflow.unsteady.grid import initial_state
from chuteflow.unsteady.output import front_position
from chuteflow.unsteady.scenario import scenario_from_mapping
from chuteflow.unsteady.solver import Model
from chuteflow.unsteady.stability import UniformFlow, eigenmode_velocity, growth_rate

OUT = Path("results/benchmarks/unsteady.json")


def orders(errors: list[float], ratio: float = 2.0) -> list[float | None]:
    """Observed orders log(e_coarse/e_fine)/log(ratio) between successive grids."""
    return [None] + [math.log(a / b) / math.log(ratio) if a > 0 and b > 0 else None for a, b in zip(errors, errors[1:])]


def timed(mapping: dict):
    """The run of ``mapping`` and its CPU time [s] (the machine is shared: wall time varies with load)."""
    start = time.process_time()
    ds = simulate(mapping)
    return ds, time.process_time() - start


def throughput(viscous: bool) -> dict:
    mapping = {
        "slope_deg": 26.0,
        "viscous": viscous,
        "domain": {
            "length_m": 1.0,
            "width_m": 0.25,
            "cells_x": 400,
            "cells_y": 100,
            "x_boundary": "periodic",
            "walls": 5.0,
        },
        "initial": {
            "kind": "uniform",
            "thickness_m": 0.005,
            "velocity_m_s": "steady",
            "perturbation": {"amplitude": 0.1, "wavelength_m": 0.1},
        },
        "end_time_s": 0.1,
        "output_interval_s": 0.1,
    }
    wall = time.perf_counter()
    ds, seconds = timed(mapping)
    wall = time.perf_counter() - wall
    cells = 400 * 100
    steps = int(ds.attrs["steps"])
    return {
        "viscous": viscous,
        "cells": cells,
        "steps": steps,
        "cpu_seconds": seconds,
        "wall_seconds": wall,
        "cell_updates_per_cpu_s": cells * steps / seconds,
        **time_step_limits(mapping),
    }


def time_step_limits(mapping: dict) -> dict:
    """The advective limit and the viscous limit Δt_ν on the initial state of ``mapping``, as the
    solver's time step takes them (:func:`.kernels.time_step_rates`): each forward-Euler stage at
    the Courant number ``cfl``, Δt_ν of :mod:`chuteflow.unsteady.viscous`, and Δt_ν of the part
    of the stress the column operator leaves explicit.
    """
    scenario = scenario_from_mapping(mapping)
    model = Model.of(scenario)
    grid = model.grid
    h, u, v = pad(initial_state(grid, scenario.initial), model.boundaries)
    rate, viscous, explicit_part = kernels.time_step_rates(
        h, u, v, grid.two_dimensional, model.boundaries.g_normal, grid.dx, grid.dy, model.nu, 1
    )
    return {
        "advective_dt_s": kernels.ssp_coefficient(model.tableau) * model.cfl / rate,
        "viscous_dt_s": kernels.VISCOUS_SAFETY / viscous if viscous > 0.0 else math.inf,
        "viscous_explicit_part_dt_s": kernels.VISCOUS_SAFETY / explicit_part if explicit_part > 0.0 else math.inf,
    }


def dam_break_study(grids) -> list[dict]:
    dam = CoulombDamBreak(thickness_m=0.01, dam_position_m=0.6, slope_deg=26.0, friction_deg=20.0)
    end, rows = 0.5, []
    for cells in grids:
        ds, seconds = timed(
            {
                "slope_deg": 26.0,
                "basal_friction": {"coulomb_deg": 20.0},
                "viscous": False,
                "domain": {"length_m": 1.2, "cells_x": cells, "x_boundary": "closed"},
                "initial": {"kind": "dam_break", "thickness_m": 0.01, "dam_position_m": 0.6},
                "end_time_s": end,
                "output_interval_s": end,
            }
        )
        x, h = ds["x"].values, ds["h"].isel(time=-1).values
        window = x > 0.4
        rows.append(
            {
                "cells": cells,
                "seconds": seconds,
                "l1_error_m2": float(np.abs(h - dam.thickness(x, end))[window].sum() * 1.2 / cells),
                "front_error_m": abs(
                    front_position(ds, threshold_m=0.01 * dam.thickness_m) - dam.front(end, 0.01 * dam.thickness_m)
                ),
                "summary_front_minus_exact_tip_m": front_position(ds) - dam.front(end),
                "min_h_m": summary(ds)["min_h_m"],
                "mass_relative_change": summary(ds)["mass_relative_change"],
            }
        )
    for key in ("l1_error_m2", "front_error_m"):
        for row, order in zip(rows, orders([row[key] for row in rows])):
            row[key.replace("error", "order").rsplit("_", 1)[0]] = order
    return rows


def growth_study(thickness: float, wavelength: float, end: float, grids, viscous: bool = True) -> list[dict]:
    flow = UniformFlow(thickness, 26.0, viscous)
    k = 2 * math.pi / wavelength
    theory = float(growth_rate(flow, k).real)
    ratio = eigenmode_velocity(flow, k)
    rows = []
    for cells in grids:
        ds, seconds = timed(
            {
                "slope_deg": 26.0,
                "viscous": viscous,
                "domain": {"length_m": wavelength, "cells_x": cells, "x_boundary": "periodic"},
                "initial": {
                    "kind": "uniform",
                    "thickness_m": thickness,
                    "velocity_m_s": "steady",
                    "perturbation": {
                        "amplitude": 1e-4,
                        "wavelength_m": wavelength,
                        "velocity_amplitude_m_s": abs(ratio) * 1e-4 * thickness,
                        "velocity_phase_deg": math.degrees(np.angle(ratio)),
                    },
                },
                "end_time_s": end,
                "output_interval_s": end / 5,
            }
        )
        mode = np.abs(np.fft.rfft(ds["h"].values, axis=1)[:, 1])
        measured = float(np.polyfit(ds["time"].values, np.log(mode), 1)[0])
        rows.append(
            {
                "cells": cells,
                "seconds": seconds,
                "theory_per_s": theory,
                "measured_per_s": measured,
                "relative_error": abs(measured / theory - 1.0),
                "mass_relative_change": summary(ds)["mass_relative_change"],
            }
        )
    for row, order in zip(rows, orders([row["relative_error"] for row in rows])):
        row["order"] = order
    return rows


def relaxation_study(zeta_w, grids, end: float, viscous_stepping: str = "auto") -> list[dict]:
    eps, h0 = 0.1, 0.001
    u0 = TABLE1.uniform_velocity_m_s(26.0, h0)
    steady = solve_depth_averaged(eps, 26.0, Wall.no_slip() if zeta_w is None else Wall.coulomb(zeta_w))
    rows = []
    for cells in grids:
        mapping = {
            "slope_deg": 26.0,
            "viscous": True,
            "domain": {
                "length_m": 20 * h0,
                "width_m": h0 / eps,
                "cells_x": 4,
                "cells_y": cells,
                "x_boundary": "periodic",
                "walls": "no-slip" if zeta_w is None else zeta_w,
            },
            "initial": {"kind": "uniform", "thickness_m": h0, "velocity_m_s": "steady"},
            "end_time_s": end,
            "output_interval_s": 0.1,
            "cfl": 0.45,
            "viscous_stepping": viscous_stepping,
        }
        ds, seconds = timed(mapping)
        u_hat = ds["u"].values[:, :, 0] / u0
        steps = int(ds.attrs["steps"])
        limits = time_step_limits(mapping)
        rows.append(
            {
                "cells_y": cells,
                "seconds": seconds,
                "steps": steps,
                **limits,
                # the steps taken over those the advective limit of the initial plug flow would take
                "steps_over_advective": steps * limits["advective_dt_s"] / end,
                "max_error": float(np.abs(u_hat[-1] - steady.depth_averaged_velocity(ds["y"].values * eps / h0)).max()),
                "last_frame_change": float(np.abs(u_hat[-1] - u_hat[-2]).max()),
                "u_f": float(u_hat[-1].mean()),
                "u_f_4_17": steady.u_f,
                "wall_condition_4_17": steady.wall_condition,
                "mass_relative_change": summary(ds)["mass_relative_change"],
            }
        )
    for row, order in zip(rows, orders([row["max_error"] for row in rows])):
        row["order"] = order
    return rows


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="drop the finest grid of each study")
    quick = parser.parse_args().quick
    trim = (lambda grids: grids[:-1]) if quick else (lambda grids: grids)
    star = solve_depth_averaged(0.1, 26.0, Wall.frictionless()).zeta_w_star_deg
    results = {
        "machine_cores": os.cpu_count(),
        "throughput": [throughput(False), throughput(True)],
        "dam_break": dam_break_study(trim([100, 200, 400, 800, 1600])),
        "growth_unstable_h5mm_lambda0.1m": growth_study(0.005, 0.1, 1.0, trim([32, 64, 128, 256])),
        "growth_stable_h1.5mm_lambda0.1m": growth_study(0.0015, 0.1, 1.0, trim([32, 64, 128, 256])),
        "growth_short_wave_h5mm_lambda0.025m": growth_study(0.005, 0.025, 0.3, trim([48, 96, 192, 384])),
        "growth_short_wave_inviscid": growth_study(0.005, 0.025, 0.3, trim([48, 96, 192, 384]), viscous=False),
        "relaxation_no_slip": relaxation_study(None, trim([32, 64, 128]), 0.7),
        "relaxation_no_slip_explicit": relaxation_study(None, trim([32, 64, 128]), 0.7, "explicit"),
        "relaxation_coulomb_slip": relaxation_study(star - 3.0, trim([32, 64, 128]), 0.8),
        "relaxation_coulomb_sticks": relaxation_study(star + 3.0, trim([32, 64, 128]), 0.7),
    }
    OUT.parent.mkdir(parents=True, exist_ok=True)
    OUT.write_text(json.dumps(results, indent=1))
    for name, rows in results.items():
        print(f"\n{name}")
        if not isinstance(rows, list):
            print(f"  {rows}")
            continue
        for row in rows:
            print(
                "  "
                + "  ".join(
                    f"{key}={value:.4g}" if isinstance(value, float) else f"{key}={value}" for key, value in row.items()
                )
            )
    print(f"\nwritten {OUT}")


if __name__ == "__main__":
    main()
