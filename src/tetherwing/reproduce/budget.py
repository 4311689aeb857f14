"""What each idealisation of the thesis is worth: its systems with each realistic effect on alone, then all.

The effects and their values are those of the ``*-realistic`` presets (their comments cite the
sources): a tether that cannot push, the tether's drag and its mass, the winch, the bridle actuator,
the added mass. The re-optimised rows come from ``scripts/size_realistic.py --tune``, which optimises
the control under every effect and ships the optimum as the ``*-realistic-tuned`` presets.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Optional

from ..scenario import load_preset, preset_names
from ..simulation import run_scenario
from .common import ENGINE, Item, fmt_w

SYSTEMS = (("rrs", "rrs-realistic"), ("clrs-tuned", "clrs-tuned-realistic"))


def effect_updates(realistic):
    """{label: scenario updates} turning on one effect of the ``realistic`` scenario at a time."""
    t = realistic.data["tether"]
    return {
        "tether cannot push (slack)": {"tether.slack": True},
        "tether drag": {"tether.diameter_m": t["diameter_m"], "tether.drag_coefficient": t["drag_coefficient"],
                        "tether.density_kg_m3": 0.0},
        "tether mass": {"tether.diameter_m": t["diameter_m"], "tether.drag_coefficient": 0.0,
                        "tether.density_kg_m3": t["density_kg_m3"]},
        "reel-speed switches as fast ramps (a lossless winch, 10 ms, 1000 m/s², no inertia)": {
            "winch.speed_time_constant_s": 0.01, "winch.max_acceleration_m_s2": 1000.0, "winch.inertia_kg_m2": 1e-6},
        "winch (inertia, limits, ramps, losses)": {f"winch.{k}": v for k, v in realistic.data["winch"].items()},
        "bridle actuator": {f"actuator.{k}": v for k, v in realistic.data["actuator"].items()},
        "added mass, behind the bridle actuator it needs": {
            "wing.added_mass": True, **{f"actuator.{k}": v for k, v in realistic.data["actuator"].items()}},
    }


@dataclass
class Row:
    label: str
    completed: bool
    mechanical_W: Optional[float]
    electrical_W: Optional[float]
    note: str

    def change(self, reference):
        """Change of the electrical power against ``reference`` [W]; None where either did not complete."""
        if self.electrical_W is None or reference is None:
            return None
        return self.electrical_W / reference - 1.0


def _row(label, scenario, note=""):
    res = run_scenario(scenario, engine=ENGINE, record=False)
    why = ""
    if not res.completed:
        f = res.failure
        done = sum(s.completed for s in res.segments)
        where = f"'{f.phase_name}'" + (f" of {res.segment_kind} {f.set or f.cycle}" if (f.set or f.cycle) else "")
        why = (f"does not complete: {f.reason.replace('_', ' ')} in {where}"
               + (f" (the power is that of the {done} complete {res.segment_kind}s)" if done else ""))
    return Row(label, res.completed, res.run_average_power("accurate"), res.run_average_power("electrical"),
               "; ".join(s for s in (why, note) if s))


def budget(base_name, realistic_name, updates=None):
    """Rows: the thesis's model, each effect alone, every effect (the realistic preset), and the re-optimised
    control under every effect where its preset exists."""
    updates = dict(updates or {})
    base = load_preset(base_name).with_updates(updates) if updates else load_preset(base_name)
    realistic = load_preset(realistic_name)
    rows = [_row("thesis model", base)]
    for label, upd in effect_updates(realistic).items():
        rows.append(_row(label, base.with_updates(upd)))
    every = realistic.with_updates(updates) if updates else realistic
    rows.append(_row("every effect", every))
    rows.append(_row("every effect but the tether's drag", every.with_updates({"tether.drag_coefficient": 0.0})))
    tuned = f"{realistic_name}-tuned"
    if tuned in preset_names():
        rows.append(_row("every effect, control re-optimised", load_preset(tuned),
                         note=f"preset {tuned} (scripts/size_realistic.py --tune)"))
    return rows


def markdown(rows):
    reference = rows[0].electrical_W
    lines = ["| model | average power over the sets, mechanical | electrical | change | note |",
             "| --- | --- | --- | --- | --- |"]
    for r in rows:
        change = r.change(reference)
        lines.append(f"| {r.label} | {fmt_w(r.mechanical_W) if r.mechanical_W is not None else '-'} | "
                     f"{fmt_w(r.electrical_W) if r.electrical_W is not None else '-'} | "
                     f"{'' if change is None else f'{100 * change:+.1f} %'} | {r.note} |")
    return "\n".join(lines)


def sections(ctx):
    """(heading, Markdown) of the budget of each system; the rows also go to ``budget-NAME.csv``."""
    import pandas as pd

    out = []
    for base, realistic in SYSTEMS:
        rows = budget(base, realistic)
        ctx.save_csv(pd.DataFrame([vars(r) for r in rows]), f"budget-{base}.csv")
        out.append((f"Beyond the thesis: what each idealisation is worth ({base})",
                    f"Each effect alone at the values of the {realistic} preset (its comments cite the sources), then "
                    "every effect together, then the control re-optimised under every effect; the change is in "
                    "electrical average power against the thesis's model (docs/realistic.md: the equations; data: "
                    f"budget-{base}.csv).\n\n" + markdown(rows)))
    return out


def items(ctx):
    """Time histories of the realistic systems: tension with the slack periods, reel speed and its command,
    mechanical and electrical power."""
    from .common import histories

    out = []
    for base, realistic in SYSTEMS:
        name = f"{realistic}-tuned" if f"{realistic}-tuned" in preset_names() else realistic
        res = run_scenario(load_preset(name), engine=ENGINE, record=True)
        figs = histories(ctx, res, f"realistic-{base}", ["tension", "reel_speed", "electrical_power", "power"])
        slack, winch = res.slack or {}, res.winch or {}
        out.append(Item(
            f"realistic-{base}", f"Beyond the thesis: the {base} system with every effect ({name})",
            "not in the thesis (its chapter 5 names the idealisations)",
            (f"{'completes' if res.completed else 'does not complete: ' + res.failure.reason}; mechanical "
             f"{fmt_w(res.average_power('accurate'))}, electrical {fmt_w(res.average_power('electrical'))}; slack "
             f"{slack.get('slack_s', 0):.3g} s, {slack.get('snaps', 0)} snaps; winch at a limit "
             f"{winch.get('limit_s', 0):.3g} s, losses {winch.get('loss_J', 0):.4g} J"),
            figures=figs, notes="Tension with the slack periods shaded; the drum's reel speed against its command "
                                "(the ramps of the winch); mechanical power at the drum and electrical power at the "
                                "machine."))
    return out
