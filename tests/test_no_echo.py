"""Errors quote no content: a canary planted in every kind of input never appears in stdout or stderr.

Truth: the developers' guide ("one line naming the parameter and the accepted range, never echoing the user's
own text beyond a short schema-defined key") and issue 20 (a wind file's header token was echoed; a 100 000-
character --set value was echoed twice). The canary is a short identifier on purpose: the old rule let short
names through. Each command line below must be refused (exit 2, one stderr line, no traceback) without the
canary anywhere in what the command printed; where the input comes from a file, the message must name the file.
"""

import io
import json
from contextlib import redirect_stderr, redirect_stdout

import pytest

import tetherwing as tw
from tetherwing.cli.main import main

C = "CANARYZQXSECRET"
LONG = "Q" * 100_000


def invoke(args):
    out, err = io.StringIO(), io.StringIO()
    with redirect_stdout(out), redirect_stderr(err):
        try:
            code = main([str(a) for a in args])
        except SystemExit as exc:
            code = exc.code
    lines = [ln for ln in err.getvalue().splitlines() if not ln.startswith("tetherwing: compiling")]
    return code, out.getvalue(), lines


@pytest.fixture(scope="module")
def ws(tmp_path_factory):
    d = tmp_path_factory.mktemp("canary")
    rrs = tw.load_preset("rrs").to_yaml()

    def w(name, text):
        (d / name).write_text(text, encoding="utf-8")
    w("topkey.yaml", rrs + f"{C}: 1\n")
    w("sectionkey.yaml", rrs.replace("wing:\n", f"wing:\n  {C}: 1\n", 1))
    w("value.yaml", rrs.replace("  mass_kg: ", f"  mass_kg: {C} #", 1))
    w("system.yaml", rrs.replace('system: "tethered-wing"', f"system: {C}", 1))
    w("kind.yaml", rrs.replace('  kind: "set"', f"  kind: {C}", 1))
    w("choice.yaml", rrs.replace('  engine: "compiled"', f"  engine: {C}", 1))
    w("model.yaml", rrs.replace('  model: "steady"', f"  model: {C}", 1))
    w("dupkey.yaml", f"system: tethered-wing\nschedule: {{kind: set}}\nwing: {{{C}: 1, {C}: 2}}\n")
    w("listvalue.yaml", rrs.replace("  mass_kg: ", f"  mass_kg: [{C}] #", 1))
    w("polar-header.csv", f"alpha_deg,{C},cd\n0,0,0.01\n360,0,0.01\n")
    w("polar-cell.csv", f"alpha_deg,cl,cd\n0,{C},0.01\n360,0,0.01\n")
    w("wind-header.csv", f"t_s,{C}\n0,8\n")
    w("wind-cell.csv", f"t_s,speed_m_s\n0,{C}\n")
    w("wind-extra.csv", f"t_s,speed_m_s,{C}\n0,8,1\n")
    w("hist-header.csv", f"{C},hours\n5,10\n")
    w("hist-cell.csv", f"speed_m_s,hours\n5,{C}\n")
    return d


