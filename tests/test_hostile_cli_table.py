"""The hostile command-line table: every option of every command at the edges of its range and beyond.

Truth: the README's interface contract (exit 0 done, 1 ran but did not complete, 2 bad input with one stderr
line naming the parameter; never a traceback or a hang) and issue 20's list (hours of 1e308, --speed 1e6 and
undecodable --set text gave tracebacks; --weibull '', --rayleigh '', --out '', --budget 0, --workers 0 or 100000
and robustness --resume without --out were accepted silently). The table is built from the parser itself, so
that a new option is fuzzed from the day it exists, and each option is classified here (numeric, text, path,
choice: ``KINDS``); an option the table does not know fails ``test_every_option_is_classified``.

Each case is a cheap valid command line with one option set to a hostile value. Values that can never be valid
for the kind of option (empty text, NaN, infinities, a 400-digit integer, undecodable bytes, 100 000 characters)
must be refused: exit 2, one line. Every other value may be accepted or refused, but never with a traceback, a
hang, more than one error line, or the value's text echoed.
"""

import argparse
import io
import os
import signal
import subprocess
import sys
from contextlib import contextmanager, redirect_stderr, redirect_stdout

import pytest

import tetherwing as tw
from tetherwing.cli.main import build_parser, main

SWEEP = "{sweep}"
BASE = {
    "run": ["run", "half-cycle"],
    "presets": ["presets"],
    "show": ["show", "rrs"],
    "parameters": ["parameters"],
    "bridle-table": ["bridle-table", "boom-variable"],
    "sweep": ["sweep", "half-cycle", "--vary", "beta1_deg=0:10:2", "--quiet"],
    "plot-sweep": ["plot-sweep", SWEEP, "--x", "beta1_deg", "--out", "p.png"],
    "bench": ["bench", "--quick"],
    "reproduce": ["reproduce", "--quick", "--out", "rep"],
    "optimize": ["optimize", "half-cycle", "--vary", "beta2_deg=85:105", "--budget", "4", "--quiet"],
    "power-curve": ["power-curve", "half-cycle", "--wind", "4:5:2", "--quiet"],
    "robustness": ["robustness", "half-cycle", "--seeds", "2", "--quiet", "--set", "wind.duration_s=20"],
    "analyze": ["analyze", "half-cycle", "--no-basin"],
    "animate": ["animate", "half-cycle", "--out", "a.gif", "--sets", "1", "--max-frames", "2", "--dpi", "30"],
    "schema": ["schema", "--out", "s.json"],
    # without CasADi every case of optimal-control is its one line and exit 2; with it, test_ocp_hostile.py
    "optimal-control": ["optimal-control", "rrs", "--reel-speed-max", "12", "--length-min", "50", "--length-max",
                        "400", "--tension-min", "free", "--intervals", "10", "--starts", "1", "--quiet"],
}
NUM, TEXT, PATH, CHOICE = "num", "text", "path", "choice"
KINDS = {
    "run": {"scenario": PATH, "--set": TEXT, "--metric": CHOICE, "--engine": CHOICE, "--plots": PATH,
            "--csv": PATH, "--dt": NUM},
    "show": {"preset": TEXT},
    "bridle-table": {"scenario": PATH, "--set": TEXT, "--stroke": CHOICE, "--csv": PATH, "--plot": PATH},
    "sweep": {"scenario": PATH, "--vary": TEXT, "--random": NUM, "--lhs": NUM, "--seed": NUM, "--workers": NUM,
              "--out": PATH, "--set": TEXT, "--engine": CHOICE, "--executor": CHOICE, "--scheduler": TEXT,
              "--chunk": NUM},
    "plot-sweep": {"file": PATH, "--x": TEXT, "--y": TEXT, "--z": TEXT, "--out": PATH},
    "bench": {"--repeats": NUM, "--accuracy": NUM},
    "reproduce": {"--out": PATH},
    "optimize": {"scenario": PATH, "--vary": TEXT, "--objective": CHOICE, "--constraint": TEXT, "--method": CHOICE,
                 "--budget": NUM, "--seed": NUM, "--workers": NUM, "--out": PATH, "--set": TEXT, "--engine": CHOICE,
                 "--executor": CHOICE, "--scheduler": TEXT},
    "power-curve": {"scenario": PATH, "--wind": TEXT, "--vary": TEXT, "--constraint": TEXT, "--objective": TEXT,
                    "--rated-power": NUM, "--weibull": TEXT, "--rayleigh": TEXT, "--wind-histogram": PATH,
                    "--budget": NUM, "--seed": NUM, "--workers": NUM, "--out": PATH, "--set": TEXT,
                    "--engine": CHOICE, "--executor": CHOICE, "--scheduler": TEXT, "--method": CHOICE, "--intervals": NUM, "--starts": NUM,
                    "--reel-speed-max": NUM, "--reel-accel-max": NUM, "--length-min": NUM, "--length-max": NUM,
                    "--tension-min": TEXT, "--beta-rate-max-deg-s": NUM, "--alpha-max-deg": NUM},
    "robustness": {"scenario": PATH, "--turbulence-intensity": NUM, "--seeds": NUM, "--first-seed": NUM,
                   "--objective": CHOICE, "--workers": NUM, "--out": PATH, "--set": TEXT, "--engine": CHOICE,
                   "--executor": CHOICE, "--scheduler": TEXT},
    "analyze": {"scenario": PATH, "--set": TEXT, "--engine": CHOICE},
    "animate": {"scenario": PATH, "--out": PATH, "--speed": NUM, "--sets": NUM, "--fps": NUM, "--max-frames": NUM,
                "--dpi": NUM, "--set": TEXT, "--engine": CHOICE},
    "schema": {"--out": PATH},
    "optimal-control": {"scenario": PATH, "--set": TEXT, "--intervals": NUM, "--beta-control": CHOICE,
                        "--reel-control": CHOICE, "--reel-speed-max": NUM, "--reel-accel-max": NUM,
                        "--length-min": NUM, "--length-max": NUM, "--tension-min": TEXT, "--tension-max": NUM,
                        "--beta-rate-max-deg-s": NUM, "--alpha-max-deg": NUM, "--theta-max-deg": NUM,
                        "--stroke-theta-deg": NUM, "--period-guess": NUM, "--starts": NUM, "--seed": NUM,
                        "--max-iterations": NUM, "--time-limit": NUM, "--init": PATH, "--out": PATH, "--plots": PATH,
                        "--replay": PATH, "--replay-mode": CHOICE, "--workers": NUM, "--executor": CHOICE,
                        "--scheduler": TEXT},
}
HUGE = "x" * 100_000
BAD_BYTES = "\udcff\udcfe"  # what undecodable bytes of a command line become in Python (surrogate escapes)
VALUES = {
    NUM: ["0", "-1", "1", "2", "1.5", "1e308", "-1e308", "inf", "-inf", "nan", "", "9" * 400, "1" + "0" * 30,
          "x", BAD_BYTES, "4:5", " "],
    TEXT: ["", " ", "=", ":", "a=b=c", "x=1:2:3:4", BAD_BYTES, "k=" + BAD_BYTES, HUGE, "beta1_deg=" + HUGE],
    PATH: ["", "-", HUGE, "/proc/x.csv", "nodir/x.csv", BAD_BYTES + ".csv", "x"],
    CHOICE: ["", BAD_BYTES, "x" * 1000],
}
NEVER_VALID = {NUM: {"", "inf", "-inf", "nan", "9" * 400, "x", BAD_BYTES, " "}, TEXT: {"", HUGE},
               PATH: {"", HUGE}, CHOICE: set(VALUES[CHOICE])}


