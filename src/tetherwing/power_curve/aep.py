"""Annual energy production (AEP) of a power curve in a distribution of wind speeds.

A power curve is a list of wind speeds v_i [m s⁻¹] with the cycle-averaged power P_i [W] that
the system delivers there. Its energy in an average year is

    AEP = H ∫ P(v) f(v) dv                         (a continuous distribution, density f)
    AEP = Σ_j P(u_j) h_j                           (a histogram: bin centres u_j, hours h_j)

with H the hours of a year (8766 h: 365.25 days) and h_j = H w_j / Σ w the bin's share of it.

Conventions
-----------
* P(v) is linear between the points of the curve and zero below the first and above the last
  point: the curve's first and last speeds are its cut-in and cut-out as given.
* A point whose power is NaN (no feasible operation at that speed) counts as zero power: the
  curve runs linearly to zero at that speed. Such speeds are listed in the result
  (``missing_speeds_m_s``), so that a gap is never silent.
* Negative power (a system that consumes more than it produces at some speeds) is kept, not
  clipped: the AEP is the net energy.
* Over a Weibull or Rayleigh distribution the integral is exact for the piecewise-linear curve:
  each segment needs the probability mass and the first moment of the distribution over the
  segment, both in closed form (regularised incomplete gamma function for the Weibull, error
  function for the Rayleigh).
"""

from __future__ import annotations

import csv
import math
from dataclasses import dataclass, field
from typing import Optional

import numpy as np
from scipy import special

from ..errors import InputError, shown
from ..io.reading import read_user_text

HOURS_PER_YEAR = 8766.0          # 365.25 days [h]
MAX_POINTS = 100_000             # points of a power curve, rows of a histogram
K_MIN, K_MAX = 0.1, 100.0        # Weibull shapes: wind is 1-4; below 0.1, Gamma(1 + 1/k) leaves the float range
MAX_SPEED_M_S = 1000.0           # largest Weibull scale or Rayleigh mean [m s⁻¹]
WEIGHT_COLUMNS = ("hours", "frequency")


def _readonly(values):
    a = np.array(values, dtype=float)
    a.setflags(write=False)
    return a




def _number_in(name, value, low, high, low_open=False):
    """``value`` as a float in [low, high] (or (low, high] with ``low_open``), else one InputError line."""
    ok = isinstance(value, (int, float, np.number)) and not isinstance(value, bool)
    x = float(value) if ok else math.nan
    inside = (low < x if low_open else low <= x) and x <= high
    if not inside:
        bracket = "(" if low_open else "["
        raise InputError(f"{name}: expected a number in {bracket}{low:g}, {high:g}], got {shown(value)}")
    return x


def _float_vector(name, values):
    try:
        a = np.asarray(values, dtype=float)
    except (TypeError, ValueError):
        raise InputError(f"{name}: expected a list of numbers") from None
    if a.ndim != 1:
        raise InputError(f"{name}: expected a one-dimensional list of numbers, got {a.ndim} dimensions")
    return a


def _check_speeds(name, v):
    """Speeds finite, >= 0, strictly increasing: one InputError line naming the first bad entry."""
    bad = np.flatnonzero(~np.isfinite(v) | (v < 0))
    if bad.size:
        raise InputError(f"{name}[{bad[0]}]: expected a finite speed >= 0 [m/s], got {v[bad[0]]!r}")
    down = np.flatnonzero(np.diff(v) <= 0)
    if down.size:
        i = down[0] + 1
        raise InputError(f"{name}[{i}]: expected speeds strictly increasing, got {v[i]!r} after {v[i - 1]!r}")


