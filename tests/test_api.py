"""One API: every entry point takes a preset name, a path, a mapping or a Scenario, and keeps one convention.

Truth: issue 20 (tw.run("rrs") raised AttributeError while tw.sweep("rrs", ...) took a preset name; a scenario
written by optimize --out with a relative polar path failed to run elsewhere; optimize, power-curve and
robustness had different default objectives) and the docstrings of each entry point, whose examples are run here.
"""

import doctest
import importlib
import io
import os
import shutil
from contextlib import redirect_stderr, redirect_stdout
from pathlib import Path

import pytest

import tetherwing as tw
from tetherwing.cli.main import main


def _forms(tmp_path):
    """The half-cycle preset in each form an entry point takes."""
    path = tmp_path / "hc.yaml"
    path.write_text(tw.load_preset("half-cycle").to_yaml())
    return {"name": "half-cycle", "path": str(path), "pathlike": path, "mapping": tw.load_preset("half-cycle").data,
            "scenario": tw.load_preset("half-cycle")}


def test_run_takes_every_form(tmp_path):
    powers = {k: tw.run(v, record=False).average_power_W for k, v in _forms(tmp_path).items()}
    assert len(set(powers.values())) == 1 and powers["name"] == pytest.approx(4.3165, abs=1e-4)


@pytest.mark.parametrize("call", [
    lambda s: tw.sweep(s, {"beta1_deg": (0.0, 10.0, 2)})["average_power_W"].tolist(),
    lambda s: tw.power_curve(s, [4.0, 5.0]).power_W,
    lambda s: tw.optimize(s, {"beta2_deg": (90.0, 100.0)}, budget=6, seed=2).value,
    lambda s: tw.robustness(s, turbulence_intensity=0.05, seeds=2).summary["mean_W"],
    lambda s: tw.analyze(s, with_basin=False).verdict,
], ids=["sweep", "power_curve", "optimize", "robustness", "analyze"])
def test_every_entry_point_takes_every_form(call, tmp_path):
    got = {k: call(v) for k, v in _forms(tmp_path).items()}
    assert all(v == got["name"] for v in got.values()), got


def test_the_entry_points_are_functions_whatever_is_imported():
    """tw.power_curve was the package tetherwing.power_curve once the CLI (or anything) had imported it."""
    import tetherwing.cli.main  # noqa: F401  imports the energy-yield package tetherwing.power_curve
    import tetherwing.power_curve.aep  # noqa: F401
    for name in ENTRY_POINTS:
        assert callable(getattr(tw, name if name != "run_scenario" else "run")), name


def test_a_bad_form_is_one_line():
    for bad in (3, None, ["rrs"], b"rrs"):
        with pytest.raises(tw.InputError, match="expected a preset name, the path of a scenario file"):
            tw.run(bad)


MODULES = ["tetherwing.simulation", "tetherwing.sweep", "tetherwing.optimize", "tetherwing.analysis",
           "tetherwing.optimize.power_curve", "tetherwing.analysis.robustness", "tetherwing.scenario.presets"]
ENTRY_POINTS = {"run_scenario": tw.run, "sweep": tw.sweep, "optimize": tw.optimize, "analyze": tw.analyze,
                "power_curve": tw.power_curve, "robustness": tw.robustness, "as_scenario": tw.as_scenario}


def test_every_entry_point_documents_parameters_returns_and_an_example():
    for name, fn in ENTRY_POINTS.items():
        doc = fn.__doc__ or ""
        for section in ("Parameters\n", "Returns\n", "Examples\n", ">>> "):
            assert section in doc, (name, section)
        assert "scenario" in doc.split("Returns")[0], name


