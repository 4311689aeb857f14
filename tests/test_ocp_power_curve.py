"""power-curve --method ocp: a point of the curve is the optimal-control solve at that speed, the ideal model's
similarity P ~ V^3 holds with the bounds scaled, failed solves are rows with their verdict, resume gives the same
curve without solving again, and the command's errors are one line."""

import json
import math

import numpy as np
import pytest
from conftest import require_ocp

import tetherwing as tw
from tetherwing.cli.main import main as cli

RRS = tw.load_preset("rrs")
BOUNDS = dict(reel_speed_max_m_s=12.0, length_min_m=50.0, length_max_m=400.0, tension_min_N="free")


def settings(**kw):
    from tetherwing.ocp.settings import OcpSettings

    return OcpSettings(**dict(dict(intervals=30, starts=1, **BOUNDS), **kw))


@pytest.fixture(scope="module")
def curve(tmp_path_factory):
    require_ocp()
    from tetherwing.ocp.power_curve import ocp_power_curve

    cp = tmp_path_factory.mktemp("curve") / "rrs.points.jsonl"
    return ocp_power_curve(RRS, [10.0, 11.0], settings(), checkpoint=cp), cp


def test_a_curve_point_is_the_optimal_control_solve_there(curve):
    from tetherwing.ocp.solve import solve_periodic

    c, _ = curve
    assert all(r["feasible"] and r["verdict"] == "optimal" for r in c.rows)
    # the scenario's own speed: the same problem as optimal-control's, so the same numbers
    single = solve_periodic(RRS, settings(), compare=False)
    assert c.rows[0]["power_W"] == single.average_power_W and c.rows[0]["period_s"] == single.period_s
    assert c.rows[0]["schedule_power_W"] == pytest.approx(tw.run(RRS).average_power_W, rel=1e-12)
    # the next speed, warm-started from the first's optimum scaled: an optimum of optimal-control's problem there
    # (optimal-control --init with the curve's solution at 11 m/s stays on it), and no worse than the solve from
    # the scenario's own cycle at 11 m/s (IPOPT finds local optima: the neighbour's may be another one)
    at_11 = RRS.with_updates({"wind.speed_m_s": 11.0})
    again = solve_periodic(at_11, settings(), init=(c.solutions[11.0], "the curve's point"), compare=False)
    assert again.average_power_W == pytest.approx(c.rows[1]["power_W"], rel=1e-8)
    assert again.best_start.iterations <= 10
    assert c.rows[1]["best_start"] == "previous solution"
    cold = solve_periodic(at_11, settings(), compare=False)
    assert c.rows[1]["power_W"] >= cold.average_power_W * (1 - 1e-6)


def test_similarity_P_scales_as_V_cubed_with_scaled_bounds():
    """The ideal model with the tension free: V -> k V with reel speed and bridle rate bounds times k maps every
    motion onto one with time / k, so the optimum's power is k^3 times and its period 1 / k times, to the
    solver's tolerance (the warm start from the neighbour scaled lands on the image of its optimum)."""
    require_ocp()
    from tetherwing.ocp.power_curve import ocp_power_curve

    c = ocp_power_curve(RRS, [8.0, 10.0, 12.5], settings(), scale_bounds=True)
    p = np.array(c.power_W)
    v = np.array(c.speeds_m_s)
    period = np.array([r["period_s"] for r in c.rows])
    np.testing.assert_allclose(p / v ** 3, p[1] / 1000.0, rtol=1e-6)
    # the period is a flat direction at the optimum (the power is stationary in it): IPOPT's tolerance on the
    # objective fixes it only to about its square root
    np.testing.assert_allclose(period * v, period[1] * 10.0, rtol=1e-4)
    # the bounds scaled: at 12.5 m/s the reel speed may reach 15 m/s
    assert c.solutions[12.5]["bounds"]["reel_speed_max_m_s"] == pytest.approx(15.0)


def test_scale_bounds_refused_on_a_realistic_system():
    require_ocp()
    from tetherwing.errors import InputError
    from tetherwing.ocp.power_curve import ocp_power_curve

    with pytest.raises(InputError) as exc:
        ocp_power_curve(tw.load_preset("rrs-realistic-tuned"), [9.0, 10.0], settings(tension_min_N=0.0),
                        scale_bounds=True)
    assert "\n" not in str(exc.value) and "--scale-bounds" in str(exc.value)


def test_failed_solves_are_rows_with_their_verdict():
    require_ocp()
    from tetherwing.ocp.power_curve import ocp_power_curve

    c = ocp_power_curve(RRS, [10.0, 11.0], settings(max_iterations=2))
    assert [r["verdict"] for r in c.rows] == ["max_iterations", "max_iterations"]
    assert all(not r["feasible"] and math.isnan(r["power_W"]) and r["reason"] for r in c.rows)
    assert c.solutions == {}


