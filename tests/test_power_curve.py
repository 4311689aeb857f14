"""Power curves, annual energy and turbulence robustness: the commands and their library.

Truth: a power-curve point is the run at that speed (the curve adds no physics); the annual
energy of a constant curve is P x 8766 h; the optimiser's point is feasible and not worse than
the scenario it started from; resume gives the same rows; bad input is one line and exit 2.
"""

import json
import math

import numpy as np
import pandas as pd
import pytest

import tetherwing as tw
from tetherwing.analysis.robustness import robustness
from tetherwing.cli.main import main as cli
from tetherwing.optimize.power_curve import power_curve, wind_speeds
from tetherwing.power_curve import Weibull, annual_energy

RRS = tw.load_preset("rrs").with_updates({"sets": 1, "cycles_per_set": 2})


def test_a_power_curve_point_is_the_run_at_that_speed():
    curve = power_curve(RRS, [9.0, 10.0])
    at10 = tw.run(RRS, record=False)
    row = curve.rows[1]
    assert row["wind_speed_m_s"] == 10.0 and row["feasible"]
    assert row["power_W"] == at10.average_power()
    assert row["loyd_limit_W"] == at10.loyd_limit_W
    at9 = tw.run(RRS.with_updates({"wind.speed_m_s": 9.0}), record=False)
    assert curve.rows[0]["power_W"] == at9.average_power()


def test_infeasible_speeds_are_rows_with_their_reason():
    curve = power_curve(RRS, [6.0, 10.0])  # at 6 m/s the thesis schedule stalls (measured)
    low = curve.rows[0]
    assert not low["feasible"] and math.isnan(low["power_W"]) and low["reason"]
    assert curve.rows[1]["feasible"]


def test_the_optimised_curve_is_feasible_and_not_worse_than_its_start():
    bounds = {"beta2_deg": (85.0, 100.0)}
    curve = power_curve(RRS, [10.0, 11.0], bounds=bounds, budget=16, constraints=["tension_max_N<=5000"])
    base = tw.run(RRS, record=False).average_power()
    assert curve.rows[0]["feasible"]
    assert curve.rows[0]["power_W"] >= base - 1e-9
    assert curve.keys == ["schedule.beta2_deg"]
    assert 85.0 <= curve.rows[0]["schedule.beta2_deg"] <= 100.0
    assert curve.rows[0]["tension_max_N"] <= 5000.0
    # the point's scenario is the optimum: running it gives the row's power
    again = tw.run(curve.scenarios[10.0], record=False).average_power()
    assert again == curve.rows[0]["power_W"]


def test_two_workers_give_the_one_worker_rows_from_one_pool(monkeypatch):
    """The curve's speeds share one pool (its workers start once, not once per speed), and each speed's problem
    is set up in the workers at its first point there: the rows are those of one worker, bit for bit."""
    import importlib
    pools = importlib.import_module("tetherwing.sweep.pools")
    started = []

    def counted(workers, *args):
        started.append(workers)
        return pool_of(workers, *args)

    pool_of = pools.worker_pool
    monkeypatch.setattr(pools, "worker_pool", counted)
    bounds = {"beta1_deg": (55.0, 75.0), "reel_speed2_m_s": (3.0, 7.0)}
    one = power_curve(RRS, [9.0, 10.0, 11.0], bounds=bounds, budget=16)
    two = power_curve(RRS, [9.0, 10.0, 11.0], bounds=bounds, budget=16, workers=2, executor="local")
    assert started == [2]
    assert json.dumps(one.rows) == json.dumps(two.rows)
    assert all(r["feasible"] for r in two.rows)


def test_power_curve_refuses_a_worker_count_before_any_work():
    with pytest.raises(tw.InputError, match="--workers"):
        power_curve(RRS, [10.0], bounds={"beta2_deg": (85.0, 100.0)}, workers=10_000)


def test_a_resumed_curve_gives_the_same_rows(tmp_path):
    cp = tmp_path / "pc.points.jsonl"
    first = power_curve(RRS, [9.0, 10.0, 11.0], checkpoint=cp)
    lines = cp.read_text().splitlines()
    cp.write_text("\n".join(lines[:2]) + "\n")          # interrupted after the first speed
    again = power_curve(RRS, [9.0, 10.0, 11.0], checkpoint=cp, resume=True)
    assert json.dumps(again.rows) == json.dumps(first.rows)
    with pytest.raises(tw.InputError, match="another power curve"):
        power_curve(RRS, [9.0, 10.0], checkpoint=cp, resume=True)


def test_annual_energy_of_a_constant_curve_is_power_times_the_hours():
    aep = annual_energy([0.0, 1000.0], [500.0, 500.0], Weibull(2.0, 8.0))
    assert aep.aep_Wh == pytest.approx(500.0 * 8766.0, rel=1e-12)


def test_wind_speeds_parse_and_refuse():
    assert wind_speeds("4:20:9") == [4.0, 6.0, 8.0, 10.0, 12.0, 14.0, 16.0, 18.0, 20.0]
    for bad in ("4:20", "20:4:3", "0:10:3", "4:20:1", "a:b:c", "4:nan:3"):
        with pytest.raises(tw.InputError, match="--wind"):
            wind_speeds(bad)


