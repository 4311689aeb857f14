"""Compiled engine: the whole schedule integrated inside numba-compiled code.

The integrator is DOP853 (``compiled_dop853``) with scipy's error control; end
conditions, stall detectors and the edges of the smooth pieces of the right-hand
side are located by root finding on its 7th-order dense output, and energy is the
fourth state. It applies the same rules (``rules``) as the scipy reference engine
and returns the same ``EngineOutput``; no Python code runs per phase or per step.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from ..errors import InputError
from ..physics.jit import kernel
from ..physics.layout import (END_THETA, OUTCOME_AT_REST, OUTCOME_COMPLETED, OUTCOME_NON_FINITE,
                              OUTCOME_NOT_RUN, OUTCOME_REVERSED, OUTCOME_SOLVER_FAILED, OUTCOME_TETHER_LENGTH,
                              OUTCOME_TIME_LIMIT, SYSTEM_TETHER)
from .compiled_dop853 import dense_eval, dense_setup, finite, initial_step, rhs, step
from .dop853_tableau import ERROR_EXPONENT, MAX_FACTOR, MIN_FACTOR, SAFETY
from .output import EngineOutput
from .rules import (current_segment, end_residual, next_segment, rest_residual, segment_edges, splits,
                    start_check, watches_length, watches_rest)

METHODS = ("DOP853",)  # by solve_ivp's name

# residual slots: end condition, reversal, rest, tether floor, the two polar-segment edges; tension apart
R_END, R_REV, R_REST, R_FLOOR, R_EDGE = 0, 1, 2, 3, 4
N_RES = 6
R_TENSION = 6
CODES = (OUTCOME_COMPLETED, OUTCOME_REVERSED, OUTCOME_AT_REST, OUTCOME_TETHER_LENGTH)
N_COLS = 6  # sample columns: t, theta, theta_dot, length, energy, phase
EPS = 2.220446049250313e-16


@kernel
def _residual(k, y, system, p, nodes, cl, cd, gs, ct, st, ph, pc, ev, ftmp):
    """Residual ``k`` at state y; ev = (kind, target, sign, rev?, rest?, floor?, split?, w_r, a_r, l_min).

    ``pc`` is the polar segment of the smooth piece (-1: look it up).
    """
    if k == R_END:
        return end_residual(int(ev[0]), ev[1], y[0], y[1], y[2])
    if k == R_REV:
        return ev[2] * y[1]
    if k == R_REST:
        rhs(y, ftmp, system, p, nodes, cl, cd, gs, ct, st, ph, pc)
        return rest_residual(y[1], ftmp[1], ev[7], ev[8])
    if k == R_FLOOR:
        return y[2] - ev[9]
    if k == R_TENSION:
        t, _ = rhs(y, ftmp, system, p, nodes, cl, cd, gs, ct, st, ph, pc)
        return t
    lo, hi = segment_edges(system, ph[1], y[0], y[1], y[2], ph[3], p, nodes, pc)
    return lo if k == R_EDGE else hi


@kernel
def _residuals(y, acc, system, p, nodes, cl, cd, gs, ct, st, ph, pc, ev, out):
    out[R_END] = end_residual(int(ev[0]), ev[1], y[0], y[1], y[2])
    out[R_REV] = ev[2] * y[1] if ev[3] > 0 else 1.0
    out[R_REST] = rest_residual(y[1], acc, ev[7], ev[8]) if ev[4] > 0 else 1.0
    out[R_FLOOR] = y[2] - ev[9] if ev[5] > 0 else 1.0
    if ev[6] > 0:
        out[R_EDGE], out[R_EDGE + 1] = segment_edges(system, ph[1], y[0], y[1], y[2], ph[3], p, nodes, pc)
    else:
        out[R_EDGE] = 1.0
        out[R_EDGE + 1] = 1.0


@kernel
def _locate(k, t0, h, y_old, F, ta, tb, ga, gb, system, p, nodes, cl, cd, gs, ct, st, ph, pc, ev, ytmp, ftmp):
    """Time in [ta, tb] where residual k changes sign (regula falsi with the Anderson-Bjorck
    modification and a bisection safeguard, on the dense output).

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
        # a residual this small puts the crossing within tol of tc (piece edges: alpha within 1e-12 rad)
        g_small = tol * abs((gb - ga) / (tb - ta))
        if k >= R_EDGE and k < R_TENSION:
            g_small = max(g_small, 1e-12)
        dense_eval((tc - t0) / h, y_old, F, ytmp)
        gc = _residual(k, ytmp, system, p, nodes, cl, cd, gs, ct, st, ph, pc, ev, ftmp)
        n += 1
        if gc == 0.0 or (abs(gc) <= g_small and (gc > 0.0) == far):
            return tc, n
        if abs(gc) <= g_small:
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
def _signed_tension(sign, x, t, h, y, F, ytmp, ftmp, system, p, nodes, cl, cd, gs, ct, st, ph, pc):
    """-sign * T [N] at time x of the step on its dense output: minimised to find an extremum of T."""
    dense_eval((x - t) / h, y, F, ytmp)
    return -sign * rhs(ytmp, ftmp, system, p, nodes, cl, cd, gs, ct, st, ph, pc)[0]


