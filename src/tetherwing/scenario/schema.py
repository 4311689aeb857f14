"""The scenario file format: every key, its unit, its range and its default.

This table is the single source of truth: validation, ``tetherwing show`` and
the generated parameter reference (docs/parameters.md) all read it.
"""

from __future__ import annotations

import functools
import math
from types import MappingProxyType

from ..components import EFFECTS
from ..control.bridle import FALLBACK_LAW, laws_for
from ..control.replay import RESYNC
from ..engines import DEFAULT_ENGINE, ENGINES
from ..engines.methods import METHODS
from ..errors import SEED_MAX, InputError
from ..wind import (REFERENCE_INTENSITY, edc_amplitude, eog_amplitude, extreme_speeds, kaimal_length_scales,
                    ntm_sigma, turbulence_scale_parameter, von_karman_length_scale)

from .wind_models import WIND_MODELS
from ..fields import ANGLE, MAX_LIST, REQUIRED, Field, _f, _fs, _i  # noqa: F401 (MAX_LIST, Field: the schema's names)

REEL = dict(low=-1000.0, high=1000.0)

REELING_FACTOR = dict(low=-100.0, high=100.0)  # the thesis retracts at -200 m/s in a 10 m/s wind: f = -20


def _reel_pair(k, doc, mirror=None):
    """Phase k's reel speed and its reeling factor f = l' / V_inf (QSM's convention): give one of the two."""
    def derive(d):
        sch = d["schedule"]
        factor = sch[f"reeling_factor{k}"]
        if factor is not None:
            return factor * d["wind"]["speed_m_s"]
        if mirror is not None:
            return sch[f"reel_speed{mirror}_m_s"]
        raise InputError(f"schedule.reel_speed{k}_m_s or schedule.reeling_factor{k}: give one (a finite number in "
                         f"[-1000, 1000] [m s⁻¹], or in [-100, 100] [-] times wind.speed_m_s)")
    given = "reeling_factor{k} x wind.speed_m_s".format(k=k)
    derived = given if mirror is None else f"{given}, else reel_speed{mirror}_m_s"
    return (_f(f"reel_speed{k}_m_s", "m s⁻¹", doc, None, **REEL, nullable=True, derived=derived, derive=derive),
            _f(f"reeling_factor{k}", "-", f"Phase {k}'s reel speed as a fraction of the wind speed, f = l' / V_inf "
               f"(QSM's reeling factor): the schedule scales with the wind. Give this or reel_speed{k}_m_s.", None,
               **REELING_FACTOR, nullable=True, derived="the reel speed is given"))


# --- sections common to every system ------------------------------------------------
TOP = (
    Field("name", "str", "-", "Short name of the scenario.", ""),
    Field("system", "choice", "-", "Which physical system.", REQUIRED, choices=("rigid-boom", "tethered-wing")),
    Field("description", "str", "-", "One line on what this scenario is.", ""),
    Field("source", "str", "-", "Where the numbers come from (thesis tables, searches).", ""),
    Field("notes", "str", "-", "Anything a user should know before trusting the numbers.", ""),
)



def _wind_only(model, value):
    """A derived wind key: its value for the models it belongs to, else null (unused)."""
    return lambda d: value(d) if d["wind"]["model"] in model else None


def _iec_sigma(d):
    w = d["wind"]
    return ntm_sigma(w["speed_m_s"], REFERENCE_INTENSITY[w["turbulence_category"]])


def _lambda1(d):
    return turbulence_scale_parameter(d["wind"]["height_m"])


def _gust(d):
    w = d["wind"]
    return eog_amplitude(w["speed_m_s"], _iec_sigma(d), extreme_speeds(w["iec_class"]).v_e1, w["diameter_m"],
                         _lambda1(d))


def _direction_change(d):
    w = d["wind"]
    return math.degrees(edc_amplitude(w["speed_m_s"], _iec_sigma(d), w["diameter_m"], _lambda1(d)))


def _length_scale(d):
    lam = _lambda1(d)
    return kaimal_length_scales(lam)[0] if d["wind"]["spectrum"] == "kaimal" else von_karman_length_scale(lam)


