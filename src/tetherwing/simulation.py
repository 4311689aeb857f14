"""The one orchestrator: run a schedule on an engine and return a Result."""

from __future__ import annotations

import dataclasses
import math
import os
from collections.abc import Iterable, Mapping

import numpy as np

from .components import EFFECTS
from .control.tracking import tracking_error
from .engines import SolverOptions, build_plan, get_engine
from .engines.signals import aux_at_samples
from .errors import InputError, shown
from .physics.layout import (A_ALPHA, A_BETA, A_LIMIT_DEMAND, A_POWER, A_REEL_SPEED, A_SPEED, A_TENSION, AUX_NAMES,
                             LAW_ALPHA, OUTCOME_COMPLETED, OUTCOME_NOT_RUN, OUTCOMES, S_BETA, S_ELECTRICAL, S_LIMIT_TIME,
                             S_LINE_LOSS, S_REEL_SPEED, S_SLACK_TIME, S_SNAP_LOSS, S_SNAPS, S_WINCH_LOSS,
                             STATE_NAMES, SYSTEM_TETHER, Y_ENERGY, Y_LENGTH, Y_THETA, Y_THETA_DOT)
from .results import METRICS, Failure, PhaseRecords, Result, SegmentRecord, TensionSummary, UpperBound
from .sampling import DENSE_POINTS, check_dt, resample


def simulate(system, schedule, initial, *, engine=None, metric="accurate", solver=None, record=True, name="",
             sample_dt=None):
    """Run ``schedule`` on ``system`` from ``initial``.

    Parameters
    ----------
    system : RigidBoom or TetheredWing
    schedule : Schedule
    initial : InitialState
    engine : str, Engine subclass or instance, optional
        Registry name of the engine (``compiled``, ``scipy``; see ``tetherwing.engines.ENGINES``),
        or an engine of your own (``tetherwing.engines.Engine``); default ``compiled``.
    metric : {'accurate', 'thesis'}
        Metric of the headline ``average_power_W``; both are always computed.
    solver : SolverOptions
    record : bool
        Keep the time series (needed for plots, CSV and ``to_pandas``).
    sample_dt : float, optional
        Sample the time series at ``t0 + k sample_dt`` [s] instead of the solver's own instants (implies
        ``record``): the engine's dense output, evaluated exactly (``tetherwing.sampling``); the
        integration and every number of the result are the same.

    Returns
    -------
    Result
    """
    sample_dt = _checked_options(metric, sample_dt)
    return _simulate_many([(system, schedule, initial, solver or SolverOptions(), name)], engine=engine, metric=metric,
                          record=record, sample_dt=sample_dt)[0]


def _checked_options(metric, sample_dt):
    """``sample_dt`` checked (``sampling.check_dt``; None stays None), after ``metric``: one line for either."""
    if metric not in METRICS:
        raise InputError(f"metric: must be one of {', '.join(METRICS)}, got {shown(metric, METRICS)}")
    return None if sample_dt is None else check_dt(sample_dt, "sample_dt")


def _simulate_many(runs, *, engine, metric, record, sample_dt):
    """``simulate`` of each of ``runs`` [(system, schedule, initial, solver, name)] (``metric`` and ``sample_dt``
    checked: ``_checked_options``), in stages: every plan is built, then the engine runs them one after another,
    then every result is assembled. Each stage's Python stays warm in the processor's caches, where run by run each
    stage would find them filled by the compiled run before it; the runs are independent (an engine keeps no state
    between runs), so the results are those of one run each."""
    if sample_dt is not None:
        record = True  # the inner samples do not change the steps: the dense output is set up for every step
        runs = [(*r[:3], dataclasses.replace(r[3], dense_points=DENSE_POINTS), r[4]) for r in runs]
    eng = get_engine(engine)
    plans = [build_plan(system, schedule, initial, solver) for system, schedule, initial, solver, _ in runs]
    outs = [eng.run(plan, record=record) for plan in plans]
    return [assemble(system, schedule, plan, out, engine=eng.name, metric=metric, name=name, record=record,
                     sample_dt=sample_dt)
            for (system, schedule, _, _, name), plan, out in zip(runs, plans, outs)]


