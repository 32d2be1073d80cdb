"""chuteflow against PyClaw (Clawpack 5.14.0) on the three peer problems, side by side in one run.

    .venv/bin/python benchmarks/bench_peers.py --pyclaw-python PEER/bin/python [--repeats 3] [--quick]

Runs the peer benchmarks of ``../shared/peers/clawpack`` (see its README for PyClaw's install)
as they are, from the repository root: ``compare.py`` (the 1-D and 2-D dam breaks, Ritter's
exact solution, fresh processes, interleaved, medians of the CPU of the time loop) and
``compare_roll_waves.py`` (the 1-D viscous roll waves with Pouliquen friction, errors against
each code's reference on :data:`ROLL_WAVE_REFERENCE_CELLS` cells).  Their tables are printed and written, with
``../shared/bench/machine_unit.py``'s ``machine_unit_s`` of the same sitting, to
``results/benchmarks/peers.md``.  For the roll waves this script adds the ratio compare.py gives
for the dam breaks: chuteflow's CPU over PyClaw's CPU at the same error, on PyClaw's
error-against-CPU curve (log-log interpolation; both errors against PyClaw's reference), and the
observed orders.  The problem ``steps`` runs the 1-D dam break once more for each
``time_stepping`` of chuteflow (copies of the peer's scenario in a temporary directory, each
with its ``time_stepping``), and once timed as PyClaw times itself, its time loop alone
(``time_loop_1d.py``: chuteflow_run.py's CPU also holds the set-up and the returned Dataset),
interleaved with PyClaw's classic Roe script, and gives each ratio of CPU at the same error.
``--quick`` drops the finest grids.
"""

import argparse
import math
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

import yaml

from chuteflow.unsteady.scenario import TIME_STEPPING

REPOSITORY = Path(__file__).resolve().parents[1]
PEERS = REPOSITORY / ".." / "shared" / "peers" / "clawpack"
MACHINE_UNIT = REPOSITORY / ".." / "shared" / "bench" / "machine_unit.py"
OUT = REPOSITORY / "results" / "benchmarks" / "peers.md"

ROLL_WAVE_REFERENCE_CELLS = 8000
"""The roll waves' reference grid (``compare_roll_waves.py --reference``; its default is 4000).
On 4000 cells PyClaw's own reference is no closer to the converged waves than its 2000-cell run
is to it: the two codes' references differed by 4.1e-4 there, 2.0e-4 on 8000 cells, while
chuteflow's moved by 1.2e-5 (2026-12-25). Against PyClaw's 4000-cell reference every error
below about 4e-4 is that reference's own, and the CPU ratio at PyClaw's 2000-cell error cannot
be resolved; on 8000 cells it can."""


def run(command: list[str]) -> str:
    """Stdout of ``command`` (its progress goes to our stderr)."""
    print("$", " ".join(command), file=sys.stderr, flush=True)
    return subprocess.run(command, check=True, capture_output=True, text=True, cwd=REPOSITORY).stdout


def roll_wave_rows(table: str) -> dict[str, list[tuple[int, float, float, float]]]:
    """(cells, CPU s, error against own reference, against the other's) per code, from compare_roll_waves' table."""
    rows: dict[str, list[tuple[int, float, float, float]]] = {}
    for line in table.splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) == 7 and cells[0] in ("chuteflow", "pyclaw") and cells[1].isdigit():
            rows.setdefault(cells[0], []).append((int(cells[1]), float(cells[3]), float(cells[5]), float(cells[6])))
    return rows


def cpu_at(curve: list[tuple[float, float]], error: float) -> tuple[float, bool]:
    """CPU at which a (CPU, error) curve reaches ``error``, log-log; (value, extrapolated)."""
    points = sorted((math.log(c), math.log(e)) for c, e in curve)
    target = math.log(error)
    pairs = list(zip(points, points[1:], strict=False))
    for (c0, e0), (c1, e1) in pairs:
        if min(e0, e1) <= target <= max(e0, e1):
            return math.exp(c0 + (target - e0) / (e1 - e0) * (c1 - c0)), False
    (c0, e0), (c1, e1) = pairs[0] if target > points[0][1] else pairs[-1]
    return math.exp(c0 + (target - e0) / (e1 - e0) * (c1 - c0)), True


