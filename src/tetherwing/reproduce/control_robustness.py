"""The alpha-tracking controller behind an actuator and in turbulence, measured (docs/control.md).

``compute`` runs the two parts that ``scripts/control_robustness.py`` stores in
``tetherwing/data/control_robustness.json``; ``tracking_row`` and ``seed_row`` are the single runs a
test repeats; ``section`` writes the page's tables from the artifact.
"""

from __future__ import annotations

import math
from collections import Counter

from ..scenario import load_preset

# the RRS holding alpha 10/8 deg (the README's tracking case), mirrored on the return stroke
ALPHA = {"schedule.bridle_law": "alpha-tracking", "schedule.alpha1_deg": 10.0, "schedule.alpha2_deg": 8.0}
ACTUATOR = {"actuator.time_constant_s": 0.1, "actuator.max_rate_deg_s": 90.0}
TRACKING_CASES = (
    ("no actuator (the law exact)", {}),
    ("0.1 s, 90 deg/s actuator", ACTUATOR),
    ("0.1 s, 90 deg/s actuator, lead 0.01 s", {**ACTUATOR, "actuator.lead_time_constant_s": 0.01}),
)
# one set: behind the actuator the cycles reel in more than out, so the set ends by length balance
TRACKING_BASE = {**ALPHA, "sets": 1, "schedule.retraction_end": "balance"}
ENDS = ("length", "balance")
INTENSITIES = (0.05, 0.1)
# the stored optima of the ideal RRS (ocp_results.json) replayed: open loop (beta), holding each piece's alpha,
# and in the tracking mode (ocp.replay.TRACKING_MODE: alpha held, pieces ending on their stroke, the length fed
# back on the reel speed) over one period and over ten
REPLAY_MODES = ("beta", "alpha-tracking", "tracking")
REPLAY_RUNS = (("beta", 1), ("alpha-tracking", 1), ("tracking", 1), ("tracking", 10))
# the realistic sized RRS's optimum (behind its actuator and winch; alpha-tracking behind the actuator lags)
REALISTIC_RUNS = (("beta", 1), ("tracking", 1), ("tracking", 10))
REPLAYS = (("rrs-free", REPLAY_RUNS), ("rrs-slack", REPLAY_RUNS), ("rrs-realistic", REALISTIC_RUNS))


def tracking_row(updates):
    """One steady run of the tracking case with ``updates``: completion, power, the tracking error."""
    from ..simulation import run_scenario
    res = run_scenario(load_preset("rrs").with_updates({**TRACKING_BASE, **updates}))
    tr = res.alpha_tracking or {}
    return {"completed": res.completed, "failure": None if res.failure is None else res.failure.reason,
            "average_power_W": res.average_power_W, "steps": res.solver["steps"],
            **{k: tr.get(k) for k in ("error_max_deg", "error_floor_deg", "error_rms_deg", "settle_max_s",
                                      "within_fraction", "unsettled_phases", "phases")}}


RATE_SAMPLE_S = 1e-3  # [s] the exact law's run sampled this finely for the rate its bridle turns at


def rate_demand():
    """What the law's exact run asks of a bridle actuator: per tracked phase, the largest rate of the commanded
    bridle angle [deg s⁻¹], and against the actuator's rate limit (``ACTUATOR``) the time above it [s] and the
    deficit [deg] (``control.tracking.rate_deficit``: half of it is a floor under any rate-limited bridle's
    largest error on this trajectory)."""
    import numpy as np

    from ..control.bridle import AlphaTrackingBridle
    from ..control.tracking import rate_deficit
    from ..simulation import run_scenario
    scenario = load_preset("rrs").with_updates(TRACKING_BASE)
    res = run_scenario(scenario, sample_dt=RATE_SAMPLE_S)
    ts = res.timeseries
    limit = math.radians(ACTUATOR["actuator.max_rate_deg_s"])
    rows = []
    for i, ph in enumerate(scenario.build().schedule.phases):
        if not isinstance(ph.bridle, AlphaTrackingBridle):
            continue
        m = np.asarray(ts["phase"]) == i
        rate, deficit, above = rate_deficit(np.asarray(ts["t_s"])[m], np.asarray(ts["beta_command_rad"])[m], limit)
        rows.append({"phase": i, "name": ph.name, "rate_max_deg_s": math.degrees(rate),
                     "deficit_deg": math.degrees(deficit), "above_s": above})
    return {"sample_dt_s": RATE_SAMPLE_S, "rate_limit_deg_s": ACTUATOR["actuator.max_rate_deg_s"], "phases": rows}