def run_scenario(scenario, *, engine=None, metric="accurate", record=True, sample_dt=None):
    """Run a scenario: simulate it with its solver options and return the Result (``tw.run`` is this function).

    Parameters
    ----------
    scenario : Scenario, str, os.PathLike or mapping
        A Scenario, a preset name (``"rrs"``), the path of a scenario file, or a mapping of sections
        as a file holds them (``tetherwing.as_scenario``).
    engine : str or Engine, optional
        ``"compiled"`` or ``"scipy"`` (or an Engine of your own); by default the scenario's ``solver.engine``.
    metric : {'accurate', 'thesis'}
        Metric of the headline ``average_power_W``: the exact energy integral, or Appendix A's
        trapezoidal rule; both are always computed.
    record : bool
        Keep the time series (needed for ``to_pandas``, ``plot`` and the CSV); False is faster.
    sample_dt : float, optional
        Sample the time series every ``sample_dt`` [s] from the integrator's dense output instead of at
        its own steps (``simulate``).

    Returns
    -------
    Result
        The verdict (``completed``, ``failure``), the average power by each metric, the phases, sets or
        cycles, the tension and the Loyd ratio; ``result.scenario`` is the scenario run.

    Notes
    -----
    A wind series shorter than the run is never held at its last value without a word: a turbulent
    series, periodic by construction, is repeated end to end as often as the run needs (the run is
    made again on the longer series, which is the same up to the first one's end) and the result's
    ``wind`` says so; a series from a file or a table is held at its last value, and ``wind`` says
    from when.

    Examples
    --------
    >>> import tetherwing as tw
    >>> res = tw.run("half-cycle", record=False)
    >>> res.completed, round(res.average_power_W, 3)
    (True, 4.317)
    >>> tw.run(tw.load_preset("rrs").with_updates({"beta1_deg": 60}), record=False).completed
    True
    """
    return run_many([scenario], engine=engine, metric=metric, record=record, sample_dt=sample_dt)[0]


