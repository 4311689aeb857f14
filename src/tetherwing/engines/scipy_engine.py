"""Reference engine: scipy's own Runge-Kutta integrators (DOP853 by default), stepped one by one.

Each phase is integrated as a chain of scipy ``OdeSolver`` runs (``DOP853``, ``RK45``), one per
smooth piece of the right-hand side (see ``rules``: the polar has kinks). After every step the
residuals of ``rules`` are taken at its ends and ``policy`` (the event policy both engines share)
says what each did; a crossing is located by ``brentq`` on the step's dense output, as
``solve_ivp`` locates events, and a piece edge that alpha crossed and recrossed inside the step by
a bounded minimisation. What happens at an event (a phase's end, a mode's reset, the next polar
piece, a wind knot) is ``policy``'s too. Energy is a state, so phase energies do not depend on
output sampling.
"""

from __future__ import annotations

import bisect

import numpy as np

from ..physics import angle_of_attack_tuples, controlled_states, has_modes, mode_residual, rhs_tuples
from ..physics.wind import next_knot
from ..physics.layout import (A_ALPHA, A_POWER, A_TENSION, OUTCOME_COMPLETED, OUTCOME_NON_FINITE, OUTCOME_NOT_RUN,
                              OUTCOME_SOLVER_FAILED, OUTCOME_STEP_BUDGET, SYSTEM_TETHER, Y_ENERGY,
                              Y_THETA_DOT)
from ..errors import InputError, shown
from .base import Engine
from .methods import METHODS
from .output import EngineOutput
from .policy import (EV_DIP, EV_LOCATE, EV_NONE, EV_ON_NODE, N_RES, R_EDGE, R_MODE, after_edge, apply_mode,
                     begin_phase, classify, cross_knot, hit_outcome, is_bounce, phase_rules, unsplit_end)
from .rules import (EDGE_TOL, current_segment, edges_of, end_residual_at, floor_residual, limit_outcome,
                    rest_residual_at, reversal_residual, rule_before_edge, thesis_grid, time_limit, trapezoid)

# the rules are tiny compiled functions; from Python their own source runs faster than a compiled call
_end, _reversal, _rest, _floor, _tie, _mode = (f.py_func for f in (end_residual_at, reversal_residual,
                                                                   rest_residual_at, floor_residual, rule_before_edge,
                                                                   mode_residual))
MODES = tuple(range(R_MODE, N_RES))  # slots of the model's mode events (physics.modes), after the rules and the edges
EPS = np.finfo(float).eps


class _Model:
    """The plan's right-hand side at one phase, callable from Python: (t, y, piece) -> (dy/dt, aux)."""

    def __init__(self, plan, i, t0):
        self.plan = plan
        self.index = i
        self.model = tuple(plan.model)
        self.spec = plan.phase(i, t0)  # the wind's row in force: integration never steps across a knot
        self.phase = tuple(self.spec)
        self.n_state, self.n_aux = plan.n_state, plan.n_aux
        self.nodes = plan.model.nodes

    def __call__(self, t, y, piece=-1):
        dydt = np.empty(self.n_state)
        aux = np.empty(self.n_aux)
        rhs_tuples(t, y, self.model, self.phase, piece, dydt, aux)
        return dydt, aux

    @property
    def next_knot(self):
        """Time [s] where the wind's row in force ends (inf: no further knot; ``physics.wind.next_knot``)."""
        return float(next_knot(self.spec.wind, self.plan.model.wind_knots))

    def set_spec(self, spec):
        """The phase record from here on (the wind's next row at its knot)."""
        self.spec = spec
        self.phase = tuple(spec)

    def at(self, t, y):
        """(dy/dt, aux) at (t, y) with the wind's row in force at t, for records after the integration."""
        dydt = np.empty(self.n_state)
        aux = np.empty(self.n_aux)
        steady = self.spec.wind < 0
        rhs_tuples(t, y, self.model, self.phase if steady else tuple(self.plan.phase(self.index, t)), -1, dydt, aux)
        return dydt, aux

    def alpha(self, t, y):
        return angle_of_attack_tuples(t, y, self.model, self.phase)

    def edges(self, t, y, seg):
        return edges_of(self.alpha(t, y), self.nodes, seg)

    def alpha_rate(self, t, y, f, h):
        """d alpha / dt [rad s⁻¹] by a forward difference of 1e-6 h along dy/dt = f (as the compiled engine);
        0 where the step is too short to tell."""
        eps = 1e-6 * h
        if not eps > 0.0:
            return 0.0
        return (self.alpha(t + eps, y + eps * f) - self.alpha(t, y)) / eps


