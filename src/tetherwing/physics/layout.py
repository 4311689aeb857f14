"""Names of every slot: state, auxiliary outputs, parameters, codes.

This is the one place where the state vector, the auxiliary outputs of the right-hand
side and the parameter vector are laid out. Everything else reads these names; no other
module writes a slot index or a state size as a literal. Module-level integers are
compile-time constants for numba. The effects' parameter slots are written here, between the
``effect-slots`` marks, from each effect's declaration (``components``, ``Effect.slots``).
"""

# --- system kinds
SYSTEM_BOOM = 0
SYSTEM_TETHER = 1

# --- parameter vector slots (all SI)
P_WIND_SPEED = 0          # V_inf [m s-1]
P_DENSITY = 1             # rho [kg m-3]
P_AREA = 2                # S = span * chord [m2]
P_ASPECT_RATIO = 3        # AR = span / chord [-]
P_SPAN_EFFICIENCY = 4     # e [-]
P_LIFT_FACTOR = 5         # a/a0 of Eq. 2.9, 1 when the correction is off [-]
P_WING_MASS = 6           # m [kg]
P_BOOM_LENGTH = 7         # l_b [m] (rigid boom)
P_INERTIA = 8             # I_boom + I_kite [kg m2] (rigid boom)
P_GENERATOR_CONSTANT = 9  # k_gen [N m s] (rigid boom)
P_MIN_LENGTH = 10         # tether floor [m] (tethered wing)
# --- beyond the thesis (the general right-hand sides of tethered_wing and rigid_boom); each neutral by default
P_EFFECTS = 11            # 1 when any effect below is on: the right-hand side takes the general path
N_THESIS_PARAMS = 12      # the slots above; the effects' follow, written from their declarations:
# <effect-slots> written by scripts/write_effects.py from each effect's ``slots`` (components); do not edit
# tether (components/tether_line.py)
P_SLACK = 12  # 1: the tether cannot push; it goes slack and snaps taut again
P_TETHER_DIAMETER = 13  # d [m]
P_TETHER_DRAG = 14  # C_D,t of the tether's cross-flow [-]
P_TETHER_LINE_DENSITY = 15  # mu = rho_t pi d^2 / 4 [kg m-1]
P_TETHER_DRAG_MODEL = 16  # TETHER_DRAG_DISTRIBUTED (the line's cross-flow drag, a moment) or TETHER_DRAG_LUMPED
# winch (components/winch.py)
P_DRUM_MASS = 17  # J / r_d^2, the drum and machine's inertia as a mass at the tether [kg]
P_WINCH_FORCE_LIMIT = 18  # machine torque limit / r_d [N] (inf: none)
P_WINCH_SPEED_LIMIT = 19  # |reel speed| limit [m s-1] (inf: none)
P_WINCH_POWER_LIMIT = 20  # machine power limit [W] (inf: none)
P_WINCH_TIME_CONSTANT = 21  # speed control: reel acceleration = (command - speed) / this [s]
P_WINCH_ACCEL_LIMIT = 22  # speed control: |reel acceleration| limit [m s-2]
P_GENERATOR_EFFICIENCY = 23  # electrical / mechanical power while generating [-]
P_MOTOR_EFFICIENCY = 24  # mechanical / electrical power while motoring [-]
P_FRICTION_VISCOUS = 25  # drum friction per reel speed [N s m-1]
P_FRICTION_COULOMB = 26  # drum dry friction [N]
P_REEL_OUT_CONTROL = 27  # control of reel-out phases: CONTROL_SPEED, CONTROL_GENERATOR, CONTROL_TENSION
P_WINCH_GENERATOR_GAIN = 28  # generator law: machine force = gain x reel speed [N s m-1]
P_WINCH_TENSION_SETPOINT = 29  # tension control: machine force [N]
# actuator (components/actuator.py)
P_BRIDLE_TIME_CONSTANT = 30  # bridle actuator: first-order lag [s] (0: beta follows its law at once)
P_BRIDLE_RATE_LIMIT = 31  # bridle actuator: |d beta / dt| limit [rad s-1] (inf: none)
P_BRIDLE_LEAD = 32  # bridle actuator's lead compensator: time constant tau_c [s] (0: none; physics.actuator)
# added_mass (components/added_mass.py)
P_ADDED_MASS = 33  # m_a, added mass of the wing normal to its chord [kg]
# environment (components/environment.py)
P_VERTICAL = 34  # 1: the plane of motion is vertical (theta an elevation, z = h + r sin theta); 0: horizontal
P_GRAVITY = 35  # g along -z in the plane [m s-2] (0 in a horizontal plane)
P_STATION_HEIGHT = 36  # h, the ground station's (drum's, boom pivot's) height above the ground [m]
P_BOOM_MASS_MOMENT = 37  # m_b l_b / 2, the boom's first mass moment about its pivot [kg m] (rigid boom)
# shear (components/shear.py)
P_SHEAR = 38  # SHEAR_NONE, SHEAR_POWER or SHEAR_LOG (physics.shear)
P_SHEAR_EXPONENT = 39  # power law: V(z) = V_ref (z / z_ref)^this [-]
P_SHEAR_ROUGHNESS = 40  # log law: V(z) = V_ref ln(z / z_0) / ln(z_ref / z_0), z_0 [m]
P_SHEAR_HEIGHT = 41  # z_ref, where the wind's speed is V_ref (wind.speed_m_s and its history) [m]
# pod (components/pod.py)
P_POD_DRAG = 42  # (C_D A) / S of the pod and bridle, their share of the wing's drag coefficient [-]
N_PARAMS = 43
# </effect-slots>

