"""Figures of an optimum beside the scenario's own schedule: theta, beta, alpha, l', tension and power against time.

Both curves start where theta crosses 0 upwards (the optimum's phase condition; the schedule's simulated
cycle is cut there too), over one period each. Written through ``io.atomic_save_figure``; the paths are
checked before any work (``figure_paths`` names them, the command checks them).
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from ..io import atomic_save_figure, make_dir

# figure -> (optimum's signal, cycle's attribute, y label, unit factor, tethered wing only)
FIGURES = {
    "theta": ("theta_rad", "theta", r"$\theta$ [deg]", math.degrees(1.0), False),
    "beta": ("beta_rad", "beta", r"$\beta$ [deg]", math.degrees(1.0), False),
    "alpha": ("alpha_rad", "alpha", r"$\alpha$ [deg]", math.degrees(1.0), False),
    "reel_speed": ("reel_speed_m_s", "reel_speed", r"$\dot l$ [m s$^{-1}$]", 1.0, True),
    "tension": ("tension_N", "tension", r"$T$ [N]", 1.0, True),
    "power": ("power_W", "power", r"$P$ [W]", 1.0, False),
}


def figure_paths(directory, boom):
    """The PNG files the figures go to, by figure name."""
    d = Path(directory)
    return {name: d / f"optimal_control_{name}.png" for name, spec in FIGURES.items() if not (boom and spec[4])}


def write_figures(result, period, directory):
    """Write the figures of ``result`` (its full ``period`` signals, ``solution.full_period``) into ``directory``.

    Returns
    -------
    list of Path
    """
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    problem = result.problem
    cycle = problem.cycle
    paths = figure_paths(directory, problem.phys.boom)
    make_dir(directory)
    written = []
    for name, path in paths.items():
        key, attr, label, factor, _ = FIGURES[name]
        fig = Figure(figsize=(7.0, 3.6))
        FigureCanvasAgg(fig)
        ax = fig.add_subplot(1, 1, 1)
        t = period["t_s"]
        y = np.asarray(period[key]) * factor
        step = name in ("reel_speed",) and problem.form.reel == "speed"
        ax.plot(t, y, drawstyle="steps-post" if step else "default", lw=1.6,
                label=f"optimum ({result.average_power_W:.4g} W)")
        thesis_p = problem.thesis.average_power_W
        ax.plot(cycle.t, getattr(cycle, attr) * factor, lw=1.0, ls="--",
                label="scenario's schedule, simulated cycle" + (f" ({thesis_p:.4g} W per set)"
                                                              if thesis_p is not None else ""))
        ax.set_xlabel(r"$t$ [s] from $\theta = 0$ upwards")
        ax.set_ylabel(label)
        ax.grid(True, alpha=0.3)
        ax.legend(loc="best", fontsize=8)
        ax.set_title(f"{problem.scenario.name}: periodic optimum ({problem.settings.horizon} period, "
                     f"N = {problem.trans.N})", fontsize=9)
        fig.tight_layout()
        atomic_save_figure(fig, path, own_dir=True)
        written.append(path)
    return written


def power_curve_figure(curve):
    """The optimal power curve (``ocp.power_curve.OcpCurve``) beside the scenario's schedule, the upper bound
    (realistic systems) and Loyd's limit; speeds without an optimum marked. Returns a matplotlib Figure."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    rows = curve.rows
    v = np.array([r["wind_speed_m_s"] for r in rows], dtype=float)
    p = np.array([r["power_W"] for r in rows], dtype=float)
    sched = np.array([r["schedule_power_W"] for r in rows], dtype=float)
    bound = np.array([r["upper_bound_W"] for r in rows], dtype=float)
    loyd = np.array([r["loyd_limit_W"] for r in rows], dtype=float)
    fig = Figure(figsize=(7.5, 4.4))
    FigureCanvasAgg(fig)
    ax = fig.add_subplot(1, 1, 1)
    ok = np.isfinite(p)
    ax.plot(v[ok], p[ok], "o-", color="C0", label=f"optimum ({curve.objective}, periodic optimal control)")
    done = np.isfinite(sched)
    ax.plot(v[done], sched[done], "s--", color="C1", label="the scenario's schedule")
    if np.any(np.isfinite(bound)):
        ax.plot(v, bound, "-.", color="C2", label="upper bound (Loyd with the tether's drag)")
    ax.plot(v, loyd, ":", color="0.4", label="Loyd's limit")
    if np.any(~ok):
        ax.plot(v[~ok], np.zeros((~ok).sum()), "x", color="C3", ms=9, label="no optimum")
    finite = np.concatenate([p[ok], sched[done], bound[np.isfinite(bound)]])
    if finite.size:
        ax.set_ylim(min(0.0, float(finite.min())) * 1.1, max(float(finite.max()), 1e-9) * 1.3)
    ax.set_xlabel(r"$V_\infty$ [m s$^{-1}$]")
    ax.set_ylabel("average power [W]")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best", fontsize=8)
    ax.set_title("Power curve: the optimum" + (" (bounds scaled with the wind)" if curve.scale_bounds else
                                               " under the same bounds at every speed"), fontsize=9)
    fig.tight_layout()
    return fig