W = "{ws}"
PC = ["power-curve", "half-cycle", "--wind", "4:6:2", "--quiet"]
CASES = [
    ("scenario-top-key", ["run", W + "/topkey.yaml"], "topkey.yaml"),
    ("scenario-section-key", ["run", W + "/sectionkey.yaml"], "sectionkey.yaml"),
    ("scenario-value", ["run", W + "/value.yaml"], "value.yaml"),
    ("scenario-system", ["run", W + "/system.yaml"], "system.yaml"),
    ("scenario-kind", ["run", W + "/kind.yaml"], "kind.yaml"),
    ("scenario-choice", ["run", W + "/choice.yaml"], "choice.yaml"),
    ("scenario-wind-model", ["run", W + "/model.yaml"], "model.yaml"),
    ("scenario-duplicate-key", ["run", W + "/dupkey.yaml"], "dupkey.yaml"),
    ("scenario-list-value", ["run", W + "/listvalue.yaml"], "listvalue.yaml"),
    ("set-unknown-key", ["run", "rrs", "--set", f"{C}=1"], None),
    ("set-unknown-leaf", ["run", "rrs", "--set", f"wing.{C}=1"], None),
    ("set-unknown-section", ["run", "rrs", "--set", f"{C}.mass_kg=1"], None),
    ("set-value", ["run", "rrs", "--set", f"wing.mass_kg={C}"], None),
    ("set-choice", ["run", "rrs", "--set", f"solver.engine={C}"], None),
    ("set-no-equals", ["run", "rrs", "--set", C], None),
    ("set-lift-column", ["run", "rrs", "--set", f"polar.lift_column={C}"], None),
    ("set-long-lift-column", ["run", "rrs", "--set", f"polar.lift_column={LONG}"], None),
    ("set-long-value", ["run", "rrs", "--set", f"wing.mass_kg={LONG}"], None),
    ("set-long-key", ["run", "rrs", "--set", f"{LONG}=1"], None),
    ("polar-header", ["run", "rrs", "--set", f"polar.table={W}/polar-header.csv"], "polar-header"),
    ("polar-cell", ["run", "rrs", "--set", f"polar.table={W}/polar-cell.csv"], "polar-cell"),
    ("wind-header", ["run", "rrs", "--set", "wind.model=file", "--set", f"wind.file={W}/wind-header.csv"],
     "wind-header.csv"),
    ("wind-cell", ["run", "rrs", "--set", "wind.model=file", "--set", f"wind.file={W}/wind-cell.csv"],
     "wind-cell.csv"),
    ("wind-extra-column", ["run", "rrs", "--set", "wind.model=file", "--set", f"wind.file={W}/wind-extra.csv"],
     "wind-extra.csv"),
    ("histogram-header", PC + ["--wind-histogram", W + "/hist-header.csv"], "hist-header.csv"),
    ("histogram-cell", PC + ["--wind-histogram", W + "/hist-cell.csv"], "hist-cell.csv"),
    ("vary-key", ["sweep", "half-cycle", "--vary", f"{C}=0:1:2"], None),
    ("vary-start", ["sweep", "half-cycle", "--vary", f"beta1_deg={C}:1:2"], None),
    ("vary-n", ["sweep", "half-cycle", "--vary", f"beta1_deg=0:1:{C}"], None),
    ("vary-long", ["sweep", "half-cycle", "--vary", LONG], None),
    ("optimize-vary-key", ["optimize", "half-cycle", "--vary", f"{C}=0:1"], None),
    ("optimize-vary-bounds", ["optimize", "half-cycle", "--vary", f"beta2_deg=0:{C}"], None),
    ("constraint-quantity", ["optimize", "half-cycle", "--vary", "beta2_deg=85:105", "--constraint", f"{C}<=3"],
     None),
    ("constraint-bound", ["optimize", "half-cycle", "--vary", "beta2_deg=85:105", "--constraint",
                          f"tension_max_N<={C}"], None),
    ("objective", ["optimize", "half-cycle", "--vary", "beta2_deg=85:105", "--objective", C], None),
    ("curve-objective", PC + ["--objective", C], None),
    ("curve-constraint", PC + ["--vary", "beta2_deg=85:105", "--constraint", f"{C}>=1"], None),
    ("wind", ["power-curve", "half-cycle", "--wind", C], None),
    ("weibull", PC + ["--weibull", C], None),
    ("weibull-pair", PC + ["--weibull", f"{C},{C}"], None),
    ("rayleigh", PC + ["--rayleigh", C], None),
    ("engine", ["run", "rrs", "--engine", C], None),
    ("metric", ["run", "rrs", "--metric", C], None),
    ("unrecognized", ["run", "rrs", C], None),
    ("unrecognized-option", ["run", "rrs", f"--{C}"], None),
    ("int-option", ["sweep", "half-cycle", "--vary", "beta1_deg=0:1:2", "--workers", C], None),
    ("float-option", ["robustness", "half-cycle", "--turbulence-intensity", C], None),
    ("dt", ["run", "rrs", "--dt", C, "--csv", "-"], None),
    ("speed", ["animate", "rrs", "--out", "x.gif", "--speed", C], None),
    ("fps", ["animate", "rrs", "--out", "x.gif", "--fps", C], None),
    ("command", [C], None),
    ("preset", ["show", C], None),
    ("plot-sweep-x", ["plot-sweep", "{sweep}", "--x", C + "2"], None),
]


@pytest.fixture(scope="module")
def sweep_file(tmp_path_factory):
    d = tmp_path_factory.mktemp("sw")
    frame = tw.sweep("half-cycle", {"beta1_deg": (0.0, 10.0, 2)})
    frame[C] = 1.0  # a column of the file's own: the file may not be what it claims
    frame.to_csv(d / "s.csv", index=False)
    return d / "s.csv"


@pytest.mark.parametrize("case", CASES, ids=[c[0] for c in CASES])
def test_no_input_is_quoted(case, ws, sweep_file, tmp_path, monkeypatch):
    name, args, file_named = case
    monkeypatch.chdir(tmp_path)
    args = [a.replace(W, str(ws)).replace("{sweep}", str(sweep_file)) for a in args]
    code, out, err = invoke(args)
    assert code == 2, (code, err)
    assert len(err) == 1 and err[0].startswith("tetherwing: error: ") and "Traceback" not in err[0], err
    assert C not in out + err[0] and "QQQQQQQQQQ" not in out + err[0], err[0]
    assert len(err[0]) < 1500, len(err[0])
    if file_named:
        assert file_named in err[0], err[0]


def test_checkpoint_lines_are_not_quoted(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    args = ["power-curve", "half-cycle", "--wind", "4:6:2", "--quiet", "--out", "c.csv"]
    assert invoke(args)[0] == 0
    lines = (tmp_path / "c.points.jsonl").read_text().splitlines()
    for bad in (C, json.dumps({"row": {"wind_speed_m_s": C}, "updates": None}), json.dumps({C: 1})):
        (tmp_path / "c.points.jsonl").write_text("\n".join([lines[0], bad, *lines[2:]]) + "\n")
        code, out, err = invoke(args + ["--resume"])
        assert code == 2 and len(err) == 1 and "line 2" in err[0] and C not in out + err[0], err


def test_a_scenario_file_error_names_the_file_line_and_column(tmp_path):
    lines = tw.load_preset("rrs").to_yaml().splitlines()
    n = next(i for i, ln in enumerate(lines) if ln.startswith("  mass_kg:"))
    lines[n] = "  mass_kg:   -1"
    f = tmp_path / "s.yaml"
    f.write_text("\n".join(lines) + "\n")
    code, _, err = invoke(["run", str(f)])
    assert code == 2 and err[0] == (f"tetherwing: error: {f}, line {n + 1}, column 14: wing.mass_kg: -1.0 is out of "
                                    "range; expected a finite number in [0.0001, 1e+06] [kg]")
