"""Hostile command lines and files: exit 2 (1 where the run is valid but incomplete), one stderr line naming the
parameter, no traceback, no file content leaked, nothing outside the intended output created or destroyed.

Truth: the interface contract of the README (exit codes, one-line errors) and issue 9's list of hostile inputs.
Each case runs in-process (an uncaught exception fails the test as a traceback would); a few run through the
installed entry point too.
"""

import io
import os
import re
import stat
import subprocess
import sys
from contextlib import redirect_stderr, redirect_stdout
from pathlib import Path

import pytest

import tetherwing as tw
from tetherwing.cli.main import main

SECRET = "TOPSECRET 7f3a9c do-not-print"  # planted in files; never in any output
TOKEN = "7f3a9c"


@pytest.fixture(scope="module")
def ws(tmp_path_factory):
    """A workspace of hostile files; every case must leave it exactly as it was."""
    d = tmp_path_factory.mktemp("hostile")
    w = lambda name, text: (d / name).write_text(text, encoding="utf-8")  # noqa: E731
    w("complex.yaml", "{[1, 2]: 3}\n")
    w("timestamp.yaml", "system: !!timestamp 2001-12-14\n")
    w("binary.yaml", "system: !!binary aGVsbG8=\n")
    w("set.yaml", "system: !!set {a, b}\n")
    w("customtag.yaml", "system: !python/object:os.system x\n")
    w("bomb.yaml", "a: &a [1, 1, 1, 1, 1, 1, 1, 1, 1]\nb: &b [*a, *a, *a, *a, *a, *a, *a, *a, *a]\n"
      "c: &c [*b, *b, *b, *b, *b, *b, *b, *b, *b]\nd: [*c, *c, *c, *c, *c, *c, *c, *c, *c]\n")
    w("deep.yaml", "a: " + "[" * 5000 + "]" * 5000 + "\n")
    w("deepmap.yaml", "".join("  " * i + f"k{i}:\n" for i in range(40)))
    (d / "latin1.yaml").write_bytes("system: tethered-wing\nname: caf\xe9\n".encode("latin-1"))
    (d / "utf16.yaml").write_bytes("system: tethered-wing\n".encode("utf-16"))
    w("empty.yaml", "")
    w("comment.yaml", "# nothing here\n")
    w("list.yaml", "- 1\n- 2\n")
    w("scalar.yaml", SECRET + "\n")
    w("dup.yaml", "system: tethered-wing\nsystem: rigid-boom\n")
    w("intkey.yaml", "system: tethered-wing\n1: 2\n")
    w("boolkey.yaml", "system: tethered-wing\non: 2\n")
    w("multidoc.yaml", "system: tethered-wing\n---\nsystem: rigid-boom\n")
    rrs = tw.load_preset("rrs").to_yaml()
    w("secretvalue.yaml", re.sub(r"(?m)^  mass_kg: .*$", f"  mass_kg: {SECRET}", rrs))
    w("secretkey.yaml", f"system: tethered-wing\nschedule: {{kind: set}}\n{SECRET}: 1\n")
    w("secretsystem.yaml", f"system: {SECRET}\n")
    w("secret.csv", f"{SECRET},cl,cd\n0,0,0.01\n360,0,0.01\n")
    (d / "environ").write_bytes(f"HOME=/root\0KEY={SECRET}\0".encode())
    w("passwd", f"root:x:0:0:{SECRET}:/root:/bin/bash\n")
    w("bigint.yaml", "system: tethered-wing\nsets: " + "9" * 5000 + "\n")
    (d / "huge.yaml").write_bytes(b"# " + b"x" * (3 * 2**20) + b"\n")
    # a UTF-8 byte-order mark is accepted: the file is then read, and its bad value named
    (d / "bom.yaml").write_bytes(b"\xef\xbb\xbfsystem: tethered-wing\nschedule: {kind: set}\nsets: 0\n")
    w("notsweep.csv", f"{SECRET},b\n1,2\n")
    (d / "garbage.parquet").write_bytes(os.urandom(3000) + SECRET.encode())
    (d / "empty.csv").write_bytes(b"")
    (d / "afile").write_text("a regular file\n")
    (d / "adir").mkdir()
    os.mkfifo(d / "fifo.yaml")
    tw.sweep("half-cycle", {"beta1_deg": (0.0, 10.0, 2)}, out=d / "sweep.parquet")
    return d


