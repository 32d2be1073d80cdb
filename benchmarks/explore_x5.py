"""Towards Figure X5 (not a test, not yet a pipeline rule): one wall law for both theories?

    .venv/bin/python benchmarks/explore_x5.py

Prints the RMS surface-velocity discrepancy û_s,DA − û_s,full over the channels of Figures 10
and 11 (:mod:`chuteflow.unification`) for the constant pairs of the paper and for the
least-squares walls, with the time of each fit.
"""

import time

from chuteflow import unification
from chuteflow.wall_friction import WallLaw

PAIRS = {"10/10 (both constant)": (10.0, 10.0), "3.3/10 (paper, Fig. 10-11)": (3.3, 10.0),
         "0/0 (frictionless)": (0.0, 0.0)}
FITS = {
    "depth-averaged constant, full at 10 deg": {"model": "constant", "full": WallLaw.constant(10.0)},
    "depth-averaged law, full at 10 deg": {"model": "law", "full": WallLaw.constant(10.0)},
    "common constant, zeta_w >= 1 deg": {"model": "constant", "min_static_deg": 1.0},
    "common law, zeta_w1 >= 3.3 deg": {"model": "law", "min_static_deg": 3.3},
}


def main() -> None:
    for name, (da, full) in PAIRS.items():
        value = unification.rms(unification.discrepancy(WallLaw.constant(da), WallLaw.constant(full)))
        print(f"{name:<42} RMS discrepancy {value:.4f}")
    for name, settings in FITS.items():
        start = time.perf_counter()
        law, value, evaluations = unification.fit_wall(**settings)
        print(f"{name:<42} RMS discrepancy {value:.4f}  {law}  "
              f"({evaluations} evaluations, {time.perf_counter() - start:.1f} s)")


if __name__ == "__main__":
    main()
