"""Shared pieces of the reproduction report: item records, runs, scans and figure files."""

from __future__ import annotations

import dataclasses
import functools
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import List

import numpy as np
import pandas as pd
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from ..control import FixedBridle, LengthReaches, Phase, Schedule, Segment, ThetaDotReaches, ThetaReaches
from ..io import atomic_save_figure, atomic_write_text
from ..models import InitialState
from ..plotting import write_result_figures
from ..plotting.labels import axis_label, text_label
from ..scenario import load_preset
from ..simulation import run_scenario, simulate
from ..sweep.rows import result_row

rad = math.radians
ENGINE = "compiled"


@dataclass
class Item:
    """One thesis table or figure, side by side with tetherwing's."""

    id: str
    title: str
    thesis: str
    ours: str
    difference: str = ""
    metric: str = "accurate"
    figures: List[str] = field(default_factory=list)
    data: List[str] = field(default_factory=list)
    notes: str = ""
    animations: List[str] = field(default_factory=list)  # self-contained animation pages, embedded in the HTML


@dataclass
class Context:
    """Where the report goes and how fine its scans are."""

    out: Path
    quick: bool = False

    def n(self, full, quick):
        """Scan resolution: ``full`` points, or ``quick`` with --quick."""
        return quick if self.quick else full

    def path(self, name):
        return self.out / name

    def save_csv(self, frame, name):
        atomic_write_text(self.path(name), frame.to_csv(index=False), own_dir=True)
        return name

    def save_fig(self, fig, name):
        atomic_save_figure(fig, self.path(name), dpi=100, own_dir=True)
        return name

    def save_animation(self, result, name, title, sets=1):
        """The HTML animation (``tetherwing animate``) of the first ``sets`` sets or cycles of ``result`` (a run
        with its time series) as ``name``: 120 frames at most, 640 x 288 pixels, about 2 s."""
        from ..plotting import animation

        plan = animation.timing(result.phases[0].t_start_s, animation.end_of(result, sets), None,
                                animation.DEFAULT_FPS, 120)
        motion = run_scenario(result.scenario, engine=ENGINE, sample_dt=plan.dt_s / animation.FINE)
        animator = animation.Animator(motion, result, plan, dpi=64, title=title)
        uid = "anim-" + "".join(c if c.isalnum() else "-" for c in Path(name).stem)
        atomic_write_text(self.path(name), animation.html_page(animator, title=title, uid=uid), own_dir=True)
        return name


def run(preset, record=False, **updates):
    """The preset's result with ``updates``; several items quote the same runs, so each runs once per report."""
    return _run(preset, record, tuple(sorted(updates.items())))


@functools.lru_cache(maxsize=64)
def _run(preset, record, updates):
    sc = load_preset(preset).with_updates(dict(updates)) if updates else load_preset(preset)
    return run_scenario(sc, engine=ENGINE, record=record)


def histories(ctx, result, prefix, kinds):
    """Time-history figures of ``result`` named ``prefix_KIND.png``; returns the file names."""
    named = dataclasses.replace(result, name=prefix)  # results are shared between items: do not rename in place
    return [p.name for p in write_result_figures(named, ctx.out, kinds=kinds, dpi=90)]


def fmt_w(x):
    if x is None or (isinstance(x, float) and not math.isfinite(x)):
        return "does not complete"
    return f"{x / 1e3:.3f} kW" if abs(x) >= 1e3 else f"{x:.4g} W"


def pct(ours, thesis):
    if ours is None or thesis is None or not math.isfinite(ours):
        return "-"
    return f"{100.0 * (ours / thesis - 1.0):+.1f} %"


SCAN_COLUMNS = ("completed", "failure_reason", "failure_stall", "average_power_W", "average_power_thesis_W", "segment_duration_s")


def scan(preset, key, values, extra=None):
    """Run ``preset`` at each value of ``key``; DataFrame of key, completed, power (both metrics), durations."""
    base = load_preset(preset)
    if extra:
        base = base.with_updates(extra)
    rows = []
    for v in values:
        row = result_row(run_scenario(base.with_updates({key: float(v)}), engine=ENGINE, record=False))
        rows.append({key: float(v), **{c: row[c] for c in SCAN_COLUMNS}})
    return pd.DataFrame(rows)