def run_many(scenarios, *, engine=None, metric="accurate", record=False, sample_dt=None):
    """``run_scenario`` of each scenario, run as a batch: the results are the same, each stage of the runs (plans,
    compiled runs, results) done for all of them in turn (``_simulate_many``). Every many-run command (``sweep``,
    ``optimize``, ``power_curve``, ``robustness``) runs its chunks of points this way.

    Parameters
    ----------
    scenarios : sequence of Scenario, str, os.PathLike or mapping
    engine, metric, record, sample_dt
        As for ``run_scenario`` (``record`` False by default here: a batch is for numbers).

    Returns
    -------
    list of Result
        In the order of ``scenarios``.

    Examples
    --------
    >>> import tetherwing as tw
    >>> a, b = tw.run_many(["half-cycle", tw.load_preset("half-cycle").with_updates({"beta1_deg": 5})])
    >>> round(a.average_power_W, 3), round(b.average_power_W, 3)
    (4.317, 4.293)
    """
    from .scenario import as_scenario
    from .scenario.build import build, turbulence_period
    from .scenario.wind_models import MAX_TILED_SAMPLES

    if isinstance(scenarios, (str, bytes, os.PathLike, Mapping)) or not isinstance(scenarios, Iterable):
        raise InputError(f"run_many: expected a sequence of scenarios (a list), got a {type(scenarios).__name__}; "
                         "for one scenario, tw.run")
    scenarios = [as_scenario(s) for s in scenarios]
    sample_dt = _checked_options(metric, sample_dt)  # before any work, in simulate's order, for an empty list too
    given = None if engine is None else get_engine(engine)
    builts = [s.build() for s in scenarios]

    def run(indices):
        """The results of the scenarios ``indices``: one stage for the engine given, else one per engine the
        scenarios name (their ``solver.engine``, a registry name)."""
        if given is not None:
            groups = {None: list(indices)}
        else:
            groups = {}
            for k in indices:
                groups.setdefault(builts[k].engine, []).append(k)
        done = {}
        for name, part in groups.items():
            runs = [(builts[k].system, builts[k].schedule, builts[k].initial, builts[k].solver, scenarios[k].name)
                    for k in part]
            done.update(zip(part, _simulate_many(runs, engine=given if name is None else name, metric=metric,
                                                 record=record, sample_dt=sample_dt)))
        return [done[k] for k in indices]

    indices = list(range(len(scenarios)))
    results = run(indices)
    # a turbulent series, periodic by construction, is repeated end to end as often as the run needs: the run is
    # made again on the longer series (the same up to the first one's end), doubling, until it suffices or the cap
    periods = {k: period for k in indices if (period := turbulence_period(scenarios[k])) is not None}
    repeats = dict.fromkeys(periods, 1)
    todo = list(periods)
    while todo:
        again = []
        for k in todo:
            duration, samples = periods[k]
            cap = max(1, MAX_TILED_SAMPLES // max(samples, 1))
            t_end = results[k].phases.column("t_end_s")[-1] if results[k].phases else 0.0
            need = math.ceil(t_end / duration * (1 - 1e-12))
            if repeats[k] < cap and need > repeats[k]:
                repeats[k] = min(max(need, 2 * repeats[k]), cap)  # doubling: a run that goes on further needs few
                builts[k] = build(scenarios[k], wind_repeats=repeats[k])
                again.append(k)
        for k, result in zip(again, run(again) if again else ()):
            results[k] = result
        todo = again
    for k, result in enumerate(results):
        _note_held_wind(result, builts[k].system.wind, scenarios[k])
        result.scenario = scenarios[k]
    return results


def _note_held_wind(result, wind, scenario):
    """Say in ``result.wind`` where the run went past the end of its wind series (held at its last value)."""
    history = wind.history
    times = getattr(history, "t_s", None)
    if times is None or not result.phases or getattr(history, "label", "") in ("steps",):
        return
    end, t_end = float(times[-1]), float(result.phases.column("t_end_s")[-1])
    if t_end > end * (1 + 1e-12) + 1e-12:
        result.wind += (f"; held at its last value from {end:g} s to the run's end at {t_end:.6g} s"
                        + (" (the repeats it would take exceed the samples a series may hold)"
                           if scenario.data["wind"]["model"] == "turbulence" else ""))


def assemble(system, schedule, plan, out, *, engine, metric, name="", record=True, sample_dt=None):
    """Turn an engine's per-phase arrays into a Result."""
    codes = out.outcome[:len(schedule.phases)].tolist()  # an engine of one's own might give more
    run = next((i for i, c in enumerate(codes) if c == OUTCOME_NOT_RUN), len(codes))
    ended = next((i for i, c in enumerate(codes[:run]) if c != OUTCOME_COMPLETED), None)
    n = run if ended is None else ended + 1  # the phases run: up to the first that did not complete
    phases = _phase_records(schedule.phases[:n], codes, _columns(out, plan), system.kind)
    failure = None if ended is None else _failure(ended, schedule.phases[ended], codes[ended], out, plan)
    segments = []
    col = phases.column
    outcome, t_start, t_end = col("outcome"), col("t_start_s"), col("t_end_s")
    energy, energy_thesis, electrical = col("energy_J"), col("energy_thesis_J"), col("electrical_energy_J")
    for seg in schedule.segments:
        if seg.first >= n:
            break
        done = seg.last < n and all(o == "completed" for o in outcome[seg.first:seg.last + 1])
        part = slice(seg.first, seg.last + 1)
        t0, t1 = t_start[seg.first], t_end[part][-1]
        e = float(sum(energy[part]))
        e_th = float(sum(energy_thesis[part]))
        e_el = float(sum(electrical[part]))
        dur = t1 - t0
        ok = done and dur > 0
        drum = _drum_energy(system, plan, out, seg.first), _drum_energy(system, plan, out, seg.last + 1)
        segments.append(SegmentRecord(seg.kind, seg.index, done, t0, t1, dur, e, e_th, e / dur if ok else None,
                                      e_th / dur if ok else None, e_el, e_el / dur if ok else None, *drum))
    alpha, c_l, c_d = system.wing.loyd_point()
    t_run = t_end[-1] if n else 0.0
    loyd_wind = _loyd_wind(system, plan, out, n, t_run)
    tension = None
    if system.kind == SYSTEM_TETHER:  # the boom's phases carry no tension
        lows = [v for v in col("tension_min_N") if math.isfinite(v)]
        highs = [v for v in col("tension_max_N") if math.isfinite(v)]
        if lows:
            tmin, tmax = float(min(lows)), float(max(highs))
            neg = float(sum(col("negative_tension_s")))
            tension = TensionSummary(tmin, tmax, neg, tmin if tmin < 0 else None)
    solver = {"engine": engine, "method": plan.method, "rtol": plan.run.rtol, "atol": plan.run.atol,
              "steps": int(out.n_steps.sum()), "rhs_evaluations": int(out.n_rhs.sum()),
              "thesis_samples": plan.run.thesis_samples, "thesis_t_final_s": plan.run.thesis_t_final}
    bound = _upper_bound(system, plan, out, len(phases), loyd_wind)
    result = Result(
        name=name, system=system.label, schedule=schedule.name, engine=engine, metric=metric,
        completed=failure is None and len(phases) == len(schedule.phases), failure=failure,
        phases=phases, segments=segments, loyd_limit_W=float(system.loyd_limit_W(loyd_wind)),
        loyd_alpha_deg=math.degrees(alpha), loyd_lift_coefficient=float(c_l), loyd_drag_coefficient=float(c_d),
        tension=tension, solver=solver, effects=effects_of(system), loyd_wind_m_s=float(loyd_wind),
        wind=system.wind.describe(), upper_bound=bound,
    )
    if record and out.samples_t is not None:
        if sample_dt is not None:
            out = resample(out, sample_dt, plan.run.dense_points)
        result.timeseries = timeseries(plan, out, schedule)
        result.sample_dt_s = sample_dt
        targets = {i: float(plan.phases.law_params[i][0]) for i in range(len(phases))
                   if int(plan.phases.law[i]) == LAW_ALPHA}
        if targets:
            ts = result.timeseries
            # behind an actuator beta is a state, continuous at the switches: the floor of the error there
            result.alpha_tracking = tracking_error(ts["t_s"], ts["phase"], np.radians(ts["alpha_deg"]), targets,
                                                   continuous_beta=bool(plan.model.slots[S_BETA] >= 0))
    return result


def _state_at(plan, out, i):
    """The state at the start of phase i (the end of phase i - 1; ``plan.y0`` for the first)."""
    return plan.y0 if i == 0 else out.y_end[i - 1]


def _drum_energy(system, plan, out, i):
    """The drum's kinetic energy 1/2 M l'^2 [J] at the start of phase i (the end of the last one for i = n), where
    the reel speed follows the drum's dynamics; None otherwise (or where phase i - 1 did not end)."""
    k = int(plan.model.slots[S_REEL_SPEED])
    if k < 0 or i > plan.n_phases or (i > 0 and not np.isfinite(out.t_end[i - 1])):
        return None
    return 0.5 * system.winch.drum_mass_kg * float(_state_at(plan, out, i)[k]) ** 2


def _loyd_wind(system, plan, out, n_run, t_run):
    """The wind speed Loyd's limit is taken at [m s⁻¹]: the mean over the run of the wind the wing met, from the effect
    that changes it (``Effect.run_wind_m_s``: shear, at the wing's height), else the free stream's time average (V_inf
    itself for a steady wind)."""
    if n_run > 0 and t_run > 0.0:
        given = {e.name: e.run_wind_m_s(obj, plan.model.slots, plan.y0, out.y_end[n_run - 1], t_run)
                 for e in EFFECTS if (obj := system.effects.get(e.name)) is not None}
        given = {name: v for name, v in given.items() if v is not None}
        if len(given) > 1:  # a model error, not an input's: two effects cannot each say what the wing met
            raise RuntimeError(f"Loyd's wind given by more than one effect: {', '.join(sorted(given))}")
        if given:
            return next(iter(given.values()))
    return system.wind.mean_speed(0.0, t_run)


def _upper_bound(system, plan, out, n_run, wind_speed):
    """``UpperBound`` of a tethered wing with an effect beyond the thesis, at the run's mean tether length (the time
    average of l by the trapezoidal rule over the phases' ends: exact where the reel speed is constant within a
    phase); None for the thesis's model and the boom."""
    if system.kind != SYSTEM_TETHER or system.neutral or n_run == 0:
        return None
    area = length_time = 0.0
    for i in range(n_run):
        dt = float(out.t_end[i] - out.t_start[i])
        area += 0.5 * (float(_state_at(plan, out, i)[Y_LENGTH]) + float(out.y_end[i][Y_LENGTH])) * dt
        length_time += dt
    mean_length = area / length_time if length_time > 0 else float(plan.y0[Y_LENGTH])
    alpha, c_l, c_d, power = system.upper_bound(wind_speed, mean_length)
    winch = system.winch
    efficiency = winch.generator_efficiency if not winch.neutral else 1.0
    return UpperBound(mean_length, float(wind_speed), math.degrees(alpha), float(c_l), float(c_d), power,
                      efficiency * power)


def effects_of(system):
    """Which effects beyond the thesis this system has on (for reports): each registered effect's entries
    (``components.EFFECTS``; a neutral one for an effect the system does not have), and a varying wind."""
    out = {}
    for e in EFFECTS:
        out.update(e.report(system.component(e)))
    out["varying_wind"] = not system.wind.steady
    return out


_CHANGES = {"electrical": S_ELECTRICAL, "winch_loss": S_WINCH_LOSS, "slack": S_SLACK_TIME, "snaps": S_SNAPS,
            "snap_loss": S_SNAP_LOSS, "limit": S_LIMIT_TIME, "line_loss": S_LINE_LOSS}


def _columns(out, plan):
    """The engine's per-phase arrays as Python lists, read once for every phase record (a numpy scalar read per
    field and phase was most of a sweep point's assembly): the same floats, converted once. ``changes``: each
    optional state's change over each phase (``_CHANGES``; zeros where the model does not have it, and the
    mechanical energy for the electrical one: without a winch the two are one)."""
    n = out.outcome.shape[0]
    y_end = out.y_end.tolist()
    energy = out.energy.tolist()
    changes = {}
    for name, slot in _CHANGES.items():
        k = int(plan.model.slots[slot])
        if k < 0:
            changes[name] = energy if slot == S_ELECTRICAL else [0.0] * n
            continue
        starts = [float(plan.y0[k])] + [row[k] for row in y_end[:-1]]
        changes[name] = [row[k] - a for row, a in zip(y_end, starts)]
    demand = out.aux_max[:, A_LIMIT_DEMAND].tolist() if out.aux_max is not None else [0.0] * n
    return {"t_start": out.t_start.tolist(), "t_end": out.t_end.tolist(), "energy": energy,
            "energy_thesis": out.energy_thesis.tolist(), "tension_min": out.tension_min.tolist(),
            "tension_max": out.tension_max.tolist(), "negative_s": out.negative_tension_s.tolist(),
            "alpha_max": out.alpha_max.tolist(), "steps": out.n_steps.tolist(), "rhs": out.n_rhs.tolist(),
            "y_end": y_end, "changes": changes, "demand": demand}


def _phase_records(phases, codes, cols, system_kind):
    """The phases run as a ``PhaseRecords``: every PhaseRecord field as a column, made in one pass per field over the
    engine's columns (``_columns``); a sweep point reads a few columns and makes no record. A law's or an end
    condition's description is made once however many phases share it."""
    n = len(phases)
    tether = system_kind == SYSTEM_TETHER
    ch = cols["changes"]
    t0, t1 = cols["t_start"][:n], cols["t_end"][:n]
    y_end = cols["y_end"][:n]
    none = [None] * n

    def described(what):
        objs = [getattr(ph, what) for ph in phases]
        said = {id(o): o for o in objs}
        said = {k: o.describe() for k, o in said.items()}
        return [said[id(o)] for o in objs]

    # the columns a sweep's row, an optimiser's score and the segments read are made here; the others where read
    return PhaseRecords({
        "index": lambda: list(range(n)), "name": lambda: [ph.name for ph in phases],
        "cycle": lambda: [ph.cycle for ph in phases], "set": lambda: [ph.set for ph in phases],
        "bridle": lambda: described("bridle"),
        "beta_deg": lambda: [None if b is None else math.degrees(b) for b in (ph.bridle.fixed_beta_rad for ph in phases)],
        "reel_speed_m_s": lambda: [float(ph.reel_speed_m_s) for ph in phases],
        "end_condition": lambda: described("end"),
        "outcome": [OUTCOMES[c][0] for c in codes[:n]],
        "t_start_s": t0, "t_end_s": t1, "duration_s": [b - a for a, b in zip(t0, t1)],
        "energy_J": cols["energy"][:n], "energy_thesis_J": cols["energy_thesis"][:n],
        "tension_min_N": cols["tension_min"][:n] if tether else none,
        "tension_max_N": cols["tension_max"][:n] if tether else none,
        "negative_tension_s": cols["negative_s"][:n],
        "alpha_max_deg": lambda: [math.degrees(a) for a in cols["alpha_max"][:n]],
        "theta_end_deg": lambda: [math.degrees(y[Y_THETA]) for y in y_end],
        "theta_dot_end_rad_s": lambda: [y[Y_THETA_DOT] for y in y_end],
        "length_end_m": lambda: [y[Y_LENGTH] for y in y_end],
        "steps": lambda: [int(v) for v in cols["steps"][:n]],
        "rhs_evaluations": lambda: [int(v) for v in cols["rhs"][:n]],
        "electrical_energy_J": ch["electrical"][:n], "winch_loss_J": ch["winch_loss"][:n],
        "slack_s": ch["slack"][:n], "snaps": [int(round(v)) for v in ch["snaps"][:n]],
        "snap_loss_J": ch["snap_loss"][:n], "winch_limit_s": ch["limit"][:n],
        "winch_demand_max": lambda: [d if math.isfinite(d) else 0.0 for d in cols["demand"][:n]],
        "line_loss_J": ch["line_loss"][:n],
    })


def _failure(i, ph, code, out, plan):
    _, reason, stall = OUTCOMES[code]
    y = out.y_end[i]
    t = float(out.t_end[i])
    tags = [f"set {ph.set}"] if ph.set else []
    tags += [f"cycle {ph.cycle}"] if ph.cycle else []
    tags.append(f"index {i}")
    where = f"'{ph.name}' ({', '.join(tags)})"
    goal = ph.end.describe()
    messages = {
        "time_limit": f"{where} did not reach {goal} within {ph.max_duration_s:g} s",
        "stalled": (f"{where} stalled: theta' reversed against the stroke before {goal}" if stall == "reversed" else
                    f"{where} stalled: the wing came to rest (|theta'| < {plan.run.rest_theta_dot:g} rad/s and "
                    f"|theta''| < {plan.run.rest_theta_ddot:g} rad/s^2) before {goal}"),
        "tether_length": f"{where}: the tether shortened to {plan.min_length:g} m (length <= 0 in the limit) "
                         f"before {goal}",
        "non_finite": f"{where}: the state became non-finite before {goal}",
        "unknown_law": f"{where}: its bridle law (code {plan.phases.law[i]}) has no compiled function "
                       "(physics.laws.bridle_command)",
        "solver_failed": f"{where}: the integrator failed before {goal}: {out.message}",
        "unreachable": f"{where}: {goal} cannot be reached from l = {y[Y_LENGTH]:.6g} m at "
                       f"l' = {ph.reel_speed_m_s:g} m/s",
        "step_budget": (f"{where} did not reach {goal} within the scipy engine's wall-time budget of "
                        f"{out.message.partition('scipy engine: ')[2]}"
                        if "wall-time budget" in (out.message or "") else
                        f"{where}: {plan.run.max_steps} integration steps did not reach {goal} (solver.max_steps)"),
    }
    # the effects' mode events that end the run (the ground): each failure's message from its declaration
    ending = next((end for e in EFFECTS for end in e.endings if end.name == reason), None)
    message = f"{where}: {ending.message.format(goal=goal)}" if ending else messages[reason]
    return Failure(phase_index=i, phase_name=ph.name, reason=reason, message=message, t_s=t,
                   theta_deg=math.degrees(y[Y_THETA]), theta_dot_rad_s=float(y[Y_THETA_DOT]),
                   length_m=float(y[Y_LENGTH]), stall=stall, cycle=ph.cycle, set=ph.set)


def timeseries(plan, out, schedule=None):
    """Named signals at the recorded samples: the state, and the right-hand side's auxiliary outputs there."""
    t = np.ascontiguousarray(out.samples_t, dtype=float)
    y = np.ascontiguousarray(out.samples_y, dtype=float)
    ph = out.samples_phase.astype(np.int64)
    aux = aux_at_samples(plan.model, plan.phases, t, y, ph, plan.n_aux)
    series = {
        "t_s": t,
        "phase": ph,
        "theta_rad": y[:, Y_THETA],
        "theta_deg": np.degrees(y[:, Y_THETA]),
        "theta_dot_rad_s": y[:, Y_THETA_DOT],
        "length_m": y[:, Y_LENGTH],
        "reel_speed_m_s": aux[:, A_REEL_SPEED],
        "beta_deg": np.degrees(aux[:, A_BETA]),
        "alpha_deg": np.degrees(aux[:, A_ALPHA]),
        "apparent_wind_m_s": aux[:, A_SPEED],
        "tension_N": aux[:, A_TENSION],
        "power_W": aux[:, A_POWER],
        "energy_J": y[:, Y_ENERGY],
    }
    # the other outputs and the optional states, under their own names (angles also in degrees)
    for k, name in enumerate(AUX_NAMES):
        if k not in (A_REEL_SPEED, A_BETA, A_ALPHA, A_SPEED, A_TENSION, A_POWER):
            series[name] = aux[:, k]
    for k, name in enumerate(plan.state_names[len(STATE_NAMES):], start=len(STATE_NAMES)):
        series[name] = y[:, k]
    if "slack" in series:  # while taut the wing is at the tether's end: r = l, r' = l' (the states are the slack's)
        taut = series["slack"] < 0.5
        series["radius_m"] = np.where(taut, series["length_m"], series["radius_m"])
        series["radius_rate_m_s"] = np.where(taut, series["reel_speed_m_s"], series["radius_rate_m_s"])
    series.update(_derived(series, ph, schedule))
    return series


def _derived(series, ph, schedule):
    """Set and cycle numbers (0 where a phase belongs to none, as the boom's lead-in), where the wing is and the
    apparent wind as a vector. Its direction is theta - beta + alpha: alpha = beta - gamma, and gamma = theta - psi
    (physics.aerodynamics.inflow_angle: the sign of (v_a x u_r).k), psi the direction of v_a; drag points along
    it, lift along k x it."""
    out = {}
    if schedule is not None:
        out["set"] = np.array([schedule.phases[i].set or 0 for i in range(len(schedule.phases))],
                              dtype=np.int64)[ph] if ph.size else np.zeros(0, dtype=np.int64)
        out["cycle"] = np.array([schedule.phases[i].cycle or 0 for i in range(len(schedule.phases))],
                                dtype=np.int64)[ph] if ph.size else np.zeros(0, dtype=np.int64)
    theta = series["theta_rad"]
    r = series.get("radius_m", series["length_m"])  # the wing's distance (the tether length while taut)
    out["x_m"] = r * np.cos(theta)
    out["y_m"] = r * np.sin(theta)
    wind = theta + np.radians(series["alpha_deg"] - series["beta_deg"])
    out["apparent_wind_x_m_s"] = series["apparent_wind_m_s"] * np.cos(wind)
    out["apparent_wind_y_m_s"] = series["apparent_wind_m_s"] * np.sin(wind)
    return out