def snapshot(root):
    """Every path under ``root`` with its kind, and for files their size and modification time.

    (A directory's time changes when the output checker probes it with a file it removes at once.)
    """
    out = {}
    for dirpath, dirnames, filenames in os.walk(root):
        for name in dirnames + filenames:
            p = Path(dirpath) / name
            st = p.lstat()
            out[str(p)] = (stat.S_IFMT(st.st_mode),) if stat.S_ISDIR(st.st_mode) else \
                (stat.S_IFMT(st.st_mode), st.st_size, st.st_mtime_ns)
    return out


def invoke(args):
    """Run the CLI in this process: (exit code, stdout, stderr)."""
    out, err = io.StringIO(), io.StringIO()
    with redirect_stdout(out), redirect_stderr(err):
        try:
            code = main(list(args))
        except SystemExit as exc:
            code = exc.code
    lines = [ln for ln in err.getvalue().splitlines() if not ln.startswith("tetherwing: compiling")]
    return code, out.getvalue(), lines


F = "{ws}"  # stands for the workspace folder in the cases below

CASES = [
    # (id, command line, exit code, needle in the one stderr line)
    ("complex-key", ["run", F + "/complex.yaml"], 2, "key must be text"),
    ("tag-timestamp", ["run", F + "/timestamp.yaml"], 2, "explicit YAML tags"),
    ("tag-binary", ["run", F + "/binary.yaml"], 2, "explicit YAML tags"),
    ("tag-set", ["run", F + "/set.yaml"], 2, "explicit YAML tags"),
    ("tag-python", ["run", F + "/customtag.yaml"], 2, "explicit YAML tags"),
    ("alias-bomb", ["run", F + "/bomb.yaml"], 2, "alias"),
    ("deep-flow", ["run", F + "/deep.yaml"], 2, "deep.yaml"),
    ("deep-mapping", ["run", F + "/deepmap.yaml"], 2, "nested deeper than"),
    ("latin1", ["run", F + "/latin1.yaml"], 2, "not UTF-8"),
    ("utf16", ["run", F + "/utf16.yaml"], 2, "not UTF-8"),
    ("utf8-bom", ["run", F + "/bom.yaml"], 2, "sets"),
    ("empty-file", ["run", F + "/empty.yaml"], 2, "empty"),
    ("comment-only", ["run", F + "/comment.yaml"], 2, "empty"),
    ("list-scenario", ["run", F + "/list.yaml"], 2, "mapping"),
    ("scalar-scenario", ["run", F + "/scalar.yaml"], 2, "mapping"),
    ("duplicate-key", ["run", F + "/dup.yaml"], 2, "appears twice"),
    ("integer-key", ["run", F + "/intkey.yaml"], 2, "key must be text"),
    ("bool-key", ["run", F + "/boolkey.yaml"], 2, "key must be text"),
    ("two-documents", ["run", F + "/multidoc.yaml"], 2, "more than one YAML document"),
    ("huge-integer", ["run", F + "/bigint.yaml"], 2, "bigint.yaml"),
    ("huge-file", ["run", F + "/huge.yaml"], 2, "larger than"),
    ("dev-zero", ["run", "/dev/zero"], 2, "not a regular file"),
    ("directory", ["run", F + "/adir"], 2, "is a directory"),
    ("fifo", ["run", F + "/fifo.yaml"], 2, "not a regular file"),
    ("secret-value", ["run", F + "/secretvalue.yaml"], 2, "wing.mass_kg"),
    ("secret-key", ["run", F + "/secretkey.yaml"], 2, "unknown section"),
    ("secret-system", ["run", F + "/secretsystem.yaml"], 2, "system"),
    ("polar-secret-header", ["run", "rrs", "--set", "polar.table=" + F + "/secret.csv"], 2, "alpha_deg"),
    ("polar-environ", ["run", "rrs", "--set", "polar.table=" + F + "/environ"], 2, "polar.table"),
    ("polar-proc-environ", ["run", "rrs", "--set", "polar.table=/proc/self/environ"], 2, "polar.table"),
    ("polar-passwd", ["run", "rrs", "--set", "polar.table=" + F + "/passwd"], 2, "alpha_deg"),
    ("polar-dev-zero", ["run", "rrs", "--set", "polar.table=/dev/zero"], 2, "polar.table"),
    ("polar-directory", ["run", "rrs", "--set", "polar.table=" + F], 2, "polar.table"),
    ("set-nan", ["run", "rrs", "--set", "beta1_deg=.nan"], 2, "schedule.beta1_deg"),
    ("set-nan-word", ["run", "rrs", "--set", "beta1_deg=nan"], 2, "schedule.beta1_deg"),
    ("set-inf", ["run", "rrs", "--set", "beta1_deg=-.inf"], 2, "schedule.beta1_deg"),
    ("set-1e400", ["run", "rrs", "--set", "beta1_deg=1e400"], 2, "schedule.beta1_deg"),
    ("set-huge-int", ["run", "rrs", "--set", "beta1_deg=" + "9" * 30], 2, "--set beta1_deg"),
    ("set-negative-zero-mass", ["run", "rrs", "--set", "wing.mass_kg=-0.0"], 2, "wing.mass_kg"),
    ("set-list", ["run", "rrs", "--set", "beta1_deg=[1, 2]"], 2, "schedule.beta1_deg: expected a finite number"),
    ("set-mapping", ["run", "rrs", "--set", "beta1_deg={a: 1}"], 2, "--set beta1_deg"),
    ("set-tag", ["run", "rrs", "--set", "beta1_deg=!!binary aGk="], 2, "--set beta1_deg"),
    ("set-alias", ["run", "rrs", "--set", "beta1_deg=*a"], 2, "--set beta1_deg"),
    ("set-unicode-key", ["run", "rrs", "--set", "wïng.mass_kg=1"], 2, "unknown section"),
    ("set-leading-dot", ["run", "rrs", "--set", ".mass_kg=1"], 2, "unknown section"),
    ("set-trailing-dot", ["run", "rrs", "--set", "wing.=1"], 2, "unknown key"),
    ("set-double-dot", ["run", "rrs", "--set", "wing..mass_kg=1"], 2, "unknown key"),
    ("set-no-key", ["run", "rrs", "--set", "=3"], 2, "expected KEY=VALUE"),
    ("vary-n-zero", ["sweep", "half-cycle", "--vary", "beta1_deg=0:10:0"], 2, "--vary"),
    ("vary-n-1e12", ["sweep", "half-cycle", "--vary", "beta1_deg=0:10:1000000000000"], 2, "1000000000000 points"),
    ("vary-n-float", ["sweep", "half-cycle", "--vary", "beta1_deg=0:10:1e12"], 2, "--vary"),
    ("grid-1e10", ["sweep", "half-cycle", "--vary", "beta1_deg=0:10:100000", "--vary",
                   "beta2_deg=80:100:100000"], 2, "10000000000 points"),
    ("random-1e10", ["sweep", "half-cycle", "--vary", "beta1_deg=0:10", "--random", "10000000000"], 2, "--random"),
    ("lhs-zero", ["sweep", "half-cycle", "--vary", "beta1_deg=0:10", "--lhs", "0"], 2, "--lhs"),
    ("random-reversed", ["sweep", "half-cycle", "--vary", "beta1_deg=10:0", "--random", "3"], 2, "--vary"),
    ("vary-nan", ["sweep", "half-cycle", "--vary", "beta1_deg=nan:1:3"], 2, "--vary"),
    ("workers-zero", ["sweep", "half-cycle", "--vary", "beta1_deg=0:10:2", "--workers", "0"], 2, "--workers"),
    ("workers-negative", ["sweep", "half-cycle", "--vary", "beta1_deg=0:10:2", "--workers", "-1"], 2, "--workers"),
    ("workers-100000", ["sweep", "half-cycle", "--vary", "beta1_deg=0:10:2", "--workers", "100000"], 2, "--workers"),
    ("chunk-zero", ["sweep", "half-cycle", "--vary", "beta1_deg=0:10:2", "--chunk", "0"], 2, "--chunk"),
    ("seed-negative", ["sweep", "half-cycle", "--vary", "beta1_deg=0:10", "--random", "2", "--seed", "-1"], 2,
     "--seed"),
    ("sweep-out-directory", ["sweep", "half-cycle", "--vary", "beta1_deg=0:10:2", "--out", F + "/adir"], 2, "--out"),
    ("sweep-out-under-file", ["sweep", "half-cycle", "--vary", "beta1_deg=0:10:2", "--out",
                              F + "/afile/s.parquet"], 2, "--out"),
    ("sweep-out-proc", ["sweep", "half-cycle", "--vary", "beta1_deg=0:10:2", "--out", "/proc/s.parquet"], 2, "--out"),
    ("sweep-out-stdout", ["sweep", "half-cycle", "--vary", "beta1_deg=0:10:2", "--out", "-"], 2, "--out"),
    ("sweep-out-suffix", ["sweep", "half-cycle", "--vary", "beta1_deg=0:10:2", "--out", F + "/s.txt"], 2, "--out"),
    ("sweep-resume-other", ["sweep", "half-cycle", "--vary", "beta1_deg=0:20:3", "--out", F + "/sweep.parquet",
                            "--resume"], 2, "different sweep"),
    ("budget-zero", ["optimize", "half-cycle", "--vary", "beta2_deg=85:105", "--budget", "0"], 2, "--budget"),
    ("budget-1e13", ["optimize", "half-cycle", "--vary", "beta2_deg=85:105", "--budget", "10000000000000"], 2,
     "--budget"),
    ("optimize-reversed", ["optimize", "half-cycle", "--vary", "beta2_deg=105:85"], 2, "--vary beta2_deg"),
    ("optimize-inf", ["optimize", "half-cycle", "--vary", "beta2_deg=-inf:85"], 2, "--vary beta2_deg"),
    ("optimize-workers", ["optimize", "half-cycle", "--vary", "beta2_deg=85:105", "--workers", "100000"], 2,
     "--workers"),
    ("optimize-out-proc", ["optimize", "half-cycle", "--vary", "beta2_deg=85:105", "--out", "/proc/o.yaml"], 2,
     "--out"),
    ("optimize-out-under-file", ["optimize", "half-cycle", "--vary", "beta2_deg=85:105", "--out",
                                 F + "/afile/o.yaml"], 2, "--out"),
    ("sweep-out-device", ["sweep", "half-cycle", "--vary", "beta1_deg=0:10:2", "--out", "/dev/null"], 2,
     "not a regular file"),
    ("optimize-out-device", ["optimize", "half-cycle", "--vary", "beta2_deg=85:105", "--out", "/dev/null"], 2,
     "not a regular file"),
    ("csv-proc-environ", ["run", "rrs", "--csv", "/proc/self/environ"], 2, "--csv"),
    ("csv-directory", ["run", "rrs", "--csv", F + "/adir"], 2, "--csv"),
    ("csv-under-file", ["run", "rrs", "--csv", F + "/afile/ts.csv"], 2, "--csv"),
    ("plots-is-file", ["run", "rrs", "--plots", F + "/afile"], 2, "--plots"),
    ("plots-under-file", ["run", "rrs", "--plots", F + "/afile/figs"], 2, "--plots"),
    ("plots-sys", ["run", "rrs", "--plots", "/sys/tetherwing-figs"], 2, "--plots"),
    ("reproduce-out-file", ["reproduce", "--out", F + "/afile"], 2, "--out"),
    ("bridle-csv-directory", ["bridle-table", "boom-variable", "--csv", F + "/adir"], 2, "--csv"),
    ("bridle-plot-under-file", ["bridle-table", "boom-variable", "--plot", F + "/afile/b.png"], 2, "--plot"),
    ("plot-sweep-not-a-sweep", ["plot-sweep", F + "/notsweep.csv", "--x", "b", "--out", F + "/adir/p.png"], 2,
     "not a tetherwing sweep"),
    ("plot-sweep-binary", ["plot-sweep", F + "/garbage.parquet", "--x", "beta1_deg", "--out", F + "/adir/p.png"], 2,
     "not a readable Parquet"),
    ("plot-sweep-empty", ["plot-sweep", F + "/empty.csv", "--x", "beta1_deg", "--out", F + "/adir/p.png"], 2,
     "empty"),
    ("plot-sweep-dev-zero", ["plot-sweep", "/dev/zero", "--x", "beta1_deg", "--out", F + "/adir/p.png"], 2,
     "not a regular file"),
    ("plot-sweep-missing-x", ["plot-sweep", F + "/sweep.parquet", "--x", "nosuch_deg", "--out", F + "/adir/p.png"],
     2, "--x (10 characters): not a column of this sweep"),
    ("plot-sweep-text-x", ["plot-sweep", F + "/sweep.parquet", "--x", "failure_reason", "--out",
                           F + "/adir/p.png"], 2, "not numeric"),
    ("plot-sweep-out-proc", ["plot-sweep", F + "/sweep.parquet", "--x", "beta1_deg", "--out", "/proc/p.png"], 2,
     "--out"),
    ("plot-sweep-out-is-input", ["plot-sweep", F + "/sweep.parquet", "--x", "beta1_deg", "--out",
                                 F + "/sweep.parquet"], 2, "--out"),
    ("incomplete-run", ["run", "rrs", "--set", "sets=1", "--set", "reel_speed5_m_s=200"], 1, None),
]