def roll_wave_summary(rows) -> str:
    """Same-error CPU ratios, same-grid errors and observed orders of the roll-wave table, with the
    errors of both codes measured against PyClaw's reference and against chuteflow's.
    """
    ours, peer = rows["chuteflow"], rows["pyclaw"]
    lines = []
    for reference, mine, theirs in (("PyClaw's", 3, 2), ("chuteflow's", 2, 3)):
        curve = [(row[1], row[theirs]) for row in peer]
        lines += [
            f"\nroll waves, both errors against {reference} {ROLL_WAVE_REFERENCE_CELLS}-cell reference:\n",
            "| cells | chuteflow error | PyClaw error | chuteflow order | PyClaw order | "
            "CPU ratio same grid | CPU ratio at chuteflow's error |",
            "|---|---|---|---|---|---|---|",
        ]
        for k, (row, peer_row) in enumerate(zip(ours, peer, strict=True)):
            same, extrapolated = cpu_at(curve, row[mine])
            orders = ["", ""]
            if k:
                step = math.log(row[0] / ours[k - 1][0])
                orders = [
                    f"{math.log(ours[k - 1][mine] / row[mine]) / step:.2f}",
                    f"{math.log(peer[k - 1][theirs] / peer_row[theirs]) / step:.2f}",
                ]
            lines.append(
                f"| {row[0]} | {row[mine]:.3e} | {peer_row[theirs]:.3e} | {orders[0]} | {orders[1]} | "
                f"{row[1] / peer_row[1]:.2f} | {row[1] / same:.2f}{' (extrapolated)' if extrapolated else ''} |"
            )
    return "\n".join(lines)


def result(command: list[str]) -> dict[str, str]:
    """The fields of the RESULT line a peer script or ``chuteflow_run.py`` prints."""
    line = [text for text in run(command).splitlines() if text.startswith("RESULT ")][-1]
    return dict(field.split("=", 1) for field in line.split()[1:])


TIME_LOOP_ALONE = "ssp_rk43, time loop alone"
"""The row of ``benchmarks/time_loop_1d.py`` in :func:`time_stepping_table`: the default scheme
timed as PyClaw times itself (``solver.evolve_to_time`` alone), without the set-up and the
returned Dataset that the peers' ``chuteflow_run.py`` times with it."""