def turbulent_scenario(end):
    return load_preset("rrs").with_updates({**ALPHA, "schedule.retraction_end": end})


def seed_row(end, intensity, seed):
    """One turbulent run (completed, average power [W] or None, failure reason or None)."""
    from ..simulation import run_scenario
    sc = turbulent_scenario(end).with_updates({"wind.model": "turbulence", "wind.turbulence_intensity": intensity,
                                               "wind.seed": seed})
    res = run_scenario(sc, record=False)
    return {"completed": res.completed, "average_power_W": res.average_power_W if res.completed else None,
            "failure": None if res.failure is None else res.failure.reason}


def replay_scenario_of(case, mode, periods=1):
    """The replay of a stored optimum (``ocp_results.json``'s ``case``) in ``mode`` (``REPLAY_MODES``: the bridle
    as written, or the tracking mode) over ``periods`` periods."""
    from ..ocp.replay import replay_scenario, tracking_mode
    from .pages import artifact
    data = artifact("ocp_results.json")["cases"][case]
    replay = replay_scenario(load_preset(data["scenario"]["name"]), data)
    updates = tracking_mode(replay) if mode == "tracking" else {"schedule.bridle": mode}
    return replay.with_updates({**updates, "schedule.periods": periods})


def _summary(r):
    f = r.frame
    reasons = Counter(x for x in f["failure_reason"].fillna("").astype(str) if x)
    power = [None if not c or not math.isfinite(p) else float(p)
             for c, p in zip(f["completed"].astype(bool), f[r.objective].astype(float))]
    summary = {k: (None if isinstance(v, float) and not math.isfinite(v) else v) for k, v in r.summary.items()}
    return {"steady_W": r.steady_power_W, **summary, "failures": dict(sorted(reasons.items())),
            "seed_power_W": power}


def compute(seeds=200, workers=2, log=print):
    from ..analysis.robustness import robustness
    out = {"tracking": [], "turbulence": [], "replay": [], "seeds": seeds}
    for label, updates in TRACKING_CASES:
        row = tracking_row(updates)
        log(f"tracking {label}: {row}")
        out["tracking"].append({"case": label, "updates": updates, **row})
    out["rate_demand"] = rate_demand()
    for end in ENDS:
        for intensity in INTENSITIES:
            r = robustness(turbulent_scenario(end), turbulence_intensity=intensity, seeds=seeds, workers=workers)
            row = {"retraction_end": end, "turbulence_intensity": intensity, **_summary(r)}
            log(f"turbulence {end} I={intensity}: {r.summary} {row['failures']}")
            out["turbulence"].append(row)
    out["replay"] = replay_rows(REPLAYS, seeds, workers, log)
    return out


def replay_rows(cases, seeds, workers, log=print):
    """The replayed optima in turbulence: one row per (case, mode, periods, intensity) of ``cases``, a tuple of
    (case, its runs (mode, periods))."""
    from ..analysis.robustness import robustness
    rows = []
    for case, runs in cases:
        for mode, periods in runs:
            for intensity in INTENSITIES:
                r = robustness(replay_scenario_of(case, mode, periods), turbulence_intensity=intensity, seeds=seeds,
                               workers=workers)
                row = {"case": case, "mode": mode, "periods": periods, "turbulence_intensity": intensity,
                       **_summary(r)}
                log(f"replay {case} {mode} x{periods} I={intensity}: {r.summary} {row['failures']}")
                rows.append(row)
    return rows


