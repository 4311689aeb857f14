"""Figures of an optimum beside the scenario's own schedule: theta, beta, alpha, l', tension and power against time.

Both curves start where theta crosses 0 upwards (the optimum's phase condition; the schedule's simulated
cycle is cut there too), over one period each. Written through ``io.atomic_save_figure``; the paths are
checked before any work (``figure_paths`` names them, the command checks them).
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from ..io import atomic_save_figure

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
    Path(directory).mkdir(parents=True, exist_ok=True)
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
        atomic_save_figure(fig, path)
        written.append(path)
    return written
