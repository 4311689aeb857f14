"""Bridle-angle laws: fixed, and the quasi-static torque-maximising law of section 2.4."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Optional

import numpy as np

from ..physics import torque_table
from ..physics.layout import LAW_FIXED, LAW_TABLE


@dataclass(frozen=True)
class FixedBridle:
    """beta held constant through the phase.

    Parameters
    ----------
    beta_rad : float
        Bridle angle between chord and tether (or boom) [rad].
    """

    beta_rad: float
    law = LAW_FIXED
    name = "fixed"

    def describe(self):
        return f"fixed {math.degrees(self.beta_rad):.6g} deg"


@dataclass(frozen=True)
class BridleGrid:
    """Grid on which the torque-maximising law is precomputed.

    Parameters
    ----------
    theta_min_rad, theta_max_rad : float
        Range of theta [rad].
    theta_points : int
        Number of theta nodes.
    theta_dot_min_rad_s, theta_dot_max_rad_s : float
        Range of theta' [rad s⁻¹].
    theta_dot_points : int
        Number of theta' nodes.
    """

    theta_min_rad: float = -math.pi / 2
    theta_max_rad: float = math.pi / 2
    theta_points: int = 181
    theta_dot_min_rad_s: float = -0.1
    theta_dot_max_rad_s: float = 0.1
    theta_dot_points: int = 201

    def theta_nodes(self):
        return np.linspace(self.theta_min_rad, self.theta_max_rad, self.theta_points)

    def theta_dot_nodes(self):
        return np.linspace(self.theta_dot_min_rad_s, self.theta_dot_max_rad_s, self.theta_dot_points)


@dataclass(frozen=True, eq=False)
class BridleTable:
    """beta*(theta, theta') on a grid; ``beta_rad[i, j]`` at ``theta_rad[i]``, ``theta_dot_rad_s[j]``."""

    theta_rad: np.ndarray
    theta_dot_rad_s: np.ndarray
    beta_rad: np.ndarray
    sense: int

    def spec(self):
        """(theta0, dtheta, n_theta, theta_dot0, dtheta_dot, n_theta_dot) for the compiled lookup."""
        t, w = self.theta_rad, self.theta_dot_rad_s
        return np.array([t[0], t[1] - t[0], t.size, w[0], w[1] - w[0], w.size], dtype=float)

    def to_frame(self):
        """Long table: theta_deg, theta_dot_rad_s, beta_deg (import pandas lazily)."""
        import pandas as pd
        tt, ww = np.meshgrid(self.theta_rad, self.theta_dot_rad_s, indexing="ij")
        return pd.DataFrame({
            "theta_deg": np.degrees(tt.ravel()),
            "theta_dot_rad_s": ww.ravel(),
            "beta_deg": np.degrees(self.beta_rad.ravel()),
        })


_TABLE_CACHE: dict = {}


@dataclass(frozen=True)
class TorqueMaxBridle:
    """Quasi-static law: beta(theta, theta') maximising (sense=+1) or minimising (-1) the kite torque.

    The table is computed once per system and grid, and cached in the process.
    ``design_arm_m`` computes it for another arm length than the boom's (the thesis's
    Figs. 2.9-2.11 fit a 5 m arm); None uses the boom's own length.
    """

    sense: int = 1
    grid: BridleGrid = BridleGrid()
    design_arm_m: Optional[float] = None
    law = LAW_TABLE
    name = "torque-max"

    def describe(self):
        return "torque-maximising" if self.sense > 0 else "torque-minimising"

    def table(self, system) -> BridleTable:
        """The precomputed table for a rigid-boom ``system``."""
        key = (self.sense, self.grid, self.design_arm_m, system.parameter_vector().tobytes(), system.wing.polar.key)
        cached = _TABLE_CACHE.get(key)
        if cached is not None:
            return cached
        g = self.grid
        th, om = g.theta_nodes(), g.theta_dot_nodes()
        arm = system.boom_length_m if self.design_arm_m is None else self.design_arm_m
        beta = torque_table(th, om, float(self.sense), arm,
                            system.wind.speed_m_s, system.wind.density_kg_m3, system.wing.area_m2,
                            system.wing.aspect_ratio, system.wing.span_efficiency, system.wing.lift_factor,
                            system.wing.polar.alpha_rad, system.wing.polar.cl, system.wing.polar.cd)
        table = BridleTable(th, om, beta, self.sense)
        _TABLE_CACHE[key] = table
        return table
