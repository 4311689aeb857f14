"""The scenario file format: every key, its unit, its range and its default.

This table is the single source of truth: validation, ``tetherwing show`` and
the generated parameter reference (docs/parameters.md) all read it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Callable, Optional, Tuple

from ..engines import DEFAULT_ENGINE, ENGINES
from ..errors import SEED_MAX, InputError
from ..wind import (REFERENCE_INTENSITY, edc_amplitude, eog_amplitude, extreme_speeds, kaimal_length_scales,
                    ntm_sigma, turbulence_scale_parameter, von_karman_length_scale)

REQUIRED = object()
MAX_LIST = 100_000  # entries of a list-valued key (a wind table)


@dataclass(frozen=True)
class Field:
    """One scenario key.

    ``low``/``high`` bound numbers; ``open_low``/``open_high`` make the bound strict.
    ``nullable`` keys accept null, meaning "derived": ``derived`` says from what, and
    ``derive`` (a function of the whole scenario data) computes it (see ``resolved``).
    """

    key: str
    type: str                 # float | int | bool | str | choice | floats (a list of numbers, each in the range)
    unit: str
    doc: str
    default: Any = REQUIRED
    low: Optional[float] = None
    high: Optional[float] = None
    open_low: bool = False
    open_high: bool = False
    choices: Tuple[str, ...] = ()
    nullable: bool = False
    derived: str = ""
    derive: Optional[Callable[[dict], Any]] = None

    def range_text(self):
        if self.type == "choice":
            return "one of " + ", ".join(self.choices)
        if self.type == "bool":
            return "true or false"
        if self.type == "str":
            return "text"
        lo = "-inf" if self.low is None else f"{self.low:g}"
        hi = "inf" if self.high is None else f"{self.high:g}"
        left = "(" if (self.open_low or self.low is None) else "["
        right = ")" if (self.open_high or self.high is None) else "]"
        kind = "an integer" if self.type == "int" else "a finite number"
        if self.type == "floats":
            return f"a list of 1 to {MAX_LIST} finite numbers, each in {left}{lo}, {hi}{right}"
        return f"{kind} in {left}{lo}, {hi}{right}"


def _f(key, unit, doc, default=REQUIRED, low=None, high=None, open_low=False, open_high=False, nullable=False,
       derived="", derive=None):
    return Field(key, "float", unit, doc, default, low, high, open_low, open_high, (), nullable, derived, derive)


def _fs(key, unit, doc, low=None, high=None, derived="", derive=None):
    return Field(key, "floats", unit, doc, None, low, high, nullable=True, derived=derived, derive=derive)


def _i(key, doc, default=REQUIRED, low=None, high=None, nullable=False, derived=""):
    return Field(key, "int", "-", doc, default, low, high, nullable=nullable, derived=derived)


ANGLE = dict(low=-360.0, high=360.0)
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

WIND_MODELS = ("steady", "steps", "ramps", "eog", "edc", "turbulence", "file")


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
          "docs/wind.md.", "steady", choices=WIND_MODELS),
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
    Field("added_mass", "bool", "-", "Add the potential-flow added mass of the wing normal to its chord, "
          "rho pi c^2 b / 4 (Newman 1977), and its whole force -d/dt[m_a n (n.u)]: a few percent of the thesis's "
          "wing's mass in air, many times it in water; needs the bridle actuator. Off in the thesis.", False),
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
    Field("method", "choice", "-", "Runge-Kutta pair, by solve_ivp's name: DOP853 (8th order, 7th-order dense "
          "output; both engines) or RK45 (Dormand-Prince 5(4); scipy engine only).", "DOP853",
          choices=("DOP853", "RK45")),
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
       derived="-schedule.theta_end_deg (the thesis starts at theta_start = -theta_end)",
       derive=lambda d: -d["schedule"]["theta_end_deg"]),
    _f("theta_dot_rad_s", "rad s⁻¹", "Initial angular velocity.", 0.0, -100.0, 100.0),
)

BOOM_SCHEDULE = (
    Field("kind", "choice", "-", "Schedule template.", REQUIRED, choices=("boom-cycle",)),
    _f("theta_end_deg", "deg", "Stroke end theta_end; one cycle is 0 -> theta_end -> -theta_end -> 0.", REQUIRED,
       1e-6, 180.0, open_high=True),
    _i("cycles", "Complete cycles after the lead-in from the start angle to 0.", 4, 1, 100000),
)

BRIDLE = (
    Field("law", "choice", "-", "fixed: beta on the deploy stroke, its mirror on the return; torque-max: the "
          "quasi-static law of section 2.4; alpha-tracking: beta set from the measured inflow angle so that the "
          "angle of attack is alpha_deg on the deploy stroke, return_alpha_deg on the return.", REQUIRED,
          choices=("fixed", "torque-max", "alpha-tracking")),
    _f("alpha_deg", "deg", "Deploy-stroke target angle of attack (alpha-tracking).", None, **ANGLE, nullable=True,
       derived="required for alpha-tracking"),
    _f("return_alpha_deg", "deg", "Return-stroke target angle of attack (alpha-tracking).", None, **ANGLE,
       nullable=True, derived="-alpha_deg",
       derive=lambda d: None if d["bridle"]["alpha_deg"] is None else -d["bridle"]["alpha_deg"]),
    _f("beta_deg", "deg", "Deploy-stroke bridle angle (fixed law).", None, **ANGLE, nullable=True,
       derived="required for the fixed law"),
    _f("return_beta_deg", "deg", "Return-stroke bridle angle (fixed law).", None, **ANGLE, nullable=True,
       derived="-beta_deg",
       derive=lambda d: None if d["bridle"]["beta_deg"] is None else -d["bridle"]["beta_deg"]),
    _f("table_theta_min_deg", "deg", "Torque-max table: smallest theta.", -90.0, -180.0, 180.0),
    _f("table_theta_max_deg", "deg", "Torque-max table: largest theta.", 90.0, -180.0, 180.0),
    _i("table_theta_points", "Torque-max table: theta nodes.", 181, 2, 100000),
    _f("table_theta_dot_min_rad_s", "rad s⁻¹", "Torque-max table: smallest theta'.", -0.1, -1e3, 1e3),
    _f("table_theta_dot_max_rad_s", "rad s⁻¹", "Torque-max table: largest theta'.", 0.1, -1e3, 1e3),
    _i("table_theta_dot_points", "Torque-max table: theta' nodes.", 201, 2, 100000),
    _f("table_arm_m", "m", "Torque-max table: arm length the quasi-static optimum is computed for.", None, 1e-3, 1e5,
       nullable=True, derived="boom.length_m (the thesis's Figs. 2.9-2.11 fit a 5 m arm)",
       derive=lambda d: d["boom"]["length_m"]),
)

def _mirror(key):
    return lambda d: None if d["schedule"][key] is None else -d["schedule"][key]


BRIDLE_LAW = Field("bridle_law", "choice", "-", "fixed: each phase holds its beta; alpha-tracking: the wing "
                   "measures its inflow angle gamma and sets beta = alpha_target + gamma, so that the angle of attack "
                   "is the phase's target (through the actuator, with its lag and rate limit).", "fixed",
                   choices=("fixed", "alpha-tracking"))


def _alphas(n):
    """Target angles of attack of phases 1..n (alpha-tracking); 3 and 4 mirror 1 and 2 like the bridle angles."""
    out = []
    for k in range(1, n + 1):
        if k <= 2:
            out.append(_f(f"alpha{k}_deg", "deg", f"Phase {k} target angle of attack (alpha-tracking).", None, **ANGLE,
                          nullable=True, derived="required for alpha-tracking"))
        else:
            out.append(_f(f"alpha{k}_deg", "deg", f"Phase {k} target angle of attack.", None, **ANGLE, nullable=True,
                          derived=f"-alpha{k - 2}_deg", derive=_mirror(f"alpha{k - 2}_deg")))
    return out


# --- tethered wing ----------------------------------------------------------------------
TETHER = (
    _f("initial_length_m", "m", "Initial tether length l_0.", REQUIRED, 1e-3, 1e6),
    _f("min_length_m", "m", "The run fails (tether_length) if the tether gets this short; the model is singular "
       "at l = 0, and below 1e-6 m the integrator cannot resolve the approach.", 0.01, 1e-6, 1e6),
    Field("slack", "bool", "-", "The tether cannot push: where its tension would fall below 0 it goes slack and the "
          "wing flies free; it snaps taut (inelastically) where the wing reaches the tether length again. The "
          "thesis lets the tether push (false).", False),
    _f("diameter_m", "m", "Tether diameter d: its cross-flow drag (drag_model) and its mass rho_t pi d^2 / 4 per "
       "metre. 0 in the thesis (no drag, no mass).", 0.0, 0.0, 0.1),
    Field("drag_model", "choice", "-", "The tether's drag: distributed (the cross-flow drag of the straight line, "
          "1/2 rho d C_D,t |v_perp| v_perp per metre across it, integrated along it exactly: a moment about the "
          "ground station, no radial force) or lumped (the field's quarter rule: C_D,t d l / (4 S) added to the "
          "wing's drag coefficient along its apparent wind, exact only in still air at constant length; kept for "
          "comparison). docs/realistic.md.", "distributed", choices=("distributed", "lumped")),
    _f("drag_coefficient", "-", "Cross-flow drag coefficient C_D,t of the tether (about 1 for a cylinder; 0.958 in "
       "KiteModels.jl).", 1.0, 0.0, 3.0),
    _f("density_kg_m3", "kg m⁻³", "Tether material density rho_t (Dyneema SK75: 970; 724 as a braided line in "
       "KiteModels.jl).", 970.0, 0.0, 3000.0),
)

WINCH = (
    _f("drum_radius_m", "m", "Drum radius r_d (0.1615 m: the TU Delft 20 kW ground station, Fechner et al. 2015).",
       0.1615, 0.01, 5.0),
    _f("inertia_kg_m2", "kg m²", "Inertia J of drum, gearbox and machine at the drum; the reel motion's mass is "
       "J / r_d^2.", 0.0, 0.0, 1e4),
    _f("max_torque_N_m", "N m", "Machine torque limit at the drum; the force limit at the tether is this / r_d.", None,
       1e-3, 1e7, nullable=True, derived="no limit"),
    _f("max_speed_m_s", "m s⁻¹", "Reel speed limit: commands beyond are held at it.", None, 1e-3, 1e3,
       nullable=True, derived="no limit"),
    _f("max_power_W", "W", "Machine power limit.", None, 1.0, 1e9, nullable=True, derived="no limit"),
    _f("speed_time_constant_s", "s", "Speed control: l'' = (command - l') / this. 0: the reel speed is the phase's "
       "command at once (the thesis); > 0 makes the reel speed a state that follows the drum's dynamics.", 0.0,
       0.0, 100.0),
    _f("max_acceleration_m_s2", "m s⁻²", "Speed control: |l''| limit (the ramp between two commands).", None, 1e-3,
       1e4, nullable=True, derived="no limit"),
    _f("generator_efficiency", "-", "Electrical over mechanical power while generating.", 1.0, 0.01, 1.0),
    _f("motor_efficiency", "-", "Mechanical over electrical power while motoring.", 1.0, 0.01, 1.0),
    _f("viscous_friction_N_s_m", "N s m⁻¹", "Drum friction per reel speed, at the tether.", 0.0, 0.0, 1e6),
    _f("coulomb_friction_N", "N", "Drum dry friction at the tether (a smooth sign through 0.15 m/s).", 0.0, 0.0, 1e6),
    Field("reel_out_control", "choice", "-", "Control of the reel-out phases: speed (the reel speed follows the "
          "phase's command), generator (torque control tau = k_w omega, the tethered analogue of the boom's "
          "k_gen; the reel speed follows from the dynamics), tension (torque control at a tension set-point). The "
          "other phases are speed controlled.", "speed", choices=("speed", "generator", "tension")),
    _f("generator_constant_N_m_s", "N m s", "k_w of the generator law tau = k_w omega (reel_out_control: generator).",
       None, 0.0, 1e7, nullable=True, derived="required for the generator control"),
    _f("tension_setpoint_N", "N", "Tension the machine holds on reel-out (reel_out_control: tension).", None, 0.0,
       1e7, nullable=True, derived="required for the tension control"),
)

ACTUATOR = (
    _f("time_constant_s", "s", "The bridle angle follows its law's command with this first-order lag; 0: at once "
       "(the thesis).", 0.0, 0.0, 100.0),
    _f("max_rate_deg_s", "deg s⁻¹", "The actuator's largest rate |d beta / dt| (needs a time constant > 0).", None,
       1e-3, 1e6, nullable=True, derived="no limit"),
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
    _f("beta1_deg", "deg", "Phase 1 bridle angle (fixed law; not read under alpha-tracking).", None, **ANGLE,
       nullable=True, derived="required for the fixed law"),
    _f("beta2_deg", "deg", "Phase 2 bridle angle.", None, **ANGLE, nullable=True, derived="required for the fixed law"),
    _f("beta3_deg", "deg", "Phase 3 bridle angle.", None, **ANGLE, nullable=True, derived="-beta1_deg",
       derive=_mirror("beta1_deg")),
    _f("beta4_deg", "deg", "Phase 4 bridle angle.", None, **ANGLE, nullable=True, derived="-beta2_deg",
       derive=_mirror("beta2_deg")),
    *_alphas(4),
    _f("beta5_deg", "deg", "Phase 5 (retraction) bridle angle (fixed; see alpha5_deg).", 0.0, **ANGLE),
    _f("alpha5_deg", "deg", "Phase 5 (retraction) target angle of attack: with bridle_law alpha-tracking, the "
       "retraction tracks it too.", None, **ANGLE, nullable=True, derived="beta5_deg held fixed"),
    *_reel_pair(1, "Phase 1 reel speed l' (negative: reel in; 0: constant length)."),
    *_reel_pair(2, "Phase 2 reel speed."),
    *_reel_pair(3, "Phase 3 reel speed.", mirror=1),
    *_reel_pair(4, "Phase 4 reel speed.", mirror=2),
    *_reel_pair(5, "Phase 5 (retraction) reel speed."),
    _f("retraction_length_m", "m", "Phase 5 ends at this tether length.", None, 1e-3, 1e6,
       nullable=True, derived="tether.initial_length_m", derive=lambda d: d["tether"]["initial_length_m"]),
)

HALF_SCHEDULE = (
    Field("kind", "choice", "-", "Schedule template.", REQUIRED, choices=("half-cycle",)),
    BRIDLE_LAW,
    _f("beta1_deg", "deg", "Reel-in phase bridle angle.", None, **ANGLE, nullable=True,
       derived="required for the fixed law"),
    _f("alpha1_deg", "deg", "Reel-in phase target angle of attack.", None, **ANGLE, nullable=True,
       derived="required for alpha-tracking"),
    *_reel_pair(1, "Reel-in phase reel speed (negative)."),
    _f("theta_dot_target_rad_s", "rad s⁻¹", "The reel-in phase ends when theta' reaches this.", REQUIRED,
       -100.0, 100.0),
    _f("beta2_deg", "deg", "Reel-out phase bridle angle.", None, **ANGLE, nullable=True,
       derived="required for the fixed law"),
    _f("alpha2_deg", "deg", "Reel-out phase target angle of attack.", None, **ANGLE, nullable=True,
       derived="required for alpha-tracking"),
    *_reel_pair(2, "Reel-out phase reel speed (positive)."),
    _f("theta_dot_final_rad_s", "rad s⁻¹", "The reel-out phase ends when theta' reaches this.", 0.0, -100.0, 100.0),
)

REPLAY_SCHEDULE = (
    Field("kind", "choice", "-", "Schedule template.", REQUIRED, choices=("replay",)),
    _i("periods", "Periods of the table replayed, one cycle each.", 3, 1, 100000),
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
)

COMMON_SECTIONS = {"wind": WIND, "wing": WING, "polar": POLAR, "actuator": ACTUATOR, "solver": SOLVER}
SYSTEM_SECTIONS = {
    "rigid-boom": {"boom": BOOM, "start": BOOM_START, "bridle": BRIDLE},
    "tethered-wing": {"tether": TETHER, "winch": WINCH, "start": TETHER_START},
}
SCHEDULES = {
    "rigid-boom": {"boom-cycle": BOOM_SCHEDULE},
    "tethered-wing": {"set": SET_SCHEDULE, "half-cycle": HALF_SCHEDULE, "replay": REPLAY_SCHEDULE},
}
SECTION_ORDER = ("wind", "wing", "polar", "boom", "tether", "winch", "actuator", "start", "bridle", "schedule",
                 "solver")


def sections_for(system, schedule_kind):
    """Ordered {section: fields} for a system and schedule kind."""
    out = {}
    table = {**COMMON_SECTIONS, **SYSTEM_SECTIONS[system], "schedule": SCHEDULES[system][schedule_kind]}
    for name in SECTION_ORDER:
        if name in table:
            out[name] = table[name]
    return out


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
    for name, fields in sections_for(data["system"], data["schedule"]["kind"]).items():
        for f in fields:
            if f.derive is not None and out[name][f.key] is None:
                out[name][f.key] = f.derive(out)
    return out


def is_finite_number(x):
    return isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(float(x))
