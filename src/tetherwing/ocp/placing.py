"""What places an optimum: schedules run under the optimum's own bounds, Loyd's limit and the upper bound (no CasADi).

The optimum is the best any control can do under its bounds, so a schedule compares with it like for like
only under the same bounds. ``compare_schedules`` runs, through the simulator:

- the scenario's own schedule as given (the headline the scenario reports);
- under the optimum's bounds: the scenario's own schedule, the thesis's schedule (the published preset the
  scenario derives from, ``thesis_preset_of``), the tuned schedule where a ``-tuned`` preset exists
  (``tuned_preset_of``), and alpha-tracking at the angle of attack that maximises C_L^3 / C_D^2 (with the
  tether's drag at the run's mean length where the scenario has one: the upper bound's angle), each on the
  scenario's system (its ``schedule`` section replaced, its system, winch control and start kept).

"Under the bounds" means what the simulator can impose: the reel speed held within |l'| <= v_max (the
winch's speed limit, which holds every command, the thesis's -200 m/s retraction too) and, where the
tension is bounded below, a tether that cannot push (``tether.slack``: the wing flies free where the
tension would fall below 0). What it cannot impose (the tether length range, T_min > 0, |alpha|,
|beta'|, |l''|) is checked on the run instead: ``outside_bounds`` says which bound a schedule leaves and
by how much, rather than pretending it comparable.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import List, Optional

import numpy as np

from ..errors import InputError

RATE_TOL = 1e-6  # relative: a rate limit reached exactly reads a hair above it in a time series's differences
TENSION_TOL = 1e-9  # relative to the largest tension: the slack event is located to rounding, not exactly at 0


@dataclass
class ScheduleRun:
    """One schedule simulated for comparison.

    Attributes
    ----------
    label : str
        What it is ("scenario's schedule, as given", "thesis schedule (rrs)", ...).
    bounded : bool
        Run under the optimum's bounds (else as the scenario gives it).
    completed : bool
        Every phase reached its end.
    power_W : float or None
        Average power of its last complete set or cycle by the optimum's metric (electrical where a winch is
        modelled) [W]; None if none completed.
    run_power_W : float or None
        The same over every complete set or cycle together [W].
    segments_completed, segments : int
        Complete sets (or cycles) and how many the schedule has.
    failure : str
        Why it did not complete ("" if it did).
    outside : list of str
        The bounds it leaves, and by how much.
    applied : list of str
        The bounds imposed on it ("|l'| <= 12 m/s (winch.max_speed_m_s)", ...).
    """

    label: str
    bounded: bool
    completed: bool
    power_W: Optional[float]
    run_power_W: Optional[float]
    segments_completed: int
    segments: int
    failure: str = ""
    outside: List[str] = field(default_factory=list)
    applied: List[str] = field(default_factory=list)

    def to_dict(self):
        return dict(self.__dict__)


def thesis_preset_of(name):
    """The published thesis preset a preset derives from (``rrs-realistic-tuned`` -> ``rrs``), or None."""
    from ..scenario.presets import preset_names

    names = set(preset_names())
    base = (name or "").replace("-realistic", "").replace("-tuned", "")
    return base if base in names else None


def tuned_preset_of(name):
    """The ``-tuned`` preset of a preset (``rrs-realistic`` -> ``rrs-realistic-tuned``), or None."""
    from ..scenario.presets import preset_names

    tuned = f"{name}-tuned"
    return tuned if name and tuned in set(preset_names()) else None


def with_schedule_of(scenario, other):
    """``scenario`` with the ``schedule`` section of ``other`` (a Scenario)."""
    return scenario.with_updates({f"schedule.{k}": v for k, v in other.data["schedule"].items()})


def bounded_scenario(scenario, bounds, tension_free):
    """(scenario, applied): ``scenario`` under what of the bounds the simulator can impose (module docstring)."""
    applied, updates = [], {}
    if scenario.system == "rigid-boom":
        return scenario, applied
    v_max = bounds.reel_speed_max_m_s
    current = scenario.get("winch.max_speed_m_s")
    if math.isfinite(v_max) and (current is None or current > v_max):
        updates["winch.max_speed_m_s"] = float(v_max)
        applied.append(f"|l'| <= {v_max:g} m/s (winch.max_speed_m_s)")
    if not tension_free and not scenario.get("tether.slack"):
        updates["tether.slack"] = True
        applied.append("a tether that cannot push (tether.slack)")
    return (scenario.with_updates(updates) if updates else scenario), applied


def _segment_mask(result):
    ts = result.timeseries
    t = np.asarray(ts["t_s"], dtype=float)
    seg = result.last_complete_segment()
    if seg is None:
        return t, np.ones(t.size, dtype=bool)
    return t, (t >= seg.t_start_s) & (t <= seg.t_end_s)


def _above(what, value, bound, unit, fmt=".4g"):
    return f"{what} up to {value:{fmt}} {unit}, {value - bound:{fmt}} {unit} above {bound:g}"


def _below(what, value, bound, unit, fmt=".4g"):
    return f"{what} down to {value:{fmt}} {unit}, {bound - value:{fmt}} {unit} below {bound:g}"


def _rate(values, t):
    """(largest |dv/dt| over increasing times, the indices where v steps as t repeats) of a recorded signal."""
    dv, dt = np.diff(values), np.diff(t)
    steps = np.flatnonzero((np.abs(dv) > 1e-9) & (dt <= 0.0))
    moving = dt > 0.0
    return (float(np.max(np.abs(dv[moving]) / dt[moving])) if np.any(moving) else 0.0), steps


def outside_bounds(result, bounds, tether, beta_rate_bounded=True, actuator_rate_rad_s=math.inf):
    """Which of ``bounds`` a simulated run leaves over its last complete set or cycle (its whole record if none
    completed), and by how much: a list of one-line strings (empty: within them).

    ``actuator_rate_rad_s``: the system's bridle actuator's rate limit; where it is within the bound on |beta'|
    the model holds it, and the recorded beta (sampled, its kinks smoothed by the dense output) is not checked.
    """
    if result.timeseries is None:
        return []
    ts = result.timeseries
    t, m = _segment_mask(result)
    b = bounds
    out = []
    if tether:
        reel = np.asarray(ts["reel_speed_m_s"], dtype=float)[m]
        top = float(np.max(np.abs(reel)))
        if top > b.reel_speed_max_m_s * (1 + 1e-9):
            out.append(_above("|l'|", top, b.reel_speed_max_m_s, "m/s"))
        if math.isfinite(b.reel_accel_max_m_s2):
            accel, steps = _rate(reel, t[m])
            if steps.size:
                snaps = np.diff(np.asarray(ts["snaps"], dtype=float)[m])[steps] > 0 if "snaps" in ts else \
                    np.zeros(steps.size, dtype=bool)
                where = "at the snaps" if snaps.all() else ("at phase switches and snaps" if snaps.any() else
                                                            "at phase switches")
                out.append(f"l' steps at once {where} (|l''| unbounded, above {b.reel_accel_max_m_s2:.4g} m/s^2)")
            elif accel > b.reel_accel_max_m_s2 * (1 + RATE_TOL):
                out.append(_above("|l''|", accel, b.reel_accel_max_m_s2, "m/s^2"))
        key = "taut_tension_N" if "taut_tension_N" in ts else "tension_N"
        tension = np.asarray(ts[key], dtype=float)[m]
        slack = np.asarray(ts["slack"], dtype=float)[m] > 0.5 if "slack" in ts else np.zeros(tension.size, bool)
        taut = tension[~slack]
        low = float(np.min(taut)) if taut.size else math.inf
        tol = TENSION_TOL * (1.0 + float(np.max(np.abs(tension)))) if tension.size else 0.0
        if math.isfinite(b.tension_min_N) and low < b.tension_min_N - tol:
            out.append(_below("tension", low, b.tension_min_N, "N"))
        if math.isfinite(b.tension_min_N) and b.tension_min_N > 0.0 and slack.any():
            out.append(f"slack (tension 0 N, {b.tension_min_N:g} N below T_min) for "
                       f"{float(np.mean(slack)) * 100:.3g} % of the samples")
        high = float(np.max(np.asarray(ts["tension_N"], dtype=float)[m]))
        if high > b.tension_max_N:
            out.append(_above("tension", high, b.tension_max_N, "N"))
        ls = np.asarray(ts["length_m"], dtype=float)[m]
        if float(np.min(ls)) < b.length_min_m * (1 - 1e-12):
            out.append(_below("length", float(np.min(ls)), b.length_min_m, "m"))
        if float(np.max(ls)) > b.length_max_m * (1 + 1e-12):
            out.append(_above("length", float(np.max(ls)), b.length_max_m, "m"))
    alpha = float(np.max(np.abs(np.radians(np.asarray(ts["alpha_deg"], dtype=float)[m]))))
    if alpha > b.alpha_max_rad * (1 + 1e-12):
        out.append(_above("|alpha|", math.degrees(alpha), math.degrees(b.alpha_max_rad), "deg"))
    if beta_rate_bounded and not actuator_rate_rad_s <= b.beta_rate_max_rad_s * (1 + 1e-12):
        beta = np.unwrap(np.radians(np.asarray(ts["beta_deg"], dtype=float)[m]))
        rate, steps = _rate(beta, t[m])
        if steps.size:
            out.append(f"beta steps at once (|beta'| unbounded, above {math.degrees(b.beta_rate_max_rad_s):g} deg/s)")
        elif rate > b.beta_rate_max_rad_s * (1 + RATE_TOL):
            out.append(_above("|beta'|", math.degrees(rate), math.degrees(b.beta_rate_max_rad_s), "deg/s"))
    theta = float(np.max(np.abs(np.asarray(ts["theta_rad"], dtype=float)[m])))
    if theta > b.theta_max_rad * (1 + 1e-12):
        out.append(_above("|theta|", math.degrees(theta), math.degrees(b.theta_max_rad), "deg"))
    return out


def _failure_text(result):
    if result.completed:
        return ""
    f = result.failure
    if f is None:
        return "did not complete"
    return f"{f.reason.replace('_', ' ')} in {f.phase_name}"


def schedule_run(label, scenario, result, problem, bounded, applied=()):
    """``ScheduleRun`` of a simulated ``result`` of ``scenario`` against the optimum's bounds."""
    metric = "electrical" if problem.form.electrical else "accurate"
    done = [s for s in result.segments if s.completed]
    return ScheduleRun(label=label, bounded=bounded, completed=bool(result.completed),
                       power_W=result.average_power(metric), run_power_W=result.run_average_power(metric),
                       segments_completed=len(done), segments=len(result.segments) if result.completed else
                       _segments_of(scenario), failure=_failure_text(result),
                       outside=outside_bounds(result, problem.bounds, not problem.phys.boom,
                                              problem.settings.beta_control == "rate",
                                              problem.phys.actuator_rate_rad_s if problem.phys.actuator else math.inf),
                       applied=list(applied))


