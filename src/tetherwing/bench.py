"""``tetherwing bench``: speed of the engines at matched accuracy, measured in one process.

For each case the engines run a ladder of tolerances (the compiled engine with each Runge-Kutta pair of
``engines.methods``, scipy with DOP853); each is timed at the loosest tolerance whose average power is within
``accuracy`` (relative) of a tight reference (scipy DOP853, rtol = atol = 1e-12), and the ratios take each case's
faster compiled pair. The figures printed: wall time per simulation (median of
repeats, with the min and max of the repeats), the scipy/compiled ratio, right-hand-side
evaluations, steps, simulated seconds per wall second; also the ratio against scipy DOP853 at
rtol 1e-6, and the time to a first result in a fresh process (from its launch to its exit): with an
empty compilation cache (cold start, once: it compiles the engine) and with a filled one (warm
start, repeated; ``--quick`` times the warm start only, on the cache in use); a sweep's rate on two
workers and its Python per point (``python_per_point``); and each preset's tension maximum against a
tight reference (``tension_maximum_errors``; ``--quick``: rrs only).
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import tempfile
import time
from dataclasses import asdict, dataclass
from multiprocessing import get_context

import numpy as np

from .engines import SolverOptions, build_plan, get_engine
from .engines.methods import METHODS
from .scenario import load_preset

# rrs-realistic-tuned: the RRS with every effect beyond the thesis and its control re-optimised (the realistic
# preset with the thesis's control does not complete, so it would time a failure)
CASES = (("rrs", {"sets": 3}), ("rrs-realistic-tuned", {"sets": 3}), ("clrs", {}), ("boom-fixed", {"cycles": 4}))
CHUNK = 8  # points a sweep task evaluates (the sweep throughput's and the Python per point's)
LADDER = (1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11, 1e-12)


@dataclass
class Timing:
    case: str
    engine: str
    rtol: float
    error: float
    wall_s: float
    rhs_evaluations: int
    steps: int
    simulated_s: float
    wall_min_s: float = float("nan")
    wall_max_s: float = float("nan")
    repeats: int = 1
    method: str = "DOP853"

    @property
    def sim_per_wall(self):
        return self.simulated_s / self.wall_s


def _measure(built, engine, tol, repeats, min_time=0.2, method="DOP853"):
    """Wall times of ``engine.run`` on the plan at ``tol`` with the Runge-Kutta pair ``method`` (at least
    ``repeats`` runs): (output, median, times)."""
    opts = SolverOptions(method=method, rtol=tol, atol=tol, split_kinks=built.solver.split_kinks)
    plan = build_plan(built.system, built.schedule, built.initial, opts)
    eng = get_engine(engine)
    out = eng.run(plan, record=False)
    times = []
    t_start = time.perf_counter()
    while len(times) < repeats or (time.perf_counter() - t_start < min_time and len(times) < 1000):
        t0 = time.perf_counter()
        eng.run(plan, record=False)
        times.append(time.perf_counter() - t0)
    return out, float(np.median(times)), times


def _fastest(timings):
    """The Timing of least wall time (None where there is none)."""
    return min(timings, key=lambda t: t.wall_s, default=None)


def _score(out):
    """(average power of the last complete segment or total energy, simulated seconds)."""
    done = out.outcome >= 0
    return float(np.nansum(out.energy[done])), float(np.nanmax(out.t_end[done]))


def _metric(built, out):
    """Average power over the last segment if it completed, else the energy up to the failure."""
    segs = [s for s in built.schedule.segments if s.last < out.outcome.size and np.all(out.outcome[s.first:s.last + 1] == 0)]
    if segs:
        s = segs[-1]
        e = float(np.sum(out.energy[s.first:s.last + 1]))
        return e / float(out.t_end[s.last] - out.t_start[s.first])
    return _score(out)[0]


def run_bench(repeats=5, accuracy=1e-6, quick=False, log=print):
    """Run the benchmark; returns a dict of the figures (also printed through ``log``)."""
    cases = CASES[:2] if quick else CASES
    ladder = LADDER[::2] if quick else LADDER
    rows = []
    ratios = {}
    for name, updates in cases:
        built = load_preset(name).with_updates(updates).build()
        ref_out, _, _ = _measure(built, "scipy", 1e-12, 1, 0.0)
        ref = _metric(built, ref_out)
        picked = {}
        # the compiled engine with each Runge-Kutta pair, the scipy reference with DOP853 (the targets' scipy)
        for engine, method in [("compiled", m) for m in METHODS] + [("scipy", "DOP853")]:
            for tol in ladder:
                out, wall, times = _measure(built, engine, tol, 1 if engine == "scipy" else repeats,
                                            0.0 if engine == "scipy" else 0.2, method)
                same = np.array_equal(out.outcome, ref_out.outcome)
                err = abs(_metric(built, out) / ref - 1.0)
                if same and err <= accuracy:
                    if engine == "scipy" and repeats > 1:
                        out, wall, times = _measure(built, engine, tol, min(repeats, 3), 0.0, method)
                    picked[engine, method] = Timing(name, engine, tol, err, wall, int(out.n_rhs.sum()),
                                                    int(out.n_steps.sum()), _score(out)[1], float(min(times)),
                                                    float(max(times)), len(times), method)
                    break
        loose_out, loose_wall, _ = _measure(built, "scipy", 1e-6, 1, 0.0)
        for t in picked.values():
            rows.append(t)
        fastest = _fastest(t for t in picked.values() if t.engine == "compiled")
        if fastest is not None and ("scipy", "DOP853") in picked:
            ratios[name] = {"matched": picked["scipy", "DOP853"].wall_s / fastest.wall_s,
                            "vs_scipy_rtol_1e-6": loose_wall / fastest.wall_s,
                            "scipy_rtol_1e-6_wall_s": loose_wall, "method": fastest.method}
    log(f"{'case':<19} {'engine':<9} {'method':<7} {'rtol':>7} {'|dP/P|':>9} {'wall/sim (median)':>18} "
        f"{'min-max over repeats':>29} {'RHS evals':>10} {'steps':>7} {'sim s/wall s':>13}")
    for t in rows:
        spread = f"{_fmt(t.wall_min_s)}-{_fmt(t.wall_max_s)} ({t.repeats}x)"
        log(f"{t.case:<19} {t.engine:<9} {t.method:<7} {t.rtol:>7.0e} {t.error:>9.1e} {_fmt(t.wall_s):>18} "
            f"{spread:>29} {t.rhs_evaluations:>10d} {t.steps:>7d} {t.sim_per_wall:>13.4g}")
    for name, r in ratios.items():
        log(f"{name}: scipy DOP853/compiled {r['method']} (the faster pair) at matched accuracy {r['matched']:.0f}x; "
            f"scipy DOP853 at rtol 1e-6 ({_fmt(r['scipy_rtol_1e-6_wall_s'])}) / compiled "
            f"{r['vs_scipy_rtol_1e-6']:.0f}x")
    compiled = {t.case: t for t in rows if t.engine == "compiled" and t is _fastest(
        u for u in rows if u.engine == "compiled" and u.case == t.case)}
    if "rrs" in compiled and "rrs-realistic-tuned" in compiled:
        a, b = compiled["rrs-realistic-tuned"], compiled["rrs"]
        ratios["realistic_over_thesis"] = {"wall": a.wall_s / b.wall_s, "rhs_evaluations": a.rhs_evaluations / b.rhs_evaluations}
        log(f"rrs-realistic-tuned (every effect on) costs {a.wall_s / b.wall_s:.2f}x rrs per simulation "
            f"({_fmt(a.wall_s)} against {_fmt(b.wall_s)}; {a.rhs_evaluations} against {b.rhs_evaluations} RHS "
            f"evaluations)")
    starts = startup_times(log, cold=not quick)
    through = sweep_throughput(40 if quick else 600, 2, log)
    python = python_per_point(20 if quick else 200, log)
    through.update(python_per_point_s=python["batch_s"], python_per_point_alone_s=python["alone_s"],
                   simulation_per_point_s=python["simulation_s"], python_stages_s=python["stages_s"])
    return {"accuracy": accuracy, "timings": [dict(asdict(t), sim_per_wall=t.sim_per_wall) for t in rows],
            "ratios": ratios, "startup": starts, "sweep": through,
            "tension_max": tension_maximum_errors(log, ("rrs",) if quick else None)}


def _beta1_points(points):
    """The sweep's points [(index, {key: value})]: beta1 over 60-70 deg, as ``sweep`` spaces them."""
    return [(k, {"beta1_deg": 60.0 + 10.0 * k / max(points - 1, 1)}) for k in range(points)]