WALL_S_PER_STEP = 5e-5   # wall-time budget of a phase per step of its budget [s]: 5 s at max_steps = 100000
WALL_AFTER_ATTEMPTS = 20_000  # ... which applies only beyond this many attempts: no ordinary phase depends on it


class _OverBudget(Exception):
    """Raised inside scipy's step when the phase has spent its step attempts or its wall time."""


class _Budget:
    """A phase's budget: ``max_steps`` step attempts (accepted, rejected and scipy's internal retries alike),
    and, beyond ``WALL_AFTER_ATTEMPTS`` of them, ``max_steps * WALL_S_PER_STEP`` seconds of wall time.

    A scipy step costs 0.3-1 ms of Python against the compiled engine's 20 us, and the bookkeeping of
    the phase after it (tension extremes, records) as much again, so the attempts alone would let a
    phase run for a minute; the wall time bounds it, as the compiled engine's budget bounds its phases.
    Below ``WALL_AFTER_ATTEMPTS`` attempts (every preset's phases take fewer than 3000; reeling in
    to a tether floor of 1e-6 m about 11 000) the outcome does not depend on the machine's speed.
    """

    def __init__(self, max_steps):
        import time

        self.clock = time.perf_counter
        self.left = int(max_steps)
        self.used = 0
        self.deadline = self.clock() + max_steps * WALL_S_PER_STEP
        self.wall = False

    def spend(self):
        self.left -= 1
        self.used += 1
        if self.left < 0:
            raise _OverBudget
        if self.used > WALL_AFTER_ATTEMPTS and self.clock() > self.deadline:
            self.wall = True
            raise _OverBudget


def _solver_class(base, n_controlled, n_state, budget):
    """scipy's ``base`` solver, each step attempt charged to ``budget``, with the error estimate over the first
    ``n_controlled`` states only (the others are bookkeeping, layout.QUADRATURES)."""

    class Counted(base):
        def _estimate_error_norm(self, K, h, scale):  # called once per attempt, accepted or rejected
            budget.spend()
            if n_controlled == n_state:
                return super()._estimate_error_norm(K, h, scale)
            return super()._estimate_error_norm(K[:, :n_controlled], h, scale[:n_controlled])

    Counted.__name__ = f"{base.__name__}Counted"
    return Counted


def _first_step(fun, t, y, t_bound, solver, rtol, atol, n_controlled):
    """scipy's initial step from the controlled states (None: scipy's own, where every state is controlled)."""
    if n_controlled == y.size:
        return None
    from scipy.integrate._ivp.common import select_initial_step

    rest = y[n_controlled:]
    f0 = fun(t, y)[:n_controlled]
    order = solver.error_estimator_order
    return select_initial_step(lambda tt, yc: fun(tt, np.concatenate([yc, rest]))[:n_controlled], t,
                               y[:n_controlled], t_bound, np.inf, f0, 1.0, order, rtol, atol)


def _crossing(g, a, b, brentq):
    """Where g (a residual on the step's dense output) changes sign in [a, b]. Where g(a) is 0, the residual starts
    on its boundary (just clamped there after an event): the crossing is the first time it comes back through 0 from
    above, which bisection looks for (as the compiled engine's ``events.locate`` does from a zero end), and ``a``
    itself, to the spacing of floating-point numbers, where it leaves the boundary downwards at once."""
    if g(a) != 0.0:
        return brentq(g, a, b, xtol=4 * EPS, rtol=4 * EPS)
    lo, hi = a, b
    while hi - lo > 4 * EPS * max(abs(hi), 1.0):
        mid = 0.5 * (lo + hi)
        gm = g(mid)
        if gm > 0.0:
            return brentq(g, mid, hi, xtol=4 * EPS, rtol=4 * EPS)
        hi = mid
    return hi


