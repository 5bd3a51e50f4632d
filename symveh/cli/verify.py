"""``symveh verify MODEL TARGET EXPRESSION``: check hand algebra against the derivation.

Exit status 0 when equal (or equal up to a factor for an equation or a
characteristic polynomial), 1 when not, 2 on bad input and when the check
cannot decide (too complex for its budget of CPU seconds or memory, or too few
finite comparison points): then one line on stderr (and the verdict as JSON on
stdout with ``--json``).  ``--timeout`` counts the CPU time of the comparison,
so a busy machine gives the same verdict as an idle one.
"""

from __future__ import annotations

import argparse

from symveh.cli.support import Parents, emit, load_model_arg
from symveh.errors import SymvehError

#: Default ``--timeout``, CPU seconds: five times the slowest teaching check measured (about 1 CPU second:
#: a textbook quarter-car transfer function that is not equal), so a slower machine still decides it, and a
#: refused check costs a few seconds.
CLI_TIME_LIMIT = 5.0


def cmd_verify(args: argparse.Namespace) -> int:
    """Compare the expression with the target; print the verdict."""
    from symveh.numeric.parameters import split_assignment
    from symveh.verify import verify

    if args.expression is None:
        raise SymvehError("verify needs an expression after the target, e.g. symveh verify quarter_car K[0,1] -k_s.")
    settings = dict(split_assignment(item) for item in args.set)
    verdict = verify(load_model_arg(args), args.target, args.expression, seed=args.seed, seconds=args.timeout,
                     settings=settings, convention=args.convention)
    if verdict.status == "undecided":
        if args.json:
            emit(verdict.to_json(), True, "")
        raise SymvehError(f"{verdict.model} {verdict.target}: {verdict.reason}.")
    emit(verdict.to_json(), args.json, verdict.describe())
    return verdict.exit_code


def _seconds(text: str) -> float:
    """A positive, finite number of CPU seconds (argparse type)."""
    try:
        value = float(text)
    except ValueError:
        value = float("nan")
    if not (value > 0 and value < 1e6):
        raise argparse.ArgumentTypeError(f"{text!r} is not a number of CPU seconds between 0 and 1e6")
    return value


def register(sub: argparse._SubParsersAction, parents: Parents) -> None:
    """Add the ``verify`` subcommand."""
    p = sub.add_parser(
        "verify", parents=[parents.common, parents.settable, parents.as_json],
        help="check a hand-derived expression against the derivation (exit 0 equal, 1 not)",
        description="Targets: eom:Q, T, V, D, M|C|K|B0|B1|A|B|C_ss|D_ss[i,j], tf:IN->OUT, dc:IN->OUT, charpoly, "
                    "wn, wn:i, zeta, wd, and model-specific ones. Write derivatives with primes (z_s', z_s''), "
                    "s for the Laplace variable, ^ or ** for powers; implicit multiplication is allowed.",
    )
    p.add_argument("model", help="built-in model name or path to a model file")
    p.add_argument("target", help="what to compare with, e.g. eom:z_s, K[0,1], tf:z_r->travel, charpoly, wn:0")
    # nargs="?": an expression starting with '-' (-k_s) is taken up by the command line itself (see main).
    p.add_argument("expression", nargs="?",
                   help="the expression as written by hand, e.g. -k_s or \"m_s z_s'' = ...\"")
    p.add_argument("--convention", choices=("derivative", "positive"), default="derivative",
                   help="sign convention of cornering stiffnesses in the expression and --set (handling models; "
                        "default derivative: C_F, C_R negative)")
    p.set_defaults(dash_expression=True)
    p.add_argument("--seed", type=int, default=0, help="seed of the random parameter points (0 or more; default 0)")
    p.add_argument("--timeout", type=_seconds, default=CLI_TIME_LIMIT, metavar="SECONDS",
                   help=f"budget of the comparison in CPU seconds, so a busy machine gives the same verdict "
                        f"(default {CLI_TIME_LIMIT:g}); beyond it: undecided, exit 2")
    p.set_defaults(func=cmd_verify)