def checked_curve(speeds_m_s, power_W):
    """The power curve as two float arrays, validated.

    Parameters
    ----------
    speeds_m_s : array_like
        Wind speeds [m s⁻¹]: 1 to 100000 of them, finite, >= 0, strictly increasing (a curve of one
        point is that point: zero power at every other speed).
    power_W : array_like
        Power at each speed [W]: finite, or NaN where no feasible operation exists.

    Returns
    -------
    speeds, power : ndarray
    """
    v = _float_vector("speeds_m_s", speeds_m_s)
    p = _float_vector("power_W", power_W)
    if not 1 <= v.size <= MAX_POINTS:
        raise InputError(f"speeds_m_s: expected 1 to {MAX_POINTS} points, got {v.size}")
    if p.size != v.size:
        raise InputError(f"power_W: expected one power per speed ({v.size}), got {p.size}")
    _check_speeds("speeds_m_s", v)
    bad = np.flatnonzero(np.isinf(p))
    if bad.size:
        raise InputError(f"power_W[{bad[0]}]: expected a finite power [W] or NaN (infeasible), got {p[bad[0]]!r}")
    return v, p


def _zero_missing(p):
    return np.where(np.isnan(p), 0.0, p)


class _ExponentialTail:
    """What a distribution with P(V > v) = exp(-x(v)) shares: its cdf and interval masses from ``_x``.

    Each distribution writes its own x(v) (and its density and moments in its own closed forms).
    """

    def cdf(self, v):
        """Probability that the wind speed is at most ``v`` [-]."""
        return np.where(np.isnan(v), np.nan, -np.expm1(-self._x(v)))[()]

    def interval_mass(self, a, b):
        """Probability of a < V <= b [-], for 0 <= a <= b (b may be inf)."""
        xa, xb = self._x(a), self._x(b)
        with np.errstate(invalid="ignore"):
            # exp(-xa) (1 - exp(-(xb - xa))): no cancellation in either tail
            gap = np.where(np.isinf(xb), np.inf, xb - xa)
        return np.exp(-xa) * -np.expm1(-gap)


@dataclass(frozen=True)
class Weibull(_ExponentialTail):
    """Weibull distribution of wind speeds, f(v) = (k/c) (v/c)^(k-1) exp(-(v/c)^k) for v >= 0.

    Parameters
    ----------
    k : float
        Shape [-], in [0.1, 100].
    c : float
        Scale [m s⁻¹], in (0, 1000].
    """

    k: float
    c: float

    def __post_init__(self):
        object.__setattr__(self, "k", _number_in("Weibull k", self.k, K_MIN, K_MAX))
        object.__setattr__(self, "c", _number_in("Weibull c", self.c, 0.0, MAX_SPEED_M_S, low_open=True))

    @property
    def mean_m_s(self):
        """Mean wind speed c Γ(1 + 1/k) [m s⁻¹]."""
        return self.c * special.gamma(1.0 + 1.0 / self.k)

    def _x(self, v):
        return (np.maximum(np.asarray(v, dtype=float), 0.0) / self.c) ** self.k

    def pdf(self, v):
        """Probability density at ``v`` [s m⁻¹]; 0 below 0."""
        v = np.asarray(v, dtype=float)
        u = np.where(v > 0, v, 1.0) / self.c
        with np.errstate(over="ignore", divide="ignore"):
            # in logarithms: (v/c)^(k-1) overflows for large k where exp(-(v/c)^k) is already 0
            f = np.exp(math.log(self.k / self.c) + (self.k - 1.0) * np.log(u) - u ** self.k)
        at_zero = math.inf if self.k < 1 else (1.0 / self.c if self.k == 1 else 0.0)
        f = np.where(v > 0, f, np.where(v == 0, at_zero, 0.0))
        return np.where(np.isnan(v), np.nan, f)[()]

    def interval_moment(self, a, b):
        """First moment ∫_a^b v f(v) dv [m s⁻¹], for 0 <= a <= b (b may be inf)."""
        s = 1.0 + 1.0 / self.k
        xa, xb = self._x(a), self._x(b)
        # the upper tail by the complementary function, where P(s, x) is near 1
        upper = xa > s
        lower_part = special.gammainc(s, xb) - special.gammainc(s, xa)
        upper_part = special.gammaincc(s, xa) - special.gammaincc(s, xb)
        return self.c * special.gamma(s) * np.where(upper, upper_part, lower_part)

    def describe(self):
        """One line: the distribution and its mean."""
        return f"Weibull k = {self.k:g} [-], c = {self.c:g} m/s (mean {self.mean_m_s:.4g} m/s)"


