"""Cross-key checks: end conditions that a schedule cannot reach by construction, and ranges that need two keys."""

from __future__ import annotations

from ..errors import InputError
from ..models.effects import added_mass_conflict
from .schema import resolved

ANGLE_GAP_DEG = 1e-6       # end angles closer than this are one angle (and below 1e-308 deg, radians() gives 0)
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


def _check_winch(w):
    dynamic = w["speed_time_constant_s"] > 0.0 or w["reel_out_control"] != "speed"
    if dynamic and w["speed_time_constant_s"] == 0.0:
        raise InputError(f"winch.speed_time_constant_s must be > 0 for reel_out_control: {w['reel_out_control']} "
                         "(the other phases' speed control follows the drum's dynamics too)")
    if dynamic and not w["inertia_kg_m2"] > 0.0:
        raise InputError("winch.inertia_kg_m2 must be > 0 where the reel speed follows the drum's dynamics "
                         "(winch.speed_time_constant_s > 0)")
    if not dynamic:
        for key in ("max_torque_N_m", "max_power_W", "max_acceleration_m_s2"):
            if w[key] is not None:
                raise InputError(f"winch.{key} needs winch.speed_time_constant_s > 0: a reel speed prescribed at once "
                                 "cannot be held within a torque, power or acceleration limit")
    for control, key in (("generator", "generator_constant_N_m_s"), ("tension", "tension_setpoint_N")):
        if w["reel_out_control"] == control and w[key] is None:
            raise InputError(f"winch.{key}: required for reel_out_control: {control}")


_WIND_KEYS = {"times_s": ("steps", "ramps"), "speeds_m_s": ("steps", "ramps"), "directions_deg": ("steps", "ramps"),
              "gust_m_s": ("eog",), "direction_change_deg": ("edc",), "turbulence_intensity": ("turbulence",),
              "length_scale_m": ("turbulence",)}


def _check_wind(w):
    model = w["model"]
    for key, models in _WIND_KEYS.items():
        if w[key] is not None and model not in models:
            raise InputError(f"wind.{key} is read by wind.model {' and '.join(models)} only (wind.model is {model}); "
                             "remove it or change the model")
    if model == "file" and not w["file"]:
        raise InputError("wind.file: required for wind.model: file (a CSV path with columns t_s, speed_m_s and "
                         "optionally direction_deg)")
    if model != "file" and w["file"]:
        raise InputError(f"wind.file is read by wind.model file only (wind.model is {model})")
    if model not in ("steps", "ramps"):
        return
    for key in ("times_s", "speeds_m_s"):
        if w[key] is None:
            raise InputError(f"wind.{key}: required for wind.model: {model} (a list of numbers, one per time)")
    n = len(w["times_s"])
    for key in ("speeds_m_s", "directions_deg"):
        if w[key] is not None and len(w[key]) != n:
            raise InputError(f"wind.{key} has {len(w[key])} entries; expected {n}, one per entry of wind.times_s")
    times = w["times_s"]
    for k in range(1, n):
        if not times[k] > times[k - 1]:
            raise InputError(f"wind.times_s[{k}] = {times[k]:g} is not after wind.times_s[{k - 1}] = "
                             f"{times[k - 1]:g}; the times must increase")


def _check_reel_speeds(d):
    """Each phase's reel speed is given once (as a speed or a reeling factor) and lands in range."""
    sched = d.get("schedule", {})
    for k in range(1, 6):
        speed, factor = sched.get(f"reel_speed{k}_m_s"), sched.get(f"reeling_factor{k}")
        if speed is not None and factor is not None:
            raise InputError(f"schedule.reel_speed{k}_m_s and schedule.reeling_factor{k} are both set; give one "
                             f"(set the other to null)")
        if factor is not None and abs(factor * d["wind"]["speed_m_s"]) > 1000.0:
            raise InputError(f"schedule.reeling_factor{k} = {factor:g} at wind.speed_m_s = "
                             f"{d['wind']['speed_m_s']:g} is a reel speed beyond [-1000, 1000] [m s⁻¹]")
    resolved(d)  # a phase with neither raises here, naming both keys


def _law_keys(section, law, fixed, tracking):
    """The first key of the law in use is set. A target angle of attack under the fixed law is an error (the law
    was likely forgotten); bridle angles under alpha-tracking are not read (a preset's angles may stay)."""
    used = fixed if law == "fixed" else tracking
    if law == "fixed":
        for key in tracking:
            if section[key] is not None:
                raise InputError(f"{key} is read by the alpha-tracking law only; set the law (bridle_law or "
                                 "bridle.law: alpha-tracking) or remove the key")
    if section[used[0]] is None:
        raise InputError(f"{used[0]}: required for the {law} law (a finite number in [-360, 360] [deg])")


