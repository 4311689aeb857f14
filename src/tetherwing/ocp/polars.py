"""The polars the optimal-control model flies: the simulator's linear table, and a smooth interpolant for the NLP.

The simulator interpolates the section's table linearly (``physics.polar``); its kinks at every node make
the NLP's derivatives jump, which Newton's method does not forgive. The NLP flies instead

**the interpolating cubic spline** (not-a-knot end conditions; C2) through every node of the table with
|alpha| <= alpha_max, and through the table's own (linear) value at +-alpha_max where that is not a node. It
passes through the table at every node and is smooth between them, so it differs from the table only
inside the segments, where the table is a straight line and the spline a cubic. So that IPOPT's iterates,
which may step outside the bound on alpha before they converge, meet a bounded smooth curve there, the
spline runs on beyond +-alpha_max through virtual nodes on the straight continuation of the table's end
segments (``EXTENSION_DEG`` further, at the end segments' spacing); these do not change the spline's values
inside the range by more than the deviation the report states, which is measured inside the range.

``SmoothPolar.deviation`` measures, on a 0.001 deg grid over [-alpha_max, alpha_max], the largest
difference from the linear table in c_l and c_d, and compares the largest C_L^3/C_D^2 of the 3D-corrected
polars (the Loyd point: Loyd's limit is proportional to it). The spline is scipy's ``make_interp_spline``
(k = 3) and CasADi's ``bspline`` interpolant on the same nodes, which are the same spline (tested).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..errors import InputError

EXTENSION_DEG = 45.0   # how far beyond +-alpha_max the spline continues the end segments [deg]
REPORT_STEP_DEG = 1e-3  # grid of the deviation report [deg]
SYMMETRY_TOL = 1e-12   # |c_l(a) + c_l(-a)| and |c_d(a) - c_d(-a)| below this at every node: a mirror-symmetric polar


def folded_nodes(polar):
    """The table's nodes as angles in (-pi, pi] [rad], sorted, with their c_l and c_d (one turn, no duplicate)."""
    a = np.asarray(polar.alpha_rad[:-1], dtype=float)  # the last node is the first one turn on
    folded = a - 2.0 * math.pi * np.ceil((a - math.pi) / (2.0 * math.pi))
    order = np.argsort(folded, kind="stable")
    return folded[order], np.asarray(polar.cl[:-1], dtype=float)[order], np.asarray(polar.cd[:-1], dtype=float)[order]


def linear_section_values(polar, alpha_rad):
    """The simulator's section coefficients (c_l, c_d) at angles [rad] (``physics.polar.interp_periodic``)."""
    a = np.atleast_1d(np.asarray(alpha_rad, dtype=float))
    nodes = polar.alpha_rad
    period = nodes[-1] - nodes[0]
    u = nodes[0] + np.mod(a - nodes[0], period)
    return np.interp(u, nodes, polar.cl), np.interp(u, nodes, polar.cd)


def mirror_symmetric(polar, alpha_max_rad):
    """Whether c_l is odd and c_d even in alpha over [-alpha_max, alpha_max] (the mirror half period needs it)."""
    grid = np.linspace(-alpha_max_rad, alpha_max_rad, 2001)
    nodes, _, _ = folded_nodes(polar)
    inside = nodes[np.abs(nodes) <= alpha_max_rad]
    grid = np.concatenate([grid, inside, -inside])
    cl, cd = linear_section_values(polar, grid)
    cl_m, cd_m = linear_section_values(polar, -grid)
    return bool(np.max(np.abs(cl + cl_m)) <= SYMMETRY_TOL and np.max(np.abs(cd - cd_m)) <= SYMMETRY_TOL)


def _merit(c_l2, c_d2, aspect_ratio, span_efficiency, lift_factor):
    """C_L^3 / C_D^2 of the 3D-corrected polar (``physics.loyd``)."""
    c_l = lift_factor * c_l2
    c_d = c_d2 + c_l * c_l / (math.pi * span_efficiency * aspect_ratio)
    return c_l ** 3 / (c_d * c_d)


@dataclass(frozen=True)
class PolarDeviation:
    """How far the smooth polar is from the linear table over [-alpha_max, alpha_max].

    Attributes
    ----------
    cl_max, cd_max : float
        Largest |c_l,smooth - c_l,table| and |c_d,smooth - c_d,table| [-], at ``cl_at_deg``, ``cd_at_deg``.
    merit_linear, merit_smooth : float
        Largest C_L^3/C_D^2 of the 3D-corrected table and of the smooth polar over the range [-].
    merit_linear_at_deg, merit_smooth_at_deg : float
        Where [deg].
    merit_ratio : float
        merit_smooth / merit_linear [-]: the smooth polar's Loyd limit over the table's.
    """

    cl_max: float
    cl_at_deg: float
    cd_max: float
    cd_at_deg: float
    merit_linear: float
    merit_linear_at_deg: float
    merit_smooth: float
    merit_smooth_at_deg: float
    merit_ratio: float

    def to_dict(self):
        return dict(self.__dict__)