@kernel
def _tension_extremum(sign, t, h, t_cut, q, n, v_q, y, F, ytmp, ftmp, system, p, nodes, cl, cd, gs, ct, st, ph, pc):
    """Extremum of T (sign +1: maximum, -1: minimum) between samples q-1 and q+1 of the step.

    Brent's minimisation of -sign * T: parabolic steps through the three best points, golden
    section where a parabola is not trusted, started from sample q (value ``v_q``), to within
    1e-9 max(|t|, 1) s. Returns (T there [N], evaluations).
    """
    golden = 0.3819660112501051  # (3 - sqrt 5) / 2
    a = t + (t_cut - t) * (q - 1) / (n + 1)
    b = t + (t_cut - t) * (q + 1) / (n + 1)
    x = w = v = t + (t_cut - t) * q / (n + 1)
    fx = fw = fv = -sign * v_q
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
            s = (x - v) * (fx - fw)
            num = (x - v) * s - (x - w) * r
            den = 2.0 * (s - r)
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
        fu = _signed_tension(sign, u, t, h, y, F, ytmp, ftmp, system, p, nodes, cl, cd, gs, ct, st, ph, pc)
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
    return -sign * fx, evals


@kernel
def _tension_range(t, h, t_cut, tension, tension_cut, n_points, y, F, ytmp, ftmp, system, p, nodes, cl, cd, gs, ct,
                   st, ph, pc):
    """Lowest and highest tension [N] inside the step [t, t_cut] (ends excluded), and the evaluations used.

    ``n_points`` equally spaced samples of the dense output; where one beats both step ends the
    extremum is inside the step and is located by Brent's method.
    """
    lo_q, lo_v, hi_q, hi_v = np.int64(-1), tension, np.int64(-1), tension  # int64: a literal -1 compiles twice
    n = 0
    for q in range(1, n_points + 1):
        tq = t + (t_cut - t) * q / (n_points + 1)
        dense_eval((tq - t) / h, y, F, ytmp)
        tq_tension, _ = rhs(ytmp, ftmp, system, p, nodes, cl, cd, gs, ct, st, ph, pc)
        n += 1
        if tq_tension < lo_v:
            lo_q, lo_v = q, tq_tension
        if tq_tension > hi_v:
            hi_q, hi_v = q, tq_tension
    if hi_q > 0 and hi_v > tension_cut:
        v, nq = _tension_extremum(1.0, t, h, t_cut, hi_q, n_points, hi_v, y, F, ytmp, ftmp, system, p, nodes, cl,
                                  cd, gs, ct, st, ph, pc)
        n += nq
        hi_v = max(hi_v, v)
    if lo_q > 0 and lo_v < tension_cut:
        v, nq = _tension_extremum(-1.0, t, h, t_cut, lo_q, n_points, lo_v, y, F, ytmp, ftmp, system, p, nodes, cl,
                                  cd, gs, ct, st, ph, pc)
        n += nq
        lo_v = min(lo_v, v)
    return lo_v, hi_v, n


@kernel
def _thesis_samples(t, h, t_cut, final, t_start, grid_h, grid_k, n_grid, prev_t, prev_p, y, F, ytmp, ftmp, system, p,
                    nodes, cl, cd, gs, ct, st, ph, pc):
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
        dense_eval((tg - t) / h, y, F, ytmp)
        rhs(ytmp, ftmp, system, p, nodes, cl, cd, gs, ct, st, ph, pc)
        n += 1
        area += 0.5 * (tg - prev_t) * (ftmp[3] + prev_p)
        prev_t = tg
        prev_p = ftmp[3]
        grid_k += 1
    return area, grid_k, prev_t, prev_p, n


