"""The optimum replayed: the replay schedule (control.replay) built from a solution (ocp.replay), run by both engines.

Truth: issue 19 ("the replay must be within 1 % of the OCP value on the ideal RRS system", "run by both engines
with event location at every table knot"). The stored optima of src/tetherwing/data/ocp_results.json (written by
scripts/ocp_results.py; tests/test_ocp_results.py checks them against the simulator) are replayed without
CasADi; the command's own replay file needs the extra.
"""

import io
import json
import math
from contextlib import redirect_stderr, redirect_stdout
from pathlib import Path

import numpy as np
import pytest

import tetherwing as tw
from conftest import require_ocp
from tetherwing.control.replay import ReplayTable, replay_schedule, sync_on_rate, turning_knots
from tetherwing.errors import InputError
from tetherwing.ocp.replay import replay_scenario, replay_table, run_replay

ARTIFACT = Path(tw.__file__).parent / "data" / "ocp_results.json"
CASES = json.loads(ARTIFACT.read_text(encoding="utf-8"))["cases"]
IDEAL = ("rrs-free", "rrs-slack")  # the thesis's RRS: T free (l' the control), T >= 0 (l'' the control)


@pytest.fixture(scope="module")
def replays():
    out = {}
    for key in IDEAL:
        case = CASES[key]
        replay = replay_scenario(tw.load_preset(case["scenario"]["name"]), case)
        out[key] = (case, replay, {e: run_replay(replay, case, engine=e) for e in ("compiled", "scipy")})
    return out


@pytest.mark.parametrize("key", IDEAL)
def test_the_replay_of_the_ideal_optimum_is_within_1_percent_on_both_engines(replays, key):
    case, replay, figs = replays[key]
    for engine, fig in figs.items():
        assert fig["completed"] and fig["periods_completed"] == 1, (engine, fig["failure"])
        assert fig["optimum_W"] == case["average_power_W"]
        assert abs(fig["ratio"] - 1.0) < 0.01, (engine, fig["ratio"])
        assert abs(fig["drift_time_s"]) < 0.01 * case["period_s"], fig  # the period's end, within 1 % of it
    a, b = figs["compiled"], figs["scipy"]
    assert a["power_W"] == pytest.approx(b["power_W"], rel=1e-8)
    assert a["drift_time_s"] == pytest.approx(b["drift_time_s"], rel=1e-6, abs=1e-9)


def test_every_phase_ends_at_its_knot(replays):
    case, replay, _ = replays["rrs-free"]
    table = ReplayTable(*(tuple(replay.get(f"schedule.{k}")) for k in ("time_s", "theta_deg", "theta_dot_rad_s",
                                                                       "beta_deg", "reel_speed_m_s")))
    res = tw.run(replay, record=False)
    schedule = replay.build().schedule
    assert len(res.phases) == len(schedule.phases) and all(p.outcome == "completed" for p in res.phases)
    on_theta = on_rate = 0
    for rec, ph in zip(res.phases, schedule.phases):
        if ph.end.kind == 0:  # END_THETA: the located event is the knot's theta
            assert rec.theta_end_deg == pytest.approx(math.degrees(ph.end.value), abs=1e-8)
            on_theta += 1
        else:
            assert rec.theta_dot_end_rad_s == pytest.approx(ph.end.value, abs=1e-10)
            on_rate += 1
    assert on_theta > 0 and on_rate > 0  # both kinds of knots occur
    assert len(table.theta_rad) == table.pieces + 1


def test_the_written_replay_runs_as_a_file_with_the_same_result(replays, tmp_path):
    _, replay, figs = replays["rrs-slack"]
    path = tmp_path / "replay.yaml"
    path.write_text(replay.self_contained().to_yaml(), encoding="utf-8")
    again = tw.run(str(path), record=False)
    assert again.average_power("accurate") == figs["compiled"]["power_W"]


