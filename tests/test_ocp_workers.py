"""The optimal-control starts fan out: on local processes or a Dask cluster, each start is the one this process
solves (the same problem built from the same input, the same initial point), so the result does not depend on
where the starts ran; wrong options are one line and exit 2 before any work.

Truth: IPOPT (MUMPS) is deterministic for a given NLP and initial point; a worker builds both from the scenario,
the settings and the warm start it is sent.
"""

import contextlib
import json

import numpy as np
import pytest
from conftest import require, require_ocp

import tetherwing as tw
from tetherwing.cli.main import main

RRS = tw.load_preset("rrs")
BOUNDS = dict(reel_speed_max_m_s=12.0, length_min_m=50.0, length_max_m=400.0, tension_min_N="free")
FIELDS = ("label", "status", "verdict", "iterations", "average_power_W", "period_s", "max_violation", "message",
          "solves")


def settings(**kw):
    from tetherwing.ocp.settings import OcpSettings

    return OcpSettings(**dict(dict(intervals=20, starts=3, **BOUNDS), **kw))


@contextlib.contextmanager
def solves_here():
    """The starts solved in this process while inside (a pool's are solved elsewhere)."""
    from tetherwing.ocp.solve import Solver

    calls, run = [], Solver.run

    def counted(self, *a, **k):
        calls.append(1)
        return run(self, *a, **k)

    Solver.run = counted
    try:
        yield calls
    finally:
        Solver.run = run


def same_starts(a, b):
    assert len(a.starts) == len(b.starts) and a.best == b.best and a.verdict == b.verdict
    for x, y in zip(a.starts, b.starts):
        assert [getattr(x, f) for f in FIELDS] == [getattr(y, f) for f in FIELDS]
        assert (x.w is None) == (y.w is None)
        if x.w is not None:
            assert np.array_equal(x.w, y.w)


@pytest.fixture(scope="module")
def local():
    require_ocp()
    from tetherwing.ocp.solve import solve_periodic

    return solve_periodic(RRS, settings(), compare=False)


@pytest.mark.slow
def test_two_workers_give_the_starts_of_one_process(local):
    from tetherwing.ocp.solve import solve_periodic

    seen = []
    with solves_here() as here:
        fanned = solve_periodic(RRS, settings(), compare=False, workers=2, progress=seen.append)
    assert here == []  # every start was solved in a worker
    assert len({s.label for s in local.starts}) == 3  # three different starts, so the order is checked too
    same_starts(local, fanned)
    assert [s.label for s in seen] == [s.label for s in fanned.starts]


def test_a_worker_builds_every_problem_under_the_build_lock(monkeypatch):
    """Threads of one process build their problems one at a time (``solve._BUILDING``), the half-period problem that
    a full period's continuation start solves first included (it was built outside the lock)."""
    require_ocp()
    from tetherwing.ocp import solve

    held, init = [], solve.Solver.__init__

    def recorded(self, problem):
        held.append((problem.settings.horizon, solve._BUILDING.locked()))
        init(self, problem)

    monkeypatch.setattr(solve.Solver, "__init__", recorded)
    args = (*RRS.for_worker(), settings(starts=3, intervals=8, horizon="full"), None, None)
    solve._WORKER.solvers = []
    problem = solve.prepare(RRS, args[2])
    kinds = [kind for kind, _ in solve.start_plan(problem)]
    assert "half" in kinds
    solve.solve_start(args, kinds.index("half"))
    assert [h for h, _ in held] == ["full", "half"] and all(locked for _, locked in held), held


def test_each_thread_of_a_worker_solves_on_a_solver_of_its_own():
    """A Dask worker runs tasks on several threads, and one CasADi solver cannot run two solves at once (IPOPT
    releases the GIL; two threads on one solver crashed the worker): ``solve_start`` keeps its solvers per thread,
    and a thread's next start of the problem reuses its own."""
    import threading

    require_ocp()
    from tetherwing.ocp import solve

    args = (*RRS.for_worker(), settings(starts=2, intervals=8), None, None)
    solvers = {}

    def job(name):
        solve.solve_start(args, 0)
        first = solve._WORKER.solvers[-1][1]
        solve.solve_start(args, 1)
        solvers[name] = (first, solve._WORKER.solvers[-1][1])

    for name in ("a", "b"):  # one after the other: a shared cache would hand b the solver a made
        thread = threading.Thread(target=job, args=(name,))
        thread.start()
        thread.join()
    (a1, a2), (b1, b2) = solvers["a"], solvers["b"]
    assert a1 is a2 and b1 is b2 and a1 is not b1