def _value_options(parser):
    out = {}
    sub = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
    for name, sp in sub.choices.items():
        opts = {}
        for a in sp._actions:
            if isinstance(a, argparse._HelpAction) or (a.option_strings and a.nargs == 0):
                continue
            opts[a.option_strings[-1] if a.option_strings else a.dest] = a
        out[name] = opts
    return out


OPTIONS = _value_options(build_parser())


def _with(base, option, value):
    """``base`` with ``option`` set to ``value`` (replacing its value there, or added as --option=value)."""
    args = list(base)
    if not option.startswith("-"):
        return [args[0], value] + args[2:]
    action = OPTIONS[args[0]][option]
    for flag in action.option_strings:
        if flag in args:
            k = args.index(flag)
            return args[:k] + [f"{flag}={value}"] + args[k + 2:]
    return args + [f"{option}={value}"]


CASES = [(cmd, opt, kind, value) for cmd, opts in KINDS.items() for opt, kind in opts.items()
         for value in VALUES[kind]]


def _id(case):
    cmd, opt, _, value = case
    shown = value if len(value) < 20 and value.isprintable() else f"<{len(value)} chars>"
    return f"{cmd}:{opt}={shown}"


@contextmanager
def time_limit(seconds):
    def stop(signum, frame):
        raise TimeoutError(f"more than {seconds} s")
    old = signal.signal(signal.SIGALRM, stop)
    signal.alarm(seconds)
    try:
        yield
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, old)


