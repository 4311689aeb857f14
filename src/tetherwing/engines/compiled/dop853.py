"""DOP853 in compiled code: one step, its error norm, its dense output, and the first step size.

The same method, error norm and step-size controller as scipy's ``DOP853`` (tableau in
``engines.dop853_tableau``; its sums written out in ``dop853_sums``), for a state of any size (the plan's),
with the work arrays of ``work.Work`` so that a step allocates nothing. Stage s is evaluated at t + C[s] h.
"""

import math

import numpy as np

from ...physics import rhs, rhs_at
from ...physics.jit import kernel
from ..dop853_tableau import C, N_STAGES, N_STAGES_EXTENDED
from .dop853_sums import dense_stage, dense_sums, error_sums, new_state, step_stage


@kernel
def step(opts, t, y, f, h, model, phase, piece, rtol, atol, n_controlled, work):
    """One DOP853 step of size h from (t, y) with f = f(t, y); fills work.y1, work.f1, work.aux1 and K[0..12]
    (``opts``, the run options, unread: ``stepper.take_step``'s signature, so that it is called with no call between).

    Returns the error norm, over the first ``n_controlled`` states (the others are bookkeeping).
    """
    K = work.K
    n = y.shape[0]
    for i in range(n):
        K[0, i] = f[i]
    y_new = work.y1
    # one call site of the inlined right-hand side (each site is a copy to compile): stages 1..12, then the
    # new state's derivative into K[13] (FSAL) with its outputs in aux1
    for s in range(1, N_STAGES + 1):
        if s < N_STAGES:
            step_stage(s, y, h, K, work.ytmp)
            at, point, aux = t + C[s] * h, work.ytmp, work.aux
        else:
            new_state(y, h, K, y_new)
            at, point, aux = t + h, y_new, work.aux1
        rhs(at, point, model, phase, piece, K[s], aux)
    # a non-finite stage fails the step, as the tableau's loops failed it through 0 * nan where a sum leaves the
    # stage out (dop853_sums drops zero coefficients; a right-hand side that clamps may turn nan back into a number)
    if not close_stages(K, np.int64(N_STAGES), work.f1):
        return np.inf
    e5 = 0.0
    e3 = 0.0
    for i in range(n_controlled):
        s5, s3 = error_sums(K, i)
        scale = atol + max(abs(y[i]), abs(y_new[i])) * rtol
        e5 += (s5 / scale) ** 2
        e3 += (s3 / scale) ** 2
    if e5 == 0.0 and e3 == 0.0:
        return 0.0
    return abs(h) * e5 / math.sqrt((e5 + 0.01 * e3) * n_controlled)


@kernel
def close_stages(K, last, f1):
    """f1 = K[last], the FSAL evaluation at the step's end; False where a stage K[0..last] is not finite (arrays
    only: the work record passed by value at every step cost the thesis path some 2 %)."""
    n = f1.shape[0]
    for i in range(n):
        f1[i] = K[last, i]
    for s in range(last + 1):
        for i in range(n):
            if not np.isfinite(K[s, i]):
                return False
    return True


@kernel
def dense_setup(opts, t, h, y, model, phase, piece, work):
    """Coefficients work.F (7 x n) of the 7th-order interpolant on the step [t, t + h] just taken; returns the
    evaluations (``opts`` unread: ``stepper.dense_output``'s signature)."""
    K = work.K
    F = work.F
    for s in range(N_STAGES + 1, N_STAGES_EXTENDED):
        dense_stage(s, y, h, K, work.ytmp)
        rhs_at(t + C[s] * h, work.ytmp, model, phase, piece, K[s], work.aux)  # called: only where events need it
    f = K[0]
    f_new = work.f1
    y_new = work.y1
    for i in range(y.shape[0]):
        dy = y_new[i] - y[i]
        F[0, i] = dy
        F[1, i] = h * f[i] - dy
        F[2, i] = 2.0 * dy - h * (f_new[i] + f[i])
        dense_sums(K, i, h, F)
    return N_STAGES_EXTENDED - N_STAGES - 1


@kernel
def dense_eval(x, y_old, F, out):
    """Interpolated state at fraction x = (t - t_old)/h of the step."""
    for i in range(y_old.shape[0]):
        v = 0.0
        for k in range(7):
            v += F[6 - k, i]
            if k % 2 == 0:
                v *= x
            else:
                v *= 1.0 - x
        out[i] = v + y_old[i]


@kernel
def initial_step(t, y, f, model, phase, piece, rtol, atol, t_span, order, n_controlled, work):
    """First step size (Hairer, Norsett and Wanner, II.4) for an error estimator of ``order``, from the first
    ``n_controlled`` states."""
    n = n_controlled
    d0 = 0.0
    d1 = 0.0
    for i in range(n):
        scale = atol + abs(y[i]) * rtol
        d0 += (y[i] / scale) ** 2
        d1 += (f[i] / scale) ** 2
    d0 = math.sqrt(d0 / n)
    d1 = math.sqrt(d1 / n)
    if d0 < 1e-5 or d1 < 1e-5:
        h0 = 1e-6
    else:
        h0 = 0.01 * d0 / d1
    h0 = min(h0, t_span)
    ytmp, ftmp = work.ytmp, work.ftmp
    for i in range(y.shape[0]):
        ytmp[i] = y[i] + h0 * f[i]
    rhs_at(t + h0, ytmp, model, phase, piece, ftmp, work.aux)
    d2 = 0.0
    for i in range(n):
        scale = atol + abs(y[i]) * rtol
        d2 += ((ftmp[i] - f[i]) / scale) ** 2
    d2 = math.sqrt(d2 / n) / h0
    if d1 <= 1e-15 and d2 <= 1e-15:
        h1 = max(1e-6, h0 * 1e-3)
    else:
        h1 = (0.01 / max(d1, d2)) ** (1.0 / (order + 1.0))
    return min(100.0 * h0, h1, t_span)


@kernel
def finite(v):
    for i in range(v.shape[0]):
        if not np.isfinite(v[i]):
            return False
    return True
