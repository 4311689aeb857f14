"""Settings of a periodic optimal-control problem, checked in one line each (no CasADi here).

Every bound is in SI units and radians; ``None`` means "take it from the scenario" (``resolve``), ``inf``
means no bound. The defaults and where they come from:

- reel speed |l'| <= v_max: the winch's speed limit where one is modelled, else the largest |l'| of the
  scenario's schedule outside its retraction (the thesis's RRS: 12 m/s, its reel-in; its -200 m/s
  retraction is no reel speed a drum has);
- reel acceleration |l''| <= a_max: the winch's limit, else none; where neither a_max nor T_min bounds
  anything, l' is the control, piecewise constant (the thesis's model of a reel speed that jumps between
  phases), else l' is a state and l'' the control;
- tether length l_min <= l <= l_max: the range the scenario's own schedule flies (simulated);
- tension T >= 0 (a tether cannot push), no upper bound; ``tension_min=None`` after ``resolve`` is "free";
- bridle rate |beta'| <= 180 deg/s (the design note's choice; the actuator's rate limit where one is
  modelled, whichever is smaller);
- |alpha| <= 15 deg: Table B.1's last node before its drag jumps fourfold (stall);
- the half period (mirror symmetry), 100 intervals, 3 starts.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, replace
from typing import Optional

from ..errors import InputError

HORIZONS = ("half", "full")
BETA_CONTROLS = ("rate", "alpha", "stroke")
REEL_CONTROLS = ("auto", "speed", "acceleration")
DEFAULT_BETA_RATE_DEG_S = 180.0
DEFAULT_ALPHA_MAX_DEG = 15.0
MAX_INTERVALS = 2000
MAX_STARTS = 50


@dataclass(frozen=True)
class OcpSettings:
    """What the problem allows and how it is transcribed and solved.

    Attributes
    ----------
    horizon : {'half', 'full'}
        The mirror-symmetric half period (theta(T/2) = -theta(0), theta'(T/2) = -theta'(0), l(T/2) = l(0),
        beta(T/2) = -beta(0)) or the full period (every state periodic).
    intervals : int
        N, collocation intervals over the horizon (Radau, degree 3).
    beta_control : {'rate', 'alpha', 'stroke'}
        beta a state driven by its rate (the control, bounded: no chattering), alpha the control, or one
        constant beta per stroke (a decision parameter; half period, phase fixed at theta(0) = -stroke_theta).
    reel_control : {'auto', 'speed', 'acceleration'}
        l' the control (piecewise constant), or l' a state and l'' the control; ``auto``: acceleration where
        a_max is finite or the tension bounded below (a jump of l' takes an impulse of tension that the bound
        cannot see), else speed. A modelled speed-loop winch makes the speed command the control.
    reel_speed_max_m_s, reel_accel_max_m_s2 : float or None
        v_max [m s⁻¹] and a_max [m s⁻²].
    length_min_m, length_max_m : float or None
        Tether length bounds [m].
    tension_min_N : float or None or 'free'
        T_min [N]; ``'free'``: no lower bound (the thesis's tether may push).
    tension_max_N : float
        T_max [N].
    beta_rate_max_rad_s : float or None
        |beta'| bound [rad s⁻¹].
    alpha_max_rad : float
        |alpha| bound [rad]; also the smooth polar's range.
    theta_max_rad : float
        |theta| bound [rad] (inf: none).
    stroke_theta_rad : float or None
        ``stroke`` control: the stroke's end angle [rad] (default: the scenario's theta_end).
    period_guess_s : float or None
        The full period of the initial guess [s] (default: the simulated cycle's).
    starts : int
        Initial guesses tried (the simulated cycle, then scaled and perturbed ones).
    seed : int
        Seed of the perturbed guesses.
    max_iterations : int
        IPOPT's max_iter per start.
    time_limit_s : float
        IPOPT's max_wall_time per start [s].
    tolerance : float
        IPOPT's tol.
    """

    horizon: str = "half"
    intervals: int = 100
    beta_control: str = "rate"
    reel_control: str = "auto"
    reel_speed_max_m_s: Optional[float] = None
    reel_accel_max_m_s2: Optional[float] = None
    length_min_m: Optional[float] = None
    length_max_m: Optional[float] = None
    tension_min_N: object = 0.0
    tension_max_N: float = math.inf
    beta_rate_max_rad_s: Optional[float] = None
    alpha_max_rad: float = math.radians(DEFAULT_ALPHA_MAX_DEG)
    theta_max_rad: float = math.inf
    stroke_theta_rad: Optional[float] = None
    period_guess_s: Optional[float] = None
    starts: int = 3
    seed: int = 0
    max_iterations: int = 500
    time_limit_s: float = 600.0
    tolerance: float = 1e-8

    @property
    def half(self):
        return self.horizon == "half"

    @property
    def tension_free(self):
        return self.tension_min_N is None or self.tension_min_N == "free"

    def with_updates(self, **kw):
        return replace(self, **kw)

    def to_dict(self):
        """Every setting, JSON-ready (infinities as None: no bound)."""
        out = {}
        for k, v in asdict(self).items():
            out[k] = None if isinstance(v, float) and math.isinf(v) else v
        return out


def _number(name, value, low=None, high=None, low_open=False, allow_inf=False, unit=""):
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise InputError(f"{name}: expected a number, got a value of type {type(value).__name__}")
    v = float(value)
    if math.isnan(v) or (math.isinf(v) and not allow_inf):
        raise InputError(f"{name}: expected a finite number{unit}, got {v!r}")
    if low is not None and (v < low or (low_open and v == low)):
        raise InputError(f"{name}: expected {'>' if low_open else '>='} {low:g}{unit}, got {v:g}")
    if high is not None and v > high:
        raise InputError(f"{name}: expected <= {high:g}{unit}, got {v:g}")
    return v


def check(settings: OcpSettings):
    """Raise InputError (one line, naming the setting and its range) for a setting out of range or bounds
    that contradict each other; return ``settings``."""
    s = settings
    if s.horizon not in HORIZONS:
        raise InputError(f"horizon: expected one of {', '.join(HORIZONS)}, got {s.horizon!r}")
    if s.beta_control not in BETA_CONTROLS:
        raise InputError(f"beta_control: expected one of {', '.join(BETA_CONTROLS)}, got {s.beta_control!r}")
    if s.reel_control not in REEL_CONTROLS:
        raise InputError(f"reel_control: expected one of {', '.join(REEL_CONTROLS)}, got {s.reel_control!r}")
    if s.beta_control == "stroke" and not s.half:
        raise InputError("beta_control stroke: one constant beta per stroke is a half-period problem; "
                         "use the half period")
    for name, low, high in (("intervals", 4, MAX_INTERVALS), ("starts", 1, MAX_STARTS),
                            ("max_iterations", 1, 10**6)):
        v = getattr(s, name)
        if isinstance(v, bool) or not isinstance(v, int) or not low <= v <= high:
            raise InputError(f"{name}: expected an integer in [{low}, {high}], got {v!r}")
    if isinstance(s.seed, bool) or not isinstance(s.seed, int) or not 0 <= s.seed <= 2**32 - 1:
        raise InputError(f"seed: expected an integer in [0, {2**32 - 1}], got {s.seed!r}")
    if s.reel_speed_max_m_s is not None:
        _number("reel_speed_max_m_s", s.reel_speed_max_m_s, 0.0, low_open=True, allow_inf=True, unit=" m/s")
    if s.reel_accel_max_m_s2 is not None:
        _number("reel_accel_max_m_s2", s.reel_accel_max_m_s2, 0.0, low_open=True, allow_inf=True, unit=" m/s^2")
    lo = hi = None
    if s.length_min_m is not None:
        lo = _number("length_min_m", s.length_min_m, 0.0, low_open=True, unit=" m")
    if s.length_max_m is not None:
        hi = _number("length_max_m", s.length_max_m, 0.0, low_open=True, allow_inf=True, unit=" m")
    if lo is not None and hi is not None and not lo < hi:
        raise InputError(f"length_min_m {lo:g} m and length_max_m {hi:g} m: expected length_min_m < length_max_m")
    t_hi = _number("tension_max_N", s.tension_max_N, allow_inf=True, unit=" N")
    if not s.tension_free:
        t_lo = _number("tension_min_N", s.tension_min_N, unit=" N")
        if not t_lo < t_hi:
            raise InputError(f"tension_min_N {t_lo:g} N and tension_max_N {t_hi:g} N: expected "
                             "tension_min_N < tension_max_N")
    if s.beta_rate_max_rad_s is not None:
        _number("beta_rate_max", s.beta_rate_max_rad_s, 0.0, low_open=True, allow_inf=True, unit=" rad/s")
    _number("alpha_max", s.alpha_max_rad, 0.0, math.pi, low_open=True, unit=" rad")
    if not s.alpha_max_rad < math.pi:
        raise InputError("alpha_max: expected an angle below 180 deg")
    _number("theta_max", s.theta_max_rad, 0.0, low_open=True, allow_inf=True, unit=" rad")
    if s.stroke_theta_rad is not None:
        _number("stroke_theta", s.stroke_theta_rad, 0.0, math.pi, low_open=True, unit=" rad")
    if s.period_guess_s is not None:
        _number("period_guess_s", s.period_guess_s, 0.0, 1e5, low_open=True, unit=" s")
    _number("time_limit_s", s.time_limit_s, 0.0, low_open=True, allow_inf=True, unit=" s")
    _number("tolerance", s.tolerance, 0.0, 1.0, low_open=True)
    return s