class SmoothPolar:
    """The cubic spline through the table's nodes over [-alpha_max, alpha_max] (see the module docstring).

    Parameters
    ----------
    polar : models.Polar
        The scenario's section table.
    alpha_max_rad : float
        The largest |alpha| the problem allows [rad], in (0, pi).
    """

    kind = "cubic spline (not-a-knot) through the table's nodes"

    def __init__(self, polar, alpha_max_rad):
        if not 0.0 < alpha_max_rad < math.pi:
            raise InputError(f"alpha_max: expected an angle in (0, 180) deg, got {math.degrees(alpha_max_rad):g}")
        self.polar = polar
        self.alpha_max_rad = float(alpha_max_rad)
        self.grid_rad, self.cl_values, self.cd_values = self._nodes()
        from scipy.interpolate import make_interp_spline

        self._cl = make_interp_spline(self.grid_rad, self.cl_values, k=3)
        self._cd = make_interp_spline(self.grid_rad, self.cd_values, k=3)

    def _nodes(self):
        a_max = self.alpha_max_rad
        nodes, cl, cd = folded_nodes(self.polar)
        inside = np.abs(nodes) <= a_max * (1.0 + 1e-12)
        grid = list(nodes[inside])
        if len(grid) < 2:
            raise InputError(f"alpha_max: {math.degrees(a_max):g} deg holds fewer than 2 nodes of polar "
                             f"{self.polar.name!r}; expected a larger angle")
        # the table's own value at +-alpha_max where that is not a node
        for end in (-a_max, a_max):
            if min(abs(g - end) for g in grid) > 1e-9:
                grid.append(end)
        grid = np.array(sorted(grid))
        cl_g, cd_g = linear_section_values(self.polar, grid)
        # virtual nodes on the straight continuation of the end segments
        ext = math.radians(EXTENSION_DEG)
        left, right = [], []
        for side, (i0, i1) in (("left", (0, 1)), ("right", (-1, -2))):
            h = abs(grid[i0] - grid[i1])
            n = max(1, int(math.ceil(ext / h)))
            slope_l = (cl_g[i0] - cl_g[i1]) / (grid[i0] - grid[i1])
            slope_d = (cd_g[i0] - cd_g[i1]) / (grid[i0] - grid[i1])
            for k in range(1, n + 1):
                x = grid[i0] + (k * h if side == "right" else -k * h)
                (right if side == "right" else left).append(
                    (x, cl_g[i0] + slope_l * (x - grid[i0]), cd_g[i0] + slope_d * (x - grid[i0])))
        rows = sorted(left) + list(zip(grid, cl_g, cd_g)) + sorted(right)
        arr = np.array(rows)
        return arr[:, 0], arr[:, 1], arr[:, 2]

    def values(self, alpha_rad):
        """Section (c_l, c_d) of the spline at angles [rad] (numpy)."""
        a = np.asarray(alpha_rad, dtype=float)
        return self._cl(a), self._cd(a)

    def casadi_section(self):
        """alpha [rad] -> (c_l, c_d) as CasADi expressions: the same spline as a CasADi ``bspline`` interpolant."""
        import casadi as ca

        f_cl = ca.interpolant("cl_smooth", "bspline", [self.grid_rad.tolist()], self.cl_values.tolist())
        f_cd = ca.interpolant("cd_smooth", "bspline", [self.grid_rad.tolist()], self.cd_values.tolist())

        def section(alpha):
            return f_cl(alpha), f_cd(alpha)

        return section

    def deviation(self, aspect_ratio, span_efficiency, lift_factor=1.0):
        """``PolarDeviation`` of this spline from the linear table over [-alpha_max, alpha_max]."""
        n = int(round(2.0 * math.degrees(self.alpha_max_rad) / REPORT_STEP_DEG)) + 1
        grid = np.linspace(-self.alpha_max_rad, self.alpha_max_rad, n)
        cl_s, cd_s = self.values(grid)
        cl_t, cd_t = linear_section_values(self.polar, grid)
        i_l = int(np.argmax(np.abs(cl_s - cl_t)))
        i_d = int(np.argmax(np.abs(cd_s - cd_t)))
        m_s = _merit(cl_s, cd_s, aspect_ratio, span_efficiency, lift_factor)
        m_t = _merit(cl_t, cd_t, aspect_ratio, span_efficiency, lift_factor)
        j_s, j_t = int(np.argmax(m_s)), int(np.argmax(m_t))
        return PolarDeviation(
            cl_max=float(abs(cl_s[i_l] - cl_t[i_l])), cl_at_deg=float(math.degrees(grid[i_l])),
            cd_max=float(abs(cd_s[i_d] - cd_t[i_d])), cd_at_deg=float(math.degrees(grid[i_d])),
            merit_linear=float(m_t[j_t]), merit_linear_at_deg=float(math.degrees(grid[j_t])),
            merit_smooth=float(m_s[j_s]), merit_smooth_at_deg=float(math.degrees(grid[j_s])),
            merit_ratio=float(m_s[j_s] / m_t[j_t]))

    def describe(self):
        return (f"{self.kind} of polar {self.polar.name!r} over |alpha| <= {math.degrees(self.alpha_max_rad):g} deg "
                f"({int(np.sum(np.abs(self.grid_rad) <= self.alpha_max_rad + 1e-12))} nodes)")


def linear_casadi_section(polar):
    """alpha [rad] -> (c_l, c_d): the simulator's periodic linear table as CasADi expressions (for tests and
    replays on the exact polar; its kinks make it unfit for the NLP)."""
    import casadi as ca

    nodes = np.asarray(polar.alpha_rad, dtype=float)
    f_cl = ca.interpolant("cl_table", "linear", [nodes.tolist()], np.asarray(polar.cl, dtype=float).tolist())
    f_cd = ca.interpolant("cd_table", "linear", [nodes.tolist()], np.asarray(polar.cd, dtype=float).tolist())
    period = float(nodes[-1] - nodes[0])
    a0 = float(nodes[0])

    def section(alpha):
        x = alpha - a0
        u = a0 + x - period * ca.floor(x / period)
        return f_cl(u), f_cd(u)

    return section
