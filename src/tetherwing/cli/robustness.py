"""``tetherwing robustness``: a scenario in many seeded turbulent winds, against the steady wind."""

from __future__ import annotations

from pathlib import Path

from ..analysis.robustness import POWER_COLUMNS, robustness
from ..results import DEFAULT_OBJECTIVE, DEFAULT_OBJECTIVE_HELP
from ..engines import ENGINES
from ..io import atomic_save_figure
from .common import EXIT_OK, add_executor, add_reeling_factors, load_with_overrides
from .commands import command_help
from .exit_codes import epilog


def add_parser(sub):
    p = sub.add_parser("robustness", help=command_help("robustness"),
                       epilog=epilog("robustness"),
                       description="Fly a preset or scenario in --seeds turbulent winds (wind.model: turbulence at "
                                   "its wind.speed_m_s) and report the mean, spread and failures against the steady "
                                   "wind; --out writes the rows (a sweep over wind.seed) and a histogram.")
    p.add_argument("scenario", metavar="PRESET|FILE")
    p.add_argument("--turbulence-intensity", type=float, default=0.1, metavar="I", help="sigma_u / V (default 0.1)")
    p.add_argument("--seeds", type=int, default=200, help="realisations (default 200)")
    p.add_argument("--first-seed", type=int, default=0)
    p.add_argument("--lateral", action="store_true", help="add the in-plane lateral component")
    p.add_argument("--objective", default=DEFAULT_OBJECTIVE, choices=POWER_COLUMNS,
                   help=f"the average power summarised ({DEFAULT_OBJECTIVE_HELP})")
    p.add_argument("--workers", type=int, default=1)
    add_executor(p, "seeds")
    p.add_argument("--out", metavar="FILE", help="rows .csv or .parquet (resumable), histogram .png next to it")
    p.add_argument("--resume", action="store_true")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE")
    add_reeling_factors(p)
    p.add_argument("--engine", default=None, choices=sorted(ENGINES))
    p.add_argument("--quiet", action="store_true")
    p.set_defaults(func=main)


def main(args):
    scenario = load_with_overrides(args.scenario, args.set, reeling_factors=args.reeling_factors)
    figure = [(Path(args.out).with_suffix(".png"), "histogram")] if args.out else []
    res = robustness(scenario, turbulence_intensity=args.turbulence_intensity, seeds=args.seeds,
                     first_seed=args.first_seed, lateral=args.lateral, workers=args.workers, out=args.out,
                     resume=args.resume, engine=args.engine, progress=not args.quiet, extra_files=figure,
                     objective=args.objective, executor=args.executor, scheduler=args.scheduler)
    s = res.summary
    steady = "-" if res.steady_power_W is None else f"{res.steady_power_W:.6g} W"
    print(f"{scenario.name}: steady wind {steady}; turbulence intensity {res.turbulence_intensity:g}, "
          f"{s['seeds']} seeds")
    print(f"  completed {s['completed_fraction']:.3g}, stalled {s['stall_fraction']:.3g}, "
          f"slack tether {s['slack_fraction']:.3g}")
    print(f"  {res.objective}: mean {s['mean_W']:.6g} W, std {s['std_W']:.4g} W, p5 {s['p5_W']:.6g} W, "
          f"p95 {s['p95_W']:.6g} W; mean / steady {s['mean_over_steady']:.4g}")
    if args.out:
        from ..plotting import robustness_figure
        fig = robustness_figure(res.frame[res.objective].where(res.frame["completed"].astype(bool)).tolist(),
                                res.steady_power_W, f"{scenario.name}: I = {res.turbulence_intensity:g}, "
                                f"{s['seeds']} seeds")
        atomic_save_figure(fig, Path(args.out).with_suffix(".png"))
        print(f"rows: {args.out}; histogram: {Path(args.out).with_suffix('.png')}")
    return EXIT_OK
