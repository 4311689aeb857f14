"""``tetherwing power-curve``: the best average power at each wind speed, and the annual energy."""

from __future__ import annotations

import math
import re
import sys
from pathlib import Path

from ..engines import ENGINES
from ..errors import SEED_MAX, InputError, max_workers, require_int_in
from ..optimize.driver import MAX_BUDGET
from ..io import (STDOUT, atomic_save_figure, atomic_write_text, check_output_file, check_outputs, exclusive,
                  lock_path, make_dir)
from ..optimize.power_curve import power_curve, wind_speeds
from ..optimize.quantities import DEFAULT_OBJECTIVE, DEFAULT_OBJECTIVE_HELP
from ..power_curve import (annual_energy, curve_summary, parse_rayleigh, parse_weibull, power_curve_document,
                           read_histogram, write_power_curve_yaml)
from ..sweep.store import _pandas, write_table
from .common import EXIT_INCOMPLETE, EXIT_OK, add_reeling_factors, load_with_overrides
from .optimize import _bounds
from .commands import command_help
from .exit_codes import epilog


def add_parser(sub):
    p = sub.add_parser("power-curve", help=command_help("power-curve"),
                       epilog=epilog("power-curve"),
                       description="Run or optimise a preset or scenario at each wind speed of --wind START:STOP:N "
                                   "and write the power curve (table, awesIO YAML, figure, the scenario of each "
                                   "speed); with a wind distribution, the annual energy.")
    p.add_argument("scenario", metavar="PRESET|FILE")
    p.add_argument("--wind", required=True, metavar="START:STOP:N", help="wind speeds [m/s], e.g. 4:20:9")
    p.add_argument("--vary", action="append", default=[], metavar="KEY=LO:HI",
                   help="a control optimised at each speed, with its bounds (repeatable; none: run as given)")
    p.add_argument("--constraint", action="append", default=[], metavar="EXPR",
                   help="QUANTITY<=VALUE or QUANTITY>=VALUE at every speed, e.g. tension_max_N<=2000")
    p.add_argument("--objective", default=DEFAULT_OBJECTIVE,
                   help=f"power quantity maximised at each speed ({DEFAULT_OBJECTIVE_HELP})")
    p.add_argument("--rated-power", type=float, default=None, metavar="W",
                   help="the machine's rated power [W]: a constraint on the objective, the curve flat above it")
    dist = p.add_mutually_exclusive_group()
    dist.add_argument("--weibull", metavar="K,C", help="annual energy in a Weibull wind (shape k, scale c [m/s])")
    dist.add_argument("--rayleigh", metavar="MEAN", help="annual energy in a Rayleigh wind of this mean [m/s]")
    dist.add_argument("--wind-histogram", metavar="FILE", help="annual energy in a histogram (CSV: speed_m_s, hours)")
    p.add_argument("--budget", type=int, default=120, help="evaluations per speed (default 120)")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--workers", type=int, default=1)
    p.add_argument("--out", metavar="FILE", help="table .csv or .parquet; next to it .awesio.yaml, .png, "
                                                 ".scenarios/ and the checkpoint .points.jsonl")
    p.add_argument("--resume", action="store_true", help="continue from the checkpoint next to --out")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE")
    add_reeling_factors(p)
    p.add_argument("--engine", default=None, choices=sorted(ENGINES))
    p.add_argument("--quiet", action="store_true")
    p.set_defaults(func=main)


def _distribution(args):
    if args.weibull is not None:  # an empty value is refused by the parser, not taken for no distribution
        return parse_weibull(args.weibull)
    if args.rayleigh is not None:
        return parse_rayleigh(args.rayleigh)
    if args.wind_histogram is not None:
        if not args.wind_histogram:
            raise InputError("--wind-histogram: empty path; expected a CSV file (speed_m_s, hours)")
        return read_histogram(args.wind_histogram, f"--wind-histogram {args.wind_histogram}")
    return None


def _outputs(out, curve, scenario, aep, summary):
    frame = _pandas().DataFrame(curve.rows)
    write_table(frame, out)
    controls = [({k: r[k] for k in curve.keys} if r["feasible"] and curve.keys else None) for r in curve.rows]
    doc = power_curve_document(name=scenario.name or out.stem, description=f"tetherwing power curve of "
                               f"{scenario.name or 'a scenario'} ({curve.objective})", speeds_m_s=curve.speeds_m_s,
                               power_W=curve.power_W, controls=controls, cut_in_m_s=summary.cut_in_m_s,
                               rated_speed_m_s=summary.rated_speed_m_s, rated_power_W=summary.rated_power_W,
                               aep=aep, reference_height_m=scenario.get("wind.height_m"))
    if summary.rated_power_W is None:  # the document's own computation would fill them in: none exist
        doc["tetherwing"].update(cut_in_wind_speed_m_s=None, rated_wind_speed_m_s=None, rated_power_W=None)
    write_power_curve_yaml(out.with_suffix(".awesio.yaml"), doc)
    from ..plotting import power_curve_figure
    atomic_save_figure(power_curve_figure(frame, curve.keys, summary.rated_power_W), out.with_suffix(".png"))
    folder = make_dir(out.with_suffix(".scenarios"))
    for speed, sc in curve.scenarios.items():
        data = dict(sc.data)
        data["name"] = f"{scenario.name or 'scenario'}-{speed:g}ms"
        data["description"] = f"power-curve point at {speed:g} m/s of {scenario.name or 'a scenario'}"
        written = type(sc)(data, base_dir=sc.base_dir).self_contained()  # runs from any folder
        atomic_write_text(folder / _scenario_name(speed), written.to_yaml(), own_dir=True)


def _scenario_name(speed):
    return f"{speed:g}ms.yaml"


