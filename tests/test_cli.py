"""Command-line behaviour: exit codes, one-line errors without tracebacks, JSON, show -> run.

Truth: the interface contract (exit 0 completed, 1 ran but did not complete, 2 bad input).
"""

import json
import subprocess
import sys

import pytest

from tetherwing.cli.main import main


def cli(*args, cwd=None):
    return subprocess.run([sys.executable, "-m", "tetherwing.cli.main", *args], capture_output=True, text=True,
                          cwd=cwd, timeout=600)


def test_run_json_fields(capsys):
    assert main(["run", "rrs", "--set", "sets=1", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    for key in ("system", "completed", "failure", "metric", "average_power_W", "sets", "phases", "loyd_ratio"):
        assert key in d
    assert d["system"] == "tethered-wing" and d["completed"] is True and d["failure"] is None
    assert d["metric"] == "accurate"
    s = d["sets"][0]
    assert set(s) >= {"average_power_W", "energy_J", "duration_s"}
    assert s["average_power_W"] == d["average_power_W"]
    p = d["phases"][0]
    assert set(p) >= {"name", "beta_deg", "reel_speed_m_s", "t_start_s", "t_end_s", "energy_J"}
    assert d["loyd_ratio"] == pytest.approx(d["average_power_W"] / d["loyd_limit_W"])


def test_metric_thesis_changes_the_headline(capsys):
    main(["run", "rrs", "--set", "sets=1", "--json", "--metric", "thesis"])
    d = json.loads(capsys.readouterr().out)
    assert d["metric"] == "thesis"
    assert d["average_power_W"] == d["average_power_thesis_W"] != d["average_power_accurate_W"]


def test_boom_json_has_cycles(capsys):
    assert main(["run", "boom-fixed", "--set", "cycles=1", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert "cycles" in d and len(d["cycles"]) == 1


def test_incomplete_run_exits_1(capsys):
    assert main(["run", "clrs"]) == 1
    out = capsys.readouterr().out
    assert "DID NOT COMPLETE" in out and "stalled" in out


def test_text_summary(capsys):
    assert main(["run", "rrs", "--set", "sets=1"]) == 0
    out = capsys.readouterr().out
    for needle in ("verdict: completed", "average power", "Loyd ratio", "tension:", "P thesis [W]", "duration [s]"):
        assert needle in out


@pytest.mark.parametrize("args,needle", [
    (["run", "no-such-preset"], "neither a scenario file nor a preset"),
    (["run", "missing.yaml"], "no such scenario file"),
    (["run", "rrs", "--set", "beta1_deg"], "expected KEY=VALUE"),
    (["run", "rrs", "--set", "beta9_deg=3"], "(9 characters): unknown key for a tethered-wing scenario; did you "
                                             "mean 'beta5_deg'?"),
    (["run", "rrs", "--set", "wing.mass_kg=-2"], "wing.mass_kg: -2.0 is out of range"),
    (["run", "rrs", "--set", "nosuchkey=3"], "`tetherwing parameters` lists the keys"),
    (["run", "rrs", "--metric", "fast"], "invalid choice"),
    # a wrong word that is part of a choice is named by its length, the choices stay as they are
    (["sweep", "rrs", "--vary", "beta1_deg=60:70:3", "--executor", "thread"],
     "invalid choice: (6 characters) (choose from 'auto', 'local', 'threads', 'dask')"),
    (["run"], "the following arguments are required"),
    (["sweep", "rrs", "--vary", "beta1_deg=60:70:3", "--workers", "abc"], "--workers: invalid int value"),
    (["no-such-command"], "invalid choice"),
    (["show", "nope"], "unknown preset (4 characters); presets: boom-fixed"),
])
def test_bad_input_exits_2_with_one_line(args, needle):
    r = cli(*args)
    assert r.returncode == 2, r.stderr
    assert needle in r.stderr
    assert "Traceback" not in r.stderr
    # one line in all (argparse's usage block included); the first-use compile notice aside
    lines = [ln for ln in r.stderr.splitlines() if not ln.startswith("tetherwing: compiling")]
    assert len(lines) == 1 and lines[0].startswith("tetherwing: error"), r.stderr


def test_bad_file(tmp_path):
    f = tmp_path / "bad.yaml"
    f.write_text("system: tethered-wing\nschedule: {kind: set}\nwing: {mass_kg: 1, span_m: 1, chord_m: 0.2, "
                 "colour: red}\n")
    r = cli("run", str(f))
    assert r.returncode == 2
    assert "bad.yaml, line 3, column 45: wing.(6 characters): unknown key" in r.stderr and "Traceback" not in r.stderr


def test_show_then_run_gives_the_presets_numbers(tmp_path, capsys):
    assert main(["show", "rrs"]) == 0
    text = capsys.readouterr().out
    f = tmp_path / "mine.yaml"
    f.write_text(text)
    main(["run", "rrs", "--set", "sets=1", "--json"])
    a = json.loads(capsys.readouterr().out)
    main(["run", str(f), "--set", "sets=1", "--json"])
    b = json.loads(capsys.readouterr().out)
    assert a["average_power_W"] == b["average_power_W"]
    assert a["phases"] == b["phases"]


def test_presets_one_line_each(capsys):
    assert main(["presets"]) == 0
    lines = capsys.readouterr().out.strip().splitlines()
    assert [ln.split()[0] for ln in lines] == ["boom-fixed", "boom-variable", "clrs", "clrs-tuned",
                                               "clrs-tuned-realistic", "clrs-tuned-realistic-tuned", "half-cycle",
                                               "rrs", "rrs-realistic", "rrs-realistic-tuned", "rrs-vertical"]


@pytest.mark.slow
def test_plots_and_csv(tmp_path, capsys):
    assert main(["run", "rrs", "--set", "sets=1", "--plots", str(tmp_path / "figs"), "--csv",
                 str(tmp_path / "ts.csv")]) == 0
    pngs = sorted(p.name for p in (tmp_path / "figs").glob("*.png"))
    assert "rrs_phase_plane.png" in pngs and "rrs_tension.png" in pngs and "rrs_alpha.png" in pngs and len(pngs) == 13
    header = (tmp_path / "ts.csv").read_text().splitlines()[0]
    for col in ("t_s", "theta_deg", "theta_dot_rad_s", "length_m", "beta_deg", "power_W", "tension_N",
                "apparent_wind_m_s"):
        assert col in header


def test_parameters_doc_is_current():
    """docs/parameters.md is generated from the schema; this fails when someone edits one and not the other."""
    from pathlib import Path

    from tetherwing.scenario import parameters_markdown
    doc = Path(__file__).resolve().parents[1] / "docs" / "parameters.md"
    assert doc.read_text(encoding="utf-8") == parameters_markdown()
