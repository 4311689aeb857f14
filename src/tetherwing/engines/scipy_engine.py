"""Reference engine: scipy.integrate.solve_ivp (DOP853 by default) with terminal events.

Each phase is integrated as a chain of ``solve_ivp`` calls, one per smooth piece
of the right-hand side (see ``rules``: the polar and the bridle table have kinks).
The end condition, the stall detectors and the piece edges are events located by
scipy's root finder on the dense output; energy is the fourth state, so phase
energies do not depend on output sampling.
"""

from __future__ import annotations

import numpy as np

from ..physics import phase_derivatives
from ..physics.layout import (END_THETA, OUTCOME_AT_REST, OUTCOME_COMPLETED, OUTCOME_NON_FINITE, OUTCOME_NOT_RUN,
                              OUTCOME_REVERSED, OUTCOME_SOLVER_FAILED, OUTCOME_TETHER_LENGTH, OUTCOME_TIME_LIMIT,
                              SYSTEM_TETHER)
from .output import EngineOutput
from .rules import (current_segment, end_residual, next_segment, rest_residual, segment_edges, splits, start_check,
                    thesis_grid, trapezoid, watches_length, watches_rest)

class _Pieces:
    """Dense output of a phase made of consecutive solve_ivp solutions."""

    def __init__(self, sols):
        self.sols = sols
        self.starts = np.array([s.t[0] for s in sols])

    def __call__(self, t):
        t = np.atleast_1d(np.asarray(t, dtype=float))
        k = np.clip(np.searchsorted(self.starts, t, side="right") - 1, 0, len(self.sols) - 1)
        out = np.empty((4, t.size))
        for j in np.unique(k):
            m = k == j
            out[:, m] = self.sols[j].sol(t[m])
        return out

    @property
    def steps(self):
        """Step boundaries of every piece, in order (piece joints appear once)."""
        parts = [self.sols[0].t] + [s.t[1:] for s in self.sols[1:]]
        return np.concatenate(parts)


