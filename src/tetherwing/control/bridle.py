"""Bridle-angle laws: fixed, and the quasi-static torque-maximising law of section 2.4.

A law is a small frozen object that names its ``code`` (the branch of the compiled dispatch
``physics.laws.bridle_command``) and gives its parameters for the compiled function
(``law_parameters``); ``BRIDLE_LAWS`` is the registry by scenario name.
"""

from __future__ import annotations

import math
from collections import OrderedDict
from dataclasses import dataclass
from typing import Optional

import numpy as np

from ..physics import torque_table
from ..physics.layout import LAW_ALPHA, LAW_FIXED, LAW_TABLE


class BridleLaw:
    """What every law provides (see the module docstring).

    ``law_parameters(system, tables)`` returns the floats the law's compiled function reads
    (at most ``layout.N_LAW_PARAMS``); a law that needs arrays adds them to ``tables`` (the
    plan's table set) and passes their index. ``fixed_beta_rad`` is the angle of a law that
    holds one, else None (for reports).
    """

    code: int
    name: str
    fixed_beta_rad: Optional[float] = None

    def law_parameters(self, system, tables):
        raise NotImplementedError

    def describe(self):
        return self.name


@dataclass(frozen=True)
class FixedBridle(BridleLaw):
    """beta held constant through the phase.

    Parameters
    ----------
    beta_rad : float
        Bridle angle between chord and tether (or boom) [rad].
    """

    beta_rad: float
    code = LAW_FIXED
    name = "fixed"

    @property
    def fixed_beta_rad(self):
        return self.beta_rad

    def law_parameters(self, system, tables):
        return (float(self.beta_rad),)

    def describe(self):
        return f"fixed {math.degrees(self.beta_rad):.6g} deg"


@dataclass(frozen=True)
class AlphaTrackingBridle(BridleLaw):
    """beta set so that the angle of attack is a target: beta = alpha_target + gamma (``physics.laws``).

    The wing measures its inflow angle gamma (between the tether or boom and the apparent wind, a
    vane on the bridle) and commands beta at once; a bridle actuator (``BridleActuator``) follows
    the command with its lag and rate limit, so that alpha then departs from the target.

    Parameters
    ----------
    alpha_rad : float
        Target angle of attack [rad].
    """

    alpha_rad: float
    code = LAW_ALPHA
    name = "alpha-tracking"

    def law_parameters(self, system, tables):
        return (float(self.alpha_rad),)

    def describe(self):
        return f"alpha-tracking {math.degrees(self.alpha_rad):.6g} deg"


def as_law(bridle):
    """A bridle law from a law or a fixed angle [rad] (the schedules' shorthand)."""
    return bridle if isinstance(bridle, BridleLaw) else FixedBridle(float(bridle))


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


_TABLE_CACHE: "OrderedDict" = OrderedDict()
TABLE_CACHE_SIZE = 16  # tables kept per process, least recently used dropped (a 181 x 201 table is 0.3 MB)


@dataclass(frozen=True)
class TorqueMaxBridle(BridleLaw):
    """Quasi-static law: beta(theta, theta') maximising (sense=+1) or minimising (-1) the kite torque.

    The table is computed once per system and grid, and cached in the process.
    ``design_arm_m`` computes it for another arm length than the boom's (the thesis's
    Figs. 2.9-2.11 fit a 5 m arm); None uses the boom's own length.
    """

    sense: int = 1
    grid: BridleGrid = BridleGrid()
    design_arm_m: Optional[float] = None
    code = LAW_TABLE
    name = "torque-max"

    def describe(self):
        return "torque-maximising" if self.sense > 0 else "torque-minimising"

    def law_parameters(self, system, tables):
        return (float(tables.add(self.table(system))),)

    def table(self, system) -> BridleTable:
        """The precomputed table for a rigid-boom ``system`` (cached on what it depends on)."""
        arm = system.boom_length_m if self.design_arm_m is None else self.design_arm_m
        wing, wind = system.wing, system.wind
        inputs = (float(arm), float(wind.speed_m_s), float(wind.density_kg_m3), float(wing.area_m2),
                  float(wing.aspect_ratio), float(wing.span_efficiency), float(wing.lift_factor))
        key = (self.sense, self.grid, inputs, wing.polar.key)
        cached = _TABLE_CACHE.get(key)
        if cached is not None:
            _TABLE_CACHE.move_to_end(key)
            return cached
        g = self.grid
        th, om = g.theta_nodes(), g.theta_dot_nodes()
        beta = torque_table(th, om, float(self.sense), *inputs, wing.polar.alpha_rad, wing.polar.cl, wing.polar.cd)
        table = BridleTable(th, om, beta, self.sense)
        _TABLE_CACHE[key] = table
        while len(_TABLE_CACHE) > TABLE_CACHE_SIZE:
            _TABLE_CACHE.popitem(last=False)
        return table


BRIDLE_LAWS = {law.name: law for law in (FixedBridle, TorqueMaxBridle, AlphaTrackingBridle)}  # scenario name -> law
