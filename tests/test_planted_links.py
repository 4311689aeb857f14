"""Planted links and special files beside every output: never written through, refused before the work.

Truth: the developers' guide ("never follow a link or open a special file that tetherwing did not create; side
files get the same checks as the output they belong to") and issue 20 (a link planted at ``x.points.jsonl``
replaced its target). The table lists, independently of the code, every file and folder each writing command
creates; for each one a symbolic link to a canary file (or folder), a folder where a file goes (a file where a
folder goes) and a FIFO are planted in turn. Each command must exit 2 with one stderr line naming the planted
path, before any simulation runs (the engines are replaced by ones that fail the test), and leave the canary
as it was. The same table is run again with the pre-work checks switched off: then the writer itself must
refuse (O_NOFOLLOW, O_EXCL, regular files only), again with one line and the canary intact.
"""

import io
import os
import stat
from contextlib import redirect_stderr, redirect_stdout
from pathlib import Path

import pytest

import tetherwing as tw
from tetherwing.cli.main import main
from tetherwing.engines import CompiledEngine, ScipyEngine

CANARY = b"CANARY: this file belongs to someone else\n"


def invoke(args):
    out, err = io.StringIO(), io.StringIO()
    with redirect_stdout(out), redirect_stderr(err):
        try:
            code = main([str(a) for a in args])
        except SystemExit as exc:
            code = exc.code
    lines = [ln for ln in err.getvalue().splitlines() if not ln.startswith("tetherwing: compiling")]
    return code, out.getvalue(), lines


SMALL_GIF = ["--sets", "1", "--max-frames", "2", "--dpi", "30", "--fps", "2"]
SWEEP = ["sweep", "half-cycle", "--vary", "beta1_deg=0:10:2", "--quiet"]
OPT = ["optimize", "half-cycle", "--vary", "beta2_deg=85:105", "--budget", "4", "--quiet"]
CURVE = ["power-curve", "half-cycle", "--wind", "4:6:2", "--quiet"]
ROBUST = ["robustness", "half-cycle", "--seeds", "2", "--quiet", "--set", "wind.duration_s=20"]

# (id, command line, [(planted path, kind)]): every file and folder the command writes; kind "file", "dir", or
# "stream": the output the user named, which may be a device or a FIFO (written in place, so a FIFO there is
# not refused; a link or a folder is)
TABLE = [
    ("run-csv", ["run", "half-cycle", "--timeseries", "ts.csv"],
     [("ts.csv", "stream"), ("ts.csv.meta.json", "file")]),
    ("run-parquet", ["run", "half-cycle", "--timeseries", "ts.parquet"], [("ts.parquet", "stream")]),
    ("run-plots", ["run", "half-cycle", "--plots", "figs"],
     [("figs", "dir"), ("figs/half-cycle_theta.png", "file"), ("figs/half-cycle_tension.png", "file")]),
    ("schema", ["schema", "--out", "s.json"], [("s.json", "stream")]),
    ("sweep-csv", SWEEP + ["--out", "s.csv"],
     [("s.csv", "file"), ("s.csv.lock", "file"), ("s.csv.sweep.json", "file"), ("s.csv.parts", "dir")]),
    ("sweep-parquet", SWEEP + ["--out", "s.parquet"],
     [("s.parquet", "file"), ("s.parquet.lock", "file"), ("s.parquet.parts", "dir")]),
    ("plot-sweep", ["plot-sweep", "{sweep}", "--x", "beta1_deg", "--out", "p.png"], [("p.png", "stream")]),
    ("optimize", OPT + ["--out", "o.yaml"],
     [("o.yaml", "file"), ("o.yaml.lock", "file"), ("o.evals.jsonl", "file"), ("o.json", "file"),
      ("o.history.csv", "file"), ("o.history.png", "file"), ("o.infeasible.yaml", "file")]),
    ("power-curve", CURVE + ["--out", "c.csv"],
     [("c.csv", "file"), ("c.csv.lock", "file"), ("c.points.jsonl", "file"), ("c.awesio.yaml", "file"),
      ("c.png", "file"), ("c.scenarios", "dir"), ("c.scenarios/4ms.yaml", "file"), ("c.scenarios/6ms.yaml", "file")]),
    ("power-curve-parquet", CURVE + ["--out", "c.parquet"], [("c.parquet", "file"), ("c.points.jsonl", "file")]),
    ("robustness", ROBUST + ["--out", "r.csv"],
     [("r.csv", "file"), ("r.csv.lock", "file"), ("r.csv.sweep.json", "file"), ("r.csv.parts", "dir"),
      ("r.png", "file")]),
    ("bridle-csv", ["bridle-table", "boom-variable", "--csv", "b.csv"], [("b.csv", "stream")]),
    ("bridle-plot", ["bridle-table", "boom-variable", "--plot", "b.png"], [("b.png", "stream")]),
    ("animate-gif", ["animate", "half-cycle", "--out", "a.gif"] + SMALL_GIF, [("a.gif", "stream")]),
    ("animate-html", ["animate", "half-cycle", "--out", "a.html"] + SMALL_GIF, [("a.html", "stream")]),
    ("reproduce", ["reproduce", "--quick", "--out", "rep"],
     [("rep", "dir"), ("rep/report.md", "file"), ("rep/report.html", "file"), ("rep/fig-2.9.png", "file")]),
]
PLANTS = ("link", "wrong-kind", "fifo")
CASES = [(name, args, path, kind, plant) for name, args, paths in TABLE for path, kind in paths for plant in PLANTS
         if not (plant == "fifo" and kind in ("dir", "stream"))]
