"""A run flattened into float and int arrays, the contract every engine consumes.

The compiled engine needs the whole schedule without Python objects; the scipy
engine reads the same arrays, so both integrate exactly the same problem.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..control import TorqueMaxBridle
from ..physics.layout import N_STATE, SYSTEM_BOOM, SYSTEM_TETHER
from .options import SolverOptions

THESIS_SAMPLES = {SYSTEM_BOOM: 9000, SYSTEM_TETHER: 7000}  # titer in A.1.1 and A.4.1


@dataclass(frozen=True, eq=False)
class Plan:
    """Numeric description of one run (see ``build_plan``)."""

    system: int
    params: np.ndarray
    nodes: np.ndarray
    cl: np.ndarray
    cd: np.ndarray
    grid_spec: np.ndarray      # (n_tables, 6)
    cos_tables: np.ndarray     # (n_tables, n_theta, n_theta_dot)
    sin_tables: np.ndarray
    law: np.ndarray            # (n_phases,) int
    beta: np.ndarray           # fixed beta [rad]
    table_index: np.ndarray    # int
    reel_speed: np.ndarray     # [m s-1]
    end_kind: np.ndarray       # int
    end_value: np.ndarray
    max_duration: np.ndarray   # [s]
    y0: np.ndarray             # (theta, theta_dot, length, energy)
    min_length: float
    method: str
    rtol: float
    atol: float
    rest_theta_dot: float
    rest_theta_ddot: float
    thesis_t_final: float
    thesis_samples: int
    dense_points: int
    tension_points: int
    split_kinks: bool

    @property
    def n_phases(self):
        return self.law.shape[0]


def build_plan(system, schedule, initial, options: SolverOptions) -> Plan:
    """Flatten ``system``, ``schedule`` and ``initial`` state into a Plan."""
    tables = []
    index_of = {}
    table_index = np.zeros(len(schedule.phases), dtype=np.int64)
    for i, ph in enumerate(schedule.phases):
        if isinstance(ph.bridle, TorqueMaxBridle):
            if ph.bridle not in index_of:
                index_of[ph.bridle] = len(tables)
                tables.append(ph.bridle.table(system))
            table_index[i] = index_of[ph.bridle]
    if tables:
        nt = max(t.theta_rad.size for t in tables)
        nw = max(t.theta_dot_rad_s.size for t in tables)
        cos_t = np.zeros((len(tables), nt, nw))
        sin_t = np.zeros((len(tables), nt, nw))
        spec = np.zeros((len(tables), 6))
        for k, t in enumerate(tables):
            a, b = t.beta_rad.shape
            cos_t[k, :a, :b] = np.cos(t.beta_rad)
            sin_t[k, :a, :b] = np.sin(t.beta_rad)
            spec[k] = t.spec()
    else:
        cos_t = np.zeros((1, 2, 2))
        sin_t = np.zeros((1, 2, 2))
        spec = np.array([[0.0, 1.0, 2.0, 0.0, 1.0, 2.0]])
    phases = schedule.phases
    y0 = np.zeros(N_STATE)
    y0[0] = initial.theta_rad
    y0[1] = initial.theta_dot_rad_s
    y0[2] = initial.length_m
    n_thesis = options.thesis_samples if options.thesis_samples is not None else THESIS_SAMPLES[system.kind]
    return Plan(
        system=int(system.kind),
        params=system.parameter_vector(),
        nodes=system.wing.polar.alpha_rad, cl=system.wing.polar.cl, cd=system.wing.polar.cd,
        grid_spec=spec, cos_tables=cos_t, sin_tables=sin_t,
        law=np.array([ph.bridle.law for ph in phases], dtype=np.int64),
        beta=np.array([getattr(ph.bridle, "beta_rad", 0.0) for ph in phases], dtype=float),
        table_index=table_index,
        reel_speed=np.array([ph.reel_speed_m_s for ph in phases], dtype=float),
        end_kind=np.array([ph.end.kind for ph in phases], dtype=np.int64),
        end_value=np.array([ph.end.value for ph in phases], dtype=float),
        max_duration=np.array([ph.max_duration_s for ph in phases], dtype=float),
        y0=y0,
        min_length=float(getattr(system, "min_length_m", 0.0)),
        method=str(options.method), rtol=float(options.rtol), atol=float(options.atol),
        rest_theta_dot=float(options.rest_theta_dot_rad_s), rest_theta_ddot=float(options.rest_theta_ddot_rad_s2),
        thesis_t_final=float(options.thesis_t_final_s), thesis_samples=int(n_thesis),
        dense_points=int(options.dense_points), tension_points=int(options.tension_points),
        split_kinks=bool(options.split_kinks),
    )
