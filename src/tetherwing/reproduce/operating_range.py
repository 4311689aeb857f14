"""The RRS away from the thesis's one operating point: the README's "Across the operating range".

``compute`` runs what the section reports (angle-of-attack tracking against fixed β, power curves and
annual energy of the idealised and the realistic RRS, the turbulence table); ``scripts/wind_and_control.py``
writes its result to ``tetherwing/data/operating_range.json`` (the optimisations take minutes), the page
blocks of ``reproduce.pages`` render that file, and ``tests/test_operating_range.py`` runs a sample of its
rows again (every unoptimised row, every stored optimum at its speed, two seeds of each turbulence row).

Two rules keep the figures honest:

- *Reeling factors everywhere.* A schedule "as reeling factors" is ``Scenario.with_reeling_factors()``:
  every reel speed it gives becomes f = l̇ / V∞, the return stroke's derived speeds follow, so the whole
  schedule scales with the wind (the model's similarity: power ∝ k³ at k times the wind).
- *An optimiser failure is never a result.* Every optimised speed is checked against the scenario as given
  and the optimum of every other speed, flown at this speed (a feasible point of the same box under the same constraints, and, under
  the similarity, the neighbour's power times (v/v')³): where one of them is better, the speed is optimised
  again from it (``restarted_from_m_s``); a row still below a point it was checked against is stored as an
  optimiser failure and printed as one, never as a power.
"""

from __future__ import annotations

import datetime
import math

SPEEDS_M_S = (4.0, 6.0, 8.0, 10.0, 12.0, 14.0, 16.0)
WEIBULL = (2.0, 8.0)  # k, c [m/s]
TRACKING = {"bridle_law": "alpha-tracking", "alpha1_deg": 10.0, "alpha2_deg": 8.0}
FIXED_BOUNDS = {"beta1_deg": (50.0, 90.0), "beta2_deg": (85.0, 105.0), "reeling_factor1": (-2.5, -0.2),
                "reeling_factor2": (0.1, 0.8)}
TRACK_BOUNDS = {"alpha1_deg": (0.0, 16.0), "alpha2_deg": (2.0, 14.0), "reeling_factor1": (-2.5, -0.2),
                "reeling_factor2": (0.1, 0.8)}
REAL_BOUNDS = {"beta1_deg": (0.0, 90.0), "beta2_deg": (40.0, 110.0), "reeling_factor1": (-1.0, -0.01),
               "reeling_factor2": (0.01, 0.6)}
REAL_CONSTRAINTS = ("tension_max_N<=600", "length_min_m>=10", "length_max_m<=400")
ELECTRICAL = "average_power_electrical_W"
TURBULENCE = (0.05, 0.1)
#: relative margin within which a checked point does not beat an optimum (the engine's tolerance is 1e-10)
MARGIN = 1e-6


def case_scenario(case):
    """The scenario of a curve case of the artifact (``case["id"]``), at the preset's own wind speed."""
    import tetherwing as tw

    cid = case["id"]
    if cid == "absolute":
        return tw.load_preset("rrs")
    if cid in ("factors", "factors-fixed"):
        return tw.load_preset("rrs").with_reeling_factors()
    if cid == "factors-tracking":
        return tw.load_preset("rrs").with_updates(TRACKING).with_reeling_factors()
    if cid in ("realistic", "realistic-opt"):
        return tw.load_preset("rrs-realistic-tuned").with_reeling_factors()
    raise KeyError(cid)


CURVES = (  # id, label, bounds, objective, constraints
    ("absolute", "absolute reel speeds (thesis)", None, None, ()),
    ("factors", "reeling factors", None, None, ()),
    ("factors-fixed", "reeling factors, fixed β", FIXED_BOUNDS, None, ()),
    ("factors-tracking", "reeling factors, α-tracking", TRACK_BOUNDS, None, ()),
)
REAL_CURVES = (
    ("realistic", "as tuned, reeling factors", None, ELECTRICAL, REAL_CONSTRAINTS),
    ("realistic-opt", "re-optimised per speed", REAL_BOUNDS, ELECTRICAL, REAL_CONSTRAINTS),
)


def _num(x):
    return None if x is None or (isinstance(x, float) and not math.isfinite(x)) else float(x)


