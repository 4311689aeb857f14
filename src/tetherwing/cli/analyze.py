"""``tetherwing analyze``: the periodic orbit and its stability."""

from __future__ import annotations

from ..engines import ENGINES

import json

import numpy as np

from ..analysis import analyze
from ..results import json_ready
from .common import EXIT_OK, add_reeling_factors, load_with_overrides
from .exit_codes import epilog


def add_parser(sub):
    p = sub.add_parser("analyze", help="periodic orbit by Newton shooting, Floquet multipliers, stability, basin",
                       epilog=epilog("analyze"),
                       description="Fixed point of the cycle-to-cycle (rigid boom) or set-to-set (tethered wing) "
                                   "return map, its multipliers and the verdict asymptotically stable / unstable / "
                                   "not periodic; steady state of the plain run; how far off the orbit the motion "
                                   "still returns to it.")
    p.add_argument("scenario", metavar="PRESET|FILE")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE")
    add_reeling_factors(p)
    p.add_argument("--engine", default="compiled", choices=sorted(ENGINES))
    p.add_argument("--no-basin", action="store_true", help="skip the basin sampling")
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=main)


def main(args):
    scenario = load_with_overrides(args.scenario, args.set, reeling_factors=args.reeling_factors)
    a = analyze(scenario, engine=args.engine, with_basin=not args.no_basin)
    if args.json:
        print(json.dumps(json_ready(a.to_dict()), indent=2, default=float))  # NaN and inf as null: standard JSON
        return EXIT_OK
    print(f"{a.scenario}: section {a.section}")
    print(f"verdict: {a.verdict}" + (f" ({a.note})" if a.note else ""))
    if not a.coordinates:
        return EXIT_OK
    if not np.all(np.isfinite(a.fixed_point)):  # no iterate to show: say so instead of printing NaN
        print(f"fixed point: none found (Newton: {a.newton_iterations} iterations; a cycle or set from the start "
              "fails)")
        print("steady state: " + (f"consecutive cycles/sets agree within 1e-6 after {a.steady_state_segments}"
                                  if a.steady_state_segments else "not reached within 20 cycles/sets"))
        return EXIT_OK
    coords = ", ".join(f"{n} = {v:.12g}" + (f" ({np.degrees(v):.6g} deg)" if n == "theta_rad" else "")
                       for n, v in zip(a.coordinates, a.fixed_point))
    print(f"fixed point: {coords} (Newton: {a.newton_iterations} iterations, residual {a.residual:.2e}, "
          f"{'converged' if a.converged else 'did not converge'})")
    if a.converged:
        print(f"period {a.period_s:.6g} s, average power on the orbit {a.average_power_W:.6g} W")
        mults = ", ".join(f"{m.real:.6g}{'' if abs(m.imag) < 1e-15 else f'{m.imag:+.3g}i'} (|mu| = {abs(m):.3g})"
                          for m in a.multipliers)
        print(f"Floquet multipliers: {mults}")
        if a.contraction_observed is not None:
            print(f"contraction observed in plain iteration: {a.contraction_observed:.3g} per cycle/set "
                  f"(largest |mu| {a.spectral_radius:.3g})")
    print("steady state: " + (f"consecutive cycles/sets agree within 1e-6 after {a.steady_state_segments}"
                              if a.steady_state_segments else "not reached within 20 cycles/sets"))
    labels = {"theta_dot_up_rad_s": ("theta' raised by", "rad/s"), "theta_dot_down_rad_s": ("theta' lowered by", "rad/s"),
              "length_up_m": ("tether lengthened by", "m"), "length_down_m": ("tether shortened by", "m")}
    for k, v in a.basin.items():
        what, unit = labels[k]
        print(f"basin: returns to the orbit with {what} {v:.4g} {unit} (the largest push tried that does)")
    print(f"return-map evaluations: {a.map_evaluations}")
    return EXIT_OK
