"""Figures of sweeps: curves against one key (one line per value of another), or a 2D map.

Failed points are marked, never dropped: where a stroke fails is part of the answer. Each reason
(``failure_reason``, with the kind of stall) has its own marker and a legend entry with its count; on
curves they sit in a strip under the axes, one row per reason (they have no value to be drawn at), on a
map in their cells. Series with no completed point are not drawn, so the legend lists none.
"""

from __future__ import annotations

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from ..errors import _NAME, InputError, named
from .labels import axis_label

# marker and colour per reason of failure, in this order; others cycle through the rest
FAILURE_STYLES = (("stalled (reversed)", "v", "tab:red"), ("stalled (at rest)", "o", "tab:orange"),
                  ("time_limit", "s", "tab:purple"), ("tether_length", "^", "tab:brown"),
                  ("unreachable", "D", "tab:pink"), ("non_finite", "*", "k"), ("solver_failed", "P", "tab:gray"),
                  ("step_budget", "X", "tab:olive"), ("invalid", "x", "tab:cyan"))
_SPARE = (("h", "tab:green"), ("p", "tab:blue"), ("d", "0.3"), ("<", "tab:red"), (">", "tab:purple"))

UNITS = {"average_power_W": "Average power [W]", "average_power_thesis_W": "Average power, thesis metric [W]",
         "segment_duration_s": "Cycle or set time [s]", "segment_energy_J": "Energy per cycle or set [J]",
         "loyd_ratio": "Loyd ratio [-]", "tension_max_N": "Maximum tension [N]", "tension_min_N": "Minimum tension [N]"}


def _column(frame, key, flag, known):
    """The column ``key`` names (a full ``section.key`` or a unique key name), numeric.

    Messages show the key and the file's columns only where they are in ``known`` (the names a sweep
    writes): the file may not be what it claims, and the option's text is the user's own.
    """
    from pandas.api.types import is_bool_dtype, is_numeric_dtype

    names = [c for c in frame.columns if isinstance(c, str)]
    hits = [key] if key in names else [c for c in names if c.endswith("." + key)]
    if len(hits) != 1:
        listed = ", ".join(c for c in names if c in known)
        raise InputError(f"{flag} {named(key, known)}: not a column of this sweep; columns: {listed}")
    if not is_numeric_dtype(frame[hits[0]]) or is_bool_dtype(frame[hits[0]]):
        raise InputError(f"{flag} {named(key, known)}: column {named(hits[0], known)} is not numeric; expected a "
                         "varied key or a numeric result")
    return hits[0]


def _label(col):
    return UNITS[col] if col in UNITS else axis_label(col)


def failure_reasons(frame):
    """The reason each row did not complete ("" where it did): ``failure_reason`` with the kind of stall, or a
    phase scan's ``outcome``."""
    done = frame["completed"].astype(bool).to_numpy()
    if "failure_reason" in frame.columns:
        reason = frame["failure_reason"].fillna("").astype(str).to_numpy()
        stall = frame["failure_stall"].fillna("").astype(str).to_numpy() if "failure_stall" in frame.columns \
            else np.full(len(frame), "")
        text = np.array([f"{r} ({s.replace('_', ' ')})" if r == "stalled" and s else (r or "did not complete")
                         for r, s in zip(reason, stall)], dtype=object)
    elif "outcome" in frame.columns:
        # a phase scan's "stalled:reversed" is the same reason as a run's stalled with stall "reversed"
        text = np.array([f"stalled ({o.split(':', 1)[1].replace('_', ' ')})" if o.startswith("stalled:") else o
                         for o in frame["outcome"].fillna("did not complete").astype(str)], dtype=object)
    else:
        text = np.full(len(frame), "did not complete", dtype=object)
    text[done] = ""
    return text


def failure_style(reasons):
    """reason -> (marker, colour) for the reasons present, in a fixed order."""
    known = {r: (m, c) for r, m, c in FAILURE_STYLES}
    out, spare = {}, iter(_SPARE * 4)
    for r in sorted(set(reasons) - {""}, key=lambda r: ([k for k, _, _ in FAILURE_STYLES] + [r]).index(r)):
        out[r] = known.get(r) or next(spare)
    return out