IDS = [f"{c[0]}:{c[2]}:{c[4]}" for c in CASES]


@pytest.fixture(scope="module")
def sweep_file(tmp_path_factory):
    d = tmp_path_factory.mktemp("sweep")
    tw.sweep("half-cycle", {"beta1_deg": (0.0, 10.0, 2)}, out=d / "sweep.parquet")
    return d / "sweep.parquet"


def _plant(root, rel, kind, plant):
    """Plant ``plant`` at ``root/rel``; returns the canary (a file or folder outside ``root``) to watch."""
    target = root / rel
    target.parent.mkdir(parents=True, exist_ok=True)
    canary_dir = root.parent / (root.name + "-elsewhere")
    canary_dir.mkdir(exist_ok=True)
    if plant == "link":
        if kind == "dir":
            (canary_dir / "inside.txt").write_bytes(CANARY)
            os.symlink(canary_dir, target)
        else:
            (canary_dir / "canary.txt").write_bytes(CANARY)
            os.symlink(canary_dir / "canary.txt", target)
    elif plant == "wrong-kind":
        if kind == "dir":
            target.write_bytes(CANARY)
        else:
            target.mkdir()
            (target / "inside.txt").write_bytes(CANARY)
    else:
        os.mkfifo(target)
    return canary_dir


def _state(root):
    out = {}
    for dirpath, dirnames, filenames in os.walk(root):
        for name in dirnames + filenames:
            p = Path(dirpath) / name
            st = p.lstat()
            out[str(p.relative_to(root))] = (stat.S_IFMT(st.st_mode), p.read_bytes() if stat.S_ISREG(st.st_mode)
                                              else None)
    return out


@pytest.fixture
def no_work(monkeypatch):
    """Engines that fail the test if any simulation starts."""
    def refuse(self, plan, record=True):
        raise AssertionError("a simulation started before the outputs were checked")
    monkeypatch.setattr(CompiledEngine, "run", refuse)
    monkeypatch.setattr(ScipyEngine, "run", refuse)


def _check(case, tmp_path, monkeypatch, sweep_file):
    name, args, rel, kind, plant = case
    work = tmp_path / "work"
    work.mkdir()
    monkeypatch.chdir(work)
    canary = _plant(work, rel, kind, plant)
    before = _state(canary)
    planted = (work / rel).lstat()
    code, out, err = invoke([a.replace("{sweep}", str(sweep_file)) for a in args])
    assert code == 2, (code, err)
    assert len(err) == 1 and err[0].startswith("tetherwing: error: ") and "Traceback" not in err[0], err
    assert os.path.basename(rel) in err[0] or rel.split("/")[0] in err[0], err[0]
    assert _state(canary) == before, "the canary changed"
    now = (work / rel).lstat()
    assert (stat.S_IFMT(now.st_mode), now.st_ino) == (stat.S_IFMT(planted.st_mode), planted.st_ino), \
        "the planted file was replaced"
    return err[0]


@pytest.mark.parametrize("case", CASES, ids=IDS)
def test_refused_before_the_work(case, tmp_path, monkeypatch, sweep_file, no_work):
    _check(case, tmp_path, monkeypatch, sweep_file)


# the report takes 20 s (its writer is the same one); the infeasible scenario is not written by a feasible optimum
WRITER_CASES = [c for c in CASES if c[0] != "reproduce" and c[2] != "o.infeasible.yaml"]


@pytest.mark.slow
@pytest.mark.parametrize("case", WRITER_CASES, ids=[f"{c[0]}:{c[2]}:{c[4]}" for c in WRITER_CASES])
def test_the_writer_refuses_when_the_checks_are_skipped(case, tmp_path, monkeypatch, sweep_file):
    """A link planted while the work ran (here: the pre-work checks switched off) is refused by the writer."""
    from tetherwing.io import outputs
    monkeypatch.setattr(outputs, "check_side_file", lambda *a, **k: None)
    monkeypatch.setattr(outputs, "check_side_dir", lambda *a, **k: None)
    _check(case, tmp_path, monkeypatch, sweep_file)