def time_stepping_table(pyclaw_python: str, repeats: int, grids: list[int]) -> str:
    """The 1-D dam break with each ``time_stepping``, and with the default one's time loop alone
    (:data:`TIME_LOOP_ALONE`), interleaved with PyClaw's classic Roe run (module docstring): CPU
    (median), L1 error, and the ratio of CPU at the same error on PyClaw's curve.  PyClaw also
    runs on two grids finer than ``grids``, so that chuteflow's finest errors lie on its measured
    curve rather than beyond it.
    """
    scenario = PEERS / "scenarios" / "dam_break_1d.yaml"
    mapping = yaml.safe_load(scenario.read_text())
    peer_grids = [*grids, 2 * grids[-1], 4 * grids[-1]]
    with tempfile.TemporaryDirectory() as scratch:
        commands = {"pyclaw": [pyclaw_python, str(PEERS / "dam_break_1d.py"), "--cells"]}
        for name in TIME_STEPPING:
            copy = Path(scratch) / f"dam_break_1d_{name}.yaml"
            copy.write_text(yaml.safe_dump({**mapping, "time_stepping": name}))
            commands[name] = [sys.executable, str(PEERS / "chuteflow_run.py"), str(copy), "--cells-x"]
        commands[TIME_LOOP_ALONE] = [sys.executable, str(REPOSITORY / "benchmarks" / "time_loop_1d.py"), "--cells"]
        runs: dict[tuple[str, int], list[dict[str, str]]] = {}
        for cells in peer_grids:
            for _ in range(repeats):
                for name, command in commands.items():
                    if name == "pyclaw" or cells in grids:
                        runs.setdefault((name, cells), []).append(result([*command, str(cells)]))

    def cpu(name, cells):
        return statistics.median(float(fields["cpu_loop"]) for fields in runs[(name, cells)])

    def error(name, cells):
        return float(runs[(name, cells)][0]["l1_rel"])

    curve = [(cpu("pyclaw", cells), error("pyclaw", cells)) for cells in peer_grids]
    lines = [
        "\n1-D dam break with each time_stepping and with the time loop alone, against PyClaw classic Roe (CPU, "
        f"medians of {repeats}, interleaved; PyClaw also on {peer_grids[-2]} and {peer_grids[-1]} cells: "
        + ", ".join(f"CPU {cpu('pyclaw', cells):.4g} s, L1 {error('pyclaw', cells):.4g}" for cells in peer_grids[-2:])
        + "):\n",
        "| cells | PyClaw CPU s | PyClaw L1 | chuteflow run | CPU s | L1 | steps | CPU ratio at its error |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for cells in grids:
        for name in [*TIME_STEPPING, TIME_LOOP_ALONE]:
            peer_cpu, extrapolated = cpu_at(curve, error(name, cells))
            lines.append(
                f"| {cells} | {cpu('pyclaw', cells):.4g} | {error('pyclaw', cells):.4g} | {name} | "
                f"{cpu(name, cells):.4g} | {error(name, cells):.4g} | {runs[(name, cells)][0]['steps']} | "
                f"{cpu(name, cells) / peer_cpu:.2f}{' (extrapolated)' if extrapolated else ''} |"
            )
    return "\n".join(lines)


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--pyclaw-python", required=True, help="the Python of PyClaw's own environment")
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--quick", action="store_true", help="coarser grids only")
    parser.add_argument("--problems", default="1d,2d,roll,steps", help="any of 1d, 2d, roll, steps")
    args = parser.parse_args(argv)
    python = sys.executable
    chuteflow_cli = str(Path(python).with_name("chuteflow"))
    sections = [run([python, str(MACHINE_UNIT)]).strip()]
    dam_breaks = ",".join(p for p in args.problems.split(",") if p in ("1d", "2d"))
    if dam_breaks:
        sections.append(
            run(
                [
                    args.pyclaw_python,
                    str(PEERS / "compare.py"),
                    "--pyclaw-python",
                    args.pyclaw_python,
                    "--chuteflow-python",
                    python,
                    "--chuteflow-cli",
                    chuteflow_cli,
                    "--repeats",
                    str(args.repeats),
                    "--problems",
                    dam_breaks + ",process",
                ]
            )
        )
    if "roll" in args.problems:
        cells = "250,500,1000" if args.quick else "250,500,1000,2000"
        table = run(
            [
                args.pyclaw_python,
                str(PEERS / "compare_roll_waves.py"),
                "--pyclaw-python",
                args.pyclaw_python,
                "--chuteflow-python",
                python,
                "--cells",
                cells,
                "--reference",
                str(ROLL_WAVE_REFERENCE_CELLS),
                "--repeats",
                str(args.repeats),
            ]
        )
        sections += [table, roll_wave_summary(roll_wave_rows(table))]
    if "steps" in args.problems:
        grids = [200, 400, 800] if args.quick else [200, 400, 800, 1600, 3200]
        sections.append(time_stepping_table(args.pyclaw_python, args.repeats, grids))
    text = "\n\n".join(sections)
    OUT.parent.mkdir(parents=True, exist_ok=True)
    OUT.write_text(text + "\n")
    print(text)


if __name__ == "__main__":
    main()
