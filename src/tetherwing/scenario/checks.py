"""Cross-key checks: end conditions that a schedule cannot reach by construction, and ranges that need two keys."""

from __future__ import annotations

from ..errors import InputError
from ..components import effects_for
from ..control.bridle import FALLBACK_LAW, laws_for
from .schema import resolved
from .wind_models import WIND_MODELS, check_wind

ANGLE_GAP_DEG = 1e-6       # end angles closer than this are one angle (and below 1e-308 deg, radians() gives 0)
LENGTH_GAP_M = 1e-6        # a replay table's lengths this close are one length (the period closed)
MAX_PHASES = 100_000       # phases of one run: more is refused before any work (memory and time)
MAX_TABLE_NODES = 4_000_000  # nodes of a torque-max table (181 x 201 by default; each costs a full-turn search)


def _between(name, value, a, b, why):
    lo, hi = min(a, b), max(a, b)
    if not (lo + ANGLE_GAP_DEG <= value <= hi - ANGLE_GAP_DEG):
        raise InputError(f"{name} = {value:g} cannot be reached by construction: {why}, "
                         f"so it must lie inside ({lo:g}, {hi:g}), at least {ANGLE_GAP_DEG:g} deg from both ends")


def _phase_count(d):
    sched = d["schedule"]
    if sched["kind"] == "set":
        return sched["sets"] * (4 * sched["cycles_per_set"] + 1), "schedule.sets x (4 schedule.cycles_per_set + 1)"
    if sched["kind"] == "boom-cycle":
        return 1 + 3 * sched["cycles"], "1 + 3 schedule.cycles"
    if sched["kind"] == "replay":
        n = len(sched["beta_deg"] or ())
        return sched["periods"] * n, "schedule.periods x the pieces of schedule.beta_deg"
    return 2, "2"


def _check_reel_speeds(d):
    """Each phase's reel speed is given once (as a speed or a reeling factor) and lands in range; returns
    ``resolved(d)``."""
    sched = d.get("schedule", {})
    for k in range(1, 6):
        speed, factor = sched.get(f"reel_speed{k}_m_s"), sched.get(f"reeling_factor{k}")
        if speed is not None and factor is not None:
            raise InputError(f"schedule.reel_speed{k}_m_s and schedule.reeling_factor{k} are both set; give one "
                             f"(set the other to null)")
        if factor is not None and abs(factor * d["wind"]["speed_m_s"]) > 1000.0:
            raise InputError(f"schedule.reeling_factor{k} = {factor:g} at wind.speed_m_s = "
                             f"{d['wind']['speed_m_s']:g} is a reel speed beyond [-1000, 1000] [m s⁻¹]")
    return resolved(d)  # a phase with neither raises here, naming both keys


def _law_keys(section, values, law_name, laws, keys, required):
    """The values of the law in use are given for its ``required`` strokes (phases 1 and 2; the boom's deploy
    stroke), the others mirror them; a value of another law is an error (the law was likely forgotten), except
    the fallback law's angles, which a preset may keep. ``keys(law)`` lists a law's keys in the section."""
    law = laws[law_name]
    for other in laws.values():
        if other is not law and other is not FALLBACK_LAW:
            for key in keys(other):
                if values[key] is not None:
                    raise InputError(f"{section}.{key} is read by the {other.name} law only; set the law "
                                     f"({section}.{'law' if section == 'bridle' else 'bridle_law'}: {other.name}) "
                                     "or remove the key")
    for p in law.params:
        for key in required(p):
            if values[key] is None:
                raise InputError(f"{section}.{key}: required for the {law.name} law (a finite number in "
                                 f"[{p.low:g}, {p.high:g}] [{p.unit}])")


def _check_bridle(d):
    if d["system"] == "rigid-boom":
        _law_keys("bridle", d["bridle"], d["bridle"]["law"], laws_for("rigid-boom"),
                  lambda law: [k for p in law.params for k in (p.key(), p.key(prefix="return_"))],
                  lambda p: [p.key()])
        return
    sched = d["schedule"]
    if sched["kind"] == "replay":  # each piece holds its bridle angle (or its alpha): no law to choose
        return
    phases = (1, 2) if sched["kind"] == "half-cycle" else (1, 2, 3, 4, 5)
    _law_keys("schedule", sched, sched["bridle_law"], laws_for("tethered-wing"),
              lambda law: [p.key(k) for p in law.params for k in phases], lambda p: [p.key(1), p.key(2)])


