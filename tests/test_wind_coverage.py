"""A wind series shorter than the run is never held at its last value without a word.

Truth: issue 20 (a 60 s turbulent series under a 181 s run left two thirds of it steady, silently) and
docs/wind.md ("A run longer than its series"): a turbulent series, periodic by construction, is repeated end to
end and the result says so; a file's series is held at its last value and the result says from when.
"""

import json

import numpy as np

import tetherwing as tw
from tetherwing.scenario.build import build

TURBULENT = {"wind.model": "turbulence", "wind.turbulence_intensity": 0.1, "wind.duration_s": 60.0}


def test_a_short_turbulent_series_is_repeated_and_the_result_says_so():
    res = tw.run(tw.load_preset("rrs").with_updates(TURBULENT))
    assert res.phases[-1].t_end_s > 120.0
    ts = res.to_pandas()
    late = ts[ts["t_s"] > 65.0]["wind_speed_m_s"].to_numpy()
    assert np.std(late) > 0.5  # turbulent to the end, not held at the series' last value
    assert "repeated" in res.wind and "60 s series" in res.wind
    assert "repeated" in json.loads(res.to_json())["wind"]


def test_the_repeated_series_is_the_series_again():
    sc = tw.load_preset("rrs").with_updates(TURBULENT)
    one = build(sc).system.wind.history
    three = build(sc, wind_repeats=3).system.wind.history
    t = np.linspace(0.0, 60.0, 601)
    for k in range(3):
        assert np.array_equal(three.at(t + 60.0 * k)[0], one.at(t)[0])


def test_a_series_that_covers_the_run_is_not_repeated():
    res = tw.run(tw.load_preset("rrs").with_updates({**TURBULENT, "wind.duration_s": 600.0}), record=False)
    assert res.wind.startswith("turbulence: ") and "repeated" not in res.wind and "held" not in res.wind


def test_a_short_wind_file_is_held_and_the_result_says_from_when(tmp_path):
    f = tmp_path / "w.csv"
    f.write_text("t_s,speed_m_s\n0,10\n60,11\n")
    res = tw.run(tw.load_preset("rrs").with_updates({"wind.model": "file", "wind.file": str(f)}), record=False)
    assert "held at its last value from 60 s" in res.wind
