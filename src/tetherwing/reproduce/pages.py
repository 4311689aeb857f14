"""Numbers in the README and the documentation pages, generated: every figure a page quotes comes from a block here.

A page marks a generated region

    <!-- generated: NAME -->
    ...the block's Markdown, written by scripts/update_pages.py...
    <!-- /generated -->

and ``BLOCKS[NAME]`` is the function that writes it from the code (running presets, reading the artifacts that
the slow scripts commit, such as the tuned presets). ``scripts/update_pages.py`` rewrites every region;
``tests/test_pages.py`` recomputes every block and fails where a page and its block disagree. A block that
would take minutes reads an artifact instead (a preset, a CSV that a script writes), and names that script.
"""

from __future__ import annotations

import math
import re
from pathlib import Path

REGION = re.compile(r"(<!-- generated: (?P<name>[a-z0-9-]+) -->\n)(?P<body>.*?)(<!-- /generated -->)", re.S)
BLOCKS = {}


def block(name):
    """Register a function () -> Markdown as the generated region ``name``."""
    def register(fn):
        if name in BLOCKS:
            raise ValueError(f"generated block {name!r} is registered twice")
        BLOCKS[name] = fn
        return fn
    return register


def regions(text):
    """[(name, body)] of the generated regions of a page's text."""
    return [(m["name"], m["body"]) for m in REGION.finditer(text)]


def render(text, outputs):
    """``text`` with each generated region's body replaced by ``outputs[name]`` (regions not in it kept)."""
    def sub(m):
        name = m["name"]
        if name not in outputs:
            return m.group(0)
        body = outputs[name].rstrip("\n") + "\n"
        return m.group(1) + body + m.group(4)
    return REGION.sub(sub, text)


def pages(root):
    """The pages that may hold generated regions: the README and the docs' Markdown pages (the site's too)."""
    root = Path(root)
    return [root / "README.md"] + sorted((root / "docs").glob("*.md")) + sorted((root / "docs" / "site").glob("*.md"))


# -- the blocks -------------------------------------------------------------------------------------------------

def _w(x):
    return "does not complete" if x is None else f"{x:.4g} W"


