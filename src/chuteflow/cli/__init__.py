"""The ``chuteflow`` command line: single cases of either theory, and the reference check.

Misuse and out-of-range values print one line on stderr naming the option and exit with
status 2; a solver that fails to converge exits with status 1.  ``--json`` prints exactly one
JSON object on stdout; progress of long solves goes to stderr.

Each command imports its solver only when it runs, so ``chuteflow --help`` and the quick
commands do not pay for the imports of the others.
"""

import argparse
import json
import sys
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path


class _Version(argparse.Action):
    """``--version``: the package's version (:data:`~chuteflow.reproducibility.provenance.VERSION`)."""

    def __init__(self, option_strings, dest, **kwargs):
        super().__init__(
            option_strings, argparse.SUPPRESS, nargs=0, default=argparse.SUPPRESS, help="print the version and exit"
        )

    def __call__(self, parser, namespace, values, option_string=None):
        from chuteflow.reproducibility.provenance import VERSION  # noqa: PLC0415

        print(f"chuteflow {VERSION}")  # on stdout, as argparse's own version action
        parser.exit()


DEFAULT_PROFILE_POINTS = 101
"""Points of the ``--profile`` grid: equally spaced ŷ on [0, 1]."""


class _Parser(argparse.ArgumentParser):
    """An argument parser whose errors are a single line on stderr and exit status 2."""

    def error(self, message: str) -> None:  # noqa: D102 - argparse hook
        self.exit(2, f"{self.prog}: error: {message}\n")


class UsageError(ValueError):
    """Options that do not fit together; the message names them."""


def _material_override(text: str) -> tuple[str, float]:
    key, separator, value = text.partition("=")
    if not separator or not key:
        raise argparse.ArgumentTypeError(f"{text!r} is not KEY=VALUE")
    try:
        return key.strip(), float(value)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{key}={value!r}: the value is not a number") from None


class _Once(argparse.Action):
    """Store an option that may be given only once (two walls would contradict each other)."""

    def __call__(self, parser, namespace, values, option_string=None):
        if getattr(namespace, self.dest, None) is not None:
            parser.error(f"{option_string} is given twice; give one wall")
        setattr(namespace, self.dest, values)


def _wall(text: str):
    """The ``--wall`` value: no-slip, frictionless, an angle in degrees, or the law's text."""
    from chuteflow.physics.walls import Wall

    try:
        return Wall.of(text, "--wall")
    except ValueError as error:
        raise argparse.ArgumentTypeError(str(error).removeprefix("--wall = ")) from None


def _add_material_argument(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "--material",
        type=_material_override,
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="override a Table 1 value (repeatable), e.g. --material beta=0.136; "
        "keys are the fields of chuteflow.physics.material.Material",
    )


def _add_case_arguments(parser: argparse.ArgumentParser) -> None:
    channel = parser.add_mutually_exclusive_group(required=True)
    channel.add_argument("--eps", type=float, help="aspect ratio ε = h₀/W (> 0)")
    channel.add_argument("--width-mm", type=float, help="channel width W in mm (with --thickness-mm, instead of --eps)")
    parser.add_argument("--thickness-mm", type=float, help="flow thickness h₀ in mm (with --width-mm)")
    parser.add_argument("--slope", type=float, required=True, help="slope angle ζ in degrees, in (ζ₁, ζ₂)")
    parser.add_argument(
        "--wall",
        type=_wall,
        required=True,
        metavar="WALL",
        help="the sidewalls: no-slip (4.19), frictionless, a Coulomb angle ζ_w in degrees in [0, 90) "
        "(4.20)-(4.21), or the rate-strengthening law static=DEG,dynamic=DEG,scale=S, "
        "μ_w(û) = tan ζ_w1 + (tan ζ_w2 − tan ζ_w1) |û|/(S + |û|), S in units of ū₀",
        action=_Once,
    )
    _add_material_argument(parser)
    parser.add_argument(
        "--profile",
        type=Path,
        metavar="FILE.csv",
        help=f"write û(ŷ) at {DEFAULT_PROFILE_POINTS} equally spaced ŷ in [0, 1] "
        "(and û_s(ŷ), the surface velocity); in m/s too with --width-mm",
    )
    parser.add_argument("--json", action="store_true", help="print one JSON object")


