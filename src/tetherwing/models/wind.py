"""Wind histories: the free stream as a function of time, as small named objects.

Each gives the table the engines read (``table()``: the knots where its formula changes and one
formula per interval, ``physics.layout.WIND_*``), its values at given times (``at``) and its time
average (``mean_speed``). The wind is uniform in the plane of motion (thesis section 2.1); its
direction phi is measured from the thesis's downwind axis i towards +theta [rad].
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..physics.layout import N_WIND_COLUMNS, W_A, W_B, W_C, W_D, W_KIND, W_T_REF, WIND_EDC, WIND_EOG, WIND_LINEAR
from ..physics.wind import wind_at_times

_GAUSS_X, _GAUSS_W = np.polynomial.legendre.leggauss(12)  # exact for the linear pieces, 1e-13 on the gusts


def _row(kind, t_ref, a, b=0.0, c=0.0, d=0.0):
    row = np.zeros(N_WIND_COLUMNS)
    row[W_KIND], row[W_T_REF], row[W_A], row[W_B], row[W_C], row[W_D] = kind, t_ref, a, b, c, d
    return row


class WindHistory:
    """What every wind model provides (see the module docstring)."""

    name = "steady"

    def table(self):
        """(knots float64[n] [s], rows float64[n + 1, N_WIND_COLUMNS]); (empty, empty) for a steady wind.

        Built once per object (``_build_table``) and kept: a turbulent series has thousands of knots,
        and every ``at`` and the engines' plan read it.
        """
        cached = self.__dict__.get("_table")
        if cached is None:
            cached = self._build_table()  # writable: numba would compile the engine again for read-only arrays
            object.__setattr__(self, "_table", cached)  # frozen dataclasses: a cache, not a field
        return cached

    def _build_table(self):
        raise NotImplementedError

    def at(self, t_s):
        """(V [m s⁻¹], phi [rad]) at the times ``t_s`` [s] (arrays), by the engines' own formulas."""
        t = np.ascontiguousarray(np.atleast_1d(np.asarray(t_s, dtype=float)))
        knots, rows = self.table()
        if rows.shape[0] == 0:
            return np.full(t.shape, float(self.speed_m_s)), np.zeros(t.shape)
        speed, direction = np.empty(t.shape), np.empty(t.shape)
        wind_at_times(t, knots, rows, speed, direction)
        return speed, direction

    def mean_speed(self, t0_s, t1_s):
        """Time average of V over [t0, t1] [m s⁻¹] (Gauss-Legendre on each interval between knots)."""
        knots, rows = self.table()
        if rows.shape[0] == 0 or not t1_s > t0_s:
            return float(self.at([t0_s])[0][0])
        if rows.shape[0] == 1 and rows[0, W_KIND] == WIND_LINEAR and rows[0, W_B] == 0.0:
            return float(rows[0, W_A])  # constant: exactly its value
        edges = np.concatenate([[t0_s], knots[(knots > t0_s) & (knots < t1_s)], [t1_s]])
        mid, half = 0.5 * (edges[:-1] + edges[1:]), 0.5 * (edges[1:] - edges[:-1])
        # nodes strictly inside each (a, b): each interval's own formula, not the next one's at a knot
        nodes = mid[:, None] + half[:, None] * _GAUSS_X[None, :]
        speed = self.at(nodes.ravel())[0].reshape(nodes.shape)
        return float(np.sum(half * (speed @ _GAUSS_W))) / (t1_s - t0_s)

    def describe(self):
        return self.name


@dataclass(frozen=True)
class SteadyWind(WindHistory):
    """V_inf along i, for all time (the thesis)."""

    speed_m_s: float
    name = "steady"

    def _build_table(self):
        return np.zeros(0), np.zeros((0, N_WIND_COLUMNS))

    def describe(self):
        return f"steady {self.speed_m_s:g} m/s"


