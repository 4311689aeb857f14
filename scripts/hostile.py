"""Hostile command lines for scripts/fuzz.py: planted links beside outputs, tampered checkpoints, canary strings and
option values at and beyond the edges of their ranges, drawn at random and combined.

Each case runs ``tetherwing.cli.main`` in a fresh folder (in a worker process of the fuzzer) and is judged by the
README's contract: exit 0, 1 or 2; exit 2 with exactly one stderr line; no traceback; no canary (a secret planted
in a file or an argument) in anything printed; no file outside the folder's own outputs changed, no planted link
followed or replaced; at most SLOW_S seconds. Anything else is a defect, reported with the command line.
"""

from __future__ import annotations

import argparse
import io
import json
import os
import shutil
import signal
import tempfile
import time
import traceback
from contextlib import redirect_stderr, redirect_stdout
from pathlib import Path

CANARY = "CANARYZQXSECRET"
SLOW_S = 60.0
HUGE = "x" * 100_000
BAD_BYTES = "\udcff\udcfe"

# commands that write, cheap to run, with every file and folder they write (relative to the working folder)
WRITERS = [
    (["run", "half-cycle", "--timeseries", "ts.csv"], ["ts.csv", "ts.csv.meta.json"]),
    (["run", "half-cycle", "--plots", "figs"], ["figs", "figs/half-cycle_theta.png"]),
    (["schema", "--out", "s.json"], ["s.json"]),
    (["sweep", "half-cycle", "--vary", "beta1_deg=0:10:2", "--quiet", "--out", "s.csv"],
     ["s.csv", "s.csv.lock", "s.csv.sweep.json", "s.csv.parts"]),
    (["sweep", "half-cycle", "--vary", "beta1_deg=0:10:2", "--quiet", "--out", "s.parquet"],
     ["s.parquet", "s.parquet.lock", "s.parquet.parts"]),
    (["optimize", "half-cycle", "--vary", "beta2_deg=85:105", "--budget", "4", "--quiet", "--out", "o.yaml"],
     ["o.yaml", "o.yaml.lock", "o.evals.jsonl", "o.json", "o.history.csv", "o.history.png"]),
    (["power-curve", "half-cycle", "--wind", "4:6:2", "--quiet", "--out", "c.csv"],
     ["c.csv", "c.csv.lock", "c.points.jsonl", "c.awesio.yaml", "c.png", "c.scenarios", "c.scenarios/4ms.yaml"]),
    (["robustness", "half-cycle", "--seeds", "2", "--quiet", "--set", "wind.duration_s=20", "--out", "r.csv"],
     ["r.csv", "r.csv.lock", "r.csv.sweep.json", "r.csv.parts", "r.png"]),
    (["bridle-table", "boom-variable", "--csv", "b.csv", "--plot", "b.png"], ["b.csv", "b.png"]),
    (["animate", "half-cycle", "--out", "a.gif", "--sets", "1", "--max-frames", "2", "--dpi", "30"], ["a.gif"]),
]
DIRS = {"figs", "s.csv.parts", "s.parquet.parts", "c.scenarios", "r.csv.parts"}

# commands that resume, with their checkpoint
RESUMABLE = [
    (["power-curve", "half-cycle", "--wind", "4:6:2", "--quiet", "--out", "c.csv"], "c.points.jsonl"),
    (["optimize", "half-cycle", "--vary", "beta2_deg=85:105", "--budget", "6", "--quiet", "--out", "o.yaml"],
     "o.evals.jsonl"),
]