WIND = (
    _f("speed_m_s", "m s⁻¹", "Free-stream speed V_inf: the steady wind, the hub speed of an IEC event, the mean of "
       "a turbulent wind; reeling factors scale with it.", REQUIRED, 0.01, 200.0),
    _f("density_kg_m3", "kg m⁻³", "Fluid density rho: 1.23 for air (Appendix A), about 1000 for water.", 1.23,
       1e-4, 2000.0),
    Field("model", "choice", "-", "How the wind varies in time, uniform in the plane of motion: steady (the "
          "thesis); steps or ramps through times_s, speeds_m_s, directions_deg (held, or linear between); eog, edc "
          "(the IEC 61400-1 extreme operating gust and extreme direction change at speed_m_s); turbulence (a seeded "
          "IEC series at speed_m_s); file (a CSV time series t_s, speed_m_s, direction_deg, linear between rows). "
          "docs/wind.md.", "steady", choices=tuple(WIND_MODELS)),
    _fs("times_s", "s", "Times of the table (steps, ramps), increasing.", 0.0, 1e7,
        derived="required for steps and ramps"),
    _fs("speeds_m_s", "m s⁻¹", "Wind speed at each time (steps: from that time on).", 0.0, 200.0,
        derived="required for steps and ramps"),
    _fs("directions_deg", "deg", "Direction of the wind at each time, from the x axis of the plane towards y.",
        -360.0, 360.0, derived="0 at every time (steps, ramps)",
        derive=_wind_only(("steps", "ramps"), lambda d: [0.0] * len(d["wind"]["times_s"] or ()))),
    Field("file", "str", "-", "CSV wind file (model file), relative to the scenario file: columns t_s, speed_m_s "
          "and optionally direction_deg.", ""),
    _f("event_start_s", "s", "Start of the IEC event (eog, edc).", 5.0, 0.0, 1e7),
    Field("iec_class", "choice", "-", "IEC wind class (reference speed 50, 42.5, 37.5 m/s): sets the EOG's V_e1.",
          "I", choices=("I", "II", "III")),
    Field("turbulence_category", "choice", "-", "IEC turbulence category (I_ref 0.18, 0.16, 0.14, 0.12): sets the "
          "NTM sigma_1 of the events and the default turbulence intensity.", "A", choices=("A+", "A", "B", "C")),
    _f("height_m", "m", "Height for the IEC turbulence scale parameter Lambda_1 = 0.7 min(z, 60 m).", 100.0, 0.1,
       1e4),
    _f("diameter_m", "m", "Rotor diameter D of the IEC size term 1 + 0.1 D / Lambda_1; a tethered wing has no "
       "rotor: 0 gives the single-point event.", 0.0, 0.0, 1e3),
    _f("gust_m_s", "m s⁻¹", "EOG amplitude V_gust.", None, 0.0, 200.0, nullable=True,
       derived="IEC: min(1.35 (V_e1 - V), 3.3 sigma_1 / (1 + 0.1 D / Lambda_1))",
       derive=_wind_only(("eog",), _gust)),
    _f("direction_change_deg", "deg", "EDC amplitude theta_e (sign: the sense of the change).", None, -180.0, 180.0,
       nullable=True, derived="IEC: 4 arctan(sigma_1 / (V (1 + 0.1 D / Lambda_1)))",
       derive=_wind_only(("edc",), _direction_change)),
    _f("turbulence_intensity", "-", "sigma_u / V of the turbulent wind.", None, 0.0, 1.0, nullable=True,
       derived="IEC normal turbulence model: I_ref (0.75 V + 5.6 m/s) / V",
       derive=_wind_only(("turbulence",), lambda d: _iec_sigma(d) / d["wind"]["speed_m_s"])),
    Field("spectrum", "choice", "-", "Turbulence spectrum (IEC Annex B).", "kaimal", choices=("kaimal", "von-karman")),
    _f("length_scale_m", "m", "Longitudinal length scale of the spectrum.", None, 0.1, 1e5, nullable=True,
       derived="IEC: 8.1 Lambda_1 (Kaimal), 3.5 Lambda_1 (von Karman)",
       derive=_wind_only(("turbulence",), _length_scale)),
    Field("lateral", "bool", "-", "Add the in-plane lateral component v (it turns the wind's direction).", False),
    _i("seed", "Seed of the turbulence's random phases (numpy PCG64).", 0, 0, SEED_MAX),
    _f("duration_s", "s", "Length of the turbulence series (periodic: its last sample is its first); a run longer "
       "than it gets the series repeated end to end, and its result's wind says so.", 600.0, 1.0, 1e5),
    _f("dt_s", "s", "Interval of the turbulence series, linear between samples; it divides duration_s.", 0.1, 1e-3,
       100.0),
)

