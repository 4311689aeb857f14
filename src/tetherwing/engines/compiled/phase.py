"""The schedule runner: every phase integrated inside compiled code.

``run_plan`` runs the phases in order; ``run_phase`` integrates one: DOP853 steps
(``dop853``) under scipy's step-size control, events in each accepted step (``events``),
the smooth pieces of the right-hand side (``engines.rules``), the step's contribution to the
phase's records (``measures``) and the time series (``record``).
"""

import math

import numpy as np

from ...physics import PhaseSpec, controlled_states, has_modes, rhs_at
from ...physics.jit import allocating, kernel, released
from ...physics.wind import next_knot, wind_row
from ...physics.layout import (A_ALPHA, A_POWER, A_TENSION, OUTCOME_COMPLETED, OUTCOME_NON_FINITE, OUTCOME_NOT_RUN,
                               OUTCOME_SOLVER_FAILED, OUTCOME_STEP_BUDGET, SYSTEM_TETHER, Y_ENERGY)
from ..dop853_tableau import MAX_FACTOR, MIN_FACTOR, SAFETY
from ..output import (F_ALPHA_MAX, F_ENERGY, F_ENERGY_THESIS, F_NEGATIVE_S, F_T_END, F_T_START, F_TENSION_MAX,
                      F_TENSION_MIN, I_OUTCOME, I_RHS, I_STEPS, PHASE_FLOATS, PHASE_INTS)
from ..policy import (N_RES, R_EDGE, R_END, R_FLOOR, R_MODE, R_REV, R_TENSION, after_edge, apply_mode, begin_phase,
                      cross_knot, hit_outcome, is_bounce, phase_rules, rule_outcome, unsplit_end)
from ..rules import current_segment, limit_outcome, rule_before_edge, time_limit
from .dop853 import dense_eval, finite
from .events import EPS, alpha_rate, alpha_rate_from, first_event, locate, residuals
from .measures import ONE_WAY_RTOL, tension_range, thesis_samples
from .record import new_buffer, push, trimmed
from .stepper import dense_output, first_step, step_evaluations, step_exponent, take_step
from .work import allocate
from ..plan import phase_spec



@kernel
def _copy(src, dst):
    """dst[:] = src for 1-D arrays (a plain loop: slice assignment compiles a costly shape check)."""
    for i in range(src.shape[0]):
        dst[i] = src[i]


@kernel
def _peaks(i, aux, out_a):
    """Largest value of every auxiliary output so far in phase i."""
    for k in range(aux.shape[0]):
        if not aux[k] <= out_a[i, k]:
            out_a[i, k] = aux[k]


@kernel
def _close(i, t, y, energy0, verdict, n_steps, n_rhs, out_f, out_i, out_y):
    """Write the phase's end into the output rows."""
    out_i[i, I_OUTCOME] = verdict
    out_f[i, F_T_END] = t
    out_f[i, F_ENERGY] = y[Y_ENERGY] - energy0
    out_i[i, I_STEPS] = n_steps
    out_i[i, I_RHS] = n_rhs
    for j in range(y.shape[0]):
        out_y[i, j] = y[j]


@kernel
def _cut(hit, t, t1, t_cut, h, y, model, phase, piece, work):
    """The state at the cut into work.ycut, work.fcut, work.auxcut: on the dense output where an
    event lies inside the step, else the step's end. Returns (the cut time, evaluations, whether
    auxcut was evaluated at the cut time itself: the step's end may differ from t + h by rounding)."""
    if hit >= 0 and t_cut < t1:
        dense_eval((t_cut - t) / h, y, work.F, work.ycut)
        rhs_at(t_cut, work.ycut, model, phase, piece, work.fcut, work.auxcut)
        return t_cut, 1, True
    _copy(work.y1, work.ycut)
    _copy(work.f1, work.fcut)
    _copy(work.aux1, work.auxcut)
    return t1, 0, t1 == t + h