# what a sweep point's Python is spent on, each timed where it is called: (label, module, attribute)
_PYTHON_STAGES = (("updating and checking the scenario", "scenario.scenario", "Scenario.with_updates"),
                  ("building the plan", "simulation", "build_plan"),
                  ("assembling the result and its row", "simulation", "assemble"))


class Timers:
    """Wraps functions (``(label, module, attribute)``, the module under ``tetherwing``) with timers for as long as
    it is entered: ``spent[label]`` the seconds of their calls, cleared with ``clear``."""

    def __init__(self, stages):
        import importlib
        self.stages = [(label, importlib.import_module(f"tetherwing.{module}"), attr) for label, module, attr in stages]
        self.spent = {label: 0.0 for label, _, _ in stages}

    def clear(self):
        self.spent = dict.fromkeys(self.spent, 0.0)

    def __enter__(self):
        self.saved = []
        for label, module, attr in self.stages:
            owner, _, name = attr.rpartition(".")
            holder = getattr(module, owner) if owner else module
            real = getattr(holder, name)
            self.saved.append((holder, name, real))

            def timed(*args, _real=real, _label=label, **kw):
                t0 = time.perf_counter()
                try:
                    return _real(*args, **kw)
                finally:
                    self.spent[_label] += time.perf_counter() - t0
            setattr(holder, name, timed)
        return self

    def __exit__(self, *exc):
        for holder, name, real in reversed(self.saved):
            setattr(holder, name, real)


