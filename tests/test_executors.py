"""Every many-run command runs on local processes, on threads of this process or on Dask, with the same results
(optimize, power-curve, robustness; the sweep's own test is in test_sweep.py), and refuses a wrong executor in one
line before any work. The compiled engine releases the GIL while it runs, so threads run simulations in parallel.

Truth: the results do not depend on where an evaluation runs (each is the same deterministic run); a thread that
holds the GIL stops every other thread's Python.
"""

import json

import numpy as np
import pytest

import tetherwing as tw
from conftest import require
from tetherwing.analysis.robustness import robustness
from tetherwing.cli.main import main
from tetherwing.optimize.power_curve import power_curve

HALF = tw.load_preset("half-cycle")


@pytest.mark.slow
def test_dask_gives_the_local_results():
    try:
        import distributed
    except ImportError:
        distributed = None
    require(distributed is not None, "dask.distributed (extra tetherwing[distributed])")
    bounds = {"beta2_deg": (85.0, 105.0)}
    local = [tw.optimize(HALF, bounds, budget=12, seed=1, workers=2),
             power_curve(HALF, [4.0, 5.0], bounds=bounds, budget=8, workers=2),
             robustness(HALF, turbulence_intensity=0.05, seeds=4, workers=2)]
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cl:
        on = dict(executor="dask", scheduler=cl.scheduler_address)
        dask = [tw.optimize(HALF, bounds, budget=12, seed=1, **on),
                power_curve(HALF, [4.0, 5.0], bounds=bounds, budget=8, **on),
                robustness(HALF, turbulence_intensity=0.05, seeds=4, **on)]
    assert dask[0].history == local[0].history and dask[0].best == local[0].best
    assert json.dumps(dask[1].rows) == json.dumps(local[1].rows)
    assert dask[2].frame.drop(columns="failure_message").equals(local[2].frame.drop(columns="failure_message"))
    assert dask[2].summary == local[2].summary


@pytest.mark.parametrize("executor", ["threads", "local"])
def test_threads_and_processes_give_the_results_of_one_process(executor):
    bounds = {"beta2_deg": (85.0, 105.0)}
    one = [tw.optimize(HALF, bounds, budget=12, seed=1, workers=1),
           power_curve(HALF, [4.0, 5.0], bounds=bounds, budget=8, workers=1),
           robustness(HALF, turbulence_intensity=0.05, seeds=4, workers=1)]
    on = dict(executor=executor, workers=2)
    threads = [tw.optimize(HALF, bounds, budget=12, seed=1, **on),
               power_curve(HALF, [4.0, 5.0], bounds=bounds, budget=8, **on),
               robustness(HALF, turbulence_intensity=0.05, seeds=4, **on)]
    assert threads[0].history == one[0].history and threads[0].best == one[0].best
    assert json.dumps(threads[1].rows) == json.dumps(one[1].rows)
    assert threads[2].frame.equals(one[2].frame)
    assert threads[2].summary == one[2].summary


@pytest.mark.parametrize("engine, kind", [("compiled", "threads"), ("scipy", "processes"), (None, "threads")])
def test_the_default_executor_is_threads_for_the_compiled_engine_and_processes_for_another(engine, kind, monkeypatch):
    """``auto`` (the default): the compiled engine releases the GIL, so its points go to threads of this process; the
    scipy engine holds it, so its points go to processes. The rows are those of one worker either way."""
    from tetherwing.sweep import pools
    made = []
    real_threads, real_processes = pools.ThreadPool, pools.worker_pool
    monkeypatch.setattr(pools, "ThreadPool", lambda n: made.append("threads") or real_threads(n))
    monkeypatch.setattr(pools, "worker_pool", lambda n, *a: made.append("processes") or real_processes(n, *a))
    base = HALF if engine is None else HALF.with_updates({"solver.engine": engine})
    vary = {"beta2_deg": (90.0, 100.0, 4)}
    two = tw.sweep(base, vary, workers=2, chunk=1)
    assert made == [kind]
    assert two.equals(tw.sweep(base, vary, workers=1))
    made.clear()
    tw.optimize(base, {"beta2_deg": (85.0, 105.0)}, budget=8, seed=1, workers=2)
    assert made == [kind]


def test_only_the_compiled_engine_itself_counts_as_compiled():
    """An engine of one's own (a subclass of the compiled one too: its run may hold the GIL) goes to processes."""
    from tetherwing.engines import CompiledEngine, ScipyEngine
    from tetherwing.sweep.pools import local_kind, on_compiled

    class Mine(CompiledEngine):
        pass

    kinds = {repr(e): local_kind("auto", on_compiled(e))
             for e in (None, "compiled", CompiledEngine, CompiledEngine(), "scipy", ScipyEngine, Mine, "nope")}
    assert list(kinds.values()) == ["threads"] * 4 + ["local"] * 4
    assert local_kind("local", True) == "local" and local_kind("threads", False) == "threads"


