"""The multi-start solve: the scenario's simulated cycle as the first guess, IPOPT from several starts, the best kept.

IPOPT stops at local optima on this problem, so one answer from one start says little. The starts are:

1. the guess: the scenario's own schedule simulated (``guess.cycle_of_result``), or a previous solution
   (``--init FILE``), at its own period (or ``--period-guess``);
2. for the full period, the half-period problem's optimum (as many intervals) unfolded by the mirror symmetry;
   where T_min bounds the tension: a continuation in T_min, which solves the problem with the tension free
   from the guess and then raises T_min step by step (``CONTINUATION_STEPS``, geometrically closer to the
   target) from that optimum's least tension up to T_min, each step from the last one's solution;
3. the guess stretched to other periods (``guess.PERIOD_FACTORS``), then the guess with seeded smooth
   perturbations of its controls.

The best converged start is the result; the spread of the converged starts' powers and each start's IPOPT
status, iterations and time are reported. A start that does not converge is a named verdict
(``verdicts``), never an exception.
"""

from __future__ import annotations

import math
import threading
import time
from dataclasses import dataclass, field, replace
from typing import List, Optional

import numpy as np

from ..errors import InputError
from .bounds import resolve
from .guess import Start, cycle_of_result, cycle_of_solution, guess_grid, variants
from .parameters import physics_of
from .polars import SmoothPolar, mirror_symmetric
from .settings import OcpSettings, check
from .verdicts import CONVERGED, overall, verdict_of_status

CONTINUATION_STEPS = 12      # T_min steps of the continuation start
CONTINUATION_CLOSEST = 0.005  # its next-to-last step is this fraction of the first gap below T_min


@dataclass
class StartRecord:
    """One start: how it was made, IPOPT's status and verdict, its cost and its optimum."""

    label: str
    status: str
    verdict: str
    iterations: int
    seconds: float
    average_power_W: Optional[float]
    period_s: Optional[float]
    max_violation: Optional[float]
    message: str = ""
    solves: int = 1
    w: Optional[np.ndarray] = field(default=None, repr=False)

    @property
    def converged(self):
        return self.verdict in CONVERGED

    def to_dict(self):
        return {k: v for k, v in self.__dict__.items() if k != "w"}


@dataclass
class Problem:
    """Everything built for one scenario and settings, before any start is solved."""

    scenario: object
    built: object
    settings: OcpSettings
    phys: object
    bounds: object
    polar: SmoothPolar
    deviation: object
    thesis: object
    cycle: object
    init_cycle: object
    period_guess_s: float
    form: object
    trans: object
    power_scale_W: float
    build_seconds: float


def _scales(phys, bounds, cycle, power_scale):
    return dict(theta_dot=max(1e-3, float(np.max(np.abs(cycle.theta_dot)))),
                length=(bounds.length_max_m if math.isfinite(bounds.length_max_m) else
                        max(1.0, float(np.max(cycle.length)))) if not phys.boom else phys.boom_length_m,
                power=power_scale, force=3.0 * power_scale / phys.wind_speed_m_s, period=cycle.period_s)


