"""Sweeps: grids and samples, failed rows, determinism across workers and executors, kill and resume.

Truth: the definition of the grid, and an uninterrupted single-worker run of the same sweep.
"""

import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

import tetherwing as tw
from conftest import require
from tetherwing.cli.main import main
from tetherwing.sweep import read_table

BASE = tw.load_preset("half-cycle")
VARY = {"beta1_deg": (0.0, 30.0, 4), "reel_speed2_m_s": (1.0, 3.0, 3)}
COMPARE = ["point", "schedule.beta1_deg", "schedule.reel_speed2_m_s", "completed", "failure_reason",
           "average_power_W", "average_power_thesis_W", "segment_duration_s", "phase_energies_J", "tension_max_N"]


def test_grid_rows_and_columns():
    df = tw.sweep(BASE, VARY)
    assert len(df) == 12 and list(df["point"]) == list(range(12))
    assert sorted(set(df["schedule.beta1_deg"])) == [0.0, 10.0, 20.0, 30.0]
    # last key varies fastest
    assert list(df["schedule.reel_speed2_m_s"][:3]) == [1.0, 2.0, 3.0]
    one = df.iloc[5]
    direct = tw.run(BASE.with_updates({"beta1_deg": one["schedule.beta1_deg"],
                                       "reel_speed2_m_s": one["schedule.reel_speed2_m_s"]}), record=False)
    assert one["average_power_W"] == direct.average_power_W


def test_failed_and_invalid_points_are_rows():
    df = tw.sweep(tw.load_preset("boom-fixed").with_updates({"cycles": 1}), {"beta_deg": (44.0, 52.0, 3)})
    assert list(df["completed"]) == [False, False, True]
    assert df["failure_reason"].iloc[0] == "stalled"
    bad = tw.sweep(BASE, {"wing.mass_kg": (-1.0, 1.0, 3)})
    assert len(bad) == 3
    assert bad["failure_reason"].iloc[0] == "invalid"
    assert "wing.mass_kg: -1.0 is out of range" in bad["failure_message"].iloc[0]
    assert bad["completed"].iloc[2]


def test_random_and_lhs_are_reproducible_and_within_bounds():
    a = tw.sweep(BASE, {"beta1_deg": (0.0, 20.0)}, random=5, seed=3)
    b = tw.sweep(BASE, {"beta1_deg": (0.0, 20.0)}, random=5, seed=3)
    c = tw.sweep(BASE, {"beta1_deg": (0.0, 20.0)}, lhs=5, seed=3)
    pd.testing.assert_frame_equal(a, b)
    assert a["schedule.beta1_deg"].between(0, 20).all()
    # one Latin-hypercube sample per fifth of the range
    assert sorted(np.floor(c["schedule.beta1_deg"] / 4.0).astype(int)) == [0, 1, 2, 3, 4]


@pytest.mark.parametrize("executor", ["auto", "local"])
def test_one_and_two_workers_identical(executor, tmp_path):
    a = tw.sweep(BASE, VARY, workers=1, chunk=2)
    b = tw.sweep(BASE, VARY, workers=2, chunk=2, out=tmp_path / "b.parquet", executor=executor)
    pd.testing.assert_frame_equal(a[COMPARE], b[COMPARE])
    c = read_table(tmp_path / "b.parquet")
    pd.testing.assert_frame_equal(b, c)


@pytest.mark.parametrize("engine", ["compiled", "scipy"])
def test_threads_give_the_rows_of_one_worker(engine, tmp_path):
    a = tw.sweep(BASE, VARY, workers=1, chunk=2, engine=engine)
    b = tw.sweep(BASE, VARY, workers=2, chunk=1, engine=engine, executor="threads", out=tmp_path / "b.csv")
    pd.testing.assert_frame_equal(a, b)
    pd.testing.assert_frame_equal(b, read_table(tmp_path / "b.csv"))


