"""Events inside a step: which residual changed sign, and where, on the dense output.

The residuals are the rules of ``engines.rules`` (end condition, stall detectors, tether
floor) and the edges of the polar piece being integrated; slots in ``work``.
"""

import numpy as np

from ...physics import angle_of_attack_at, mode_residual, rhs_at
from ...physics.jit import kernel
from ...physics.layout import A_ALPHA, A_TENSION, Y_THETA_DOT
from ..rules import (EDGE_TOL, edges_of, end_residual_at, floor_residual, hidden_dip, reversal_residual,
                     rest_residual_at, segment_edges)
from .dop853 import dense_eval
from .stepper import dense_output
from ..policy import (EV_DIP, EV_NONE, EV_ON_NODE, N_RES, R_EDGE, R_END, R_FLOOR, R_MODE, R_REST, R_REV,
                      R_TENSION, classify)

EPS = 2.220446049250313e-16


@kernel
def _residual(k, t, y, model, phase, piece, watch, work):
    """Residual ``k`` at (t, y) (``piece``: the polar segment of the smooth piece, -1: look it up)."""
    if k == R_END:
        return end_residual_at(watch, y)
    if k == R_REV:
        return reversal_residual(watch, y)
    if k == R_REST:
        rhs_at(t, y, model, phase, piece, work.ftmp, work.aux)
        return rest_residual_at(watch, y, work.ftmp[Y_THETA_DOT])
    if k == R_FLOOR:
        return floor_residual(watch, y)
    if k == R_TENSION:
        rhs_at(t, y, model, phase, piece, work.ftmp, work.aux)
        return work.aux[A_TENSION]
    if k >= R_MODE:
        rhs_at(t, y, model, phase, piece, work.ftmp, work.aux)
        return mode_residual(k - R_MODE, y, model, work.aux)
    lo, hi = segment_edges(t, y, model, phase, piece)
    return lo if k == R_EDGE else hi


@kernel
def residuals(t, y, f, aux, model, phase, piece, watch, split, out, aux_at_t):
    """Every watched residual at (t, y) into ``out`` (1.0 in the slots not watched); f, aux: the
    right-hand side's derivative and outputs there. The piece edges come from its alpha, aux[A_ALPHA] (the
    right-hand side computes it exactly as ``angle_of_attack_at`` does, from the same flow), unless
    ``aux_at_t`` is False: aux was evaluated at a time that differs from t by rounding (a step's end
    moved onto t_stop), and alpha is evaluated at t again."""
    out[R_END] = end_residual_at(watch, y)
    out[R_REV] = reversal_residual(watch, y) if watch.reversal else 1.0
    out[R_REST] = rest_residual_at(watch, y, f[Y_THETA_DOT]) if watch.rest else 1.0
    out[R_FLOOR] = floor_residual(watch, y) if watch.floor else 1.0
    if split:
        if aux_at_t:
            out[R_EDGE], out[R_EDGE + 1] = edges_of(aux[A_ALPHA], model.nodes, piece)
        else:
            out[R_EDGE], out[R_EDGE + 1] = segment_edges(t, y, model, phase, piece)
    else:
        out[R_EDGE] = 1.0
        out[R_EDGE + 1] = 1.0
    for k in range(R_MODE, N_RES):
        out[k] = mode_residual(k - R_MODE, y, model, aux)