def python_per_point(points, log=print):
    """Seconds of Python per point of a sweep of ``rrs`` over beta1 in one process: each point's whole time
    (update and check the scenario, build the plan, run, assemble the row: ``sweep.rows.evaluate_chunk``) minus
    its compiled run (``run_plan``, timed inside the same point), the median over the chunks. The points run in
    chunks of ``CHUNK``, a batch each as a worker runs them (``simulation.run_many``), and, alternating chunk by
    chunk, each point alone (a batch of one, the stages of one point after another).

    Returns
    -------
    dict
        ``batch_s`` and ``alone_s`` [s]: the Python per point each way; ``simulation_s``: the compiled run per point;
        ``stages_s``: the batch's Python per point in each of ``_PYTHON_STAGES`` (the rest: the engine's call and
        the row's bookkeeping).
    """
    from .sweep.rows import evaluate_chunk
    base = load_preset("rrs")
    evaluate_chunk(base.data, None, "compiled", [(0, {})])  # the engine loaded
    ways = {"batch": [], "alone": []}
    simulation, stages = [], {label: [] for label, _, _ in _PYTHON_STAGES}
    values = _beta1_points(points)
    with Timers(_PYTHON_STAGES) as timers, Timers((("run", "engines.compiled", "run_plan"),)) as inner:
        for c in range(0, points, CHUNK):
            chunk = values[c:c + CHUNK]
            for way in ("batch", "alone"):
                inner.clear()
                timers.clear()
                t0 = time.perf_counter()
                if way == "batch":
                    evaluate_chunk(base.data, None, "compiled", chunk)
                else:
                    for point in chunk:
                        evaluate_chunk(base.data, None, "compiled", [point])
                ways[way].append((time.perf_counter() - t0 - inner.spent["run"]) / len(chunk))
                if way == "batch":
                    simulation.append(inner.spent["run"] / len(chunk))
                    for label, t in timers.spent.items():
                        stages[label].append(t / len(chunk))
    out = {f"{way}_s": float(np.median(v)) for way, v in ways.items()}
    out["simulation_s"] = float(np.median(simulation))
    out["stages_s"] = {label: float(np.median(v)) for label, v in stages.items()}
    log(f"Python per sweep point of rrs (median over {len(simulation)} chunks of {CHUNK} points, the compiled runs "
        f"taken out): {out['batch_s'] * 1e3:.3f} ms run as a batch, {out['alone_s'] * 1e3:.3f} ms run one by one "
        f"({out['alone_s'] / out['batch_s']:.2f}x); the compiled run per point (the preset's tolerance): "
        f"{out['simulation_s'] * 1e3:.3f} ms")
    log("  the batch's Python per point: " + "; ".join(f"{label} {t * 1e3:.3f} ms"
                                                       for label, t in out["stages_s"].items()))
    return out


