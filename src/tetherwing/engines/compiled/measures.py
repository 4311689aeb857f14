"""What a step contributes to a phase's records: the thesis metric's trapezoid and the tension extremes."""

import numpy as np

from ...physics import rhs_at
from ...physics.jit import kernel
from ...physics.layout import A_POWER, A_TENSION
from .dop853 import dense_eval
from .events import brent_min
from ..policy import R_TENSION


@kernel
def _tension_at(x, t, h, y, model, phase, piece, work):
    """T [N] at time x of the step [t, t + h], on its dense output."""
    dense_eval((x - t) / h, y, work.F, work.ytmp)
    rhs_at(x, work.ytmp, model, phase, piece, work.ftmp, work.aux)
    return work.aux[A_TENSION]


@kernel
def _tension_extremum(sign, t, h, t_cut, q, n, v_q, y, model, phase, piece, watch, work):
    """Extremum of T (sign +1: maximum, -1: minimum) between samples q-1 and q+1 of the step.

    Brent's minimisation of -sign * T (``events.brent_min``) from sample q (value ``v_q``).
    Returns (T there [N], evaluations).
    """
    a = t + (t_cut - t) * (q - 1) / (n + 1)
    b = t + (t_cut - t) * (q + 1) / (n + 1)
    x = t + (t_cut - t) * q / (n + 1)
    _, fx, evals = brent_min(R_TENSION, -sign, a, b, x, -sign * v_q, t, h, y, model, phase, piece, watch, work)
    return -sign * fx, evals


@kernel
def tension_range(t, h, t_cut, tension, tension_cut, n_points, y, model, phase, piece, watch, work):
    """Lowest and highest tension [N] inside the step [t, t_cut] (ends excluded), and the evaluations used.

    ``n_points`` equally spaced samples of the dense output; where one beats both step ends the
    extremum is inside the step and is located by Brent's method.
    """
    lo_q, lo_v, hi_q, hi_v = np.int64(-1), tension, np.int64(-1), tension  # int64: a literal -1 compiles twice
    n = 0
    for q in range(1, n_points + 1):
        tq = t + (t_cut - t) * q / (n_points + 1)
        tq_tension = _tension_at(tq, t, h, y, model, phase, piece, work)
        n += 1
        if tq_tension < lo_v:
            lo_q, lo_v = q, tq_tension
        if tq_tension > hi_v:
            hi_q, hi_v = q, tq_tension
    if hi_q > 0 and hi_v > tension_cut:
        v, nq = _tension_extremum(1.0, t, h, t_cut, hi_q, n_points, hi_v, y, model, phase, piece, watch, work)
        n += nq
        hi_v = max(hi_v, v)
    if lo_q > 0 and lo_v < tension_cut:
        v, nq = _tension_extremum(-1.0, t, h, t_cut, lo_q, n_points, lo_v, y, model, phase, piece, watch, work)
        n += nq
        lo_v = min(lo_v, v)
    return lo_v, hi_v, n


@kernel
def thesis_samples(t, h, t_cut, final, t_start, grid_h, grid_k, n_grid, prev_t, prev_p, y, model, phase, piece,
                   work):
    """Trapezoid of the thesis metric over its grid points t_start + k grid_h inside the step [t, t_cut].

    A grid point at t_cut itself belongs to this step unless the phase ends there (the end is
    added as the terminal point). Returns (area [J], next k, last point's t and power, evaluations).
    """
    area = 0.0
    n = 0
    while grid_k < n_grid:
        tg = t_start + grid_k * grid_h
        if not (tg < t_cut or (tg == t_cut and not final)):
            break
        dense_eval((tg - t) / h, y, work.F, work.ytmp)
        rhs_at(tg, work.ytmp, model, phase, piece, work.ftmp, work.aux)
        n += 1
        power = work.aux[A_POWER]
        area += 0.5 * (tg - prev_t) * (power + prev_p)
        prev_t = tg
        prev_p = power
        grid_k += 1
    return area, grid_k, prev_t, prev_p, n
