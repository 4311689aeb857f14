"""The figures the thesis shows, from a Result's time series.

Time histories of theta, theta', l, beta, alpha, P, T and V_r, and the phase planes
(Figs. 2.7-2.8, 2.12-2.14, 4.5-4.13, 4.20-4.25). Axes carry symbols and units; every time history shades
its phases (one colour per kind of phase, a legend of their names); power figures draw the mean power of
each complete cycle or set, and where one kind of phase (the retraction's pushing tether) reaches far beyond
the others, the axis is scaled to the others and the clipped peak is annotated.
"""

from __future__ import annotations


import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from ..io import atomic_save_figure, make_dir
from .labels import axis_label

# name -> (x column, y column, x label, y label, tethered wing only, thesis figures: (rigid boom, tethered wing))
FIGURES = {
    "theta": ("t_s", "theta_deg", axis_label("t_s"), axis_label("theta_deg"), False, ("2.7a, 2.12a", "")),
    "theta_dot": ("t_s", "theta_dot_rad_s", axis_label("t_s"), axis_label("theta_dot_rad_s"), False,
                  ("2.7b, 2.12b", "")),
    "beta": ("t_s", "beta_deg", axis_label("t_s"), axis_label("beta_deg"), False, ("2.13", "4.5, 4.20")),
    "alpha": ("t_s", "alpha_deg", axis_label("t_s"), axis_label("alpha_deg"), False, ("", "")),
    "power": ("t_s", "power_W", axis_label("t_s"), axis_label("power_W"), False, ("", "3.5, 4.9, 4.23")),
    "power_detail": ("t_s", "power_W", axis_label("t_s"), axis_label("power_W"), True,
                     ("", "4.10-4.11, 4.24: the last set, closer view")),
    "apparent_wind": ("t_s", "apparent_wind_m_s", axis_label("t_s"), axis_label("apparent_wind_m_s"), False,
                      ("", "4.12")),
    "phase_plane": ("theta_deg", "theta_dot_rad_s", axis_label("theta_deg"), axis_label("theta_dot_rad_s"), False,
                    ("2.8, 2.14", "4.22, 4.25")),
    "length": ("t_s", "length_m", axis_label("t_s"), axis_label("length_m"), True, ("", "4.6, 4.21")),
    "tension": ("t_s", "tension_N", axis_label("t_s"), axis_label("tension_N"), True, ("", "3.6 (half cycle)")),
    "theta_dot_vs_length": ("length_m", "theta_dot_rad_s", axis_label("length_m"), axis_label("theta_dot_rad_s"),
                            True, ("", "4.7")),
    "apparent_wind_vs_theta": ("theta_deg", "apparent_wind_m_s", axis_label("theta_deg"),
                               axis_label("apparent_wind_m_s"), True, ("", "4.8, 4.13")),
    "reel_speed": ("t_s", "reel_speed_m_s", axis_label("t_s"), axis_label("reel_speed_m_s"), True, ("", "")),
    "electrical_power": ("t_s", "electrical_power_W", axis_label("t_s"), axis_label("power_W"), True, ("", "")),
}
# kinds drawn only where the result has what they show
ONLY_IF = {"electrical_power": lambda result: result.winch is not None}
PHASE_ALPHA = 0.13  # the phase bands, behind the curves
CLIP_FACTOR = 1.5   # a power figure is clipped where one kind of phase reaches beyond 1.5 x the others' range


def _series(result):
    if result.timeseries is None:
        raise ValueError("the result has no time series; run it with record=True")
    return result.timeseries


def _spans(t, mask):
    """(start, end) times of the runs where mask is true."""
    edges = np.flatnonzero(np.diff(np.concatenate([[0], mask.astype(int), [0]])))
    return [(t[a], t[min(b, len(t) - 1)]) for a, b in zip(edges[::2], edges[1::2])]


