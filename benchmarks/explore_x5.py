"""Towards Figure X5 (not a test, not yet a pipeline rule): one wall law for both theories?

    .venv/bin/python benchmarks/explore_x5.py

Prints the RMS surface-velocity discrepancy û_s,DA − û_s,full over the channels of Figures 10
and 11 (:mod:`chuteflow.unification`) for the constant pairs of the paper and for the
least-squares walls, with the time of each fit.
"""

import time

from scipy.optimize import minimize_scalar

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

    print("each channel alone: the depth-averaged constant angle that best matches the full rheology at 10 deg")
    for channel in unification.CHANNELS:
        target = unification.surface_velocities(WallLaw.constant(10.0), channel, full=True)

        def misfit(angle, channel=channel, target=target):
            return unification.rms(unification.surface_velocities(WallLaw.constant(angle), channel, full=False) - target)

        best = minimize_scalar(misfit, bounds=(0.0, 20.0), method="bounded", options={"xatol": 1e-4})
        solution = unification.solve_depth_averaged(
            unification.CHANNELS[channel][1] / unification.CHANNELS[channel][0], unification.CHANNELS[channel][2],
            best.x)
        print(f"  {channel}: zeta_w = {best.x:.3f} deg, RMS {best.fun:.4f}, slip velocity u_w = {solution.u_wall:.3f}")
    print("depth-averaged law against the full rheology at 10 deg, from other starts:")
    for start in (WallLaw(1.0, 15.0, 0.03), WallLaw(1.0, 30.0, 0.3), WallLaw(2.0, 10.0, 3.0),
                  WallLaw(5.0, 20.0, 0.1), WallLaw(0.5, 40.0, 1.0)):
        law, value, evaluations = unification.fit_wall("law", full=WallLaw.constant(10.0), start=start)
        print(f"  from {start}: RMS discrepancy {value:.4f} at {law} ({evaluations} evaluations)")


if __name__ == "__main__":
    main()
