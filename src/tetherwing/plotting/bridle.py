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