WING = (
    _f("mass_kg", "kg", "Wing (kite) mass m.", REQUIRED, 1e-4, 1e6),
    _f("span_m", "m", "Span b; area S = b c, aspect ratio AR = b / c.", REQUIRED, 1e-3, 1e4),
    _f("chord_m", "m", "Chord c.", REQUIRED, 1e-3, 1e4),
    _f("span_efficiency", "-", "Span efficiency e of the induced drag c_l^2/(pi e AR) (Eq. 2.8).", 0.9,
       0.01, 1.0),
)

POLAR = (
    Field("table", "str", "-", "Built-in polar name, or a CSV path (relative to the scenario file) with columns "
          "alpha_deg and the lift and drag columns below, covering one full turn.", "naca0015_table_b1"),
    Field("lift_column", "str", "-", "CSV column of the 2D lift coefficient c_l. Table B.1's `CL` column is `cl` "
          "shifted by one row, not a 3D correction, so the model takes `cl` and adds induced drag itself, as the "
          "Appendix A code does.", "cl"),
    Field("drag_column", "str", "-", "CSV column of the 2D drag coefficient c_d.", "cd"),
    Field("lift_slope_correction", "bool", "-", "Scale c_l by the finite-wing slope ratio a/a0 of Eq. 2.9 "
          "(Appendix A does not).", False),
    _f("lift_slope_efficiency", "-", "e1 of Eq. 2.9.", 0.9, 0.01, 1.0),
)

SOLVER = (
    Field("engine", "choice", "-", "Integration engine.", DEFAULT_ENGINE, choices=tuple(ENGINES)),
    Field("method", "choice", "-", "Runge-Kutta pair, by solve_ivp's name (both engines): DOP853 (8th order, "
          "7th-order dense output) or RK45 (Dormand-Prince 5(4), 4th-order dense output; fewer evaluations "
          "than DOP853 at loose tolerances, more at tight ones: tetherwing bench).", "DOP853", choices=tuple(METHODS)),
    _f("rtol", "-", "Relative tolerance (below 1e-13 the error estimate approaches rounding noise; scipy refuses "
       "less than 2.2e-14).", 1e-10, 1e-13, 1e-2),
    _f("atol", "-", "Absolute tolerance (on theta [rad], theta' [rad s⁻¹], l [m], energy [J]).", 1e-10,
       1e-16, 1.0),
    _f("max_phase_duration_s", "s", "A phase that has not ended after this long fails with time_limit "
       "(2000 s is the ode45 horizon of Appendix A).", 2000.0, 1e-6, 1e7),
    _f("rest_theta_dot_rad_s", "rad s⁻¹", "Stall detector: the wing is at rest when |theta'| is below this ...",
       1e-6, 1e-15, 1e-3),
    _f("rest_theta_ddot_rad_s2", "rad s⁻²", "... and |theta''| is below this (both small: larger thresholds would "
       "call every turn of theta' a rest).", 1e-6, 1e-15, 1e-3),
    Field("split_kinks", "bool", "-", "Integrate each smooth piece of the right-hand side on its own (the polar is "
          "linear between nodes, the bridle table bilinear per cell) and restart at every node or grid line, so the "
          "integrator keeps its order; false integrates across the kinks (README, Accuracy).", True),
    _i("max_steps", "Step attempts (accepted or rejected) a phase may take; beyond, it fails with step_budget, so "
       "every run ends in bounded time (at most a few seconds a phase).", 100_000, 1, 10**6),
    _i("thesis_samples", "N of the thesis metric's linspace(t_phase_start, thesis_t_final_s, N).", None, 2, 10**7,
       nullable=True, derived="9000 for the rigid boom, 7000 for the tethered wing (Appendix A)"),
    _f("thesis_t_final_s", "s", "End of that linspace (tfinal in Appendix A).", 2000.0, 0.0, 1e9, open_low=True),
)

