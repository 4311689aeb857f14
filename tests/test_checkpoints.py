"""Checkpoints are read like any file a user names: bounded, regular files only, UTF-8, every line validated.

Truth: the developers' guide (bad input is one line naming the file, exit 2, never a traceback or a hang) and
issue 20 (a FIFO checkpoint blocked ``--resume`` forever; non-UTF-8 bytes, a first line that is not JSON, lines
without ``row`` or ``wind_speed_m_s`` gave tracebacks). A valid checkpoint of each resumable command is made
once, then tampered with in every way below; ``--resume`` must then exit 2 with one stderr line that names the
file (and the line, where one line is at fault), within a time limit, or, for a line cut by an interruption,
recompute that point and succeed.
"""

import io
import json
import os
import shutil
import signal
from contextlib import contextmanager, redirect_stderr, redirect_stdout

import pytest

from tetherwing.cli.main import main

CURVE = ["power-curve", "half-cycle", "--wind", "4:6:2", "--quiet", "--out", "c.csv"]
OPT = ["optimize", "half-cycle", "--vary", "beta2_deg=85:105", "--budget", "6", "--quiet", "--out", "o.yaml"]
SWEEP = ["sweep", "half-cycle", "--vary", "beta1_deg=0:10:3", "--quiet", "--out", "s.parquet"]


@contextmanager
def time_limit(seconds):
    def stop(signum, frame):
        raise TimeoutError(f"blocked for more than {seconds} s")
    old = signal.signal(signal.SIGALRM, stop)
    signal.alarm(seconds)
    try:
        yield
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, old)


def invoke(args, seconds=120):
    out, err = io.StringIO(), io.StringIO()
    with time_limit(seconds), redirect_stdout(out), redirect_stderr(err):
        try:
            code = main([str(a) for a in args])
        except SystemExit as exc:
            code = exc.code
    lines = [ln for ln in err.getvalue().splitlines() if not ln.startswith("tetherwing: compiling")]
    return code, out.getvalue(), lines


@pytest.fixture(scope="module")
def made(tmp_path_factory):
    """A finished power curve, optimisation and (interrupted) sweep, each with its checkpoint."""
    d = tmp_path_factory.mktemp("made")
    cwd = os.getcwd()
    os.chdir(d)
    try:
        assert invoke(CURVE)[0] == 0
        assert invoke(OPT)[0] == 0
        assert invoke(SWEEP)[0] == 0
    finally:
        os.chdir(cwd)
    return d


def _fresh(made, tmp_path):
    work = tmp_path / "w"
    shutil.copytree(made, work, symlinks=True)
    return work


def _lines(path):
    return path.read_text().splitlines()


def _curve_tamper(kind, path):
    lines = _lines(path)
    rec = json.loads(lines[1])
    if kind == "non-utf8":
        path.write_bytes(b"\xff\xfe" + path.read_bytes())
    elif kind == "first-not-json":
        path.write_text("not json\n" + "\n".join(lines[1:]) + "\n")
    elif kind == "line-not-json":
        path.write_text("\n".join([lines[0], "{torn", *lines[2:]]) + "\n")
    elif kind == "no-row":
        path.write_text("\n".join([lines[0], json.dumps({"updates": None}), *lines[2:]]) + "\n")
    elif kind in ("no-speed", "bad-feasible", "bad-power", "other-speed", "list", "extra-key"):
        row = rec["row"]
        if kind == "no-speed":
            del row["wind_speed_m_s"]
        elif kind == "bad-feasible":
            row["feasible"] = "yes"
        elif kind == "bad-power":
            row["power_W"] = "CANARYZQXSECRET"
        elif kind == "other-speed":
            row["wind_speed_m_s"] = 5.5
        elif kind == "extra-key":
            row["CANARYZQXSECRET"] = 1
        new = [1, 2] if kind == "list" else rec
        path.write_text("\n".join([lines[0], json.dumps(new), *lines[2:]]) + "\n")
    elif kind == "deep":
        path.write_text("\n".join([lines[0], "[" * 100000 + "]" * 100000, *lines[2:]]) + "\n")
    elif kind == "empty":
        path.write_bytes(b"")
    elif kind == "nul":
        path.write_bytes(b"\x00" * 100)
    else:
        raise AssertionError(kind)


