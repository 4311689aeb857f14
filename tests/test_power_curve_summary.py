"""The numbers the power-curve command prints follow the curve its annual energy integrates.

Truth: issue 20 and docs/energy-yield.md ("Cut-in and rated points"): an infeasible speed counts as zero power,
as in the AEP, so cut-in never interpolates across a stalled row; a curve that never delivers has no rated power
and no capacity factor ("none" printed, null in awesIO), a given rated power no speed reaches is not printed as
the curve's; the hours of the distribution outside the curve are said; an infeasible speed gives exit 1 with one
stderr line saying where and why; the awesIO file gives the height its wind speeds refer to.
"""

import csv
import io
from contextlib import redirect_stderr, redirect_stdout

import yaml

from tetherwing.cli.main import main


def invoke(args):
    out, err = io.StringIO(), io.StringIO()
    with redirect_stdout(out), redirect_stderr(err):
        code = main([str(a) for a in args])
    return code, out.getvalue(), [ln for ln in err.getvalue().splitlines() if not ln.startswith("tetherwing: comp")]


def test_cut_in_does_not_interpolate_across_a_stalled_row(tmp_path):
    code, out, err = invoke(["power-curve", "rrs", "--wind", "4:8:3", "--weibull", "2,8", "--quiet", "--out",
                             tmp_path / "c.csv"])
    assert "       6            -" in out and "stalled" in out  # the 6 m/s row stalled
    assert "cut-in 6 m/s," in out and "5.85" not in out
    assert code == 1 and len(err) == 1 and "no feasible operation at 1 of 3 speeds (6 m/s): stalled" in err[0]
    assert "hours a year have a wind outside the curve (4 to 8 m/s)" in out
    tool = yaml.safe_load((tmp_path / "c.awesio.yaml").read_text())["tetherwing"]
    assert tool["cut_in_wind_speed_m_s"] == 6.0 and tool["rated_wind_speed_m_s"] == 8.0


def test_a_consuming_curve_has_no_rated_power_and_no_capacity_factor(tmp_path):
    # rrs-realistic-tuned behind a poor machine (efficiencies 0.3): the wing works, the drum's losses take more than
    # all of it, so the one feasible row (10 m/s) consumes; 8 m/s is unreachable
    code, out, err = invoke(["power-curve", "rrs-realistic-tuned", "--wind", "8:10:2", "--rayleigh", "6", "--quiet",
                             "--set", "winch.generator_efficiency=0.3", "--set", "winch.motor_efficiency=0.3",
                             "--out", tmp_path / "c.csv"])
    rows = list(csv.DictReader((tmp_path / "c.csv").open()))
    consumed = float(rows[1]["power_W"])
    assert rows[1]["wind_speed_m_s"] == "10.0" and consumed < 0 and rows[0]["power_W"] == ""
    assert f"{consumed:.6g}" in out  # the row printed is the row written
    assert "rated power none (the curve never delivers)" in out and "cut-in none" in out
    assert "capacity factor none (the curve consumes on average)" in out and "-3.65" not in out
    doc = yaml.safe_load((tmp_path / "c.awesio.yaml").read_text())
    assert doc["tetherwing"]["rated_power_W"] is None and doc["tetherwing"]["annual_energy"]["capacity_factor"] is None


def test_an_all_failed_curve_prints_none_and_its_file_says_null(tmp_path):
    code, out, err = invoke(["power-curve", "clrs", "--wind", "8:10:2", "--rayleigh", "6", "--quiet", "--out",
                             tmp_path / "c.csv"])
    assert code == 1 and "nan" not in out.lower() and "capacity factor none (no rated power)" in out
    tool = yaml.safe_load((tmp_path / "c.awesio.yaml").read_text())["tetherwing"]
    assert tool["rated_power_W"] is None and tool["annual_energy"]["rated_power_W"] is None


def test_a_rated_power_no_speed_reaches_is_not_printed_as_the_curves():
    code, out, err = invoke(["power-curve", "half-cycle", "--wind", "4:6:2", "--rated-power", "1e-6", "--quiet"])
    assert "rated power none (--rated-power 1e-06 W is reached at no speed)" in out
    assert "rated wind speed none" in out


def test_awesio_gives_the_height_of_its_wind_speeds(tmp_path):
    invoke(["power-curve", "half-cycle", "--wind", "4:6:2", "--quiet", "--set", "wind.height_m=50", "--out",
            tmp_path / "c.csv"])
    doc = yaml.safe_load((tmp_path / "c.awesio.yaml").read_text())
    assert doc["metadata"]["wind_resource"]["reference_height"] == 50.0
    assert doc["altitudes"] == [0.0, 50.0] and doc["power_curves"][0]["wind_profile"]["u_normalized"] == [1.0, 1.0]
    assert "Wind speeds at 50 m reference height" in doc["metadata"]["note"]


def test_a_one_speed_power_curve_is_a_curve_of_one_point(tmp_path):
    code, out, err = invoke(["power-curve", "half-cycle", "--wind", "5:5:1", "--rayleigh", "6", "--quiet", "--out",
                             tmp_path / "c.csv"])
    assert code == 0 and err == [], err
    rows = [ln for ln in out.splitlines() if ln.startswith("       5 ")]
    assert len(rows) == 1 and "cut-in 5 m/s, rated wind speed 5 m/s" in out
    doc = yaml.safe_load((tmp_path / "c.awesio.yaml").read_text())
    assert doc["reference_wind_speeds"] == [5.0] and len(doc["power_curves"][0]["wind_speed_data"]) == 1
    assert (tmp_path / "c.scenarios" / "5ms.yaml").is_file() and (tmp_path / "c.png").is_file()