# --- rigid boom -----------------------------------------------------------------------
BOOM = (
    _f("length_m", "m", "Boom length l_b.", REQUIRED, 1e-3, 1e5),
    _f("mass_kg", "kg", "Boom mass m_b; I_boom = m_b l_b^2 / 3.", REQUIRED, 0.0, 1e7),
    _f("generator_constant_N_m_s", "N m s", "Generator constant k_gen; torque -k_gen theta', power k_gen theta'^2.",
       REQUIRED, 0.0, 1e9),
)

BOOM_START = (
    _f("theta_deg", "deg", "Initial boom angle.", None, -180.0, 180.0, nullable=True,
       derived="-schedule.theta_end_deg (the thesis starts at theta_start = -theta_end); a replay: its first knot",
       derive=lambda d: (d["schedule"]["theta_deg"][0] if d["schedule"]["kind"] == "replay"
                         else -d["schedule"]["theta_end_deg"])),
    _f("theta_dot_rad_s", "rad s⁻¹", "Initial angular velocity.", 0.0, -100.0, 100.0),
)

BOOM_SCHEDULE = (
    Field("kind", "choice", "-", "Schedule template.", REQUIRED, choices=("boom-cycle",)),
    _f("theta_end_deg", "deg", "Stroke end theta_end; one cycle is 0 -> theta_end -> -theta_end -> 0.", REQUIRED,
       1e-6, 180.0, open_high=True),
    _i("cycles", "Complete cycles after the lead-in from the start angle to 0.", 4, 1, 100000),
)

def _boom_law_fields():
    """The boom's bridle section: the law, each law's deploy and return values (the return mirrors the deploy
    stroke where not given) and each law's own keys (``control.BRIDLE_LAWS``)."""
    laws = laws_for("rigid-boom")
    out = [Field("law", "choice", "-", "The bridle law: " + "; ".join(f"{n}: {law.summary}" for n, law in laws.items())
                 + ".",
                 REQUIRED, choices=tuple(laws))]
    for name, law in laws.items():
        for p in law.params:
            deploy, back = p.key(), p.key(prefix="return_")
            out.append(Field(deploy, "float", p.unit, f"Deploy-stroke {p.what} ({name}).", None, p.low, p.high,
                             nullable=True, derived=f"required for the {name} law"))
            out.append(Field(back, "float", p.unit, f"Return-stroke {p.what} ({name}).", None, p.low, p.high,
                             nullable=True, derived=f"{p.mirror:g} x {deploy}".replace("-1 x ", "-"),
                             derive=_scaled("bridle", deploy, p.mirror)))
        out.extend(law.section_fields)
    return tuple(out)


def _scaled(section, key, factor):
    return lambda d: None if d[section][key] is None else factor * d[section][key]


def _schedule_law_field():
    laws = laws_for("tethered-wing")
    return Field("bridle_law", "choice", "-", "The bridle law of every phase: " + "; ".join(
        f"{n}: {law.summary}" for n, law in laws.items()) + ".", FALLBACK_LAW.name, choices=tuple(laws))


def _phase_law_fields(k, mirror=None, retraction=False):
    """Phase k's keys of every tethered-wing law (``control.BRIDLE_LAWS``): required for phases 1, 2 (under
    their law), ``mirror`` times phase ``mirror``'s where not given; phase 5 (``retraction``) holds the fixed
    law's angle (default 0) where its law's values are not given."""
    out = []
    for name, law in laws_for("tethered-wing").items():
        for p in law.params:
            key = p.key(k)
            if retraction and law is FALLBACK_LAW:
                out.append(Field(key, "float", p.unit, f"Phase {k} (retraction) {p.what} (the {name} law, and "
                                 "every law whose phase-5 values are not given).", 0.0, p.low, p.high))
            elif retraction:
                fallback = FALLBACK_LAW.params[0].key(k)
                out.append(Field(key, "float", p.unit, f"Phase {k} (retraction) {p.what} ({name}): the retraction "
                                 "follows the law too.", None, p.low, p.high, nullable=True,
                                 derived=f"{fallback} held fixed"))
            elif mirror is None:
                out.append(Field(key, "float", p.unit, f"Phase {k} {p.what} ({name}).", None, p.low, p.high,
                                 nullable=True, derived=f"required for the {name} law"))
            else:
                of = p.key(mirror)
                out.append(Field(key, "float", p.unit, f"Phase {k} {p.what} ({name}).", None, p.low, p.high,
                                 nullable=True, derived=f"{p.mirror:g} x {of}".replace("-1 x ", "-"),
                                 derive=_scaled("schedule", of, p.mirror)))
    return out


