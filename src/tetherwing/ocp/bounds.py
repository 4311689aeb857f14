"""The bounds of one problem, resolved from the settings and the scenario (no CasADi here)."""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass

from ..errors import InputError
from .settings import DEFAULT_BETA_RATE_DEG_S


@dataclass(frozen=True)
class Bounds:
    """Every bound of the problem, SI and radians; inf where there is none.

    Attributes
    ----------
    reel_speed_max_m_s, reel_accel_max_m_s2 : float
        |l'| and |l''| bounds.
    length_min_m, length_max_m : float
        Tether length bounds [m].
    tension_min_N, tension_max_N : float
        Tension bounds [N] (-inf: the tether may push).
    beta_rate_max_rad_s, alpha_max_rad, theta_max_rad : float
        |beta'| [rad s⁻¹], |alpha| and |theta| [rad] bounds.
    force_limit_N, power_limit_W : float
        The winch machine's force and power limits (inf without a winch model).
    sources : dict
        Where each bound came from (``option``, ``winch``, ``schedule``, ``simulated run``, ``actuator``, ...).
    """

    reel_speed_max_m_s: float
    reel_accel_max_m_s2: float
    length_min_m: float
    length_max_m: float
    tension_min_N: float
    tension_max_N: float
    beta_rate_max_rad_s: float
    alpha_max_rad: float
    theta_max_rad: float
    force_limit_N: float
    power_limit_W: float
    sources: dict

    def to_dict(self):
        out = {}
        for k, v in asdict(self).items():
            out[k] = None if isinstance(v, float) and math.isinf(v) else v
        return out


def schedule_reel_speed(schedule):
    """The largest |l'| of the schedule's phases other than a retraction [m s⁻¹] (0 for the boom)."""
    speeds = [abs(ph.reel_speed_m_s) for ph in schedule.phases if "retraction" not in ph.name]
    return max(speeds, default=0.0)


def _check_reel_acceleration(settings, winch, t_min, a_max, src):
    """Where the tension is bounded below, the reel acceleration must be bounded (one line if it is not).

    With T >= T_min and l'' free the problem has no optimum: l' chatters between its bounds from one interval
    to the next with tension spikes, and the power rises as the intervals grow (docs/optimal-control.md). A
    speed-loop winch bounds l'' by its own dynamics (|l''| <= 2 v_max / tau_w, or its acceleration limit); a
    prescribed drum needs --reel-accel-max. The speed model (l' piecewise constant) jumps where the bound cannot
    see it, so it is refused with a tension bound.
    """
    if winch.dynamic:
        if math.isinf(a_max):
            src["reel_accel_max_m_s2"] = "speed loop (|l''| <= 2 v_max / tau_w)"
        return
    if settings.reel_control == "speed":
        if math.isfinite(t_min):
            raise InputError("reel_control speed: l' jumps between intervals, an impulse of tension that the bound "
                             "tension_min cannot see; with the tension bounded expected --reel-control acceleration "
                             "or auto and --reel-accel-max")
        if math.isfinite(a_max):
            raise InputError("reel_accel_max: the speed model (reel_control speed, l' piecewise constant) has no l'' "
                             "to bound; expected --reel-control acceleration or auto")
        return
    if math.isfinite(t_min) and math.isinf(a_max):
        raise InputError("reel_accel_max: required where the tension is bounded below (tension_min "
                         f"{t_min:g} N): with l'' free the optimum chatters in l' and has no limit as the intervals "
                         "grow; expected --reel-accel-max > 0 m/s^2, or --tension-min free")


def resolve(settings, phys, schedule, run_lengths):
    """``Bounds`` of ``settings`` with its ``None`` filled in from the scenario.

    Parameters
    ----------
    settings : OcpSettings
    phys : OcpPhysics
    schedule : Schedule
        The scenario's own schedule (its reel speeds bound l' where no winch and no option does).
    run_lengths : (float, float) or None
        The tether lengths the scenario's simulated run flies, (min, max) [m].

    Raises
    ------
    InputError
        One line where bounds contradict each other (l_min >= l_max, v_max = 0 for a tethered wing, ...).
    """
    s = settings
    src = {}
    w = phys.winch

    def pick(name, option, scenario_value, scenario_source, fallback, fallback_source):
        if option is not None:
            src[name] = "option"
            value = float(option)
            if not math.isinf(scenario_value) and scenario_value < value:
                src[name] = scenario_source
                value = float(scenario_value)
            return value
        if not math.isinf(scenario_value):
            src[name] = scenario_source
            return float(scenario_value)
        src[name] = fallback_source
        return float(fallback)

    tether = not phys.boom
    if tether:
        v_max = pick("reel_speed_max_m_s", s.reel_speed_max_m_s, w.speed_limit_m_s, "winch",
                     schedule_reel_speed(schedule), "schedule (largest |l'| outside the retraction)")
        if not v_max > 0.0:
            raise InputError("reel_speed_max: the scenario's schedule never reels and no winch limit is given; "
                             "expected --reel-speed-max > 0 m/s")
        a_max = pick("reel_accel_max_m_s2", s.reel_accel_max_m_s2, w.accel_limit_m_s2, "winch", math.inf, "none")
        lo_run, hi_run = run_lengths if run_lengths is not None else (None, None)
        l_min = s.length_min_m if s.length_min_m is not None else lo_run
        l_max = s.length_max_m if s.length_max_m is not None else hi_run
        src["length_min_m"] = "option" if s.length_min_m is not None else "simulated run"
        src["length_max_m"] = "option" if s.length_max_m is not None else "simulated run"
        if l_min is None or l_max is None:
            raise InputError("length_min/length_max: the scenario's schedule did not complete, so the lengths it "
                             "flies are unknown; expected --length-min and --length-max")
        if not l_min < l_max:
            raise InputError(f"length_min {l_min:g} m and length_max {l_max:g} m: expected length_min < length_max")
        if s.tension_free:
            t_min = -math.inf
            src["tension_min_N"] = "free"
        else:
            t_min = float(s.tension_min_N)
            src["tension_min_N"] = "option"
        t_max = float(s.tension_max_N)
        src["tension_max_N"] = "option" if not math.isinf(t_max) else "none"
        if not t_min < t_max:
            raise InputError(f"tension_min {t_min:g} N and tension_max {t_max:g} N: expected tension_min < "
                             "tension_max")
        _check_reel_acceleration(s, w, t_min, a_max, src)
        force, power = w.force_limit_N, w.power_limit_W
    else:
        v_max = a_max = 0.0
        l_min = l_max = phys.boom_length_m
        t_min, t_max = -math.inf, math.inf
        force = power = math.inf
    rate = pick("beta_rate_max_rad_s", s.beta_rate_max_rad_s, phys.actuator_rate_rad_s, "actuator",
                math.radians(DEFAULT_BETA_RATE_DEG_S), "default")
    return Bounds(reel_speed_max_m_s=v_max, reel_accel_max_m_s2=a_max, length_min_m=float(l_min),
                  length_max_m=float(l_max), tension_min_N=t_min, tension_max_N=t_max, beta_rate_max_rad_s=rate,
                  alpha_max_rad=float(s.alpha_max_rad), theta_max_rad=float(s.theta_max_rad), force_limit_N=force,
                  power_limit_W=power, sources=src)