@dataclass(frozen=True)
class Rayleigh(_ExponentialTail):
    """Rayleigh distribution of wind speeds with mean ``mean_m_s``: the Weibull with k = 2, c = 2 mean / √π.

    Written with its own closed forms, f(v) = (π v / 2 m²) exp(-π v² / 4 m²), so that it checks
    the Weibull's rather than repeating them.

    Parameters
    ----------
    mean_m_s : float
        Mean wind speed m [m s⁻¹], in (0, 1000].
    """

    mean_m_s: float

    def __post_init__(self):
        object.__setattr__(self, "mean_m_s",
                           _number_in("Rayleigh mean_m_s", self.mean_m_s, 0.0, MAX_SPEED_M_S, low_open=True))

    @property
    def k(self):
        """Weibull shape [-]: 2."""
        return 2.0

    @property
    def c(self):
        """Weibull scale 2 m / √π [m s⁻¹]."""
        return 2.0 * self.mean_m_s / math.sqrt(math.pi)

    @property
    def sigma_m_s(self):
        """Rayleigh parameter σ = m √(2/π) [m s⁻¹]."""
        return self.mean_m_s * math.sqrt(2.0 / math.pi)

    def _x(self, v):
        return np.maximum(np.asarray(v, dtype=float), 0.0) ** 2 / (2.0 * self.sigma_m_s ** 2)

    def pdf(self, v):
        """Probability density at ``v`` [s m⁻¹]; 0 below 0."""
        v = np.asarray(v, dtype=float)
        f = np.where(v > 0, v / self.sigma_m_s ** 2 * np.exp(-self._x(v)), 0.0)
        return np.where(np.isnan(v), np.nan, f)[()]

    def interval_moment(self, a, b):
        """First moment ∫_a^b v f(v) dv [m s⁻¹], for 0 <= a <= b (b may be inf).

        By parts: [-v exp(-x)]_a^b + σ √(π/2) (erf(b / σ√2) - erf(a / σ√2)), x = v² / 2σ².
        """
        a = np.maximum(np.asarray(a, dtype=float), 0.0)
        b = np.asarray(b, dtype=float)
        sig = self.sigma_m_s
        za, zb = a / (sig * math.sqrt(2.0)), b / (sig * math.sqrt(2.0))
        with np.errstate(invalid="ignore"):
            tail_b = np.where(np.isinf(b), 0.0, b * np.exp(-self._x(b)))  # v exp(-x) -> 0 as v -> inf
        # erf differences by erfc in the upper tail, where erf is near 1
        d_erf = np.where(za > 1.0, special.erfc(za) - special.erfc(zb), special.erf(zb) - special.erf(za))
        return a * np.exp(-self._x(a)) - tail_b + sig * math.sqrt(math.pi / 2.0) * d_erf

    def describe(self):
        """One line: the distribution and its Weibull parameters."""
        return f"Rayleigh mean {self.mean_m_s:g} m/s (Weibull k = 2, c = {self.c:.4g} m/s)"