def _row(r, keys):
    return {"wind_speed_m_s": r["wind_speed_m_s"], "feasible": bool(r["feasible"]), "reason": r["reason"],
            "power_W": _num(r["power_W"]), "controls": {k: r[k] for k in keys} if r["feasible"] and keys else None}


def _at(scenario, speed, controls):
    return scenario.with_updates({"wind.speed_m_s": speed, **(controls or {})})


def checked_power(scenario, speed, controls, objective=None, constraints=()):
    """The objective of ``scenario`` at ``speed`` with ``controls``, or None where that point is not feasible."""
    from ..errors import InputError
    from ..optimize.quantities import DEFAULT_OBJECTIVE, QUANTITIES, parse_constraint
    from ..simulation import run_scenario

    try:
        sc = _at(scenario, speed, controls)
    except InputError:
        return None  # a control outside this speed's accepted range is no point of it
    res = run_scenario(sc, record=False)
    value = QUANTITIES[objective or DEFAULT_OBJECTIVE][1](res, sc)
    if not res.completed or value is None:
        return None
    for c in constraints:
        c = parse_constraint(c)
        if not c.margin(QUANTITIES[c.name][1](res, sc)) >= 0:
            return None
    return float(value)


def beaten_by(rows, scenario, objective=None, constraints=()):
    """For each optimised row, the best known point flown at its speed: [(power, from_speed) or None].

    The points are the scenario as given (``from_speed`` None) and every other speed's optimum.

    A row is beaten when that point is feasible and better than the row's power by more than MARGIN
    (relative), or when the row is infeasible and the point feasible: an optimiser failure.
    """
    out = []
    for row in rows:
        best = None
        candidates = [(None, {})] + [(o["wind_speed_m_s"], o["controls"]) for o in rows
                                     if o is not row and o["feasible"]]
        for origin, controls in candidates:  # the scenario as given (None), then every other optimum
            p = checked_power(scenario, row["wind_speed_m_s"], controls, objective, constraints)
            if p is not None and (best is None or p > best[0]):
                best = (p, origin)
        if best is not None and row["feasible"] and best[0] <= row["power_W"] + MARGIN * abs(row["power_W"]):
            best = None
        out.append(best)
    return out


def curve(case_id, label, scenario, bounds, objective, constraints, budget, workers, log=print):
    """One power curve of the artifact: rows, the annual energy in the Weibull wind, the optimiser's checks."""
    import time

    from ..optimize.power_curve import power_curve
    from ..power_curve import Weibull, annual_energy

    t0 = time.perf_counter()
    kw = dict(bounds=bounds, budget=budget, workers=workers, constraints=constraints)
    if objective:
        kw["objective"] = objective
    pc = power_curve(scenario, SPEEDS_M_S, **kw)
    keys = pc.keys
    rows = [_row(r, keys) for r in pc.rows]
    if bounds:
        for _ in range(3):  # a restart can itself open a better point for a neighbour
            beats = beaten_by(rows, scenario, objective, constraints)
            if not any(beats):
                break
            for i, hit in enumerate(beats):
                if hit is None:
                    continue
                start = {} if hit[1] is None else next(r["controls"] for r in rows if r["wind_speed_m_s"] == hit[1])
                again = power_curve(scenario.with_updates(start), [rows[i]["wind_speed_m_s"]], **kw)
                new = _row(again.rows[0], keys)
                new["restarted_from_m_s"] = hit[1]
                where = "the scenario as given" if hit[1] is None else f"the {hit[1]:g} m/s optimum"
                log(f"operating range: {case_id} at {rows[i]['wind_speed_m_s']:g} m/s: "
                    f"{rows[i]['power_W']} W beaten by {where} ({hit[0]:.6g} W); restarted: "
                    f"{new['power_W']} W")
                rows[i] = new
        for row, hit in zip(rows, beaten_by(rows, scenario, objective, constraints)):
            if hit is not None:
                row["optimiser_failure"] = {"better_W": hit[0], "from_m_s": hit[1]}
    good = [r["power_W"] if r["feasible"] and "optimiser_failure" not in r else math.nan for r in rows]
    failed = any("optimiser_failure" in r for r in rows)
    aep = None if failed else annual_energy(list(SPEEDS_M_S), good, Weibull(*WEIBULL)).aep_Wh
    log(f"operating range: {case_id}: {time.perf_counter() - t0:.0f} s")
    return {"id": case_id, "label": label, "keys": keys, "bounds": bounds, "objective": pc.objective,
            "constraints": list(constraints), "rows": rows, "aep_Wh": aep}