@kernel
def _edge_tie(t_cut, model, phase, piece, watch, split, cut_exact, work):
    """Residual slot of a rule that fired with the piece edge just reached, or -1 (rules.rule_before_edge)."""
    residuals(t_cut, work.ycut, work.fcut, work.auxcut, model, phase, piece, watch, split, work.rc, cut_exact)
    r0, rc = work.r0, work.rc
    code = rule_before_edge(watch, r0[R_END], rc[R_END], r0[R_REV], rc[R_REV], r0[R_FLOOR], rc[R_FLOOR])
    for k in range(R_EDGE):
        if rule_outcome(k, watch.end_kind) == code:
            return k
    return -1


@kernel
def _negative_tension(t, t_cut, h, y, tension, tension_cut, model, phase, piece, watch, work):
    """Time [s] with T < 0 inside [t, t_cut], from the located zero crossing of T; and evaluations."""
    if (tension < 0.0) != (tension_cut < 0.0) and tension != 0.0 and tension_cut != 0.0:
        tz, nz = locate(np.int64(R_TENSION), t, h, y, t, t_cut, tension, tension_cut, model, phase, piece, watch,
                        work)
        return ((tz - t) if tension < 0.0 else (t_cut - tz)), nz
    if tension < 0.0 and tension_cut <= 0.0:
        return t_cut - t, 0
    return 0.0, 0


