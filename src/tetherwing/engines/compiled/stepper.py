"""The step of the plan's Runge-Kutta pair (``engines.methods``), its dense output and its first step size.

Chosen at compile time from the class of the run options' record (``engines.plan``: ``RunOptions`` for DOP853,
``RunOptionsRK45``), as ``physics.dynamics.general_part`` chooses the right-hand side from the model's: each pair
compiles its own engine, and the DOP853 engine holds no RK45 code (a branch on the pair at run time made the
thesis path some 5 % slower, the step loop's code changed by the other pair's calls).
"""

import numpy as np
from numba.extending import overload

from ..dop853_tableau import ERROR_EXPONENT as DOP853_EXPONENT
from ..methods import DOP853, METHODS, RK45
from ..plan import RunOptionsRK45
from .dop853 import dense_setup, initial_step, step
from .rk45 import rk45_dense, rk45_step

_RK45 = METHODS["RK45"]
_DOP853 = METHODS["DOP853"]
RK45_EXPONENT = _RK45.error_exponent
RK45_EVALUATIONS = _RK45.step_evaluations
RK45_ORDER = _RK45.estimator_order
DOP853_EVALUATIONS = _DOP853.step_evaluations
DOP853_ORDER = _DOP853.estimator_order
COMPILED = (DOP853, RK45)  # the codes each overload below has a branch for (CompiledEngine.run checks a plan's)
# as physics.dynamics.general_part: no cache of their own (they compile inside their callers, which are cached)
_JIT = {"_nrt": False, "error_model": "numpy"}


def _rk45(opts):
    return getattr(opts, "instance_class", None) is RunOptionsRK45


def take_step(opts, t, y, f, h, model, phase, piece, rtol, atol, n_controlled, work):
    """One step of the pair of ``opts`` (the run options' record): its error norm; fills work.y1, f1, aux1 and K.
    The pair's own step function itself, with no call between. Compiled code only."""
    raise TypeError("take_step is compiled code only")


def dense_output(opts, t, h, y, model, phase, piece, work):
    """The dense output of the step just taken into work.F; returns the evaluations it needed. Compiled code only."""
    raise TypeError("dense_output is compiled code only")


def step_evaluations(opts):
    """Right-hand-side evaluations of one step of the pair. Compiled code only."""
    raise TypeError("step_evaluations is compiled code only")


def step_exponent(opts):
    """The step-size controller's exponent, -1 / (the error estimator's order + 1). Compiled code only."""
    raise TypeError("step_exponent is compiled code only")


def first_step(opts, t, y, f, model, phase, piece, t_span, n_controlled, work):
    """scipy's first step size for the pair's error estimator. Compiled code only."""
    raise TypeError("first_step is compiled code only")


@overload(take_step, jit_options=_JIT)
def _take_step(opts, t, y, f, h, model, phase, piece, rtol, atol, n_controlled, work):
    return (rk45_step if _rk45(opts) else step).py_func


@overload(dense_output, jit_options=_JIT)
def _dense_output(opts, t, h, y, model, phase, piece, work):
    return (rk45_dense if _rk45(opts) else dense_setup).py_func


@overload(step_evaluations, jit_options=_JIT)
def _step_evaluations(opts):
    if _rk45(opts):
        return lambda opts: RK45_EVALUATIONS
    return lambda opts: DOP853_EVALUATIONS


@overload(step_exponent, jit_options=_JIT)
def _step_exponent(opts):
    if _rk45(opts):
        return lambda opts: RK45_EXPONENT
    return lambda opts: DOP853_EXPONENT


@overload(first_step, jit_options=_JIT)
def _first_step(opts, t, y, f, model, phase, piece, t_span, n_controlled, work):
    # one function per pair, no closure: an implementation is known by its source, not by the values it closes over
    if _rk45(opts):
        return lambda opts, t, y, f, model, phase, piece, t_span, n_controlled, work: initial_step(
            t, y, f, model, phase, piece, opts.rtol, opts.atol, t_span, np.int64(RK45_ORDER), n_controlled, work)
    return lambda opts, t, y, f, model, phase, piece, t_span, n_controlled, work: initial_step(
        t, y, f, model, phase, piece, opts.rtol, opts.atol, t_span, np.int64(DOP853_ORDER), n_controlled, work)