def _material(pairs: list[tuple[str, float]]):
    """Table 1 with the ``--material KEY=VALUE`` overrides."""
    from chuteflow.physics.material import Material

    overrides = dict(pairs)
    try:
        return Material(**overrides)
    except TypeError:
        known = sorted(Material.__dataclass_fields__)
        unknown = sorted(set(overrides) - set(known))
        raise UsageError(f"--material: unknown key(s) {unknown}; the keys are {known}") from None
    except ValueError as error:
        raise UsageError(f"--material: {error}") from None


def _channel(args: argparse.Namespace):
    """The :class:`~chuteflow.steady.channel.Channel` given on the command line."""
    from chuteflow.steady.channel import Channel

    material = _material(args.material)
    if args.width_mm is None:
        if args.thickness_mm is not None:
            raise UsageError("--thickness-mm needs --width-mm (or give --eps alone)")
        return Channel.scaled(args.eps, args.slope, args.wall, material)
    if args.thickness_mm is None:
        raise UsageError("--width-mm needs --thickness-mm")
    return Channel.from_mm(args.width_mm, args.thickness_mm, args.slope, args.wall, material)


def _si_quantities(channel, u_f: float, u_surface_centre: float) -> dict:
    """Dimensional values (4.8), (5.5)–(5.7), (5.9) of a scaled solution, when W and h₀ are known."""
    if not channel.is_dimensional:
        return {}
    from chuteflow.steady.channel import MM

    return {
        "width_mm": channel.width_m / MM,
        "thickness_mm": channel.thickness_m / MM,
        "u0_m_s": channel.uniform_velocity_m_s,
        "mean_velocity_m_s": channel.uniform_velocity_m_s * u_f,
        "mass_flux_kg_s": channel.mass_flux_of(u_f),
        "surface_velocity_centre_m_s": channel.uniform_velocity_m_s * u_surface_centre,
    }


def _write_profile(path: Path, channel, solution) -> None:
    """The profile table of either theory's ``solution``: û(ŷ) and û_s(ŷ) at the profile points, and
    the same in SI units when W and h₀ are known.
    """
    import numpy as np
    import pandas as pd

    from chuteflow.reproducibility.artefacts import write_table
    from chuteflow.steady.channel import MM

    y_hat = np.linspace(0.0, 1.0, DEFAULT_PROFILE_POINTS)
    columns = {"u_hat": solution.depth_averaged_velocity(y_hat), "us_hat": solution.surface_velocity(y_hat)}
    table = {"y_hat": y_hat, **columns}
    if channel.is_dimensional:
        u0 = channel.uniform_velocity_m_s
        table["y_mm"] = y_hat * channel.width_m / MM
        table.update({name.replace("_hat", "_m_s"): u0 * values for name, values in columns.items()})
    write_table(pd.DataFrame(table), path)


def _depth_averaged(args: argparse.Namespace) -> dict:
    from chuteflow.steady.theory import DEPTH_AVERAGED

    channel = _channel(args)
    solution = channel.solution
    if args.profile:
        _write_profile(args.profile, channel, solution)
    return {
        "theory": DEPTH_AVERAGED,
        "eps": solution.eps,
        "slope_deg": solution.slope_deg,
        "wall": solution.wall.name,
        "u_f": solution.u_f,
        "u_centre": solution.u_centre,
        "u_wall": solution.u_wall,
        "wall_condition": solution.wall_condition,
        "zeta_w_star_deg": solution.zeta_w_star_deg,
        "error_estimate": solution.error_estimate,
        **_si_quantities(channel, solution.u_f, float(solution.surface_velocity(0.5))),
    }


def _add_full_arguments(parser: argparse.ArgumentParser) -> None:
    from chuteflow.steady.full_rheology import DEFAULT_REGULARISATION, DEFAULT_RESOLUTION

    _add_case_arguments(parser)
    parser.add_argument(
        "--resolution",
        type=int,
        default=DEFAULT_RESOLUTION,
        help="finest mesh level, a multiple of 4; levels /4 and /2 give the error estimate "
        f"(default {DEFAULT_RESOLUTION})",
    )
    parser.add_argument(
        "--regularisation",
        type=float,
        default=DEFAULT_REGULARISATION,
        help="strain-rate regularisation r; the solution is continued to r/10 for its error "
        f"(default {DEFAULT_REGULARISATION:g})",
    )