def _alpha_range(frame, phase_name):
    a = frame.loc[frame["phase_name"].str.startswith(phase_name), "alpha_deg"]
    return [float(a.min()), float(a.max())]


def tracking(budget, workers):
    """Angle-of-attack tracking against fixed β at 10 m/s: as given, each optimised, and the realistic RRS."""
    import tetherwing as tw

    rrs = tw.load_preset("rrs")
    out = {}
    for key, sc in (("fixed", rrs), ("tracking", rrs.with_updates(TRACKING))):
        res = tw.run(sc)
        frame = res.to_pandas()
        out[key] = {"power_W": res.average_power(), "tension_N": [res.tension.min_N, res.tension.max_N],
                    "alpha1_deg": _alpha_range(frame, "phase 1"), "alpha2_deg": _alpha_range(frame, "phase 2")}
    for key, sc, bounds in (("fixed_opt", rrs, {"beta1_deg": (50.0, 90.0), "beta2_deg": (85.0, 105.0)}),
                            ("tracking_opt", rrs.with_updates(TRACKING),
                             {"alpha1_deg": (0.0, 16.0), "alpha2_deg": (2.0, 14.0)})):
        opt = tw.optimize(sc, bounds, budget=budget, seed=0, workers=workers, polish=True)
        out[key] = {"feasible": opt.feasible, "power_W": opt.value if opt.feasible else None,
                    "parameters": opt.parameters, "bounds": bounds}
    real = tw.load_preset("rrs-realistic-tuned")
    res = tw.run(real, record=False)
    out["realistic_fixed"] = {"power_W": res.average_power("electrical") if res.completed else None,
                              "completed": res.completed}
    tr = real.with_updates(TRACKING)
    res = tw.run(tr, record=False)
    out["realistic_tracking"] = {"completed": res.completed,
                                 "reason": None if res.completed else res.failure.reason,
                                 "power_W": res.average_power("electrical") if res.completed else None}
    bounds = {"alpha1_deg": (-5.0, 16.0), "alpha2_deg": (-5.0, 16.0)}
    opt = tw.optimize(tr, bounds, budget=budget, seed=0, workers=workers, polish=True, objective=ELECTRICAL)
    out["realistic_tracking_opt"] = {"feasible": opt.feasible, "power_W": opt.value if opt.feasible else None,
                                     "parameters": opt.parameters, "bounds": bounds}
    return out


def turbulence(seeds, workers):
    """The RRS with fixed β and with tracking in seeded IEC Kaimal winds against the steady wind."""
    import tetherwing as tw

    rows = []
    for key, label, sc in (("fixed", "fixed β", tw.load_preset("rrs")),
                           ("tracking", "α-tracking 10°/8°", tw.load_preset("rrs").with_updates(TRACKING))):
        for ti in TURBULENCE:
            res = tw.robustness(sc, turbulence_intensity=ti, seeds=seeds, workers=workers)
            s = res.summary
            rows.append({"id": key, "label": label, "turbulence_intensity": ti, "steady_W": res.steady_power_W,
                         **{k: _num(s[k]) if isinstance(s[k], float) else s[k] for k in
                            ("seeds", "completed_fraction", "mean_W", "std_W", "p5_W", "p95_W", "mean_over_steady")},
                         "failures": _failures(res), "seed_powers_W": seed_powers(res)})
    return rows


def seed_powers(res):
    """{seed: the objective [W], or None where that seed's run did not complete} of a Robustness."""
    frame = res.frame
    done = frame["completed"].astype(bool).to_numpy()
    return {str(int(seed)): (_num(float(p)) if ok else None)
            for seed, p, ok in zip(frame["wind.seed"], frame[res.objective], done)}


def _failures(res):
    frame = res.frame
    if "failure_reason" not in frame:
        return {}
    counts = frame.loc[~frame["completed"].astype(bool), "failure_reason"].value_counts()
    return {str(k): int(v) for k, v in counts.items()}


