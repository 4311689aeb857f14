"""Polar: Table B.1 as transcribed, node reproduction, periodicity, refusal of bad tables.

Truth: the thesis text (Table B.1) and the definition of periodic linear interpolation.
"""

import csv
import math
import re
from importlib import resources
from pathlib import Path

import numpy as np
import pytest

import tetherwing as tw
from tetherwing.io import parse_polar_csv
from tetherwing.physics import interp_periodic, wing_coefficients

# rows read off Table B.1 of the thesis text (alpha, Cl, Cd, CL, CD), typed by hand
THESIS_ROWS = [
    (0, 0.0000, 0.0091, 0.1100, 0.0092),
    (10, 0.9440, 0.0191, 0.9572, 0.0211),
    (16, 0.5384, 0.1240, 0.4851, 0.2170),
    (45, 1.0500, 1.0750, 1.0200, 1.2150),
    (90, 0.0900, 1.8000, -0.0500, 1.7800),
    (175, -0.6600, 0.0550, 0.0000, 0.0250),
    (270, -0.0900, 1.8000, -0.2300, 1.8000),
    (333, -0.8788, 0.4600, -0.8055, 0.4320),
    (359, -0.1100, 0.0092, 0.0000, 0.0091),
]


def _table():
    text = resources.files("tetherwing.data").joinpath("naca0015_table_b1.csv").read_text()
    return list(csv.DictReader(text.splitlines()))


def test_shipped_table_matches_thesis_rows():
    rows = {int(float(r["alpha_deg"])): r for r in _table()}
    assert len(rows) == 117
    for a, cl, cd, CL, CD in THESIS_ROWS:
        r = rows[a]
        assert (float(r["cl"]), float(r["cd"]), float(r["CL"]), float(r["CD"])) == (cl, cd, CL, CD)


def test_3d_columns_are_2d_columns_shifted_by_one_row():
    """Why the model uses cl/cd plus induced drag: Table B.1's CL/CD are cl/cd one row later."""
    rows = _table()
    pairs = list(zip(rows[:-1], rows[1:]))
    for a, b in pairs:
        assert float(a["CL"]) == float(b["cl"])
        assert float(a["CD"]) == float(b["cd"])
    readme = (Path(__file__).resolve().parents[1] / "README.md").read_text(encoding="utf-8")
    assert re.search(r"checked for all\s+(\d+) pairs by `tests/test_polar.py`", readme).group(1) == str(len(pairs))


def test_nodes_reproduced_exactly(polar):
    deg = np.degrees(polar.alpha_rad)
    for a, cl, cd, _, _ in THESIS_ROWS:
        i = int(np.argmin(abs(deg - a)))
        assert interp_periodic(polar.alpha_rad[i], polar.alpha_rad, polar.cl) == cl
        assert interp_periodic(polar.alpha_rad[i], polar.alpha_rad, polar.cd) == cd


def test_linear_between_nodes(polar):
    # halfway between 30 and 35 deg: (0.8550 + 0.9800) / 2
    cl, cd = polar.section(math.radians(32.5))
    assert cl == pytest.approx(0.5 * (0.8550 + 0.9800), abs=1e-12)
    assert cd == pytest.approx(0.5 * (0.5700 + 0.7450), abs=1e-12)


def test_periodic_over_a_turn(polar):
    for a in np.linspace(-7, 7, 57):
        c0 = polar.section(a)
        for k in (-2, -1, 1, 3):
            ck = polar.section(a + 2 * math.pi * k)
            assert ck[0] == pytest.approx(c0[0], abs=1e-12)
            assert ck[1] == pytest.approx(c0[1], abs=1e-12)


def test_induced_drag_correction(polar):
    # C_D = c_d + c_l^2 / (pi e AR) at alpha = 10 deg, AR = 6, e = 0.9
    c_l, c_d = wing_coefficients(math.radians(10), polar.alpha_rad, polar.cl, polar.cd, 6.0, 0.9, 1.0)
    assert c_l == 0.944
    assert c_d == pytest.approx(0.0191 + 0.944 ** 2 / (math.pi * 0.9 * 6.0), rel=1e-14)


def test_symmetric_section(polar):
    """NACA 0015 is symmetric: c_l odd and c_d even in alpha (used by the mirror tests)."""
    for a in np.linspace(0, math.pi, 181):
        assert polar.section(-a)[0] == pytest.approx(-polar.section(a)[0], abs=1e-12)
        assert polar.section(-a)[1] == pytest.approx(polar.section(a)[1], abs=1e-12)


@pytest.mark.parametrize("text,needle", [
    ("alpha_deg,cl,cd\n0,0,0.01\n20,1,0.1\n10,0.5,0.05\n360,0,0.01\n", "sorted"),
    ("alpha_deg,cl,cd\n0,0,0.01\n10,0.5,0.05\n10,0.6,0.05\n360,0,0.01\n", "the same angle of attack"),
    ("alpha_deg,cl,cd\n0,0,0.01\n10,nan,0.05\n360,0,0.01\n", "non-finite"),
    ("alpha_deg,cl,cd\n0,0,0.01\n10,0.5,0.05\n180,0,0.01\n", "full turn"),
    ("alpha_deg,cl,cd\n0,0,0.01\n10,0.5,0.05\n360,0.2,0.01\n", "equal cl and cd"),
    ("alpha_deg,cl\n0,0\n360,0\n", "no column 'cd'"),
    ("alpha_deg,cl,cd\n0,0,0.01\n10,x,0.05\n360,0,0.01\n", "not numeric"),
    # an all-zero polar has C_D = 0 where C_L = 0: Loyd's limit would divide by zero
    ("alpha_deg,cl,cd\n0,0,0\n10,0,0\n360,0,0\n", "drag coefficients must be > 0"),
])
def test_bad_polars_refused(text, needle):
    with pytest.raises(tw.InputError, match=needle):
        parse_polar_csv(text, "cl", "cd", "test", "")


def test_custom_polar_csv(tmp_path):
    p = tmp_path / "flat.csv"
    p.write_text("alpha_deg,cl,cd\n-180,0,0.02\n0,0,0.02\n90,1,1\n180,0,0.02\n")
    pol = tw.read_polar_csv(p)
    assert pol.section(math.radians(45))[0] == pytest.approx(0.5)
    assert pol.section(math.radians(45 + 360))[0] == pytest.approx(0.5)


def test_the_stall_node_docs_optimal_control_names():
    """docs/optimal-control.md bounds alpha at 15 deg, "Table B.1's last node before its drag jumps fourfold": the
    table's cd from 15 to 16 deg is 4x to the nearest integer, and no earlier step of cd from 0 deg is as large."""
    cd = {int(float(r["alpha_deg"])): float(r["cd"]) for r in _table()}
    page = (Path(__file__).resolve().parents[1] / "docs" / "optimal-control.md").read_text(encoding="utf-8")
    assert re.search(r"15°: Table B\.1's last node before its drag jumps fourfold", page)
    assert round(cd[16] / cd[15]) == 4
    assert all(cd[a + 1] / cd[a] < 2.0 for a in range(0, 15))