def _full(args: argparse.Namespace) -> dict:
    from chuteflow.cli.progress import Progress
    from chuteflow.steady import full_rheology

    channel = _channel(args)
    reporter = Progress("chuteflow full")
    estimate = full_rheology.solve_with_error_estimate(
        channel.eps,
        channel.slope_deg,
        channel.wall,
        material=channel.material,
        resolution=args.resolution,
        regularisation=args.regularisation,
        progress=lambda level, iteration, residual: reporter.report(
            f"mesh level {level}, Newton iteration {iteration}, residual {residual:.2e}"
        ),
    )
    solution = estimate.solution
    if args.profile:
        _write_profile(args.profile, channel, solution)
    return {**estimate.summary(), **_si_quantities(channel, solution.u_f, solution.u_surface_centre)}


def _add_simulate_arguments(parser: argparse.ArgumentParser) -> None:
    from chuteflow.cli import simulate as command

    command.add_arguments(parser)


def _simulate(args: argparse.Namespace) -> dict:
    from chuteflow.cli import simulate as command

    return command.run(args)


def _add_fit_arguments(parser: argparse.ArgumentParser) -> None:
    from chuteflow.measured.fitting import MODELS
    from chuteflow.steady.full_rheology import DEFAULT_RESOLUTION
    from chuteflow.steady.theory import THEORIES

    parser.add_argument(
        "--surface-velocity",
        type=Path,
        metavar="FILE.csv",
        help="surface velocities u_s(y) (schema: data/experiments/README.md)",
    )
    parser.add_argument(
        "--mass-flux", type=Path, metavar="FILE.csv", help="mass fluxes M(h₀) (schema: data/experiments/README.md)"
    )
    parser.add_argument(
        "--model",
        choices=MODELS,
        default=MODELS[0],
        help="fit a constant ζ_w, or the wall law's static, dynamic and scale (default constant)",
    )
    parser.add_argument(
        "--theory",
        choices=THEORIES,
        default=THEORIES[0],
        help="the theory fitted: depth-averaged (4.17)-(4.21) or the full μ(I) "
        f"cross-section (6.24)-(6.30) (default {THEORIES[0]})",
    )
    parser.add_argument(
        "--resolution",
        type=int,
        help="mesh level of --theory full; the estimates' mesh error is their change "
        f"at twice the level (default {DEFAULT_RESOLUTION})",
    )
    _add_material_argument(parser)
    parser.add_argument("--plot", type=Path, metavar="FILE.png", help="draw the data and the fit")
    parser.add_argument("--json", action="store_true", help="print one JSON object")


def _fit(args: argparse.Namespace) -> dict:
    from chuteflow.measured import fitting
    from chuteflow.measured.misfit import load_measurements
    from chuteflow.measured.observations import observations
    from chuteflow.measured.schemas import MASS_FLUX, SURFACE_VELOCITY

    if args.surface_velocity is None and args.mass_flux is None:
        raise UsageError("give --surface-velocity FILE.csv and/or --mass-flux FILE.csv")
    if args.resolution is not None and args.theory != "full":
        raise UsageError(f"--resolution is the mesh level of --theory full, not of --theory {args.theory}")
    material = _material(args.material)
    tables = {}
    for option, schema, path in (
        ("--surface-velocity", SURFACE_VELOCITY, args.surface_velocity),
        ("--mass-flux", MASS_FLUX, args.mass_flux),
    ):
        if path is None:
            continue
        try:
            tables[schema] = load_measurements(path, schema, material)
        except (FileNotFoundError, ValueError) as error:
            raise UsageError(f"{option}: {error}") from None
    data = observations(tables.get(SURFACE_VELOCITY), tables.get(MASS_FLUX), material)
    numerics = {} if args.resolution is None else {"resolution": args.resolution}
    result = fitting.fit_wall_friction(data, args.model, args.theory, **numerics)
    output = result.as_dict()
    if args.plot:
        from chuteflow.figures.fit import draw_fit

        draw_fit(data, result, args.plot)
        output["plot"] = str(args.plot)
    return output