def test_the_compiled_run_releases_the_gil():
    """A Python thread counts while this one runs a long compiled simulation: where the run held the GIL, the
    counter could not move while it ran (it would stand still for the run's whole ~0.1 s)."""
    import threading

    from tetherwing.engines import build_plan, get_engine
    from tetherwing.engines.compiled.phase import run_plan

    assert run_plan.targetoptions.get("nogil") is True
    built = tw.load_preset("rrs-realistic-tuned").build()
    plan = build_plan(built.system, built.schedule, built.initial, built.solver)
    engine = get_engine("compiled")
    engine.run(plan, record=False)  # compiled or loaded before the count
    count, stop = [0], threading.Event()

    def counter():
        while not stop.is_set():
            count[0] += 1

    thread = threading.Thread(target=counter)
    thread.start()
    try:
        during = []
        for _ in range(5):
            before = count[0]
            engine.run(plan, record=False)
            during.append(count[0] - before)
    finally:
        stop.set()
        thread.join()
    assert min(during) > 1000, during


def test_the_bridle_table_cache_serves_two_threads():
    """Threads of one process share the torque-max law's table cache: one thread hits its oldest entries while the
    other inserts new ones and evicts; a hit read between another's insert and eviction raised KeyError (with the
    switch interval at 1 us every run of this test did, before the cache took a lock)."""
    import sys
    import threading

    from tetherwing.control.bridle import TABLE_CACHE_SIZE, BridleGrid, TorqueMaxBridle

    base = tw.load_preset("boom-variable")
    systems = [base.with_updates({"wind.speed_m_s": 5.0 + 0.1 * k}).build().system for k in range(60)]
    law = TorqueMaxBridle(1, BridleGrid(-1.5, 1.5, 3, -0.1, 0.1, 3), None)
    hot = min(16, TABLE_CACHE_SIZE)
    errors, tables = [], {}

    def work(which):
        try:
            for n in range(3000):
                k = n % hot if which == 0 else hot + n % (60 - hot)
                tables.setdefault(k, law.table(systems[k]))
        except Exception as exc:
            errors.append(f"{type(exc).__name__}: {exc}"[:120])

    interval = sys.getswitchinterval()
    sys.setswitchinterval(1e-6)
    try:
        threads = [threading.Thread(target=work, args=(w,)) for w in (0, 1)]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
    finally:
        sys.setswitchinterval(interval)
    assert errors == []
    assert all(np.array_equal(tables[k].beta_rad, law.table(systems[k]).beta_rad) for k in (0, hot))


