"""The step of the plan's Runge-Kutta pair (``engines.methods``), its dense output and its first step size."""

from ...physics.jit import kernel
from ..dop853_tableau import ERROR_EXPONENT as DOP853_EXPONENT
from ..methods import DOP853, METHODS, RK45
from .dop853 import dense_setup, initial_step, step
from .rk45 import rk45_dense, rk45_step

_RK45 = METHODS["RK45"]
_DOP853 = METHODS["DOP853"]
RK45_EXPONENT = _RK45.error_exponent
RK45_EVALUATIONS = _RK45.step_evaluations
RK45_DENSE_EVALUATIONS = _RK45.dense_evaluations
RK45_ORDER = _RK45.estimator_order
DOP853_EVALUATIONS = _DOP853.step_evaluations
DOP853_DENSE_EVALUATIONS = _DOP853.dense_evaluations
DOP853_ORDER = _DOP853.estimator_order
COMPILED = (DOP853, RK45)  # the codes each function below has a branch for (CompiledEngine.run checks a plan's)


@kernel
def take_step(method, t, y, f, h, model, phase, piece, rtol, atol, n_controlled, work):
    """One step of ``method`` (``engines.methods`` code): (error norm, evaluations); fills work.y1, f1, aux1, K."""
    if method == RK45:
        return rk45_step(t, y, f, h, model, phase, piece, rtol, atol, n_controlled, work), RK45_EVALUATIONS
    return step(t, y, f, h, model, phase, piece, rtol, atol, n_controlled, work), DOP853_EVALUATIONS


@kernel
def dense_output(method, t, h, y, model, phase, piece, work):
    """The dense output of the step just taken into work.F; returns the evaluations it needed."""
    if method == RK45:
        rk45_dense(h, y, work)
        return RK45_DENSE_EVALUATIONS
    dense_setup(t, h, y, model, phase, piece, work)
    return DOP853_DENSE_EVALUATIONS


@kernel
def step_exponent(method):
    """The step-size controller's exponent, -1 / (the error estimator's order + 1)."""
    return RK45_EXPONENT if method == RK45 else DOP853_EXPONENT


@kernel
def first_step(method, t, y, f, model, phase, piece, rtol, atol, t_span, n_controlled, work):
    """scipy's first step size for ``method``'s error estimator."""
    order = RK45_ORDER if method == RK45 else DOP853_ORDER
    return initial_step(t, y, f, model, phase, piece, rtol, atol, t_span, order, n_controlled, work)
