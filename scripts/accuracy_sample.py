"""Accuracy of the engines over random scenarios, against a scipy DOP853 reference at rtol 1e-13.

Usage: python scripts/accuracy_sample.py [--n 200] [--seed 0] [--workers 2] [--out FILE.json]

Draws random RRS-type scenarios (tethered wing, 1 set of 1 cycle: both bridle angles, both reel
speeds, the switch and end angles, the tether length; return stroke mirrored) and random rigid-boom
scenarios (fixed beta, generator constant, stroke end; 1 cycle), runs each with the compiled and
the scipy engine at the default tolerance (rtol = atol = 1e-10), and compares every set's or
cycle's average power with the scipy engine at rtol = atol = 1e-13 (and, as a check independent of
the piece splitting, with the scipy engine at 1e-13 integrating across the polar's kinks). Prints
the distribution of |dP/P| per engine and the scenarios above 1e-8, with the --set lines to rerun
them. The README's accuracy figures come from this script: with --out it stores every case (its keys, the
reference's and the compiled engine's set powers, the errors), and
``python scripts/update_pages.py --only accuracy`` writes the README's table from
``src/tetherwing/data/accuracy_sample.json``; tests/test_accuracy_sample.py runs a sample of the cases again.
"""

from __future__ import annotations

import argparse
import datetime
import json
import os
import sys
from concurrent.futures import ProcessPoolExecutor

import numpy as np

import tetherwing as tw

TOL = {"rtol": 1e-10, "atol": 1e-10}
REF = {"rtol": 1e-13, "atol": 1e-13}


def rrs_case(rng):
    end = rng.uniform(45.0, 58.0)
    return "rrs", {"sets": 1, "cycles_per_set": 1, "beta1_deg": rng.uniform(50.0, 80.0),
                   "beta2_deg": rng.uniform(88.0, 98.0), "beta3_deg": None, "beta4_deg": None,
                   "reel_speed1_m_s": rng.uniform(-22.0, -5.0), "reel_speed2_m_s": rng.uniform(3.0, 7.0),
                   "reel_speed3_m_s": None, "reel_speed4_m_s": None,
                   "theta_switch_deg": -end + rng.uniform(3.0, 15.0), "theta_end_deg": end,
                   "initial_length_m": rng.uniform(150.0, 260.0), "start.theta_deg": -end}


def boom_case(rng):
    return "boom-fixed", {"cycles": 1, "beta_deg": rng.uniform(40.0, 90.0),
                          "generator_constant_N_m_s": rng.uniform(1000.0, 9000.0),
                          "theta_end_deg": rng.uniform(30.0, 80.0)}


def powers(result):
    return [s.average_power_accurate_W for s in result.segments if s.completed]


def evaluate(case):
    name, updates = case
    sc = tw.load_preset(name).with_updates(updates)
    ref = tw.run(sc.with_updates(REF), engine="scipy", record=False)
    if not ref.completed:
        return case, None
    across = tw.run(sc.with_updates({**REF, "split_kinks": False}), engine="scipy", record=False)
    out = {}
    for engine in ("compiled", "scipy"):
        res = tw.run(sc.with_updates(TOL), engine=engine, record=False)
        if res.completed != ref.completed:
            out[engine] = np.inf
            continue
        out[engine] = max(abs(a / b - 1.0) for a, b in zip(powers(res), powers(ref)))
    out["reference_across_kinks"] = max(abs(a / b - 1.0) for a, b in zip(powers(across), powers(ref)))
    out["reference_W"] = powers(ref)
    out["compiled_W"] = powers(tw.run(sc.with_updates(TOL), engine="compiled", record=False))
    return case, out


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=int, default=200, help="scenarios of each kind (default 200)")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--out", help="store every case as JSON (the README's artifact)")
    args = parser.parse_args(argv)
    if not (1 <= args.n <= 100000 and 1 <= args.workers <= 64):
        print("accuracy_sample: --n in [1, 100000], --workers in [1, 64]", file=sys.stderr)
        return 2
    load = os.getloadavg()[0]
    rng = np.random.default_rng(args.seed)
    cases = [rrs_case(rng) for _ in range(args.n)] + [boom_case(rng) for _ in range(args.n)]
    with ProcessPoolExecutor(args.workers) as pool:
        results = list(pool.map(evaluate, cases, chunksize=4))
    for kind in ("rrs", "boom-fixed"):
        done = [r for c, r in results if c[0] == kind and r is not None]
        print(f"{kind}: {len(done)} of {sum(c[0] == kind for c, _ in results)} scenarios complete in the reference")
        for engine in ("compiled", "scipy", "reference_across_kinks"):
            e = np.array([r[engine] for r in done])
            print(f"  {engine:<24} |dP/P| median {np.median(e):.1e}, 90 % {np.quantile(e, 0.9):.1e}, "
                  f"max {np.max(e):.1e}; above 1e-8: {int(np.sum(e > 1e-8))}")
    bad = [(c, r) for c, r in results if r is not None and max(r["compiled"], r["scipy"]) > 1e-8]
    for (name, updates), r in bad:
        sets = " ".join(f"--set {k}={'null' if v is None else repr(v)}" for k, v in updates.items())
        print(f"above 1e-8 ({r['compiled']:.1e} compiled, {r['scipy']:.1e} scipy): tetherwing run {name} {sets}")
    if args.out:
        from tetherwing.io import atomic_write_text

        def clean(v):
            return None if v is not None and not np.isfinite(v) else v
        doc = {"command": f"python scripts/accuracy_sample.py --n {args.n} --seed {args.seed} --workers {args.workers}",
               "date": datetime.date.today().isoformat(), "version": tw.__version__, "n": args.n, "seed": args.seed,
               "tolerance": TOL, "reference": REF, "load_average": [round(load, 2), round(os.getloadavg()[0], 2)],
               "cases": [{"kind": name, "updates": updates,
                          "errors": None if r is None else {k: clean(r[k]) for k in ("compiled", "scipy",
                                                                                      "reference_across_kinks")},
                          "reference_W": None if r is None else r["reference_W"],
                          "compiled_W": None if r is None else r["compiled_W"]}
                         for (name, updates), r in results]}
        atomic_write_text(args.out, json.dumps(doc, indent=1) + "\n")
        print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