@dataclass(frozen=True, eq=False)
class Histogram:
    """A histogram of wind speeds: bin centres with hours or frequencies, normalised to frequencies.

    Bin edges are the midpoints between neighbouring centres; the first and the last bin are
    symmetric about their centres (the first edge is clipped at 0 m s⁻¹, where speeds end). A
    histogram of one bin is a point mass at its centre. The density is uniform within a bin;
    the AEP, however, evaluates the power curve at the centres only (see ``annual_energy``).

    Parameters
    ----------
    speeds_m_s : array_like
        Bin centres [m s⁻¹]: 1 to 100000, finite, >= 0, strictly increasing.
    weights : array_like
        Hours [h] or frequencies [-] per bin: finite, >= 0, with a positive sum.
    label : str
        Where the histogram came from, for ``describe``.
    """

    speeds_m_s: np.ndarray
    weights: np.ndarray
    label: str = ""
    frequencies: np.ndarray = field(init=False, repr=False)
    edges_m_s: np.ndarray = field(init=False, repr=False)

    def __post_init__(self):
        v = _float_vector("Histogram speeds_m_s", self.speeds_m_s)
        w = _float_vector("Histogram weights", self.weights)
        if not 1 <= v.size <= MAX_POINTS:
            raise InputError(f"Histogram speeds_m_s: expected 1 to {MAX_POINTS} bins, got {v.size}")
        if w.size != v.size:
            raise InputError(f"Histogram weights: expected one weight per bin ({v.size}), got {w.size}")
        _check_speeds("Histogram speeds_m_s", v)
        bad = np.flatnonzero(~np.isfinite(w) | (w < 0))
        if bad.size:
            raise InputError(f"Histogram weights[{bad[0]}]: expected a finite number >= 0, got {w[bad[0]]!r}")
        total = w.sum()
        if not total > 0 or not math.isfinite(total):
            raise InputError(f"Histogram weights: expected a finite positive sum, got {total!r}")
        if v.size == 1:
            edges = np.array([v[0], v[0]])
        else:
            mid = 0.5 * (v[1:] + v[:-1])
            edges = np.concatenate([[max(0.0, v[0] - (mid[0] - v[0]))], mid, [v[-1] + (v[-1] - mid[-1])]])
        object.__setattr__(self, "speeds_m_s", _readonly(v))
        object.__setattr__(self, "weights", _readonly(w))
        object.__setattr__(self, "frequencies", _readonly(w / total))
        object.__setattr__(self, "edges_m_s", _readonly(edges))

    @property
    def mean_m_s(self):
        """Mean of the bin centres, weighted [m s⁻¹]."""
        return float(self.frequencies @ self.speeds_m_s)

    def pdf(self, v):
        """Probability density at ``v`` [s m⁻¹]: the bin's frequency over its width (inf for a point mass)."""
        v = np.asarray(v, dtype=float)
        e = self.edges_m_s
        i = np.clip(np.searchsorted(e, v, side="right") - 1, 0, self.speeds_m_s.size - 1)
        width = e[i + 1] - e[i]
        inside = (v >= e[0]) & (v <= e[-1])
        with np.errstate(divide="ignore"):
            f = np.where(width > 0, self.frequencies[i] / np.where(width > 0, width, 1.0), np.inf)
        return np.where(np.isnan(v), np.nan, np.where(inside, f, 0.0))[()]

    def cdf(self, v):
        """Probability that the wind speed is at most ``v`` [-]: linear within each bin."""
        v = np.asarray(v, dtype=float)
        if self.speeds_m_s.size == 1:
            return np.where(np.isnan(v), np.nan, np.where(v >= self.speeds_m_s[0], 1.0, 0.0))[()]
        cumulative = np.concatenate([[0.0], np.cumsum(self.frequencies)])
        return np.where(np.isnan(v), np.nan, np.clip(np.interp(v, self.edges_m_s, cumulative), 0.0, 1.0))[()]

    def describe(self):
        """One line: bins, range, mean and how the edges are formed."""
        where = f" ({self.label})" if self.label else ""
        return (f"histogram{where} of {self.speeds_m_s.size} bins, centres {self.speeds_m_s[0]:g} to "
                f"{self.speeds_m_s[-1]:g} m/s (mean {self.mean_m_s:.4g} m/s); edges at the midpoints between "
                "centres, first and last bins symmetric about their centres")