def failure_axes(fig, frame):
    """(main axes, strip axes or None): a strip under the main axes, sharing x, where some rows did not
    complete, one row of the strip per reason."""
    n = len(failure_style(failure_reasons(frame)))
    if not n:
        return fig.add_subplot(), None
    ax, strip = fig.subplots(2, 1, sharex=True, height_ratios=[1.0, 0.05 + 0.055 * n])
    return ax, strip


def failure_strip(strip, frame, x):
    """Mark the rows of ``frame`` that did not complete on ``strip``, a row per reason; the legend handles."""
    reasons = failure_reasons(frame)
    styles = failure_style(reasons)
    handles = []
    for row, (reason, (marker, colour)) in enumerate(styles.items()):
        pick = reasons == reason
        handles += strip.plot(frame.loc[pick, x], np.full(int(pick.sum()), row), marker, color=colour, ms=5,
                              mew=1.2, mfc="none" if marker not in ("x", "+", "*") else colour, ls="none",
                              label=f"{reason} ({int(pick.sum())})")
    strip.set_ylim(-0.7, len(styles) - 0.3)
    strip.set_yticks([])
    strip.set_ylabel("did not\ncomplete", fontsize=7, rotation=0, ha="right", va="center")
    strip.grid(True, axis="x", alpha=0.3)
    return handles


def sweep_figure(frame, x, y=None, z="average_power_W", heatmap=False, known=None):
    """Matplotlib Figure of column ``z`` against key ``x`` (lines per ``y``, or a map over x, y).

    ``known``: the column names messages may show (default: those of the short-name form).
    """
    if known is None:
        known = {c for c in frame.columns if isinstance(c, str) and _NAME.fullmatch(c)}
    xc = _column(frame, x, "--x", known)
    yc = _column(frame, y, "--y", known) if y is not None else None
    zc = _column(frame, z, "--z", known)
    ok = frame["completed"].astype(bool)
    fig = Figure(figsize=(7.6, 4.8), layout="constrained")
    FigureCanvasAgg(fig)
    if heatmap:
        ax, strip = fig.add_subplot(), None
        if yc is None:
            raise InputError("--map needs --y KEY")
        xs = np.unique(frame[xc])
        ys = np.unique(frame[yc])
        grid = np.full((ys.size, xs.size), np.nan)
        for _, row in frame[ok].iterrows():
            grid[np.searchsorted(ys, row[yc]), np.searchsorted(xs, row[xc])] = row[zc]
        mesh = ax.pcolormesh(xs, ys, grid, shading="nearest", cmap="viridis")
        fig.colorbar(mesh, ax=ax, label=_label(zc))
        reasons = failure_reasons(frame)
        handles = []
        for reason, (marker, colour) in failure_style(reasons).items():
            pick = reasons == reason
            handles += ax.plot(frame.loc[pick, xc], frame.loc[pick, yc], marker, color=colour, ms=5, ls="none",
                               mfc="none" if marker not in ("x", "+", "*") else colour,
                               label=f"{reason} ({int(pick.sum())})")
        if handles:
            fig.legend(handles=handles, loc="outside lower center", ncol=min(len(handles), 3), fontsize=7,
                       frameon=False, title="did not complete", title_fontsize=7)
        ax.set_ylabel(_label(yc))
    else:
        ax, strip = failure_axes(fig, frame)
        groups = [(None, frame)] if yc is None else list(frame.groupby(yc, sort=True))
        handles = []
        for value, part in groups:
            part = part.sort_values(xc)
            good = part[part["completed"].astype(bool)]
            if good.empty:
                continue  # no completed point: no line, and no empty entry in the legend
            label = None if value is None else f"{_label(yc)} = {value:g}"
            handles += ax.plot(good[xc], good[zc], ".-", lw=1, label=label)
        if yc is None:
            handles = []
        if strip is not None:
            handles += failure_strip(strip, frame, xc)
        ax.set_ylabel(_label(zc))
        if handles:
            fig.legend(handles=handles, loc="outside right upper", fontsize=7, frameon=False)
    (strip if strip is not None else ax).set_xlabel(_label(xc))
    ax.grid(True, alpha=0.3)
    return fig
