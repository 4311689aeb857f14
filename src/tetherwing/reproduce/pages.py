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
