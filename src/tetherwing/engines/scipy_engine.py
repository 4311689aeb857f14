"""Reference engine: scipy.integrate.solve_ivp (DOP853 by default) with terminal events.

One ``solve_ivp`` call per phase. The end condition and the failure detectors
are events located by scipy's root finder on the dense output; the energy is
the fourth state, so phase energies do not depend on output sampling.
"""

from __future__ import annotations

import numpy as np
from scipy.integrate import solve_ivp

from ..physics import phase_derivatives
from ..physics.layout import (END_THETA, OUTCOME_AT_REST, OUTCOME_COMPLETED, OUTCOME_NON_FINITE, OUTCOME_NOT_RUN,
                              OUTCOME_REVERSED, OUTCOME_SOLVER_FAILED, OUTCOME_TETHER_LENGTH, OUTCOME_TIME_LIMIT,
                              SYSTEM_TETHER)
from .output import EngineOutput
from .rules import end_residual, rest_residual, start_check, thesis_grid, trapezoid, watches_length, watches_rest


class ScipyEngine:
    """Integrate a Plan phase by phase with ``scipy.integrate.solve_ivp``.

    Parameters
    ----------
    method : str
        Any explicit solve_ivp method with dense output; DOP853 by default.
    """

    name = "scipy"

    def __init__(self, method="DOP853"):
        self.method = method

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
            ts = np.concatenate([s[0] for s in samples]) if samples else np.zeros(0)
            out.samples_t = ts
            out.samples_y = np.concatenate([s[1] for s in samples], axis=1).T if samples else np.zeros((0, 4))
            out.samples_phase = np.concatenate([np.full(s[0].size, s[2]) for s in samples]) if samples else \
                np.zeros(0, dtype=np.int64)
        return out

    # -- one phase ---------------------------------------------------------
    def _phase(self, plan, i, t0, y0, out, samples):
        sysk = plan.system
        law, beta, tidx = int(plan.law[i]), float(plan.beta[i]), int(plan.table_index[i])
        ldot = float(plan.reel_speed[i])
        kind, target = int(plan.end_kind[i]), float(plan.end_value[i])
        args = (plan.params, plan.nodes, plan.cl, plan.cd, plan.grid_spec, plan.cos_tables, plan.sin_tables)
        state = {"non_finite": False}

        def derivs(y):
            return phase_derivatives(sysk, law, beta, tidx, y[0], y[1], y[2], ldot, *args)

        def fun(_t, y):
            acc, power, _, _, _, _ = derivs(y)
            if not (np.isfinite(acc) and np.isfinite(power)):
                state["non_finite"] = True
            return np.array([y[1], acc, ldot, power])

        out.t_start[i] = t0
        acc0 = derivs(y0)[0]
        verdict, sign = start_check(sysk, kind, target, ldot, y0[0], y0[1], y0[2], acc0, plan.min_length,
                                    plan.rest_theta_dot, plan.rest_theta_ddot)
        if verdict != OUTCOME_NOT_RUN:
            self._close(plan, i, t0, y0, y0, verdict, out, None, [], 0, 0)
            if samples is not None:
                samples.append((np.array([t0]), y0.reshape(4, 1).copy(), i))
            return y0, t0, verdict == OUTCOME_COMPLETED

        def ev_end(_t, y):
            return end_residual(kind, target, y[0], y[1], y[2])
        ev_end.terminal = True
        events = [ev_end]
        codes = [OUTCOME_COMPLETED]
        if kind == END_THETA:
            def ev_reverse(_t, y):
                return sign * y[1]
            ev_reverse.terminal = True
            ev_reverse.direction = -1
            events.append(ev_reverse)
            codes.append(OUTCOME_REVERSED)
        if watches_rest(kind):
            def ev_rest(_t, y):
                return rest_residual(y[1], derivs(y)[0], plan.rest_theta_dot, plan.rest_theta_ddot)
            ev_rest.terminal = True
            ev_rest.direction = -1
            events.append(ev_rest)
            codes.append(OUTCOME_AT_REST)
        if watches_length(sysk, ldot):
            def ev_floor(_t, y):
                return y[2] - plan.min_length
            ev_floor.terminal = True
            ev_floor.direction = -1
            events.append(ev_floor)
            codes.append(OUTCOME_TETHER_LENGTH)
        n_terminal = len(events)
        if sysk == SYSTEM_TETHER:
            def ev_tension(_t, y):
                return derivs(y)[2]
            events.append(ev_tension)

        sol = solve_ivp(fun, (t0, t0 + float(plan.max_duration[i])), y0, method=self.method, rtol=plan.rtol,
                        atol=plan.atol, events=events, dense_output=True)
        if sol.status == 1:
            hits = [(sol.t_events[k][0], k) for k in range(n_terminal) if sol.t_events[k].size]
            verdict = codes[min(hits)[1]]
        elif sol.status == 0:
            verdict = OUTCOME_TIME_LIMIT
        else:
            verdict = OUTCOME_NON_FINITE if state["non_finite"] else OUTCOME_SOLVER_FAILED
            out.message = f"phase {i}: {sol.message}"
        t1 = float(sol.t[-1])
        y1 = sol.y[:, -1].copy()
        if not np.all(np.isfinite(y1)):
            verdict = OUTCOME_NON_FINITE
        crossings = list(sol.t_events[n_terminal]) if sysk == SYSTEM_TETHER else []
        self._close(plan, i, t0, y0, y1, verdict, out, sol, crossings, len(sol.t) - 1, sol.nfev, derivs)
        if samples is not None:
            samples.append(self._record(plan, sol))
            samples[-1] = (samples[-1][0], samples[-1][1], i)
        return y1, t1, verdict == OUTCOME_COMPLETED

    # -- bookkeeping shared by both branches above ----------------------------
    def _close(self, plan, i, t0, y0, y1, verdict, out, sol, crossings, n_steps, n_rhs, derivs=None):
        out.outcome[i] = verdict
        t1 = float(sol.t[-1]) if sol is not None else t0
        out.t_end[i] = t1
        out.y_end[i] = y1
        out.energy[i] = y1[3] - y0[3]
        out.n_steps[i] = n_steps
        out.n_rhs[i] = n_rhs
        if sol is None:
            out.energy_thesis[i] = 0.0
            out.tension_min[i] = out.tension_max[i] = np.nan
            return
        grid = thesis_grid(t0, t1, plan.thesis_t_final, plan.thesis_samples)
        ys = sol.sol(grid)
        ys[:, -1] = y1
        ys[:, 0] = y0
        power = np.array([derivs(ys[:, k])[1] for k in range(grid.size)])
        out.energy_thesis[i] = trapezoid(grid, power)
        # tension extremes on tension_points samples per step (step ends included)
        steps = sol.t
        frac = np.linspace(0.0, 1.0, plan.tension_points + 1)
        tt = (steps[:-1, None] + np.diff(steps)[:, None] * frac[None, :]).ravel()
        yy = sol.sol(tt)
        tension = np.array([derivs(yy[:, k])[2] for k in range(tt.size)])
        tension = np.append(tension, [derivs(y0)[2], derivs(y1)[2]])
        out.tension_min[i] = float(np.min(tension))
        out.tension_max[i] = float(np.max(tension))
        # time with T < 0: intervals between located zero crossings, signed at their midpoints
        marks = np.concatenate([[t0], np.sort(np.asarray(crossings, dtype=float)), [t1]])
        neg = 0.0
        for a, b in zip(marks[:-1], marks[1:]):
            if b > a and derivs(sol.sol(0.5 * (a + b)))[2] < 0.0:
                neg += b - a
        out.negative_tension_s[i] = neg

    @staticmethod
    def _record(plan, sol):
        steps = sol.t
        k = max(int(plan.dense_points), 0)
        frac = np.arange(1, k + 2) / (k + 1)
        inner = (steps[:-1, None] + np.diff(steps)[:, None] * frac[None, :]).ravel()
        tt = np.concatenate([[steps[0]], inner])
        yy = sol.sol(tt)
        yy[:, 0] = sol.y[:, 0]
        yy[:, -1] = sol.y[:, -1]
        return tt, yy, -1