@pytest.mark.parametrize("module", MODULES)
def test_the_examples_in_the_docstrings_run(module, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    mod = importlib.import_module(module)
    failures, tried = doctest.testmod(mod, optionflags=doctest.ELLIPSIS)
    assert failures == 0


def _cli(args):
    out, err = io.StringIO(), io.StringIO()
    with redirect_stdout(out), redirect_stderr(err):
        code = main([str(a) for a in args])
    return code, out.getvalue(), err.getvalue()


@pytest.fixture
def my_polar(tmp_path):
    """The built-in polar copied to a CSV file of the user's, in a folder of its own."""
    from importlib import resources
    work = tmp_path / "work"
    work.mkdir()
    text = resources.files("tetherwing.data").joinpath("naca0015_table_b1.csv").read_text()
    (work / "my.csv").write_text(text)
    return work


def test_a_scenario_written_by_optimize_runs_from_anywhere(my_polar, tmp_path, monkeypatch):
    monkeypatch.chdir(my_polar)
    code, out, err = _cli(["optimize", "half-cycle", "--set", "polar.table=my.csv", "--vary", "beta2_deg=90:100",
                           "--budget", "6", "--quiet", "--out", "d/x.yaml"])
    assert code == 0, err
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    monkeypatch.chdir(elsewhere)
    written = my_polar / "d" / "x.yaml"
    assert str(my_polar / "my.csv") in written.read_text()
    res = tw.run(written, record=False)
    direct = tw.run(tw.load_preset("half-cycle").with_updates(
        {"polar.table": str(my_polar / "my.csv"), **tw.load_scenario(written).data["schedule"]}), record=False)
    assert res.completed and res.average_power_W == direct.average_power_W
    code, out, err = _cli(["run", str(written)])
    assert code == 0, err


def test_the_scenarios_of_a_power_curve_run_from_anywhere(my_polar, tmp_path, monkeypatch):
    monkeypatch.chdir(my_polar)
    code, out, err = _cli(["power-curve", "half-cycle", "--set", "polar.table=my.csv", "--wind", "4:5:2", "--quiet",
                           "--out", "d/c.csv"])
    assert code == 0, err
    shutil.move(str(my_polar / "d"), str(tmp_path / "moved"))  # the folder moved elsewhere too
    monkeypatch.chdir(tmp_path)
    for f in sorted((tmp_path / "moved" / "c.scenarios").iterdir()):
        assert tw.run(f, record=False).completed


def test_a_scenario_from_a_file_keeps_paths_relative_to_that_file(my_polar, tmp_path, monkeypatch):
    """A scenario file naming my.csv beside it: written out again, the path is the file's, made absolute."""
    (my_polar / "s.yaml").write_text(tw.load_preset("half-cycle").with_updates({"polar.table": str(my_polar / "my.csv")})
                                     .to_yaml().replace(str(my_polar / "my.csv"), "my.csv"))
    monkeypatch.chdir(tmp_path)
    sc = tw.load_scenario(my_polar / "s.yaml")
    assert sc.data["polar"]["table"] == "my.csv"
    assert sc.self_contained().data["polar"]["table"] == str((my_polar / "my.csv").resolve())
    assert tw.load_preset("rrs").self_contained() is not None and tw.load_preset("rrs").self_contained().data == \
        tw.load_preset("rrs").data  # a built-in polar stays a name


def test_one_default_objective_said_in_every_help():
    from tetherwing.analysis.robustness import robustness
    from tetherwing.optimize import optimize
    from tetherwing.optimize.power_curve import power_curve
    from tetherwing.results import DEFAULT_OBJECTIVE
    import inspect
    for fn in (optimize, power_curve, robustness):
        assert inspect.signature(fn).parameters["objective"].default == DEFAULT_OBJECTIVE == "average_power_electrical_W"
    for command in ("optimize", "power-curve", "robustness"):
        out = io.StringIO()
        with redirect_stdout(out), pytest.raises(SystemExit):
            main([command, "--help"])
        text = " ".join(out.getvalue().split())
        assert "default average_power_electrical_W: the electrical average power where a winch is modelled, the " \
               "mechanical one otherwise" in text, command


def test_the_default_objective_is_the_electrical_power_where_a_winch_is_modelled():
    """rrs-realistic-tuned (a winch): robustness summarises its electrical power, not the mechanical one."""
    res = tw.robustness("rrs-realistic-tuned", turbulence_intensity=0.0, seeds=2)
    steady = tw.run("rrs-realistic-tuned", record=False)
    assert res.steady_power_W == steady.average_power("electrical") != steady.average_power("accurate")