PARTS = ("tracking", "curves", "turbulence")


def compute(budget=300, seeds=200, workers=2, log=print, parts=PARTS, previous=None):
    """Everything the section reports, as the artifact's plain dict; ``parts`` recomputes some of it into
    ``previous`` (an artifact computed with the same budget and seeds)."""
    import tetherwing as tw

    out = dict(previous or {})
    if previous is not None and (previous.get("budget"), previous.get("seeds")) != (budget, seeds):
        raise ValueError("--only: the stored artifact was computed with another --budget or --seeds")
    out.update({"command": f"python scripts/wind_and_control.py --budget {budget} --seeds {seeds} "
                           f"--workers {workers}", "date": datetime.date.today().isoformat(),
                "version": tw.__version__, "budget": budget, "seeds": seeds, "speeds_m_s": list(SPEEDS_M_S),
                "weibull": list(WEIBULL)})
    if "tracking" in parts:
        log("operating range: tracking")
        out["tracking"] = tracking(budget, workers)
    if "curves" in parts:
        out["curves"] = [curve(cid, label, case_scenario({"id": cid}), b, obj, cons, budget, workers, log)
                         for cid, label, b, obj, cons in CURVES + REAL_CURVES]
    if "turbulence" in parts:
        log("operating range: turbulence")
        out["turbulence"] = turbulence(seeds, workers)
    return out


# -- rendering ------------------------------------------------------------------------------------------------

def _w(x, digits=4):
    if x is None:
        return "–"
    s = f"{x:.{digits}g}"
    if "e" in s:
        s = f"{x:.0f}"
    return s.replace("-", "−") + " W"


def _n(x, fmt=".0f"):
    """A number with a true minus sign."""
    return format(x, fmt).replace("-", "−")


def _cell(row):
    if "optimiser_failure" in row:
        return "optimiser failure"
    if not row["feasible"]:
        reason = row["reason"].split(":")[0]
        return {"stalled": "stalls", "time_limit": "time limit"}.get(reason, reason.replace("_", " "))
    return _w(row["power_W"])


def _kwh(aep_wh):
    return "–" if aep_wh is None else f"{aep_wh / 1e3:.4g} kWh"


def _controls(keys):
    names = {"beta1_deg": "β1", "beta2_deg": "β2", "alpha1_deg": "α1", "alpha2_deg": "α2",
             "reeling_factor1": "f1", "reeling_factor2": "f2"}
    return ", ".join(names.get(k.split(".")[-1], k) for k in keys) if keys else "none"


def _speeds(rows, ok=True):
    return [r["wind_speed_m_s"] for r in rows if (r["feasible"] and "optimiser_failure" not in r) == ok]


def _g(x):
    return f"{x:g}"


