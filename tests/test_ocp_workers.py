"""The optimal-control starts fan out: on local processes or a Dask cluster, each start is the one this process
solves (the same problem built from the same input, the same initial point), so the result does not depend on
where the starts ran; wrong options are one line and exit 2 before any work.

Truth: IPOPT (MUMPS) is deterministic for a given NLP and initial point; a worker builds both from the scenario,
the settings and the warm start it is sent.
"""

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
    fanned = solve_periodic(RRS, settings(), compare=False, workers=2, progress=seen.append)
    assert len({s.label for s in local.starts}) == 3  # three different starts, so the order is checked too
    same_starts(local, fanned)
    assert [s.label for s in seen] == [s.label for s in fanned.starts]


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
    here = solve_periodic(RRS, full, init=init, compare=False)
    assert [s.label for s in here.starts][0::2] == ["previous solution", "the half-period optimum, unfolded"]
    same_starts(here, solve_periodic(RRS, full, init=init, compare=False, workers=2))


@pytest.mark.slow
def test_the_ocp_power_curve_is_the_same_on_two_workers():
    require_ocp()
    from tetherwing.ocp.power_curve import ocp_power_curve

    rows = [ocp_power_curve(RRS, [10.0, 11.0], settings(starts=2, intervals=16), workers=w).rows for w in (1, 2)]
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

    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cl:
        same_starts(local, solve_periodic(RRS, settings(), compare=False, executor="dask",
                                          scheduler=cl.scheduler_address))


@pytest.mark.parametrize("command", [["optimal-control", "rrs"], ["power-curve", "rrs", "--wind", "10:11:2",
                                                                   "--method", "ocp"]])
@pytest.mark.parametrize("options, message", [
    (["--workers", "0"], "--workers: expected an integer in [1,"),
    (["--executor", "dask"], "--executor dask needs --scheduler ADDRESS"),
    (["--scheduler", "tcp://127.0.0.1:8786"], "--scheduler: a scheduler is for --executor dask"),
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
import tetherwing as tw
from tetherwing.ocp.settings import OcpSettings
from tetherwing.ocp.solve import solve_periodic
r = solve_periodic(tw.load_preset("rrs"), OcpSettings(intervals=20, starts=1, reel_speed_max_m_s=12.0,
                   length_min_m=50.0, length_max_m=400.0, tension_min_N="free"), compare=False)
print(r.starts[0].status, repr(r.starts[0].average_power_W), r.starts[0].iterations)
"""


@pytest.mark.slow
def test_the_solve_does_not_depend_on_the_blas_threads():
    """CasADi's OpenBLAS runs on one thread (``ocp.backend.single_threaded_blas``): with 1 or 2 threads asked of it
    through the environment, the same start ends at the same point, bit for bit. Without the pin this start (not
    converged in 500 iterations at N = 20) ends at -7.64 W on 2 threads and -72.77 W on 1."""
    import os
    import subprocess
    import sys

    require_ocp()
    out = []
    for n in ("1", "2"):
        env = {**os.environ, "OPENBLAS_NUM_THREADS": n, "OMP_NUM_THREADS": n}
        done = subprocess.run([sys.executable, "-c", SOLVE], env=env, capture_output=True, text=True, timeout=300)
        assert done.returncode == 0, done.stderr[-2000:]
        out.append(done.stdout.strip().splitlines()[-1])
    assert out[0] == out[1]