def tension_maximum_errors(log=print, names=None):
    """|T_max / T_max,ref - 1| of each preset's run at its own tolerance, the reference the compiled engine at
    rtol = atol = 1e-13 with 20 tension samples a step (``tests/test_tension_extremes.py``): the run's largest
    tension over its phases; also at a tenth of the tolerance and with five times the tension samples a step
    (an error that falls with the first and not the second is the trajectory's, not the search's). Presets
    without a tension, or whose runs differ in outcome from the reference's: None."""
    import dataclasses

    from .scenario.presets import preset_names
    from .simulation import simulate

    out = {}
    for name in names or preset_names():
        built = load_preset(name).build()
        tight = dataclasses.replace(built.solver, rtol=1e-13, atol=1e-13, tension_points=20)
        ref = simulate(built.system, built.schedule, built.initial, solver=tight, engine="compiled", record=False)
        errors = []
        s = built.solver
        for rtol, points in ((s.rtol, s.tension_points), (s.rtol / 10.0, s.tension_points),
                             (s.rtol, 5 * s.tension_points)):
            solver = dataclasses.replace(s, rtol=rtol, atol=rtol * s.atol / s.rtol, tension_points=points)
            res = simulate(built.system, built.schedule, built.initial, solver=solver, engine="compiled", record=False)
            if ref.tension is None or [p.outcome for p in ref.phases] != [p.outcome for p in res.phases]:
                break
            errors.append(abs(res.tension.max_N / ref.tension.max_N - 1.0))
        if len(errors) < 3:
            out[name] = None
            log(f"tension maximum of {name}: not compared (no tension, or the outcomes differ from the reference's)")
            continue
        out[name] = {"rtol": s.rtol, "error": errors[0], "error_rtol_tenth": errors[1], "error_more_samples": errors[2]}
        log(f"tension maximum of {name}: |rel| {errors[0]:.1e} at rtol {s.rtol:.0e}, {errors[1]:.1e} at a tenth of it, "
            f"{errors[2]:.1e} with five times the samples a step")
    return out


def _warm_worker(data, barrier):
    """Pool initializer: load the compiled engine with one simulation, then wait for the other workers."""
    from .sweep.rows import evaluate_chunk
    evaluate_chunk(data, None, "compiled", [(0, {})])
    barrier.wait(timeout=300)


def sweep_throughput(points, workers, log=print):
    """rrs (3 sets) sweep over beta1 on ``workers`` processes, and on ``workers`` threads of this process: points per
    second, start-up included and not.

    The first figure of each is a whole ``sweep`` call (for processes: pool start, imports, cache load, then the
    points; threads start none of that); the second is the steady rate of a pool whose workers have all run a
    simulation. The threads' figures are under ``"threads"``.
    """
    from concurrent.futures import wait

    from .sweep import sweep
    from .sweep.pools import ThreadPool
    from .sweep.rows import evaluate_chunk
    from .sweep.workers import worker_pool
    base = load_preset("rrs")
    values = _beta1_points(points)
    chunks = [values[k:k + CHUNK] for k in range(0, points, CHUNK)]

    def steady(pool):
        t1 = time.perf_counter()
        for fut in [pool.submit(evaluate_chunk, base.data, None, "compiled", c) for c in chunks]:
            fut.result()
        return points / (time.perf_counter() - t1)

    t0 = time.perf_counter()
    sweep(base, {"beta1_deg": (60.0, 70.0, points)}, workers=workers, chunk=CHUNK, executor="local")
    rate_total = points / (time.perf_counter() - t0)
    barrier = get_context("spawn").Barrier(workers)
    with worker_pool(workers, _warm_worker, (base.data, barrier)) as pool:
        # one task per worker; each worker starts only once every worker has run a simulation
        for fut in [pool.submit(evaluate_chunk, base.data, None, "compiled", values[:1]) for _ in range(workers)]:
            fut.result()
        rate_steady = steady(pool)
    t0 = time.perf_counter()
    sweep(base, {"beta1_deg": (60.0, 70.0, points)}, workers=workers, chunk=CHUNK, executor="threads")
    threads_total = points / (time.perf_counter() - t0)
    with ThreadPool(workers) as pool:
        wait([pool.submit(evaluate_chunk, base.data, None, "compiled", values[:1]) for _ in range(workers)])
        threads_steady = steady(pool)
    log(f"sweep of rrs (3 sets, default tolerance), {workers} workers: {rate_total:.0f} simulations/s over {points} "
        f"points including process start-up; {rate_steady:.0f}/s once the workers are running")
    log(f"the same on {workers} threads of this process (--executor threads): {threads_total:.0f}/s for the whole call; "
        f"{threads_steady:.0f}/s once each thread has run a simulation")
    return {"workers": workers, "points": points, "per_s": rate_total, "steady_per_s": rate_steady,
            "threads": {"per_s": threads_total, "steady_per_s": threads_steady}}