@dataclass(frozen=True, eq=False)
class AnnualEnergy:
    """The energy of a power curve in a year of a wind distribution.

    Attributes
    ----------
    aep_Wh : float
        Annual energy production [Wh] (net: negative power is kept).
    mean_power_W : float
        aep_Wh / hours_per_year [W].
    rated_power_W : float or None
        Power the capacity factor is taken against [W]: as given, else the curve's maximum; None when
        none was given and the curve never delivers (its maximum is not positive).
    capacity_factor : float or None
        mean_power_W / rated_power_W [-]; None where there is no rated power, or the curve consumes
        on average (mean_power_W < 0).
    hours_per_year : float
        [h].
    distribution : str
        The distribution's ``describe()``.
    missing_speeds_m_s : tuple of float
        Speeds whose power was NaN (no feasible operation), counted as zero power [m s⁻¹].
    bin_low_m_s, bin_high_m_s : ndarray
        Bins of the contributions [m s⁻¹]: the segments between the curve's points for a
        continuous distribution, the histogram's bins for a Histogram.
    bin_hours : ndarray
        Hours of a year in each bin [h].
    bin_energy_Wh : ndarray
        Energy from each bin [Wh]; they sum to ``aep_Wh``.
    hours_outside_curve : float
        Hours with a wind below the first or above the last speed of the curve, at zero power [h].
    """

    aep_Wh: float
    mean_power_W: float
    rated_power_W: Optional[float]
    capacity_factor: Optional[float]
    hours_per_year: float
    distribution: str
    missing_speeds_m_s: tuple
    bin_low_m_s: np.ndarray
    bin_high_m_s: np.ndarray
    bin_hours: np.ndarray
    bin_energy_Wh: np.ndarray
    hours_outside_curve: float

    @property
    def aep_MWh(self):
        """Annual energy production [MWh]."""
        return self.aep_Wh / 1e6

    def to_dict(self):
        """Plain numbers and lists (for YAML or JSON), units in the key names."""
        return {
            "aep_Wh": self.aep_Wh,
            "aep_MWh": self.aep_MWh,
            "mean_power_W": self.mean_power_W,
            "rated_power_W": self.rated_power_W,
            "capacity_factor": self.capacity_factor,
            "hours_per_year": self.hours_per_year,
            "distribution": self.distribution,
            "missing_speeds_m_s": list(self.missing_speeds_m_s),
            "hours_outside_curve": self.hours_outside_curve,
            "bins": [{"low_m_s": float(lo), "high_m_s": float(hi), "hours": float(h), "energy_Wh": float(e)}
                     for lo, hi, h, e in zip(self.bin_low_m_s, self.bin_high_m_s, self.bin_hours,
                                             self.bin_energy_Wh)],
        }


def _continuous_bins(v, p, dist, hours):
    """Per-segment hours and energy of the piecewise-linear curve, exactly.

    On [a, b], P(v) = (P_a (b - v) + P_b (v - a)) / (b - a), so the segment's energy per hour is
    P_a w_a + P_b w_b with w_b = (M - a F) / (b - a), w_a = F - w_b, where F and M are the
    distribution's mass and first moment over the segment.
    """
    a, b = v[:-1], v[1:]
    mass = dist.interval_mass(a, b)
    moment = dist.interval_moment(a, b)
    # 0 <= w_b <= F exactly; the clip removes what rounding put outside, so that both weights are
    # >= 0 and the AEP is monotone in the power to the last bit
    w_hi = np.clip((moment - a * mass) / (b - a), 0.0, mass)
    w_lo = mass - w_hi
    energy = hours * (p[:-1] * w_lo + p[1:] * w_hi)
    outside = dist.interval_mass(0.0, v[0]) + dist.interval_mass(v[-1], math.inf)
    return a, b, hours * mass, energy, hours * float(outside)


def _histogram_bins(v, p, hist, hours):
    """Per-bin hours and energy: P at each centre (linear, zero outside the curve) times the bin's hours."""
    u = hist.speeds_m_s
    inside = (u >= v[0]) & (u <= v[-1])
    power = np.where(inside, np.interp(u, v, p), 0.0)
    bin_hours = hours * hist.frequencies
    e = hist.edges_m_s
    return e[:-1], e[1:], bin_hours, power * bin_hours, float(bin_hours[~inside].sum())