# --- the wind's profile over height (physics.shear)
SHEAR_NONE = 0
SHEAR_POWER = 1
SHEAR_LOG = 2

# --- the tether's drag (physics.tether_drag)
TETHER_DRAG_DISTRIBUTED = 0  # the cross-flow drag of the straight line, integrated along it: a moment, no radial force
TETHER_DRAG_LUMPED = 1       # the field's quarter rule: C_D,t d l / (4 S) added to the wing's drag coefficient

# --- winch control of the reel-out phases
CONTROL_SPEED = 0         # speed control: the reel speed follows the phase's command
CONTROL_GENERATOR = 1     # torque control: machine force = generator gain x reel speed
CONTROL_TENSION = 2       # torque control: machine force = tension set-point

# --- state vector: the slots every model has, in this order
Y_THETA = 0       # theta [rad]
Y_THETA_DOT = 1   # theta' [rad s-1]
Y_LENGTH = 2      # tether length l [m] (the boom length for the rigid boom, constant)
Y_ENERGY = 3      # harvested energy, the integral of power [J]
STATE_NAMES = ("theta_rad", "theta_dot_rad_s", "length_m", "energy_J")
N_STATE = len(STATE_NAMES)

# --- optional states: present only where a scenario needs them (their index is model.slots[S_*],
# -1 where absent), so that a scenario without them integrates the thesis's four states exactly
S_REEL_SPEED = 0      # drum reel speed [m s-1], when it follows winch dynamics
S_ELECTRICAL = 1      # electrical energy at the machine [J], positive when generated
S_WINCH_LOSS = 2      # friction and conversion losses of the winch [J]
S_LIMIT_TIME = 3      # time at a winch limit (force, power or speed) [s]
S_BETA = 4            # bridle angle [rad], when it follows its actuator
S_RADIUS = 5          # the wing's distance from the ground station [m] (the tether length while taut)
S_RADIUS_RATE = 6     # its rate [m s-1]
S_SLACK = 7           # 1 while the tether is slack, else 0 (changed only at events)
S_SLACK_TIME = 8      # time slack [s]
S_SNAPS = 9           # times the tether snapped taut
S_SNAP_LOSS = 10      # kinetic energy the snaps destroyed [J]
S_LINE_LOSS = 11      # kinetic energy of the tether's line lost where it went slack [J] (a slack tether with mass)
S_LEAD = 12           # the lead compensator's state x [rad]: the law's command filtered by tau_c (physics.actuator)
N_BUILT_IN_STATES = 13
# <effect-states> written by scripts/write_effects.py from each effect's ``own_states`` (components); do not edit
# shear (components/shear.py)
S_WIND_SEEN = 13  # the integral of the wind speed at the wing, V(z(t), t) [m] (its mean is Loyd's wind)
EFFECT_STATES = ('wind_seen_m',)
EFFECT_QUADRATURES = (S_WIND_SEEN,)
# </effect-states>
OPTIONAL_STATES = ("reel_speed_m_s", "electrical_energy_J", "winch_loss_J", "winch_limit_time_s",
                   "beta_actuator_rad", "radius_m", "radius_rate_m_s", "slack", "slack_time_s", "snaps",
                   "snap_loss_J", "line_loss_J", "beta_lead_rad") + EFFECT_STATES