@block("sizing")
def sizing_table():
    """The realistic presets' sizing (models.sizing) and what each makes against its upper bound."""
    from ..scenario import load_preset
    from ..simulation import run_scenario

    lines = ["| preset | tether length | rated force | tether | drum inertia at the tether | Coulomb friction | "
             "result (electrical, whole run) | upper bound (electrical) | fraction |",
             "| --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    for name in ("rrs-realistic", "rrs-realistic-tuned", "clrs-tuned-realistic", "clrs-tuned-realistic-tuned"):
        sc = load_preset(name)
        system = sc.build().system
        w = system.winch
        res = run_scenario(sc, record=False)
        b = res.upper_bound
        verdict = _w(res.run_average_power("electrical")) if res.completed else \
            f"does not complete ({res.failure.reason.replace('_', ' ')} in {res.failure.phase_name})"
        fraction = res.bound_fraction()
        lines.append(f"| `{name}` | {sc.get('tether.initial_length_m'):.4g} m | {w.force_limit_N:.4g} N | "
                     f"{1e3 * system.tether.diameter_m:.3g} mm | {w.drum_mass_kg:.3g} kg | {w.coulomb_friction_N:.3g} N "
                     f"| {verdict} | {_w(b.electrical_W)} at {b.length_m:.4g} m | "
                     f"{'-' if fraction is None else f'{100 * fraction:.3g} %'} |")
    return "\n".join(lines)


@block("tether-drag-models")
def tether_drag_models():
    """The lumped quarter rule against the distributed drag along the realistic presets' trajectories."""
    from .tether_drag import comparison, markdown

    return markdown([comparison(name) for name in ("rrs-realistic-tuned", "clrs-tuned-realistic-tuned")])


def _budget(base, realistic):
    from . import budget as bud

    return bud.markdown(bud.budget(base, realistic))


@block("budget-rrs")
def budget_rrs():
    """What each idealisation is worth on the thesis's RRS (reproduce.budget)."""
    return _budget("rrs", "rrs-realistic")


@block("budget-clrs")
def budget_clrs():
    """What each idealisation is worth on the tuned CLRS (reproduce.budget)."""
    return _budget("clrs-tuned", "clrs-tuned-realistic")


# the presets table: what each is and where its numbers come from (text), with the published value (the thesis's)
PRESET_ROWS = (
    ("boom-fixed", "rigid boom, β = 52°, k_gen = 4800 N m s", "Tables 2.1, 2.2", "5.8 W"),
    ("boom-variable", "rigid boom, torque-max β, k_gen = 4700 N m s", "Tables 2.1, 2.2", "7.6–7.7 W"),
    ("half-cycle", "tethered, l = 5 m, V∞ = 5 m/s", "Table 3.1; β1, β2 and the rates from "
     "`scripts/search_half_cycle.py`", "5.29 W"),
    ("clrs", "tethered, constant length then reel-out", "Tables 4.1, 4.2", "530 W"),
    ("clrs-tuned", "`clrs` with β2 = 94° (not 96°)", "the nearest completing local maximum (`tetherwing reproduce`)",
     "530 W"),
    ("rrs", "tethered, reel-in then reel-out", "Tables 4.3, 4.4", "1.05 kW"),
    ("rrs-realistic", "`rrs`'s schedule with every effect beyond the thesis on, the system sized by rule at 200 m",
     "`scripts/size_realistic.py` (docs/realistic.md, \"Sizing\")", "–"),
    ("clrs-tuned-realistic", "`clrs-tuned`'s schedule with every effect on, sized as `rrs-realistic`",
     "`scripts/size_realistic.py`", "–"),
    ("rrs-realistic-tuned", "`rrs-realistic` with its tether length and control re-optimised for electrical power",
     "`scripts/size_realistic.py --tune`", "–"),
    ("clrs-tuned-realistic-tuned", "`clrs-tuned-realistic`, tether length and control re-optimised",
     "`scripts/size_realistic.py --tune`", "–"),
    ("rrs-vertical", "`rrs`'s system in a vertical plane: gravity, the ground, the IEC wind profile",
     "Table 4.3; the schedule from `scripts/search_vertical.py`", "–"),
)


@block("presets")
def presets_table():
    """Every preset's average power of its last complete cycle or set, by both metrics, and its Loyd ratio; for the
    realistic ones the electrical power of the whole run and the fraction of the upper bound."""
    from ..scenario import load_preset
    from ..simulation import run_scenario

    lines = ["| preset | system | numbers from | thesis | accurate | thesis metric | Loyd ratio |",
             "| --- | --- | --- | --- | --- | --- | --- |"]
    for name, what, source, published in PRESET_ROWS:
        res = run_scenario(load_preset(name), record=False)
        if res.last_complete_segment() is None:
            f = res.failure
            lines.append(f"| `{name}` | {what} | {source} | {published} | does not complete: "
                         f"{f.reason.replace('_', ' ')}{'/' + f.stall if f.stall else ''} in {f.phase_name} | – | – |")
            continue
        accurate = _w(res.average_power("accurate"))
        if res.winch is not None:
            fraction = res.bound_fraction()
            accurate += (f" (electrical {_w(res.average_power('electrical'))}; whole run "
                         f"{_w(res.run_average_power('electrical'))}, {100 * fraction:.3g} % of its upper bound)")
        if not res.completed:
            f = res.failure
            accurate += f"; then {f.reason.replace('_', ' ')} in {f.phase_name}"
        lines.append(f"| `{name}` | {what} | {source} | {published} | {accurate} | {_w(res.average_power('thesis'))} | "
                     f"{res.loyd_ratio():.3g} |")
    return "\n".join(lines)


@block("added-mass")
def added_mass_table():
    """The added mass of the thesis's wing in air and in water, and what it changes (behind a 0.05 s actuator)."""
    from ..physics.added_mass import added_mass
    from ..scenario import load_preset
    from ..simulation import run_scenario

    water = {"wind.density_kg_m3": 1000.0, "wind.speed_m_s": 1.5, "actuator.time_constant_s": 0.05}
    lines = ["| case | m_a | without added mass | with it | change |", "| --- | --- | --- | --- | --- |"]
    for label, preset, updates, what in (
            ("half cycle in water at 1.5 m/s, reel-in phase's energy", "half-cycle", water, "phase"),
            ("fixed-β boom in water at 1.5 m/s, average power", "boom-fixed", water, "power"),
            ("RRS in air, average power", "rrs", {"actuator.time_constant_s": 0.05, "sets": 1}, "power")):
        sc = load_preset(preset).with_updates(updates)
        wing = sc.build().system.wing
        m_a = added_mass(sc.get("wind.density_kg_m3"), wing.chord_m, wing.span_m)
        values = []
        for on in (False, True):
            res = run_scenario(sc.with_updates({"wing.added_mass": on}), record=False)
            values.append(res.phases[0].energy_J if what == "phase" else res.average_power("accurate"))
        unit = "J" if what == "phase" else "W"
        change = "-" if None in values else f"{100 * (values[1] / values[0] - 1):+.3g} %"
        fmt = lambda v: "does not complete" if v is None else f"{v:.6g} {unit}"
        lines.append(f"| {label} | {m_a:.3g} kg | {fmt(values[0])} | {fmt(values[1])} | {change} |")
    return "\n".join(lines)


DATA = Path(__file__).resolve().parents[1] / "data"


def artifact(name):
    """A JSON artifact of ``tetherwing/data/`` that a slow script wrote (the script is named in the file)."""
    import json

    return json.loads((DATA / name).read_text(encoding="utf-8"))


@block("operating-range")
def operating_range_section():
    """The RRS across wind speeds, controls and turbulence, from ``scripts/wind_and_control.py``'s artifact."""
    from .operating_range import markdown

    return markdown(artifact("operating_range.json"))


@block("control-robustness")
def control_robustness_section():
    """alpha-tracking behind an actuator and in turbulence, from ``scripts/control_robustness.py``'s artifact."""
    from .control_robustness import section

    data = artifact("control_robustness.json")
    return (f"Measured with `{data['command']}` ({data['date']}; compiled engine, preset tolerances); the script "
            "writes `tetherwing/data/control_robustness.json`, which these tables are generated from, and "
            "`tests/test_control_robustness.py` runs a sample of its rows again.\n\n" + section(data))


def _id_ranges(ids):
    """The report's item ids as the README names them: tables, figures by chapter, other items."""
    tables = [i[len("table-"):] for i in ids if i.startswith("table-")]
    figures = [i[len("fig-"):] for i in ids if i.startswith("fig-")]
    other = [i for i in ids if not i.startswith(("table-", "fig-"))]
    return (f"Tables {', '.join(tables)}; Figs. {', '.join(figures)}; and {', '.join(f'`{o}`' for o in other)}")


@block("reproduce-report")
def reproduce_report():
    """The report's items and times (``scripts/reproduce_facts.py``'s artifact) and its headline table (computed
    from the presets, as ``tetherwing reproduce`` computes it)."""
    from .analysis import headline
    from .render import HEADLINE, _md_table

    facts = artifact("reproduce_report.json")
    full, quick = facts["full"], facts["quick"]
    same = full["items"] == quick["items"]
    lines = [f"The report has {len(full['items'])} items ({'the same' if same else len(quick['items'])} with "
             f"`--quick`, whose scans are coarser): {_id_ranges(full['items'])}. On {facts['date']} "
             f"({facts['machine']}; `{facts['command']}`, which writes `tetherwing/data/reproduce_report.json`) the "
             f"full report took {full['elapsed_s']:.0f} s and `--quick` {quick['elapsed_s']:.0f} s, the engine "
             f"compiled beforehand, at a load average of {max(full['load_average']):.1f} and "
             f"{max(quick['load_average']):.1f} (the machine is shared). Its headline table, computed from the presets "
             "as the report computes it:", "",
             _md_table(HEADLINE, headline(None)), "", _findings()]
    return "\n".join(lines)


def _findings():
    """The report's findings in one paragraph, each number computed as the report computes it."""
    import numpy as np

    from ..control import ThetaReaches
    from ..scenario import load_preset
    from .common import fmt_w, phase_scan, run, state

    rrs, tuned = run("rrs"), run("clrs-tuned")
    n3500 = run("rrs", thesis_samples=3500).average_power("thesis")
    b9 = phase_scan(load_preset("clrs").build().system, state(-55.0, 0.0, 200.0), [54.0], [-2.0],
                    ThetaReaches(np.radians(-45.0))).iloc[0]
    close = 100 * abs(tuned.average_power("thesis") / 530.0 - 1)
    return (f"Findings the report quantifies: the RRS's published 1.05 kW is an artefact of the trapezoidal rule on "
            f"a coarse fixed grid (the same metric gives {fmt_w(rrs.average_power('thesis'))} at the code's N = 7000 "
            f"and {fmt_w(n3500)} at N = 3500; the exact energy gives {fmt_w(rrs.average_power_W)} whatever the grid); "
            f"the published CLRS stalls, two degrees of β2 away from a completing maximum whose thesis-metric power "
            f"({fmt_w(tuned.average_power('thesis'))}) is within {close:.1f} % of the published 530 W; Fig. 2.9's "
            f"torque scale fits a 5 m arm, not the 100 m boom; and the per-phase searches of Appendix B agree with "
            f"ours where the thesis gives initial conditions (B.9: 54° at −2 m/s uses "
            f"{b9.average_power_W:.1f} W for {b9.time_s:.2f} s; the thesis: −18 W for about 3 s).")


def _exp(x):
    """A power of ten as 1e-7 (not 1e-07)."""
    import math

    k = round(math.log10(x))
    return f"1e{k}" if math.isclose(x, 10.0 ** k, rel_tol=1e-9) else f"{x:g}"


def _e(x, digits=1):
    """A small number as 7e-10, 1.2e-7 (no zero-padded exponent)."""
    import re

    return re.sub(r"e([+-])0*(\d)", r"e\1\2", format(x, f".{digits - 1}e"))


def _ms(seconds):
    return f"{seconds * 1e3:.3g} ms" if seconds < 1 else f"{seconds:.3g} s"


def _int(n):
    return f"{n:,}".replace(",", " ")


BENCH_LABELS = {"rrs": "`rrs` (3 sets)", "rrs-realistic-tuned": "`rrs-realistic-tuned`", "clrs": "`clrs`",
                "boom-fixed": "`boom-fixed` (4 cycles)"}


@block("bench")
def bench_tables():
    """The speed table, the ratios, start-up and sweep rates, and issue 22's targets, from
    ``scripts/bench_pages.py``'s artifact (``tetherwing.bench.run_bench``)."""
    b = artifact("bench.json")
    rows = b["timings"]
    lines = [f"Measured with `{b['command']}` ({b['date']}, {b['machine']}, load average "
             f"{max(b['load_average']):.1f}, one process; writes "
             "`tetherwing/data/bench.json`; `tests/test_bench_figures.py` runs every compiled case again at its "
             f"tolerance and checks its steps and evaluations): each engine at the loosest tolerance within "
             f"|ΔP/P| ≤ {_exp(b['accuracy'])} of scipy at rtol 1e-12; wall time per simulation as the median, with the "
             "range over its repeats.", "",
             "| case | engine | pair | rtol | wall per simulation | range (repeats) | RHS evaluations | steps |",
             "| --- | --- | --- | --- | --- | --- | --- | --- |"]
    for t in rows:
        lines.append(f"| {BENCH_LABELS.get(t['case'], t['case'])} | {t['engine']} | {t.get('method', 'DOP853')} | "
                     f"{_exp(t['rtol'])} | "
                     f"{_ms(t['wall_s'])} | {_ms(t['wall_min_s'])}-{_ms(t['wall_max_s'])} ({t['repeats']}) | "
                     f"{_int(t['rhs_evaluations'])} | {_int(t['steps'])} |")
    r = b["ratios"]
    cases = [c for c in BENCH_LABELS if c in r]
    text = ("scipy DOP853/compiled (its faster pair) at matched accuracy: "
            + ", ".join(f"{r[c]['matched']:.0f}x ({c}, {r[c].get('method', 'DOP853')})" for c in cases)
            + "; against scipy DOP853 at rtol 1e-6: " + ", ".join(f"{r[c]['vs_scipy_rtol_1e-6']:.0f}x" for c in cases)
            + ".")
    rt = r.get("realistic_over_thesis")
    if rt:
        text += (f" `rrs-realistic-tuned` (every effect on) costs {rt['wall']:.2f}x `rrs` ({rt['rhs_evaluations']:.2g} "
                 "times the evaluations).")
    s = b["startup"]
    warm = s["warm"]["process_s"]
    text += (f" A new process with the cache filled runs from its launch to its first `rrs` result and its exit in "
             f"{warm['min']:.2f}-{warm['median']:.2f}-{warm['max']:.2f} s (min-median-max of {warm['runs']})")
    if "cold" in s:
        text += f"; with an empty cache in {s['cold']['process_s']['median']:.1f} s"
    sw = b["sweep"]
    text += (f". A sweep of `rrs` (3 sets, preset tolerance) runs {sw['steady_per_s']:.0f} simulations per second on "
             f"{sw['workers']} running workers, {sw['per_s']:.0f} per second for a {sw['points']}-point `sweep` call "
             "with process start-up")
    th = sw.get("threads")
    if th:
        text += (f"; on {sw['workers']} threads of one process (`--executor threads`: the compiled run releases the "
                 f"GIL) {th['steady_per_s']:.0f} per second running and {th['per_s']:.0f} per second for the whole call")
    text += ". Absolute times vary between runs on a shared virtual machine; ratios in one run are what compares."
    lines += ["", text, "", "Against the targets of issue 22, all in the run above (the reason of each miss is "
              "measured in it too):", "", "| target | measured | | why |", "| --- | --- | --- | --- |"]
    compiled = {}  # each case's faster pair
    for t in rows:
        if t["engine"] == "compiled" and (t["case"] not in compiled or t["wall_s"] < compiled[t["case"]]["wall_s"]):
            compiled[t["case"]] = t

    def row(target, measured, shown, goal, why, better_low=True):
        ok = measured <= goal if better_low else measured >= goal
        factor = measured / goal if better_low else goal / measured
        return f"| {target} | {shown} | {verdict(ok, factor)} | {'' if ok else why} |"

    checks = []
    c = compiled.get("rrs")
    if c:
        w = c["wall_s"]
        checks.append(row("`rrs` (3 sets) ≤ 2 ms per simulation", w, f"{_ms(w)} ({c.get('method', 'DOP853')})", 2e-3,
                          f"{_int(c['rhs_evaluations'])} right-hand-side evaluations at "
                          f"{w / c['rhs_evaluations'] * 1e9:.0f} ns each, step and event work included"))
    if "rrs" in r:
        x = r["rrs"]["vs_scipy_rtol_1e-6"]
        checks.append(row("≥ 400x scipy DOP853 at rtol 1e-6", x, f"{x:.0f}x", 400.0,
                          "the compiled run's time above; scipy's is "
                          f"{_ms(r['rrs']['scipy_rtol_1e-6_wall_s'])}", better_low=False))
    tm = {k: v for k, v in b.get("tension_max", {}).items() if v is not None}
    if tm:
        worst = max(tm, key=lambda k: tm[k]["error"])
        e = tm[worst]
        tenth = max(v["error_rtol_tenth"] for v in tm.values())
        more = e.get("error_more_samples")
        samples = "" if more is None else f"; five times the tension samples a step leave {worst} at {more:.2g}"
        checks.append(row(f"tension maximum of every preset within 1e-9 of the tight reference ({len(tm)} with a "
                          "tension)", e["error"], f"{e['error']:.2g} ({worst})", 1e-9,
                          f"the trajectory at the presets' rtol {_exp(e['rtol'])}: at a tenth of it every preset is "
                          f"within {tenth:.2g}{samples}"))
    pp = sw.get("python_per_point_s")
    # a sweep point runs at the preset's tolerance (the table's rrs row is at the matched one)
    per_sim = sw.get("simulation_per_point_s", c["wall_s"] if c else 0.0) + (pp or 0.0)
    bound = (f"a point's simulation{' and Python' if pp is not None else ''} ({_ms(per_sim)}) bound "
             f"{sw['workers']} workers at {sw['workers'] / per_sim:.0f} per second; the rest is the pool's task traffic "
             "(not timed apart)")

    def best(key):  # the faster local executor's figure, naming both
        if not th:
            return sw[key], f"{sw[key]:.0f} per second"
        fast, slow = (("threads", th[key]), ("processes", sw[key]))[::1 if th[key] >= sw[key] else -1]
        return fast[1], f"{fast[1]:.0f} per second on {fast[0]} ({slow[0]}: {slow[1]:.0f})"

    checks.append(row("sweeps ≥ 1000 per second running", *best("steady_per_s"), 1000.0, bound, better_low=False))
    checks.append(row(f"≥ 600 per second for {sw['points']} points, start-up included", *best("per_s"), 600.0,
                      "as above, and the pool's start (not timed apart; threads start none)", better_low=False))
    if pp is not None:
        alone, stages = sw.get("python_per_point_alone_s"), sw.get("python_stages_s") or {}
        spent = "; ".join(f"{label} {_ms(t)}" for label, t in stages.items())
        checks.append(row("Python per sweep point ≤ 0.2 ms", pp, _ms(pp) + (
                          f" (one by one: {_ms(alone)}, {alone / pp:.2f}x)" if alone else ""), 2e-4,
                          (f"{spent}; " if spent else "") + "each point's scenario, plan and result are still built "
                          "in Python (the varied values are not written into a plan's arrays)"))
    h = s.get("help")
    if h:
        checks.append(row("`tetherwing --help` ≤ 0.25 s", h["process_s"]["median"], f"{h['process_s']['median']:.2f} s",
                          0.25, "the interpreter's start and the command table"))
    command = s.get("command")
    if command:  # the command the target names, then a script's first result
        med = command["process_s"]["median"]
        checks.append(row("warm `tetherwing run rrs` ≤ 0.8 s", med, f"{med:.2f} s", 0.8,
                          "launch to exit, the report printed; it ends without the interpreter's teardown"))
    checks.append(row("warm first result of `rrs` ≤ 0.8 s" + (" (a script's `tw.run`)" if command else ""),
                      warm["median"], f"{warm['median']:.2f} s", 0.8,
                      f"measured to the process's exit, teardown included; the result itself comes "
                      f"{s['warm']['in_process_s']['median']:.2f} s after the interpreter started (numpy, numba, "
                      "loading the cached engine and the run)"))
    if "cold" in s:
        cold = s["cold"]["process_s"]["median"]
        checks.append(row("cold start ≤ 20 s (the thesis path)", cold, f"{cold:.1f} s", 20.0,
                          f"numba compiling the engine: {cold - warm['median']:.0f} s more than the warm start"))
    checks += ["", power_curve_timing()]
    return "\n".join(lines + checks)


def verdict(ok, factor):
    """A target's verdict: "met", or "missed" by the factor (three digits for a near miss, never "missed 1x")."""
    if ok:
        return "met"
    return f"missed {factor:.{2 if factor >= 1.1 else 3}g}x"


def power_curve_timing():
    """The line on issue 22's fixed power-curve command, timed before and after (``scripts/bench_power_curve.py``'s
    artifact): the speed-up, pair by pair, and where the time of the faster version goes."""
    p = artifact("power_curve_timing.json")
    s, m, ph = p["speedup"], p["median_s"], p["phases"]
    goal = 3.0
    said = verdict(s["median"] >= goal, goal / s["median"])
    return (f"The fixed `power-curve` command (`{p['timed']}`, ≥ 3x faster than before issue 22), timed apart from "
            f"the run above with `{p['command']}` ({p['date']}, {p['cpus']} CPUs; {p['before']} against {p['after']}, "
            f"in turn, each run a new process from launch to exit): {m['before']:.2f} s against {m['after']:.2f} s, "
            f"{s['median']:.2f}x (pair by pair {s['min']:.2f}-{s['max']:.2f}x), {said}. Of one more run of "
            f"{ph['total_s']:.2f} s in a process already started, the search at each speed (differential evolution on the workers) takes "
            f"{ph['search_s']:.2f} s, the Nelder-Mead polish, one evaluation at a time, {ph['polish_s']:.2f} s, the "
            f"table, the scenarios and the figure {ph['outputs_s']:.2f} s, and the rest (the command's set-up, the "
            f"workers' start, the runs at the optima) {ph['rest_s']:.2f} s: the polish and the outputs, "
            f"{100 * (ph['polish_s'] + ph['outputs_s']) / ph['total_s']:.0f} % of it, run in one process whatever the "
            "workers.")


MULTIPLIER_ZERO = 1e-7  # a Floquet multiplier below this is shown as ~0: the finite differences' resolution


@block("periodic-orbits")
def periodic_orbits():
    """``tw.analyze`` of the presets with a periodic orbit: the table of README "Periodic orbits"."""
    import math

    from ..analysis import analyze

    lines = ["| preset | verdict | fixed point | period | power on the orbit | multipliers | observed contraction | "
             "settled after |", "| --- | --- | --- | --- | --- | --- | --- | --- |"]
    for name in ("boom-fixed", "boom-variable", "clrs-tuned", "rrs"):
        o = analyze(name).to_dict()
        point = []
        for coord, x in zip(o["coordinates"], o["fixed_point"]):
            point.append(f"θ = {math.degrees(x):.2f}°".replace("-", "−") if coord == "theta_rad"
                         else f"θ̇ = {x:.4g} rad/s")
        mult = ", ".join("~0" if m["abs"] < MULTIPLIER_ZERO else f"{m['abs']:.2g}" for m in o["multipliers"])
        unit = "cycles" if o["coordinates"] == ["theta_dot_rad_s"] else "sets"
        lines.append(f"| `{name}` | {o['verdict']} | {', '.join(point)} | {o['period_s']:.2f} s | "
                     f"{o['average_power_W']:.4g} W | {mult} | {o['contraction_observed']:.2g} | "
                     f"{o['steady_state_segments']} {unit} |")
    return "\n".join(lines)


@block("rrs-retraction")
def rrs_retraction():
    """Why the RRS's two metrics differ: its last retraction, by both metrics (README "Presets")."""
    from ..engines import build_plan
    from ..scenario import load_preset
    from ..simulation import run_scenario

    sc = load_preset("rrs")
    res = run_scenario(sc, record=False)
    p = res.phases[-1]
    built = sc.build()
    run = build_plan(built.system, built.schedule, built.initial, built.solver).run
    # Appendix A's output times in a phase: linspace(t_phase_start, t_final, N)
    interval = (run.thesis_t_final - p.t_start_s) / (run.thesis_samples - 1)
    m = lambda x, f: format(x, f).replace("-", "−")
    return (f"The gap between the two RRS metrics is the retraction: at its start the tether pushes (down to "
            f"T = {m(p.tension_min_N, '.0f')} N, for {1e3 * p.negative_tension_s:.0f} ms), and the thesis's "
            f"trapezoidal rule, whose first output interval in that phase is {interval:.2f} s long, counts that "
            f"instant as {m(p.energy_thesis_J / 1e3, '+.1f')} kJ per set where the exact integral is "
            f"{m(p.energy_J / 1e3, '.1f')} kJ (the last set's {p.name}, `tetherwing run rrs`).")


OPT_LABELS = {"boom-fixed": "rigid boom, β and k_gen", "clrs": "CLRS, β1, β2, θ_switch, reel-out",
              "rrs": "RRS, β1, β2, reel-in, reel-out, θ_switch",
              "clrs-free": "CLRS + retraction, θ_end, cycles per set, constrained",
              "rrs-free": "RRS + retraction, θ_end, cycles per set, constrained"}


def _opt_parameters(rec):
    names = {"beta_deg": "β = {:.1f}°", "generator_constant_N_m_s": "k_gen = {:.0f} N m s", "beta1_deg": "β1 = {:.1f}°",
             "beta2_deg": "β2 = {:.1f}°", "theta_switch_deg": "θ_switch = {:.1f}°",
             "reel_speed1_m_s": "reel-in {:.1f} m/s", "reel_speed2_m_s": "reel-out {:.2f} m/s",
             "reel_speed5_m_s": "retraction {:.1f} m/s", "beta5_deg": "β5 = {:.1f}°", "theta_end_deg": "θ_end = {:.1f}°",
             "cycles_per_set": "{:.0f} cycles per set"}
    out = []
    for key, value in rec["parameters"].items():
        leaf = key.split(".")[-1]
        lo, hi = rec["bounds"][leaf]
        v = abs(value) if leaf == "reel_speed1_m_s" else value
        text = names.get(leaf, leaf + " = {:.4g}").format(v).replace("-", "−").replace("reel−in", "reel-in") \
            .replace("reel−out", "reel-out")
        if min(abs(value - lo), abs(value - hi)) <= 1e-3 * (hi - lo):
            text += " (the bound)"
        out.append(text)
    return ", ".join(out)


@block("thesis-optimisations")
def thesis_optimisations():
    """The documented optimisation runs (``scripts/optimize_thesis_systems.py``'s artifact)."""
    a = artifact("thesis_optimisations.json")
    lines = [f"Documented runs (`{a['command']}`: DE, budget {a['budget']} + polish, seed {a['seed']}, "
             f"{a['workers']} workers, {a['elapsed_s']:.0f} s in all on {a['date']} at a load average of "
             f"{max(a['load_average']):.1f}; it writes `tetherwing/data/thesis_optimisations.json`, and "
             "`tests/test_thesis_optimisations.py` runs each optimum again), first over what the thesis tuned, then "
             "with more freedom under physically sensible constraints (the tether never pushes, |l̇| ≤ 40 m/s, "
             "100 m ≤ l ≤ 400 m); the return strokes follow the deploy strokes:", "",
             "| system | thesis | at the thesis's parameters | optimum | parameters | Loyd ratio |",
             "| --- | --- | --- | --- | --- | --- |"]
    for rec in a["cases"]:
        at = "–" if rec["case"].endswith("-free") else _w(rec["at_thesis_W"])
        best = _w(rec["optimum_W"]) if rec["feasible"] else "no feasible point"
        lines.append(f"| {OPT_LABELS[rec['case']]} | {rec['thesis']} | {at} | {best} | {_opt_parameters(rec)} | "
                     f"{rec['loyd_ratio']:.3g} |")
    return "\n".join(lines)


@block("accuracy")
def accuracy_sample():
    """The engines' errors over random scenarios (``scripts/accuracy_sample.py --out``'s artifact)."""
    import numpy as np

    a = artifact("accuracy_sample.json")
    kinds = {"rrs": "RRS", "boom-fixed": "boom"}
    done = {k: [c for c in a["cases"] if c["kind"] == k and c["errors"] is not None] for k in kinds}
    total = {k: sum(c["kind"] == k for c in a["cases"]) for k in kinds}
    lines = [f"Measured with `{a['command']}` ({a['date']}; writes `tetherwing/data/accuracy_sample.json`, and "
             "`tests/test_accuracy_sample.py` runs a sample of its cases again): of the "
             f"{total['rrs']} RRS-type scenarios {len(done['rrs'])} complete in the reference, of the "
             f"{total['boom-fixed']} rigid-boom scenarios {len(done['boom-fixed'])}; every set's or cycle's power at "
             f"the default tolerance (rtol = atol = {a['tolerance']['rtol']:g}) against scipy DOP853 at "
             f"{a['reference']['rtol']:g}:", "",
             "| engine | RRS: median, 90 %, max of \\|ΔP/P\\| | boom: median, 90 %, max of \\|ΔP/P\\| |",
             "| --- | --- | --- |"]
    for engine, label in (("compiled", "`compiled`"), ("scipy", "`scipy`"),
                          ("reference_across_kinks", "reference integrated across the kinks (scipy at 1e-13, "
                                                     "not split)")):
        cells = []
        for k in kinds:
            e = np.array([np.inf if c["errors"][engine] is None else c["errors"][engine] for c in done[k]])
            cells.append(f"{_e(np.median(e), 2)}, {_e(np.quantile(e, 0.9), 2)}, {_e(np.max(e), 2)}")
        lines.append(f"| {label} | {cells[0]} | {cells[1]} |")
    return "\n".join(lines)


#: the scenario of issue 9: a polar node crossed and recrossed inside one step (tests/test_engines.py)
RECROSSING = {"beta1_deg": 74.072, "beta2_deg": 93.819, "beta3_deg": None, "beta4_deg": None,
              "reel_speed1_m_s": -20.708, "reel_speed2_m_s": 5.173, "reel_speed3_m_s": None, "reel_speed4_m_s": None,
              "theta_switch_deg": -47.552, "theta_end_deg": 53.207, "initial_length_m": 239.755,
              "start.theta_deg": -53.207}


@block("smooth-pieces")
def smooth_pieces():
    """What splitting at the polar's kinks gains on the RRS, and the example of issue 9, both computed."""
    from ..scenario import load_preset
    from ..simulation import run_scenario

    ref_tol, tol = {"rtol": 1e-13, "atol": 1e-13}, {"rtol": 1e-10, "atol": 1e-10}
    sc = load_preset("rrs").with_updates({"sets": 1})
    ref = run_scenario(sc.with_updates(ref_tol), engine="scipy", record=False).average_power_W
    runs = {s: run_scenario(sc.with_updates({**tol, "split_kinks": s}), engine="scipy", record=False)
            for s in (True, False)}
    err = {s: abs(r.average_power_W / ref - 1) for s, r in runs.items()}
    n = {s: r.solver["rhs_evaluations"] for s, r in runs.items()}
    x = load_preset("rrs").with_updates(RECROSSING)
    fast = run_scenario(x.with_updates(tol), record=False).segments[2].average_power_accurate_W
    refs = [run_scenario(x.with_updates({**ref_tol, "split_kinks": s}), engine="scipy",
                         record=False).segments[2].average_power_accurate_W for s in (True, False)]
    agree = abs(refs[0] / refs[1] - 1)
    return (f"On the RRS (1 set, scipy engine against rtol 1e-13) splitting gives |ΔP/P| = {_e(err[True])} at rtol "
            f"1e-10 instead of {_e(err[False])}, with {n[False] / n[True]:.1f} times fewer right-hand-side "
            f"evaluations ({_int(n[True])} against {_int(n[False])}; `tests/test_accuracy.py` checks the gain). The "
            f"example of issue 9 (`tests/test_engines.py`, RRS with β1 = 74.072°, reel-in −20.708 m/s, ...), whose "
            f"set 3 gave 429.493796 W at every tolerance before the recrossing search, gives {fast:.10g} W at rtol "
            f"1e-10; the reference (scipy at 1e-13) {refs[0]:.10g} W split and {refs[1]:.10g} W not split "
            f"(|ΔP/P| = {_e(agree)} between them).")


@block("wind-coverage")
def wind_coverage():
    """What a run's ``wind`` says when its series is shorter than the run (docs/wind.md), from two runs."""
    import tempfile

    from ..scenario import load_preset
    from ..simulation import run_scenario

    rrs = load_preset("rrs")
    turbulent = run_scenario(rrs.with_updates({"wind.model": "turbulence", "wind.turbulence_intensity": 0.1,
                                               "wind.duration_s": 60.0}), record=False).wind
    with tempfile.TemporaryDirectory(prefix="tetherwing-pages-") as tmp:
        path = Path(tmp) / "w.csv"
        path.write_text("t_s,speed_m_s\n0,10\n60,11\n", encoding="utf-8")
        held = run_scenario(rrs.with_updates({"wind.model": "file", "wind.file": str(path)}), record=False).wind
    held = held.replace(str(path), "w.csv")
    return (f"For example, `rrs` in a 60 s turbulent series (I = 0.1): `wind` is \"{turbulent}\"; `rrs` in a wind "
            f"file `w.csv` of two rows, at 0 s and 60 s: \"{held}\".")


# -- optimal control: read from the artifact scripts/ocp_results.py writes (the solves take minutes; no CasADi here)

def _ocp_results():
    import json

    path = Path(__file__).resolve().parents[1] / "data" / "ocp_results.json"
    return json.loads(path.read_text(encoding="utf-8"))


def _ocp_bounds(b):
    parts = [f"\\|l'\\| ≤ {b['reel_speed_max_m_s']:g} m/s"]
    if b["reel_accel_max_m_s2"] is not None:
        parts.append(f"\\|l''\\| ≤ {b['reel_accel_max_m_s2']:.4g} m/s²")
    parts.append(f"{b['length_min_m']:.4g}–{b['length_max_m']:.4g} m")
    parts.append("T free" if b["tension_min_N"] is None else f"T ≥ {b['tension_min_N']:g} N")
    parts.append(f"\\|β̇\\| ≤ {math.degrees(b['beta_rate_max_rad_s']):.4g}°/s")
    return ", ".join(parts)


def _ocp_power(run):
    if run["power_W"] is None:
        return f"does not complete ({run['failure']})"
    text = f"{run['power_W']:.4g} W"
    if not run["completed"]:
        text += f" ({run['segments_completed']} of {run['segments']} sets, then {run['failure']})"
    return text


@block("ocp-results")
def ocp_results_table():
    """The optimum of each case of scripts/ocp_results.py against the scenario's schedule and the upper bound."""
    doc = _ocp_results()
    lines = ["| case | bounds | optimum | period | starts (converged, spread) | the scenario's schedule | optimum / "
             "schedule | upper bound | optimum / bound |",
             "| --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    for case in doc["cases"].values():
        place, spread = case["placing"], case["spread"]
        kind = place["objective"]
        own = place["schedules"][0]
        ratio = f"{place['ratio_to_schedule']:.3g}" if place["ratio_to_schedule"] else "–"
        b = place["upper_bound"]
        if b is not None:
            bound = f"{b['electrical_W' if kind == 'electrical' else 'mechanical_W']:.4g} W at {b['length_m']:.4g} m"
            fraction = f"{100 * b['fraction']:.3g} %"
        else:
            bound = f"{place['crosswind_bound_W']:.4g} W (ideal crosswind), Loyd {place['loyd_limit_W']:.4g} W"
            fraction = f"{100 * place['optimum_W'] / place['crosswind_bound_W']:.3g} %"
        rel = 100 * spread["relative"]
        spread_text = "< 0.01 %" if rel < 0.01 else f"{rel:.2g} %"
        lines.append(f"| `{case['case']['command']}` | {_ocp_bounds(case['bounds'])} | {case['average_power_W']:.4g} W "
                     f"{kind} | {case['period_s']:.3g} s | {spread['converged']} of {len(case['starts'])}, "
                     f"{spread_text} below the best | {_ocp_power(own)} | {ratio} | {bound} | {fraction} |")
    return "\n".join(lines)


@block("ocp-schedules")
def ocp_schedules_table():
    """Every schedule scripts/ocp_results.py ran beside each optimum: as given and under the optimum's bounds, what
    it makes and which bounds it leaves."""
    doc = _ocp_results()
    lines = ["| case | schedule | power | × the optimum | held to | outside the optimum's bounds |",
             "| --- | --- | --- | --- | --- | --- |"]
    for key, case in doc["cases"].items():
        p = case["average_power_W"]
        for run in case["placing"]["schedules"]:
            ratio = f"{run['power_W'] / p:.3g}" if run["power_W"] is not None else "–"
            held = ", ".join(run["applied"]) or ("nothing more (its winch and tether hold them)" if run["bounded"]
                                                 else "nothing: as given")
            outside = "; ".join(run["outside"]) or "within them"
            lines.append(f"| {key} | {run['label']} | {_ocp_power(run)} | {ratio} | "
                         f"{held.replace('|', chr(92) + '|')} | {outside.replace('|', chr(92) + '|')} |")
    return "\n".join(lines)


@block("ocp-polar-deviation")
def ocp_polar_deviation():
    """How far the optimal control's smooth polar is from the simulator's linear Table B.1 (ocp.polars)."""
    from ..ocp.polars import SmoothPolar
    from ..ocp.settings import DEFAULT_ALPHA_MAX_DEG
    from ..scenario import load_preset

    wing = load_preset("rrs").build().system.wing
    spline = SmoothPolar(wing.polar, math.radians(DEFAULT_ALPHA_MAX_DEG))
    dev = spline.deviation(wing.aspect_ratio, wing.span_efficiency, wing.lift_factor)
    return "\n".join([
        "| over \\|α\\| ≤ " + f"{DEFAULT_ALPHA_MAX_DEG:g}° | largest \\|Δc_l\\| | largest \\|Δc_d\\| | peak C_L³/C_D², table | "
        "peak C_L³/C_D², spline | ratio |",
        "| --- | --- | --- | --- | --- | --- |",
        f"| {spline.kind}, `{wing.polar.name}` | {dev.cl_max:.3g} at {dev.cl_at_deg:.4g}° | {dev.cd_max:.3g} at "
        f"{dev.cd_at_deg:.4g}° | {dev.merit_linear:.5g} at {dev.merit_linear_at_deg:.4g}° | {dev.merit_smooth:.5g} at "
        f"{dev.merit_smooth_at_deg:.4g}° | {dev.merit_ratio:.5f} |"])


GAIN_CASES = ("rrs-realistic", "rrs-realistic-tuned-lengths")  # replays behind a winch's speed loop
GAINS_PER_S = (0.1, 0.3, 0.5, 1.0)


@block("replay-length-gain")
def replay_length_gain():
    """The tracking mode's replay in one steady period behind a winch, at each gain of its length feedback: the
    replay's power over the optimum's (ocp.replay.tracking_mode chooses the first gain)."""
    from ..ocp.replay import replay_scenario, run_replay, tracking_mode
    from ..scenario import load_preset

    lines = ["| case | winch speed loop τ_w | " + " | ".join(f"k = {g:g} s⁻¹" for g in GAINS_PER_S) + " |",
             "| --- | --- |" + " --- |" * len(GAINS_PER_S)]
    for key in GAIN_CASES:
        case = _ocp_results()["cases"][key]
        replay = replay_scenario(load_preset(case["scenario"]["name"]), case)
        modes = tracking_mode(replay)
        cells = []
        for g in GAINS_PER_S:
            fig = run_replay(replay.with_updates({**modes, "schedule.length_gain_per_s": g}), case)
            cells.append("did not complete" if fig["ratio"] is None else f"{fig['ratio']:.3f}")
        lines.append(f"| {key} | {replay.get('winch.speed_time_constant_s'):g} s | " + " | ".join(cells) + " |")
    return "\n".join(lines)


@block("ocp-replay")
def ocp_replay_table():
    """Each stored optimum replayed by both engines on the scenario's linear polar (ocp.replay): its first period's
    power against the optimum's, and its drift after that period; and the same in the tracking mode."""
    from ..ocp.replay import replay_scenario, run_replay, tracking_mode
    from ..scenario import load_preset

    lines = ["| case | optimum | replay, compiled engine | replay, scipy engine | replay / optimum | pieces (phases) "
             "a period | drift after one period: time, θ̇, length | tracking mode (`--replay-mode tracking`) |",
             "| --- | --- | --- | --- | --- | --- | --- | --- |"]
    for key, case in _ocp_results()["cases"].items():
        replay = replay_scenario(load_preset(case["scenario"]["name"]), case)
        a, b = (run_replay(replay, case, engine=e) for e in ("compiled", "scipy"))
        fmt = lambda f: (f"did not complete its period ({f['failure']})" if f["power_W"] is None  # noqa: E731
                         else f"{f['power_W']:.5g} W")
        ratio = "–" if a["ratio"] is None else f"{a['ratio']:.4f}" + (
            "" if b["ratio"] is None else f" ({b['ratio']:.4f})")
        drift = "–" if a["drift_time_s"] is None else (f"{a['drift_time_s']:+.3g} s, {a['drift_theta_dot_rad_s']:+.2g} "
                                                      f"rad/s, {a['drift_length_m']:+.3g} m")
        modes = tracking_mode(replay)
        t = run_replay(replay.with_updates(modes), case)
        tracked = fmt(t) + ("" if t["ratio"] is None else f" = {t['ratio']:.4f}") + (
            f" ({modes['schedule.bridle']}, k = {modes['schedule.length_gain_per_s']:g} s⁻¹)")
        lines.append(f"| {key} | {case['average_power_W']:.5g} W | {fmt(a)} | {fmt(b)} | {ratio} | {a['pieces']} "
                     f"({a['phases']}) | {drift} | {tracked} |")
    return "\n".join(lines)