def _check_bridle(d):
    sched = d["schedule"]
    if d["system"] == "rigid-boom":
        b = d["bridle"]
        if b["law"] != "torque-max":
            keys = {k: b[k] for k in ("beta_deg", "return_beta_deg", "alpha_deg", "return_alpha_deg")}
            _law_keys({"bridle." + k: v for k, v in keys.items()}, b["law"],
                      ("bridle.beta_deg", "bridle.return_beta_deg"), ("bridle.alpha_deg", "bridle.return_alpha_deg"))
        return
    if sched["kind"] == "replay":  # each piece holds its bridle angle: no law to choose
        return
    n = 2 if sched["kind"] == "half-cycle" else 4
    section = {f"schedule.{k}": v for k, v in sched.items()}
    for k in (1, 2):  # the reel-in and reel-out strokes; 3 and 4 mirror them
        _law_keys(section, sched["bridle_law"], tuple(f"schedule.beta{j}_deg" for j in range(k, n + 1, 2)),
                  tuple(f"schedule.alpha{j}_deg" for j in range(k, n + 1, 2)))
    if n == 4 and sched["bridle_law"] == "fixed" and sched["alpha5_deg"] is not None:
        raise InputError("schedule.alpha5_deg is not read with the fixed law; set it to null (or change the law)")


def _check_replay(sched):
    """A replay table: every list given, n + 1 knots for n pieces, times from 0 increasing, a closed period that
    starts and ends mid-stroke, and no piece that reaches its knot at once."""
    import numpy as np

    from ..control.replay import turning_knots

    for key in ("time_s", "theta_deg", "theta_dot_rad_s", "beta_deg", "reel_speed_m_s"):
        if sched[key] is None:
            raise InputError(f"schedule.{key}: required for the replay schedule (a list of finite numbers)")
    n = len(sched["beta_deg"])
    for key, size in (("time_s", n + 1), ("theta_deg", n + 1), ("theta_dot_rad_s", n + 1), ("reel_speed_m_s", n)):
        if len(sched[key]) != size:
            raise InputError(f"schedule.{key} has {len(sched[key])} entries; expected {size} (schedule.beta_deg has "
                             f"{n} pieces: n + 1 knots for time_s, theta_deg and theta_dot_rad_s, n for "
                             "reel_speed_m_s)")
    if sched["alpha_deg"] is not None and len(sched["alpha_deg"]) != n:
        raise InputError(f"schedule.alpha_deg has {len(sched['alpha_deg'])} entries; expected {n} (one per piece, as "
                         "schedule.beta_deg)")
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
    """Raise InputError for combinations no run can satisfy, or that would take unreasonable memory or time."""
    _check_wind(d["wind"])
    problem = added_mass_conflict(d["wing"]["added_mass"], d["actuator"]["time_constant_s"],
                                  d["wind"]["model"] == "steps")
    if problem:
        raise InputError(problem)
    _check_bridle(d)
    if d["system"] == "tethered-wing":
        _check_reel_speeds(d)
    sched = d["schedule"]
    kind = sched["kind"]
    n_phases, formula = _phase_count(d)
    if n_phases > MAX_PHASES:
        raise InputError(f"schedule: {formula} = {n_phases} phases; at most {MAX_PHASES} phases per run")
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
        return
    act = d["actuator"]
    if act["max_rate_deg_s"] is not None and act["time_constant_s"] == 0.0:
        raise InputError("actuator.max_rate_deg_s needs actuator.time_constant_s > 0 (a rate limit on a bridle "
                         "angle that follows its law at once has no meaning)")
    if d["system"] == "tethered-wing":
        _check_winch(d["winch"])
    tether = d["tether"]
    if not tether["min_length_m"] < tether["initial_length_m"]:
        raise InputError(f"tether.min_length_m = {tether['min_length_m']:g} must be smaller than "
                         f"tether.initial_length_m = {tether['initial_length_m']:g}")
    if kind == "replay":
        _check_replay(sched)
        return
    if kind == "half-cycle":
        if sched["theta_dot_target_rad_s"] == d["start"]["theta_dot_rad_s"]:
            raise InputError("schedule.theta_dot_target_rad_s equals start.theta_dot_rad_s: the reel-in phase "
                             "would end before it starts")
        if sched["theta_dot_final_rad_s"] == sched["theta_dot_target_rad_s"]:
            raise InputError("schedule.theta_dot_final_rad_s equals schedule.theta_dot_target_rad_s: the "
                             "reel-out phase would end before it starts")
        return
    th0 = d["start"]["theta_deg"]
    full = resolved(d)["schedule"]
    sw, end, sw2, end2 = (full[k] for k in ("theta_switch_deg", "theta_end_deg", "theta_switch2_deg", "theta_end2_deg"))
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
    if full["reel_speed5_m_s"] == 0.0:
        raise InputError("schedule.reel_speed5_m_s: the retraction phase needs a non-zero reel speed to reach "
                         "its length (a finite number in [-1000, 0) or (0, 1000] [m s⁻¹])")
    target = full["retraction_length_m"]
    if target <= tether["min_length_m"]:
        raise InputError(f"schedule.retraction_length_m = {target:g} must exceed tether.min_length_m = "
                         f"{tether['min_length_m']:g}")