@pytest.fixture(scope="module")
def sweep_file(tmp_path_factory):
    d = tmp_path_factory.mktemp("sw")
    tw.sweep("half-cycle", {"beta1_deg": (0.0, 10.0, 2)}, out=d / "s.parquet")
    return str(d / "s.parquet")


@pytest.fixture
def stubs(monkeypatch):
    """The bench and the report are stubbed out (minutes each): their options are checked before they start."""
    import tetherwing.cli.bench as bench
    import tetherwing.reproduce as reproduce
    monkeypatch.setattr(bench, "run_bench", lambda **kw: {})
    monkeypatch.setattr(reproduce, "reproduce", lambda out, quick=False: ([], [], 0.0))


def run_case(case, sweep_file, seconds=180):
    """(exit code, stdout, stderr lines) of one case, run in this process."""
    cmd, opt, kind, value = case
    args = [a.replace(SWEEP, sweep_file) for a in _with(BASE[cmd], opt, value)]
    out = io.TextIOWrapper(io.BytesIO(), encoding="utf-8", errors="backslashreplace")  # '-' writes its bytes
    err = io.StringIO()
    with time_limit(seconds), redirect_stdout(out), redirect_stderr(err):
        try:
            code = main(args)
        except SystemExit as exc:
            code = exc.code
    out.flush()
    lines = [ln for ln in err.getvalue().splitlines() if not ln.startswith("tetherwing: compiling")]
    return code, out.buffer.getvalue().decode("utf-8", "replace"), lines


def defect(case, code, out, err):
    """What is wrong with the outcome of one case ("" if nothing)."""
    cmd, opt, kind, value = case
    if code not in (0, 1, 2):
        return f"exit {code!r}"
    if code == 2 and not (len(err) == 1 and err[0].startswith("tetherwing: error: ")):
        return f"exit 2 with {len(err)} stderr lines"
    if any("Traceback" in ln for ln in err):
        return "traceback"
    if value in NEVER_VALID[kind] and code != 2:
        return f"accepted (exit {code}) a value that is never valid for a {kind} option"
    if len(value) > 200 and value[:200] in out + "\n".join(err):
        return "echoed the value"
    if code == 2 and len(err[0]) > 2000:
        return f"an error line of {len(err[0])} characters"
    return ""


FAST = [c for c in CASES if c[3] in NEVER_VALID[c[2]]]
# optimal-control's edge values that it accepts start solves (minutes in all): test_ocp_hostile.py runs its FAST
# cases with CasADi; here, without it, each is the command's one line
SLOW = [c for c in CASES if c[3] not in NEVER_VALID[c[2]] and c[0] != "optimal-control"]


def test_every_option_is_classified():
    """Every value-taking option of every command is in KINDS (and nothing else is)."""
    for cmd, opts in OPTIONS.items():
        assert set(KINDS.get(cmd, {})) == set(opts), cmd
        assert cmd in BASE


