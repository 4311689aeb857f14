"""Power-curve and robustness figures."""

from __future__ import annotations

import math

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure


def power_curve_figure(frame, keys=(), rated_power_W=None):
    """Power against wind speed with Loyd's limit, the rated power, infeasible speeds and the controls.

    ``frame`` has the rows of ``optimize.power_curve.PowerCurve``; ``keys`` are the optimised
    controls, drawn against the speed in a second panel.
    """
    panels = 2 if keys else 1
    fig = Figure(figsize=(7.5, 4.2 * panels))
    FigureCanvasAgg(fig)
    axes = fig.subplots(panels, 1, sharex=True, squeeze=False)
    ax = axes[0, 0]
    v = frame["wind_speed_m_s"].to_numpy(float)
    p = frame["power_W"].to_numpy(float)
    ok = frame["feasible"].to_numpy(bool)
    ax.plot(v[ok], p[ok], "o-", color="C0", label="P, best average power")
    if "average_power_electrical_W" in frame and np.any(np.isfinite(frame["average_power_electrical_W"])) and \
            not np.allclose(frame["average_power_electrical_W"][ok], p[ok], equal_nan=True):
        ax.plot(v[ok], frame["average_power_electrical_W"].to_numpy(float)[ok], "s--", color="C2",
                label="P_el, electrical")
    loyd = frame["loyd_limit_W"].to_numpy(float)
    if np.any(np.isfinite(loyd)):
        ax.plot(v, loyd, ":", color="0.4", label="Loyd's crosswind limit")
    if rated_power_W is not None and math.isfinite(rated_power_W):
        ax.axhline(rated_power_W, color="C3", lw=1, ls="--", label=f"rated power {rated_power_W:g} W")
    if np.any(~ok):
        floor = np.nanmin(p[ok]) if np.any(ok) else 0.0
        ax.plot(v[~ok], np.full((~ok).sum(), min(floor, 0.0)), "x", color="C3", ms=9,
                label="no feasible operation")
    ax.set_ylabel("P [W]")
    finite = p[ok][np.isfinite(p[ok])]
    if finite.size and np.any(np.isfinite(loyd)):
        ax.set_ylim(min(0.0, finite.min()) * 1.1, max(finite.max(), 1e-9) * 2.5)  # Loyd grows as V^3: keep P legible
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title("Power curve")
    if keys:
        cx = axes[1, 0]
        groups = control_groups(keys)
        handles = []
        for g, (label, members) in enumerate(groups):
            gx = cx if g == 0 else cx.twinx()  # each kind of control on an axis of its own (angles, factors)
            if g > 1:
                gx.spines["right"].set_position(("axes", 1.0 + 0.12 * (g - 1)))
            for k in members:
                i = list(keys).index(k)
                handles += gx.plot(v[ok], frame[k].to_numpy(float)[ok], "o-" if g == 0 else "s--", color=f"C{i}",
                                   label=k)
            gx.set_ylabel(label)
        cx.grid(alpha=0.3)
        cx.legend(handles=handles, fontsize=8)
    axes[-1, 0].set_xlabel("V_inf [m s⁻¹]")
    fig.tight_layout()
    return fig


def control_groups(keys):
    """[(axis label, keys)]: the optimised controls by kind, each kind on its own axis (angles in degrees, reeling
    factors, every other key alone with its name)."""
    groups = {}
    for k in keys:
        leaf = k.split(".")[-1]
        if leaf.endswith("_deg"):
            label = "angle at the optimum [°]"
        elif leaf.startswith("reeling_factor"):
            label = "reeling factor f = l'/V [-]"
        else:
            label = k
        groups.setdefault(label, []).append(k)
    return list(groups.items())


def robustness_figure(powers_W, steady_W, title):
    """Histogram of the average power over turbulence seeds, with the steady wind's value."""
    fig = Figure(figsize=(7.0, 4.0))
    FigureCanvasAgg(fig)
    ax = fig.add_subplot()
    finite = np.asarray([x for x in powers_W if x is not None and math.isfinite(x)], float)
    if finite.size:
        ax.hist(finite, bins=min(40, max(5, finite.size // 5)), color="C0", alpha=0.8, label="turbulent seeds")
        ax.axvline(float(np.mean(finite)), color="C0", ls="--", label=f"mean {np.mean(finite):.4g} W")
    if steady_W is not None and math.isfinite(steady_W):
        ax.axvline(steady_W, color="C3", lw=2, label=f"steady wind {steady_W:.4g} W")
    ax.set_xlabel("average power P [W]")
    ax.set_ylabel("seeds")
    ax.set_title(title)
    ax.legend(fontsize=8)
    fig.tight_layout()
    return fig