def test_power_curve_command_writes_its_files(tmp_path, capsys):
    out = tmp_path / "pc.csv"
    code = cli(["power-curve", "rrs", "--wind", "9:11:3", "--set", "sets=1", "--set", "cycles_per_set=2",
                "--out", str(out), "--rayleigh", "8", "--quiet"])
    assert code == 0
    frame = pd.read_csv(out)
    assert list(frame.wind_speed_m_s) == [9.0, 10.0, 11.0]
    assert frame.power_W[1] == pytest.approx(tw.run(RRS, record=False).average_power(), rel=1e-12)
    doc = (tmp_path / "pc.awesio.yaml").read_text()
    assert "wind_speed" in doc and "annual_energy" in doc
    assert (tmp_path / "pc.png").stat().st_size > 1000
    assert sorted(p.name for p in (tmp_path / "pc.scenarios").iterdir()) == ["10ms.yaml", "11ms.yaml", "9ms.yaml"]
    assert "annual energy" in capsys.readouterr().out


@pytest.mark.parametrize("argv, message", [
    (["--wind", "4:20"], "--wind"),
    (["--wind", "9:11:3", "--rated-power", "-5"], "--rated-power"),
    (["--wind", "9:11:3", "--weibull", "x"], "--weibull"),
    (["--wind", "9:11:3", "--out", "x.txt"], "--out"),
    (["--wind", "9:11:3", "--resume"], "--resume"),
    (["--wind", "9:11:3", "--objective", "tension_max_N"], "--objective"),
])
def test_power_curve_bad_input_is_one_line_and_exit_2(argv, message, capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    with pytest.raises(SystemExit) as exc:
        code = cli(["power-curve", "rrs", *argv, "--quiet"])
        raise SystemExit(code)
    assert exc.value.code == 2
    err = capsys.readouterr().err.strip()
    assert message in err and "\n" not in err and "Traceback" not in err


def test_robustness_counts_seeds_and_compares_with_the_steady_wind():
    res = robustness(RRS, turbulence_intensity=0.05, seeds=6)
    s = res.summary
    assert s["seeds"] == 6 and len(res.frame) == 6
    assert res.steady_power_W == tw.run(RRS, record=False).average_power()
    p = res.frame.loc[res.frame.completed.astype(bool), "average_power_W"].to_numpy(float)
    assert s["mean_W"] == pytest.approx(float(np.mean(p)), rel=1e-12)
    assert s["p5_W"] <= s["mean_W"] <= s["p95_W"]
    assert len(set(np.round(p, 6))) == p.size        # every seed is its own wind
    again = robustness(RRS, turbulence_intensity=0.05, seeds=6, workers=2)
    assert again.frame["average_power_W"].tolist() == res.frame["average_power_W"].tolist()


def test_zero_intensity_turbulence_is_the_steady_wind():
    res = robustness(RRS, turbulence_intensity=0.0, seeds=2)
    assert res.frame["average_power_W"].tolist() == [res.steady_power_W] * 2


@pytest.mark.parametrize("vary, message", [
    ({"beta2_deg": (100.0, 90.0)}, "LO < HI"),
    ({"beta2_deg": (90.0, math.inf)}, "finite"),
    ({"wind.speed_m_s": (5.0, 6.0)}, "the power curve's axis"),
])
def test_power_curve_refuses_bad_bounds_in_one_line(vary, message):
    with pytest.raises(tw.InputError, match=message):
        power_curve(RRS, [9.0, 10.0], bounds=vary)


def test_the_figure_draws_reeling_factors_on_their_own_axis():
    """Angles (tens of degrees) and reeling factors (about -2 to 1) on one axis made the factors a flat line."""
    import numpy as np
    import pandas as pd

    from tetherwing.plotting import power_curve_figure
    from tetherwing.plotting.power_curve import control_groups

    keys = ["schedule.beta1_deg", "schedule.beta2_deg", "schedule.reeling_factor1", "schedule.reeling_factor2"]
    v = np.array([4.0, 8.0, 12.0])
    frame = pd.DataFrame({"wind_speed_m_s": v, "power_W": 0.7 * v ** 3, "feasible": True, "loyd_limit_W": 3 * v ** 3,
                          keys[0]: 64.0, keys[1]: 95.0, keys[2]: [-1.2, -1.1, -1.0], keys[3]: [0.5, 0.45, 0.4]})
    fig = power_curve_figure(frame, keys)
    assert len(fig.axes) == 3  # the power, the angles, the factors (a twin of the angles' axis)
    angles, factors = fig.axes[1], fig.axes[2]
    assert [ln.get_label() for ln in angles.get_lines()] == keys[:2]
    assert [ln.get_label() for ln in factors.get_lines()] == keys[2:]
    assert "reeling factor" in factors.get_ylabel() and "°" in angles.get_ylabel()
    lo, hi = factors.get_ylim()
    assert lo > -2.0 and hi < 1.0  # scaled to the factors, not to the angles
    assert control_groups(["schedule.beta1_deg", "winch.generator_constant_N_m_s"]) == [
        ("angle at the optimum [°]", ["schedule.beta1_deg"]),
        ("winch.generator_constant_N_m_s", ["winch.generator_constant_N_m_s"])]
