"""Time series: the columns, the fixed output interval (--dt) and the files (CSV, Parquet, Arrow/Feather).

Truth: the model's own identities (the tension from the forces), the engine's dense output evaluated by
the engine itself, a run at rtol 1e-12, and the DataFrame that was written.
"""

import dataclasses
import hashlib
import json

import numpy as np
import pandas as pd
import pyarrow.parquet as pq
import pytest

import tetherwing as tw
from tetherwing.cli.main import main
from tetherwing.engines import build_plan, get_engine
from tetherwing.io import read_timeseries, write_timeseries
from tetherwing.sampling import DENSE_POINTS, DenseOutput

RRS1 = tw.load_preset("rrs").with_updates({"sets": 1})


@pytest.fixture(scope="module")
def rrs_dt():
    return tw.run(RRS1, sample_dt=0.05)


def test_columns_have_units_and_agree_with_the_model(rrs_dt):
    d = rrs_dt.to_pandas()
    for col in ("t_s", "phase", "phase_name", "set", "cycle", "x_m", "y_m", "lift_N", "drag_N", "tension_N",
                "lift_coefficient", "drag_coefficient", "alpha_deg", "beta_deg", "apparent_wind_m_s", "power_W",
                "electrical_power_W", "apparent_wind_x_m_s", "apparent_wind_y_m_s"):
        assert col in d.columns, col
    for col in ("phase", "set", "cycle"):
        assert d[col].dtype == np.int64
    assert set(d["set"]) == {1} and set(d["cycle"]) == {0, 1, 2, 3}  # the retraction belongs to no cycle
    names = {p.index: p.name for p in rrs_dt.phases}
    assert all(names[i] == n for i, n in zip(d["phase"], d["phase_name"]))
    np.testing.assert_allclose(np.hypot(d.x_m, d.y_m), d.length_m, rtol=1e-14)
    # the apparent wind's direction: with lift along k x lambda_D and drag along lambda_D, the tension of the
    # thesis's equations T = F.u_r + m l theta'^2 (l'' = 0 inside a phase) must follow
    va = np.hypot(d.apparent_wind_x_m_s, d.apparent_wind_y_m_s)
    np.testing.assert_allclose(va, d.apparent_wind_m_s, rtol=1e-13)
    lx, ly = d.apparent_wind_x_m_s / va, d.apparent_wind_y_m_s / va
    fx, fy = d.drag_N * lx - d.lift_N * ly, d.drag_N * ly + d.lift_N * lx
    tension = fx * np.cos(d.theta_rad) + fy * np.sin(d.theta_rad) + RRS1.get("wing.mass_kg") * d.length_m * \
        d.theta_dot_rad_s ** 2
    np.testing.assert_allclose(tension, d.tension_N, atol=1e-9)


def test_fixed_interval_has_no_repeated_instants_and_changes_no_number(rrs_dt):
    plain = tw.run(RRS1)
    t = plain.timeseries["t_s"]
    assert np.any(np.diff(t) == 0.0)  # the solver's own instants repeat at phase boundaries (unchanged default)
    g = rrs_dt.timeseries["t_s"]
    assert np.all(g == 0.05 * np.arange(g.size)) and g[-1] <= plain.phases[-1].t_end_s < g[-1] + 0.05
    assert [p.to_dict() for p in plain.phases] == [p.to_dict() for p in rrs_dt.phases]  # the same integration
    # each grid instant lies in the phase the series says
    for tk, i in zip(g, rrs_dt.timeseries["phase"]):
        p = rrs_dt.phases[i]
        assert p.t_start_s <= tk <= p.t_end_s


@pytest.mark.parametrize("engine", ["compiled", "scipy"])
def test_resampling_is_the_engines_dense_output(engine):
    """Rebuilt from 6 inner samples per step, the dense output at the 13 inner samples per step the engine
    evaluated itself: the same to rounding (equally spaced interpolation, 1e-13 of each state's range)."""
    b = tw.load_preset("rrs").with_updates({"sets": 1}).build()
    outs = {}
    for k in (DENSE_POINTS, 13):
        plan = build_plan(b.system, b.schedule, b.initial, dataclasses.replace(b.solver, dense_points=k))
        outs[k] = get_engine(engine).run(plan, record=True)
    assert np.array_equal(outs[DENSE_POINTS].energy, outs[13].energy)
    dense = DenseOutput(outs[DENSE_POINTS].samples_t, outs[DENSE_POINTS].samples_y,
                        outs[DENSE_POINTS].samples_phase)
    t, ref = outs[13].samples_t, outs[13].samples_y
    inner = np.ones(t.size, bool)
    inner[1:] &= np.diff(t) != 0
    inner[:-1] &= np.diff(t) != 0
    y, _ = dense(t[inner])
    err = np.abs(y - ref[inner]).max(axis=0) / np.abs(ref).max(axis=0)
    assert err.max() < 1e-13, err
    # a resampling that did not use the dense output (linear between the recorded samples) is far off
    lin = np.interp(t[inner], outs[DENSE_POINTS].samples_t, outs[DENSE_POINTS].samples_y[:, 1])
    assert np.abs(lin - ref[inner, 1]).max() > 1e-6


