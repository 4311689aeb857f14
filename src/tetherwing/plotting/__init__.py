"""Figures of results (matplotlib, no global pyplot state)."""

from .bridle import bridle_table_figure, torque_curve_figure
from .figures import FIGURES, overview, write_result_figures

__all__ = ["FIGURES", "bridle_table_figure", "overview", "torque_curve_figure", "write_result_figures"]