def annual_energy(speeds_m_s, power_W, distribution, *, hours_per_year=HOURS_PER_YEAR, rated_power_W=None):
    """Annual energy production of a power curve in a wind distribution.

    The power curve is linear between its points and zero below the first and above the last
    speed (cut-in and cut-out as given). Points whose power is NaN (speeds where no feasible
    operation exists) count as zero power and are reported in ``missing_speeds_m_s``. Negative
    power is kept, not clipped: the AEP is the net energy of a system that may consume at some
    speeds.

    Over a Weibull or Rayleigh distribution the integral H ∫ P f dv is exact for the
    piecewise-linear curve (closed-form mass and first moment per segment). Over a Histogram it
    is Σ P(u_j) h_j, P interpolated linearly at the bin centres u_j, h_j the bin's frequency
    times ``hours_per_year``.

    Parameters
    ----------
    speeds_m_s : array_like
        Wind speeds of the curve [m s⁻¹]: 1 to 100000, finite, >= 0, strictly increasing.
    power_W : array_like
        Cycle-averaged power at each speed [W]; NaN where infeasible.
    distribution : Weibull, Rayleigh or Histogram
    hours_per_year : float
        Hours of the year [h], > 0; 8766 (365.25 days) by default.
    rated_power_W : float, optional
        Power the capacity factor is taken against [W], > 0; the curve's maximum by default (no
        capacity factor, None, when that is not positive).

    Returns
    -------
    AnnualEnergy
    """
    v, p = checked_curve(speeds_m_s, power_W)
    hours = _number_in("hours_per_year", hours_per_year, 0.0, 1e6, low_open=True)
    p0 = _zero_missing(p)
    if isinstance(distribution, Histogram):
        low, high, bin_hours, energy, outside = _histogram_bins(v, p0, distribution, hours)
    elif isinstance(distribution, (Weibull, Rayleigh)):
        low, high, bin_hours, energy, outside = _continuous_bins(v, p0, distribution, hours)
    else:
        raise InputError(f"distribution: expected a Weibull, Rayleigh or Histogram, got {shown(distribution)}")
    if rated_power_W is None:
        rated = float(p0.max()) if p0.max() > 0 else None  # a curve that never delivers has no capacity
    else:
        rated = _number_in("rated_power_W", rated_power_W, 0.0, 1e15, low_open=True)
    aep = float(energy.sum())
    if not math.isfinite(aep):
        raise InputError("power_W: the annual energy of these powers exceeds the float range; expected powers "
                         "a machine can deliver")
    mean = aep / hours
    # a net consumer has no capacity factor (a negative share of its rating means nothing)
    cf = None if rated is None or mean < 0 else mean / rated
    return AnnualEnergy(
        aep_Wh=aep, mean_power_W=mean, rated_power_W=rated, capacity_factor=cf,
        hours_per_year=hours, distribution=distribution.describe(),
        missing_speeds_m_s=tuple(float(x) for x in v[np.isnan(p)]),
        bin_low_m_s=_readonly(low), bin_high_m_s=_readonly(high), bin_hours=_readonly(bin_hours),
        bin_energy_Wh=_readonly(energy), hours_outside_curve=outside)


def parse_weibull(text, option="--weibull"):
    """``"K,C"`` from the command line as a Weibull; ``option`` names the option in errors."""
    expected = (f"{option}: expected K,C with {K_MIN:g} <= K <= {K_MAX:g} [-] and 0 < C <= {MAX_SPEED_M_S:g} "
                "[m/s], e.g. 2,8")  # the text itself is never quoted
    parts = text.split(",") if isinstance(text, str) else []
    if len(parts) != 2:
        raise InputError(expected)
    try:
        k, c = float(parts[0]), float(parts[1])
    except ValueError:
        raise InputError(expected) from None
    if not (K_MIN <= k <= K_MAX and 0 < c <= MAX_SPEED_M_S):  # also refuses NaN
        raise InputError(expected)
    return Weibull(k, c)


def parse_rayleigh(text, option="--rayleigh"):
    """``"MEAN"`` from the command line as a Rayleigh; ``option`` names the option in errors."""
    expected = f"{option}: expected MEAN with 0 < MEAN <= {MAX_SPEED_M_S:g} [m/s], e.g. 6.5"
    try:
        mean = float(text)
    except (TypeError, ValueError):
        raise InputError(expected) from None
    if not 0 < mean <= MAX_SPEED_M_S:
        raise InputError(expected)
    return Rayleigh(mean)