def phase_colours(result):
    """Colour of each kind of phase (by name, in order of first appearance)."""
    from matplotlib import colormaps

    names = list(dict.fromkeys(p.name for p in result.phases))
    cmap = colormaps["tab10"]
    return {n: cmap(k % 10) for k, n in enumerate(names)}


def shade_phases(ax, result, t_range=None):
    """Bands behind the curves, one colour per kind of phase; returns the legend handles (name -> patch)."""
    from matplotlib.patches import Patch

    colours = phase_colours(result)
    lo, hi = t_range if t_range is not None else (-np.inf, np.inf)
    seen = {}
    for p in result.phases:
        a, b = max(p.t_start_s, lo), min(p.t_end_s, hi)
        if b > a:
            ax.axvspan(a, b, color=colours[p.name], alpha=PHASE_ALPHA, lw=0, zorder=0)
            seen.setdefault(p.name, Patch(facecolor=colours[p.name], alpha=3 * PHASE_ALPHA, label=p.name))
    return seen


def clip_extremes(ax, t, y, kinds, unit="W", factor=CLIP_FACTOR):
    """Scale the y axis to the kinds of phase other than the one with the largest |y| when that one reaches
    beyond ``factor`` times their range, and annotate its clipped peak and trough; returns [(t, y) clipped]."""
    y = np.asarray(y, dtype=float)
    t = np.asarray(t, dtype=float)
    if y.size < 3:
        return []
    kind = kinds[int(np.argmax(np.abs(y)))]
    rest = kinds != kind
    if not rest.any():
        return []
    lo, hi = float(np.min(y[rest])), float(np.max(y[rest]))
    span = max(hi - lo, 1e-12)
    if lo - factor * span <= float(np.min(y)) and float(np.max(y)) <= hi + factor * span:
        return []
    pad = 0.08 * span
    ax.set_ylim(lo - pad, hi + pad)
    clipped = []
    mine = np.flatnonzero(~rest)
    for top in (True, False):
        k = mine[np.argmax(y[mine])] if top else mine[np.argmin(y[mine])]
        if (y[k] <= hi + pad) if top else (y[k] >= lo - pad):
            continue
        ax.annotate(f"clipped: {'peak' if top else 'trough'} {y[k]:.4g} {unit} at t = {t[k]:.4g} s ({kind})",
                    xy=(t[k], hi + pad if top else lo - pad), xytext=(0.5, 0.95 if top else 0.05),
                    textcoords="axes fraction", ha="center", va="top" if top else "bottom", fontsize=7, zorder=5,
                    arrowprops={"arrowstyle": "->", "color": "0.3", "lw": 0.8},
                    bbox={"boxstyle": "round,pad=0.2", "fc": "white", "ec": "0.6", "alpha": 0.9})
        clipped.append((float(t[k]), float(y[k])))
    return clipped


def _mean_power(ax, result, t_range=None):
    """The average power of every complete cycle or set, as a dashed line over its span."""
    lo, hi = t_range if t_range is not None else (-np.inf, np.inf)
    drawn = None
    for seg in result.segments:
        if not seg.completed or seg.average_power_accurate_W is None or seg.t_end_s <= lo or seg.t_start_s >= hi:
            continue
        drawn = ax.hlines(seg.average_power_accurate_W, max(seg.t_start_s, lo), min(seg.t_end_s, hi), colors="k",
                          linestyles="--", lw=1.0, zorder=3)
    if drawn is None:
        return None
    last = result.last_complete_segment()
    drawn.set_label(f"mean power per {last.kind}: {last.average_power_accurate_W:.4g} W (last)")
    return drawn


