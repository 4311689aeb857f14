"""The two records the right-hand side reads: the model of a run and the phase being integrated.

They are named tuples, which numba compiles as structs with named fields: a new field is a
change here and where the record is filled (``engines.plan``), not in every signature that
passes it on. Python callers that cross into compiled code many times (the scipy engine)
pass ``tuple(record)`` instead, which numba types faster, and the ``*_from_tuples`` entry
points rebuild the named records inside compiled code.
"""

from collections import namedtuple

from .layout import P_EFFECTS

Model = namedtuple("Model", (
    "kind",        # SYSTEM_BOOM or SYSTEM_TETHER (layout)
    "params",      # float64[N_PARAMS], slots P_* (layout)
    "nodes",       # polar: angles of attack [rad], one full turn
    "cl",          # polar: section lift coefficient at the nodes [-]
    "cd",          # polar: section drag coefficient at the nodes [-]
    "table_spec",  # bridle tables: (n_tables, 6) grid of each (physics.bridle.table_beta)
    "table_cos",   # bridle tables: cos beta* on the grid, (n_tables, n_theta, n_theta_dot)
    "table_sin",   # bridle tables: sin beta* on the grid
    "slots",       # int64[N_OPTIONAL]: index of each optional state S_* in y, -1 where absent (layout)
    "wind_knots",  # float64[n]: times where the free stream's formula changes [s] (empty: steady)
    "wind_table",  # float64[n + 1, N_WIND_COLUMNS]: the formula between the knots (layout, physics.wind)
))

# The same record for a run with an effect beyond the thesis on (layout.P_EFFECTS > 0). numba types a
# named tuple by its class, so the engine is compiled once per class and a thesis run (a Model) never
# compiles the general right-hand sides (tethered_wing.general_rhs, rigid_boom.general_rhs): that halves the cold
# start of `run rrs`.
GeneralModel = namedtuple("GeneralModel", Model._fields)


def model_record(*fields):
    """``Model`` of ``fields``, or ``GeneralModel`` where the parameters switch an effect on."""
    params = fields[Model._fields.index("params")]
    return (GeneralModel if params[P_EFFECTS] > 0.0 else Model)(*fields)


PhaseSpec = namedtuple("PhaseSpec", (
    "law",         # bridle law code LAW_* (layout)
    "law_params",  # (float,) * N_LAW_PARAMS: the law's parameters (physics.laws)
    "reel_speed",  # prescribed reel speed l' [m s-1] (0 for the rigid boom)
    "wind",        # row of model.wind_table in force (int; -1: the steady V_inf of the parameters)
    "split",       # bool: its law lets alpha move smoothly through the polar's kinks, so the phase may be integrated
                   # piece by piece (the law's ``splits``; the engines' ``rules.splits``)
    "reel",        # (float,) * N_REEL_PARAMS: the length feedback on the reel speed (physics.reel.reel_command)
))
# law_params and reel are tuples, not arrays: with the two arrays there rrs ran 1.8x slower (measured; the likely
# reason: an array in the record may alias dy/dt and the outputs the right-hand side writes, so compiled code reads
# it again after every write); engines.plan.phase_spec builds the record from a PhaseTable row