def test_the_table_is_the_solution_at_its_knots():
    """Knot theta and theta' are the solution's at the interval boundaries; per piece the reel speed is the
    interval's control (T free: l' is the control) and beta the collocation polynomial's at the piece's mid-time
    (beta is linear in time within an interval: its start value plus the rate times half the piece)."""
    case = CASES["rrs-free"]
    table = replay_table(case, substeps=2)
    n, d = case["problem"]["intervals"], case["problem"]["degree"]
    t = np.asarray(table["time_s"])
    tr, controls = case["trajectory"], case["intervals"]["controls"]
    h = tr["t_s"][-1] / n
    boundaries = np.arange(n + 1) * h  # the first half period's interval boundaries
    for k, tb in enumerate(boundaries):
        j = int(np.argmin(np.abs(t - tb)))
        assert t[j] == pytest.approx(tb, abs=1e-9)
        assert math.radians(table["theta_deg"][j]) == pytest.approx(tr["theta_rad"][k * d], abs=1e-9)
    for j in range(len(table["beta_deg"])):
        mid = 0.5 * (t[j] + t[j + 1])
        if mid >= boundaries[-1]:
            break
        k = min(int(mid // h), n - 1)
        beta = controls["beta_start_rad"][k] + controls["beta_rate_rad_s"][k] * (mid - k * h)
        assert math.radians(table["beta_deg"][j]) == pytest.approx(beta, abs=1e-9)
        assert table["reel_speed_m_s"][j] == controls["reel_speed_m_s"][k]


def test_sync_rules_on_a_sine_stroke():
    """theta = A sin(w t): knots turn at the stroke ends; they sync on theta' near the ends (where
    A_w |theta'| < A_theta |theta''|, i.e. |cos| < |sin|) and on theta mid-stroke."""
    n = 64
    t = np.linspace(0.0, 2 * math.pi, n + 1)
    theta, rate = 0.5 * np.sin(t + 0.1), 0.5 * np.cos(t + 0.1)
    turns = turning_knots(theta)
    assert turns.sum() == 2 and all(abs(rate[k + 1]) < 0.05 for k in np.flatnonzero(turns))
    on_rate = sync_on_rate(t, theta, rate)
    for k in range(n):
        s, c = abs(math.sin(t[k + 1] + 0.1)), abs(math.cos(t[k + 1] + 0.1))
        if c < 0.8 * s:
            assert on_rate[k]
        elif c > 1.25 * s:
            assert not on_rate[k]


def test_pieces_after_a_rate_stretch_are_merged_by_their_durations():
    n = 64
    t = np.linspace(0.0, 2 * math.pi, n + 1)
    theta, rate = 0.5 * np.sin(t + 0.1), 0.5 * np.cos(t + 0.1)
    beta = np.arange(n, dtype=float) / 100.0
    table = ReplayTable(tuple(t), tuple(theta), tuple(rate), tuple(beta), tuple(np.ones(n)))
    sched = replay_schedule(table, periods=2)
    assert len(sched.segments) == 2 and sched.segments[1].first == len(sched.phases) // 2
    merged = [ph for ph in sched.phases[:len(sched.phases) // 2] if ph.name.startswith("pieces")]
    assert merged
    for ph in merged:
        a, b = (int(v) - 1 for v in ph.name.split()[1].split("-"))
        assert ph.bridle.beta_rad == pytest.approx(np.mean(beta[a:b + 1]))  # equal durations: the plain mean


def _replay_data():
    case = CASES["rrs-free"]
    return dict(replay_scenario(tw.load_preset("rrs"), case).data)


@pytest.mark.parametrize("edit, words", [
    (lambda s: s.update(theta_dot_rad_s=None), "schedule.theta_dot_rad_s: required"),
    (lambda s: s.update(reel_speed_m_s=s["reel_speed_m_s"][:-1]), "schedule.reel_speed_m_s has"),
    (lambda s: s.update(theta_deg=s["theta_deg"][:-1] + [s["theta_deg"][0] + 1.0]), "closed period"),
    (lambda s: s.update(time_s=[0.0, s["time_s"][2], s["time_s"][1]] + s["time_s"][3:]), "increasing"),
    (lambda s: s.update(theta_deg=[s["theta_deg"][1]] + s["theta_deg"][1:-1] + [s["theta_deg"][1]]),
     "closer than"),
])
def test_a_bad_table_is_one_line(edit, words):
    data = _replay_data()
    sched = dict(data["schedule"])
    edit(sched)
    data["schedule"] = sched
    with pytest.raises(InputError) as exc:
        tw.Scenario(data)
    assert words in str(exc.value) and "\n" not in str(exc.value)


def test_a_table_that_turns_at_its_first_knot_is_refused():
    data = _replay_data()
    sched = dict(data["schedule"])
    th = [45.0 - abs(math.degrees(math.sin(math.pi * k / 8))) for k in range(17)]  # turns at knot 0 (the maximum)
    sched.update(time_s=[float(k) for k in range(17)], theta_deg=th, theta_dot_rad_s=[0.1] * 17,
                 beta_deg=[0.0] * 16, reel_speed_m_s=[0.0] * 16, alpha_deg=None, length_m=None)
    data["schedule"] = sched
    with pytest.raises(InputError) as exc:
        tw.Scenario(data)
    assert "turns at the period's first knot" in str(exc.value)


def _cli(args):
    from tetherwing.cli.main import main
    out, err = io.StringIO(), io.StringIO()
    with redirect_stdout(out), redirect_stderr(err):
        code = main([str(a) for a in args])
    return code, out.getvalue(), err.getvalue()


def test_optimal_control_writes_the_replay_that_run_runs(tmp_path):
    require_ocp()
    code, out, err = _cli(["optimal-control", "rrs", "--reel-speed-max", "12", "--length-min", "50", "--length-max",
                           "400", "--tension-min", "free", "--intervals", "30", "--starts", "1", "--quiet",
                           "--out", tmp_path / "o.json", "--replay", tmp_path / "r.yaml"])
    assert code == 0, err
    line = next(ln for ln in out.splitlines() if ln.startswith("replay ("))
    data = json.loads((tmp_path / "o.json").read_text())
    fig = data["replay"]
    assert f"{fig['power_W']:.6g} W" in line and f"{fig['ratio']:.4f} x the optimum" in line
    assert abs(fig["ratio"] - 1.0) < 0.02  # N = 30: coarser than the stored N = 100 optimum
    code, out, err = _cli(["run", tmp_path / "r.yaml"])
    assert code == 0 and f"{fig['power_W']:.4g} W" in out, (out, err)


@pytest.mark.parametrize("mode", ["open-loop", "tracking"])
def test_the_booms_optimum_is_replayed_within_1_percent_on_both_engines(tmp_path, mode):
    """The rigid boom's replay: a table without a reel, started on the optimum's state; the written scenario runs."""
    require_ocp()
    code, out, err = _cli(["optimal-control", "boom-fixed", "--starts", "1", "--quiet", "--out", tmp_path / "o.json",
                           "--replay", tmp_path / "r.yaml", "--replay-mode", mode])
    assert code == 0, err
    data = json.loads((tmp_path / "o.json").read_text())
    replay = tw.load_scenario(str(tmp_path / "r.yaml"))
    assert replay.system == "rigid-boom" and replay.schedule_kind == "replay"
    assert replay.get("schedule.resync") == ("knots" if mode == "open-loop" else "strokes")
    figs = [run_replay(replay, data, engine=e) for e in ("compiled", "scipy")]
    for fig in figs:
        assert fig["completed"] and abs(fig["ratio"] - 1.0) < 0.01, fig
    assert figs[0]["power_W"] == pytest.approx(figs[1]["power_W"], rel=1e-8)
    assert data["replay"]["power_W"] == figs[0]["power_W"]
    code, out, err = _cli(["run", tmp_path / "r.yaml"])
    assert code == 0 and f"{figs[0]['power_W']:.4g} W" in out, (out, err)


def test_the_tracking_mode_holds_each_pieces_alpha_and_stays_within_1_percent():
    """schedule.bridle: alpha-tracking: each piece holds its tabulated alpha by beta = alpha + gamma; on the ideal
    system (no actuator) the law is exact, so every phase flies its alpha, and the replay stays within 1 %."""
    case = CASES["rrs-free"]
    replay = replay_scenario(tw.load_preset("rrs"), case).with_updates({"schedule.bridle": "alpha-tracking"})
    fig = run_replay(replay, case)
    assert fig["completed"] and abs(fig["ratio"] - 1.0) < 0.01, fig
    res = tw.run(replay, record=False)
    schedule = replay.build().schedule
    for rec, ph in zip(res.phases, schedule.phases):
        assert rec.alpha_max_deg == pytest.approx(abs(math.degrees(ph.bridle.alpha_rad)), abs=1e-7)


def test_the_tracking_mode_needs_its_alpha_table():
    data = _replay_data()
    data["schedule"] = dict(data["schedule"], bridle="alpha-tracking", alpha_deg=None)
    with pytest.raises(InputError) as exc:
        tw.Scenario(data)
    assert "schedule.alpha_deg: required for schedule.bridle: alpha-tracking" in str(exc.value)