BRIDLE_LAW = _schedule_law_field()
BRIDLE = _boom_law_fields()


# --- tethered wing ----------------------------------------------------------------------
RETRACTION_ENDS = ("length", "balance", "duration")
TETHER = (
    _f("initial_length_m", "m", "Initial tether length l_0.", REQUIRED, 1e-3, 1e6),
    _f("min_length_m", "m", "The run fails (tether_length) if the tether gets this short; the model is singular "
       "at l = 0, and below 1e-6 m the integrator cannot resolve the approach.", 0.01, 1e-6, 1e6),
)

TETHER_START = (
    _f("theta_deg", "deg", "Initial tether angle from downwind.", REQUIRED, -180.0, 180.0),
    _f("theta_dot_rad_s", "rad s⁻¹", "Initial angular velocity.", 0.0, -100.0, 100.0),
)

SET_SCHEDULE = (
    Field("kind", "choice", "-", "Schedule template.", REQUIRED, choices=("set",)),
    _i("sets", "Number of sets.", 3, 1, 100000),
    _i("cycles_per_set", "Cycles (phases 1-4) before each retraction.", 3, 1, 100000),
    _f("theta_switch_deg", "deg", "End of phase 1 (theta_switch).", REQUIRED, **ANGLE),
    _f("theta_end_deg", "deg", "End of phase 2 (theta_end).", REQUIRED, **ANGLE),
    _f("theta_switch2_deg", "deg", "End of phase 3.", None, **ANGLE, nullable=True, derived="-theta_switch_deg",
       derive=lambda d: -d["schedule"]["theta_switch_deg"]),
    _f("theta_end2_deg", "deg", "End of phase 4.", None, **ANGLE, nullable=True, derived="-theta_end_deg",
       derive=lambda d: -d["schedule"]["theta_end_deg"]),
    BRIDLE_LAW,
    *(f for k in (1, 2) for f in _phase_law_fields(k)),
    *(f for k in (3, 4) for f in _phase_law_fields(k, mirror=k - 2)),
    *_phase_law_fields(5, retraction=True),
    *_reel_pair(1, "Phase 1 reel speed l' (negative: reel in; 0: constant length)."),
    *_reel_pair(2, "Phase 2 reel speed."),
    *_reel_pair(3, "Phase 3 reel speed.", mirror=1),
    *_reel_pair(4, "Phase 4 reel speed.", mirror=2),
    *_reel_pair(5, "Phase 5 (retraction) reel speed."),
    _f("retraction_length_m", "m", "Phase 5 ends at this tether length (retraction_end: length or balance).", None,
       1e-3, 1e6, nullable=True, derived="tether.initial_length_m", derive=lambda d: d["tether"]["initial_length_m"]),
    Field("retraction_end", "choice", "-", "How phase 5 (the retraction) ends. length: at retraction_length_m, "
          "reeling at reel_speed5 (the thesis; a tether already past that length is unreachable); balance: back at "
          "retraction_length_m from either side, reeled in at |reel_speed5| where the set left the tether longer "
          "and out at phase 2's reel speed where it left it shorter (|reel_speed5| where phase 2 does not reel "
          "out): what the set reeled out is reeled in, so a set that reeled in more than out is never "
          "unreachable; duration: after retraction_duration_s at reel_speed5, wherever the tether then is. "
          "docs/control.md.", "length", choices=RETRACTION_ENDS),
    _f("retraction_duration_s", "s", "Duration of phase 5 (retraction_end: duration).", None, 1e-6, 1e6,
       nullable=True, derived="required for retraction_end: duration"),
)

HALF_SCHEDULE = (
    Field("kind", "choice", "-", "Schedule template.", REQUIRED, choices=("half-cycle",)),
    BRIDLE_LAW,
    *_phase_law_fields(1),
    *_reel_pair(1, "Reel-in phase reel speed (negative)."),
    _f("theta_dot_target_rad_s", "rad s⁻¹", "The reel-in phase ends when theta' reaches this.", REQUIRED,
       -100.0, 100.0),
    *_phase_law_fields(2),
    *_reel_pair(2, "Reel-out phase reel speed (positive)."),
    _f("theta_dot_final_rad_s", "rad s⁻¹", "The reel-out phase ends when theta' reaches this.", 0.0, -100.0, 100.0),
)