@pytest.mark.parametrize("command", [
    ["robustness", "half-cycle", "--seeds", "3"],
    ["power-curve", "half-cycle", "--wind", "4:5:2", "--vary", "beta2_deg=85:105"],
    ["optimize", "half-cycle", "--vary", "beta2_deg=85:105", "--budget", "8"],
    ["sweep", "half-cycle", "--vary", "beta1_deg=0:30:2"],
])
@pytest.mark.parametrize("options, message", [
    (["--executor", "dask"], "--executor dask needs --scheduler ADDRESS"),
    (["--scheduler", "tcp://127.0.0.1:8786"], "--scheduler: a scheduler is for --executor dask"),
])
def test_a_wrong_executor_is_one_line_and_exit_2_before_any_work(command, options, message, capsys, tmp_path,
                                                                  monkeypatch):
    monkeypatch.chdir(tmp_path)
    calls = []
    monkeypatch.setattr("tetherwing.simulation.simulate", lambda *a, **k: calls.append(1))
    assert main([*command, *options, "--quiet"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and message in err[0]
    assert calls == [] and list(tmp_path.iterdir()) == []


OUT_OF_REACH_COMMANDS = [
    ["power-curve", "half-cycle", "--wind", "4:5:2", "--vary", "beta2_deg=85:105", "--out", "new/sub/c.csv"],
    ["power-curve", "half-cycle", "--wind", "4:5:2", "--method", "ocp", "--starts", "1", "--out", "new/sub/c.csv"],
    ["optimize", "half-cycle", "--vary", "beta2_deg=85:105", "--budget", "8", "--out", "new/sub/o.yaml"],
    ["robustness", "half-cycle", "--seeds", "3", "--out", "new/sub/r.parquet"],
    ["sweep", "half-cycle", "--vary", "beta1_deg=0:30:2", "--out", "new/sub/s.parquet"],
]


@pytest.mark.slow
@pytest.mark.parametrize("command, address", [(c, "tcp://localhost:notaport") for c in OUT_OF_REACH_COMMANDS]
                         + [(OUT_OF_REACH_COMMANDS[-1], "tcp://127.0.0.1:1")])
def test_a_scheduler_out_of_reach_is_one_line_and_leaves_no_file(command, address, capsys, tmp_path, monkeypatch):
    """Connected before any folder, lock or file (an --out in folders not made yet) and before any simulation;
    an unparsable address (refused at once) for every command, a refused port (after the client's timeout) for one. The ocp method with one start connects too (it solves nothing on the
    pool, but a scheduler it cannot reach is refused, not ignored); without the extra it says so instead."""
    try:
        import distributed  # noqa: F401
    except ImportError:
        distributed = None
    require(distributed is not None, "dask.distributed (extra tetherwing[distributed])")
    monkeypatch.chdir(tmp_path)
    calls = []
    monkeypatch.setattr("tetherwing.simulation.simulate", lambda *a, **k: calls.append(1))
    assert main([*command, "--executor", "dask", "--scheduler", address, "--quiet"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and ("cannot connect" in err[0] or "needs CasADi and IPOPT" in err[0]), err
    assert calls == []
    assert list(tmp_path.iterdir()) == []


def _die_in_a_worker(*args, **kwargs):
    """What a command's pool sees when the system kills a worker under a task: the worker ends at once."""
    import os

    from tetherwing.sweep.workers import worker_pool

    pool = worker_pool(2)
    try:
        pool.submit(os._exit, 1).result()
    finally:
        pool.shutdown()


def test_a_worker_that_dies_is_one_line_and_exit_3(capsys, monkeypatch):
    """A worker killed under a task (out of memory, a signal) breaks the pool: one stderr line and status 3, not the
    pool's traceback; the same for a Dask cluster's KilledWorker. Other errors are not taken for it."""
    monkeypatch.setattr("tetherwing.cli.optimize.optimize", _die_in_a_worker)
    assert main(["optimize", "half-cycle", "--vary", "beta2_deg=85:105", "--workers", "2", "--quiet"]) == 3
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "a worker process died" in err[0] and "--resume" in err[0], err
    killed = type("KilledWorker", (Exception,), {"__module__": "distributed.scheduler"})

    def killed_on_dask(*args, **kwargs):
        raise killed("Attempted to run task on 4 different workers, but all those workers died")

    monkeypatch.setattr("tetherwing.cli.optimize.optimize", killed_on_dask)
    assert main(["optimize", "half-cycle", "--vary", "beta2_deg=85:105", "--quiet"]) == 3
    assert "a worker process died" in capsys.readouterr().err

    def another(*args, **kwargs):
        raise RuntimeError("not a worker's death")

    monkeypatch.setattr("tetherwing.cli.optimize.optimize", another)
    with pytest.raises(RuntimeError, match="not a worker"):
        main(["optimize", "half-cycle", "--vary", "beta2_deg=85:105", "--quiet"])


class _Future:
    def __init__(self, log, k, value):
        self.log, self.k, self.value = log, k, value

    def result(self):
        self.log.append(("result", self.k))
        if isinstance(self.value, Exception):
            raise self.value
        return self.value

    def cancel(self):
        self.log.append(("cancel", self.k))


class _Client:
    """What DaskPool.map asks of a client: map (every task at once), and the futures it returns."""

    def __init__(self, values):
        self.values, self.log = values, []

    def map(self, fn, *iterables, pure=True):
        self.log.append(("map", len(self.values)))
        return [_Future(self.log, k, v) for k, v in enumerate(self.values)]


def _dask_pool(client):
    from tetherwing.sweep.pools import DaskPool
    pool = DaskPool.__new__(DaskPool)  # a connected client's pool, without a cluster
    pool.owned, pool.client, pool.workers = False, client, 1
    return pool


def test_a_dask_pools_results_come_in_order_as_each_is_reached():
    """As a local pool's map: every task submitted at once, each result handed on when it is reached (a caller that
    reports each start, as optimal-control does, reports it then), not after the last is gathered."""
    client = _Client([10, 11, 12])
    results = _dask_pool(client).map(abs, [0, 1, 2])
    assert client.log == [("map", 3)]  # submitted, nothing waited for yet
    assert next(results) == 10 and client.log[-1] == ("result", 0)
    assert list(results) == [11, 12]
    assert [e for e in client.log if e[0] == "result"] == [("result", 0), ("result", 1), ("result", 2)]


def test_a_dask_tasks_error_is_raised_where_it_is_reached_and_the_rest_cancelled():
    client = _Client([1, ValueError("task 1"), 3])
    results = _dask_pool(client).map(abs, [0, 1, 2])
    assert next(results) == 1
    with pytest.raises(ValueError, match="task 1"):
        next(results)
    assert ("cancel", 2) in client.log and ("result", 2) not in client.log
