"""Integer codes and array layouts shared by the physics, the plan and the engines.

The engines pass plain float64 arrays into compiled code; these constants name
their slots. Module-level integers are compile-time constants for numba.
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
N_PARAMS = 10

# --- state vector slots
Y_THETA = 0       # [rad]
Y_THETA_DOT = 1   # [rad s-1]
Y_LENGTH = 2      # [m]
Y_ENERGY = 3      # harvested energy [J]
N_STATE = 4

# --- bridle laws
LAW_FIXED = 0
LAW_TABLE = 1

# --- end conditions
END_THETA = 0
END_THETA_DOT = 1
END_LENGTH = 2

# --- phase outcomes
OUTCOME_NOT_RUN = -1
OUTCOME_COMPLETED = 0
OUTCOME_TIME_LIMIT = 1
OUTCOME_REVERSED = 2
OUTCOME_AT_REST = 3
OUTCOME_TETHER_LENGTH = 4
OUTCOME_NON_FINITE = 5
OUTCOME_SOLVER_FAILED = 6
OUTCOME_UNREACHABLE = 7
