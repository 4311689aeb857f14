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
from ..sweep.pools import connected
from ..sweep.store import _pandas, write_table
from .common import EXIT_INCOMPLETE, EXIT_OK, add_executor, add_reeling_factors, load_with_overrides
from .optimize import _bounds
from .commands import command_help
from .exit_codes import epilog



def _checked_out(text, sides_of):
    """``--out`` checked before any work: a .csv or .parquet file (not standard output: the curve has files beside
    it) that is a regular file or absent, and its side files ``sides_of(path)``; the path, or None where not given."""
    if text is not None and text in ("", STDOUT):
        raise InputError("--out: expected a .csv or .parquet file name (the curve has files beside it)")
    out = Path(text) if text is not None else None
    if out is not None:
        if out.suffix not in (".csv", ".parquet"):
            raise InputError(f"--out {text}: expected a .csv or .parquet file name")
        check_output_file("--out", out, regular_only=True)
        check_outputs("--out", out, *sides_of(out))
    return out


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
    p.add_argument("--workers", type=int, default=1, metavar="N",
                   help="local workers (threads or processes, --executor; processes for --method ocp) for the "
                        "evaluations at each speed (--method ocp: its starts; default 1); "
                        "one pool for every speed, the same curve")
    add_executor(p, "evaluations (--method ocp: the starts, not on threads)")
    p.add_argument("--out", metavar="FILE", help="table .csv or .parquet; next to it .awesio.yaml, .png, "
                                                 ".scenarios/ and the checkpoint .points.jsonl")
    p.add_argument("--resume", action="store_true", help="continue from the checkpoint next to --out")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE")
    add_reeling_factors(p)
    p.add_argument("--engine", default=None, choices=sorted(ENGINES))
    p.add_argument("--quiet", action="store_true")
    p.add_argument("--method", choices=("schedule", "ocp"), default="schedule",
                   help="schedule (default): the scenario's schedule, optimised per speed with --vary; ocp: the "
                        "periodic optimum at each speed (tetherwing optimal-control, the ocp extra), each solve "
                        "warm-started from its neighbour's, beside the scenario's schedule")
    g = p.add_argument_group("--method ocp", "the problem at the scenario's own wind speed (as optimal-control reads "
                                             "them); its bounds are held at every speed")
    g.add_argument("--intervals", type=int, metavar="N", help="collocation intervals (default 100)")
    g.add_argument("--starts", type=int, metavar="N", help="starts per speed (default 2: the neighbour's optimum "
                                                           "scaled, the schedule's cycle)")
    g.add_argument("--reel-speed-max", type=float, metavar="M_S")
    g.add_argument("--reel-accel-max", type=float, metavar="M_S2")
    g.add_argument("--length-min", type=float, metavar="M")
    g.add_argument("--length-max", type=float, metavar="M")
    g.add_argument("--tension-min", metavar="N|free", help="default 0 (with --reel-accel-max or a winch's limit)")
    g.add_argument("--beta-rate-max-deg-s", type=float, metavar="DEG_S")
    g.add_argument("--alpha-max-deg", type=float, metavar="DEG")
    g.add_argument("--scale-bounds", action="store_true",
                   help="scale the bounds with the wind as the ideal model's similarity (reel speed and bridle rate "
                        "as V, reel acceleration as V^2): P then scales as V^3 (the thesis's system only)")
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


OCP_ONLY = ("intervals", "starts", "reel_speed_max", "reel_accel_max", "length_min", "length_max", "tension_min",
            "beta_rate_max_deg_s", "alpha_max_deg")


def main(args):
    if args.method == "ocp":
        return main_ocp(args)
    for name in OCP_ONLY + ("scale_bounds",):
        if getattr(args, name) not in (None, False):
            raise InputError(f"--{name.replace('_', '-')}: an option of --method ocp")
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
               workers=args.workers, resume=args.resume, engine=args.engine, progress=not args.quiet,
               executor=args.executor, scheduler=args.scheduler)
    out = _checked_out(args.out, lambda out: side_files(out, speeds))
    with connected(args.executor, args.scheduler) as pool:  # before the lock and the folders of --out
        if out is not None:
            with exclusive(out):
                curve = power_curve(scenario, speeds, checkpoint=out.with_suffix(".points.jsonl"), pool=pool, **run)
        else:
            curve = power_curve(scenario, speeds, pool=pool, **run)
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

def _ocp_settings(args):
    """``OcpSettings`` of the --method ocp options, read and checked as optimal-control reads its own."""
    import argparse

    from ..ocp.settings import DEFAULT_ALPHA_MAX_DEG
    from .optimal_control import settings_of

    ns = argparse.Namespace(
        horizon="half", intervals=100 if args.intervals is None else args.intervals, beta_control="rate",
        reel_control="auto", reel_speed_max=args.reel_speed_max, reel_accel_max=args.reel_accel_max,
        length_min=args.length_min, length_max=args.length_max,
        tension_min="0" if args.tension_min is None else args.tension_min, tension_max=None,
        beta_rate_max_deg_s=args.beta_rate_max_deg_s,
        alpha_max_deg=DEFAULT_ALPHA_MAX_DEG if args.alpha_max_deg is None else args.alpha_max_deg,
        theta_max_deg=None, stroke_theta_deg=None, period_guess=None, starts=2 if args.starts is None else
        args.starts, seed=args.seed, max_iterations=500, time_limit=600.0)
    return settings_of(ns)


def _fmt(value, spec=".6g"):
    return f"{value:{spec}}" if value is not None and math.isfinite(value) else "-"


