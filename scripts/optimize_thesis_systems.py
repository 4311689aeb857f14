"""The documented optimisation runs of each thesis system (README, 'Optimisation').

1. over the parameters the thesis tuned, from the published point's neighbourhood;
2. with more freedom (retraction speed and beta, theta_end, cycles per set) under physically
   sensible constraints: the tether never pushes (T >= 0), |l'| <= 40 m/s, l within 100-400 m.

Run:  python scripts/optimize_thesis_systems.py [--budget N] [--workers N]
Writes scripts/optimize-results/<case>.yaml (+ .json, .history.csv/.png), prints one JSON line per case, and
(every case run) writes src/tetherwing/data/thesis_optimisations.json, from which
``python scripts/update_pages.py --only thesis-optimisations`` writes the README's table;
tests/test_thesis_optimisations.py runs each stored optimum again.
"""

import argparse
import datetime
import json
import os
import time
from pathlib import Path

import tetherwing as tw
from tetherwing.io import atomic_write_text

ARTIFACT = Path(__file__).resolve().parents[1] / "src" / "tetherwing" / "data" / "thesis_optimisations.json"

MIRROR = {"beta3_deg": None, "beta4_deg": None, "reel_speed3_m_s": None, "reel_speed4_m_s": None}
SENSIBLE = ["tension_min_N>=0", "reel_speed_max_m_s<=40", "length_min_m>=100", "length_max_m<=400"]
CASES = [
    # name, preset, fixed updates, bounds, constraints
    ("boom-fixed", "boom-fixed", {}, {"beta_deg": (40, 70), "generator_constant_N_m_s": (500, 9000)}, []),
    ("clrs", "clrs", MIRROR, {"beta1_deg": (50, 90), "beta2_deg": (80, 110), "theta_switch_deg": (-50, 0),
                              "reel_speed2_m_s": (1, 10)}, []),
    ("rrs", "rrs", MIRROR, {"beta1_deg": (30, 90), "beta2_deg": (75, 110), "reel_speed1_m_s": (-20, -1),
                            "reel_speed2_m_s": (1, 10), "theta_switch_deg": (-54, -20)}, []),
    ("clrs-free", "clrs", MIRROR, {"beta1_deg": (50, 90), "beta2_deg": (80, 110), "theta_switch_deg": (-50, 0),
                                   "reel_speed2_m_s": (1, 10), "reel_speed5_m_s": (-40, -2), "beta5_deg": (-90, 90),
                                   "theta_end_deg": (35, 80), "cycles_per_set": (1, 6)}, SENSIBLE),
    ("rrs-free", "rrs", MIRROR, {"beta1_deg": (30, 90), "beta2_deg": (75, 110), "reel_speed1_m_s": (-20, -1),
                                 "reel_speed2_m_s": (1, 10), "theta_switch_deg": (-54, -20),
                                 "reel_speed5_m_s": (-40, -2), "beta5_deg": (-90, 90), "theta_end_deg": (35, 80),
                                 "cycles_per_set": (1, 6)}, SENSIBLE),
]
THESIS = {"boom-fixed": "5.8 W", "clrs": "530 W", "rrs": "1.05 kW", "clrs-free": "530 W", "rrs-free": "1.05 kW"}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--budget", type=int, default=1500)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--only", default=None)
    args = ap.parse_args()
    out = Path(__file__).with_name("optimize-results")
    records, t0, load = [], time.perf_counter(), os.getloadavg()[0]
    for name, preset, fixed, bounds, cons in CASES:
        if args.only and name != args.only:
            continue
        base = tw.load_preset(preset).with_updates(fixed) if fixed else tw.load_preset(preset)
        at_thesis = tw.run(base, record=False)
        res = tw.optimize(base, bounds, constraints=cons, method="de", budget=args.budget, seed=0,
                          workers=args.workers, out=out / f"{name}.yaml", polish=True)
        best = tw.run(tw.load_scenario(out / f"{name}.yaml"), record=False)
        rec = {"case": name, "preset": preset, "fixed": fixed, "bounds": bounds, "thesis": THESIS[name],
               "at_thesis_W": at_thesis.average_power_W if at_thesis.completed else None,
               "feasible": res.feasible, "optimum_W": best.average_power_W, "loyd_ratio": best.loyd_ratio(),
               "parameters": res.parameters, "constraints": cons, "evaluations": res.evaluations}
        records.append(rec)
        print(json.dumps(rec), flush=True)
    if not args.only:
        atomic_write_text(ARTIFACT, json.dumps({
            "command": f"python scripts/optimize_thesis_systems.py --budget {args.budget} --workers {args.workers}",
            "date": datetime.date.today().isoformat(), "version": tw.__version__, "budget": args.budget,
            "seed": 0, "workers": args.workers, "elapsed_s": round(time.perf_counter() - t0, 1),
            "load_average": [round(load, 2), round(os.getloadavg()[0], 2)], "cases": records}, indent=1) + "\n")
        print(f"wrote {ARTIFACT}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
