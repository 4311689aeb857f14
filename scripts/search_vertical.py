"""Search the schedule of the rrs-vertical preset: the thesis's RRS (Table 4.3's wing, tether and wind) in a vertical
plane with gravity and the IEC normal wind profile, strokes between a low and a high elevation.

A seeded random search (numpy PCG64, seed 0) over the stroke's ends and switch angles, the four bridle angles and
the four reel speeds (ranges below; retraction at the thesis's -200 m/s), one set of three cycles per sample on the
compiled engine, then a local refinement (Gaussian steps of 5 % of each range about the best so far); a sample
counts where it completes with the wing at least 30 m above the ground throughout; each better exact average power
is printed with its keys. Run: python scripts/search_vertical.py [samples] [refinements] (1500 and 600 by
default; about twenty minutes on one core).
"""

import sys

import numpy as np

import tetherwing as tw

RANGES = {  # [low, high] of each searched key
    "top": (45.0, 85.0), "bottom": (9.0, 25.0), "d1": (3.0, 15.0), "d2": (5.0, 25.0),
    "beta1_deg": (-80.0, -50.0), "beta2_deg": (-110.0, -80.0), "beta3_deg": (50.0, 80.0), "beta4_deg": (80.0, 110.0),
    "reel_speed1_m_s": (-12.0, -3.0), "reel_speed2_m_s": (2.0, 10.0), "reel_speed3_m_s": (-12.0, -3.0),
    "reel_speed4_m_s": (2.0, 10.0),
}
MIN_HEIGHT_M = 30.0


def scenario(x, sets=1):
    base = tw.load_preset("rrs-vertical")
    keys = {k: round(float(v), 1) for k, v in x.items() if k not in ("top", "bottom", "d1", "d2")}
    top, bottom = round(float(x["top"]), 1), round(float(x["bottom"]), 1)
    return base.with_updates({**keys, "sets": sets, "start.theta_deg": top, "theta_switch_deg": round(top - x["d1"], 1),
                              "theta_end_deg": bottom, "theta_switch2_deg": round(bottom + x["d2"], 1),
                              "theta_end2_deg": top})


def power(x):
    """The exact average power of one set [W], or None where the sample does not count."""
    try:
        res = tw.run(scenario(x), record=True)
    except tw.InputError:
        return None
    if not res.completed or res.average_power_W is None:
        return None
    ts = res.timeseries
    if np.min(ts["length_m"] * np.sin(ts["theta_rad"])) < MIN_HEIGHT_M:
        return None
    return res.average_power_W


def main(samples=1500, refinements=600):
    rng = np.random.default_rng(0)
    best = (-np.inf, None)
    for k in range(samples + refinements):
        if k < samples or best[1] is None:
            x = {key: rng.uniform(lo, hi) for key, (lo, hi) in RANGES.items()}
        else:
            x = {key: float(np.clip(best[1][key] + rng.normal(0.0, 0.05 * (hi - lo)), lo, hi))
                 for key, (lo, hi) in RANGES.items()}
        p = power(x)
        if p is not None and p > best[0]:
            best = (p, x)
            print(f"{k}: {p:.1f} W", {key: round(float(v), 1) for key, v in x.items()}, flush=True)
    return best


if __name__ == "__main__":
    main(*(int(a) for a in sys.argv[1:3]))