def peak(frame, key, column="average_power_W"):
    ok = frame[frame["completed"].astype(bool)]
    if ok.empty:
        return None, None
    i = ok[column].astype(float).idxmax()
    return float(ok.loc[i, key]), float(ok.loc[i, column])


def one_phase(system, phase, start, record=False):
    """Run a single phase from a given state (the per-phase searches of Appendix B, chapter 3)."""
    sched = Schedule("phase", (phase,), (Segment("cycle", 1, 0, 0),))
    return simulate(system, sched, start, engine=ENGINE, record=record)


def phase_scan(system, start, betas_deg, speeds, end):
    """Grid of one phase over bridle angle x reel speed; DataFrame with time, energy, power, end theta'."""
    rows = []
    for v in speeds:
        for b in betas_deg:
            ph = Phase("scan", FixedBridle(rad(b)), end, float(v))
            r = one_phase(system, ph, start)
            p = r.phases[0]
            ok = p.outcome == "completed"
            rows.append({"beta_deg": float(b), "reel_speed_m_s": float(v), "completed": ok,
                         "outcome": p.outcome, "time_s": p.duration_s, "energy_J": p.energy_J,
                         "average_power_W": p.energy_J / p.duration_s if p.duration_s > 0 else np.nan,
                         "theta_dot_end_rad_s": p.theta_dot_end_rad_s})
    return pd.DataFrame(rows)


def lines_figure(frame, x, ys, labels, ylabel, title, xlabel=None, group=None, thesis=()):
    """Curves of columns ``ys`` (or one column grouped by ``group``) against ``x``, axes labelled with symbols and
    units (``plotting.labels``); rows that did not complete are marked by reason in a strip under the axes (they
    have no value to be drawn at); series with no completed point are left out of the legend. ``thesis``: the
    values the thesis quotes, (x, y or None, label) each, drawn as a star (or a dotted line where only x is
    quoted)."""
    from ..plotting.sweep import failure_axes, failure_strip

    fig = Figure(figsize=(6.4, 4.2), layout="constrained")
    FigureCanvasAgg(fig)
    ax, strip = failure_axes(fig, frame)
    ok = frame["completed"].astype(bool)
    if group is None:
        series = [(frame[ok], col, lab) for col, lab in zip(ys, labels)]
    else:
        name = labels[0] if "{" in labels[0] else labels[0] + " {:g}"
        series = [(part[part["completed"].astype(bool)], ys[0], name.format(value))
                  for value, part in frame.groupby(group, sort=True)]
    for part, col, lab in series:
        values = part[col].astype(float)
        if values.notna().any():
            ax.plot(part[x], values, ".-", lw=1, ms=3, label=lab)
    for tx, ty, lab in thesis:
        if ty is None:
            ax.axvline(tx, color="k", ls=":", lw=1.2, label=lab, zorder=4)
        else:
            ax.plot([tx], [ty], "*", color="k", ms=11, mfc="gold", ls="none", label=lab, zorder=5)
    handles = failure_strip(strip, frame, x) if strip is not None else []
    (strip or ax).set_xlabel(xlabel or axis_label(x))
    if strip is not None:
        ax.tick_params(labelbottom=False)
    ax.set_ylabel(ylabel or axis_label(ys[0]))
    ax.set_title(title, fontsize=9)
    ax.grid(True, alpha=0.3)
    got, names = ax.get_legend_handles_labels()
    if got or handles:
        ax.legend(handles=got + handles, fontsize=7, loc="best")
    return fig


def state(theta_deg, theta_dot, length):
    return InitialState(rad(theta_deg), theta_dot, length)


__all__ = ["Context", "ENGINE", "Item", "LengthReaches", "ThetaDotReaches", "ThetaReaches", "fmt_w", "histories",
           "axis_label", "lines_figure", "one_phase", "text_label", "peak", "pct", "phase_scan", "rad", "run", "scan", "state"]