def test_resume_gives_the_same_curve_without_solving(curve, monkeypatch):
    from tetherwing.ocp import power_curve as module
    from tetherwing.ocp import solve

    c, cp = curve
    monkeypatch.setattr(solve, "solve_periodic", lambda *a, **k: pytest.fail("solved again on resume"))
    again = module.ocp_power_curve(RRS, [10.0, 11.0], settings(), checkpoint=cp, resume=True)
    assert again.rows == c.rows
    lines = cp.read_text().splitlines()
    assert json.loads(lines[0])["format"] == module.FORMAT and len(lines) == 3
    from tetherwing.errors import InputError

    with pytest.raises(InputError) as exc:
        module.ocp_power_curve(RRS, [10.0, 12.0], settings(), checkpoint=cp, resume=True)
    assert "\n" not in str(exc.value) and "another power curve" in str(exc.value)


def test_power_curve_ocp_command_writes_its_files(tmp_path, capsys):
    require_ocp()
    out = tmp_path / "curve.csv"
    code = cli(["power-curve", "rrs", "--method", "ocp", "--wind", "10:11:2", "--intervals", "30", "--starts", "1",
                "--reel-speed-max", "12", "--length-min", "50", "--length-max", "400", "--tension-min", "free",
                "--out", str(out), "--weibull", "2,8", "--quiet"])
    text = capsys.readouterr().out
    assert code == 0
    assert "annual energy in Weibull" in text and "the optimum" in text and "the schedule" in text
    for suffix in (".csv", ".awesio.yaml", ".png", ".points.jsonl"):
        assert out.with_suffix(suffix).exists(), suffix
    saved = sorted(p.name for p in out.with_suffix(".solutions").iterdir())
    assert saved == ["10ms.json", "11ms.json"]
    data = json.loads((out.with_suffix(".solutions") / "10ms.json").read_text())
    assert data["format"] == "tetherwing-optimal-control/1" and "full_period" in data


@pytest.mark.parametrize("argv, words", [
    (["--method", "ocp", "--vary", "beta1_deg=50:80"], "--vary: an option of --method schedule"),
    (["--intervals", "30"], "--intervals: an option of --method ocp"),
    (["--method", "ocp", "--intervals", "2"], "--intervals"),
    (["--method", "ocp", "--tension-min", "0"], "--reel-accel-max"),
])
def test_power_curve_ocp_bad_input_is_one_line(argv, words, capsys):
    require_ocp()
    code = cli(["power-curve", "rrs", "--wind", "9:11:3", *argv, "--quiet"])
    err = capsys.readouterr().err
    lines = err.strip().splitlines()
    assert code == 2 and len(lines) == 1 and words in lines[0], err


def test_power_curve_ocp_without_casadi_is_one_line(capsys, monkeypatch):
    import tetherwing.ocp as ocp

    monkeypatch.setattr(ocp, "casadi_available", lambda: False)
    code = cli(["power-curve", "rrs", "--method", "ocp", "--wind", "9:11:3"])
    lines = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and len(lines) == 1 and 'pip install "tetherwing[ocp]"' in lines[0]


@pytest.mark.parametrize("tamper", ["not json", '{"row": {}, "solution": null}', "[1, 2]",
                                    "solution-of-text", "speed-not-in-curve"])
def test_a_tampered_checkpoint_is_one_line_naming_the_file_and_line(curve, tmp_path, tamper):
    """The checkpoint is read like a file the user names: a line that is not a point of this curve is refused."""
    import json

    from tetherwing.errors import InputError
    from tetherwing.ocp.power_curve import ocp_power_curve

    _, cp = curve
    lines = cp.read_text().splitlines()
    rec = json.loads(lines[1])
    if tamper == "solution-of-text":
        rec["solution"] = {"full_period": {"t_s": "x"}}
        bad = json.dumps(rec)
    elif tamper == "speed-not-in-curve":
        rec["row"]["wind_speed_m_s"] = 10.5
        bad = json.dumps(rec)
    else:
        bad = tamper
    copy = tmp_path / "c.points.jsonl"
    copy.write_text("\n".join([lines[0], bad] + lines[2:]) + "\n")
    with pytest.raises(InputError) as exc:
        ocp_power_curve(RRS, [10.0, 11.0], settings(), checkpoint=copy, resume=True)
    assert "\n" not in str(exc.value) and str(copy) in str(exc.value) and "line 2" in str(exc.value)
    copy.write_text("\n".join(lines) + "\n" + lines[1][:40])  # a line cut by an interruption: recomputed, no error
    ocp_power_curve(RRS, [10.0, 11.0], settings(), checkpoint=copy, resume=True)