def test_the_table_covers_every_writing_command():
    """Every command with an output option is in the table (a new one must be added to it)."""
    from tetherwing.cli.main import build_parser
    sub = next(a for a in build_parser()._actions if getattr(a, "choices", None) and "run" in a.choices)
    writing = {name for name, p in sub.choices.items()
               if any(set(act.option_strings) & {"--out", "--csv", "--plot", "--plots", "--timeseries"}
                      for act in p._actions)}
    from test_ocp_planted_links import TABLE as OCP_TABLE  # the commands that need the ocp extra
    assert writing == {c[1][0] for c in TABLE} | {c[1][0] for c in OCP_TABLE}


def test_a_device_or_fifo_the_user_names_is_still_written_in_place(tmp_path, monkeypatch):
    """The output itself may be a FIFO (or a link to a device): written in place, nothing replaced."""
    import subprocess
    monkeypatch.chdir(tmp_path)
    fifo = tmp_path / "pipe.csv"
    os.mkfifo(fifo)
    with open(tmp_path / "read.csv", "wb") as sink:  # the reader writes to a file: no pipe buffer to fill
        reader = subprocess.Popen(["cat", str(fifo)], stdout=sink)
        code, _, err = invoke(["bridle-table", "boom-variable", "--csv", str(fifo)])
        reader.wait(timeout=60)
    assert code == 0 and err == [] and (tmp_path / "read.csv").read_bytes().startswith(b"theta_deg")
    assert stat.S_ISFIFO(os.lstat(fifo).st_mode)
    os.symlink("/dev/null", tmp_path / "null.csv")
    code, _, err = invoke(["bridle-table", "boom-variable", "--csv", "null.csv"])
    assert code == 0 and err == [] and os.path.islink(tmp_path / "null.csv")


# -- the primitive itself -----------------------------------------------------------------------------------
def test_atomic_write_refuses_links_and_special_files(tmp_path):
    from tetherwing.errors import InputError
    from tetherwing.io import atomic_write_bytes
    canary = tmp_path / "canary"
    canary.write_bytes(CANARY)
    os.symlink(canary, tmp_path / "link")
    os.symlink(tmp_path / "nowhere", tmp_path / "dangling")
    (tmp_path / "dir").mkdir()
    os.mkfifo(tmp_path / "fifo")
    for name, needle in (("link", "symbolic link"), ("dangling", "symbolic link"), ("dir", "directory"),
                         ("fifo", "FIFO")):
        with pytest.raises(InputError, match=needle):
            atomic_write_bytes(tmp_path / name, b"x")
    assert canary.read_bytes() == CANARY and not (tmp_path / "nowhere").exists()
    assert os.path.islink(tmp_path / "link") and stat.S_ISFIFO(os.lstat(tmp_path / "fifo").st_mode)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["canary", "dangling", "dir", "fifo", "link"]  # no temp left


def test_atomic_write_replaces_a_regular_file_and_keeps_its_mode(tmp_path):
    from tetherwing.io import atomic_write_bytes
    f = tmp_path / "f"
    f.write_bytes(b"old")
    os.chmod(f, 0o640)
    hard = tmp_path / "hard"
    os.link(f, hard)  # another name of the old file keeps the old bytes: the new file is a new inode
    atomic_write_bytes(f, b"new")
    assert f.read_bytes() == b"new" and hard.read_bytes() == b"old" and stat.S_IMODE(f.stat().st_mode) == 0o640


def test_a_folder_swapped_for_a_link_after_it_was_made_is_refused(tmp_path):
    from tetherwing.errors import InputError
    from tetherwing.io import atomic_write_bytes, make_dir
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    d = make_dir(tmp_path / "out.scenarios")
    d.rmdir()
    os.symlink(elsewhere, d)  # swapped while the work ran
    with pytest.raises(InputError, match="symbolic link"):
        atomic_write_bytes(d / "10ms.yaml", b"x", own_dir=True)
    with pytest.raises(InputError, match="symbolic link"):
        make_dir(d)
    assert list(elsewhere.iterdir()) == []


def test_append_and_lock_never_open_a_link_or_a_fifo(tmp_path):
    from tetherwing.errors import InputError
    from tetherwing.io import exclusive, open_append
    canary = tmp_path / "canary"
    canary.write_bytes(CANARY)
    os.symlink(canary, tmp_path / "cp.jsonl")
    with pytest.raises(InputError, match="symbolic link"):
        open_append(tmp_path / "cp.jsonl")
    os.link(canary, tmp_path / "hard.jsonl")
    with pytest.raises(InputError, match="hard links"):
        open_append(tmp_path / "hard.jsonl")
    os.symlink(canary, tmp_path / "x.csv.lock")
    with pytest.raises(InputError, match="symbolic link"):
        with exclusive(tmp_path / "x.csv"):
            pass
    os.mkfifo(tmp_path / "y.csv.lock")
    with pytest.raises(InputError, match="FIFO"):
        with exclusive(tmp_path / "y.csv"):
            pass
    assert canary.read_bytes() == CANARY