@pytest.mark.parametrize("case", CASES, ids=[c[0] for c in CASES])
def test_hostile_command_line(case, ws, monkeypatch, tmp_path):
    name, args, code, needle = case
    monkeypatch.chdir(tmp_path)
    args = [a.replace(F, str(ws)) for a in args]
    before = snapshot(ws), snapshot(tmp_path)
    got, out, err = invoke(args)
    assert got == code, (got, err)
    assert not any("Traceback" in ln for ln in err)
    if code == 2:
        assert len(err) == 1 and err[0].startswith("tetherwing: error: "), err
        assert needle in err[0], err[0]
    else:
        assert err == [] and "DID NOT COMPLETE" in out
    assert TOKEN not in out and not any(TOKEN in ln for ln in err), "file content leaked"
    assert "HOME=" not in " ".join(err)
    assert (snapshot(ws), snapshot(tmp_path)) == before, "a file was created or destroyed"


def _cli(*args):
    return subprocess.run([sys.executable, "-m", "tetherwing.cli.main", *args], capture_output=True, text=True,
                          timeout=300)


@pytest.mark.parametrize("args", [["run", "{ws}/complex.yaml"], ["run", "rrs", "--set", "polar.table={ws}/passwd"],
                                  ["plot-sweep", "{ws}/garbage.parquet", "--x", "beta1_deg"]])