def prepare(scenario, settings=None, init=None, thesis=None):
    """Build the problem (no solve): check the settings, simulate the scenario's schedule, resolve the bounds,
    fit the smooth polar, transcribe.

    Parameters
    ----------
    scenario : Scenario
    settings : OcpSettings, optional
    init : (dict, str), optional
        A previous solution's JSON data and where it came from (``--init FILE``).
    thesis : Result, optional
        The scenario's simulated run, if already at hand.

    Raises
    ------
    InputError
        One line for a setting out of range, contradictory bounds or an effect the model does not have.
    """
    from ..simulation import run_scenario, simulate
    from .formulation import Formulation
    from .transcription import Transcription

    t0 = time.perf_counter()
    settings = check(settings or OcpSettings())
    built = scenario.build()
    phys = physics_of(built.system)
    if phys.added_mass_kg > 0.0 and settings.beta_control != "rate":
        why = ("the bridle angle alpha + gamma gives no rate" if settings.beta_control == "alpha" else
               "beta jumps at the stroke's end, an impulse from the fluid")
        raise InputError(f"beta_control {settings.beta_control}: the added-mass force (wing.added_mass) needs beta' "
                         f"({why}); expected --beta-control rate")
    if phys.boom:
        for name in ("reel_speed_max_m_s", "reel_accel_max_m_s2", "length_min_m", "length_max_m"):
            if getattr(settings, name) is not None:
                raise InputError(f"{name}: the rigid boom has no tether to reel; leave it out")
        if not settings.tension_free and settings.tension_min_N != 0.0 or math.isfinite(settings.tension_max_N):
            raise InputError("tension_min/tension_max: the rigid boom has no tether tension to bound; leave them out")
        settings = settings.with_updates(tension_min_N="free")
    if thesis is None:
        thesis = run_scenario(scenario, record=True)
    guess_run, guess_note = thesis, ""
    if not thesis.completed and init is None:
        # the schedule fails on this system (a realistic one): its cycle on the ideal system is the guess
        guess_run = simulate(ideal_system(built.system), built.schedule, built.initial, solver=built.solver,
                             record=True, name=scenario.name)
        guess_note = " on the ideal system (the scenario's own run did not complete)"
    lengths = None
    if not phys.boom and guess_run.completed and guess_run.timeseries is not None:
        ls = np.asarray(guess_run.timeseries["length_m"], dtype=float)
        lengths = (float(np.min(ls)), float(np.max(ls)))
    bounds = resolve(settings, phys, built.schedule, lengths)
    polar = SmoothPolar(built.system.wing.polar, bounds.alpha_max_rad)
    if settings.half and not mirror_symmetric(built.system.wing.polar, bounds.alpha_max_rad):
        raise InputError(f"half period: polar {built.system.wing.polar.name!r} is not mirror symmetric (c_l odd, "
                         "c_d even) over the allowed angles of attack, so no mirror-symmetric orbit exists; "
                         "use the full period")
    deviation = polar.deviation(phys.aspect_ratio, phys.span_efficiency, phys.lift_factor)
    init_cycle = cycle_of_solution(*init) if init is not None else None
    try:
        cycle = cycle_of_result(guess_run, built.schedule)
        if guess_note:
            cycle = replace(cycle, source=cycle.source + guess_note)
    except InputError:
        if init_cycle is None:
            raise
        cycle = init_cycle
    first = init_cycle if init_cycle is not None else cycle
    period = settings.period_guess_s if settings.period_guess_s is not None else first.period_s
    power_scale = float(built.system.loyd_limit_W())
    form = Formulation(phys, bounds, settings, polar.casadi_section(), _scales(phys, bounds, first, power_scale))
    horizon = period / 2.0 if settings.half else period
    stroke_theta = _stroke_theta(settings, built)
    theta0 = -stroke_theta if settings.beta_control == "stroke" else 0.0
    trans = Transcription(form, settings.intervals, settings.half, theta0, (horizon / 20.0, horizon * 20.0), horizon,
                          power_scale)
    return Problem(scenario=scenario, built=built, settings=settings, phys=phys, bounds=bounds, polar=polar,
                   deviation=deviation, thesis=thesis, cycle=cycle, init_cycle=init_cycle, period_guess_s=period,
                   form=form, trans=trans, power_scale_W=power_scale, build_seconds=time.perf_counter() - t0)


def ideal_system(system):
    """The scenario's wing in its wind on the thesis's system: every effect beyond the thesis off."""
    from ..models import RigidBoom, TetheredWing

    wing = system.wing  # a system built without effects has every one neutral (the added mass off too)
    if isinstance(system, RigidBoom):
        return RigidBoom(wing=wing, wind=system.wind, boom_length_m=system.boom_length_m,
                         boom_mass_kg=system.boom_mass_kg, generator_constant_N_m_s=system.generator_constant_N_m_s)
    return TetheredWing(wing=wing, wind=system.wind, min_length_m=system.min_length_m)


def _stroke_theta(settings, built):
    if settings.beta_control != "stroke":
        return None
    if settings.stroke_theta_rad is not None:
        return float(settings.stroke_theta_rad)
    ends = [abs(ph.end.value) for ph in built.schedule.phases if type(ph.end).__name__ == "ThetaReaches"
            and ph.end.value != 0.0]
    if not ends:
        raise InputError("stroke_theta: the scenario's schedule has no stroke end angle; expected --stroke-theta-deg")
    return max(ends)