class ScipyEngine:
    """Integrate a Plan phase by phase with ``scipy.integrate.solve_ivp``.

    The Runge-Kutta pair is the plan's ``method`` (any explicit solve_ivp method).
    """

    name = "scipy"

    def run(self, plan, record=True) -> EngineOutput:
        out = EngineOutput.empty(plan.n_phases)
        y = plan.y0.astype(float).copy()
        t = 0.0
        samples = [] if record else None
        for i in range(plan.n_phases):
            y, t, ok = self._phase(plan, i, t, y, out, samples)
            if not ok:
                break
        if record:
            out.samples_t = np.concatenate([s[0] for s in samples])
            out.samples_y = np.concatenate([s[1] for s in samples], axis=1).T
            out.samples_phase = np.concatenate([np.full(s[0].size, s[2], dtype=np.int64) for s in samples])
        return out

    # -- one phase ---------------------------------------------------------
    def _phase(self, plan, i, t0, y0, out, samples):
        from scipy.integrate import solve_ivp  # here: it costs 0.4 s at start-up, which the compiled engine saves

        sysk = plan.system
        law, beta, tidx = int(plan.law[i]), float(plan.beta[i]), int(plan.table_index[i])
        ldot = float(plan.reel_speed[i])
        kind, target = int(plan.end_kind[i]), float(plan.end_value[i])
        tables = (plan.grid_spec, plan.cos_tables, plan.sin_tables)
        flags = {"non_finite": False}

        seg_pin = [-1]  # polar segment the right-hand side is evaluated on (-1: look it up)

        def derivs(y):
            return phase_derivatives(sysk, law, beta, tidx, y[0], y[1], y[2], ldot, plan.params, plan.nodes,
                                     plan.cl, plan.cd, *tables)

        def piece_derivs(y):
            return phase_derivatives(sysk, law, beta, tidx, y[0], y[1], y[2], ldot, plan.params, plan.nodes,
                                     plan.cl, plan.cd, *tables, seg_pin[0])

        def fun(_t, y):
            acc, power, _, _, _, _ = piece_derivs(y)
            if not (np.isfinite(acc) and np.isfinite(power)):
                flags["non_finite"] = True
            return np.array([y[1], acc, ldot, power])

        out.t_start[i] = t0
        verdict, sign = start_check(sysk, kind, target, ldot, y0[0], y0[1], y0[2], derivs(y0)[0], plan.min_length,
                                    plan.rest_theta_dot, plan.rest_theta_ddot)
        if verdict != OUTCOME_NOT_RUN:
            self._close(plan, i, t0, y0, y0, verdict, out, None, [], 0, 0, derivs)
            if samples is not None:
                samples.append((np.array([t0]), y0.reshape(4, 1).copy(), i))
            return y0, t0, verdict == OUTCOME_COMPLETED

        def ev_end(_t, y):
            return end_residual(kind, target, y[0], y[1], y[2])
        ev_end.terminal = True
        events, codes = [ev_end], [OUTCOME_COMPLETED]
        if kind == END_THETA:
            def ev_reverse(_t, y):
                return sign * y[1]
            ev_reverse.terminal, ev_reverse.direction = True, -1
            events.append(ev_reverse)
            codes.append(OUTCOME_REVERSED)
        ev_rest_fn = None
        if watches_rest(kind):
            def ev_rest(_t, y):
                return rest_residual(y[1], piece_derivs(y)[0], plan.rest_theta_dot, plan.rest_theta_ddot)
            ev_rest.terminal, ev_rest.direction = True, -1
            ev_rest_fn = ev_rest
            events.append(ev_rest)
            codes.append(OUTCOME_AT_REST)
        if watches_length(sysk, ldot):
            def ev_floor(_t, y):
                return y[2] - plan.min_length
            ev_floor.terminal, ev_floor.direction = True, -1
            events.append(ev_floor)
            codes.append(OUTCOME_TETHER_LENGTH)
        n_rules = len(events)

        def ev_tension(_t, y):
            return derivs(y)[2]
        watch_tension = sysk == SYSTEM_TETHER
        split = splits(law, plan.split_kinks)
        geometry = (plan.params, plan.nodes)
        seg = current_segment(sysk, beta, y0[0], y0[1], y0[2], ldot, *geometry) if split else -1

        t_limit = t0 + float(plan.max_duration[i])
        t, y = t0, y0
        sols, crossings = [], []
        bounces = n_steps = n_rhs = 0
        last_step = 1e-3
        verdict = None
        while verdict is None:
            evs = list(events)
            t_stop = t_limit
            seg_pin[0] = -1
            if bounces >= 2:
                # the state sits on a polar node that the dynamics push it back onto from both sides:
                # step across it without splitting, then resume
                t_stop = min(t_limit, t + 4.0 * last_step)
            elif split:
                seg_pin[0] = seg
                for edge in (0, 1):
                    def ev_edge(_t, yy, sg=seg, k=edge, t_in=t):
                        g = segment_edges(sysk, beta, yy[0], yy[1], yy[2], ldot, *geometry, sg)[k]
                        return max(g, 0.0) if _t == t_in else g  # the edge just crossed starts at 0
                    ev_edge.terminal, ev_edge.direction = True, -1
                    evs.append(ev_edge)
            if watch_tension:
                evs.append(ev_tension)
            sol = solve_ivp(fun, (t, t_stop), y, method=plan.method, rtol=plan.rtol, atol=plan.atol, events=evs,
                            dense_output=True)
            sols.append(sol)
            if len(sol.t) > 1:
                last_step = float(sol.t[-1] - sol.t[-2]) or last_step
            n_steps += len(sol.t) - 1
            n_rhs += sol.nfev
            if watch_tension:
                crossings.extend(sol.t_events[-1])
            if sol.status == 1:
                hits = [(sol.t_events[k][0], k) for k in range(len(evs) - watch_tension) if sol.t_events[k].size]
                k = min(hits)[1]
                if k < n_rules:
                    verdict = codes[k]
                else:  # left the smooth piece: continue on the next one
                    bounces = bounces + 1 if sol.t[-1] - t <= 1e-12 * max(1.0, abs(t)) else 0
                    y_new = sol.y[:, -1]
                    # a rule firing at (almost) the same instant as the edge fires first: the next piece
                    # would start beyond its crossing and never see it
                    for r in range(n_rules):
                        if r == 0 or events[r] is not ev_rest_fn:
                            g0, g1 = events[r](t, y), events[r](0.0, y_new)
                            if r == 0:
                                crossed = g1 == 0.0 or (g0 > 0) != (g1 > 0)
                            else:
                                crossed = g0 >= 0 >= g1 and not (g0 == 0 and g1 == 0)
                            if crossed:
                                verdict = codes[r]
                                break
                    t, y = float(sol.t[-1]), y_new.copy()
                    if verdict is not None:
                        break
                    seg = next_segment(seg, k - n_rules, plan.nodes.shape[0] - 1)
            elif sol.status == 0 and t_stop < t_limit:
                bounces = 0
                t, y = float(sol.t[-1]), sol.y[:, -1].copy()
                seg = current_segment(sysk, beta, y[0], y[1], y[2], ldot, *geometry)
            elif sol.status == 0:
                verdict = OUTCOME_TIME_LIMIT
            else:
                verdict = OUTCOME_NON_FINITE if flags["non_finite"] else OUTCOME_SOLVER_FAILED
                out.message = f"phase {i}: {sol.message}"
        dense = _Pieces(sols)
        y1 = sols[-1].y[:, -1].copy()
        if not np.all(np.isfinite(y1)):
            verdict = OUTCOME_NON_FINITE
        t1 = float(sols[-1].t[-1])
        self._close(plan, i, t0, y0, y1, verdict, out, dense, crossings, n_steps, n_rhs, derivs, t1)
        if samples is not None:
            samples.append(self._record(plan, dense, y0, y1, i))
        return y1, t1, verdict == OUTCOME_COMPLETED

    # -- bookkeeping -----------------------------------------------------------
    @staticmethod
    def _close(plan, i, t0, y0, y1, verdict, out, dense, crossings, n_steps, n_rhs, derivs, t1=None):
        from scipy.optimize import minimize_scalar

        out.outcome[i] = verdict
        t1 = t0 if t1 is None else t1
        out.t_end[i] = t1
        out.y_end[i] = y1
        out.energy[i] = y1[3] - y0[3]
        out.n_steps[i] = n_steps
        out.n_rhs[i] = n_rhs
        if dense is None:
            out.energy_thesis[i] = 0.0
            d0 = derivs(y0)
            out.tension_min[i] = out.tension_max[i] = d0[2]
            out.alpha_max[i] = abs(d0[3])
            return
        grid = thesis_grid(t0, t1, plan.thesis_t_final, plan.thesis_samples)
        ys = dense(grid)
        ys[:, 0], ys[:, -1] = y0, y1
        power = np.array([derivs(ys[:, k])[1] for k in range(grid.size)])
        out.energy_thesis[i] = trapezoid(grid, power)
        # tension extremes: step ends plus tension_points samples per step; where an inner sample beats both
        # ends, the extremum is found by a bounded scalar search on the dense output
        steps = dense.steps
        n = plan.tension_points
        frac = np.linspace(0.0, 1.0, n + 2)
        tt = (steps[:-1, None] + np.diff(steps)[:, None] * frac[None, :])
        tension = np.array([[derivs(dense(x)[:, 0])[2] for x in row] for row in tt])
        ext = [derivs(y0)[2], derivs(y1)[2], float(tension.min()), float(tension.max())]
        for k, row in enumerate(tension):
            for sign in (1.0, -1.0):
                q = int(np.argmax(sign * row))
                if 0 < q < n + 1:
                    r = minimize_scalar(lambda x: -sign * derivs(dense(x)[:, 0])[2], bounds=(tt[k, q - 1], tt[k, q + 1]),
                                        method="bounded", options={"xatol": 1e-9 * max(abs(t0), 1.0)})
                    ext.append(-sign * r.fun)
        out.tension_min[i] = float(np.min(ext))
        out.tension_max[i] = float(np.max(ext))
        out.alpha_max[i] = max(abs(derivs(dense(s)[:, 0])[3]) for s in steps)
        # time with T < 0: intervals between located zero crossings, signed at their midpoints
        marks = np.concatenate([[t0], np.sort(np.asarray(crossings, dtype=float)), [t1]])
        neg = 0.0
        for a, b in zip(marks[:-1], marks[1:]):
            if b > a and derivs(dense(0.5 * (a + b))[:, 0])[2] < 0.0:
                neg += b - a
        out.negative_tension_s[i] = neg

    @staticmethod
    def _record(plan, dense, y0, y1, i):
        steps = dense.steps
        k = max(int(plan.dense_points), 0)
        frac = np.arange(1, k + 2) / (k + 1)
        inner = (steps[:-1, None] + np.diff(steps)[:, None] * frac[None, :]).ravel()
        tt = np.concatenate([[steps[0]], inner])
        yy = dense(tt)
        yy[:, 0], yy[:, -1] = y0, y1
        return tt, yy, i