N_OPTIONAL = len(OPTIONAL_STATES)
# bookkeeping states: times and counts (integrals of indicators) and flags changed only at events. They follow
# the states the step control sees, stand after them in y, and are left out of the error estimate (as CVODES's
# quadrature variables can be): an indicator's jump would only make the control reject steps. The energies
# (electrical, losses) are not among them: they are results, and their integrands have kinks (eta_g P
# generating, P / eta_m motoring) that the error estimate must see to keep them to the tolerance
QUADRATURES = (S_LIMIT_TIME, S_SLACK, S_SLACK_TIME, S_SNAPS, S_SNAP_LOSS, S_LINE_LOSS) + EFFECT_QUADRATURES

# --- auxiliary outputs of the right-hand side (quantities at a state, not integrated)
A_TENSION = 0     # tether tension T [N] (rigid boom: radial pull of the wing on the boom tip)
A_ALPHA = 1       # angle of attack [rad]
A_SPEED = 2       # apparent wind speed |v_a| [m s-1]
A_BETA = 3        # bridle angle [rad]
A_POWER = 4       # generator (boom) or drum (tether) power [W]
A_LIFT_COEFFICIENT = 5   # C_L [-]
A_DRAG_COEFFICIENT = 6   # C_D [-], induced drag included
A_LIFT = 7        # L [N]
A_DRAG = 8        # D [N]
A_ELECTRICAL_POWER = 9   # electrical power at the machine [W] (the mechanical power where no winch is modelled)
A_MACHINE_FORCE = 10     # the machine's braking force at the tether [N] (the tension where no winch is modelled)
A_REEL_SPEED = 11        # drum reel speed [m s-1]
A_BETA_COMMAND = 12      # bridle angle the law commands [rad] (= beta without an actuator)
A_TAUT_TENSION = 13      # least tension along the taut tether [N] (at the drum or at the wing; 0 while slack): a slack
                         # tether goes slack where it falls to 0
A_LIMIT_DEMAND = 14      # the winch's demand as a fraction of its limit (force, power or speed) [-]: > 1 is limited
A_WIND_SPEED = 15        # free-stream speed V(t) at the wing [m s-1] (V(z, t) at its height z with shear)
A_WIND_DIRECTION = 16    # free-stream direction phi(t) from the i axis, positive towards +theta [rad]
AUX_NAMES = ("tension_N", "alpha_rad", "apparent_wind_m_s", "beta_rad", "power_W", "lift_coefficient",
             "drag_coefficient", "lift_N", "drag_N", "electrical_power_W", "machine_force_N", "drum_speed_m_s",
             "beta_command_rad", "taut_tension_N", "winch_demand", "wind_speed_m_s", "wind_direction_rad")
N_AUX = len(AUX_NAMES)

# --- mode events of the model (physics.modes): where the dynamics change form, with a reset
M_SLACKEN = 0     # the taut tension falls to 0: the tether goes slack
M_SNAP = 1        # the wing reaches the tether length: the tether snaps taut
N_RESET_EVENTS = 2  # the tether's; the effects' mode events that end the run follow (effect-events, below)

# --- bridle laws (the compiled dispatch is physics.laws.bridle_command)
LAW_FIXED = 0
LAW_TABLE = 1
LAW_ALPHA = 2     # angle-of-attack tracking: beta = alpha_target + gamma (the inflow angle)
LAW_THETA_LINEAR = 3  # beta scheduled on the tether (boom) angle: beta = beta_0 + k theta
N_REEL_PARAMS = 5  # a phase's length feedback on its reel speed (physics.reel.reel_command): gain [s-1] (0: none),
#                    theta_a, theta_b [rad], l_a, l_b [m]: the reference length, linear in theta from (theta_a, l_a) to
#                    (theta_b, l_b) and held beyond them
N_LAW_PARAMS = 2  # parameters a law may take per phase (physics.laws); more need only a larger number here