def _print_fit(result: dict) -> int:
    full = result["theory"] == "full"
    print(f"theory        {result['theory']}" + (f", mesh level {result['resolution']}" if full else ""))
    print(f"model         {result['model']} wall friction")
    for name, estimate in result["parameters"].items():
        if estimate["identifiable"]:
            mesh = (
                (f", mesh error {estimate['mesh_error']:.2g} (change at level {result['mesh_check_resolution']})")
                if full
                else ""
            )
            print(
                f"{name:<13} {estimate['value']:.6g}   95 % interval "
                f"[{estimate['ci_low']:.6g}, {estimate['ci_high']:.6g}]{mesh}"
            )
        else:
            print(f"{name:<13} not identifiable: {estimate['note']}")
    print(
        f"residual_rms  {result['residual_rms']:.6g}"
        f" ({'in units of the measured uncertainties' if result['weighted'] else 'scaled with u0 or M0'})"
        + (f"; {result['residual_rms_refined']:.6g} at mesh level {result['mesh_check_resolution']}" if full else "")
    )
    print(f"points        {result['points']}")
    if "plot" in result:
        print(f"plot          {result['plot']}")
    return 0


def _add_check_arguments(parser: argparse.ArgumentParser) -> None:
    from chuteflow.reproducibility.reference import RESULTS_DIR

    parser.add_argument("--results", type=Path, default=RESULTS_DIR, help="new tables")
    parser.add_argument(
        "--reference",
        type=Path,
        required=True,
        help="the folder of reference tables (this repository's: tests/reference/tables)",
    )
    parser.add_argument("--update", action="store_true", help="replace the references by the new tables")
    parser.add_argument("--json", action="store_true", help="print one JSON object")


def _check(args: argparse.Namespace) -> dict:
    from chuteflow.reproducibility import reference

    if args.update:
        names = reference.update(args.results, args.reference)
        return {
            "updated": names,
            "reference": str(args.reference),
            "message": f"updated {len(names)} reference tables in {args.reference}",
        }
    problems = reference.check(args.results, args.reference)
    return {
        "ok": not problems,
        "results": str(args.results),
        "reference": str(args.reference),
        "problems": problems,
        "message": f"{len(problems)} difference(s) from the reference tables"
        if problems
        else f"all tables in {args.results} match {args.reference}",
    }


def _print_check(result: dict) -> int:
    for line in result.get("problems", []):
        print(line)
    print(result["message"], file=sys.stderr if result.get("problems") else sys.stdout)
    return 0 if result.get("ok", True) else 1


@dataclass(frozen=True)
class Command:
    """One sub-command: its help, its arguments, what it runs and how a result is printed."""

    help: str
    add_arguments: Callable[[argparse.ArgumentParser], None]
    run: Callable[[argparse.Namespace], dict]
    print_result: Callable[[dict], int] | None = None
    """Plain-text printer returning the exit status; ``None``: a key-value table, status 0."""
    failed: Callable[[dict], bool] = lambda result: False
    """Whether a result (also printed with ``--json``) means exit status 1."""
    imports: tuple[str, ...] = ()
    """Modules that :func:`console` imports before the command runs, with the garbage collector
    paused (:func:`~chuteflow.base.process.frozen_imports`): the solver that ``run`` would import."""


COMMANDS: dict[str, Command] = {
    "depth-averaged": Command(
        "solve the depth-averaged problem (4.17)-(4.21) for one case", _add_case_arguments, _depth_averaged
    ),
    "full": Command(
        "solve the full mu(I) cross-section (6.24)-(6.30) for one case, with an error estimate",
        _add_full_arguments,
        _full,
    ),
    "simulate": Command(
        "run a time-dependent scenario of (3.7)-(3.9) and write its fields as netCDF",
        _add_simulate_arguments,
        _simulate,
        imports=("chuteflow.unsteady.solver", "chuteflow.unsteady.output"),
    ),
    "fit": Command(
        "fit the wall friction of either theory to measured surface velocities and/or "
        "mass fluxes, with 95 percent intervals",
        _add_fit_arguments,
        _fit,
        _print_fit,
    ),
    "check": Command(
        "compare results/tables with the reference tables (per-column tolerances)",
        _add_check_arguments,
        _check,
        _print_check,
        lambda result: not result.get("ok", True),
    ),
}


