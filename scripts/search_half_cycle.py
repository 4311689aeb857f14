"""Choose the half-cycle preset's open parameters by the search of thesis chapter 3.

Chapter 3 publishes the system (Table 3.1) and the end conditions (reel in until
theta' = 1.5 rad/s, then reel out until theta' = 0), but not beta1, beta2 or the
reel rates. Its criteria: for the reel-in phase, "the energy used to reach a
desired angular velocity is minimum and the time taken ... is minimum" (two
criteria, section 3.1.3); overall, "the conditions which maximize the average
power output for one half-cycle" (section 3.1.1). This script applies them:

1. reel-in: rates 1, 2, 3 m/s (those of Figs. 3.2-3.4) x beta1 = 0..180 deg in
   1 deg steps; keep the points where the tether never pushes (tension >= 0; the
   model would otherwise let a deep-stall wing push on the tether and *harvest*
   energy while reeling in) and take their Pareto front in (energy used, time);
2. reel-out: for every 4th point of that front, beta2 = 0..180 deg in 2 deg steps
   x reel-out rates 0.5..5 m/s in 0.5 m/s steps, again with tension >= 0;
3. refine the best (beta1, beta2, rate2) on a 1 deg / 0.25 m/s grid around it.

The objective is the half-cycle average power by the exact energy integral.
Run:  python scripts/search_half_cycle.py   (about 10 minutes on 2 cores; writes
scripts/search_half_cycle.csv with every point and prints the choice)
"""

import csv
import math
import sys
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np

import tetherwing as tw

BASE = "half-cycle"


def reel_in(args):
    beta1, rate1 = args
    sc = tw.load_preset(BASE).with_updates({"beta1_deg": float(beta1), "reel_speed1_m_s": -float(rate1)})
    b = sc.build()
    p1 = tw.simulate(b.system, tw.Schedule("reel-in", b.schedule.phases[:1], ()), b.initial, solver=b.solver,
                     record=False).phases[0]
    return {"beta1_deg": beta1, "reel_in_m_s": rate1, "ok1": p1.outcome == "completed", "t1_s": p1.duration_s,
            "E1_J": p1.energy_J, "Tmin1_N": p1.tension_min_N}


def half_cycle(args):
    beta1, rate1, beta2, rate2 = args
    sc = tw.load_preset(BASE).with_updates({"beta1_deg": float(beta1), "reel_speed1_m_s": -float(rate1),
                                            "beta2_deg": float(beta2), "reel_speed2_m_s": float(rate2)})
    r = tw.run(sc, record=False)
    tmin = r.tension.min_N if r.tension else math.nan
    return {"beta1_deg": beta1, "reel_in_m_s": rate1, "beta2_deg": beta2, "reel_out_m_s": rate2,
            "completed": r.completed, "P_W": r.average_power_W, "P_thesis_W": r.average_power("thesis"),
            "duration_s": r.segments[0].duration_s if r.segments else math.nan, "Tmin_N": tmin}


def pareto(points):
    front = []
    for p in points:
        if not any(q["E_used"] <= p["E_used"] and q["t1_s"] <= p["t1_s"] and
                   (q["E_used"] < p["E_used"] or q["t1_s"] < p["t1_s"]) for q in points):
            front.append(p)
    return sorted(front, key=lambda p: p["t1_s"])


def best(rows):
    ok = [r for r in rows if r["completed"] and r["Tmin_N"] >= 0.0]
    return max(ok, key=lambda r: r["P_W"])


def main():
    out = []
    with ProcessPoolExecutor(max_workers=2) as pool:
        step1 = list(pool.map(reel_in, [(b, r) for r in (1.0, 2.0, 3.0) for b in range(181)], chunksize=8))
        out += [{"stage": 1, **r} for r in step1]
        valid = [{**r, "E_used": -r["E1_J"]} for r in step1 if r["ok1"] and r["Tmin1_N"] >= 0.0]
        front = pareto(valid)
        print("reel-in Pareto front (energy used, time), tension >= 0:")
        for p in front:
            print(f"  beta1 = {p['beta1_deg']:3d} deg at {p['reel_in_m_s']:g} m/s: {p['E_used']:.4g} J, "
                  f"{p['t1_s']:.4g} s")
        candidates = front[::4] + ([front[-1]] if (len(front) - 1) % 4 else [])
        jobs = [(c["beta1_deg"], c["reel_in_m_s"], b2, r2) for c in candidates for b2 in range(0, 181, 2)
                for r2 in np.arange(0.5, 5.01, 0.5)]
        step2 = list(pool.map(half_cycle, jobs, chunksize=16))
        out += [{"stage": 2, **r} for r in step2]
        coarse = best(step2)
        b1, r1 = coarse["beta1_deg"], coarse["reel_in_m_s"]
        near1 = sorted({c["beta1_deg"] for c in front if c["reel_in_m_s"] == r1 and abs(c["beta1_deg"] - b1) <= 4})
        jobs = [(bb1, r1, b2, r2) for bb1 in near1 for b2 in range(coarse["beta2_deg"] - 3, coarse["beta2_deg"] + 4)
                for r2 in np.arange(max(0.25, coarse["reel_out_m_s"] - 0.75), coarse["reel_out_m_s"] + 0.76, 0.25)]
        step3 = list(pool.map(half_cycle, jobs, chunksize=8))
        out += [{"stage": 3, **r} for r in step3]
    final = best(step2 + step3)
    print(f"choice: beta1 = {final['beta1_deg']} deg, reel-in {final['reel_in_m_s']:g} m/s, beta2 = "
          f"{final['beta2_deg']} deg, reel-out {final['reel_out_m_s']:g} m/s: half-cycle average power "
          f"{final['P_W']:.4g} W (thesis metric {final['P_thesis_W']:.4g} W), duration {final['duration_s']:.4g} s, "
          f"min tension {final['Tmin_N']:.4g} N")
    unconstrained = max((r for r in step2 + step3 if r["completed"]), key=lambda r: r["P_W"])
    print(f"without the tension constraint the same grid peaks at {unconstrained['P_W']:.4g} W "
          f"(beta1 = {unconstrained['beta1_deg']}, beta2 = {unconstrained['beta2_deg']}, "
          f"reel-out {unconstrained['reel_out_m_s']:g} m/s, min tension {unconstrained['Tmin_N']:.4g} N)")
    path = Path(__file__).with_suffix(".csv")
    keys = sorted({k for r in out for k in r}, key=lambda k: (k != "stage", k))
    with path.open("w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=keys)
        w.writeheader()
        w.writerows(out)
    print(f"{len(out)} points in {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
