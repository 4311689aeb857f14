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
    """The pages that may hold generated regions: the README and the docs' Markdown pages."""
    root = Path(root)
    return [root / "README.md"] + sorted((root / "docs").glob("*.md"))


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


@block("ocp-replay")
def ocp_replay_table():
    """Each stored optimum replayed by both engines on the scenario's linear polar (ocp.replay): its first period's
    power against the optimum's, and its drift after that period."""
    from ..ocp.replay import replay_scenario, run_replay
    from ..scenario import load_preset

    lines = ["| case | optimum | replay, compiled engine | replay, scipy engine | replay / optimum | pieces (phases) "
             "a period | drift after one period: time, θ̇, length |",
             "| --- | --- | --- | --- | --- | --- | --- |"]
    for key, case in _ocp_results()["cases"].items():
        replay = replay_scenario(load_preset(case["scenario"]["name"]), case)
        a, b = (run_replay(replay, case, engine=e) for e in ("compiled", "scipy"))
        fmt = lambda f: (f"did not complete its period ({f['failure']})" if f["power_W"] is None  # noqa: E731
                         else f"{f['power_W']:.5g} W")
        ratio = "–" if a["ratio"] is None else f"{a['ratio']:.4f}" + (
            "" if b["ratio"] is None else f" ({b['ratio']:.4f})")
        drift = "–" if a["drift_time_s"] is None else (f"{a['drift_time_s']:+.3g} s, {a['drift_theta_dot_rad_s']:+.2g} "
                                                      f"rad/s, {a['drift_length_m']:+.3g} m")
        lines.append(f"| {key} | {case['average_power_W']:.5g} W | {fmt(a)} | {fmt(b)} | {ratio} | {a['pieces']} "
                     f"({a['phases']}) | {drift} |")
    return "\n".join(lines)