CURVE_KINDS = {"non-utf8": "not UTF-8", "first-not-json": "another power curve", "line-not-json": "line 2",
               "no-row": "line 2", "no-speed": "line 2", "bad-feasible": "line 2", "bad-power": "line 2",
               "other-speed": "line 2", "list": "line 2", "extra-key": "line 2", "deep": "line 2",
               "empty": "another power curve", "nul": "NUL"}


@pytest.mark.parametrize("kind", CURVE_KINDS)
def test_power_curve_checkpoint_tampered(kind, made, tmp_path, monkeypatch):
    work = _fresh(made, tmp_path)
    monkeypatch.chdir(work)
    _curve_tamper(kind, work / "c.points.jsonl")
    code, out, err = invoke(CURVE + ["--resume"])
    assert code == 2 and len(err) == 1 and "Traceback" not in err[0], err
    assert "c.points.jsonl" in err[0] and CURVE_KINDS[kind] in err[0], err[0]
    assert "CANARYZQXSECRET" not in err[0] + out


@pytest.mark.parametrize("plant", ["fifo", "link", "dir", "unreadable-link"])
def test_checkpoints_that_are_not_regular_files(plant, made, tmp_path, monkeypatch):
    """A FIFO must not block --resume; a link (to anything) is never read or written through."""
    work = _fresh(made, tmp_path)
    monkeypatch.chdir(work)
    for args, name in ((CURVE, "c.points.jsonl"), (OPT, "o.evals.jsonl")):
        path = work / name
        path.unlink()
        if plant == "fifo":
            os.mkfifo(path)
        elif plant == "dir":
            path.mkdir()
        else:
            target = work / "secret"
            target.write_text("CANARYZQXSECRET\n")
            if plant == "unreadable-link":
                os.chmod(target, 0)
            os.symlink(target, path)
        code, out, err = invoke(args + ["--resume"], seconds=60)
        assert code == 2 and len(err) == 1 and name in err[0], err
        assert "CANARYZQXSECRET" not in err[0] + out


def test_checkpoint_larger_than_the_limit(made, tmp_path, monkeypatch):
    import importlib
    evaluation = importlib.import_module("tetherwing.optimize.evaluation")  # (tw.optimize is the function)
    points = importlib.import_module("tetherwing.io.speed_points")  # a power curve's checkpoint is read there
    work = _fresh(made, tmp_path)
    monkeypatch.chdir(work)
    monkeypatch.setattr(points, "MAX_TABLE_BYTES", 64)
    monkeypatch.setattr(evaluation, "MAX_TABLE_BYTES", 64)
    for args, name in ((CURVE, "c.points.jsonl"), (OPT, "o.evals.jsonl")):
        code, _, err = invoke(args + ["--resume"])
        assert code == 2 and len(err) == 1 and name in err[0] and "larger than" in err[0], err


def test_a_line_cut_by_an_interruption_is_computed_again(made, tmp_path, monkeypatch):
    work = _fresh(made, tmp_path)
    monkeypatch.chdir(work)
    before = (work / "c.csv").read_bytes()
    cp = work / "c.points.jsonl"
    text = cp.read_text()
    cp.write_text(text[: len(text) - 40])  # the last line lost its end (and its newline)
    code, out, err = invoke(CURVE + ["--resume"])
    assert code == 0 and err == [], err
    assert (work / "c.csv").read_bytes() == before
    assert cp.read_text() == text  # the point computed again, the same line written


OPT_KINDS = {"line-not-json": "line 2", "no-x": "line 2", "x-text": "line 2", "x-length": "line 2",
             "score-text": "line 2", "feasible-text": "line 2", "margins-list": "line 2", "first-not-json": "another",
             "non-utf8": "not UTF-8"}


@pytest.mark.parametrize("kind", OPT_KINDS)
def test_optimize_checkpoint_tampered(kind, made, tmp_path, monkeypatch):
    work = _fresh(made, tmp_path)
    monkeypatch.chdir(work)
    path = work / "o.evals.jsonl"
    lines = _lines(path)
    rec = json.loads(lines[1])
    if kind == "line-not-json":
        lines[1] = "{CANARYZQXSECRET"
    elif kind == "first-not-json":
        lines[0] = "CANARYZQXSECRET"
    elif kind == "non-utf8":
        path.write_bytes(b"\xc3\x28" + path.read_bytes())
    else:
        if kind == "no-x":
            del rec["x"]
        elif kind == "x-text":
            rec["x"] = ["CANARYZQXSECRET"]
        elif kind == "x-length":
            rec["x"] = rec["x"] * 2
        elif kind == "score-text":
            rec["score"] = "low"
        elif kind == "feasible-text":
            rec["feasible"] = "CANARYZQXSECRET"
        elif kind == "margins-list":
            rec["margins"] = [1]
        lines[1] = json.dumps(rec)
    if kind != "non-utf8":
        path.write_text("\n".join(lines) + "\n")
    code, out, err = invoke(OPT + ["--resume"])
    assert code == 2 and len(err) == 1 and "Traceback" not in err[0], err
    assert "o.evals.jsonl" in err[0] and OPT_KINDS[kind] in err[0], err[0]
    assert "CANARYZQXSECRET" not in err[0] + out


