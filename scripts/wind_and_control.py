"""The README's figures for the operating range: alpha-tracking against fixed beta, power curves and annual
energy of the RRS (idealised and realistic), and the turbulence robustness table.

    python scripts/wind_and_control.py [--budget N] [--seeds N] [--workers N]

Every number it prints comes from a run of this code; the README quotes them with this command.
"""

from __future__ import annotations

import argparse
import time

import tetherwing as tw
from tetherwing.analysis.robustness import robustness
from tetherwing.optimize.power_curve import power_curve
from tetherwing.power_curve import Weibull, annual_energy

TRACKING = {"bridle_law": "alpha-tracking", "alpha1_deg": 10.0, "alpha2_deg": 8.0}
FACTORS = {"reel_speed1_m_s": None, "reel_speed2_m_s": None, "reel_speed5_m_s": None,
           "reeling_factor1": -1.2, "reeling_factor2": 0.5, "reeling_factor5": -20.0}  # the thesis's 10 m/s speeds


def _power(scenario):
    r = tw.run(scenario, record=False)
    return r.average_power(), r


def tracking_table(budget, workers):
    rrs = tw.load_preset("rrs")
    rows = []
    p_fixed, _ = _power(rrs)
    p_track, _ = _power(rrs.with_updates(TRACKING))
    rows.append(("thesis parameters (beta 65/96 deg; alpha 10/8 deg)", p_fixed, p_track))
    fixed = tw.optimize(rrs, {"beta1_deg": (50.0, 90.0), "beta2_deg": (85.0, 105.0)}, budget=budget, seed=0,
                        workers=workers, polish=True)
    track = tw.optimize(rrs.with_updates(TRACKING), {"alpha1_deg": (0.0, 16.0), "alpha2_deg": (2.0, 14.0)},
                        budget=budget, seed=0, workers=workers, polish=True)
    rows.append((f"optimised (DE {budget} + polish): beta {fixed.parameters}; alpha {track.parameters}",
                 fixed.value, track.value))
    real = tw.load_preset("rrs-realistic-tuned")
    p_real, _ = _power(real)
    e_real = tw.run(real, record=False).average_power("electrical")
    track_real = tw.optimize(real.with_updates({"bridle_law": "alpha-tracking", "alpha1_deg": 10.0,
                                                "alpha2_deg": 8.0}),
                             {"alpha1_deg": (-5.0, 16.0), "alpha2_deg": (-5.0, 16.0)}, budget=budget, seed=0,
                             workers=workers, polish=True, objective="average_power_electrical_W")
    rows.append((f"rrs-realistic-tuned (electrical; its 0.1 s, 90 deg/s actuator): preset beta; alpha optimised "
                 f"{track_real.parameters} ({'feasible' if track_real.feasible else 'NO feasible point'})",
                 e_real, track_real.value if track_real.feasible else float("nan")))
    print("\n| RRS, 3 sets, 10 m/s | fixed beta [W] | alpha-tracking [W] | gain |")
    print("|---|---|---|---|")
    for what, a, b in rows:
        print(f"| {what} | {a:.6g} | {b:.6g} | {b / a:.3f} |")


def curve_table(budget, workers):
    speeds = [4.0, 6.0, 8.0, 10.0, 12.0, 14.0, 16.0]
    weibull = Weibull(2.0, 8.0)
    print("\n| scenario | controls optimised per speed | " + " | ".join(f"{v:g} m/s" for v in speeds)
          + " | AEP, Weibull k=2 c=8 [kWh] |")
    print("|---|---|" + "---|" * len(speeds) + "---|")
    cases = [
        ("rrs (thesis, absolute reel speeds)", tw.load_preset("rrs"), None),
        ("rrs with reeling factors", tw.load_preset("rrs").with_updates(FACTORS), None),
        ("rrs with reeling factors", tw.load_preset("rrs").with_updates(FACTORS),
         {"beta1_deg": (50.0, 90.0), "beta2_deg": (85.0, 105.0), "reeling_factor1": (-2.5, -0.2),
          "reeling_factor2": (0.1, 0.8)}),
        ("rrs, alpha-tracking, reeling factors", tw.load_preset("rrs").with_updates({**FACTORS, **TRACKING}),
         {"alpha1_deg": (0.0, 16.0), "alpha2_deg": (2.0, 14.0), "reeling_factor1": (-2.5, -0.2),
          "reeling_factor2": (0.1, 0.8)}),
    ]
    for name, sc, bounds in cases:
        t0 = time.perf_counter()
        curve = power_curve(sc, speeds, bounds=bounds, budget=budget, workers=workers)
        aep = annual_energy(curve.speeds_m_s, curve.power_W, weibull)
        cells = [f"{r['power_W']:.4g}" if r["feasible"] else f"- ({r['reason'].split(':')[0]})" for r in curve.rows]
        what = ", ".join(bounds) if bounds else "none"
        print(f"| {name} | {what} | " + " | ".join(cells) + f" | {aep.aep_Wh / 1e3:.5g} |"
              f" <!-- {time.perf_counter() - t0:.0f} s -->")


