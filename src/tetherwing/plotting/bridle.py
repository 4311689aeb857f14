"""Figures of the torque-maximising bridle law (Figs. 2.9-2.11)."""

from __future__ import annotations

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure


def bridle_table_figure(table):
    """Filled contours of beta*(theta, theta') [deg] (cf. Figs. 2.10-2.11)."""
    fig = Figure(figsize=(6.4, 4.4))
    FigureCanvasAgg(fig)
    ax = fig.add_subplot()
    th = np.degrees(table.theta_rad)
    beta = np.degrees(np.unwrap(table.beta_rad, axis=0))
    cs = ax.contourf(th, table.theta_dot_rad_s, beta.T, levels=24, cmap="viridis")
    fig.colorbar(cs, ax=ax, label="Optimal beta [deg]")
    ax.set_xlabel("Theta [deg]")
    ax.set_ylabel("Theta dot [rad/s]")
    sense = "maximising" if table.sense > 0 else "minimising"
    ax.set_title(f"Torque-{sense} bridle angle (cf. thesis Figs. 2.10-2.11)", fontsize=9)
    fig.tight_layout()
    return fig


def torque_curve_figure(beta_deg, torque_N_m, theta_deg, theta_dot_rad_s):
    """Kite torque against bridle angle at one state (cf. Fig. 2.9)."""
    fig = Figure(figsize=(6.4, 4.0))
    FigureCanvasAgg(fig)
    ax = fig.add_subplot()
    ax.plot(beta_deg, torque_N_m, lw=1)
    k = int(np.argmax(torque_N_m))
    ax.plot(beta_deg[k], torque_N_m[k], "o")
    ax.set_xlabel("Beta angle [deg]")
    ax.set_ylabel("Torque [N m]")
    ax.set_title(f"Theta {theta_deg:g} [deg] and Thetadot {theta_dot_rad_s:g} [rad/sec] (cf. thesis Fig. 2.9)",
                 fontsize=9)
    ax.grid(True, alpha=0.3)
    fig.tight_layout()
    return fig