class Solver:
    """IPOPT on a problem's NLP, with the bounds that continuation changes."""

    def __init__(self, problem):
        import casadi as ca

        from .backend import single_threaded_blas

        s = problem.settings
        self.problem = problem
        trans = problem.trans
        opts = {"ipopt.linear_solver": "mumps", "ipopt.print_level": 0, "print_time": False, "ipopt.sb": "yes",
                "ipopt.max_iter": int(s.max_iterations), "ipopt.tol": float(s.tolerance),
                "ipopt.mu_strategy": "adaptive"}
        if math.isfinite(s.time_limit_s):
            opts["ipopt.max_wall_time"] = float(s.time_limit_s)
        t0 = time.perf_counter()
        self.nlp = ca.nlpsol("ocp", "ipopt", trans.nlp(), opts)
        self.blas_pinned = single_threaded_blas()  # the plugin's BLAS now loaded: the same solve everywhere
        self.g = ca.Function("g", [trans.w], [trans.g])
        self.setup_seconds = time.perf_counter() - t0
        self.tension_rows = np.array([k in ("tension", "tension_wing") for k in trans.constraint_kinds])

    def run(self, w0, lbg=None):
        """Solve from ``w0``: (w, status, iterations, seconds, message)."""
        trans = self.problem.trans
        t0 = time.perf_counter()
        try:
            sol = self.nlp(x0=w0, lbx=trans.lbw, ubx=trans.ubw, lbg=trans.lbg if lbg is None else lbg, ubg=trans.ubg)
        except RuntimeError as exc:  # a NaN at the first point and the like: CasADi raises instead of returning
            return None, "ipopt_failed", 0, time.perf_counter() - t0, str(exc).splitlines()[0][:200]
        stats = self.nlp.stats()
        w = np.array(sol["x"], dtype=float).ravel()
        return w, str(stats.get("return_status", "unknown")), int(stats.get("iter_count", 0)), \
            time.perf_counter() - t0, ""

    def violation(self, w, lbg=None):
        """Largest violation of the NLP's (scaled) constraints and variable bounds at ``w``."""
        trans = self.problem.trans
        g = np.array(self.g(w), dtype=float).ravel()
        lo = trans.lbg if lbg is None else lbg
        v = np.concatenate([np.maximum(lo - g, 0.0), np.maximum(g - trans.ubg, 0.0),
                            np.maximum(trans.lbw - w, 0.0), np.maximum(w - trans.ubw, 0.0)])
        return float(np.max(v)) if v.size else 0.0

    def tension_min(self, w):
        """Least tension over the grid's points [N] (along the line: the least of both ends)."""
        trans = self.problem.trans
        out = trans.outputs(trans.unpack(w))
        return float(np.min(out["least_tension"] if "least_tension" in out else out["tension"]))


def _record(solver, label, w, status, iterations, seconds, message, solves=1):
    problem = solver.problem
    verdict = verdict_of_status(status) if status != "ipopt_failed" else "ipopt_failed"
    if w is None or not np.all(np.isfinite(w)):
        return StartRecord(label, status, verdict if w is None else "non_finite", iterations, seconds, None, None,
                           None, message, solves)
    grid = problem.trans.unpack(w)
    power = _average_power(problem, grid)
    period = 2.0 * grid.horizon_s if problem.settings.half else grid.horizon_s
    return StartRecord(label, status, verdict, iterations, seconds, power, period, solver.violation(w), message,
                       solves, w)


def _average_power(problem, grid):
    """E(T_h) / T_h [W]: the objective's average power (electrical where a winch is modelled)."""
    xi = {v.name: k for k, v in enumerate(problem.form.states)}
    return float(grid.x[xi["energy"], -1] / grid.horizon_s)


def _continuation(solver, w0, label):
    """The continuation start (see the module docstring)."""
    problem = solver.problem
    t_min = problem.bounds.tension_min_N
    rows = solver.tension_rows
    scale = next(c.scale for c in problem.form.path_constraints if c.name == "tension")
    lbg = problem.trans.lbg.copy()
    lbg[rows] = -np.inf
    w, status, iterations, seconds, message = solver.run(w0, lbg)
    solves = 1
    if w is None or verdict_of_status(status) not in CONVERGED:
        return _record(solver, label, w, status, iterations, seconds, message or "the tension-free solve failed")
    t_start = solver.tension_min(w)
    if t_start < t_min:
        ratio = CONTINUATION_CLOSEST ** (1.0 / (CONTINUATION_STEPS - 1))
        targets = [t_min - (t_min - t_start) * ratio ** k for k in range(1, CONTINUATION_STEPS)] + [t_min]
        for target in targets:
            lbg[rows] = target / scale
            w_next, status, it, sec, message = solver.run(w, lbg)
            iterations += it
            seconds += sec
            solves += 1
            if w_next is None:
                break
            w = w_next
            if verdict_of_status(status) not in CONVERGED:
                break
    else:
        status = "Solve_Succeeded"  # the tension-free optimum meets T_min: it is this problem's optimum too
    return _record(solver, label, w, status, iterations, seconds, message, solves)