def _csv_rows(text, label):
    """(line number, stripped fields) of every line that is neither blank nor a ``#`` comment."""
    rows = []
    for n, line in enumerate(text.splitlines(), start=1):
        if not line.strip() or line.lstrip().startswith("#"):
            continue
        try:
            fields = next(csv.reader([line]))
        except csv.Error:
            raise InputError(f"{label}: line {n} is not CSV; expected comma-separated values") from None
        rows.append((n, [f.strip() for f in fields]))
    return rows


def _header(rows, label):
    want = "expected a header speed_m_s,hours or speed_m_s,frequency"
    if not rows:
        raise InputError(f"{label}: the file is empty; {want} and 1 to {MAX_POINTS} rows")
    n, header = rows[0]
    weight_cols = [c for c in WEIGHT_COLUMNS if c in header]
    if "speed_m_s" not in header or len(weight_cols) != 1:
        raise InputError(f"{label}: line {n} is not a header with speed_m_s and one of hours, frequency; {want}")
    for col in ("speed_m_s", weight_cols[0]):
        if header.count(col) > 1:
            raise InputError(f"{label}: line {n}: column {col} appears twice; {want}")
    return header.index("speed_m_s"), header.index(weight_cols[0]), weight_cols[0]


def _cell(label, n, fields, index, column, low_text):
    """One number of the table; the message names the line and column, never the cell's text."""
    if index >= len(fields):
        raise InputError(f"{label}: line {n} has {len(fields)} fields, no {column}; expected a value in each column")
    try:
        x = float(fields[index])
    except ValueError:
        raise InputError(f"{label}: line {n}, column {column}: not a number; expected a finite number "
                         f"{low_text}") from None
    if not math.isfinite(x) or x < 0:
        raise InputError(f"{label}: line {n}, column {column}: {'negative' if x < 0 else 'not finite'}; "
                         f"expected a finite number {low_text}")
    return x


def parse_histogram_csv(text, label):
    """A Histogram from CSV text; ``label`` names the file in every message (see ``read_histogram``)."""
    rows = _csv_rows(text, label)
    i_speed, i_weight, weight_col = _header(rows, label)
    data = rows[1:]
    if not 1 <= len(data) <= MAX_POINTS:
        raise InputError(f"{label}: {len(data)} rows after the header; expected 1 to {MAX_POINTS} rows")
    speeds, weights = [], []
    for k, (n, fields) in enumerate(data):
        v = _cell(label, n, fields, i_speed, "speed_m_s", ">= 0 [m/s]")
        if k and v <= speeds[-1]:
            raise InputError(f"{label}: line {n}, column speed_m_s: not above the previous row's (line "
                             f"{data[k - 1][0]}); expected strictly increasing speeds")
        speeds.append(v)
        unit = "[h]" if weight_col == "hours" else "[-]"
        weights.append(_cell(label, n, fields, i_weight, weight_col, f">= 0 {unit}"))
    try:
        total = math.fsum(weights)
    except OverflowError:  # e.g. two rows of 1e308 hours: each a float, their sum not
        total = math.inf
    if not total > 0 or not math.isfinite(total):
        raise InputError(f"{label}: column {weight_col} sums to {'0' if total == 0 else 'more than a float'}; "
                         "expected a positive, finite sum")
    return Histogram(speeds, weights, label=label)


def read_histogram(path, what=None):
    """A wind-speed histogram from a CSV file with columns ``speed_m_s`` and ``hours`` or ``frequency``.

    The file is read with the bounded reader (regular files only, at most 4 MiB, UTF-8); blank
    lines and lines starting with ``#`` are skipped; other columns are ignored. Every problem is
    one InputError line naming the file as given, the line and the column and the accepted
    range: speeds finite, >= 0, strictly increasing; weights finite, >= 0 with a positive sum;
    1 to 100000 rows. The file's text is never quoted.

    Parameters
    ----------
    path : str or Path
        The CSV file.
    what : str, optional
        How messages name the file; ``"wind histogram <path>"`` by default.

    Returns
    -------
    Histogram
    """
    label = what or f"wind histogram {path}"
    return parse_histogram_csv(read_user_text(path, label), label)