@dataclass(frozen=True, eq=False)
class WindSeries(WindHistory):
    """A series of (t, V, phi), linear between its points (``hold=False``: ramps, a file, turbulence) or held
    from each point to the next (``hold=True``: steps); the first value before it, the last after it.

    Parameters
    ----------
    t_s : ndarray
        Strictly increasing times [s].
    speed_m_s, direction_rad : ndarray
        V [m s⁻¹] and phi [rad] at those times.
    hold : bool
        Steps instead of ramps.
    label : str
        The scenario's name of the model (steps, ramps, file, turbulence).
    """

    t_s: np.ndarray
    speed_m_s: np.ndarray
    direction_rad: np.ndarray
    hold: bool = False
    label: str = "series"

    @property
    def name(self):
        return self.label

    def _build_table(self):
        t, v, phi = (np.asarray(x, dtype=float) for x in (self.t_s, self.speed_m_s, self.direction_rad))
        rows = [_row(WIND_LINEAR, t[0], v[0], 0.0, phi[0], 0.0)]
        for k in range(1, t.size):
            if self.hold:
                rows.append(_row(WIND_LINEAR, t[k - 1], v[k - 1], 0.0, phi[k - 1], 0.0))
            else:
                dt = t[k] - t[k - 1]
                rows.append(_row(WIND_LINEAR, t[k - 1], v[k - 1], (v[k] - v[k - 1]) / dt, phi[k - 1],
                                 (phi[k] - phi[k - 1]) / dt))
        rows.append(_row(WIND_LINEAR, t[-1], v[-1], 0.0, phi[-1], 0.0))
        return _merged(t, rows)

    def describe(self):
        return f"{self.label}: {len(self.t_s)} points over {self.t_s[-1] - self.t_s[0]:g} s"


@dataclass(frozen=True)
class ExtremeOperatingGust(WindHistory):
    """IEC 61400-1 extreme operating gust on V_inf from ``start_s`` for ``duration_s`` (docs/wind.md)."""

    speed_m_s: float
    start_s: float
    duration_s: float
    gust_m_s: float
    name = "eog"

    def _build_table(self):
        steady = _row(WIND_LINEAR, 0.0, self.speed_m_s)
        gust = _row(WIND_EOG, self.start_s, self.speed_m_s, self.gust_m_s, self.duration_s, 0.0)
        return np.array([self.start_s, self.start_s + self.duration_s]), np.array([steady, gust, steady])

    def describe(self):
        return f"EOG of {self.gust_m_s:.4g} m/s on {self.speed_m_s:g} m/s from {self.start_s:g} s for {self.duration_s:g} s"


@dataclass(frozen=True)
class ExtremeDirectionChange(WindHistory):
    """IEC 61400-1 extreme direction change by ``change_rad`` from ``start_s`` over ``duration_s``."""

    speed_m_s: float
    start_s: float
    duration_s: float
    change_rad: float
    name = "edc"

    def _build_table(self):
        before = _row(WIND_LINEAR, 0.0, self.speed_m_s)
        change = _row(WIND_EDC, self.start_s, self.speed_m_s, self.change_rad, self.duration_s, 0.0)
        after = _row(WIND_LINEAR, 0.0, self.speed_m_s, 0.0, self.change_rad, 0.0)
        return np.array([self.start_s, self.start_s + self.duration_s]), np.array([before, change, after])

    def describe(self):
        return (f"EDC of {math.degrees(self.change_rad):.4g} deg at {self.speed_m_s:g} m/s from {self.start_s:g} s "
                f"over {self.duration_s:g} s")


def _merged(knots, rows):
    """Drop the knots where the formula does not change (a constant stretch of a series), so that a series
    that never changes is one row without knots: the engines step as in a steady wind."""
    keep_knots, keep_rows = [], [rows[0]]
    for k, t_k in enumerate(knots):
        a, b = keep_rows[-1], rows[k + 1]
        same = (a[W_KIND] == b[W_KIND] == WIND_LINEAR and a[W_B] == b[W_B] == 0.0 and a[W_D] == b[W_D] == 0.0
                and a[W_A] == b[W_A] and a[W_C] == b[W_C])
        if not same:
            keep_knots.append(t_k)
            keep_rows.append(b)
    return np.asarray(keep_knots, dtype=float), np.asarray(keep_rows)