def test_threads_from_an_unguarded_script_need_no_guard(tmp_path):
    """Threads start no process that re-runs the script, so a script without ``if __name__ == "__main__":`` may
    ask for them (worker processes are refused there: test_spawn_guard.py)."""
    script = tmp_path / "unguarded.py"
    script.write_text("import tetherwing as tw\n"
                      "rows = tw.sweep('half-cycle', {'beta1_deg': (0.0, 30.0, 3)}, workers=2, executor='threads')\n"
                      "print(len(rows), int(rows['completed'].sum()))\n")
    proc = subprocess.run([sys.executable, str(script)], capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.split() == ["3", "3"]


def test_csv_output(tmp_path):
    out = tmp_path / "new" / "folder" / "s.csv"  # folders made as needed
    tw.sweep(BASE, {"beta1_deg": (0.0, 10.0, 2)}, out=out)
    df = pd.read_csv(out)
    assert list(df.columns[:2]) == ["point", "schedule.beta1_deg"] and len(df) == 2


@pytest.mark.slow
def test_dask_local_cluster_equals_local(tmp_path, capsys):
    try:
        import distributed
    except ImportError:
        distributed = None
    require(distributed is not None, "dask.distributed (extra tetherwing[distributed])")
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cl:
        d = tw.sweep(BASE, VARY, executor="dask", scheduler=cl.scheduler_address, chunk=3,
                     out=tmp_path / "d.parquet")
        assert main(["sweep", "half-cycle", "--vary", "beta1_deg=0:30:4", "--vary", "reel_speed2_m_s=1:3:3",
                     "--executor", "dask", "--scheduler", cl.scheduler_address, "--chunk", "5", "--quiet",
                     "--out", str(tmp_path / "cli.parquet")]) == 0
    local = tw.sweep(BASE, VARY)
    pd.testing.assert_frame_equal(local[COMPARE], d[COMPARE])
    pd.testing.assert_frame_equal(local[COMPARE], read_table(tmp_path / "cli.parquet")[COMPARE])
    assert "12 points (" in capsys.readouterr().out
    assert main(["sweep", "half-cycle", "--vary", "beta1_deg=0:30:4", "--executor", "dask"]) == 2


def _cli(*args, **kw):
    return subprocess.Popen([sys.executable, "-m", "tetherwing.cli.main", *args], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, **kw)


def _children(pid):
    """Live child pids of ``pid`` (from /proc; empty where there is none)."""
    kids = []
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rsplit(")", 1)[1].split()
        except OSError:
            continue
        if int(fields[1]) == pid and fields[0] != "Z":
            kids.append(int(stat.parent.name))
    return kids


def _alive(pid):
    try:
        return Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0] != "Z"
    except OSError:
        return False


def _time_to_exit(pids, give_up_s=30.0):
    """Seconds until every process in ``pids`` has ended (measured in steps of 10 ms)."""
    t0 = time.monotonic()
    while time.monotonic() - t0 < give_up_s and any(_alive(p) for p in pids):
        time.sleep(0.01)
    assert not [p for p in pids if _alive(p)], "worker processes outlived their killed parent"
    return time.monotonic() - t0


@pytest.mark.slow
def test_killed_sweep_resumes_without_loss_or_duplicates(tmp_path):
    out = tmp_path / "k.parquet"
    args = ["sweep", "half-cycle", "--vary", "beta1_deg=0:40:20", "--vary", "reel_speed2_m_s=0.5:4:6",
            "--chunk", "2", "--workers", "2", "--executor", "local", "--out", str(out), "--quiet"]
    proc = _cli(*args)
    parts = out.with_name(out.name + ".parts")
    deadline = time.time() + 300
    while time.time() < deadline and len(list(parts.glob("part-*.parquet"))) < 8:
        time.sleep(0.05)
    workers = _children(proc.pid)
    assert len(workers) >= 2 or not Path("/proc").exists()
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    # README: workers end within a second (they poll their parent every POLL_S = 0.5 s, then finish at most the
    # simulation in hand, a few ms); 2 s leaves room for a loaded 2-core machine
    assert _time_to_exit(workers) < 2.0
    n_parts = len(list(parts.glob("part-*.parquet")))
    assert 0 < n_parts < 60, "the sweep was not killed partway"
    assert not out.exists()
    done_before = set()
    for p in parts.glob("part-*.parquet"):
        done_before |= set(pd.read_parquet(p)["point"])
    r = subprocess.run([sys.executable, "-m", "tetherwing.cli.main", *args, "--resume"], capture_output=True,
                       text=True, timeout=600)
    assert r.returncode == 0, r.stderr
    # the resumed run computed exactly the points not on disk: none of the killed run's points twice
    assert f"; {120 - len(done_before)} computed by this run" in r.stdout, r.stdout
    resumed = read_table(out)
    assert list(resumed["point"]) == list(range(120))
    whole = tw.sweep("half-cycle", {"beta1_deg": (0, 40, 20), "reel_speed2_m_s": (0.5, 4, 6)})
    pd.testing.assert_frame_equal(resumed[COMPARE].reset_index(drop=True), whole[COMPARE])
    assert len(done_before) > 0