@pytest.mark.parametrize("kind", ["garbage", "no-point", "point-out-of-range", "manifest-garbage", "part-link"])
def test_sweep_parts_tampered(kind, tmp_path, monkeypatch):
    """An interrupted sweep's parts folder, tampered: refused by name, never a traceback."""
    import pandas as pd
    monkeypatch.chdir(tmp_path)
    parts = tmp_path / "s.parquet.parts"
    parts.mkdir()
    from tetherwing.scenario import load_preset
    from tetherwing.sweep import make_spec, parse_vary
    spec = make_spec(load_preset("half-cycle"), [parse_vary("beta1_deg=0:10:3")])
    (parts / "manifest.json").write_text(json.dumps({"digest": spec.digest(), "points": 3}))
    part = parts / "part-000000.parquet"
    if kind == "garbage":
        part.write_bytes(b"CANARYZQXSECRET" * 10)
    elif kind == "no-point":
        pd.DataFrame({"x": [1.0]}).to_parquet(part)
    elif kind == "point-out-of-range":
        pd.DataFrame({"point": [7]}).to_parquet(part)
    elif kind == "manifest-garbage":
        (parts / "manifest.json").write_bytes(b"\xff CANARYZQXSECRET")
    else:
        (tmp_path / "secret.parquet").write_bytes(b"CANARYZQXSECRET")
        os.symlink(tmp_path / "secret.parquet", part)
    code, out, err = invoke(SWEEP + ["--resume"])
    assert code == 2 and len(err) == 1 and "Traceback" not in err[0], err
    assert "s.parquet" in err[0] and "CANARYZQXSECRET" not in err[0] + out


@pytest.mark.parametrize("suffix", [".csv", ".parquet"])
def test_robustness_resume_on_a_complete_table_reports_the_same(suffix, tmp_path, monkeypatch):
    """Issue 20: a complete CSV table read back said 'stalled 1' (empty stall cells came back as NaN)."""
    monkeypatch.chdir(tmp_path)
    args = ["robustness", "half-cycle", "--seeds", "3", "--quiet", "--set", "wind.duration_s=20", "--out",
            "r" + suffix]
    code, first, err = invoke(args)
    assert code == 0 and err == [], err
    code, again, err = invoke(args + ["--resume"])
    assert code == 0 and err == [], err
    assert "stalled 0," in first and first.splitlines()[1:3] == again.splitlines()[1:3]


@pytest.mark.parametrize("suffix", [".csv", ".parquet"])
def test_a_sweep_table_reads_back_with_the_types_it_was_written_with(suffix, tmp_path):
    import math
    import tetherwing as tw
    from tetherwing.sweep import read_table
    # a completed point and a stalled one (clrs-tuned is clrs at beta2 = 94 deg; 96 stalls): every column type
    vary = {"beta2_deg": (94.0, 96.0, 2)}
    frame = tw.sweep("clrs-tuned", vary, out=tmp_path / ("s" + suffix))
    memory = tw.sweep("clrs-tuned", vary)
    back = read_table(tmp_path / ("s" + suffix))
    assert list(back.columns) == list(memory.columns)
    for col in memory.columns:
        assert back[col].dtype == memory[col].dtype, col
        for a, b in zip(back[col], memory[col]):
            if isinstance(b, float) and math.isnan(b):
                assert isinstance(a, float) and math.isnan(a), col
            elif isinstance(b, list):
                assert [x if x == x else None for x in a] == [x if x == x else None for x in b], col
            else:
                assert a == b, col
    assert set(memory["failure_stall"]) == {"", "reversed"} and (frame["failure_stall"] == memory["failure_stall"]).all()