@kernel
def _triggered(k, r0, r1):
    if k == R_END:
        return (r0 > 0.0 and r1 <= 0.0) or (r0 < 0.0 and r1 >= 0.0)
    return r0 >= 0.0 and r1 <= 0.0 and not (r0 == 0.0 and r1 == 0.0)


@kernel
def _copy(src, dst):
    """dst[:] = src for 1-D arrays (a plain loop: slice assignment compiles a costly shape check)."""
    for i in range(src.shape[0]):
        dst[i] = src[i]


@njit(cache=True)
def _grow(buf, count):
    if count < buf.shape[0]:
        return buf
    new = np.empty((2 * buf.shape[0] + 16, N_COLS))
    for r in range(count):
        for c in range(N_COLS):
            new[r, c] = buf[r, c]
    return new


@njit(cache=True)
def _push(buf, count, t, y, i):
    buf = _grow(buf, count)
    buf[count, 0] = t
    for j in range(4):
        buf[count, 1 + j] = y[j]
    buf[count, 5] = i
    return buf, count + 1


@njit(cache=True)
def _phase(i, t, y, system, p, nodes, cl, cd, gs, ct, st, law, beta, tidx, reel, end_kind, end_value, max_dur,
           min_length, rtol, atol, rest_w, rest_a, th_tf, th_n, dense_points, tension_points, split, record, out_f,
           out_i, out_y, buf, count):
    """Integrate phase i from (t, y); y is updated in place. Returns (t_end, ok, buf, count)."""
    ph = (law[i], beta[i], tidx[i], reel[i])
    kind = end_kind[i]
    target = end_value[i]
    ldot = reel[i]
    lookup = np.int64(-1)
    K = np.empty((16, 4))
    F = np.empty((7, 4))
    f = np.empty(4)
    f1 = np.empty(4)
    y1 = np.empty(4)
    ytmp = np.empty(4)
    ftmp = np.empty(4)
    ycut = np.empty(4)
    fcut = np.empty(4)
    r0 = np.empty(N_RES)
    r1 = np.empty(N_RES)
    rc = np.empty(N_RES)
    y_start = y.copy()
    t_start = t
    out_f[i, 0] = t
    n_rhs = 1
    tension0, alpha0 = rhs(y, f, system, p, nodes, cl, cd, gs, ct, st, ph, lookup)
    verdict, sign = start_check(system, kind, target, ldot, y[0], y[1], y[2], f[1], min_length, rest_w, rest_a)
    if record:
        buf, count = _push(buf, count, t, y, i)
    if verdict != OUTCOME_NOT_RUN:
        out_i[i, 0] = verdict
        out_f[i, 1] = t
        out_f[i, 2] = 0.0
        out_f[i, 3] = 0.0
        out_f[i, 4] = tension0
        out_f[i, 5] = tension0
        out_f[i, 7] = abs(alpha0)
        out_f[i, 6] = 0.0
        out_i[i, 1] = 0
        out_i[i, 2] = n_rhs
        for j in range(4):
            out_y[i, j] = y[j]
        return t, verdict == OUTCOME_COMPLETED, buf, count

    split_here = splits(law[i], split)
    ev = np.array([float(kind), target, sign, 1.0 if kind == END_THETA else 0.0,
                   1.0 if watches_rest(kind) else 0.0, 1.0 if watches_length(system, ldot) else 0.0,
                   1.0 if split_here else 0.0, rest_w, rest_a, min_length])
    if split_here:
        pc = current_segment(system, beta[i], y[0], y[1], y[2], ldot, p, nodes)
    else:
        pc = lookup
    tension, _ = rhs(y, f, system, p, nodes, cl, cd, gs, ct, st, ph, pc)
    n_rhs += 1
    _residuals(y, f[1], system, p, nodes, cl, cd, gs, ct, st, ph, pc, ev, r0)
    watch_tension = system == SYSTEM_TETHER
    t_limit = t + max_dur[i]
    # thesis metric: trapezoid on linspace(t_start, th_tf, th_n) before the end, then the end
    grid_h = (th_tf - t_start) / (th_n - 1) if (t_start < th_tf and th_n >= 2) else np.inf
    grid_k = np.int64(1)  # not a literal: _thesis_samples would compile twice
    th_prev_t = t
    th_prev_p = f[3]
    thesis = 0.0
    t_min = tension
    t_max = tension
    alpha_max = abs(alpha0)
    negative = 0.0
    h = initial_step(t, y, f, ytmp, ftmp, system, p, nodes, cl, cd, gs, ct, st, ph, pc, rtol, atol, t_limit - t, 7)
    n_rhs += 1
    h_last = h
    rejected = False
    non_finite = False
    bounces = 0
    t_piece = t
    window_end = -1.0  # end of an unsplit stretch across a kink the dynamics pin the state to
    n_steps = 0
    verdict = OUTCOME_NOT_RUN
    while verdict == OUTCOME_NOT_RUN:
        t_stop = t_limit if window_end < 0 else min(window_end, t_limit)
        h_min = 10.0 * abs(np.nextafter(t, np.inf) - t)
        if h < h_min:
            verdict = OUTCOME_NON_FINITE if non_finite else OUTCOME_SOLVER_FAILED
            break
        if t + h >= t_stop:
            h = t_stop - t
        err, tension1, alpha1 = step(t, y, f, h, K, ytmp, y1, f1, system, p, nodes, cl, cd, gs, ct, st, ph, pc, rtol, atol)
        n_rhs += 12
        if not (finite(y1) and finite(f1) and math.isfinite(err)):
            non_finite = True
            h *= MIN_FACTOR
            rejected = True
            continue
        if err >= 1.0:
            h *= max(MIN_FACTOR, SAFETY * err ** ERROR_EXPONENT)
            rejected = True
            continue
        # accepted
        n_steps += 1
        t1 = t + h
        if t_stop - t1 <= 4.0 * EPS * max(abs(t1), 1.0):
            t1 = t_stop
        h_used = h
        factor = MAX_FACTOR if err == 0.0 else min(MAX_FACTOR, SAFETY * err ** ERROR_EXPONENT)
        if rejected:
            factor = min(1.0, factor)
        h_next = h * factor
        rejected = False
        _residuals(y1, f1[1], system, p, nodes, cl, cd, gs, ct, st, ph, pc, ev, r1)
        have_dense = False
        t_cut = t1
        hit = -1
        for k in range(N_RES):
            if k == R_REV and ev[3] == 0.0:
                continue
            if k == R_REST and ev[4] == 0.0:
                continue
            if k == R_FLOOR and ev[5] == 0.0:
                continue
            if k >= R_EDGE and ev[6] == 0.0:
                continue
            if _triggered(k, r0[k], r1[k]):
                if not have_dense:
                    dense_setup(t, h_used, y, y1, f, f1, K, ytmp, F, system, p, nodes, cl, cd, gs, ct, st, ph, pc)
                    n_rhs += 3
                    have_dense = True
                tk, nk = _locate(k, t, h_used, y, F, t, t1, r0[k], r1[k], system, p, nodes, cl, cd, gs, ct, st, ph, pc, ev, ytmp, ftmp)
                n_rhs += nk
                if tk < t_cut or hit < 0:
                    t_cut = tk
                    hit = k
        if hit >= 0 and t_cut < t1:
            dense_eval((t_cut - t) / h_used, y, F, ycut)
            tension_cut, alpha_cut = rhs(ycut, fcut, system, p, nodes, cl, cd, gs, ct, st, ph, pc)
            n_rhs += 1
        else:
            t_cut = t1
            _copy(y1, ycut)
            _copy(f1, fcut)
            tension_cut = tension1
            alpha_cut = alpha1
        if hit >= R_EDGE:
            # a rule that fires at (almost) the same instant as a piece edge fires first: once past
            # the edge the next piece would start beyond the crossing and never see it
            _residuals(ycut, 0.0, system, p, nodes, cl, cd, gs, ct, st, ph, pc, ev, rc)
            for k in range(R_EDGE):
                if k == R_REST or not (k == R_END or (k == R_REV and ev[3] > 0) or (k == R_FLOOR and ev[5] > 0)):
                    continue
                if _triggered(k, r0[k], rc[k]) or (k == R_END and rc[k] == 0.0):
                    hit = k
                    break
        ends = hit >= 0 and hit < R_EDGE
        final = ends or (hit < 0 and t_cut >= t_limit)
        # thesis samples, tension, records on [t, t_cut]
        need_dense = ((grid_k < th_n and grid_k * grid_h + t_start <= t_cut) or (record and dense_points > 0)
                      or tension_points > 0)
        if need_dense and not have_dense:
            dense_setup(t, h_used, y, y1, f, f1, K, ytmp, F, system, p, nodes, cl, cd, gs, ct, st, ph, pc)
            n_rhs += 3
            have_dense = True
        if grid_k < th_n and t_start + grid_k * grid_h <= t_cut:
            area, grid_k, th_prev_t, th_prev_p, ng = _thesis_samples(
                t, h_used, t_cut, final, t_start, grid_h, grid_k, th_n, th_prev_t, th_prev_p, y, F, ytmp, ftmp,
                system, p, nodes, cl, cd, gs, ct, st, ph, pc)
            thesis += area
            n_rhs += ng
        if tension_points > 0:
            lo, hi, nq = _tension_range(t, h_used, t_cut, tension, tension_cut, tension_points, y, F, ytmp, ftmp,
                                        system, p, nodes, cl, cd, gs, ct, st, ph, pc)
            n_rhs += nq
            t_min = min(t_min, lo)
            t_max = max(t_max, hi)
        if watch_tension:
            if (tension < 0.0) != (tension_cut < 0.0) and tension != 0.0 and tension_cut != 0.0:
                if not have_dense:
                    dense_setup(t, h_used, y, y1, f, f1, K, ytmp, F, system, p, nodes, cl, cd, gs, ct, st, ph, pc)
                    n_rhs += 3
                    have_dense = True
                tz, nz = _locate(np.int64(R_TENSION), t, h_used, y, F, t, t_cut, tension, tension_cut, system, p, nodes, cl, cd, gs, ct, st, ph, pc, ev,
                                 ytmp, ftmp)
                n_rhs += nz
                negative += (tz - t) if tension < 0.0 else (t_cut - tz)
            elif tension < 0.0 and tension_cut <= 0.0:
                negative += t_cut - t
        t_min = min(t_min, tension_cut)
        t_max = max(t_max, tension_cut)
        alpha_max = max(alpha_max, abs(alpha_cut))
        if record:
            for q in range(1, dense_points + 1):
                tq = t + (t_cut - t) * q / (dense_points + 1)
                dense_eval((tq - t) / h_used, y, F, ytmp)
                buf, count = _push(buf, count, tq, ytmp, i)
            buf, count = _push(buf, count, t_cut, ycut, i)
        # move on
        for j in range(4):
            y[j] = ycut[j]
        tension = tension_cut
        h_last = h_used
        if ends:
            verdict = CODES[hit]
            t = t_cut
            break
        if hit >= R_EDGE:
            edge = hit - R_EDGE
            piece_length = t_cut - t_piece
            bounces = bounces + 1 if piece_length <= 1e-12 * max(1.0, abs(t_cut)) else 0
            t = t_cut
            t_piece = t
            if bounces >= 2:
                pc = lookup
                ev[6] = 0.0
                window_end = min(t_limit, t + 4.0 * h_last)
            else:
                pc = next_segment(pc, edge, nodes.shape[0] - 1)
            _copy(fcut, f)  # the right-hand side is continuous across the node: both pieces agree here
            _residuals(y, f[1], system, p, nodes, cl, cd, gs, ct, st, ph, pc, ev, r0)
            if bounces < 2:
                entry = R_EDGE + (edge ^ 1)
                r0[entry] = max(r0[entry], 0.0)
            # alpha crosses the polar's nodes at a slowly changing rate, so the next piece lasts about
            # as long as the last one: a step a little longer ends just past the next node
            h = min(h_next, 1.25 * piece_length) if piece_length > 0.0 else h_next
            continue
        t = t_cut
        _copy(f1, f)
        _copy(r1, r0)
        h = h_next
        if window_end >= 0 and t >= window_end and t < t_limit:
            window_end = -1.0
            bounces = 0
            ev[6] = 1.0
            pc = current_segment(system, beta[i], y[0], y[1], y[2], ldot, p, nodes)
            t_piece = t
            rhs(y, f, system, p, nodes, cl, cd, gs, ct, st, ph, pc)
            n_rhs += 1
            _residuals(y, f[1], system, p, nodes, cl, cd, gs, ct, st, ph, pc, ev, r0)
        elif t >= t_limit:
            verdict = OUTCOME_TIME_LIMIT
    rhs(y, ftmp, system, p, nodes, cl, cd, gs, ct, st, ph, pc)
    thesis += 0.5 * (t - th_prev_t) * (ftmp[3] + th_prev_p)
    out_i[i, 0] = verdict
    out_f[i, 1] = t
    out_f[i, 2] = y[3] - y_start[3]
    out_f[i, 3] = thesis
    out_f[i, 4] = t_min
    out_f[i, 5] = t_max
    out_f[i, 7] = alpha_max
    out_f[i, 6] = negative
    out_i[i, 1] = n_steps
    out_i[i, 2] = n_rhs
    for j in range(4):
        out_y[i, j] = y[j]
    return t, verdict == OUTCOME_COMPLETED, buf, count