def _fmt(seconds):
    return f"{seconds * 1e3:.3f} ms" if seconds < 1 else f"{seconds:.3f} s"


def _timed(args, env=None):
    """(seconds from launch to exit, standard output) of a new interpreter run with ``args``."""
    t0 = time.perf_counter()
    proc = subprocess.run([sys.executable, *args], env=env, capture_output=True, text=True)
    wall = time.perf_counter() - t0
    if proc.returncode != 0:
        raise RuntimeError(proc.stderr.strip().splitlines()[-1])
    return wall, proc.stdout


def _first_result(env):
    """A first rrs result in a new process: (seconds from its launch to its exit, seconds from its interpreter's
    start to the result)."""
    code = ("import time; t0 = time.perf_counter(); import tetherwing as tw; "
            "r = tw.run(tw.load_preset('rrs'), engine='compiled', record=False); "
            "print(time.perf_counter() - t0)")
    wall, out = _timed(["-c", code], env)
    return wall, float(out.strip())


def _command_time(env):
    """Seconds of ``tetherwing run rrs`` (the command, as its console script runs it) from launch to exit."""
    return _timed(["-m", "tetherwing.cli.main", "run", "rrs"], env)[0]


_HELP = ("import sys, contextlib, io\nfrom tetherwing.cli.main import main\nwith contextlib.redirect_stdout(io.StringIO()):\n"
         "    try:\n        main(['--help'])\n    except SystemExit:\n        pass")


def _process_time(code):
    """Seconds of a new interpreter running ``code``, start to exit."""
    return _timed(["-c", code])[0]


def _range(values):
    return {"min": float(min(values)), "median": float(np.median(values)), "max": float(max(values)),
            "runs": len(values)}


def startup_times(log=print, cold=True, warm_repeats=3):
    """Time to a first compiled result in fresh processes: from launch to exit, and from the interpreter's start
    to the result.

    ``cold``: once with an empty compilation cache (it compiles the engine: about a minute), then
    ``warm_repeats`` times with that cache filled; without ``cold``, the warm start only, on the cache
    this process uses (filled by the runs before). ``command``: the command ``tetherwing run rrs`` on the filled
    cache, launch to exit (it ends without the interpreter's teardown, ``cli.main.exit_now``; a script's
    ``tw.run`` pays it). Returns min, median and max of each.
    """
    out = {}
    with tempfile.TemporaryDirectory(prefix="tetherwing-numba-") as cache:
        env = dict(os.environ, NUMBA_CACHE_DIR=cache) if cold else dict(os.environ)
        runs = {"cold": [_first_result(env)]} if cold else {}
        runs["warm"] = [_first_result(env) for _ in range(warm_repeats)]
        command = [_command_time(env) for _ in range(max(warm_repeats, 5))]
    out["command"] = {"process_s": _range(command)}
    log(f"tetherwing run rrs in a new process, filled cache ({len(command)} runs, min-median-max): "
        f"{min(command):.2f}-{np.median(command):.2f}-{max(command):.2f} s")
    for label, code in (("help", _HELP), ("import", "import tetherwing")):
        times = [_process_time(code) for _ in range(max(warm_repeats, 5))]
        out[label] = {"process_s": _range(times)}
        log(f"{'tetherwing --help' if label == 'help' else 'import tetherwing'} in a new process ({len(times)} runs, "
            f"min-median-max): {min(times):.3f}-{np.median(times):.3f}-{max(times):.3f} s")
    for label, values in runs.items():
        out[label] = {"process_s": _range([v[0] for v in values]), "in_process_s": _range([v[1] for v in values])}
        p, q = out[label]["process_s"], out[label]["in_process_s"]
        what = "empty cache" if label == "cold" else "filled cache"
        if len(values) == 1:
            log(f"{label} start, first rrs result in a new process, {what}: {p['median']:.2f} s from launch to exit "
                f"({q['median']:.2f} s from the interpreter's start to the result)")
        else:
            log(f"{label} start, first rrs result in a new process, {what} ({len(values)} runs, min-median-max): "
                f"{p['min']:.2f}-{p['median']:.2f}-{p['max']:.2f} s from launch to exit "
                f"({q['min']:.2f}-{q['median']:.2f}-{q['max']:.2f} s from the interpreter's start to the result)")
    return out


def to_json(figures):
    return json.dumps(figures, indent=2)