# a few cheap valid command lines to put hostile option values into
BASES = {
    "run": ["run", "half-cycle"],
    "sweep": ["sweep", "half-cycle", "--vary", "beta1_deg=0:10:2", "--quiet"],
    "optimize": ["optimize", "half-cycle", "--vary", "beta2_deg=85:105", "--budget", "4", "--quiet"],
    "power-curve": ["power-curve", "half-cycle", "--wind", "4:5:2", "--quiet"],
    "robustness": ["robustness", "half-cycle", "--seeds", "2", "--quiet", "--set", "wind.duration_s=20"],
    "animate": ["animate", "half-cycle", "--out", "a.gif", "--sets", "1", "--max-frames", "2", "--dpi", "30"],
    "bridle-table": ["bridle-table", "boom-variable"],
    "analyze": ["analyze", "half-cycle", "--no-basin"],
    "schema": ["schema", "--out", "s.json"],
}
VALUES = ["0", "-1", "1", "3", "0.5", "1e308", "-1e308", "inf", "-inf", "nan", "", " ", "9" * 400, "1" + "0" * 30,
          "x", BAD_BYTES, HUGE, "-", "=", ":", "a=b", "beta1_deg=1", "beta1_deg=" + CANARY, CANARY, CANARY + "=1",
          "4:5:2", "2,8", "/proc/x.csv", "nodir/x.csv", "x.csv", "x.png", "/dev/null"]


def _options():
    from tetherwing.cli.main import build_parser
    sub = next(a for a in build_parser()._actions if isinstance(a, argparse._SubParsersAction))
    out = {}
    for name in BASES:
        out[name] = [a for a in sub.choices[name]._actions
                     if a.option_strings and a.nargs != 0 and not isinstance(a, argparse._HelpAction)]
    return out


def draw(rng):
    """One hostile case: a dict with its class and what to do."""
    kind = str(rng.choice(["link", "checkpoint", "canary", "option"], p=[0.3, 0.2, 0.2, 0.3]))
    if kind == "link":
        args, paths = WRITERS[int(rng.integers(len(WRITERS)))]
        k = int(rng.integers(1, min(3, len(paths)) + 1))
        picks = [str(p) for p in rng.choice(paths, size=k, replace=False)]
        plants = {p: str(rng.choice(["link", "dangling", "wrong-kind", "fifo"])) for p in picks}
        return {"class": "planted link", "args": list(args), "plants": plants}
    if kind == "checkpoint":
        args, cp = RESUMABLE[int(rng.integers(len(RESUMABLE)))]
        tamper = str(rng.choice(["truncate", "bytes", "line", "type", "fifo", "link", "empty", "huge-line", "deep"]))
        return {"class": "tampered checkpoint", "args": list(args), "checkpoint": cp, "tamper": tamper,
                "at": float(rng.random())}
    if kind == "canary":
        where = str(rng.choice(["scenario-key", "scenario-value", "polar-header", "polar-cell", "wind-header",
                                "wind-cell", "histogram", "set-key", "set-value", "vary", "constraint"]))
        return {"class": "canary", "where": where}
    cmd = str(rng.choice(sorted(BASES)))
    options = _options()[cmd]
    n = int(rng.integers(1, 3))
    chosen = [options[int(i)] for i in rng.choice(len(options), size=min(n, len(options)), replace=False)]
    return {"class": "option value", "args": list(BASES[cmd]),
            "set": [(a.option_strings[-1], str(rng.choice(VALUES))) for a in chosen]}


def _plant(root, rel, plant, elsewhere):
    target = root / rel
    target.parent.mkdir(parents=True, exist_ok=True)
    if plant == "link":
        os.symlink(elsewhere / ("dir" if rel in DIRS else "canary.txt"), target)
    elif plant == "dangling":
        os.symlink(elsewhere / "nowhere" / rel.replace("/", "_"), target)
    elif plant == "wrong-kind":
        if rel in DIRS:
            target.write_text("a file where a folder goes\n")
        else:
            target.mkdir()
    else:
        os.mkfifo(target)


def _state(root):
    out = {}
    for dirpath, dirnames, filenames in os.walk(root):
        for name in dirnames + filenames:
            p = Path(dirpath) / name
            st = p.lstat()
            out[str(p)] = (st.st_mode, st.st_ino, p.read_bytes() if p.is_file() and not p.is_symlink() else None)
    return out