def test_resume_refuses_another_sweep(tmp_path):
    out = tmp_path / "r.parquet"
    parts = out.with_name(out.name + ".parts")
    parts.mkdir()
    (parts / "manifest.json").write_text('{"digest": "something-else", "points": 3}')
    with pytest.raises(tw.InputError, match="belongs to a different sweep"):
        tw.sweep(BASE, {"beta1_deg": (0.0, 10.0, 3)}, out=out, resume=True)
    with pytest.raises(tw.InputError, match="add --resume"):
        tw.sweep(BASE, {"beta1_deg": (0.0, 10.0, 3)}, out=out)


@pytest.mark.parametrize("vary,needle", [
    ("beta1_deg", "expected KEY=START:STOP:N"),
    ("beta1_deg=1:2", "a grid needs N"),
    ("beta1_deg=a:2:3", "START and STOP must be numbers"),
    ("beta1_deg=1:2:0", "N must be an integer >= 1"),
    ("beta9_deg=1:2:3", "--vary: (9 characters): unknown key"),
    ("polar.table=1:2:3", "not a number"),
])
def test_bad_vary_exits_2(vary, needle):
    r = subprocess.run([sys.executable, "-m", "tetherwing.cli.main", "sweep", "half-cycle", "--vary", vary],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 2
    assert needle in r.stderr and "Traceback" not in r.stderr


def test_plot_sweep(tmp_path):
    out = tmp_path / "p.parquet"
    tw.sweep(BASE, VARY, out=out)
    from tetherwing.cli.main import main
    assert main(["plot-sweep", str(out), "--x", "beta1_deg", "--y", "reel_speed2_m_s"]) == 0
    assert Path(str(out.with_suffix(".png"))).stat().st_size > 1000
    assert main(["plot-sweep", str(out), "--x", "beta1_deg", "--y", "reel_speed2_m_s", "--map", "--out",
                 str(tmp_path / "m.png")]) == 0


@pytest.mark.parametrize("suffix", [".parquet", ".csv"])
def test_resume_into_a_finished_output_of_another_sweep_is_refused(tmp_path, suffix):
    """The digest lives in the output itself (Parquet metadata, CSV sidecar): a finished sweep is not merged into."""
    out = tmp_path / f"s{suffix}"
    first = tw.sweep(BASE, {"beta1_deg": (0.0, 10.0, 2)}, out=out)
    assert not out.with_name(out.name + ".parts").exists()
    with pytest.raises(tw.InputError, match="holds a different sweep"):
        tw.sweep(BASE, {"beta1_deg": (0.0, 20.0, 3)}, out=out, resume=True)
    again = tw.sweep(BASE, {"beta1_deg": (0.0, 10.0, 2)}, out=out, resume=True)  # the same sweep: nothing to do
    assert again.attrs["computed"] == 0
    pd.testing.assert_frame_equal(first[COMPARE[:2]], again[COMPARE[:2]])
    if suffix == ".csv":
        out.with_name(out.name + ".sweep.json").unlink()
        with pytest.raises(tw.InputError, match="carries no sweep identity"):
            tw.sweep(BASE, {"beta1_deg": (0.0, 10.0, 2)}, out=out, resume=True)


def test_a_second_writer_of_the_same_output_is_refused(tmp_path):
    from tetherwing.io import exclusive
    out = tmp_path / "s.parquet"
    with exclusive(out):
        with pytest.raises(tw.InputError, match="another tetherwing process is writing"):
            tw.sweep(BASE, {"beta1_deg": (0.0, 10.0, 2)}, out=out)
        assert not out.exists() and not out.with_name(out.name + ".parts").exists()
    tw.sweep(BASE, {"beta1_deg": (0.0, 10.0, 2)}, out=out)  # released: the lock file is gone, the sweep runs
    assert not out.with_name(out.name + ".lock").exists() and out.exists()


@pytest.mark.slow
def test_a_second_process_resuming_at_once_is_refused(tmp_path):
    out = tmp_path / "k.parquet"
    # long enough (300 rrs points, one part each: seconds) that the second process, whose start-up alone takes
    # about 1.5 s, arrives while the first still holds the lock; 40 half-cycle points could finish before it did
    n = 300
    args = ["sweep", "rrs", "--vary", f"beta1_deg=60:70:{n}", "--chunk", "1", "--out", str(out), "--quiet"]
    first = _cli(*args)
    lock = out.with_name(out.name + ".lock")
    deadline = time.time() + 120
    while time.time() < deadline and not out.with_name(out.name + ".parts").exists():
        time.sleep(0.02)
    second = subprocess.run([sys.executable, "-m", "tetherwing.cli.main", *args, "--resume"], capture_output=True,
                            text=True, timeout=300)
    first.communicate(timeout=300)
    assert first.returncode == 0
    assert second.returncode == 2 and "another tetherwing process is writing" in second.stderr, second.stderr
    assert len(second.stderr.strip().splitlines()) == 1 and not lock.exists()
    assert list(read_table(out)["point"]) == list(range(n))


def test_points_are_generated_lazily_with_the_values_of_a_full_draw():
    from tetherwing.sweep.spec import Axis, grid_points, random_points
    axes = [Axis(k, lo, hi, n) for k, lo, hi, n in
            (("a", -1.0, 3.3, 7), ("b", 0.1, 0.7, 5), ("c", 10.0, -2.0, 3))]
    mesh = np.meshgrid(*[np.linspace(a.lo, a.hi, a.n) for a in axes], indexing="ij")
    expected = [dict(zip("abc", map(float, v))) for v in zip(*[m.ravel() for m in mesh])]
    assert list(grid_points(axes)) == expected
    n = 10_000  # more than one block
    u = np.random.default_rng(5).random((n, 3))
    lo, hi = np.array([a.lo for a in axes]), np.array([a.hi for a in axes])
    whole = lo + u * (hi - lo)
    drawn = list(random_points(axes, n, 5))
    assert drawn == [dict(zip("abc", map(float, row))) for row in whole]
    huge = grid_points([Axis("a", 0.0, 1.0, 10**6)])
    assert next(huge) == {"a": 0.0}  # a generator: the million points are not drawn


def test_list_columns_are_arrow_lists(tmp_path):
    """Per-phase energies and durations are list<double> in Parquet (also in a part of invalid points only, whose
    lists are all empty) and JSON arrays in CSV; both read back as the lists the sweep returned."""
    import json

    import pyarrow as pa
    import pyarrow.parquet as pq

    from tetherwing.sweep.rows import LIST_COLUMNS
    vary = {"wing.mass_kg": (-1.0, 1.0, 2), "beta1_deg": (0.0, 10.0, 2)}
    out = tmp_path / "l.parquet"
    df = tw.sweep(BASE, vary, out=out, chunk=2)  # the first chunk holds the two invalid points only
    schema = pq.read_schema(out)
    for col in LIST_COLUMNS:
        assert schema.field(col).type == pa.list_(pa.float64()), col
    assert df["phase_energies_J"].iloc[0] == [] and len(df["phase_energies_J"].iloc[3]) == 2
    direct = tw.run(BASE.with_updates({"wing.mass_kg": 1.0, "beta1_deg": 10.0}), record=False)
    assert df["phase_energies_J"].iloc[3] == [p.energy_J for p in direct.phases]
    tw.sweep(BASE, vary, out=tmp_path / "l.csv")
    back = read_table(tmp_path / "l.csv")
    pd.testing.assert_frame_equal(back[list(LIST_COLUMNS)], df[list(LIST_COLUMNS)])
    raw = pd.read_csv(tmp_path / "l.csv")
    assert json.loads(raw["phase_durations_s"].iloc[3]) == df["phase_durations_s"].iloc[3]


def test_plot_sweep_marks_failures_by_reason_and_draws_no_empty_series():
    from tetherwing.plotting import sweep_figure
    frame = pd.DataFrame({
        "point": range(8), "a": [1.0, 2.0, 3.0, 4.0] * 2, "b": [0.0] * 4 + [1.0] * 4,
        "completed": [True, True, False, False] + [False] * 4,
        "failure_reason": ["", "", "stalled", "time_limit", "stalled", "stalled", "invalid", "stalled"],
        "failure_stall": ["", "", "reversed", "", "at_rest", "reversed", "", "reversed"],
        "average_power_W": [5.0, 6.0] + [np.nan] * 6})
    fig = sweep_figure(frame, "a", "b")
    labels = [t.get_text() for leg in fig.legends for t in leg.get_texts()]
    assert sorted(labels) == sorted(["b [-] = 0", "stalled (reversed) (3)", "stalled (at rest) (1)", "time_limit (1)",
                                     "invalid (1)"])
    main_ax, strip = fig.axes
    assert len(main_ax.lines) == 1 and list(main_ax.lines[0].get_ydata()) == [5.0, 6.0]  # b = 1: nothing drawn
    markers = {ln.get_label(): ln.get_marker() for ln in strip.lines}
    assert len(set(markers.values())) == 4  # one marker per reason
    assert sorted(x for ln in strip.lines for x in ln.get_xdata()) == [1.0, 2.0, 3.0, 3.0, 4.0, 4.0]
    done = frame.assign(completed=True, failure_reason="", average_power_W=1.0)
    assert len(sweep_figure(done, "a").axes) == 1  # no strip where every point completed


def test_workers_read_a_scenarios_files_from_its_folder_wherever_they_start(tmp_path, monkeypatch):
    """A scenario from a relative path names its polar table relative to its folder; a worker that starts in another
    folder (a Dask worker) rebuilds it from what it is sent (``Scenario.for_worker``: the folder made absolute) and
    reads the table; sent the relative folder, it could not."""
    import shutil

    from tetherwing.scenario import load_scenario
    import json

    from tetherwing.sweep import rows
    from tetherwing.sweep.rows import evaluate_chunk

    folder = tmp_path / "sc"
    folder.mkdir()
    shutil.copy(Path(tw.__file__).parent / "data" / "naca0015_table_b1.csv", folder / "mypolar.csv")
    data = dict(tw.load_preset("half-cycle").data)
    data["polar"] = {**data["polar"], "table": "mypolar.csv"}
    (folder / "x.yaml").write_text(tw.Scenario(data, base_dir=folder).to_yaml())
    monkeypatch.chdir(tmp_path)
    sc = load_scenario("sc/x.yaml")
    sent = sc.for_worker()  # in the caller, as the sweep, the optimiser and the OCP send it
    here = evaluate_chunk(*sent, "compiled", [(0, {})])
    assert not Path(sc.base_dir).is_absolute() and Path(sent[1]).is_absolute()
    (tmp_path / "elsewhere").mkdir()
    monkeypatch.chdir(tmp_path / "elsewhere")  # where a worker started elsewhere is: sc/ is not here
    rows._BASE.clear()  # a new worker: nothing built yet
    assert json.dumps(evaluate_chunk(*sent, "compiled", [(0, {})])) == json.dumps(here) and here[0]["completed"]
    rows._BASE.clear()
    with pytest.raises(tw.InputError, match="mypolar.csv: cannot read"):
        evaluate_chunk(sc.data, str(sc.base_dir), "compiled", [(0, {})])