@allocating
def run_phase(i, t, y, model, phase, end_kind, end_value, max_duration, opts, record, work, out_f, out_i, out_y,
              out_a, buf, count):
    """Integrate phase i from (t, y); y is updated in place. Returns (t_end, ok, buf, count)."""
    f = work.f
    lookup = np.int64(-1)
    energy0 = y[Y_ENERGY]
    t_start = t
    out_f[i, F_T_START] = t
    verdict, sign, n_rhs = begin_phase(t, y, model, phase, end_kind, end_value, opts, f, work.aux)
    _peaks(i, work.aux, out_a)
    tension0 = work.aux[A_TENSION]
    alpha0 = work.aux[A_ALPHA]
    if record:
        buf, count = push(buf, count, t, y, i)
    if verdict != OUTCOME_NOT_RUN:
        out_f[i, F_ENERGY_THESIS] = 0.0
        out_f[i, F_TENSION_MIN] = tension0
        out_f[i, F_TENSION_MAX] = tension0
        out_f[i, F_ALPHA_MAX] = abs(alpha0)
        out_f[i, F_NEGATIVE_S] = 0.0
        _close(i, t, y, energy0, verdict, np.int64(0), n_rhs, out_f, out_i, out_y)
        return t, verdict == OUTCOME_COMPLETED, buf, count

    watch, split, pc = phase_rules(t, y, model, phase, end_kind, end_value, sign, opts)
    rhs_at(t, y, model, phase, pc, f, work.aux)
    tension = work.aux[A_TENSION]
    n_rhs += 1
    modes = has_modes(model)
    residuals(t, y, f, work.aux, model, phase, pc, watch, split, work.r0, np.bool_(True))
    watch_tension = model.kind == SYSTEM_TETHER
    one_way_ok = np.bool_(opts.rtol <= ONE_WAY_RTOL)  # measures.tension_range may leave its samples out
    t_limit = time_limit(t, end_kind, end_value, max_duration)
    # thesis metric: trapezoid on linspace(t_start, thesis_t_final, thesis_samples) before the end, then the end
    th_n = opts.thesis_samples
    grid_h = (opts.thesis_t_final - t_start) / (th_n - 1) if (t_start < opts.thesis_t_final and th_n >= 2) else np.inf
    grid_k = np.int64(1)  # not a literal: thesis_samples would compile twice
    th_prev_t = t
    th_prev_p = work.aux[A_POWER]
    thesis = 0.0
    t_min = tension
    t_max = tension
    alpha_max = abs(alpha0)
    negative = 0.0
    n_ctrl = controlled_states(y, model, opts.n_controlled, opts.n_controlled_taut)
    t_knot = next_knot(phase.wind, model.wind_knots)  # the wind's formula changes there: steps end on it
    h = first_step(opts, t, y, f, model, phase, pc, min(t_limit, t_knot) - t, n_ctrl, work)
    exponent = step_exponent(opts)
    n_step = step_evaluations(opts)
    n_rhs += 1
    h_last = h
    rate0 = alpha_rate(t, y, f, h, model, phase, work) if split else 0.0  # d alpha/dt at the step start
    rejected = False
    non_finite = False
    bounces = 0
    t_piece = t  # time of the last edge event
    window_end = -1.0  # end of an unsplit stretch across a kink the dynamics pin the state to
    n_steps = 0
    attempts = 0
    n_seg = model.nodes.shape[0] - 1
    while verdict == OUTCOME_NOT_RUN:
        if t >= t_knot:
            # a knot of the wind: the next formula from here on, and everything that depends on it again (a
            # step of the wind makes alpha, the tension and theta'' jump; a taut tether may go slack)
            phase, settled = cross_knot(t, y, model, phase, f, work.aux)
            t_knot = next_knot(phase.wind, model.wind_knots)
            n_rhs += 1
            if settled:
                n_ctrl = controlled_states(y, model, opts.n_controlled, opts.n_controlled_taut)
                if record:
                    buf, count = push(buf, count, t, y, i)
            t_piece = t
            bounces = 0
            if window_end < 0 and split:
                pc = current_segment(t, y, model, phase)
            rhs_at(t, y, model, phase, pc, f, work.aux)
            n_rhs += 1
            tension = work.aux[A_TENSION]
            residuals(t, y, f, work.aux, model, phase, pc, watch, split, work.r0, np.bool_(True))
            rate0 = alpha_rate(t, y, f, h, model, phase, work) if split else 0.0
            continue
        # -- one step under scipy's step-size control
        t_stop = t_limit if window_end < 0 else min(window_end, t_limit)
        t_stop = min(t_stop, t_knot)
        h_min = 10.0 * abs(np.nextafter(t, np.inf) - t)
        if h < h_min:
            verdict = OUTCOME_NON_FINITE if non_finite else OUTCOME_SOLVER_FAILED
            break
        if attempts >= opts.max_steps:
            verdict = OUTCOME_STEP_BUDGET
            break
        if t + h >= t_stop:
            h = t_stop - t
        attempts += 1
        err = take_step(opts, t, y, f, h, model, phase, pc, opts.rtol, opts.atol, n_ctrl, work)
        n_rhs += n_step
        if not (finite(work.y1) and finite(work.f1) and math.isfinite(err)):
            non_finite = True
            h *= MIN_FACTOR
            rejected = True
            continue
        if err >= 1.0:
            h *= max(MIN_FACTOR, SAFETY * err ** exponent)
            rejected = True
            continue
        n_steps += 1
        t1 = t + h
        if t_stop - t1 <= 4.0 * EPS * max(abs(t1), 1.0):
            t1 = t_stop
        h_used = h
        factor = MAX_FACTOR if err == 0.0 else min(MAX_FACTOR, SAFETY * err ** exponent)
        if rejected:
            factor = min(1.0, factor)
        h_next = h * factor
        rejected = False
        # -- events inside the step, and the state where it is cut
        end_exact = t1 == t + h_used  # aux1 is at t1 (else t1 was moved onto t_stop by rounding)
        residuals(t1, work.y1, work.f1, work.aux1, model, phase, pc, watch, split, work.r1, end_exact)
        if not split:
            rate1 = 0.0
        elif end_exact:
            rate1 = alpha_rate_from(work.aux1[A_ALPHA], t1, work.y1, work.f1, h_used, model, phase, work)
        else:
            rate1 = alpha_rate(t1, work.y1, work.f1, h_used, model, phase, work)
        hit, t_cut, have_dense, ne = first_event(opts, t, t1, h_used, y, model, phase, pc, watch, split, modes,
                                                 rate0, rate1, work)
        n_rhs += ne
        t_cut, nc, cut_exact = _cut(hit, t, t1, t_cut, h_used, y, model, phase, pc, work)
        n_rhs += nc
        if hit >= R_EDGE:
            tie = _edge_tie(t_cut, model, phase, pc, watch, split, cut_exact, work)
            if tie >= 0:
                hit = tie
        tension_cut = work.auxcut[A_TENSION]
        ending = hit_outcome(hit, watch.end_kind)  # a rule, or a mode event that ends the run (policy)
        ends = ending != OUTCOME_NOT_RUN
        final = ends or (hit < 0 and t_cut >= t_limit)
        # -- the step's share of the phase's records, on [t, t_cut]
        need_dense = ((grid_k < th_n and grid_k * grid_h + t_start <= t_cut) or (record and opts.dense_points > 0)
                      or opts.tension_points > 0)
        if need_dense and not have_dense:
            n_rhs += dense_output(opts, t, h_used, y, model, phase, pc, work)
            have_dense = True
        if grid_k < th_n and t_start + grid_k * grid_h <= t_cut:
            area, grid_k, th_prev_t, th_prev_p, ng = thesis_samples(
                t, h_used, t_cut, final, t_start, grid_h, grid_k, th_n, th_prev_t, th_prev_p, y, model, phase, pc,
                work)
            thesis += area
            n_rhs += ng
        if opts.tension_points > 0:
            lo, hi, nq = tension_range(t, h_used, t_cut, tension, tension_cut, opts.tension_points, one_way_ok, y,
                                       model, phase, pc, watch, work)
            n_rhs += nq
            t_min = min(t_min, lo)
            t_max = max(t_max, hi)
        if watch_tension:
            if not have_dense and (tension < 0.0) != (tension_cut < 0.0) and tension != 0.0 and tension_cut != 0.0:
                n_rhs += dense_output(opts, t, h_used, y, model, phase, pc, work)
                have_dense = True
            dt_negative, nz = _negative_tension(t, t_cut, h_used, y, tension, tension_cut, model, phase, pc, watch,
                                                work)
            negative += dt_negative
            n_rhs += nz
        t_min = min(t_min, tension_cut)
        t_max = max(t_max, tension_cut)
        alpha_max = max(alpha_max, abs(work.auxcut[A_ALPHA]))
        _peaks(i, work.auxcut, out_a)
        if record and t_cut > t:  # a cut at the step's start adds no sample
            for q in range(1, opts.dense_points + 1):
                tq = t + (t_cut - t) * q / (opts.dense_points + 1)
                dense_eval((tq - t) / h_used, y, work.F, work.ytmp)
                buf, count = push(buf, count, tq, work.ytmp, i)
            buf, count = push(buf, count, t_cut, work.ycut, i)
        # -- move on: the phase ends, the next polar piece starts, or the next step
        _copy(work.ycut, y)
        tension = tension_cut
        h_last = h_used
        if ends:
            verdict = ending
            t = t_cut
            break
        if hit >= R_MODE:
            # a mode event of the model (the tether going slack or snapping taut): reset the state there and
            # go on; alpha may jump (a snap changes the wing's velocity), so its piece is looked up again
            pc, nm = apply_mode(hit - R_MODE, t_cut, y, model, phase, split, f, work.aux)
            n_rhs += nm
            t = t_cut
            t_piece = t
            bounces = 0
            n_ctrl = controlled_states(y, model, opts.n_controlled, opts.n_controlled_taut)
            tension = work.aux[A_TENSION]
            residuals(t, y, f, work.aux, model, phase, pc, watch, split, work.r0, np.bool_(True))
            for k in range(R_MODE, N_RES):  # the mode just entered starts on its boundary
                work.r0[k] = max(work.r0[k], 0.0)
            if record:
                buf, count = push(buf, count, t, y, i)
            rate0 = alpha_rate(t, y, f, h_used, model, phase, work) if split else 0.0
            h = h_next
            continue
        if hit >= R_EDGE:
            edge = hit - R_EDGE
            piece_length = t_cut - t_piece  # since the last edge event
            bounces = bounces + 1 if is_bounce(piece_length, t_cut) else 0
            t = t_cut
            t_piece = t
            _copy(work.fcut, f)  # the right-hand side is continuous across the node: both pieces agree here
            if bounces >= 2:
                # the dynamics push alpha back onto the node from both sides: step across it unsplit for a while
                pc = lookup
                split = False
                window_end = unsplit_end(t, t_limit, h_last)
                entry = -1
                rate_here = 0.0
            else:
                # d alpha/dt on the node, once: whether alpha moves on, and the next step's rate0
                if cut_exact:
                    rate_here = alpha_rate_from(work.auxcut[A_ALPHA], t, y, f, h_used, model, phase, work)
                else:
                    rate_here = alpha_rate(t, y, f, h_used, model, phase, work)
                # alpha moves on into the next segment, or touched the node and is already moving back: it stays
                # on this piece (the touch went less than EDGE_TOL past the node), so that no zero-length piece
                # is taken
                pc, entry = after_edge(edge, pc, n_seg, rate_here)
            residuals(t, y, f, work.auxcut, model, phase, pc, watch, split, work.r0, cut_exact)
            h = h_next
            if entry >= 0:
                work.r0[entry] = max(work.r0[entry], 0.0)
            if entry >= R_EDGE and entry != hit and piece_length > 0.0:
                # alpha crosses the polar's nodes at a slowly changing rate, so the next piece lasts about
                # as long as the last one: a step a little longer ends just past the next node
                h = min(h_next, 1.25 * piece_length)
            rate0 = rate_here if split else 0.0
            continue
        t = t_cut
        _copy(work.f1, f)
        _copy(work.r1, work.r0)
        rate0 = rate1
        h = h_next
        if window_end >= 0 and t >= window_end and t < t_limit:
            window_end = -1.0
            bounces = 0
            split = np.bool_(True)  # not a literal: residuals below would compile again for it
            pc = current_segment(t, y, model, phase)
            t_piece = t
            rhs_at(t, y, model, phase, pc, f, work.aux)
            n_rhs += 1
            residuals(t, y, f, work.aux, model, phase, pc, watch, split, work.r0, np.bool_(True))
            rate0 = alpha_rate(t, y, f, h, model, phase, work)
        elif t >= t_limit:
            verdict = limit_outcome(end_kind, end_value, max_duration)
    rhs_at(t, y, model, phase, pc, work.ftmp, work.aux)
    thesis += 0.5 * (t - th_prev_t) * (work.aux[A_POWER] + th_prev_p)
    out_f[i, F_ENERGY_THESIS] = thesis
    out_f[i, F_TENSION_MIN] = t_min
    out_f[i, F_TENSION_MAX] = t_max
    out_f[i, F_ALPHA_MAX] = alpha_max
    out_f[i, F_NEGATIVE_S] = negative
    _close(i, t, y, energy0, verdict, n_steps, n_rhs, out_f, out_i, out_y)
    return t, verdict == OUTCOME_COMPLETED, buf, count