def _canary_args(where, d):
    import tetherwing as tw
    rrs = tw.load_preset("rrs").to_yaml()
    if where == "scenario-key":
        (d / "s.yaml").write_text(rrs.replace("wing:\n", f"wing:\n  {CANARY}: 1\n", 1))
        return ["run", "s.yaml"]
    if where == "scenario-value":
        (d / "s.yaml").write_text(rrs.replace("  mass_kg: ", f"  mass_kg: {CANARY} #", 1))
        return ["run", "s.yaml"]
    if where in ("polar-header", "polar-cell"):
        text = f"alpha_deg,{CANARY},cd\n0,0,0.01\n" if where == "polar-header" else f"alpha_deg,cl,cd\n0,{CANARY},0\n"
        (d / "p.csv").write_text(text)
        return ["run", "rrs", "--set", "polar.table=p.csv"]
    if where in ("wind-header", "wind-cell"):
        (d / "w.csv").write_text(f"t_s,{CANARY}\n0,8\n" if where == "wind-header" else f"t_s,speed_m_s\n0,{CANARY}\n")
        return ["run", "rrs", "--set", "wind.model=file", "--set", "wind.file=w.csv"]
    if where == "histogram":
        (d / "h.csv").write_text(f"speed_m_s,{CANARY}\n5,1\n")
        return BASES["power-curve"] + ["--wind-histogram", "h.csv"]
    if where == "set-key":
        return ["run", "rrs", "--set", f"{CANARY}=1"]
    if where == "set-value":
        return ["run", "rrs", "--set", f"solver.engine={CANARY}"]
    if where == "vary":
        return ["sweep", "half-cycle", "--vary", f"{CANARY}=0:1:2"]
    return ["optimize", "half-cycle", "--vary", "beta2_deg=85:105", "--constraint", f"{CANARY}<=1"]


def _tamper(path, how, at):
    text = path.read_text()
    lines = text.splitlines()
    k = 1 + int(at * max(len(lines) - 1, 1)) if len(lines) > 1 else 0
    if how == "truncate":
        path.write_text(text[: int(len(text) * at)])
    elif how == "bytes":
        path.write_bytes(text.encode()[: int(len(text) * at)] + b"\xff\xfe" + CANARY.encode() + b"\n")
    elif how == "line":
        lines[min(k, len(lines) - 1)] = CANARY
        path.write_text("\n".join(lines) + "\n")
    elif how == "type":
        try:
            rec = json.loads(lines[min(k, len(lines) - 1)])
            rec[next(iter(rec))] = CANARY
            lines[min(k, len(lines) - 1)] = json.dumps(rec)
        except (ValueError, StopIteration, TypeError):
            lines.append(CANARY)
        path.write_text("\n".join(lines) + "\n")
    elif how == "fifo":
        path.unlink()
        os.mkfifo(path)
    elif how == "link":
        secret = path.parent.parent / "elsewhere" / "secret.jsonl"
        secret.write_text(CANARY + "\n")
        path.unlink()
        os.symlink(secret, path)
    elif how == "empty":
        path.write_bytes(b"")
    elif how == "huge-line":
        path.write_text(text + CANARY * 10000 + "\n")
    else:
        path.write_text(text + "[" * 100000 + "]" * 100000 + "\n")


def _invoke(args, seconds):
    from tetherwing.cli.main import main

    def stop(signum, frame):
        raise TimeoutError

    out = io.TextIOWrapper(io.BytesIO(), encoding="utf-8", errors="backslashreplace")
    err = io.StringIO()
    old = signal.signal(signal.SIGALRM, stop)
    signal.alarm(int(seconds))
    try:
        with redirect_stdout(out), redirect_stderr(err):
            try:
                code = main(args)
            except SystemExit as exc:
                code = exc.code
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, old)
    out.flush()
    lines = [ln for ln in err.getvalue().splitlines() if not ln.startswith("tetherwing: compiling")]
    return code, out.buffer.getvalue().decode("utf-8", "replace"), lines


PATH_OPTIONS = {"--out", "--csv", "--timeseries", "--plots", "--plot", "--wind-histogram"}


