"""DOP853 in compiled code: one step, its error norm, its dense output, and the first step size.

The same method, error norm and step-size controller as scipy's ``DOP853`` (tableau in
``dop853_tableau``), written for a 4-component state with preallocated work arrays so
that a step allocates nothing.
"""

import math

import numpy as np

from ..physics import phase_derivatives
from ..physics.jit import inlined, kernel
from .dop853_tableau import A, B, D, E3, E5, N_STAGES

N = 4  # state: theta, theta_dot, length, energy


@inlined
def rhs_row(y, K, s, system, p, nodes, cl, cd, gs, ct, st, ph, pc):
    """dy/dt into row s of the stage array, inlined into the stage loops; returns (tension [N], alpha [rad]).

    ``system`` is the system code, ``p`` the parameter vector, ``nodes, cl, cd`` the polar and
    ``gs, ct, st`` the bridle tables (grid spec, cosines, sines); ``ph`` = (law, beta,
    table_index, reel_speed) of the phase, ``pc`` the polar segment of the smooth piece (-1: look it up).
    """
    acc, power, tension, alpha, _, _ = phase_derivatives(system, ph[0], ph[1], ph[2], y[0], y[1], y[2], ph[3],
                                                         p, nodes, cl, cd, gs, ct, st, pc)
    K[s, 0] = y[1]
    K[s, 1] = acc
    K[s, 2] = ph[3]
    K[s, 3] = power
    return tension, alpha


@kernel
def rhs(y, out, system, p, nodes, cl, cd, gs, ct, st, ph, pc):
    """dy/dt into ``out``; returns (tension [N], alpha [rad]). Arguments as ``rhs_row``."""
    acc, power, tension, alpha, _, _ = phase_derivatives(system, ph[0], ph[1], ph[2], y[0], y[1], y[2], ph[3],
                                                         p, nodes, cl, cd, gs, ct, st, pc)
    out[0] = y[1]
    out[1] = acc
    out[2] = ph[3]
    out[3] = power
    return tension, alpha


@inlined
def stage_state(s, y, h, K, ytmp):
    """ytmp = y + h sum_j A[s, j] K[j]: the state at which stage s is evaluated."""
    for i in range(N):
        acc = 0.0
        for j in range(s):
            acc += A[s, j] * K[j, i]
        ytmp[i] = y[i] + h * acc


@kernel
def step(t, y, f, h, K, ytmp, y_new, f_new, system, p, nodes, cl, cd, gs, ct, st, ph, pc, rtol, atol):
    """One DOP853 step of size h from (t, y) with f = f(y); fills y_new, f_new, K[0..12].

    Returns (error norm, tension [N] and alpha [rad] at y_new).
    """
    for i in range(N):
        K[0, i] = f[i]
    for s in range(1, N_STAGES):
        stage_state(s, y, h, K, ytmp)
        rhs_row(ytmp, K, s, system, p, nodes, cl, cd, gs, ct, st, ph, pc)
    for i in range(N):
        acc = 0.0
        for j in range(N_STAGES):
            acc += B[j] * K[j, i]
        y_new[i] = y[i] + h * acc
    tension, alpha = rhs_row(y_new, K, N_STAGES, system, p, nodes, cl, cd, gs, ct, st, ph, pc)
    for i in range(N):
        f_new[i] = K[N_STAGES, i]
    e5 = 0.0
    e3 = 0.0
    for i in range(N):
        s5 = 0.0
        s3 = 0.0
        for j in range(N_STAGES + 1):
            s5 += E5[j] * K[j, i]
            s3 += E3[j] * K[j, i]
        scale = atol + max(abs(y[i]), abs(y_new[i])) * rtol
        e5 += (s5 / scale) ** 2
        e3 += (s3 / scale) ** 2
    if e5 == 0.0 and e3 == 0.0:
        return 0.0, tension, alpha
    return abs(h) * e5 / math.sqrt((e5 + 0.01 * e3) * N), tension, alpha


@kernel
def dense_setup(t, h, y, y_new, f, f_new, K, ytmp, F, system, p, nodes, cl, cd, gs, ct, st, ph, pc):
    """Coefficients F (7 x 4) of the 7th-order interpolant on [t, t + h] (three more stages)."""
    for s in range(N_STAGES + 1, 16):
        stage_state(s, y, h, K, ytmp)
        rhs_row(ytmp, K, s, system, p, nodes, cl, cd, gs, ct, st, ph, pc)
    for i in range(N):
        dy = y_new[i] - y[i]
        F[0, i] = dy
        F[1, i] = h * f[i] - dy
        F[2, i] = 2.0 * dy - h * (f_new[i] + f[i])
        for r in range(4):
            acc = 0.0
            for j in range(16):
                acc += D[r, j] * K[j, i]
            F[3 + r, i] = h * acc


@kernel
def dense_eval(x, y_old, F, out):
    """Interpolated state at fraction x = (t - t_old)/h of the step."""
    for i in range(N):
        v = 0.0
        for k in range(7):
            v += F[6 - k, i]
            if k % 2 == 0:
                v *= x
            else:
                v *= 1.0 - x
        out[i] = v + y_old[i]


@kernel
def initial_step(t, y, f, ytmp, ftmp, system, p, nodes, cl, cd, gs, ct, st, ph, pc, rtol, atol, t_span, order):
    """First step size (Hairer, Norsett and Wanner, II.4) for an error estimator of ``order``."""
    d0 = 0.0
    d1 = 0.0
    for i in range(N):
        scale = atol + abs(y[i]) * rtol
        d0 += (y[i] / scale) ** 2
        d1 += (f[i] / scale) ** 2
    d0 = math.sqrt(d0 / N)
    d1 = math.sqrt(d1 / N)
    if d0 < 1e-5 or d1 < 1e-5:
        h0 = 1e-6
    else:
        h0 = 0.01 * d0 / d1
    h0 = min(h0, t_span)
    for i in range(N):
        ytmp[i] = y[i] + h0 * f[i]
    rhs(ytmp, ftmp, system, p, nodes, cl, cd, gs, ct, st, ph, pc)
    d2 = 0.0
    for i in range(N):
        scale = atol + abs(y[i]) * rtol
        d2 += ((ftmp[i] - f[i]) / scale) ** 2
    d2 = math.sqrt(d2 / N) / h0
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