@njit(cache=True)
def run_plan(system, p, nodes, cl, cd, gs, ct, st, law, beta, tidx, reel, end_kind,
             end_value, max_dur, y0, min_length, rtol, atol, rest_w, rest_a, th_tf, th_n, dense_points,
             tension_points, split, record):
    """Run every phase of a plan; returns per-phase arrays and the recorded samples."""
    n = law.shape[0]
    out_f = np.full((n, 8), np.nan)   # t_start, t_end, energy, energy_thesis, T_min, T_max, negative_s, |alpha|max
    out_i = np.zeros((n, 3), dtype=np.int64)   # outcome, steps, rhs evaluations
    out_i[:, 0] = OUTCOME_NOT_RUN
    out_y = np.full((n, 4), np.nan)
    buf = np.empty((1024 if record else 1, N_COLS))
    count = np.int64(0)  # not the literal 0: that would compile _phase twice
    y = y0.copy()
    t = 0.0
    for i in range(n):
        t, ok, buf, count = _phase(i, t, y, system, p, nodes, cl, cd, gs, ct, st, law, beta, tidx, reel, end_kind, end_value, max_dur, min_length,
                                   rtol, atol, rest_w, rest_a, th_tf, th_n, dense_points, tension_points, split,
                                   record, out_f, out_i, out_y, buf, count)
        if not ok:
            break
    samples = np.empty((count, N_COLS))
    for r in range(count):
        for c in range(N_COLS):
            samples[r, c] = buf[r, c]
    return out_f, out_i, out_y, samples