def _from_half_period(solver, start):
    """The full period's start from the half-period problem's optimum (same bounds and intervals), unfolded
    by the mirror symmetry: a feasible full-period orbit, from which the full problem may break the symmetry."""
    from .guess import cycle_of_signals
    from .solution import full_period

    problem = solver.problem
    s = problem.settings
    with _BUILDING:
        half = prepare(problem.scenario, s.with_updates(horizon="half", starts=1,
                                                        period_guess_s=problem.period_guess_s), thesis=problem.thesis)
        half_solver = Solver(half)
    w, status, iterations, seconds, message = half_solver.run(half.trans.pack(guess_grid(half.trans, start,
                                                                                          half.phys)))
    if w is None or verdict_of_status(status) not in CONVERGED:
        return _record(solver, start.label, None, status, iterations, seconds,
                       message or "the half-period solve did not converge")
    unfolded = full_period(OcpResult(problem=half, starts=[StartRecord("half", status, "optimal", iterations, seconds,
                                                                      None, None, None, w=w)],
                                     best=0, verdict="optimal", setup_seconds=0.0))
    cycle = cycle_of_signals(unfolded, "the half-period optimum, unfolded")
    w0 = problem.trans.pack(guess_grid(problem.trans, Start(cycle, cycle.period_s, start.label), problem.phys))
    w_full, status, it, sec, message = solver.run(w0)
    return _record(solver, start.label, w_full, status, iterations + it, seconds + sec, message, solves=2)


@dataclass
class OcpResult:
    """A solved problem: every start, the best one and what places it (``solution`` writes it out)."""

    problem: Problem
    starts: List[StartRecord]
    best: Optional[int]
    verdict: str
    setup_seconds: float
    comparisons: list = field(default_factory=list)

    @property
    def best_start(self):
        return None if self.best is None else self.starts[self.best]

    @property
    def average_power_W(self):
        b = self.best_start
        return None if b is None else b.average_power_W

    @property
    def period_s(self):
        b = self.best_start
        return None if b is None else b.period_s

    def grid(self):
        """The best start's ``transcription.Grid`` (None without a converged start)."""
        b = self.best_start
        return None if b is None else self.problem.trans.unpack(b.w)

    def spread(self):
        """(least, largest) average power of the converged starts [W], and how many converged."""
        powers = [s.average_power_W for s in self.starts if s.converged and s.average_power_W is not None]
        if not powers:
            return None, None, 0
        return min(powers), max(powers), len(powers)


def start_plan(problem):
    """The starts of ``problem`` in the order they are solved: [(kind, ``guess.Start``)], kind one of ``guess``,
    ``half`` (the half-period optimum unfolded), ``continuation`` (in T_min); ``settings.starts`` of them."""
    s, phys = problem.settings, problem.phys
    seeds = [c for c in (problem.init_cycle, problem.cycle) if c is not None]
    if problem.init_cycle is not None and problem.init_cycle is problem.cycle:
        seeds = [problem.cycle]
    first = seeds[0]
    plan = [("guess", Start(c, problem.period_guess_s, "guess" if c is first and problem.init_cycle is None else
                            ("previous solution" if c is problem.init_cycle else "simulated cycle")))
            for c in seeds]
    if not s.half and s.beta_control != "stroke" and mirror_symmetric(problem.built.system.wing.polar,
                                                                      problem.bounds.alpha_max_rad):
        plan.append(("half", Start(first, problem.period_guess_s, "the half-period optimum, unfolded")))
    if not phys.boom and math.isfinite(problem.bounds.tension_min_N):
        plan.append(("continuation", Start(first, problem.period_guess_s,
                                           "continuation in T_min from the tension-free optimum")))
    for st in variants(first, s.starts + 8, s.seed, problem.period_guess_s, problem.bounds.reel_speed_max_m_s)[1:]:
        plan.append(("guess", st))
    return plan[:s.starts]


def run_start(solver, kind, st):
    """The ``StartRecord`` of one start of ``start_plan`` solved on ``solver``."""
    problem = solver.problem
    trans = problem.trans
    stroke_theta = -trans.theta0 if problem.settings.beta_control == "stroke" else None
    w0 = trans.pack(guess_grid(trans, st, problem.phys, stroke_theta))
    if kind == "continuation":
        return _continuation(solver, w0, st.label)
    if kind == "half":
        return _from_half_period(solver, st)
    return _record(solver, st.label, *solver.run(w0))


