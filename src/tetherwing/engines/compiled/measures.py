"""What a step contributes to a phase's records: the thesis metric's trapezoid and the tension extremes."""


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
def _tension_extremum(sign, a, b, x, v_x, t, h, y, model, phase, piece, watch, work):
    """Extremum of T (sign +1: maximum, -1: minimum) on [a, b] inside the step [t, t + h], by Brent's minimisation
    of -sign * T (``events.brent_min``) from x (value ``v_x``). Returns (T there [N], evaluations)."""
    # R_TENSION as a literal on purpose (physics.jit): its own copy of brent_min, with the residual's dispatch on k
    # folded away, runs the thesis path 3 % faster than the shared one
    _, fx, evals = brent_min(R_TENSION, -sign, a, b, x, -sign * v_x, t, h, y, model, phase, piece, watch, work)
    return -sign * fx, evals


# the loosest tolerance at which a step is short enough against the tension's turns for the shortcut of
# ``tension_range``: at rtol 1e-3 the steps of clrs-tuned-realistic-tuned are so long that a phase's maximum came out
# 38.0 N against 57.6 N from sampling every step (its recorded samples reaching 53.2 N)
ONE_WAY_RTOL = 1e-6


@kernel
def tension_range(t, h, t_cut, tension, tension_cut, n_points, one_way_ok, y, model, phase, piece, watch, work):
    """Lowest and highest tension [N] over the step [t, t_cut] (its start ``tension`` and inside it; the caller adds
    its end ``tension_cut``), and the evaluations used.

    A probe a hair inside each end (where the tension turns there), then ``n_points`` equally spaced samples of
    the dense output. The samples are left out where the probes show the tension moving one way at both ends, the
    step lies on one smooth piece of the right-hand side (``piece`` >= 0: no polar node, where the tension has a
    corner, inside it) and ``one_way_ok`` (the run's rtol at most ``ONE_WAY_RTOL``): a smooth tension that moves one
    way at both ends turns an even number of times inside, and twice only in a step long against its turns. Every
    tethered-wing preset's extremes at its own tolerance and at rtol 1e-6 and 1e-8 (turbulent, gust and slack
    variants included) are those of sampling every step (``tests/test_tension_extremes.py``). An extremum is inside
    the step where a sample beats its neighbours, or where a probe beats both its end and the sample next to it (T
    moves away from the end and comes back past it by that sample: the extremum lies between, however close to the
    end); each is located by Brent's method.
    """
    span = t_cut - t
    delta = 1e-6 * span
    probe_a = _tension_at(t + delta, t, h, y, model, phase, piece, work)
    probe_b = _tension_at(t_cut - delta, t, h, y, model, phase, piece, work)
    n = 2
    if one_way_ok and piece >= 0 and ((probe_a > tension and tension_cut > probe_b)
                                      or (probe_a < tension and tension_cut < probe_b)):
        return min(tension, tension_cut), max(tension, tension_cut), n
    lo_v, hi_v = tension, tension
    prev2, prev1 = tension, tension  # the two points before the current one, along start, samples, end
    first = last = tension
    for q in range(1, n_points + 2):
        tq = t_cut if q == n_points + 1 else t + span * q / (n_points + 1)
        if q == n_points + 1:
            v = tension_cut
        else:
            v = _tension_at(tq, t, h, y, model, phase, piece, work)
            n += 1
            if q == 1:
                first = v
            last = v
        if q >= 2:  # the previous point, sample q - 1, against its neighbours
            x = t + span * (q - 1) / (n_points + 1)
            below = t + span * (q - 2) / (n_points + 1)
            for sign in (1.0, -1.0):
                if sign * prev1 > sign * prev2 and sign * prev1 > sign * v:
                    e, ne = _tension_extremum(sign, below, tq, x, prev1, t, h, y, model, phase, piece, watch, work)
                    n += ne
                    lo_v, hi_v = min(lo_v, e), max(hi_v, e)
            lo_v, hi_v = min(lo_v, prev1), max(hi_v, prev1)
        prev2, prev1 = prev1, v
    s1 = t + span / (n_points + 1)
    sn = t + span * n_points / (n_points + 1)
    for sign in (1.0, -1.0):
        if sign * probe_a > sign * tension and sign * probe_a > sign * first:
            e, ne = _tension_extremum(sign, t, s1, t + delta, probe_a, t, h, y, model, phase, piece, watch, work)
            n += ne
            lo_v, hi_v = min(lo_v, e), max(hi_v, e)
        if sign * probe_b > sign * tension_cut and sign * probe_b > sign * last:
            e, ne = _tension_extremum(sign, sn, t_cut, t_cut - delta, probe_b, t, h, y, model, phase, piece, watch,
                                      work)
            n += ne
            lo_v, hi_v = min(lo_v, e), max(hi_v, e)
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