def is_compiled():
    """True when this process or numba's on-disk cache already has the engine (no long first call)."""
    if run_plan.signatures:
        return True
    try:
        index = run_plan._cache._cache_file._index_path
    except AttributeError:
        return True
    import os
    return os.path.exists(index)


class CompiledEngine:
    """Integrate a Plan with the compiled DOP853 schedule runner (see module docstring)."""

    name = "compiled"

    def run(self, plan, record=True) -> EngineOutput:
        if plan.method not in METHODS:
            raise InputError(f"solver.method: the compiled engine has {', '.join(METHODS)}, got {plan.method!r}")
        out_f, out_i, out_y, samples = run_plan(
            plan.system, plan.params, plan.nodes, plan.cl, plan.cd, plan.grid_spec, plan.cos_tables,
            plan.sin_tables, plan.law, plan.beta, plan.table_index, plan.reel_speed, plan.end_kind, plan.end_value,
            plan.max_duration, plan.y0.astype(np.float64), plan.min_length, plan.rtol, plan.atol,
            plan.rest_theta_dot, plan.rest_theta_ddot, plan.thesis_t_final, plan.thesis_samples, plan.dense_points,
            plan.tension_points, plan.split_kinks, record)
        out = EngineOutput(
            outcome=out_i[:, 0].copy(), t_start=out_f[:, 0].copy(), t_end=out_f[:, 1].copy(), y_end=out_y,
            energy=out_f[:, 2].copy(), energy_thesis=out_f[:, 3].copy(), tension_min=out_f[:, 4].copy(),
            tension_max=out_f[:, 5].copy(), negative_tension_s=np.nan_to_num(out_f[:, 6]),
            alpha_max=out_f[:, 7].copy(),
            n_steps=out_i[:, 1].copy(), n_rhs=out_i[:, 2].copy(),
        )
        bad = np.flatnonzero((out.outcome != OUTCOME_COMPLETED) & (out.outcome >= 0))
        if bad.size and out.outcome[bad[0]] == OUTCOME_SOLVER_FAILED:
            out.message = f"phase {bad[0]}: step size fell below the spacing of floating-point numbers"
        if record:
            out.samples_t = samples[:, 0].copy()
            out.samples_y = samples[:, 1:5].copy()
            out.samples_phase = samples[:, 5].astype(np.int64)
        return out