def _draw(ax, ts, name, result):
    tether = result.system == "tethered-wing"
    x, y, xl, yl, _, figs = FIGURES[name]
    t = np.asarray(ts["t_s"])
    kinds = np.array([result.phases[i].name for i in np.asarray(ts["phase"], dtype=int)])
    t_range = None
    if name == "power_detail":  # the last complete set (or the last one run), as the thesis's closer views
        seg = result.last_complete_segment() or (result.segments[-1] if result.segments else None)
        if seg is not None:
            t_range = (seg.t_start_s, seg.t_end_s)
    keep = np.ones(t.size, bool) if t_range is None else (t >= t_range[0]) & (t <= t_range[1])
    handles = []
    if name == "electrical_power":
        handles += ax.plot(ts[x], ts["power_W"], lw=0.9, label="mechanical, at the drum")
        handles += ax.plot(ts[x], ts[y], lw=0.9, label="electrical, at the machine")
    elif name == "reel_speed":
        command = np.array([result.phases[i].reel_speed_m_s for i in np.asarray(ts["phase"], dtype=int)])
        handles += ax.plot(ts[x], command, lw=0.8, ls="--", color="0.5", label="command")
        handles += ax.plot(ts[x], ts[y], lw=0.9, label="drum")
    else:
        ax.plot(np.asarray(ts[x])[keep], np.asarray(ts[y])[keep], lw=0.9, color="tab:blue", zorder=2)
    if name == "tension" and "slack" in ts:
        for k, (a, b) in enumerate(_spans(t, np.asarray(ts["slack"]) > 0.5)):
            span = ax.axvspan(a, b, color="tab:orange", alpha=0.3, lw=0, label="slack" if k == 0 else None)
            if k == 0:
                handles.append(span)
    if name in ("power", "power_detail", "electrical_power"):
        line = _mean_power(ax, result, t_range)
        if line is not None:
            handles.append(line)
        clip_extremes(ax, t[keep], np.asarray(ts[y])[keep], kinds[keep])
    if x == "t_s":
        bands = shade_phases(ax, result, t_range)
        if t_range is not None:
            ax.set_xlim(*t_range)
        ax.legend(handles=handles + list(bands.values()), fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0),
                  borderaxespad=0.0, frameon=False, title="phases" if not handles else None, title_fontsize=7)
    elif handles:
        ax.legend(handles=handles, fontsize=8)
    ax.set_xlabel(xl)
    ax.set_ylabel(yl)
    ax.grid(True, alpha=0.3)
    return figs[1 if tether else 0]


def _wanted(result, kinds):
    tether = result.system == "tethered-wing"
    names = [n for n, spec in FIGURES.items() if (tether or not spec[4]) and ONLY_IF.get(n, bool)(result)]
    return [n for n in names if kinds is None or n in kinds]


def figure_name(name, kind):
    """The file name of the figure ``kind`` of a result called ``name``."""
    return f"{name or 'result'}_{kind}.png"


def write_result_figures(result, directory, kinds=None, dpi=110):
    """Write one PNG per figure kind into ``directory``; returns the paths."""
    ts = _series(result)
    directory = make_dir(directory)  # a folder, never a link
    paths = []
    for name in _wanted(result, kinds):
        fig = Figure(figsize=(7.6, 4.0), layout="constrained")
        FigureCanvasAgg(fig)
        ax = fig.add_subplot()
        thesis = _draw(ax, ts, name, result)
        ref = f" (cf. thesis Fig. {thesis})" if thesis else ""
        ax.set_title(f"{result.name or result.system}: {name.replace('_', ' ')}{ref}", fontsize=9)
        path = directory / figure_name(result.name, name)
        atomic_save_figure(fig, path, dpi=dpi, own_dir=True)
        paths.append(path)
    return paths


def overview(result, kinds=None):
    """One Figure with every panel."""
    ts = _series(result)
    names = _wanted(result, kinds)
    cols = 2
    rows = int(np.ceil(len(names) / cols))
    fig = Figure(figsize=(14, 2.6 * rows), layout="constrained")
    FigureCanvasAgg(fig)
    for k, name in enumerate(names, start=1):
        _draw(fig.add_subplot(rows, cols, k), ts, name, result)
    fig.suptitle(result.name or result.system)
    return fig
