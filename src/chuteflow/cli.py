"""The ``chuteflow`` command line: single cases and checks.

Misuse and out-of-range values print one line on stderr naming the parameter and exit
with status 2; a solver that fails to converge exits with status 1.
"""

import argparse
import json
import sys
from collections.abc import Callable, Sequence
from pathlib import Path

from chuteflow import full_rheology, reference
from chuteflow.depth_averaged import solve_depth_averaged


class _Parser(argparse.ArgumentParser):
    """An argument parser whose errors are a single line on stderr and exit status 2."""

    def error(self, message: str) -> None:  # noqa: D102 - argparse hook
        self.exit(2, f"{self.prog}: error: {message}\n")


def _add_case_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--eps", type=float, required=True, help="aspect ratio ε = h₀/W (> 0)")
    parser.add_argument(
        "--zeta", type=float, required=True, help="slope angle ζ in degrees, in (ζ₁, ζ₂)"
    )
    wall = parser.add_mutually_exclusive_group(required=True)
    wall.add_argument("--no-slip", action="store_true", help="no-slip walls (4.19)")
    wall.add_argument(
        "--zeta-w", type=float, help="Coulomb wall-friction angle ζ_w in degrees, in [0, 90)"
    )
    parser.add_argument("--json", action="store_true", help="print one JSON object")


def _depth_averaged(args: argparse.Namespace) -> dict:
    solution = solve_depth_averaged(args.eps, args.zeta, None if args.no_slip else args.zeta_w)
    return {
        "theory": "depth-averaged",
        "eps": solution.eps,
        "zeta_deg": solution.zeta_deg,
        "zeta_w_deg": solution.zeta_w_deg,
        "u_f": solution.u_f,
        "u_centre": solution.u_centre,
        "u_wall": solution.u_wall,
        "wall_condition": solution.wall_condition,
        "zeta_w_star_deg": solution.zeta_w_star_deg,
        "error_estimate": solution.error_estimate,
    }


def _add_full_arguments(parser: argparse.ArgumentParser) -> None:
    _add_case_arguments(parser)
    parser.add_argument(
        "--resolution", type=int, default=full_rheology.DEFAULT_RESOLUTION,
        help="finest mesh level, a multiple of 4; levels /4 and /2 give the error estimate "
        f"(default {full_rheology.DEFAULT_RESOLUTION})",
    )
    parser.add_argument(
        "--regularisation", type=float, default=full_rheology.DEFAULT_REGULARISATION,
        help="strain-rate regularisation r; the solution is continued to r/10 for its error "
        f"(default {full_rheology.DEFAULT_REGULARISATION:g})",
    )


def _full(args: argparse.Namespace) -> dict:
    return full_rheology.solve_with_error_estimate(
        args.eps, args.zeta, None if args.no_slip else args.zeta_w,
        resolution=args.resolution, regularisation=args.regularisation,
    ).summary()


def _add_check_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--results", type=Path, default=reference.RESULTS_DIR, help="new tables")
    parser.add_argument("--reference", type=Path, default=reference.REFERENCE_DIR, help="reference tables")
    parser.add_argument("--update", action="store_true", help="replace the references by the new tables")


def _check(args: argparse.Namespace) -> int:
    if args.update:
        names = reference.update(args.results, args.reference)
        print(f"updated {len(names)} reference tables in {args.reference}")
        return 0
    problems = reference.check(args.results, args.reference)
    for line in problems:
        print(line)
    if problems:
        print(f"{len(problems)} difference(s) from the reference tables", file=sys.stderr)
        return 1
    print(f"all tables in {args.results} match {args.reference}")
    return 0


COMMANDS: dict[str, tuple[str, Callable, Callable]] = {
    "depth-averaged": (
        "solve the depth-averaged problem (4.17)-(4.21) for one case",
        _add_case_arguments,
        _depth_averaged,
    ),
    "full": (
        "solve the full mu(I) cross-section (6.24)-(6.30) for one case, with an error estimate",
        _add_full_arguments,
        _full,
    ),
    "check": (
        "compare results/tables with the reference tables (per-column tolerances)",
        _add_check_arguments,
        _check,
    ),
}


def build_parser() -> argparse.ArgumentParser:
    """The argument parser with one sub-command per entry of :data:`COMMANDS`."""
    parser = _Parser(
        prog="chuteflow",
        description="Steady granular chute flow between walls (Baker, Barker & Gray 2016).",
    )
    commands = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    for name, (help_text, add_arguments, _) in COMMANDS.items():
        add_arguments(commands.add_parser(name, help=help_text, description=help_text))
    return parser


def _print_report(result: dict) -> None:
    width = max(map(len, result))
    for key, value in result.items():
        text = f"{value:.6g}" if isinstance(value, float) else str(value)
        print(f"{key:<{width}}  {text}")


OPTION_OF_PARAMETER = {
    "eps": "--eps",
    "zeta_deg": "--zeta",
    "zeta_w_deg": "--zeta-w",
    "resolution": "--resolution",
    "regularisation": "--regularisation",
}
"""The command-line option through which each solver parameter arrives."""


def _error_line(command: str, error: ValueError) -> str:
    """One line naming the option the user typed and the solver's message."""
    message = str(error)
    option = OPTION_OF_PARAMETER.get(message.split(" ", 1)[0])
    return f"chuteflow {command}: error: {option + ': ' if option else ''}{message}"


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line; return the exit status."""
    args = build_parser().parse_args(argv)
    try:
        result = COMMANDS[args.command][2](args)
    except ValueError as error:
        print(_error_line(args.command, error), file=sys.stderr)
        return 2
    except RuntimeError as error:
        print(f"chuteflow {args.command}: solver failed: {error}", file=sys.stderr)
        return 1
    if isinstance(result, int):
        return result
    if args.json:
        print(json.dumps(result))
    else:
        _print_report(result)
    return 0


if __name__ == "__main__":
    sys.exit(main())