def realistic_curve(budget, workers):
    """The realistic RRS's electrical power curve: its tuned schedule as reeling factors, re-optimised per speed
    under the constraints it was tuned with."""
    base = tw.load_preset("rrs-realistic-tuned")
    v = base.get("wind.speed_m_s")
    factors = {}
    for k in (1, 2, 5):
        factors[f"reel_speed{k}_m_s"] = None
        factors[f"reeling_factor{k}"] = base.get(f"reel_speed{k}_m_s") / v
    sc = base.with_updates(factors)
    speeds = [4.0, 6.0, 8.0, 10.0, 12.0, 14.0, 16.0]
    cons = ["tension_max_N<=600", "length_min_m>=10", "length_max_m<=400"]
    print("\n| rrs-realistic-tuned, electrical | controls optimised per speed | "
          + " | ".join(f"{x:g} m/s" for x in speeds) + " | AEP [kWh] |")
    print("|---|---|" + "---|" * len(speeds) + "---|")
    for bounds in (None, {"beta1_deg": (0.0, 90.0), "beta2_deg": (40.0, 110.0), "reeling_factor1": (-1.0, -0.01),
                          "reeling_factor2": (0.01, 0.6)}):
        curve = power_curve(sc, speeds, bounds=bounds, budget=budget, workers=workers, constraints=cons,
                            objective="average_power_electrical_W")
        aep = annual_energy(curve.speeds_m_s, curve.power_W, Weibull(2.0, 8.0))
        cells = [f"{r['power_W']:.4g}" if r["feasible"] else f"- ({r['reason'].split(':')[0]})" for r in curve.rows]
        print(f"| reeling factors {factors} | {', '.join(bounds) if bounds else 'none'} | " + " | ".join(cells)
              + f" | {aep.aep_Wh / 1e3:.5g} |")


def robustness_table(seeds, workers):
    print("\n| scenario | steady [W] | I | seeds | completed | mean [W] | std [W] | p5 [W] | p95 [W] | mean/steady |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for name, sc in (("rrs", tw.load_preset("rrs")),
                     ("rrs, alpha-tracking", tw.load_preset("rrs").with_updates(TRACKING))):
        for ti in (0.05, 0.1):
            res = robustness(sc, turbulence_intensity=ti, seeds=seeds, workers=workers)
            s = res.summary
            print(f"| {name} | {res.steady_power_W:.6g} | {ti:g} | {s['seeds']} | {s['completed_fraction']:.3g} | "
                  f"{s['mean_W']:.5g} | {s['std_W']:.4g} | {s['p5_W']:.5g} | {s['p95_W']:.5g} | "
                  f"{s['mean_over_steady']:.4g} |")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--budget", type=int, default=120)
    ap.add_argument("--seeds", type=int, default=200)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--only", choices=("tracking", "curve", "realistic", "robustness"))
    a = ap.parse_args()
    if a.only in (None, "tracking"):
        tracking_table(a.budget, a.workers)
    if a.only in (None, "curve"):
        curve_table(a.budget, a.workers)
    if a.only in (None, "realistic"):
        realistic_curve(a.budget, a.workers)
    if a.only in (None, "robustness"):
        robustness_table(a.seeds, a.workers)


if __name__ == "__main__":
    main()