@pytest.mark.slow
def test_a_callers_simulated_run_reaches_the_workers():
    """``thesis`` (the scenario's run, if at hand) makes the guess: the workers start from the caller's, not from a
    run of their own (here a run at another wind speed, which gives other starts than the scenario's own)."""
    require_ocp()
    from tetherwing.ocp.solve import solve_periodic

    thesis = tw.run(RRS.with_updates({"wind.speed_m_s": 8.0}))
    alone = solve_periodic(RRS, settings(starts=2), thesis=thesis, compare=False)
    assert [s.iterations for s in alone.starts] != [s.iterations for s in
                                                    solve_periodic(RRS, settings(starts=2), compare=False).starts]
    with solves_here() as here:
        same_starts(alone, solve_periodic(RRS, settings(starts=2), thesis=thesis, compare=False, workers=2))
    assert here == []


@pytest.mark.slow
def test_a_warm_start_and_the_full_period_fan_out_alike():
    """The full period's plan holds the unfolded half-period optimum (a start that solves two problems) and the warm
    start a worker gets as data (``--init``); both give the records of one process."""
    require_ocp()
    from tetherwing.ocp.solution import to_json
    from tetherwing.ocp.solve import solve_periodic

    first = solve_periodic(RRS, settings(starts=1, intervals=30), compare=False)
    assert first.best is not None
    init = (json.loads(to_json(first)), "the first solve")
    full = settings(horizon="full", starts=3)  # the previous solution, the simulated cycle, the half period's
    one = solve_periodic(RRS, full, init=init, compare=False)
    assert [s.label for s in one.starts][0::2] == ["previous solution", "the half-period optimum, unfolded"]
    with solves_here() as here:
        same_starts(one, solve_periodic(RRS, full, init=init, compare=False, workers=2))
    assert here == []


@pytest.mark.slow
def test_the_ocp_power_curve_is_the_same_on_two_workers():
    require_ocp()
    from tetherwing.ocp.power_curve import ocp_power_curve

    rows = [ocp_power_curve(RRS, [10.0, 11.0], settings(starts=2, intervals=16)).rows]
    with solves_here() as here:
        rows.append(ocp_power_curve(RRS, [10.0, 11.0], settings(starts=2, intervals=16), workers=2).rows)
    assert here == []
    for r in rows:
        for row in r:
            row.pop("seconds")  # wall time, wherever the starts ran
    assert json.dumps(rows[0]) == json.dumps(rows[1])


@pytest.mark.slow
def test_dask_gives_the_starts_of_one_process(local):
    try:
        import distributed
    except ImportError:
        distributed = None
    require(distributed is not None, "dask.distributed (extra tetherwing[distributed])")
    from tetherwing.ocp.solve import solve_periodic

    # one worker of two threads: two starts at once in one process, each on a solver of its own thread (one CasADi
    # solver cannot run two solves at once: the worker crashed); then two workers of one thread
    for n_workers, threads in ((1, 2), (2, 1)):
        with distributed.LocalCluster(n_workers=n_workers, threads_per_worker=threads, processes=True,
                                      dashboard_address=None) as cl, solves_here() as here:
            same_starts(local, solve_periodic(RRS, settings(), compare=False, executor="dask",
                                              scheduler=cl.scheduler_address))
            same_starts(local, solve_periodic(RRS, settings(), compare=False, executor="dask",
                                              scheduler=cl.scheduler_address))  # the workers' kept solvers again
        assert here == []


@pytest.mark.parametrize("command", [["optimal-control", "rrs"], ["power-curve", "rrs", "--wind", "10:11:2",
                                                                   "--method", "ocp"]])