class _Dense:
    """Dense output of a phase: the interpolant of every step, in order."""

    def __init__(self, t0):
        self.ts = [t0]
        self.interpolants = []

    def add(self, t1, interpolant):
        self.ts.append(t1)
        self.interpolants.append(interpolant)

    def _index(self, t):
        return min(max(bisect.bisect_right(self.ts, t) - 1, 0), len(self.interpolants) - 1)

    def __call__(self, t):
        """States (n, len(t)) at the times t; a float gives (n, 1)."""
        if isinstance(t, float):
            return self.interpolants[self._index(t)](t).reshape(-1, 1)
        t = np.atleast_1d(np.asarray(t, dtype=float))
        k = np.clip(np.searchsorted(np.asarray(self.ts), t, side="right") - 1, 0, len(self.interpolants) - 1)
        out = np.empty((self.interpolants[0](self.ts[0]).shape[0], t.size))
        for j in np.unique(k):
            m = k == j
            out[:, m] = self.interpolants[j](t[m])
        return out

    @property
    def steps(self):
        """Step boundaries, in order (piece joints appear once)."""
        return np.asarray(self.ts)


class ScipyEngine(Engine):
    """Integrate a Plan phase by phase with ``scipy.integrate.solve_ivp``.

    The Runge-Kutta pair is the plan's ``method`` (any explicit solve_ivp method).
    """

    name = "scipy"

    def run(self, plan, record=True) -> EngineOutput:
        if plan.method not in METHODS:  # every pair of the registry is scipy's of that name (tests/test_rk45.py)
            raise InputError(f"solver.method: expected one of {', '.join(METHODS)}, got {shown(plan.method, METHODS)}")
        with np.errstate(all="ignore"):  # overflow and NaN end the phase by name (non_finite), not as warnings
            return self._run(plan, record)

    def _run(self, plan, record):
        out = EngineOutput.empty(plan.n_phases, plan.n_state, plan.n_aux)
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
        import scipy.integrate  # here: it costs 0.4 s at start-up, which the compiled engine saves
        from scipy.optimize import brentq, minimize_scalar

        model = _Model(plan, i, t0)
        phases, run = plan.phases, plan.run
        kind, target = int(phases.end_kind[i]), float(phases.end_value[i])
        out.t_start[i] = t0
        y0 = y0.copy()
        f_work, aux_work = np.empty(plan.n_state), np.empty(plan.n_aux)
        # the mode settled at the start (a taut tether that pushes goes slack), the start's verdict (policy)
        verdict, sign, _ = begin_phase(t0, y0, plan.model, model.spec, kind, target, run, f_work, aux_work)
        if verdict != OUTCOME_NOT_RUN:
            self._close(plan, i, t0, y0, y0, verdict, out, None, [], 0, 0, model)
            if samples is not None:
                samples.append((np.array([t0]), y0.reshape(-1, 1).copy(), i))
            return y0, t0, verdict == OUTCOME_COMPLETED
        watch, split, seg = phase_rules(t0, y0, plan.model, model.spec, kind, target, sign, run)
        active = (True, watch.reversal, watch.rest, watch.floor)  # the rules in slot order, whether each is watched
        watch_tension = plan.system == SYSTEM_TETHER
        t_limit = time_limit(t0, kind, target, float(phases.max_duration[i]))
        flags = {"non_finite": False}
        dense = _Dense(t0)
        t, y = t0, y0
        crossings = []
        bounces = n_steps = n_rhs = 0
        budget = _Budget(run.max_steps)
        last_step = 1e-3
        clamp = -1  # the edge just crossed (or touched), or the modes just switched: start at 0 on the next piece
        window_end = -1.0  # end of an unsplit stretch across a node the dynamics pin alpha on (policy.unsplit_end)
        modes = bool(has_modes(plan.model))
        n_seg = plan.model.nodes.shape[0] - 1
        verdict = None
        while verdict is None:  # one solver per smooth piece
            if t >= model.next_knot:
                # a knot of the wind: its next formula from here on, on a new solver (policy.cross_knot); alpha and
                # the tension may jump, a taut tether may go slack
                y = y.copy()
                spec, _ = cross_knot(t, y, plan.model, model.spec, f_work, aux_work)
                model.set_spec(spec)
                bounces = 0
                if window_end < 0 and split:
                    seg = current_segment(t, y, plan.model, model.spec)
                clamp = -1
                continue
            unsplit = window_end >= 0
            pin = seg if (split and not unsplit) else -1
            # the state sits on a polar node that the dynamics push it back onto from both sides: step across
            # it without splitting until the window's end, then resume
            t_stop = min(window_end if unsplit else t_limit, t_limit, model.next_knot)

            def fun(tt, yy, pin=pin):
                dydt = model(tt, yy, pin)[0]
                if not np.all(np.isfinite(dydt)):
                    flags["non_finite"] = True
                return dydt

            def residual(k, tt, yy, pin=pin):
                """Rule, edge or mode slot k at (tt, yy); the edge just crossed (the modes just switched)
                starts at 0 on its new piece."""
                if k == 0:
                    return _end(watch, yy)
                if k == 1:
                    return _reversal(watch, yy)
                if k == 2:
                    return _rest(watch, yy, fun(tt, yy)[Y_THETA_DOT])
                if k == 3:
                    return _floor(watch, yy)
                if k in MODES:
                    g = _mode(k - MODES[0], yy, plan.model, model(tt, yy, pin)[1])
                    return max(g, 0.0) if (clamp == MODES[0] and tt == t_piece) else g
                g = model.edges(tt, yy, pin)[k - R_EDGE]
                return max(g, 0.0) if (k == clamp and tt == t_piece) else g

            def residuals(tt, yy, dydt, aux, pin=pin):
                """Every slot at a step end, from dy/dt and the outputs there (1.0 in the slots not watched)."""
                r = [_end(watch, yy), _reversal(watch, yy) if watch.reversal else 1.0,
                     _rest(watch, yy, dydt[Y_THETA_DOT]) if watch.rest else 1.0,
                     _floor(watch, yy) if watch.floor else 1.0]
                g = list(edges_of(aux[A_ALPHA], model.nodes, pin)) if pin >= 0 else [1.0, 1.0]
                if clamp in (R_EDGE, R_EDGE + 1) and tt == t_piece:
                    g[clamp - R_EDGE] = max(g[clamp - R_EDGE], 0.0)
                m = [_mode(j, yy, plan.model, aux) for j in range(len(MODES))] if modes else [1.0] * len(MODES)
                if clamp == MODES[0] and tt == t_piece:
                    m = [max(v, 0.0) for v in m]
                return r + g + m

            t_piece = t
            n_ctrl = int(controlled_states(y, plan.model, run.n_controlled, run.n_controlled_taut))
            cls = _solver_class(getattr(scipy.integrate, plan.method), n_ctrl, plan.n_state, budget)
            first = _first_step(fun, t, y, t_stop, cls, run.rtol, run.atol, n_ctrl)
            solver = cls(fun, t, y, t_stop, rtol=run.rtol, atol=run.atol, first_step=first)
            f0, aux0 = model(t, y, pin)
            r0 = residuals(t, y, f0, aux0)
            rate0 = model.alpha_rate(t, y, f0, solver.h_abs) if pin >= 0 else 0.0
            tension0 = aux0[A_TENSION]
            while True:
                try:
                    solver.step()
                except _OverBudget:
                    verdict = OUTCOME_STEP_BUDGET
                    if budget.wall:
                        out.message = (f"phase {i}: over the wall-time budget of the scipy engine: "
                                       f"{run.max_steps * WALL_S_PER_STEP:g} s (solver.max_steps x "
                                       f"{WALL_S_PER_STEP:g} s) after {budget.used - 1} step attempts")
                    break
                if solver.status == "failed":
                    verdict = OUTCOME_NON_FINITE if flags["non_finite"] else OUTCOME_SOLVER_FAILED
                    out.message = f"phase {i}: step size fell below the spacing of floating-point numbers"
                    break
                n_steps += 1
                t_old, t1, y1 = solver.t_old, solver.t, solver.y.copy()
                h = t1 - t_old
                last_step = h or last_step
                sol = solver.dense_output()
                f1, aux1 = model(t1, y1, pin)
                r1 = residuals(t1, y1, f1, aux1)
                rate1 = model.alpha_rate(t1, y1, f1, h) if pin >= 0 else 0.0
                hits = []
                for k in range(N_RES):  # what each residual did over the step (policy.classify)
                    event = classify(k, r0[k], r1[k], rate0, rate1, h, active[1], active[2], active[3], pin >= 0,
                                     modes)
                    if event == EV_NONE:
                        continue
                    if event == EV_ON_NODE:
                        r1[k] = 0.0  # the step ends on the node: the next step starts on it
                    elif event == EV_LOCATE:
                        hits.append((_crossing(lambda s, k=k: residual(k, s, sol(s)), t_old, t1, brentq), k))
                    elif event == EV_DIP:
                        m = minimize_scalar(lambda s, k=k: residual(k, s, sol(s)), bounds=(t_old, t1),
                                            method="bounded", options={"xatol": 1e-9 * max(abs(t_old), 1.0)})
                        if m.fun < -EDGE_TOL:
                            hits.append((brentq(lambda s, k=k: residual(k, s, sol(s)), t_old, float(m.x),
                                                xtol=4 * EPS, rtol=4 * EPS), k))
                t_cut, hit = min(hits) if hits else (t1, -1)
                y_cut = sol(t_cut) if hit >= 0 else y1
                if watch_tension:  # sign changes of T, for the time the tether pushes
                    tension1 = aux1[A_TENSION]
                    if (tension0 < 0.0) != (tension1 < 0.0) and tension0 != 0.0 and tension1 != 0.0:
                        tz = brentq(lambda s: model(s, sol(s), pin)[1][A_TENSION], t_old, t1, xtol=4 * EPS,
                                    rtol=4 * EPS)
                        if tz <= t_cut:
                            crossings.append(tz)
                    tension0 = tension1
                dense.add(t_cut, sol)
                if 0 <= hit < R_EDGE:
                    verdict = hit_outcome(hit, watch.end_kind)
                    t, y = t_cut, y_cut
                    break
                if hit >= R_EDGE:
                    # a rule that fired with the edge or the mode event fires first: once past it the next piece
                    # would start beyond the rule's crossing and never see it
                    tie = _tie(watch, r0[0], _end(watch, y_cut), r0[1], _reversal(watch, y_cut), r0[3],
                               _floor(watch, y_cut))
                    t, y = t_cut, y_cut.copy()
                    if tie != OUTCOME_NOT_RUN:
                        verdict = tie
                        break
                if hit_outcome(hit, watch.end_kind) != OUTCOME_NOT_RUN:  # a mode event that ends the run (the ground)
                    verdict = hit_outcome(hit, watch.end_kind)
                    break
                if hit >= R_MODE:
                    # a mode event (the tether going slack or snapping taut): reset the state and restart there
                    seg, _ = apply_mode(hit - R_MODE, t, y, plan.model, model.spec, split, f_work, aux_work)
                    bounces = 0
                    clamp = MODES[0]
                    break
                if hit >= R_EDGE:
                    edge = hit - R_EDGE
                    # zero-length pieces in a row: the dynamics push alpha back onto the node from both sides
                    bounces = bounces + 1 if is_bounce(t - t_piece, t) else 0
                    if bounces >= 2:
                        clamp = -1
                        window_end = unsplit_end(t, t_limit, last_step)
                    else:  # alpha moves on into the next segment, or touched the node and moves back
                        seg, clamp = after_edge(edge, seg, n_seg, model.alpha_rate(t, y, fun(t, y), h))
                    break
                t, y = t1, y1
                r0, rate0 = r1, rate1
                if unsplit and t >= window_end and t < t_limit:  # the unsplit stretch is over: resume splitting
                    window_end = -1.0
                    bounces = 0
                    clamp = -1
                    seg = current_segment(t, y, plan.model, model.spec) if split else -1
                    break
                if t >= t_stop:
                    if t >= t_limit:
                        verdict = limit_outcome(kind, target, float(phases.max_duration[i]))
                    break  # (on a knot of the wind, the loop's head moves on to its next row)
            n_rhs += solver.nfev
        y1 = y.copy()
        if not np.all(np.isfinite(y1)):
            verdict = OUTCOME_NON_FINITE
        t1 = float(t)
        if len(dense.interpolants) == 0:
            self._close(plan, i, t0, y0, y1, verdict, out, None, [], n_steps, n_rhs, model, t1)
            if samples is not None:
                samples.append((np.array([t0]), y0.reshape(-1, 1).copy(), i))
            return y1, t1, verdict == OUTCOME_COMPLETED
        self._close(plan, i, t0, y0, y1, verdict, out, dense, crossings, n_steps, n_rhs, model, t1)
        if samples is not None:
            samples.append(self._record(plan, dense, y0, y1, i))
        return y1, t1, verdict == OUTCOME_COMPLETED

    # -- bookkeeping -----------------------------------------------------------
    @staticmethod
    def _close(plan, i, t0, y0, y1, verdict, out, dense, crossings, n_steps, n_rhs, model, t1=None):
        from scipy.optimize import minimize_scalar

        out.outcome[i] = verdict
        t1 = t0 if t1 is None else t1
        out.t_end[i] = t1
        out.y_end[i] = y1
        out.energy[i] = y1[Y_ENERGY] - y0[Y_ENERGY]
        out.n_steps[i] = n_steps
        out.n_rhs[i] = n_rhs
        if dense is None:
            out.energy_thesis[i] = 0.0
            a0 = model.at(t0, y0)[1]
            out.tension_min[i] = out.tension_max[i] = a0[A_TENSION]
            out.alpha_max[i] = abs(a0[A_ALPHA])
            out.aux_max[i] = a0
            return

        def aux(t, y=None):
            return model.at(t, dense(t)[:, 0] if y is None else y)[1]
        grid = thesis_grid(t0, t1, plan.run.thesis_t_final, plan.run.thesis_samples)
        ys = dense(grid)
        ys[:, 0], ys[:, -1] = y0, y1
        power = np.array([aux(grid[k], ys[:, k])[A_POWER] for k in range(grid.size)])
        out.energy_thesis[i] = trapezoid(grid, power)
        # tension extremes: step ends, tension_points samples per step and a probe a hair inside each end; an
        # extremum is inside the step where a sample beats its neighbours or a probe beats its end and the
        # sample next to it, and is found there by a bounded scalar search on the dense output (as the compiled
        # engine's measures.tension_range does, which at tight tolerances leaves the samples out of a step on one
        # smooth piece where the probes show the tension moving one way at both ends; this reference samples every
        # step)
        steps = dense.steps
        n = plan.run.tension_points
        frac = np.linspace(0.0, 1.0, n + 2)
        tt = (steps[:-1, None] + np.diff(steps)[:, None] * frac[None, :])
        tension = np.array([[aux(x)[A_TENSION] for x in row] for row in tt])
        tension[0, 0], tension[-1, -1] = aux(t0, y0)[A_TENSION], aux(t1, y1)[A_TENSION]
        ext = [float(tension.min()), float(tension.max())]

        def search(sign, a, b):
            r = minimize_scalar(lambda x: -sign * aux(x)[A_TENSION], bounds=(a, b), method="bounded",
                                options={"xatol": 1e-9 * max(abs(t0), 1.0)})
            ext.append(-sign * r.fun)
        # a phase cut by its budget has taken tens of thousands of steps: a search per step would cost more than
        # they did, so its extremes are the sampled ones (no preset's phase ends so)
        for k, row in enumerate(tension if (verdict != OUTCOME_STEP_BUDGET and n > 0) else ()):
            delta = 1e-6 * (tt[k, -1] - tt[k, 0])
            # the phase's pieces are one smooth integration here (a step never spans an event): the start's probe
            # is that of the step itself
            probes = (aux(tt[k, 0] + delta)[A_TENSION], aux(tt[k, -1] - delta)[A_TENSION])
            for sign in (1.0, -1.0):
                for q in range(1, n + 1):
                    if sign * row[q] > sign * row[q - 1] and sign * row[q] > sign * row[q + 1]:
                        search(sign, tt[k, q - 1], tt[k, q + 1])
                if sign * probes[0] > sign * row[0] and sign * probes[0] > sign * row[1]:
                    search(sign, tt[k, 0], tt[k, 1])
                if sign * probes[1] > sign * row[-1] and sign * probes[1] > sign * row[-2]:
                    search(sign, tt[k, -2], tt[k, -1])
        out.tension_min[i] = float(np.min(ext))
        out.tension_max[i] = float(np.max(ext))
        at_steps = np.array([aux(s) for s in steps] + [aux(t0, y0), aux(t1, y1)])
        out.alpha_max[i] = float(np.max(np.abs(at_steps[:-2, A_ALPHA])))
        out.aux_max[i] = at_steps.max(axis=0)
        # time with T < 0: intervals between located zero crossings, signed at their midpoints
        marks = np.concatenate([[t0], np.sort(np.asarray(crossings, dtype=float)), [t1]])
        neg = 0.0
        for a, b in zip(marks[:-1], marks[1:]):
            if b > a and aux(0.5 * (a + b))[A_TENSION] < 0.0:
                neg += b - a
        out.negative_tension_s[i] = neg

    @staticmethod
    def _record(plan, dense, y0, y1, i):
        steps = dense.steps
        k = max(int(plan.run.dense_points), 0)
        frac = np.arange(1, k + 2) / (k + 1)
        inner = (steps[:-1, None] + np.diff(steps)[:, None] * frac[None, :]).ravel()
        tt = np.concatenate([[steps[0]], inner])
        yy = dense(tt)
        yy[:, 0], yy[:, -1] = y0, y1
        return tt, yy, i
