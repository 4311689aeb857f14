"""A run flattened into named records of float and int arrays, the contract every engine consumes.

The compiled engine needs the whole schedule without Python objects; the scipy engine reads
the same records, so both integrate exactly the same problem. ``Plan.model`` is the physics
record (``physics.bundles.Model``), ``Plan.phases`` one array per phase attribute, and
``Plan.state_names``/``aux_names`` name the slots of the state and of the auxiliary outputs.
"""

from __future__ import annotations

from collections import namedtuple
from dataclasses import dataclass

import numpy as np

from ..components import effect
from ..errors import InputError, shown
from ..physics import Model, PhaseSpec, model_record
from ..physics.layout import (AUX_NAMES, N_LAW_PARAMS, N_REEL_PARAMS, N_OPTIONAL, OPTIONAL_STATES, P_MIN_LENGTH, S_RADIUS,
                              STATE_NAMES, SYSTEM_BOOM, QUADRATURES,
                              SYSTEM_TETHER, Y_LENGTH, Y_THETA, Y_THETA_DOT)
from ..physics.jit import inlined
from ..physics.wind import wind_row
from .methods import METHODS
from .options import SolverOptions

assert N_LAW_PARAMS == 2 and N_REEL_PARAMS == 5, "phase_spec reads 2 law parameters and 5 reel parameters"


@inlined
def phase_spec(phases, i, row):
    """The record the right-hand side reads for phase ``i`` of the PhaseTable ``phases`` with the wind's row ``row``:
    its parameters as tuples (``physics.bundles``)."""
    lp = phases.law_params
    rp = phases.reel
    return PhaseSpec(phases.law[i], (float(lp[i, 0]), float(lp[i, 1])), float(phases.reel_speed[i]), row,
                     bool(phases.split[i]),
                     (float(rp[i, 0]), float(rp[i, 1]), float(rp[i, 2]), float(rp[i, 3]), float(rp[i, 4])))

THESIS_SAMPLES = {SYSTEM_BOOM: 9000, SYSTEM_TETHER: 7000}  # titer in A.1.1 and A.4.1

PhaseTable = namedtuple("PhaseTable", (
    "law",           # int64[n]: bridle law codes
    "law_params",    # float64[n, N_LAW_PARAMS]: each law's parameters
    "split",         # bool[n]: the law lets the phase be integrated piece by piece (BridleLaw.splits)
    "reel_speed",    # float64[n]: prescribed l' [m s-1]
    "reel",          # float64[n, N_REEL_PARAMS]: each phase's length feedback (physics.reel; zeros: none)
    "end_kind",      # int64[n]: END_* codes
    "end_value",     # float64[n]: end targets [rad, rad s-1 or m]
    "max_duration",  # float64[n]: time limits [s]
))

RunOptions = namedtuple("RunOptions", (
    "rtol", "atol",                         # integrator tolerances
    "rest_theta_dot", "rest_theta_ddot",    # at-rest thresholds [rad s-1, rad s-2]
    "thesis_t_final", "thesis_samples",     # the thesis metric's linspace(t_start, t_final, n)
    "dense_points",                         # recorded samples inside each step
    "tension_points",                       # tension samples inside each step
    "split_kinks",                          # integrate polar pieces apart
    "max_steps",                            # step attempts per phase before step_budget
    "n_controlled",                         # the first n states enter the error estimate (layout.QUADRATURES) ...
    "n_controlled_taut",                    # ... and while the tether is taut, r and r' (= l, l') do not
    "method",                               # the Runge-Kutta pair's code (engines.methods)
))
# the same record for RK45: its own class, so that the compiled engine is specialised for the pair at compile time
# (engines.compiled.stepper) and the DOP853 engine holds no RK45 code
RunOptionsRK45 = namedtuple("RunOptionsRK45", RunOptions._fields)


class TableSet:
    """The arrays that bridle laws need (``BridleLaw.law_parameters`` adds them), stacked for the model."""

    def __init__(self):
        self.tables = []

    def add(self, table):
        """Index of ``table`` in the set (added once however many phases use it)."""
        for k, t in enumerate(self.tables):
            if t is table:
                return k
        self.tables.append(table)
        return len(self.tables) - 1

    def arrays(self):
        """(grid specs (n, 6), cos beta* (n, n_theta, n_theta_dot), sin beta*); one dummy table if none."""
        if not self.tables:
            return (np.array([[0.0, 1.0, 2.0, 0.0, 1.0, 2.0]]), np.zeros((1, 2, 2)), np.zeros((1, 2, 2)))
        nt = max(t.theta_rad.size for t in self.tables)
        nw = max(t.theta_dot_rad_s.size for t in self.tables)
        cos_t = np.zeros((len(self.tables), nt, nw))
        sin_t = np.zeros((len(self.tables), nt, nw))
        spec = np.zeros((len(self.tables), 6))
        for k, t in enumerate(self.tables):
            a, b = t.beta_rad.shape
            cos_t[k, :a, :b] = np.cos(t.beta_rad)
            sin_t[k, :a, :b] = np.sin(t.beta_rad)
            spec[k] = t.spec()
        return spec, cos_t, sin_t