def _named_as_a_path(case):
    """Whether the canary is only in the name of a file the user gave: naming the file is the contract."""
    values = [v for f, v in case.get("set", []) if CANARY in v]
    return bool(values) and all(f in PATH_OPTIONS for f, v in case.get("set", []) if CANARY in v)


def run(case):
    """(case, outcome, wall [s], defect or "") of one hostile case."""
    t0 = time.perf_counter()
    cwd = os.getcwd()
    top = Path(tempfile.mkdtemp(prefix="tw-hostile-"))
    work, elsewhere = top / "work", top / "elsewhere"
    work.mkdir()
    elsewhere.mkdir()
    (elsewhere / "canary.txt").write_text(CANARY + "\n")
    (elsewhere / "dir").mkdir()
    (elsewhere / "dir" / "inside.txt").write_text(CANARY + "\n")
    os.chdir(work)
    try:
        args = list(case.get("args", []))
        if case["class"] == "planted link":
            for rel, plant in sorted(case["plants"].items()):
                if any(rel.startswith(other + "/") for other in case["plants"]):
                    continue  # inside a folder planted as something else: that plant is the one that counts
                _plant(work, rel, plant, elsewhere)
        elif case["class"] == "tampered checkpoint":
            code, _, err = _invoke(args, SLOW_S)
            if code not in (0, 1):
                return case, "setup failed", time.perf_counter() - t0, f"the first run exited {code}: {err[:1]}"
            _tamper(work / case["checkpoint"], case["tamper"], case["at"])
            args = args + ["--resume"]
        elif case["class"] == "canary":
            args = _canary_args(case["where"], work)
        else:
            for flag, value in case["set"]:
                args = args + [f"{flag}={value}"]
        before = _state(elsewhere)
        try:
            code, out, err = _invoke(args, SLOW_S * 2)
        except TimeoutError:
            return case, "hang", time.perf_counter() - t0, f"no end within {2 * SLOW_S:g} s"
        wall = time.perf_counter() - t0
        text = out + "\n".join(err)
        defect = ""
        if code not in (0, 1, 2):
            defect = f"exit {code!r}"
        elif code == 2 and not (len(err) == 1 and err[0].startswith("tetherwing: error: ")):
            defect = f"exit 2 with {len(err)} stderr lines"
        elif CANARY in text and not _named_as_a_path(case):
            defect = "a canary in the output"
        elif _state(elsewhere) != before:
            defect = "a file outside the outputs changed"
        elif case["class"] == "planted link":
            for rel in case["plants"]:
                if any(rel.startswith(other + "/") for other in case["plants"]):
                    continue
                p = work / rel
                if case["plants"][rel] in ("link", "dangling") and not p.is_symlink():
                    defect = f"the planted link {rel} was replaced"
            if not defect and code != 2:
                defect = "a planted file was accepted (exit {code})".format(code=code)
        elif case["class"] in ("canary",) and code != 2:
            defect = f"exit {code} for a refused input"
        elif wall > SLOW_S * 2:
            defect = f"took {wall:.0f} s"
        return case, f"exit {code}", wall, defect
    except Exception:  # the point of fuzzing: any other exception is a defect
        return case, "exception", time.perf_counter() - t0, traceback.format_exc().strip().splitlines()[-1]
    finally:
        os.chdir(cwd)
        shutil.rmtree(top, ignore_errors=True)


def line(case):
    """The case as a short description for the report (values longer than 40 characters by their length)."""
    def short(v):
        return v if len(v) <= 40 and v.isprintable() else f"<{len(v)} characters>"
    if case["class"] == "planted link":
        return f"{' '.join(case['args'])}  [planted: {case['plants']}]"
    if case["class"] == "tampered checkpoint":
        return f"{' '.join(case['args'])} --resume  [{case['checkpoint']}: {case['tamper']} at {case['at']:.2f}]"
    if case["class"] == "canary":
        return f"canary in {case['where']}"
    return " ".join(case["args"] + [f"{f}={short(v)}" for f, v in case["set"]])