def side_files(out, speeds):
    """What ``power-curve --out OUT`` writes beside OUT: [(path, role)] and [(folder, role, names)]."""
    out = Path(out)
    files = [(lock_path(out), "lock file"), (out.with_suffix(".points.jsonl"), "checkpoint"),
             (out.with_suffix(".awesio.yaml"), "awesIO file"), (out.with_suffix(".png"), "figure")]
    return files, [(out.with_suffix(".scenarios"), "scenarios folder", [_scenario_name(v) for v in speeds])]


def main(args):
    scenario = load_with_overrides(args.scenario, args.set, reeling_factors=args.reeling_factors)
    speeds = wind_speeds(args.wind)
    if args.rated_power is not None and not (math.isfinite(args.rated_power) and args.rated_power > 0):
        raise InputError(f"--rated-power: expected a finite number > 0 [W], got {args.rated_power:g}")
    # every option checked before any work, including those only the optimiser reads (--vary)
    require_int_in("--budget", args.budget, 4, MAX_BUDGET)
    require_int_in("--workers", args.workers, 1, max_workers(), " (twice the CPUs)")
    require_int_in("--seed", args.seed, 0, SEED_MAX)
    distribution = _distribution(args)
    if args.resume and args.out is None:
        raise InputError("--resume needs --out FILE")
    bounds = _bounds(args.vary) if args.vary else None
    constraints = list(args.constraint)
    if args.rated_power is not None:
        constraints.append(f"{args.objective}<={args.rated_power!r}")
    run = dict(bounds=bounds, objective=args.objective, constraints=constraints, budget=args.budget, seed=args.seed,
               workers=args.workers, resume=args.resume, engine=args.engine, progress=not args.quiet)
    if args.out is not None and args.out in ("", STDOUT):
        raise InputError("--out: expected a .csv or .parquet file name (the curve has files beside it)")
    out = Path(args.out) if args.out is not None else None
    if out is not None:
        if out.suffix not in (".csv", ".parquet"):
            raise InputError(f"--out {args.out}: expected a .csv or .parquet file name")
        check_output_file("--out", out, regular_only=True)
        check_outputs("--out", out, *side_files(out, speeds))
        with exclusive(out):
            curve = power_curve(scenario, speeds, checkpoint=out.with_suffix(".points.jsonl"), **run)
    else:
        curve = power_curve(scenario, speeds, **run)
    summary = curve_summary(curve.speeds_m_s, curve.power_W, args.rated_power)
    aep = None
    if distribution is not None:
        aep = annual_energy(curve.speeds_m_s, curve.power_W, distribution, rated_power_W=args.rated_power)
    if out is not None:
        _outputs(out, curve, scenario, aep, summary)
    print(f"{'V [m/s]':>8} {'P [W]':>12} {'Loyd [W]':>12}  " + " ".join(f"{k:>14}" for k in curve.keys))
    for r in curve.rows:
        p = f"{r['power_W']:12.6g}" if r["feasible"] else f"{'-':>12}"
        extra = " ".join(f"{r[k]:14.6g}" for k in curve.keys) if r["feasible"] else f"  {r['reason']}"
        print(f"{r['wind_speed_m_s']:8.4g} {p} {r['loyd_limit_W']:12.6g}  {extra}")
    for line in summary_lines(summary, aep, args.rated_power, curve):
        print(line)
    if out is not None:
        print(f"power curve: {out} (awesIO: {out.with_suffix('.awesio.yaml')}, figure: {out.with_suffix('.png')})")
    failed = [r for r in curve.rows if not r["feasible"]]
    if failed:  # exit 1 says the curve is incomplete; this line says where and why
        speeds = ", ".join(f"{r['wind_speed_m_s']:g}" for r in failed)
        reasons = "; ".join(sorted({re.sub(r" by [-+0-9.eE]+$", "", r["reason"]) for r in failed}))
        print(f"power-curve: no feasible operation at {len(failed)} of {len(curve.rows)} speeds ({speeds} m/s): "
              f"{reasons}; exit 1", file=sys.stderr)
    return EXIT_OK if not failed else EXIT_INCOMPLETE


def _m_s(x):
    return "none" if x is None else f"{x:.4g} m/s"


def _w(x):
    return "none" if x is None else f"{x:.6g} W"


def summary_lines(summary, aep, rated_power, curve):
    """The summary under the table: each figure on the curve the annual energy integrates, "none" where absent."""
    lines = []
    rated = _w(summary.rated_power_W)
    if summary.rated_power_W is None:
        rated += (f" (--rated-power {rated_power:g} W is reached at no speed)" if rated_power is not None else
                  " (the curve never delivers)")
    lines.append(f"cut-in {_m_s(summary.cut_in_m_s)}, rated wind speed {_m_s(summary.rated_speed_m_s)}, "
                 f"rated power {rated} (infeasible speeds count as zero power, as in the annual energy)")
    if aep is not None:
        if aep.capacity_factor is not None:
            cf = f"{aep.capacity_factor:.4g}"
        else:
            cf = "none (" + ("the curve consumes on average" if aep.mean_power_W < 0 else "no rated power") + ")"
        missing = (f"; no feasible operation at {', '.join(f'{v:g}' for v in aep.missing_speeds_m_s)} m/s (zero)"
                   if aep.missing_speeds_m_s else "")
        lines.append(f"annual energy {aep.aep_Wh / 1e3:.6g} kWh in {aep.distribution}: mean power "
                     f"{aep.mean_power_W:.6g} W, capacity factor {cf}{missing}")
        lines.append(f"  {aep.hours_outside_curve:.6g} of {aep.hours_per_year:g} hours a year have a wind outside "
                     f"the curve ({curve.speeds_m_s[0]:g} to {curve.speeds_m_s[-1]:g} m/s), at zero power")
    return lines