def _w(x):
    return "–" if x is None else f"{x:.4g} W"


def _failures(row):
    return ", ".join(f"{n} {k}" for k, n in row["failures"].items()) or "none"


def _header(*columns):
    return ["| " + " | ".join(columns) + " |", "|" + " --- |" * len(columns)]


def rate_text(d):
    """The sentence on the rate the exact law asks of the actuator (``rate_demand``'s figures)."""
    short = [r for r in d["phases"] if r["deficit_deg"] > 0.0]
    rates = [r["rate_max_deg_s"] for r in d["phases"]]
    text = (f"Between the switches too: on the law's exact run (the first row, sampled every "
            f"{d['sample_dt_s'] * 1e3:g} ms), the commanded bridle angle turns at up to {max(rates):.3g}°/s. ")
    if not short:
        return text + f"That is within the actuator's {d['rate_limit_deg_s']:g}°/s in every tracked phase."
    deficits = [r["deficit_deg"] for r in short]
    above = [r["above_s"] for r in short]
    which = " (the reel-in strokes)" if all("reel-in" in r["name"] for r in short) else ""
    return text + (f"In {len(short)} of its {len(d['phases'])} tracked phases{which} that is faster "
                   f"than the actuator's {d['rate_limit_deg_s']:g}°/s for {min(above):.2g}-{max(above):.2g} s, a "
                   f"deficit of {min(deficits):.2g}-{max(deficits):.2g}° (`control.tracking.rate_deficit`). A bridle "
                   "held to that rate that flies this trajectory errs there by at least half the deficit, whatever "
                   f"its law: {min(deficits) / 2:.2g}° or more, so on it the 1° target is out of reach away from the "
                   "switches as well (a law that lags flies another trajectory, whose command differs).")


def section(data):
    """The page's text: the tracking table and the turbulence table, from the artifact."""
    lines = _header("`rrs`, α-tracking 10°/8°, 1 set", "completed", "power", "largest error",
                    "floor at the switches", "RMS error", "settled within 1° after", "time within 1°", "steps")
    for r in data["tracking"]:
        floor = r.get("error_floor_deg")
        lines.append(f"| {r['case']} | {'yes' if r['completed'] else r['failure']} | {_w(r['average_power_W'])} | "
                     f"{r['error_max_deg']:.3g}° | {'–' if floor is None else f'{floor:.3g}°'} | "
                     f"{r['error_rms_deg']:.3g}° | {r['settle_max_s']:.3g} s | {100 * r['within_fraction']:.3g} % | "
                     f"{r['steps']} |")
    if data.get("rate_demand"):
        lines += ["", rate_text(data["rate_demand"])]
    lines += ["", *_header("`rrs`, α-tracking 10°/8°", "retraction end", "I", "seeds", "completed", "mean", "std",
                           "p5", "p95", "failures")]
    for r in data["turbulence"]:
        lines.append(f"| steady {_w(r['steady_W'])} | {r['retraction_end']} | {r['turbulence_intensity']:g} | "
                     f"{r['seeds']} | {100 * r['completed_fraction']:.3g} % | {_w(r['mean_W'])} | {_w(r['std_W'])} | "
                     f"{_w(r['p5_W'])} | {_w(r['p95_W'])} | {_failures(r)} |")
    if data.get("replay"):
        lines += ["", *_header("replayed optimum (`optimal-control --replay`)", "mode", "periods", "I", "seeds",
                               "completed", "mean", "steady", "failures")]
        for r in data["replay"]:
            lines.append(f"| {r['case']} | {r['mode']} | {r['periods']} | {r['turbulence_intensity']:g} | {r['seeds']} | "
                         f"{100 * r['completed_fraction']:.3g} % | {_w(r['mean_W'])} | {_w(r['steady_W'])} | "
                         f"{_failures(r)} |")
    return "\n".join(lines)
