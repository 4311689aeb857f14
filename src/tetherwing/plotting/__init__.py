"""Figures of results (matplotlib, no global pyplot state)."""

from .figures import FIGURES, overview, write_result_figures

__all__ = ["FIGURES", "overview", "write_result_figures"]