def _check_replay(sched):
    """A replay table: every list given, n + 1 knots for n pieces, times from 0 increasing, a closed period that
    starts and ends mid-stroke, and no piece that reaches its knot at once."""
    import numpy as np

    from ..control.replay import turning_knots

    reel = "reel_speed_m_s" in sched  # the boom's replay has no reel
    for key in ("time_s", "theta_deg", "theta_dot_rad_s", "beta_deg") + (("reel_speed_m_s",) if reel else ()):
        if sched[key] is None:
            raise InputError(f"schedule.{key}: required for the replay schedule (a list of finite numbers)")
    n = len(sched["beta_deg"])
    for key, size in (("time_s", n + 1), ("theta_deg", n + 1), ("theta_dot_rad_s", n + 1), ("reel_speed_m_s", n)):
        if key in sched and len(sched[key]) != size:
            raise InputError(f"schedule.{key} has {len(sched[key])} entries; expected {size} (schedule.beta_deg has "
                             f"{n} pieces: n + 1 knots for time_s, theta_deg and theta_dot_rad_s, n for "
                             "reel_speed_m_s)")
    if sched["alpha_deg"] is not None and len(sched["alpha_deg"]) != n:
        raise InputError(f"schedule.alpha_deg has {len(sched['alpha_deg'])} entries; expected {n} (one per piece, as "
                         "schedule.beta_deg)")
    if sched.get("length_m") is not None and len(sched["length_m"]) != n + 1:
        raise InputError(f"schedule.length_m has {len(sched['length_m'])} entries; expected {n + 1} (one per knot, as "
                         "schedule.theta_deg)")
    if sched.get("length_gain_per_s", 0.0) > 0.0 and sched["length_m"] is None:
        raise InputError("schedule.length_m: required for schedule.length_gain_per_s > 0 (the tether length at "
                         "every knot)")
    if sched.get("length_m") is not None and abs(sched["length_m"][-1] - sched["length_m"][0]) > LENGTH_GAP_M:
        raise InputError("schedule.length_m: the last knot's length must be the first's: the table is one closed "
                         "period")
    if sched["bridle"] == "alpha-tracking" and sched["alpha_deg"] is None:
        raise InputError("schedule.alpha_deg: required for schedule.bridle: alpha-tracking (the angle of attack of "
                         "each piece)")
    t, theta = np.asarray(sched["time_s"], dtype=float), np.asarray(sched["theta_deg"], dtype=float)
    if n < 2 or t[0] != 0.0 or not np.all(np.diff(t) > 0.0):
        raise InputError("schedule.time_s: expected at least 3 knot times from 0, increasing (0 first, the period "
                         "last)")
    if abs(theta[-1] - theta[0]) > ANGLE_GAP_DEG:
        raise InputError(f"schedule.theta_deg: the last knot ({theta[-1]:g} deg) must be the first "
                         f"({theta[0]:g} deg): the table is one closed period")
    if np.any(np.abs(np.diff(theta)) < ANGLE_GAP_DEG):
        raise InputError(f"schedule.theta_deg: two neighbouring knots closer than {ANGLE_GAP_DEG:g} deg; a piece "
                         "would end where it starts")
    if turning_knots(np.radians(theta))[-1]:
        raise InputError("schedule.theta_deg: theta turns at the period's first knot; start the table mid-stroke "
                         "(where theta' is not 0)")