@pytest.mark.parametrize("case", FAST, ids=[_id(c) for c in FAST])
def test_values_never_valid_are_refused(case, sweep_file, stubs, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    code, out, err = run_case(case, sweep_file)
    assert not defect(case, code, out, err), (defect(case, code, out, err), code, err)


@pytest.mark.slow
@pytest.mark.parametrize("case", SLOW, ids=[_id(c) for c in SLOW])
def test_edge_values_never_crash(case, sweep_file, stubs, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    code, out, err = run_case(case, sweep_file)
    assert not defect(case, code, out, err), (defect(case, code, out, err), code, err)


@pytest.mark.parametrize("args", [["schema", "--out", BAD_BYTES + ".json"],
                                  ["run", "half-cycle", "--set", "name=" + BAD_BYTES],
                                  ["power-curve", "half-cycle", "--wind", "4:5:2", "--quiet", "--out",
                                   BAD_BYTES + ".csv"]])
def test_undecodable_bytes_through_the_entry_point(args, tmp_path):
    """A real process (stdout encodes strictly): names of undecodable bytes are escaped, never a traceback."""
    raw = [os.fsencode(a) for a in args]
    r = subprocess.run([sys.executable, "-m", "tetherwing.cli.main", *raw], capture_output=True, cwd=tmp_path,
                       timeout=300, env={**os.environ, "PYTHONIOENCODING": "utf-8"})
    assert b"Traceback" not in r.stderr and r.returncode in (0, 2), r.stderr[-2000:]
    if r.returncode == 2:
        lines = [ln for ln in r.stderr.splitlines() if not ln.startswith(b"tetherwing: compiling")]
        assert len(lines) == 1


PC = ["power-curve", "half-cycle", "--wind", "4:5:2", "--quiet"]


@pytest.mark.parametrize("args, needle", [
    (PC + ["--budget", "0"], "--budget"),
    (PC + ["--workers", "0"], "--workers"),
    (PC + ["--workers", "100000"], "--workers"),
    (PC + ["--seed", "-1"], "--seed"),
    (PC + ["--weibull", ""], "--weibull"),
    (PC + ["--rayleigh", ""], "--rayleigh"),
    (PC + ["--wind-histogram", ""], "--wind-histogram"),
    (PC + ["--out", ""], "--out"),
    (["optimize", "half-cycle", "--vary", "beta2_deg=85:105", "--out", ""], "--out"),
    (["plot-sweep", SWEEP, "--x", "beta1_deg", "--out", ""], "--out"),
    (["robustness", "half-cycle", "--seeds", "2", "--resume"], "--resume needs --out"),
    (["robustness", "half-cycle", "--seeds", "2", "--out", ""], "--out"),
    (["sweep", "half-cycle", "--vary", "beta1_deg=0:10:2", "--scheduler", "tcp://x:1"], "--scheduler"),
    (["bench", "--repeats", "0"], "--repeats"),
    (["bench", "--accuracy", "nan"], "--accuracy"),
])
def test_flawed_options_of_issue_20_are_refused(args, needle, sweep_file, stubs, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    args = [a.replace(SWEEP, sweep_file) for a in args]
    o, e = io.StringIO(), io.StringIO()
    with redirect_stdout(o), redirect_stderr(e):
        code = main(args)
    err = [ln for ln in e.getvalue().splitlines() if not ln.startswith("tetherwing: compiling")]
    assert code == 2 and len(err) == 1 and needle in err[0], (code, err)
    assert os.listdir(tmp_path) == []


def test_histogram_hours_of_1e308(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "h.csv").write_text("speed_m_s,hours\n5,1e308\n6,1e308\n")
    o, e = io.StringIO(), io.StringIO()
    with redirect_stdout(o), redirect_stderr(e):
        code = main(PC + ["--wind-histogram", "h.csv"])
    assert code == 2 and "h.csv" in e.getvalue() and "sums to more than a float" in e.getvalue()


def test_animate_faster_than_the_run_shows_its_two_ends(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    o, e = io.StringIO(), io.StringIO()
    with redirect_stdout(o), redirect_stderr(e):
        code = main(["animate", "half-cycle", "--out", "a.gif", "--speed", "1e6", "--dpi", "30"])
    assert code == 0 and "2 frames" in o.getvalue() and "its two ends" in e.getvalue()
    assert (tmp_path / "a.gif").read_bytes().startswith(b"GIF")


def test_animate_a_run_of_80_microseconds(tmp_path, monkeypatch):
    """A run that ends almost where it starts (the tether at its minimum length at once): drawn, no traceback."""
    monkeypatch.chdir(tmp_path)
    o, e = io.StringIO(), io.StringIO()
    with redirect_stdout(o), redirect_stderr(e):
        code = main(["animate", "rrs", "--out", "a.gif", "--dpi", "30", "--max-frames", "3", "--set",
                     "tether.initial_length_m=0.02", "--set", "tether.min_length_m=0.019"])
    assert code == 1 and "Traceback" not in e.getvalue() and "tether_length" in o.getvalue(), e.getvalue()