def test_fixed_interval_against_a_run_at_rtol_1e12():
    """README: at the default tolerance, --dt 0.01 samples of rrs (one set) are within these of rtol 1e-12."""
    a = tw.run(RRS1, sample_dt=0.01).to_pandas()
    b = tw.run(RRS1.with_updates({"solver.rtol": 1e-12, "solver.atol": 1e-12}), sample_dt=0.01).to_pandas()
    assert len(a) == len(b) and (a.phase == b.phase).all()
    rest = ~a.phase_name.str.contains("retraction")
    assert np.abs(a.theta_deg - b.theta_deg).max() < 2e-6
    assert np.abs(a.tension_N - b.tension_N)[rest].max() < 1e-3
    assert np.abs(a.power_W - b.power_W)[rest].max() < 1e-2
    assert np.abs(a.power_W - b.power_W).max() < 2.0  # at the 200 m/s retraction


@pytest.mark.parametrize("suffix", [".csv", ".parquet", ".arrow", ".feather"])
def test_round_trip(tmp_path, suffix, rrs_dt):
    frame = rrs_dt.to_pandas()
    path = tmp_path / f"ts{suffix}"
    write_timeseries(frame, path, frame.attrs)
    back = read_timeseries(path)
    pd.testing.assert_frame_equal(back, frame, check_exact=True)
    assert back.attrs == frame.attrs and back.attrs["scenario_yaml"] == RRS1.to_yaml()
    assert back.attrs["tetherwing_version"] == tw.__version__ and back.attrs["metric"] == "accurate"
    assert back.attrs["sample_dt_s"] == 0.05 and back.attrs["engine"] == "compiled"
    if suffix == ".parquet":
        meta = pq.read_schema(path).metadata
        assert json.loads(meta[b"tetherwing.scenario_yaml"]).startswith("# tetherwing scenario: rrs")
    if suffix == ".csv":
        side = tmp_path / "ts.csv.meta.json"
        meta = json.loads(side.read_text())
        assert meta["sha256"] == hashlib.sha256(path.read_bytes()).hexdigest()
        assert pd.read_csv(path).shape == frame.shape  # a plain table for any CSV reader
        path.write_text(path.read_text().replace("phase 1", "phase one"))  # another table under that name
        assert read_timeseries(path).attrs == {}  # the sidecar is not taken for it


def test_cli_formats_by_suffix_and_the_csv_alias(tmp_path, capsys):
    assert main(["run", "rrs", "--set", "sets=1", "--dt", "0.1", "--csv", str(tmp_path / "a.parquet"),
                 "--json"]) == 0
    capsys.readouterr()
    back = read_timeseries(tmp_path / "a.parquet")
    assert pq.read_schema(tmp_path / "a.parquet").metadata[b"tetherwing.metric"] == b'"accurate"'
    assert np.allclose(np.diff(back.t_s), 0.1) and back.attrs["sample_dt_s"] == 0.1
    assert main(["run", "rrs", "--set", "sets=1", "--timeseries", str(tmp_path / "b.feather")]) == 0
    assert "b.feather, " in capsys.readouterr().out
    assert len(read_timeseries(tmp_path / "b.feather")) == len(tw.run(RRS1).timeseries["t_s"])


@pytest.mark.parametrize("args,needle", [
    (["--timeseries", "{d}/ts.parquet.txt"], "--timeseries {d}/ts.parquet.txt: '.txt' is not a time series format"),
    (["--csv", "{d}/ts"], "--csv {d}/ts: no suffix is not a time series format"),
    (["--dt", "0", "--csv", "{d}/a.csv"], "--dt: 0 s is out of range; expected a number of seconds in [1e-06, 1e+06]"),
    (["--dt", "nan", "--csv", "{d}/a.csv"], "--dt: nan s is out of range"),
    (["--dt", "0.1"], "--dt: samples the time series of --timeseries FILE or the figures of --plots DIR"),
    (["--dt", "1e-6", "--csv", "{d}/a.csv"], "more than the limit of 5000000; expected --dt >= "),
])
def test_bad_timeseries_options_exit_2(tmp_path, capsys, args, needle):
    assert main(["run", "rrs", "--set", "sets=1", *[a.format(d=tmp_path) for a in args]]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and needle.format(d=tmp_path) in err[0], err
    assert not list(tmp_path.iterdir())


def test_a_step_of_a_few_ulp_interpolates_without_a_division_by_zero():
    """A step just past an event can be a few ulp long: its recorded node times round onto each other. The
    interpolant takes them equally spaced (an inf weight made a warning, and NaN between its nodes)."""
    import warnings

    from tetherwing.sampling import DENSE_POINTS, DenseOutput
    m = DENSE_POINTS + 2
    first = np.linspace(0.0, 1.0, m)
    tiny = 1.0 + np.arange(m) * 1e-16  # rounds to 1.0 and 1.0000000000000002
    t = np.concatenate([first, tiny[1:]])
    y = np.column_stack([t ** 2, np.ones_like(t)])
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        dense = DenseOutput(t, y, np.zeros(t.size), DENSE_POINTS)
        assert dense.t0.size == 2
        values, _ = dense(np.array([0.5, 1.0, 1.0000000000000002]))
    assert np.all(np.isfinite(values))
    assert values[0, 0] == pytest.approx(0.25, rel=1e-12)
    assert np.allclose(values[1:, 0], 1.0, rtol=1e-15, atol=0.0)