# the problems a worker has built, per thread (a Dask worker runs tasks on several threads, and one CasADi solver
# cannot run two solves at once: IPOPT releases the GIL), the latest last: (their arguments' digest, their solver)
_WORKER = threading.local()
_WORKER_SOLVERS_KEPT = 2
# one problem built at a time in a process: CasADi builds its graphs and loads its plugins, and the BLAS is pinned,
# through state that is the process's; the solves themselves run side by side, each on its thread's solver
_BUILDING = threading.Lock()


def solve_start(args, index):
    """Start ``index`` of the problem ``args`` = (scenario data, base_dir, settings, init, thesis), solved in this
    process (a worker's task): (its ``StartRecord``, the seconds this process took to set IPOPT up for the problem,
    now or at an earlier start of it). The problem is built here from the same input as in the caller (the same
    simulation, or the caller's ``thesis``, polar and transcription, so the same NLP and start) and kept, in this
    thread, for the problem's next starts."""
    import hashlib
    import pickle

    from ..scenario import Scenario

    key = hashlib.sha256(pickle.dumps(args)).hexdigest()
    kept = getattr(_WORKER, "solvers", None)
    if kept is None:
        kept = _WORKER.solvers = []
    solver = next((sv for k, sv in kept if k == key), None)
    if solver is None:
        data, base_dir, settings, init, thesis = args
        scenario = Scenario(data, base_dir=base_dir, origin="optimal-control scenario")
        with _BUILDING:
            solver = Solver(prepare(scenario, settings, init, thesis))
        kept.append((key, solver))
        del kept[:-_WORKER_SOLVERS_KEPT]
    kind, st = start_plan(solver.problem)[index]
    return run_start(solver, kind, st), solver.setup_seconds


def solve_periodic(scenario, settings=None, init=None, thesis=None, progress=None, compare=True, workers=1,
                   executor="auto", scheduler=None, pool=None, prepared=None):
    """Solve the periodic optimal-control problem of ``scenario`` from several starts.

    Parameters
    ----------
    scenario : Scenario
    settings : OcpSettings, optional
    init : (dict, str), optional
        A previous solution (its JSON data, and its origin for messages) to start from first.
    thesis : Result, optional
        The scenario's simulated run, if already at hand.
    progress : callable, optional
        Called with each ``StartRecord`` as it finishes, in the order of the starts.
    prepared : callable, optional
        Called with the ``Problem`` once it is built and checked, before the first start (a report's first line:
        a problem refused raises before it).
    compare : bool
        Run the schedules that place the optimum (``placing.compare_schedules``) after the solve.
    workers, executor, scheduler
        The starts on ``workers`` local processes (``"auto"`` or ``"local"``), or (``executor="dask"``) on the Dask
        cluster of ``scheduler``
        (not ``"threads"``: CasADi's solvers are not run side by side in one process by choice);
        the records are the same as in this process. ``pool`` (a ``sweep.pools.executor_pool``, left open)
        instead of a pool of the call's own.

    Returns
    -------
    OcpResult
    """
    from ..errors import max_workers, require_int_in
    from ..sweep.pools import check_executor, pool_for

    require_int_in("--workers", workers, 1, max_workers(), " (twice the CPUs)")
    check_executor(executor, scheduler, threads=False)
    # a cluster is connected before any work, even for one start (a scheduler out of reach is refused, not ignored)
    wanted = executor == "dask" or check(settings or OcpSettings()).starts > 1
    with pool_for(executor, scheduler, workers, pool, wanted) as pool:
        problem = prepare(scenario, settings, init, thesis)
        plan = start_plan(problem)
        if prepared is not None:
            prepared(problem)
        if pool is None or len(plan) == 1:
            solver = Solver(problem)
            solved = ((run_start(solver, kind, st), solver.setup_seconds) for kind, st in plan)
        else:
            # each start in a worker, which builds the same problem from the same input (``solve_start``): the
            # records are the ones this process would find, in the plan's order
            args = (*scenario.for_worker(), settings, init, thesis)
            solved = pool.map(solve_start, [args] * len(plan), range(len(plan)))
        records, setup_seconds = [], None
        for rec, seconds in solved:  # each as it is solved
            records.append(rec)
            setup_seconds = seconds if setup_seconds is None else setup_seconds
            if progress is not None:
                progress(rec)
    converged = [k for k, r in enumerate(records) if r.converged and r.average_power_W is not None]
    best = max(converged, key=lambda k: records[k].average_power_W) if converged else None
    comparisons = []
    if compare:
        from .placing import compare_schedules

        comparisons = compare_schedules(problem)
    return OcpResult(problem=problem, starts=records, best=best, verdict=overall([r.verdict for r in records]),
                     setup_seconds=setup_seconds, comparisons=comparisons)