def check_consistency(d):
    """Raise InputError for combinations no run can satisfy, or that would take unreasonable memory or time.

    Returns ``resolved(d)`` where the checks computed it (a tethered wing's), else None: the builder takes it
    instead of computing it again."""
    check_wind(d["wind"])
    for effect in effects_for(d["system"]):
        effect.check(d, WIND_MODELS[d["wind"]["model"]])
    _check_bridle(d)
    full = _check_reel_speeds(d) if d["system"] == "tethered-wing" else None
    sched = d["schedule"]
    kind = sched["kind"]
    n_phases, formula = _phase_count(d)
    if n_phases > MAX_PHASES:
        raise InputError(f"schedule: {formula} = {n_phases} phases; at most {MAX_PHASES} phases per run")
    if d["system"] == "rigid-boom" and kind == "replay":
        _check_replay(sched)
        return full
    if d["system"] == "rigid-boom":
        b = d["bridle"]
        nodes = b["table_theta_points"] * b["table_theta_dot_points"]
        if b["law"] == "torque-max" and nodes > MAX_TABLE_NODES:
            raise InputError(f"bridle.table_theta_points x bridle.table_theta_dot_points = {nodes} nodes; at most "
                             f"{MAX_TABLE_NODES} for the torque-max table")
        for lo, hi in (("table_theta_min_deg", "table_theta_max_deg"),
                       ("table_theta_dot_min_rad_s", "table_theta_dot_max_rad_s")):
            if not b[lo] < b[hi]:
                raise InputError(f"bridle.{lo} = {b[lo]:g} must be smaller than bridle.{hi} = {b[hi]:g}")
        start = d["start"]["theta_deg"]
        if start is not None and not start <= -ANGLE_GAP_DEG:
            raise InputError(f"start.theta_deg = {start:g} cannot be reached by construction: the lead-in runs to "
                             f"theta = 0 with the deploy bridle angle, so the start must be negative (in [-180, "
                             f"-{ANGLE_GAP_DEG:g}])")
        return full
    tether = d["tether"]
    if not tether["min_length_m"] < tether["initial_length_m"]:
        raise InputError(f"tether.min_length_m = {tether['min_length_m']:g} must be smaller than "
                         f"tether.initial_length_m = {tether['initial_length_m']:g}")
    if kind == "replay":
        _check_replay(sched)
        if sched["length_gain_per_s"] > 0.0 and d["winch"]["reel_out_control"] != "speed":
            raise InputError("schedule.length_gain_per_s > 0 needs winch.reel_out_control: speed (the length "
                             "feedback is a speed command; a generator or tension law would ignore it)")
        return full
    if kind == "half-cycle":
        if sched["theta_dot_target_rad_s"] == d["start"]["theta_dot_rad_s"]:
            raise InputError("schedule.theta_dot_target_rad_s equals start.theta_dot_rad_s: the reel-in phase "
                             "would end before it starts")
        if sched["theta_dot_final_rad_s"] == sched["theta_dot_target_rad_s"]:
            raise InputError("schedule.theta_dot_final_rad_s equals schedule.theta_dot_target_rad_s: the "
                             "reel-out phase would end before it starts")
        return full
    th0 = d["start"]["theta_deg"]
    full_sched = full["schedule"]
    sw, end, sw2, end2 = (full_sched[k] for k in ("theta_switch_deg", "theta_end_deg", "theta_switch2_deg",
                                                  "theta_end2_deg"))
    if abs(end - th0) < ANGLE_GAP_DEG:
        raise InputError(f"schedule.theta_end_deg = {end:g} is start.theta_deg = {th0:g}: the deploy stroke has no "
                         f"length (they must differ by at least {ANGLE_GAP_DEG:g} deg)")
    _between("schedule.theta_switch_deg", sw, th0, end,
             f"phase 1 runs from start.theta_deg = {th0:g} towards theta_end_deg = {end:g}")
    _between("schedule.theta_switch2_deg" if sched["theta_switch2_deg"] is not None else
             "schedule.theta_switch2_deg (= -theta_switch_deg)", sw2, end, end2,
             f"phase 3 runs from theta_end_deg = {end:g} towards theta_end2_deg = {end2:g}")
    if (sw - end2) * (end - th0) <= 0:
        raise InputError(f"schedule.theta_end2_deg = {end2:g} cannot be reached by construction: the next cycle's "
                         f"phase 1 must run from it towards theta_switch_deg = {sw:g} in the deploy direction")
    if full_sched["reel_speed5_m_s"] == 0.0:
        raise InputError("schedule.reel_speed5_m_s: the retraction phase needs a non-zero reel speed to reach "
                         "its length (a finite number in [-1000, 0) or (0, 1000] [m s⁻¹])")
    how = sched["retraction_end"]
    if how == "duration":
        if sched["retraction_duration_s"] is None:
            raise InputError("schedule.retraction_duration_s: required for retraction_end: duration (a finite "
                             "number in [1e-06, 1e+06] [s])")
        if sched["retraction_length_m"] is not None:
            raise InputError("schedule.retraction_length_m is read by retraction_end: length or balance only; set "
                             "the end or remove the key")
        return full
    if sched["retraction_duration_s"] is not None:
        raise InputError("schedule.retraction_duration_s is read by retraction_end: duration only; set the end "
                         "(schedule.retraction_end: duration) or remove the key")
    target = full_sched["retraction_length_m"]
    if target <= tether["min_length_m"]:
        raise InputError(f"schedule.retraction_length_m = {target:g} must exceed tether.min_length_m = "
                         f"{tether['min_length_m']:g}")
    return full
