"""Progress bars (tqdm.auto) on standard error: sweeps, optimisations, and the helper for loops of runs.

Truth: the counts the commands report themselves; --quiet and progress=False print nothing.
"""

import io

import tetherwing as tw
from tetherwing.cli.main import main
from tetherwing.progress import progress_bar, track

BASE = tw.load_preset("half-cycle")


def test_sweep_bar_counts_every_point(capsys, tmp_path):
    tw.sweep(BASE, {"beta1_deg": (0.0, 30.0, 4)}, progress=True, chunk=1)
    err = capsys.readouterr().err
    assert "sweep: 100%" in err and "4/4" in err and "point" in err
    tw.sweep(BASE, {"beta1_deg": (0.0, 30.0, 4)})  # the API's default: quiet
    assert capsys.readouterr().err == ""
    out = tmp_path / "s.parquet"
    assert main(["sweep", "half-cycle", "--vary", "beta1_deg=0:30:3", "--out", str(out)]) == 0
    assert "3/3" in capsys.readouterr().err
    assert main(["sweep", "half-cycle", "--vary", "beta1_deg=0:30:3", "--out", str(out), "--resume"]) == 0
    captured = capsys.readouterr()
    assert "3/3" in captured.err and "0 computed by this run" in captured.out  # the points on disk count as done
    assert main(["sweep", "half-cycle", "--vary", "beta1_deg=0:30:3", "--out", str(tmp_path / "q.parquet"),
                 "--quiet"]) == 0
    assert capsys.readouterr().err == ""


def test_optimize_bar_counts_every_evaluation(capsys):
    res = tw.optimize(tw.load_preset("boom-fixed").with_updates({"cycles": 1}), {"beta_deg": (45.0, 60.0)},
                      budget=12, progress=True)
    err = capsys.readouterr().err
    n = res.evaluations
    assert f"{n}/{n}" in err and f"best {res.value:.6g} (feasible)" in err
    assert main(["optimize", "boom-fixed", "--set", "cycles=1", "--vary", "beta_deg=45:60", "--budget", "8",
                 "--quiet"]) == 0
    assert capsys.readouterr().err == ""


def test_helper_for_future_loops():
    stream = io.StringIO()
    assert list(track(range(3), desc="power curve", unit="point", stream=stream)) == [0, 1, 2]
    assert "power curve: 100%" in stream.getvalue() and "3/3" in stream.getvalue()
    quiet = io.StringIO()
    with progress_bar(total=5, desc="x", enabled=False, stream=quiet) as bar:
        bar.update(5)
    assert quiet.getvalue() == ""
