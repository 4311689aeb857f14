"""Pure physics of the 2D tethered wing: floats in SI units and radians.

No I/O, no configuration, no plotting: every function here takes and returns
floats (and read-only arrays for the polar and bridle tables, and the records of
``bundles``) and is compiled by numba, so that the reference and the compiled
engine share one model. The slots of the state, the auxiliary outputs and the
parameters are named in ``layout``; ``dynamics.rhs`` is the right-hand side.
"""

from .aerodynamics import aerodynamic_force, angle_of_attack, apparent_wind, flow, force_frame, inflow_angle, wing_force
from .boom import boom_angular_acceleration, boom_inertia, generator_power, kite_torque, torque_of_force
from .bridle import optimal_beta, table_beta, torque_table
from .bundles import GeneralModel, Model, PhaseSpec, model_record
from .dynamics import (angle_of_attack_at, angle_of_attack_tuples, derivatives_at, evaluate, free_stream, rhs, rhs_at,
                       rhs_tuples, wing_radius)
from .laws import bridle_command
from .loyd import best_loyd_alpha, loyd_power
from .modes import (controlled_states, has_modes, mode_outcome, mode_residual, settle_after, settle_mode,
                    switch_mode)
from .polar import fold_angle, induced_drag, interp_periodic, lift_slope_factor, wing_coefficients
from .tether import drum_power, tether_angular_acceleration, tether_tension

__all__ = [
    "aerodynamic_force", "angle_of_attack", "apparent_wind", "flow", "force_frame", "inflow_angle", "wing_force",
    "boom_angular_acceleration", "boom_inertia", "generator_power", "kite_torque", "torque_of_force",
    "optimal_beta", "table_beta", "torque_table",
    "GeneralModel", "Model", "PhaseSpec", "model_record",
    "angle_of_attack_at", "angle_of_attack_tuples", "derivatives_at", "evaluate", "free_stream", "rhs", "rhs_at",
    "rhs_tuples", "wing_radius",
    "bridle_command",
    "best_loyd_alpha", "loyd_power",
    "controlled_states", "has_modes", "mode_outcome", "mode_residual", "settle_after", "settle_mode", "switch_mode",
    "fold_angle", "induced_drag", "interp_periodic", "lift_slope_factor", "wing_coefficients",
    "drum_power", "tether_angular_acceleration", "tether_tension",
]