@kernel
def locate(k, t0, h, y_old, ta, tb, ga, gb, model, phase, piece, watch, work):
    """Time in [ta, tb] where residual k changes sign (regula falsi with the Anderson-Bjorck
    modification and a bisection safeguard, on the dense output of the step [t0, t0 + h]).

    Returns a time on the far side of the crossing, within 4 ulp of it (piece edges: within
    1e-12 rad of alpha), so that the event has happened at the returned time; and the
    number of residual evaluations.
    """
    if gb == 0.0:
        return tb, 0
    tol = 4.0 * EPS * max(abs(tb), 1.0)
    far = gb > 0.0
    side = 0
    n = 0
    width_ref = tb - ta
    ytmp = work.ytmp
    for it in range(300):
        if tb - ta <= tol:
            break
        # safeguard: a bracket that did not halve in four evaluations is bisected (regula falsi
        # crawls where one end lies in a flat stretch), so at most 5 evaluations per halving;
        # a search that converges as usual has ended before the first check (3.9 evaluations on rrs)
        bisect = False
        if it % 4 == 0 and it > 0:
            bisect = tb - ta > 0.5 * width_ref
            width_ref = tb - ta
        tc = tb - gb * (tb - ta) / (gb - ga)
        if bisect or not (ta < tc < tb):
            tc = 0.5 * (ta + tb)
        # a residual this small puts the crossing within tol of tc; on the far side, a piece edge within
        # EDGE_TOL of its node is reached too (alpha within 1e-12 rad). Near side, only the first holds: the
        # bracket may start on the node itself (a piece just entered), where |g| is small for a while
        g_time = tol * abs((gb - ga) / (tb - ta))
        g_far = max(g_time, EDGE_TOL) if (k >= R_EDGE and k < R_MODE) else g_time
        dense_eval((tc - t0) / h, y_old, work.F, ytmp)
        gc = _residual(k, tc, ytmp, model, phase, piece, watch, work)
        n += 1
        if gc == 0.0 or (abs(gc) <= g_far and (gc > 0.0) == far):
            return tc, n
        if abs(gc) <= g_time:
            return min(tc + tol, tb), n
        # Anderson-Bjorck: the end kept twice in a row has its residual scaled down, by the
        # factor a parabola through the three points suggests (0.5 where that is not positive)
        if (gc > 0.0) == (gb > 0.0):
            if side == 1:
                m = 1.0 - gc / gb
                ga *= m if m > 0.0 else 0.5
            tb = tc
            gb = gc
            side = 1
        else:
            if side == -1:
                m = 1.0 - gc / ga
                gb *= m if m > 0.0 else 0.5
            ta = tc
            ga = gc
            side = -1
    return tb, n


@kernel
def alpha_rate(t, y, f, h, model, phase, work):
    """d alpha / dt [rad s⁻¹] at (t, y) moving at dy/dt = f, by a forward difference of 1e-6 h along f;
    0 where the step is too short to tell."""
    eps = 1e-6 * h
    if not eps > 0.0:
        return 0.0
    return alpha_rate_from(angle_of_attack_at(t, y, model, phase), t, y, f, h, model, phase, work)


@kernel
def alpha_rate_from(alpha, t, y, f, h, model, phase, work):
    """``alpha_rate`` where alpha at (t, y) is known (the right-hand side's output there)."""
    eps = 1e-6 * h
    if not eps > 0.0:
        return 0.0
    ytmp = work.ytmp
    for i in range(y.shape[0]):
        ytmp[i] = y[i] + eps * f[i]
    return (angle_of_attack_at(t + eps, ytmp, model, phase) - alpha) / eps


@kernel
def brent_min(k, sign, a, b, x, fx, t, h, y, model, phase, piece, watch, work):
    """Minimum of sign * residual k on [a, b] inside the step [t, t + h], on its dense output.

    Brent's method: parabolic steps through the three best points, golden section where a
    parabola is not trusted, from x (where sign * residual = ``fx``), to within
    1e-9 max(|t|, 1) s. Returns (its time, sign * residual there, evaluations).
    """
    golden = 0.3819660112501051  # (3 - sqrt 5) / 2
    w = v = x
    fw = fv = fx
    d = 0.0
    e = 0.0
    tol = 1e-9 * max(abs(t), 1.0)
    evals = 0
    for _ in range(100):
        m = 0.5 * (a + b)
        tol1 = 0.5 * tol
        if abs(x - m) <= 2.0 * tol1 - 0.5 * (b - a):
            break
        parabolic = False
        if abs(e) > tol1:
            r = (x - w) * (fx - fv)
            q = (x - v) * (fx - fw)
            num = (x - v) * q - (x - w) * r
            den = 2.0 * (q - r)
            if den > 0.0:
                num = -num
            den = abs(den)
            if abs(num) < abs(0.5 * den * e) and den * (a - x) < num < den * (b - x):
                e = d
                d = num / den
                parabolic = True
                if (x + d) - a < 2.0 * tol1 or b - (x + d) < 2.0 * tol1:
                    d = tol1 if x < m else -tol1
        if not parabolic:
            e = (b - x) if x < m else (a - x)
            d = golden * e
        u = x + d if abs(d) >= tol1 else x + (tol1 if d > 0.0 else -tol1)
        dense_eval((u - t) / h, y, work.F, work.ytmp)
        fu = sign * _residual(k, u, work.ytmp, model, phase, piece, watch, work)
        evals += 1
        if fu <= fx:
            if u < x:
                b = x
            else:
                a = x
            v, fv, w, fw, x, fx = w, fw, x, fx, u, fu
        else:
            if u < x:
                a = u
            else:
                b = u
            if fu <= fw or w == x:
                v, fv, w, fw = w, fw, u, fu
            elif fu <= fv or v == x or v == w:
                v, fv = u, fu
    return x, fx, evals


