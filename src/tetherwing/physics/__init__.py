"""Pure physics of the 2D tethered wing: floats in SI units and radians.

No I/O, no configuration, no plotting: every function here takes and returns
floats (and read-only arrays for the polar and bridle tables) and is compiled
by numba, so that the reference and the compiled engine share one model.
"""

from .aerodynamics import aerodynamic_force, angle_of_attack, apparent_wind, inflow_angle, wing_force
from .boom import boom_angular_acceleration, boom_inertia, generator_power, kite_torque, torque_of_force
from .bridle import optimal_beta, table_beta, torque_table
from .dynamics import bridle_angle, evaluate, phase_derivatives
from .loyd import best_loyd_alpha, loyd_power
from .polar import fold_angle, interp_periodic, lift_slope_factor, wing_coefficients
from .tether import drum_power, tether_angular_acceleration, tether_tension

__all__ = [
    "aerodynamic_force", "angle_of_attack", "apparent_wind", "inflow_angle", "wing_force",
    "boom_angular_acceleration", "boom_inertia", "generator_power", "kite_torque", "torque_of_force",
    "optimal_beta", "table_beta", "torque_table",
    "bridle_angle", "evaluate", "phase_derivatives",
    "best_loyd_alpha", "loyd_power",
    "fold_angle", "interp_periodic", "lift_slope_factor", "wing_coefficients",
    "drum_power", "tether_angular_acceleration", "tether_tension",
]