def build_parser(command: str | None = None) -> argparse.ArgumentParser:
    """The argument parser, with the arguments of sub-command ``command`` only.

    The other sub-commands are listed but not built (building ``full`` imports its solver), so
    ``chuteflow --help`` stays fast; ``None`` builds none of them.
    """
    parser = _Parser(
        prog="chuteflow",
        description="Steady granular chute flow between walls (Baker, Barker & Gray 2016).",
    )
    parser.add_argument("--version", action=_Version)
    commands = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    for name, entry in COMMANDS.items():
        subparser = commands.add_parser(name, help=entry.help, description=entry.help)
        if name == command:
            entry.add_arguments(subparser)
    return parser


def _text(value) -> str:
    if isinstance(value, float):
        return f"{value:.6g}"
    if isinstance(value, list):
        return ", ".join(_text(item) for item in value)
    return str(value)


def _print_report(result: dict) -> int:
    width = max(map(len, result))
    for key, value in result.items():
        print(f"{key:<{width}}  {_text(value)}")
    return 0


OPTION_OF_PARAMETER = {
    "eps": "--eps",
    "slope_deg": "--slope",
    "static_deg": "--wall",
    "dynamic_deg": "--wall",
    "scale": "--wall",
    "width_mm": "--width-mm",
    "thickness_mm": "--thickness-mm",
    "resolution": "--resolution",
    "regularisation": "--regularisation",
}
"""The command-line option through which each solver parameter arrives."""


def _error_line(command: str, error: ValueError) -> str:
    """One line naming the option the user typed and the solver's message."""
    message = " ".join(str(error).split())
    option = OPTION_OF_PARAMETER.get(message.split(" ", 1)[0])
    return f"chuteflow {command}: error: {option + ': ' if option else ''}{message}"


def _parse(argv: Sequence[str]) -> argparse.Namespace:
    """The arguments of ``argv``, parsed by the parser of the sub-command it names (``--help`` and a
    bad option exit here, as argparse does).
    """
    named = next((word for word in argv if word in COMMANDS), None)
    return build_parser(named).parse_args(argv)


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line; return the exit status."""
    return _run(_parse(list(sys.argv[1:] if argv is None else argv)))


def _run(args: argparse.Namespace) -> int:
    """Run the parsed command ``args``; return the exit status."""
    entry = COMMANDS[args.command]
    try:
        result = entry.run(args)
    except ValueError as error:
        print(_error_line(args.command, error), file=sys.stderr)
        return 2
    except RuntimeError as error:
        print(f"chuteflow {args.command}: solver failed: {error}", file=sys.stderr)
        return 1
    if args.json:
        print(json.dumps(result))
        return 1 if entry.failed(result) else 0
    return (entry.print_result or _print_report)(result)


def console() -> None:
    """The ``chuteflow`` console script and ``python -m chuteflow``: :func:`main` as a process.

    The arguments are parsed first, so that ``--help`` and a bad option are answered without the
    command's :attr:`Command.imports`.  Those are made next, with the garbage collector paused
    (:func:`~chuteflow.base.process.frozen_imports`): the collections that numba's import
    triggers walk its objects again and again, and find nothing to collect.  That took 0.04–0.08
    s of the CPU of a ``chuteflow simulate`` process of 800 cells (medians of two sets of 8 and
    10 interleaved pairs: 0.667 against 0.711 s, and 0.775 against 0.852 s; 2026-12-25,
    ``machine_unit_s`` 1.7–1.8).  It exits with the command's status, skipping the exit's walk
    over the objects of the imports (:func:`~chuteflow.base.process.skip_exit_collection`).
    """
    import importlib  # noqa: PLC0415

    from chuteflow.base.process import frozen_imports, skip_exit_collection  # noqa: PLC0415

    args = _parse(sys.argv[1:])
    if COMMANDS[args.command].imports:
        with frozen_imports():
            for module in COMMANDS[args.command].imports:
                importlib.import_module(module)
    status = _run(args)
    skip_exit_collection()
    sys.exit(status)


if __name__ == "__main__":
    console()