@kernel
def _hidden_crossing(k, t, t1, h, y, d0, d1, model, phase, piece, watch, work):
    """Time where piece edge k is crossed inside the step although positive at both ends, or -1.

    The Hermite test (``rules.hidden_dip``) says where to look; Brent's method finds the edge
    residual's minimum on the dense output, and where that is below -EDGE_TOL the first
    crossing before it is located. Returns (time or -1, evaluations). Needs the dense output.
    """
    g0, g1 = work.r0[k], work.r1[k]
    s = hidden_dip(g0, d0, g1, d1, h)
    if s < 0.0:
        return -1.0, 0
    x = t + s * h
    dense_eval(s, y, work.F, work.ytmp)
    fx = _residual(k, x, work.ytmp, model, phase, piece, watch, work)
    t_min, g_min, n = brent_min(k, 1.0, t, t1, x, fx, t, h, y, model, phase, piece, watch, work)
    n += 1
    if g_min >= -EDGE_TOL:
        return -1.0, n
    tk, nk = locate(k, t, h, y, t, t_min, g0, g_min, model, phase, piece, watch, work)
    return tk, n + nk


@kernel
def first_event(opts, t, t1, h, y, model, phase, piece, watch, split, modes, rate0, rate1, work):
    """The earliest watched residual that fired in the step [t, t1] (residuals in work.r0, work.r1).

    A piece edge also fires where alpha passed its node and came back inside the step
    (``_hidden_crossing``; ``rate0``, ``rate1``: d alpha/dt at the step's ends). Sets up the dense
    output of the pair of ``opts`` (the run options, ``engines.compiled.stepper``) the first time it is needed.
    Returns (slot or -1, its time or t1, whether the dense output is set up, evaluations).
    """
    have_dense = False
    t_cut = t1
    hit = np.int64(-1)
    n = 0
    for k in range(N_RES):
        kind = classify(k, work.r0[k], work.r1[k], rate0, rate1, h, watch.reversal, watch.rest, watch.floor, split,
                        modes)
        if kind == EV_NONE:
            continue
        if kind == EV_ON_NODE:
            # the step ends on the node (within EDGE_TOL past it): not a crossing yet; the next step
            # starts on it, and fires if alpha goes on past the node
            work.r1[k] = 0.0
            continue
        if not have_dense:
            n += dense_output(opts, t, h, y, model, phase, piece, work)
            have_dense = True
        if kind == EV_DIP:
            # alpha passed the node and came back inside the step: the lower edge's residual grows with alpha,
            # the upper one's falls
            d0, d1 = (rate0, rate1) if k == R_EDGE else (-rate0, -rate1)
            tk, nk = _hidden_crossing(k, t, t1, h, y, d0, d1, model, phase, piece, watch, work)
        else:
            tk, nk = locate(k, t, h, y, t, t1, work.r0[k], work.r1[k], model, phase, piece, watch, work)
        n += nk
        if tk >= 0.0 and (tk < t_cut or hit < 0):
            t_cut = tk
            hit = k
    return hit, t_cut, have_dense, n