def main_ocp(args):
    """``power-curve --method ocp`` (see ``tetherwing.ocp.power_curve``)."""
    import sys

    from ..ocp import INSTALL_HINT, casadi_available

    if not casadi_available():
        print(f"tetherwing: error: power-curve --method ocp needs CasADi and IPOPT, which are not installed: "
              f"{INSTALL_HINT}", file=sys.stderr)
        return 2
    for flag, given in (("--vary", args.vary), ("--constraint", args.constraint),
                        ("--rated-power", args.rated_power is not None), ("--engine", args.engine is not None),
                        ("--budget", args.budget != 120)):
        if given:
            raise InputError(f"{flag}: an option of --method schedule (the ocp method optimises every control "
                             "itself under its bounds)")
    from .optimal_control import flag_names

    settings = _ocp_settings(args)
    require_int_in("--workers", args.workers, 1, max_workers(), " (twice the CPUs)")
    from ..sweep.pools import check_executor

    check_executor(args.executor, args.scheduler, threads=False)
    scenario = load_with_overrides(args.scenario, args.set, reeling_factors=args.reeling_factors)
    speeds = wind_speeds(args.wind)
    distribution = _distribution(args)
    if args.resume and not args.out:
        raise InputError("--resume needs --out FILE")
    out = _checked_out(args.out, lambda out: ocp_side_files(out, speeds))
    from ..ocp.power_curve import ocp_power_curve

    def progress(row):
        if not args.quiet:
            print(f"  {row['wind_speed_m_s']:g} m/s: {row['verdict']}, {_fmt(row['power_W'])} W, "
                  f"{row['iterations']} iterations, {row['seconds']:.1f} s", file=sys.stderr, flush=True)

    run = dict(scale_bounds=args.scale_bounds, resume=args.resume, progress=progress, workers=args.workers,
               executor=args.executor, scheduler=args.scheduler)
    try:
        with connected(args.executor, args.scheduler) as pool:  # before the lock and the folders of --out
            if out is not None:
                with exclusive(out):
                    curve = ocp_power_curve(scenario, speeds, settings, checkpoint=out.with_suffix(".points.jsonl"),
                                            pool=pool, **run)
            else:
                curve = ocp_power_curve(scenario, speeds, settings, pool=pool, **run)
    except InputError as exc:
        raise InputError(flag_names(str(exc))) from None
    aep = aep_schedule = None
    if distribution is not None:
        aep = annual_energy(curve.speeds_m_s, curve.power_W, distribution)
        aep_schedule = annual_energy(curve.speeds_m_s, curve.schedule_power_W, distribution)
    if out is not None:
        _ocp_outputs(out, curve, scenario, aep)
    print(f"{'V [m/s]':>8} {'optimum [W]':>12} {'schedule [W]':>13} {'bound [W]':>11} {'Loyd [W]':>11}  verdict")
    for r in curve.rows:
        print(f"{r['wind_speed_m_s']:8.4g} {_fmt(r['power_W']):>12} {_fmt(r['schedule_power_W']):>13} "
              f"{_fmt(r['upper_bound_W']):>11} {_fmt(r['loyd_limit_W']):>11}  {r['verdict']}"
              + (f" ({r['reason']})" if r["reason"] else f", {r['iterations']} iterations, {r['seconds']:.1f} s"))
    print(f"the optimum: {curve.objective} average power, {'bounds scaled with the wind' if curve.scale_bounds else 'bounds held at every speed'}"
          f"; the schedule: the scenario's own at each speed (last complete set)")
    if aep is not None:
        print(f"annual energy in {aep.distribution}: the optimum {aep.aep_Wh / 1e3:.6g} kWh (mean {aep.mean_power_W:.6g} W)"
              f", the schedule {aep_schedule.aep_Wh / 1e3:.6g} kWh (mean {aep_schedule.mean_power_W:.6g} W)"
              + (f"; no optimum at {', '.join(f'{v:g}' for v in aep.missing_speeds_m_s)} m/s (zero)"
                 if aep.missing_speeds_m_s else ""))
    if out is not None:
        print(f"power curve: {out} (awesIO: {out.with_suffix('.awesio.yaml')}, figure: {out.with_suffix('.png')}, "
              f"solutions: {out.with_suffix('.solutions')})")
    return EXIT_OK if all(r["feasible"] for r in curve.rows) else EXIT_INCOMPLETE


def _ocp_outputs(out, curve, scenario, aep):
    import json

    from ..ocp.figures import power_curve_figure as ocp_figure

    frame = _pandas().DataFrame(curve.rows)
    write_table(frame, out)
    doc = power_curve_document(name=scenario.name or out.stem, description=f"tetherwing optimal power curve of "
                               f"{scenario.name or 'a scenario'} ({curve.objective}, periodic optimal control)",
                               speeds_m_s=curve.speeds_m_s, power_W=curve.power_W, aep=aep)
    write_power_curve_yaml(out.with_suffix(".awesio.yaml"), doc)
    atomic_save_figure(ocp_figure(curve), out.with_suffix(".png"))
    folder = make_dir(out.with_suffix(".solutions"))
    for speed, data in curve.solutions.items():
        atomic_write_text(folder / _solution_name(speed), json.dumps(data, indent=1, allow_nan=False) + "\n",
                          own_dir=True)


def _solution_name(speed):
    return f"{speed:g}ms.json"


def ocp_side_files(out, speeds):
    """What ``power-curve --method ocp --out OUT`` writes beside OUT: [(path, role)] and [(folder, role, names)]."""
    files, _ = side_files(out, speeds)
    out = Path(out)
    return files, [(out.with_suffix(".solutions"), "solutions folder", [_solution_name(v) for v in speeds])]