@dataclass(frozen=True, eq=False)
class Plan:
    """Numeric description of one run (see ``build_plan``)."""

    model: Model
    phases: PhaseTable
    y0: np.ndarray
    run: RunOptions
    method: str
    state_names: tuple = STATE_NAMES
    aux_names: tuple = AUX_NAMES

    @property
    def n_phases(self):
        return self.phases.law.shape[0]

    @property
    def n_state(self):
        return len(self.state_names)

    @property
    def n_aux(self):
        return len(self.aux_names)

    @property
    def system(self):
        """System kind (``SYSTEM_BOOM`` or ``SYSTEM_TETHER``)."""
        return self.model.kind

    @property
    def min_length(self):
        """The tether floor [m]."""
        return float(self.model.params[P_MIN_LENGTH])

    def phase(self, i, t=0.0) -> PhaseSpec:
        """The record the right-hand side reads for phase ``i`` at time ``t`` [s] (the wind's row in force)."""
        return phase_spec.py_func(self.phases, i, self.wind_row(t))

    def wind_row(self, t):
        """Row of the model's wind table in force at time ``t`` [s]; -1 for a steady wind (``physics.wind``)."""
        return _wind_row(self.model, t)


def optional_states(system):
    """The optional states (``layout.S_*``) the system's effects need (``components.EFFECTS``), in the canonical
    order: none for the thesis."""
    wanted = set()
    for name, obj in system.effects.items():
        wanted |= effect(name).states(obj)
    # states the step control sees first, then the bookkeeping (layout.QUADRATURES)
    return sorted(wanted, key=lambda s_id: (s_id in QUADRATURES, s_id))


def build_plan(system, schedule, initial, options: SolverOptions) -> Plan:
    """Flatten ``system``, ``schedule`` and ``initial`` state into a Plan."""
    method = METHODS.get(options.method) if isinstance(options.method, str) else None
    if method is None:
        raise InputError(f"solver.method: expected one of {', '.join(METHODS)}, got {shown(options.method, METHODS)}")
    phases = schedule.phases
    tables = TableSet()
    law_params = np.zeros((len(phases), N_LAW_PARAMS))
    for i, ph in enumerate(phases):
        values = ph.bridle.law_parameters(system, tables)
        law_params[i, :len(values)] = values
    spec, cos_t, sin_t = tables.arrays()
    polar = system.wing.polar
    extra = optional_states(system)
    slots = np.full(N_OPTIONAL, -1, dtype=np.int64)
    for k, s_id in enumerate(extra):
        slots[s_id] = len(STATE_NAMES) + k
    knots, wind_table = system.wind.table()
    model = model_record(int(system.kind), system.parameter_vector(), polar.alpha_rad, polar.cl, polar.cd, spec, cos_t,
                  sin_t, slots, knots, wind_table)
    table = PhaseTable(
        law=np.array([ph.bridle.code for ph in phases], dtype=np.int64),
        law_params=law_params,
        split=np.array([ph.bridle.splits(system) for ph in phases], dtype=np.bool_),
        reel_speed=np.array([ph.reel_speed_m_s for ph in phases], dtype=float),
        reel=np.array([ph.reel_feedback.params() if ph.reel_feedback is not None else (0.0,) * N_REEL_PARAMS
                       for ph in phases], dtype=float).reshape(len(phases), N_REEL_PARAMS),
        end_kind=np.array([ph.end.kind for ph in phases], dtype=np.int64),
        end_value=np.array([ph.end.value for ph in phases], dtype=float),
        max_duration=np.array([ph.max_duration_s for ph in phases], dtype=float),
    )
    y0 = np.zeros(len(STATE_NAMES) + len(extra))
    y0[Y_THETA] = initial.theta_rad
    y0[Y_THETA_DOT] = initial.theta_dot_rad_s
    y0[Y_LENGTH] = initial.length_m
    first = phase_spec.py_func(table, 0, _wind_row(model, 0.0))
    # optional states start where the thesis's model would be: each effect sets its own (the reel speed and the
    # bridle angle as commanded, the wing at the tether's end)
    for name, obj in system.effects.items():
        effect(name).initial(obj, y0, model, first)
    n_thesis = options.thesis_samples if options.thesis_samples is not None else THESIS_SAMPLES[system.kind]
    n_controlled = len(STATE_NAMES) + sum(s_id not in QUADRATURES for s_id in extra)
    n_taut = n_controlled - (2 if S_RADIUS in extra else 0)  # r, r' are the last controlled states (sorted)
    record = RunOptionsRK45 if method.name == "RK45" else RunOptions
    run = record(float(options.rtol), float(options.atol), float(options.rest_theta_dot_rad_s),
                     float(options.rest_theta_ddot_rad_s2), float(options.thesis_t_final_s), int(n_thesis),
                     int(options.dense_points), int(options.tension_points), bool(options.split_kinks),
                     int(options.max_steps), int(n_controlled), int(n_taut), int(method.code))
    names = STATE_NAMES + tuple(OPTIONAL_STATES[k] for k in extra)
    return Plan(model=model, phases=table, y0=y0, run=run, method=method.name, state_names=names)


def _wind_row(model, t):
    """Row of the model's wind table in force at time ``t`` [s] (``physics.wind.wind_row_at``); -1 for a steady
    wind."""
    return int(wind_row.py_func(t, model.wind_table, model.wind_knots))