@released
def run_plan(model, phases, y0, opts, n_aux, record):
    """Run every phase of a plan; returns the per-phase arrays (columns of ``output``) and the recorded rows.

    ``model``, ``phases`` and ``opts`` are the plan's records, ``y0`` the initial state (its size is
    the state's), ``n_aux`` the number of auxiliary outputs of the right-hand side.
    """
    n = phases.law.shape[0]
    n_state = y0.shape[0]
    out_f = np.full((n, len(PHASE_FLOATS)), np.nan)
    out_i = np.zeros((n, len(PHASE_INTS)), dtype=np.int64)
    out_i[:, I_OUTCOME] = OUTCOME_NOT_RUN
    out_y = np.full((n, n_state), np.nan)
    out_a = np.full((n, n_aux), -np.inf)
    work = allocate(n_state, n_aux)
    buf = new_buffer(1024 if record else 1, n_state)
    count = np.int64(0)  # not the literal 0: that would compile run_phase twice
    y = y0.copy()
    t = 0.0
    for i in range(n):
        row = np.int64(wind_row(t, model.wind_table, model.wind_knots))
        phase = phase_spec(phases, i, row)
        t, ok, buf, count = run_phase(i, t, y, model, phase, phases.end_kind[i], phases.end_value[i],
                                      phases.max_duration[i], opts, record, work, out_f, out_i, out_y, out_a, buf,
                                      count)
        if not ok:
            break
    return out_f, out_i, out_y, out_a, trimmed(buf, count)
