"""Compiled engine: the whole schedule integrated inside numba-compiled code.

The integrator is the plan's Runge-Kutta pair (``engines.methods``: DOP853 in ``dop853``, RK45 in ``rk45``) with
scipy's error control; end conditions, stall detectors and the edges of the smooth pieces of the right-hand side
are located by root finding on its dense output (``events``), and energy is a state. It applies the same
rules (``engines.rules``) as the scipy reference engine and returns the same ``EngineOutput``;
no Python code runs per phase or per step (``phase``).
"""

from __future__ import annotations

import os

import numpy as np

from ...errors import InputError, shown
from ...physics.layout import OUTCOME_COMPLETED, OUTCOME_SOLVER_FAILED, P_EFFECTS
from ..base import Engine
from ..methods import METHODS
from ..output import EngineOutput
from .phase import run_plan
from .stepper import COMPILED


def is_compiled(plan=None, record=True):
    """True when this process or numba's on-disk cache already has the engine (no long first call): for ``plan``,
    its own specialisation (a thesis model and one with effects beyond it compile apart, ``physics.bundles``)."""
    if plan is None:
        if run_plan.signatures:
            return True
        try:
            index = run_plan._cache._cache_file._index_path
        except AttributeError:
            return True
        return os.path.exists(index)
    try:
        sig = tuple(run_plan.typeof_pyval(a) for a in _arguments(plan, record))
        if any(tuple(s) == sig for s in run_plan.signatures):
            return True
        return any(key[0] == sig for key in run_plan._cache._cache_file._load_index())
    except Exception:  # numba's cache internals differ: say nothing rather than something wrong
        return True


# called with a short text before the engine compiles for a plan (the command line prints it on stderr)
ON_COMPILE = None


def _arguments(plan, record):
    return plan.model, plan.phases, plan.y0.astype(np.float64), plan.run, plan.n_aux, record


class CompiledEngine(Engine):
    """Integrate a Plan with the compiled DOP853 schedule runner (see module docstring)."""

    name = "compiled"

    def run(self, plan, record=True) -> EngineOutput:
        known = [name for name, m in METHODS.items() if m.code in COMPILED]
        if plan.method not in known:
            raise InputError(f"solver.method: the compiled engine has {', '.join(known)}, got "
                             f"{shown(plan.method, known)}")
        if ON_COMPILE is not None and not is_compiled(plan, record):
            ON_COMPILE("the engine for effects beyond the thesis" if plan.model.params[P_EFFECTS] > 0 else
                       "the engine")
        out_f, out_i, out_y, out_a, samples = run_plan(*_arguments(plan, record))
        out = EngineOutput.from_columns(out_f, out_i, out_y)
        out.aux_max = np.where(np.isfinite(out_a), out_a, np.nan)
        bad = np.flatnonzero((out.outcome != OUTCOME_COMPLETED) & (out.outcome >= 0))
        if bad.size and out.outcome[bad[0]] == OUTCOME_SOLVER_FAILED:
            out.message = f"phase {bad[0]}: step size fell below the spacing of floating-point numbers"
        if record:
            n = plan.n_state
            out.samples_t = samples[:, 0].copy()
            out.samples_y = samples[:, 1:1 + n].copy()
            out.samples_phase = samples[:, 1 + n].astype(np.int64)
        return out
