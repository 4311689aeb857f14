"""The smooth polar of the NLP: through the table's nodes, the same spline in CasADi and scipy, and its reported
deviation from the simulator's linear table is what an independent measurement finds."""

import math

import numpy as np
import pytest
from conftest import require_ocp

import tetherwing as tw
from tetherwing.models import Polar
from tetherwing.ocp.polars import SmoothPolar, folded_nodes, linear_section_values, mirror_symmetric


@pytest.fixture(scope="module")
def rrs_wing():
    return tw.load_preset("rrs").build().system.wing


@pytest.mark.parametrize("alpha_max_deg", [15.0, 12.5, 40.0])
def test_spline_passes_through_the_table_nodes(alpha_max_deg, polar):
    sp = SmoothPolar(polar, math.radians(alpha_max_deg))
    nodes, cl, cd = folded_nodes(polar)
    inside = np.abs(nodes) <= math.radians(alpha_max_deg)
    s_cl, s_cd = sp.values(nodes[inside])
    assert np.max(np.abs(s_cl - cl[inside])) < 1e-12
    assert np.max(np.abs(s_cd - cd[inside])) < 1e-12
    # the range's ends are nodes of the spline too, at the table's (linear) value
    e_cl, e_cd = sp.values(np.array([-sp.alpha_max_rad, sp.alpha_max_rad]))
    t_cl, t_cd = linear_section_values(polar, [-sp.alpha_max_rad, sp.alpha_max_rad])
    assert np.max(np.abs(e_cl - t_cl)) < 1e-12 and np.max(np.abs(e_cd - t_cd)) < 1e-12


def test_casadi_and_scipy_are_the_same_spline(polar):
    require_ocp()
    import casadi as ca

    sp = SmoothPolar(polar, math.radians(15.0))
    section = sp.casadi_section()
    a = ca.SX.sym("a")
    cl, cd = section(a)
    f = ca.Function("f", [a], [cl, cd])
    grid = np.linspace(-math.radians(20.0), math.radians(20.0), 997)
    got_cl = np.array(f.map(grid.size)(grid)[0]).ravel()
    got_cd = np.array(f.map(grid.size)(grid)[1]).ravel()
    ref_cl, ref_cd = sp.values(grid)
    assert np.max(np.abs(got_cl - ref_cl)) < 1e-12 and np.max(np.abs(got_cd - ref_cd)) < 1e-12


def _independent_max(fn, lo, hi):
    """Largest value of fn over [lo, hi]: a 0.0007 deg grid (not the report's), refined by golden section."""
    grid = np.linspace(lo, hi, int((hi - lo) / math.radians(7e-4)) + 1)
    vals = fn(grid)
    k = int(np.argmax(vals))
    a, b = grid[max(k - 1, 0)], grid[min(k + 1, grid.size - 1)]
    g = 0.5 * (math.sqrt(5.0) - 1.0)
    for _ in range(60):
        c, d = b - g * (b - a), a + g * (b - a)
        if fn(np.array([c]))[0] > fn(np.array([d]))[0]:
            b = d
        else:
            a = c
    return max(float(vals[k]), float(fn(np.array([0.5 * (a + b)]))[0]))


@pytest.mark.parametrize("alpha_max_deg", [15.0, 10.0])
def test_reported_deviation_is_measured(alpha_max_deg, rrs_wing):
    """The statement "largest |c_l - table|, |c_d - table| and the peak C_L^3/C_D^2" holds to 1e-6 of itself."""
    polar = rrs_wing.polar
    sp = SmoothPolar(polar, math.radians(alpha_max_deg))
    ar, e, f = rrs_wing.aspect_ratio, rrs_wing.span_efficiency, rrs_wing.lift_factor
    dev = sp.deviation(ar, e, f)
    lo, hi = -sp.alpha_max_rad, sp.alpha_max_rad

    def d_cl(a):
        return np.abs(sp.values(a)[0] - linear_section_values(polar, a)[0])

    def d_cd(a):
        return np.abs(sp.values(a)[1] - linear_section_values(polar, a)[1])

    def merit(cl2, cd2):
        cl = f * cl2
        cd = cd2 + cl * cl / (math.pi * e * ar)
        return cl ** 3 / cd ** 2

    for reported, fn in ((dev.cl_max, d_cl), (dev.cd_max, d_cd)):
        measured = _independent_max(fn, lo, hi)
        assert abs(reported - measured) <= 1e-6 * measured
    m_s = _independent_max(lambda a: merit(*sp.values(a)), lo, hi)
    assert abs(dev.merit_smooth - m_s) <= 1e-6 * m_s
    # the table's peak is the simulator's Loyd point (physics.loyd.best_loyd_alpha)
    alpha, c_l, c_d = rrs_wing.loyd_point()
    if abs(alpha) <= sp.alpha_max_rad:
        assert abs(dev.merit_linear - c_l ** 3 / c_d ** 2) <= 1e-6 * dev.merit_linear
    assert dev.merit_ratio == pytest.approx(dev.merit_smooth / dev.merit_linear, rel=1e-15)
    # not a check that cannot fail: the deviation is real, and small
    assert 0.0 < dev.cl_max < 0.02 and 0.0 < dev.cd_max < 1e-3


def test_mirror_symmetry(polar):
    assert mirror_symmetric(polar, math.radians(15.0))
    skew = Polar(polar.alpha_rad, polar.cl + 0.01 * np.cos(polar.alpha_rad), polar.cd, name="skewed")
    assert not mirror_symmetric(skew, math.radians(15.0))