def markdown(data):
    """The section's text and tables from the artifact ``data`` (see ``compute``)."""
    t = data["tracking"]
    fx, tr, fo, to = t["fixed"], t["tracking"], t["fixed_opt"], t["tracking_opt"]
    curves = {c["id"]: c for c in data["curves"]}
    budget = data["budget"]
    lines = [f"Measured with `{data['command']}` ({data['date']}; compiled engine, preset tolerances); the "
             "script writes `tetherwing/data/operating_range.json`, which this text is generated from "
             "(`python scripts/update_pages.py --only operating-range`), and `tests/test_operating_range.py` runs "
             "a sample of its rows again.", ""]
    gain = tr["power_W"] / fx["power_W"] - 1
    opt_line = ""
    if fo["feasible"] and to["feasible"]:
        moved = max(abs(fo["power_W"] / fx["power_W"] - 1), abs(to["power_W"] / tr["power_W"] - 1))
        opt_line = (f"; optimising either control (differential evolution, {budget} evaluations and a Nelder-Mead "
                    f"polish) moves it by at most {100 * moved:.2g} %")
    rf, rt, ro = t["realistic_fixed"], t["realistic_tracking"], t["realistic_tracking_opt"]
    real = (f"tracking at α 10°/8° {'completes' if rt['completed'] else 'ends in ' + rt['reason'].replace('_', ' ')}"
            + (f" ({_w(rt['power_W'])} electrical)" if rt["completed"] else ""))
    if ro["feasible"]:
        p = ro["parameters"]
        real += (f"; with α optimised ({_g(round(p['schedule.alpha1_deg'], 1))}°, "
                 f"{_g(round(p['schedule.alpha2_deg'], 1))}°) it gives {_w(ro['power_W'])} electrical")
    else:
        real += "; no α in the box completes"
    real += f", against {_w(rf['power_W'])} with the preset's fixed β"
    lines += [f"**Angle-of-attack tracking against fixed β** (`rrs`, 3 sets, 10 m/s). The thesis's RRS holds "
              f"β1 = 65° and β2 = 96°; α then runs from {_n(fx['alpha1_deg'][1])}° to {_n(fx['alpha1_deg'][0])}° "
              f"in phase 1 and lies between {_n(fx['alpha2_deg'][0])}° and {_n(fx['alpha2_deg'][1])}° in phase 2. "
              f"Holding α instead (α1 = 10°, α2 = 8°, mirrored on the return stroke) changes the average power by "
              f"{_n(100 * gain, '+.0f')} %{opt_line}. The tension range is {_n(fx['tension_N'][0])} to "
              f"{_n(fx['tension_N'][1])} N with fixed β, {_n(tr['tension_N'][0])} to {_n(tr['tension_N'][1])} N "
              f"with tracking. In the realistic system (`rrs-realistic-tuned`: slack tether, winch, tether drag "
              f"and mass, a 0.1 s and 90 °/s actuator) {real}.",
              "", "| `rrs`, 10 m/s | fixed β | α-tracking | ratio |", "| --- | --- | --- | --- |",
              f"| thesis parameters (β 65°/96°; α 10°/8°) | {_w(fx['power_W'], 5)} | {_w(tr['power_W'], 5)} | "
              f"{tr['power_W'] / fx['power_W']:.3g} |"]
    if fo["feasible"] and to["feasible"]:
        pf, pt = fo["parameters"], to["parameters"]
        lines.append(f"| each optimised (β {pf['schedule.beta1_deg']:.1f}°/{pf['schedule.beta2_deg']:.1f}°; "
                     f"α {pt['schedule.alpha1_deg']:.1f}°/{pt['schedule.alpha2_deg']:.1f}°) | {_w(fo['power_W'], 5)} "
                     f"| {_w(to['power_W'], 5)} | {to['power_W'] / fo['power_W']:.3g} |")
    else:
        lines.append("| each optimised | " + " | ".join("no feasible point" if not o["feasible"] else
                                                          _w(o["power_W"], 5) for o in (fo, to)) + " | – |")
    speeds = data["speeds_m_s"]
    k, c = data["weibull"]
    ab, fa = curves["absolute"], curves["factors"]
    lines += ["", f"**Power curves and annual energy** (`power-curve` over the preset's 3 sets; annual energy in a "
              f"Weibull wind k = {_g(k)}, c = {_g(c)} m/s, the curve zero outside {_g(speeds[0])}-{_g(speeds[-1])} "
              "m/s and where no operation is feasible). As reeling factors the whole schedule is "
              "`Scenario.with_reeling_factors()` (`--reeling-factors`): each reel speed over the wind speed, the "
              "return stroke following the deploy stroke, so that the thesis's schedule scales with the wind "
              "(power ∝ V³). With absolute reel speeds it completes at "
              f"{', '.join(_g(v) for v in _speeds(ab['rows']))} m/s; as reeling factors at "
              f"{', '.join(_g(v) for v in _speeds(fa['rows']))} m/s. Re-optimised per speed (differential evolution "
              f"started from the neighbouring speed's optimum, {budget} evaluations and a polish per speed), each "
              "optimum checked against the scenario as given and every other speed's optimum flown at its speed, and "
              "optimised again from "
              "the better one where it was beaten (an optimum still below such a point would be printed as an "
              "optimiser failure, never as a power).", "",
              "| `rrs`, controls | optimised per speed | " + " | ".join(_g(v) for v in speeds) + " m/s | AEP |",
              "| --- | --- | " + "--- | " * len(speeds) + "--- |"]
    for cid in ("absolute", "factors", "factors-fixed", "factors-tracking"):
        cv = curves[cid]
        lines.append(f"| {cv['label']} | {_controls(cv['keys'])} | " + " | ".join(_cell(r) for r in cv["rows"])
                     + f" | {_kwh(cv['aep_Wh'])} |")
    re_, ro_ = curves["realistic"], curves["realistic-opt"]
    lines += ["", "The realistic system (`rrs-realistic-tuned`: slack tether, winch with its limits and efficiencies, "
              "tether drag and mass, actuator), electrical power of the last set under the constraints "
              f"{', '.join(f'`{x}`' for x in REAL_CONSTRAINTS)}, its schedule as reeling factors:", "",
              "| `rrs-realistic-tuned`, electrical | optimised per speed | " + " | ".join(_g(v) for v in speeds)
              + " m/s | AEP |", "| --- | --- | " + "--- | " * len(speeds) + "--- |"]
    for cv in (re_, ro_):
        lines.append(f"| {cv['label']} | {_controls(cv['keys'])} | " + " | ".join(_cell(r) for r in cv["rows"])
                     + f" | {_kwh(cv['aep_Wh'])} |")
    lines += ["", "\"unreachable\": a stroke end the motion cannot reach by construction at that speed; \"stalls\": "
              "a phase stalls (θ̇ reverses or the wing comes to rest); \"time limit\": a phase reached its maximum "
              "duration. Negative power is kept in the annual energy (the system consumes there).", "",
              f"**Turbulence** (`robustness`, IEC Kaimal, I = σ_u/V, seeds 0-{data['turbulence'][0]['seeds'] - 1}, "
              "the preset otherwise):", "",
              "| `rrs` | steady | I | seeds | completed | mean | std | p5 | p95 | mean / steady | failures |",
              "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    for r in data["turbulence"]:
        fails = ", ".join(f"{n} {k.replace('_', ' ')}" for k, n in sorted(r["failures"].items())) or "none"
        lines.append(f"| {r['label']} | {_w(r['steady_W'], 5)} | {r['turbulence_intensity']:.2f} | {r['seeds']} | "
                     f"{100 * r['completed_fraction']:.3g} % | {_w(r['mean_W'], 5)} | {_w(r['std_W'], 3)} | "
                     f"{_w(r['p5_W'], 5)} | {_w(r['p95_W'], 5)} | "
                     f"{'–' if r['mean_over_steady'] is None else format(r['mean_over_steady'], '.3f')} | {fails} |")
    lines += ["", _turbulence_text(data["turbulence"])]
    return "\n".join(lines)


def _turbulence_text(rows):
    fixed = [r for r in rows if r["id"] == "fixed"]
    track = [r for r in rows if r["id"] == "tracking"]
    pct = lambda rs: " and ".join(f"{100 * r['completed_fraction']:.3g} %" for r in rs)
    ints = " and ".join(f"{r['turbulence_intensity']:g}" for r in fixed)
    text = (f"At I = {ints} the fixed-β RRS completes in {pct(fixed)} of the seeds, the α-tracking one in "
            f"{pct(track)}. Where they complete, the fixed-β mean is "
            + " and ".join(f"{r['mean_over_steady']:.3f}" for r in fixed if r["mean_over_steady"] is not None)
            + " times its steady power, with a spread (1σ) of "
            + " and ".join(f"{100 * r['std_W'] / r['mean_W']:.2g} %" for r in fixed if r["mean_W"]) + " of the mean")
    pairs = [(f, t) for f, t in zip(fixed, track) if f["mean_W"] and t["mean_W"]]
    if pairs:
        text += ("; the α-tracking mean is " + " and ".join(f"{t['mean_W'] / f['mean_W']:.3g}" for f, t in pairs)
                 + " times the fixed-β one")
    text += "."
    reasons = {k for r in track for k in r["failures"]}
    if reasons == {"unreachable"}:
        text += (" Every α-tracking failure is `unreachable`: the retraction of a set (which reels in to the initial "
                 "length) would start from a tether already shorter than that length, its three cycles having reeled "
                 "in more than out. The schedule's end condition, not the law, is what fails: a retraction by length "
                 "balance (`schedule.retraction_end: balance`, docs/control.md) reels such a set back out, and its "
                 "seeds are measured there.")
    return text
