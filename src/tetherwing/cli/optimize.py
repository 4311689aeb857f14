"""``tetherwing optimize``."""

from __future__ import annotations

import warnings

from ..engines import ENGINES
from ..errors import InputError
from ..optimize import METHODS, QUANTITIES, optimize, scenario_path
from ..optimize.quantities import DEFAULT_OBJECTIVE, DEFAULT_OBJECTIVE_HELP
from ..sweep.spec import vary_flag
from .common import EXIT_INCOMPLETE, EXIT_OK, add_executor, add_reeling_factors, load_with_overrides
from .commands import command_help
from .exit_codes import epilog


def add_parser(sub):
    p = sub.add_parser("optimize", help=command_help("optimize"),
                       epilog=epilog("optimize"),
                       description="Maximise an objective of a preset or scenario over --vary bounds, under "
                                   "--constraint bounds; writes the optimum as a scenario file.")
    p.add_argument("scenario", metavar="PRESET|FILE")
    p.add_argument("--vary", action="append", default=[], metavar="KEY=LO:HI", help="a varied key and its bounds")
    p.add_argument("--objective", default=DEFAULT_OBJECTIVE, choices=sorted(QUANTITIES),
                   help=f"quantity to optimise ({DEFAULT_OBJECTIVE_HELP})")
    p.add_argument("--minimize", action="store_true", help="minimise the objective instead")
    p.add_argument("--constraint", action="append", default=[], metavar="EXPR",
                   help="QUANTITY<=VALUE or QUANTITY>=VALUE, e.g. tension_min_N>=0 (repeatable)")
    p.add_argument("--method", choices=METHODS, default="de")
    p.add_argument("--budget", type=int, default=400, help="evaluations (default 400)")
    p.add_argument("--polish", action="store_true", help="finish with a Nelder-Mead polish from the best point")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--workers", type=int, default=1)
    add_executor(p, "evaluations")
    p.add_argument("--out", metavar="FILE", help="scenario file of the optimum (.yaml); history next to it")
    p.add_argument("--resume", action="store_true", help="replay the evaluations saved next to --out")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE")
    add_reeling_factors(p)
    p.add_argument("--engine", default=None, choices=sorted(ENGINES))
    p.add_argument("--quiet", action="store_true")
    p.set_defaults(func=main)


def _bounds(items):
    out = {}
    for text in items:
        key, sep, rng = text.partition("=")
        parts = rng.split(":")
        flag = vary_flag(key.strip())
        if not sep or len(parts) != 2 or not key.strip():
            raise InputError(f"{flag}: expected KEY=LO:HI, e.g. --vary beta1_deg=50:80")
        try:
            out[key.strip()] = (float(parts[0]), float(parts[1]))
        except ValueError:
            raise InputError(f"{flag}: LO and HI must be numbers") from None
    if not out:
        raise InputError("--vary: give at least one KEY=LO:HI")
    return out


def main(args):
    scenario = load_with_overrides(args.scenario, args.set, reeling_factors=args.reeling_factors)
    if args.resume and not args.out:
        raise InputError("--resume needs --out FILE")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)  # the command says it below, in its own words
        res = optimize(scenario, _bounds(args.vary), objective=args.objective,
                       sense="min" if args.minimize else "max", constraints=args.constraint, method=args.method,
                       budget=args.budget, seed=args.seed, workers=args.workers, out=args.out, resume=args.resume,
                       polish=args.polish, engine=args.engine, progress=not args.quiet, executor=args.executor,
                       scheduler=args.scheduler)
    b = res.best
    if not res.feasible:
        why = "completed" if not any(r["completed"] for r in res.history) else "completed and met every constraint"
        print(f"NO FEASIBLE POINT: none of the {res.evaluations} evaluations {why}; the best infeasible one is below")
    print(f"{res.method}: {res.evaluations} evaluations ({res.computed} computed), best {res.objective} = "
          f"{b['objective']!r} ({'feasible' if b['feasible'] else 'INFEASIBLE'}"
          f"{'' if b['completed'] else ', did not complete: ' + (b.get('note') or 'invalid')})")
    for k, v in res.parameters.items():
        print(f"  {k} = {v!r}")
    for c, m in b["margins"].items():
        print(f"  constraint {c}: margin {m:.6g}")
    if "loyd_ratio" in b.get("values", {}):
        print(f"  Loyd ratio {b['values']['loyd_ratio']!r}")
    if args.out:
        path = scenario_path(args.out, res.feasible)
        if path.exists():
            print(f"{'optimum' if res.feasible else 'best infeasible point'}: {path} (run it with: tetherwing run {path})")
        else:
            print(f"no scenario file written: the best point is not a valid scenario ({b.get('note', '')})")
    return EXIT_OK if res.feasible else EXIT_INCOMPLETE