@pytest.mark.parametrize("options, message", [
    (["--workers", "0"], "--workers: expected an integer in [1,"),
    (["--executor", "dask"], "--executor dask needs --scheduler ADDRESS"),
    (["--scheduler", "tcp://127.0.0.1:8786"], "--scheduler: a scheduler is for --executor dask"),
    # one start solves nothing on the pool, but a scheduler out of reach is refused, not ignored
    (["--starts", "1", "--executor", "dask", "--scheduler", "tcp://localhost:notaport"], "cannot connect"),
])
def test_a_wrong_pool_option_is_one_line_and_exit_2_before_any_work(command, options, message, capsys, tmp_path,
                                                                     monkeypatch):
    require_ocp()
    monkeypatch.chdir(tmp_path)
    calls = []
    monkeypatch.setattr("tetherwing.simulation.simulate", lambda *a, **k: calls.append(1))
    assert main([*command, *options, "--tension-min", "free", "--quiet"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and message in err[0], err
    assert calls == [] and list(tmp_path.iterdir()) == []


SOLVE = """
import sys
import tetherwing as tw
if sys.argv[1] == "ipopt-first":  # IPOPT (and its BLAS) loaded before the first solver, as a script may have done
    import casadi as ca
    x = ca.SX.sym("x")
    ca.nlpsol("s", "ipopt", {"x": x, "f": x * x}, {"ipopt.print_level": 0, "print_time": False})
from tetherwing.ocp.settings import OcpSettings
from tetherwing.ocp.solve import solve_periodic
r = solve_periodic(tw.load_preset("rrs"), OcpSettings(intervals=20, starts=1, reel_speed_max_m_s=12.0,
                   length_min_m=50.0, length_max_m=400.0, tension_min_N="free"), compare=False)
print(r.starts[0].status, repr(r.starts[0].average_power_W), r.starts[0].iterations)
"""


@pytest.mark.slow
@pytest.mark.parametrize("command, message", [
    (["optimal-control", "rrs"], "invalid choice: (7 characters) (choose from 'auto', 'local', 'dask')"),
    (["power-curve", "rrs", "--wind", "10:11:2", "--method", "ocp"],
     "--executor threads: the optimal-control starts run on local processes"),
])
def test_the_starts_are_not_run_on_threads(command, message, capsys, tmp_path, monkeypatch):
    """CasADi's solvers are not run side by side in one process: the threads executor is refused, in one line,
    before any work (its choice is not offered where only starts run)."""
    require_ocp()
    monkeypatch.chdir(tmp_path)
    try:
        code = main([*command, "--executor", "threads", "--workers", "2", "--quiet"])
    except SystemExit as exc:  # the parser's own refusal (not a choice of this command)
        code = exc.code
    out, err = capsys.readouterr()
    assert code == 2
    assert out == "" and len(err.strip().splitlines()) == 1 and message in err, err
    assert list(tmp_path.iterdir()) == []
    from tetherwing.errors import InputError
    from tetherwing.ocp.solve import solve_periodic
    with pytest.raises(InputError, match="--executor threads"):
        solve_periodic(RRS, settings(starts=1), compare=False, workers=2, executor="threads")


def test_the_solve_does_not_depend_on_the_blas_threads():
    """CasADi's OpenBLAS runs on one thread (``ocp.backend.single_threaded_blas``): with 1 or 2 threads asked of it
    through the environment, and with IPOPT loaded before the first solver or by it, the same start ends at the
    same point, bit for bit. Without the pin this start (not converged in 500 iterations at N = 20) ends at -7.64 W
    on 2 threads and -72.77 W on 1."""
    import os
    import subprocess
    import sys

    require_ocp()
    out = []
    for first in ("solver-first", "ipopt-first"):
        for n in ("1", "2"):
            env = {**os.environ, "OPENBLAS_NUM_THREADS": n, "OMP_NUM_THREADS": n}
            done = subprocess.run([sys.executable, "-c", SOLVE, first], env=env, capture_output=True, text=True,
                                  timeout=300)
            assert done.returncode == 0, done.stderr[-2000:]
            out.append(done.stdout.strip().splitlines()[-1])
    assert len(set(out)) == 1, out


def test_the_blas_of_ipopt_is_found_and_set():
    """On Linux the library IPOPT loaded is read from the process's maps: at least one copy is set."""
    require_ocp()
    import sys

    from tetherwing.ocp.settings import OcpSettings
    from tetherwing.ocp.solve import Solver, prepare

    if not sys.platform.startswith("linux"):
        pytest.skip("the process's maps are read on Linux only")
    solver = Solver(prepare(RRS, OcpSettings(intervals=8, starts=1, tension_min_N="free", **{
        k: v for k, v in BOUNDS.items() if k != "tension_min_N"})))
    assert solver.blas_pinned >= 1