def test_hostile_through_the_entry_point(args, ws):
    r = _cli(*[a.replace(F, str(ws)) for a in args])
    lines = [ln for ln in r.stderr.splitlines() if not ln.startswith("tetherwing: compiling")]
    assert r.returncode == 2 and len(lines) == 1 and "Traceback" not in r.stderr, r.stderr
    assert TOKEN not in r.stderr + r.stdout


@pytest.mark.skipif(os.geteuid() != 0 or not Path("/dev/full").exists(), reason="needs root and /dev/full")
def test_csv_to_dev_full_is_one_line_and_keeps_the_device():
    """As root, the old writer renamed a regular file over /dev/full; now it writes in place and fails by name."""
    assert stat.S_ISCHR(os.stat("/dev/full").st_mode)
    code, out, err = invoke(["run", "rrs", "--set", "sets=1", "--csv", "/dev/full"])
    assert code == 2 and len(err) == 1 and "/dev/full" in err[0] and "No space left" in err[0], err
    assert stat.S_ISCHR(os.stat("/dev/full").st_mode)


def test_csv_to_a_fifo_and_to_standard_output(tmp_path, capfd):
    """A FIFO is written in place (a reader gets the CSV); '-' writes the CSV alone to standard output."""
    fifo = tmp_path / "ts.fifo"
    os.mkfifo(fifo)
    reader = subprocess.Popen(["cat", str(fifo)], stdout=subprocess.PIPE)
    code, _, err = invoke(["run", "half-cycle", "--csv", str(fifo)])
    data = reader.communicate(timeout=60)[0]
    assert code == 0 and err == [] and data.startswith(b"t_s,") and stat.S_ISFIFO(os.lstat(fifo).st_mode)
    assert main(["run", "half-cycle", "--csv", "-"]) == 0
    captured = capfd.readouterr()
    assert captured.out.startswith("t_s,") and "verdict: completed" in captured.err


def test_names_too_long_for_the_file_system(ws, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    long = "a" * 5000
    for args, needle in ((["run", long], "neither a scenario file nor a preset"), (["run", long + ".yaml"], "no such"),
                         (["run", "rrs", "--csv", long + ".csv"], "--csv"), (["run", "rrs", "--plots", long], "--plots"),
                         (["run", "rrs", "--set", "polar.table=" + long], "polar.table")):
        code, out, err = invoke(args)
        assert code == 2 and len(err) == 1 and needle in err[0], (args[:2], err)
    assert snapshot(tmp_path) == {}
