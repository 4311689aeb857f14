"""RK45 in compiled code: one step, its error norm and its dense output (``engines.rk45_tableau``).

scipy's ``RK45``: Dormand and Prince's 5(4) pair, the 5th-order solution kept, the error the difference of the
two orders (an RMS norm over the controlled states), Shampine's 4th-order dense output from the step's own
stages, so that it costs no evaluation. The dense output is written into ``work.F`` in the basis that
``dop853.dense_eval`` evaluates, so that every caller of the dense output serves both methods.
"""

import math

import numpy as np

from ...physics import rhs_at
from ...physics.jit import kernel
from ..rk45_tableau import A, B, C, E, N_STAGES, P
from .dop853 import close_stages


@kernel
def rk45_step(opts, t, y, f, h, model, phase, piece, rtol, atol, n_controlled, work):
    """One RK45 step of size h from (t, y) with f = f(t, y); fills work.y1, work.f1, work.aux1 and K[0..6]
    (``opts`` unread, as in ``dop853.step``).

    Returns the error norm, over the first ``n_controlled`` states (the others are bookkeeping).
    """
    K = work.K
    n = y.shape[0]
    for i in range(n):
        K[0, i] = f[i]
    y_new = work.y1
    # stages 1..5 at y + h sum_j A[s, j] K[j], then the new state's derivative into K[6] (FSAL), its outputs in aux1
    for s in range(1, N_STAGES + 1):
        if s < N_STAGES:
            point, at, aux = work.ytmp, t + C[s] * h, work.aux
            for i in range(n):
                acc = 0.0
                for j in range(s):
                    acc += A[s, j] * K[j, i]
                point[i] = y[i] + h * acc
        else:
            point, at, aux = y_new, t + h, work.aux1
            for i in range(n):
                acc = 0.0
                for j in range(N_STAGES):
                    acc += B[j] * K[j, i]
                point[i] = y[i] + h * acc
        rhs_at(at, point, model, phase, piece, K[s], aux)
    if not close_stages(K, np.int64(N_STAGES), work.f1):  # a non-finite stage fails the step (not a literal: one copy)
        return np.inf
    e = 0.0
    for i in range(n_controlled):
        acc = 0.0
        for j in range(N_STAGES + 1):
            acc += E[j] * K[j, i]
        scale = atol + max(abs(y[i]), abs(y_new[i])) * rtol
        e += (h * acc / scale) ** 2
    return math.sqrt(e / n_controlled)


@kernel
def rk45_dense(opts, t, h, y, model, phase, piece, work):
    """Coefficients work.F of the step just taken (``rk45_step``): Shampine's quartic, no evaluation (returns 0;
    the arguments those of ``dop853.dense_setup``).

    scipy's form is y(x) = y + h (q1 x + q2 x^2 + q3 x^3 + q4 x^4) with q = K^T P. ``dop853.dense_eval`` reads
    y + x (F0 + (1 - x) (F1 + x (F2 + (1 - x) (F3 + ...)))): with F4 = F5 = F6 = 0 that is
    F0 x + F1 (x - x^2) + F2 (x^2 - x^3) + F3 (x^2 - 2 x^3 + x^4), whose powers of x matched give
    F3 = h q4, F2 = -h q3 - 2 F3, F1 = F2 + F3 - h q2 and F0 = h (q1 + q2 + q3 + q4), the step's increment
    (the rows of P sum to B: the quartic ends on the new state), taken as y1 - y exactly, as ``dop853`` does.
    """
    K = work.K
    F = work.F
    for i in range(y.shape[0]):
        q2 = 0.0
        q3 = 0.0
        q4 = 0.0
        for s in range(N_STAGES + 1):
            q2 += K[s, i] * P[s, 1]
            q3 += K[s, i] * P[s, 2]
            q4 += K[s, i] * P[s, 3]
        f3 = h * q4
        f2 = -h * q3 - 2.0 * f3
        F[0, i] = work.y1[i] - y[i]
        F[1, i] = f2 + f3 - h * q2
        F[2, i] = f2
        F[3, i] = f3
        F[4, i] = 0.0
        F[5, i] = 0.0
        F[6, i] = 0.0
    return 0