# --- the free stream (physics.wind): uniform in the plane, piecewise in time. model.wind_knots holds the
# times where its formula changes (the engines' steps end there); row k of model.wind_table is the formula
# on [knot k-1, knot k), the last row from the last knot on; phase.wind is the row in force (-1: steady V_inf)
WIND_LINEAR = 0   # V = a + b tau, phi = c + d tau (steps, ramps, series)
WIND_EOG = 1      # IEC extreme operating gust: V = a - 0.37 b sin(3 pi tau / c) (1 - cos(2 pi tau / c)), phi = d
WIND_EDC = 2      # IEC extreme direction change: V = a, phi = d + b (1 - cos(pi tau / c)) / 2
W_KIND = 0        # columns of a wind_table row: the formula, ...
W_T_REF = 1       # ... the time tau counts from [s], ...
W_A = 2           # ... and its coefficients a, b, c, d (units as the formula says)
W_B = 3
W_C = 4
W_D = 5
N_WIND_COLUMNS = 6

# --- end conditions
END_THETA = 0
END_THETA_DOT = 1
END_LENGTH = 2
END_LENGTH_OR_PASSED = 3  # the length, or ends at once where the tether is already past it (nothing to reel)
END_DURATION = 4          # after a duration: the time limit is the end (end_value, capped by the phase's limit)
END_STROKE_UP = 5         # theta reaches the value on a stroke towards larger theta, or the stroke turns (theta' = 0)
END_STROKE_DOWN = 6       # the same on a stroke towards smaller theta; either ends at once where the stroke is over
STROKE_TURN = 1e6         # |end value| [rad] of a stroke phase that ends only where the stroke turns (never reached)

# --- phase outcomes: code -> (outcome name, failure reason, stall detail)
OUTCOME_NOT_RUN = -1
OUTCOME_COMPLETED = 0
OUTCOME_TIME_LIMIT = 1
OUTCOME_REVERSED = 2
OUTCOME_AT_REST = 3
OUTCOME_TETHER_LENGTH = 4
OUTCOME_NON_FINITE = 5
OUTCOME_SOLVER_FAILED = 6
OUTCOME_UNREACHABLE = 7
OUTCOME_STEP_BUDGET = 8
OUTCOME_UNKNOWN_LAW = 9  # a phase's bridle law code has no compiled function (physics.laws.known_law)
N_BUILT_IN_OUTCOMES = 10
# <effect-events> written by scripts/write_effects.py from each effect's ``endings`` (components); do not edit
# environment (components/environment.py)
M_GROUND = 2  # the wing reaches the ground, z = h + r sin theta = 0 (a vertical plane): the run ends
OUTCOME_GROUND = 10
N_MODE_EVENTS = 3
ENDINGS = {OUTCOME_GROUND: 'ground'}
# </effect-events>
OUTCOMES = {
    OUTCOME_NOT_RUN: ("not_run", None, None),
    OUTCOME_COMPLETED: ("completed", None, None),
    OUTCOME_TIME_LIMIT: ("time_limit", "time_limit", None),
    OUTCOME_REVERSED: ("stalled:reversed", "stalled", "reversed"),
    OUTCOME_AT_REST: ("stalled:at_rest", "stalled", "at_rest"),
    OUTCOME_TETHER_LENGTH: ("tether_length", "tether_length", None),
    OUTCOME_NON_FINITE: ("non_finite", "non_finite", None),
    OUTCOME_SOLVER_FAILED: ("solver_failed", "solver_failed", None),
    OUTCOME_UNREACHABLE: ("unreachable", "unreachable", None),
    OUTCOME_STEP_BUDGET: ("step_budget", "step_budget", None),
    OUTCOME_UNKNOWN_LAW: ("unknown_law", "unknown_law", None),
    **{code: (name, name, None) for code, name in ENDINGS.items()},  # the effects' endings: their own reasons
}
