"""Figures of results (matplotlib, no global pyplot state)."""

from .bridle import bridle_table_figure
from .figures import FIGURES, overview, write_result_figures
from .optimize import convergence_figure
from .power_curve import power_curve_figure, robustness_figure
from .sweep import sweep_figure

__all__ = ["FIGURES", "bridle_table_figure", "convergence_figure", "overview", "power_curve_figure", "robustness_figure",
           "sweep_figure", "write_result_figures"]
