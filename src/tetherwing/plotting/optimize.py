"""Convergence history of an optimisation."""

from __future__ import annotations

from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure


def convergence_figure(frame, objective):
    fig = Figure(figsize=(6.4, 4.0))
    FigureCanvasAgg(fig)
    ax = fig.add_subplot()
    ok = frame[frame["feasible"].astype(bool)]
    ax.plot(ok["evaluation"], ok["objective"], ".", ms=2, alpha=0.4, label="feasible evaluations")
    ax.plot(frame["evaluation"], frame["best_feasible"], "-", lw=1.5, label="best so far")
    ax.set_xlabel("Evaluation")
    ax.set_ylabel(objective)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    return fig