REPLAY_SCHEDULE = (
    Field("kind", "choice", "-", "Schedule template.", REQUIRED, choices=("replay",)),
    _i("periods", "Periods of the table replayed, one cycle each.", 1, 1, 100000),
    _fs("time_s", "s", "Knot times from the period's start: 0 first, increasing, the period last (n + 1 knots). "
        "The table's clock: not read by the run, which is indexed by theta; the replay's drift is measured "
        "against it.", 0.0, 1e6, derived="required for the replay"),
    _fs("theta_deg", "deg", "theta at every knot (n + 1; the last equals the first): piece k ends where theta "
        "reaches knot k + 1 (or theta' its value, below).", -180.0, 180.0,
        derived="required for the replay"),
    _fs("theta_dot_rad_s", "rad s⁻¹", "theta' at every knot (n + 1; the last equals the first): near the stroke's "
        "ends, where theta hardly moves, a piece ends where theta' reaches its knot's value instead (the rule: "
        "docs/optimal-control.md, Replay).", -100.0, 100.0, derived="required for the replay"),
    _fs("beta_deg", "deg", "Bridle angle command of each of the n pieces, held through it.", **ANGLE,
        derived="required for the replay"),
    _fs("reel_speed_m_s", "m s⁻¹", "Reel speed command of each piece (negative: reel in).", **REEL,
        derived="required for the replay"),
    Field("bridle", "choice", "-", "beta: each piece holds its bridle angle beta_deg (open loop); alpha-tracking: "
          "each piece holds its angle of attack alpha_deg by the alpha-tracking law (beta = alpha + the measured "
          "inflow angle: a feedback that holds the optimum's alpha in a gust).", "beta",
          choices=("beta", "alpha-tracking")),
    _fs("alpha_deg", "deg", "Angle of attack of each piece (n), held with bridle: alpha-tracking.", **ANGLE,
        derived="required for bridle: alpha-tracking"),
    Field("resync", "choice", "-", "How a piece ends. knots: where theta reaches its end knot (theta' near the "
          "stroke's ends); a wing that misses a knot fails there. strokes: where theta reaches its knot on the "
          "table's stroke or the stroke turns, whichever comes first; the pieces a stroke did not reach are passed "
          "over and the next stroke starts at the turn (the tracking mode: docs/optimal-control.md, Replay).",
          "knots", choices=RESYNC),
    _fs("length_m", "m", "Tether length at every knot (n + 1; the last equals the first): the reference of the "
        "length feedback.", 0.0, 1e6, derived="required for length_gain_per_s > 0"),
    _f("length_gain_per_s", "s⁻¹", "Gain k of a feedback of the tether length on each piece's reel speed, l' = "
       "v + k (l_ref(theta) - l), l_ref linear in theta between the piece's knots (length_m); 0: none, the "
       "table's reel speeds as they are.", 0.0, 0.0, 100.0),
)

# the boom's replay: the same table without the reel (the boom's length is fixed)
BOOM_REPLAY_SCHEDULE = tuple(f for f in REPLAY_SCHEDULE if f.key not in ("reel_speed_m_s", "length_m",
                                                                           "length_gain_per_s"))

BASE_COMMON = {"wind": WIND, "wing": WING, "polar": POLAR, "solver": SOLVER}
BASE_SYSTEM = {
    "rigid-boom": {"boom": BOOM, "start": BOOM_START, "bridle": BRIDLE},
    "tethered-wing": {"tether": TETHER, "start": TETHER_START},
}


def _with_effects(sections, systems):
    """``sections`` with the keys of every registered effect of ``systems`` appended to their section (a section of
    their own where it has none), in the registry's order (``components.EFFECTS``)."""
    out = {name: tuple(fields) for name, fields in sections.items()}
    for effect in EFFECTS:
        if all(effect.applies(s) for s in systems):
            out[effect.section] = out.get(effect.section, ()) + tuple(effect.fields)
    return out


COMMON_SECTIONS = _with_effects(BASE_COMMON, tuple(BASE_SYSTEM))
SYSTEM_SECTIONS = {system: {name: fields for name, fields in _with_effects(secs, (system,)).items()
                            if name not in COMMON_SECTIONS or name in secs}
                   for system, secs in BASE_SYSTEM.items()}