def _segments_of(scenario):
    try:
        return len(scenario.build().schedule.segments)
    except (InputError, AttributeError):
        return 0


def tracking_alpha_rad(result, system):
    """The angle of attack alpha-tracking flies: the one maximising C_L^3 / C_D^2, with the tether's drag at the
    run's mean length where the scenario has an upper bound (its angle), else the wing's Loyd point [rad]."""
    if result.upper_bound is not None:
        return math.radians(result.upper_bound.alpha_deg), "C_L^3/C_D,eff^2 with the tether's drag"
    return float(system.wing.loyd_point()[0]), "C_L^3/C_D^2"


def compare_schedules(problem, simulate=None):
    """Every ``ScheduleRun`` that places the optimum of ``problem`` (``solve.Problem``): see the module docstring."""
    from ..simulation import run_scenario

    simulate = simulate or (lambda sc: run_scenario(sc, record=True))
    scenario, thesis = problem.scenario, problem.thesis
    tension_free = math.isinf(problem.bounds.tension_min_N)
    runs = [schedule_run("scenario's schedule, as given", scenario, thesis, problem, False)]
    if problem.phys.boom:
        return runs
    candidates = [("scenario's schedule", scenario)]
    name = scenario.name
    thesis_name = thesis_preset_of(name)
    from ..scenario import load_preset

    own = scenario.data["schedule"]
    if thesis_name is not None and load_preset(thesis_name).data["schedule"] != own:
        candidates.append((f"thesis schedule ({thesis_name})", with_schedule_of(scenario, load_preset(thesis_name))))
    tuned_name = tuned_preset_of(name)
    if tuned_name is not None and load_preset(tuned_name).data["schedule"] != own:
        candidates.append((f"tuned schedule ({tuned_name})", with_schedule_of(scenario, load_preset(tuned_name))))
    alpha, why = tracking_alpha_rad(thesis, problem.built.system)
    a_deg = math.degrees(alpha)
    try:
        tracking = scenario.with_updates({"schedule.bridle_law": "alpha-tracking", "schedule.alpha1_deg": a_deg,
                                          "schedule.alpha2_deg": a_deg, "schedule.alpha3_deg": None,
                                          "schedule.alpha4_deg": None})
        candidates.append((f"alpha-tracking at {a_deg:.4g} deg (max {why})", tracking))
    except InputError:
        pass
    for label, sc in candidates:
        bounded, applied = bounded_scenario(sc, problem.bounds, tension_free)
        if sc is scenario and not applied:
            runs[0].bounded = True  # the scenario's own run already holds what the simulator can impose
            continue
        try:
            res = simulate(bounded)
        except InputError as exc:
            runs.append(ScheduleRun(label + ", under these bounds", True, False, None, None, 0, 0,
                                    failure=f"invalid scenario: {exc}"))
            continue
        runs.append(schedule_run(label + ", under these bounds", bounded, res, problem, True, applied))
    return runs


def optimum_upper_bound(problem, mean_length_m):
    """Loyd's limit with the tether's drag at the optimum's mean tether length [W] (mechanical, electrical: times the
    generator's efficiency where a winch is modelled), as ``Result.upper_bound`` states it for a run; None for the
    thesis's system and the boom."""
    system = problem.built.system
    if problem.phys.boom or system.neutral:
        return None
    alpha, c_l, c_d, power = system.upper_bound(problem.phys.wind_speed_m_s, mean_length_m)
    winch = system.winch
    efficiency = winch.generator_efficiency if not winch.neutral else 1.0
    return {"length_m": float(mean_length_m), "alpha_deg": math.degrees(alpha), "lift_coefficient": float(c_l),
            "drag_coefficient": float(c_d), "mechanical_W": float(power), "electrical_W": float(efficiency * power)}