SCHEDULES = {
    "rigid-boom": {"boom-cycle": BOOM_SCHEDULE, "replay": BOOM_REPLAY_SCHEDULE},
    "tethered-wing": {"set": SET_SCHEDULE, "half-cycle": HALF_SCHEDULE, "replay": REPLAY_SCHEDULE},
}
_ORDER = ("wind", "wing", "polar", "boom", "tether", "winch", "actuator", "start", "bridle", "schedule", "solver")
# sections of effects that declare a new one stand before start, in the registry's order
SECTION_ORDER = _ORDER[:_ORDER.index("start")] + tuple(
    dict.fromkeys(e.section for e in EFFECTS if e.section not in _ORDER)) + _ORDER[_ORDER.index("start"):]


COMMON_SECTIONS = {name: COMMON_SECTIONS[name] for name in SECTION_ORDER if name in COMMON_SECTIONS}


def sections_for(system, schedule_kind):
    """Ordered {section: fields} for a system and schedule kind."""
    out = {}
    table = {**COMMON_SECTIONS, **SYSTEM_SECTIONS[system], "schedule": SCHEDULES[system][schedule_kind]}
    for name in SECTION_ORDER:
        if name in table:
            out[name] = table[name]
    return out


@functools.lru_cache(maxsize=None)
def field_index(system, schedule_kind):
    """{``section.key``: (position, section, Field)} of a system and schedule kind, in the schema's order (computed
    once: a sweep point's updates are checked in this order, as a full validation meets them)."""
    every = [(sec, f) for sec, fields in sections_for(system, schedule_kind).items() for f in fields]
    return MappingProxyType({f"{sec}.{f.key}": (k, sec, f) for k, (sec, f) in enumerate(every)})


@functools.lru_cache(maxsize=None)
def bare_keys(system, schedule_kind):
    """{key: [``section.key``, ...]} of every key name of a system and schedule kind, sections in the schema's
    order (``Scenario.resolve_key`` reads a bare key here)."""
    out = {}
    for full, (_, sec, f) in field_index(system, schedule_kind).items():
        out.setdefault(f.key, []).append(full)
    return MappingProxyType({key: tuple(hits) for key, hits in out.items()})  # cached: read-only


def schema_names():
    """Every name the schema defines: sections, keys (bare and dotted), systems, schedule kinds and choices.

    Messages may show these as they are; any other text the user wrote is shown by its length only.
    """
    names = set(SECTION_ORDER) | set(SYSTEM_SECTIONS) | {f.key for f in TOP}
    sections = dict(COMMON_SECTIONS)
    for system, secs in SYSTEM_SECTIONS.items():
        sections.update(secs)
        for kind, fields in SCHEDULES[system].items():
            names.add(kind)
            sections[f"schedule:{kind}"] = fields
    for sec, fields in sections.items():
        sec = sec.partition(":")[0]
        for f in fields:
            names.update({f.key, f"{sec}.{f.key}", *(f.choices or ())})
    return frozenset(names)


def list_fields():
    """Every list-valued (``floats``) field of any section."""
    every = list(COMMON_SECTIONS.values()) + [f for sec in SYSTEM_SECTIONS.values() for f in sec.values()] + \
        [f for sch in SCHEDULES.values() for f in sch.values()]
    return [f for fields in every for f in fields if f.type == "floats"]


def resolved(data):
    """A copy of validated scenario data with every null derived key replaced by its value (``Field.derive``).

    The one place the derived defaults are computed (the mirrored return stroke, the start
    angle of the boom, the retraction length, ...): building and cross-key checks read this.
    """
    out = {k: (dict(v) if isinstance(v, dict) else v) for k, v in data.items()}
    for name, f in _derived_fields(data["system"], data["schedule"]["kind"]):
        if out[name][f.key] is None:
            out[name][f.key] = f.derive(out)
    return out


@functools.lru_cache(maxsize=None)
def _derived_fields(system, schedule_kind):
    """(section, field) of every derived field of a system and schedule kind, in the schema's order (``resolved``
    derives them in it: a derivation may read one derived before it); computed once, not at each of a sweep
    point's three calls."""
    return tuple((name, f) for name, fields in sections_for(system, schedule_kind).items() for f in fields
                 if f.derive is not None)


def is_finite_number(x):
    return isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(float(x))
