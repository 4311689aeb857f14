"""Energy yield of a power curve (tetherwing.power_curve): AEP in Weibull, Rayleigh and histogram winds,
the cut-in and rated points, and the awesIO power-curves document."""

import datetime
import math

import numpy as np
import pytest
import yaml
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy import integrate, special

from tetherwing.errors import InputError
from tetherwing.power_curve import (AWESIO_VERSION, HOURS_PER_YEAR, SCHEMA, Histogram, Rayleigh, Weibull,
                                    annual_energy, cut_in_speed, parse_rayleigh, parse_weibull, power_curve_document,
                                    rated_point, read_histogram, write_power_curve_yaml)

H = HOURS_PER_YEAR


def weibull_cdf(v, k, c):
    """F(v) = 1 - exp(-(v/c)^k), written out here rather than taken from the code under test."""
    return 1.0 - math.exp(-((v / c) ** k))


def rayleigh_as_weibull(mean):
    return Weibull(2.0, 2.0 * mean / math.sqrt(math.pi))


# --- the distributions ----------------------------------------------------------------------------------------

@pytest.mark.parametrize("dist", [Weibull(2.1, 7.0), Weibull(0.7, 5.0), Weibull(4.0, 11.0), Rayleigh(6.0)])
def test_pdf_is_the_derivative_of_the_cdf_and_integrates_to_one(dist):
    """F(b) - F(a) = ∫_a^b f, and ∫_0^inf f = 1 (quad on the density, against the closed-form cdf)."""
    for a, b in [(0.5, 3.0), (3.0, 9.0), (9.0, 30.0)]:
        assert integrate.quad(dist.pdf, a, b, epsrel=1e-12)[0] == pytest.approx(dist.cdf(b) - dist.cdf(a), rel=1e-10)
    assert integrate.quad(dist.pdf, 0, np.inf, epsrel=1e-12)[0] == pytest.approx(1.0, rel=1e-9)
    assert dist.pdf(-1.0) == 0.0 and dist.cdf(-1.0) == 0.0


@pytest.mark.parametrize("dist", [Weibull(2.1, 7.0), Weibull(0.7, 5.0), Weibull(4.0, 11.0), Rayleigh(6.0)])
def test_mass_and_first_moment_of_an_interval_against_quad(dist):
    """The closed forms the exact AEP rests on: ∫_a^b f and ∫_a^b v f, including the open upper tail."""
    for a, b in [(0.0, 2.0), (2.5, 2.75), (4.0, 12.0), (15.0, 40.0), (6.0, np.inf)]:
        mass = integrate.quad(dist.pdf, a, b, epsrel=1e-13, limit=200)[0]
        moment = integrate.quad(lambda v: v * dist.pdf(v), a, b, epsrel=1e-13, limit=200)[0]
        assert dist.interval_mass(a, b) == pytest.approx(mass, rel=1e-9)
        assert dist.interval_moment(a, b) == pytest.approx(moment, rel=1e-9)


def test_rayleigh_is_the_weibull_with_k_2_and_the_same_mean():
    """Rayleigh(m) = Weibull(2, 2m/√π): the same density, cdf, mean and AEP, by separate closed forms."""
    mean = 6.5
    r, w = Rayleigh(mean), rayleigh_as_weibull(mean)
    v = np.linspace(0, 40, 81)
    np.testing.assert_allclose(r.pdf(v), w.pdf(v), rtol=1e-13, atol=1e-300)
    np.testing.assert_allclose(r.cdf(v), w.cdf(v), rtol=1e-13, atol=1e-300)
    assert w.mean_m_s == pytest.approx(mean, rel=1e-14)
    speeds = np.arange(3.0, 26.0)
    power = np.minimum(800.0 * (speeds - 3.0) ** 2, 40e3) - 500.0
    assert annual_energy(speeds, power, r).aep_Wh == pytest.approx(annual_energy(speeds, power, w).aep_Wh, rel=1e-12)


def test_histogram_edges_are_midpoints_with_symmetric_end_bins():
    """Edges at the midpoints between centres; the end bins symmetric about their centres, the first at 0 at least."""
    np.testing.assert_array_equal(Histogram([2.0, 4.0, 7.0], [1, 1, 1]).edges_m_s, [1.0, 3.0, 5.5, 8.5])
    np.testing.assert_array_equal(Histogram([0.0, 1.0, 2.0], [1, 1, 2]).edges_m_s, [0.0, 0.5, 1.5, 2.5])
    h = Histogram([0.0, 1.0, 2.0], [1, 1, 2])
    np.testing.assert_allclose(h.cdf([0.0, 0.25, 1.0, 2.5, 9.0]), [0.0, 0.125, 0.375, 1.0, 1.0])
    assert integrate.quad(h.pdf, 0.0, 2.5, points=[0.5, 1.5])[0] == pytest.approx(1.0, rel=1e-12)
    assert "midpoints" in h.describe() and "symmetric" in h.describe()


# --- the AEP integral ---------------------------------------------------------------------------------------------

@pytest.mark.parametrize("dist", [Weibull(2.1, 7.0), Weibull(1.4, 9.0), Rayleigh(6.0)])
@pytest.mark.parametrize("v_max", [5.0, 12.0, 30.0])
def test_constant_curve_gives_power_times_hours_times_probability(dist, v_max):
    """P constant on [0, v_max]: AEP = P × 8766 h × (F(v_max) - F(0))."""
    p = 2500.0
    res = annual_energy(np.linspace(0.0, v_max, 7), np.full(7, p), dist)
    expected = p * H * (weibull_cdf(v_max, dist.k, dist.c) - weibull_cdf(0.0, dist.k, dist.c))
    assert res.aep_Wh == pytest.approx(expected, rel=1e-12)
    assert res.aep_MWh == pytest.approx(expected / 1e6, rel=1e-12)
    assert res.bin_energy_Wh.sum() == pytest.approx(res.aep_Wh, rel=1e-14)
    assert res.bin_hours.sum() + res.hours_outside_curve == pytest.approx(H, rel=1e-13)


@pytest.mark.parametrize("dist", [Weibull(2.1, 7.0), Rayleigh(6.0)])
def test_constant_curve_tends_to_power_times_a_year(dist):
    """As v_max grows, the AEP of a constant curve tends to P × 8766 h; the capacity factor then tends to 1."""
    p = 1e4
    gaps = [abs(annual_energy([0.0, v], [p, p], dist).aep_Wh / (p * H) - 1.0) for v in (10.0, 20.0, 40.0, 100.0)]
    assert gaps == sorted(gaps, reverse=True)
    assert gaps[-1] < 1e-14
    assert annual_energy([0.0, 100.0], [p, p], dist).capacity_factor == pytest.approx(1.0, abs=1e-14)


@pytest.mark.parametrize("k,c", [(2.3, 7.5), (1.2, 9.0), (3.5, 6.0)])
def test_linear_curve_against_the_incomplete_gamma_closed_form(k, c):
    """P = α + β v on [v0, v1]: AEP = H [α ΔF + β c Γ(1 + 1/k) Δγ(1 + 1/k, (v/c)^k)], γ regularised.

    Checked against the Rayleigh (erf closed forms) at k = 2 too, and against quad of P f.
    """
    alpha, beta, v0, v1 = -1500.0, 900.0, 3.0, 25.0
    speeds = np.linspace(v0, v1, 12)
    s = 1.0 + 1.0 / k
    mean_part = c * special.gamma(s) * (special.gammainc(s, (v1 / c) ** k) - special.gammainc(s, (v0 / c) ** k))
    expected = H * (alpha * (weibull_cdf(v1, k, c) - weibull_cdf(v0, k, c)) + beta * mean_part)
    res = annual_energy(speeds, alpha + beta * speeds, Weibull(k, c))
    assert res.aep_Wh == pytest.approx(expected, rel=1e-12)
    by_quad = H * integrate.quad(lambda v: (alpha + beta * v) * Weibull(k, c).pdf(v), v0, v1, epsrel=1e-13)[0]
    assert res.aep_Wh == pytest.approx(by_quad, rel=1e-11)
    mean = c / 2.0 * math.sqrt(math.pi)  # the Rayleigh whose Weibull scale is c
    s2 = 1.5
    mean_part2 = c * special.gamma(s2) * (special.gammainc(s2, (v1 / c) ** 2) - special.gammainc(s2, (v0 / c) ** 2))
    expected2 = H * (alpha * (weibull_cdf(v1, 2, c) - weibull_cdf(v0, 2, c)) + beta * mean_part2)
    assert annual_energy(speeds, alpha + beta * speeds, Rayleigh(mean)).aep_Wh == pytest.approx(expected2, rel=1e-12)


def test_piecewise_linear_curve_against_quad_per_segment():
    """A kinked curve with negative power at low wind: the exact integral equals quad over each segment."""
    speeds = np.array([2.0, 4.0, 5.5, 8.0, 12.0, 18.0, 25.0])
    power = np.array([-800.0, -300.0, 400.0, 3000.0, 12000.0, 12000.0, 9000.0])
    for dist in (Weibull(2.0, 8.0), Weibull(0.9, 6.0), Rayleigh(7.0)):
        res = annual_energy(speeds, power, dist)
        parts = [integrate.quad(lambda v: np.interp(v, speeds, power) * dist.pdf(v), a, b, epsrel=1e-13)[0]
                 for a, b in zip(speeds[:-1], speeds[1:])]
        np.testing.assert_allclose(res.bin_energy_Wh, H * np.array(parts), rtol=1e-10)
        assert res.bin_energy_Wh[0] < 0  # negative power is kept, not clipped


def test_histogram_aep_is_the_hand_sum():
    """Σ P(u_j) h_j with P interpolated at the centres and zero outside the curve; hours normalised to the year."""
    speeds, power = [4.0, 6.0, 10.0], [0.0, 1000.0, 3000.0]
    hist = Histogram([3.0, 5.0, 8.0, 12.0], [100.0, 200.0, 300.0, 400.0])
    # P(3) = 0 (below the curve), P(5) = 500, P(8) = 2000, P(12) = 0 (above it); frequencies 0.1 .. 0.4
    res = annual_energy(speeds, power, hist)
    assert res.aep_Wh == pytest.approx(H * (0.2 * 500.0 + 0.3 * 2000.0), rel=1e-14)
    np.testing.assert_allclose(res.bin_energy_Wh, H * np.array([0.0, 0.1, 0.6, 0.0]) * 1000.0, rtol=1e-14)
    assert res.hours_outside_curve == pytest.approx(0.5 * H, rel=1e-14)
    assert annual_energy(speeds, power, hist, hours_per_year=1000.0).aep_Wh == pytest.approx(
        200.0 * 500.0 + 300.0 * 2000.0, rel=1e-14)


def test_capacity_factor_of_a_constant_curve_at_rated_power_is_one():
    """P = rated everywhere the wind blows: capacity factor 1 (exactly for a histogram inside the curve)."""
    hist = Histogram([4.0, 6.0, 9.0], [1.0, 3.0, 2.0])
    res = annual_energy([3.0, 10.0], [5e3, 5e3], hist)
    assert res.capacity_factor == pytest.approx(1.0, abs=1e-15)
    assert res.mean_power_W == pytest.approx(5e3, rel=1e-15)
    assert annual_energy([3.0, 10.0], [5e3, 5e3], hist, rated_power_W=1e4).capacity_factor == pytest.approx(0.5)
    assert annual_energy([0.0, 200.0], [5e3, 5e3], Weibull(2.0, 8.0)).capacity_factor == pytest.approx(1.0, abs=1e-14)


def test_a_curve_that_never_delivers_has_no_capacity_factor():
    """Issue 20: a consuming curve printed 'rated power -21.41 W' and 'capacity factor -3.65'; an all-failed one 'nan'."""
    res = annual_energy([3.0, 10.0], [-10.0, -5.0], Rayleigh(6.0))
    assert res.aep_Wh < 0 and res.capacity_factor is None and res.rated_power_W is None
    failed = annual_energy([3.0, 10.0], [math.nan, math.nan], Rayleigh(6.0))
    assert failed.aep_Wh == 0.0 and failed.capacity_factor is None and failed.rated_power_W is None
    rated = annual_energy([3.0, 10.0], [-10.0, -5.0], Rayleigh(6.0), rated_power_W=100.0)
    assert rated.rated_power_W == 100.0 and rated.capacity_factor is None  # a net consumer: no share of a rating


def test_a_curve_of_one_point():
    """One speed: the curve is that point, zero power elsewhere (a histogram bin at it gets its power)."""
    res = annual_energy([10.0], [500.0], Histogram([10.0, 12.0], [1.0, 1.0]))
    assert res.aep_Wh == pytest.approx(500.0 * 0.5 * 8766.0, rel=1e-15)
    assert annual_energy([10.0], [500.0], Rayleigh(6.0)).aep_Wh == 0.0
    assert cut_in_speed([10.0], [500.0]) == 10.0 and tuple(rated_point([10.0], [500.0])) == (10.0, 500.0)


@pytest.mark.parametrize("dist", [Weibull(2.0, 8.0), Rayleigh(6.0), Histogram([4.0, 5.0, 6.0, 7.0], [1, 2, 3, 4])])
def test_nan_power_counts_as_zero_and_is_listed(dist):
    """An infeasible speed (NaN power) is a zero of the curve, and the result names it."""
    speeds = [3.0, 4.0, 5.0, 6.0, 7.0]
    with_gap = annual_energy(speeds, [0.0, 100.0, math.nan, 300.0, 400.0], dist)
    zeroed = annual_energy(speeds, [0.0, 100.0, 0.0, 300.0, 400.0], dist)
    assert with_gap.aep_Wh == zeroed.aep_Wh
    assert with_gap.missing_speeds_m_s == (5.0,) and zeroed.missing_speeds_m_s == ()
    assert with_gap.to_dict()["missing_speeds_m_s"] == [5.0]


# --- refusals ---------------------------------------------------------------------------------------------------

@pytest.mark.parametrize("text", ["0,8", "-1,8", "2", "2,0", "2,-3", "a,b", "nan,8", "2,8,1", "", "1e3,8"])
def test_weibull_option_refuses_bad_values(text):
    with pytest.raises(InputError) as err:
        parse_weibull(text)
    msg = str(err.value)
    assert msg.startswith("--weibull: expected K,C with ") and "[m/s]" in msg and "\n" not in msg


def test_weibull_option_message():
    with pytest.raises(InputError, match=r"^--weibull: expected K,C with 0.1 <= K <= 100 \[-\] and 0 < C <= 1000 "
                                         r"\[m/s\], e.g. 2,8$"):
        parse_weibull("2")
    assert parse_weibull(" 2.0, 8 ") == Weibull(2.0, 8.0)


@pytest.mark.parametrize("text", ["0", "-3", "x", "inf", "nan", "1e4"])
def test_rayleigh_option_refuses_bad_values(text):
    with pytest.raises(InputError, match=r"^--rayleigh: expected MEAN with 0 < MEAN <= 1000 \[m/s\], e.g. 6.5$"):
        parse_rayleigh(text)
    assert parse_rayleigh("6.5") == Rayleigh(6.5)


@pytest.mark.parametrize("make", [lambda: Weibull(0.0, 8.0), lambda: Weibull(2.0, -1.0), lambda: Rayleigh(0.0),
                                  lambda: Weibull("2", 8.0), lambda: Histogram([1.0, 1.0], [1, 1]),
                                  lambda: Histogram([1.0, 2.0], [1, -1]), lambda: Histogram([1.0], [0.0])])
def test_distributions_refuse_out_of_range_parameters(make):
    with pytest.raises(InputError):
        make()


@pytest.mark.parametrize("speeds,power,what", [
    ([3.0, 2.0], [1.0, 1.0], "strictly increasing"),
    ([], [], "1 to 100000 points"),
    ([3.0, 4.0], [1.0], "one power per speed"),
    ([-1.0, 4.0], [1.0, 1.0], ">= 0"),
    ([3.0, 4.0], [1.0, math.inf], "finite power"),
    ([3.0, "x"], [1.0, 1.0], "list of numbers"),
])
def test_annual_energy_refuses_bad_curves(speeds, power, what):
    with pytest.raises(InputError, match=what):
        annual_energy(speeds, power, Rayleigh(6.0))


def test_annual_energy_refuses_other_arguments():
    with pytest.raises(InputError, match="distribution"):
        annual_energy([3.0, 4.0], [1.0, 1.0], "weibull")
    with pytest.raises(InputError, match="hours_per_year"):
        annual_energy([3.0, 4.0], [1.0, 1.0], Rayleigh(6.0), hours_per_year=0.0)
    with pytest.raises(InputError, match="rated_power_W"):
        annual_energy([3.0, 4.0], [1.0, 1.0], Rayleigh(6.0), rated_power_W=-1.0)


def _csv(tmp_path, text, name="wind.csv"):
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return path


@pytest.mark.parametrize("text,what", [
    ("speed_m_s,hours\n3,secret\n", r"line 2, column hours: not a number; expected a finite number >= 0 \[h\]"),
    ("speed_m_s,hours\n3,10\n5,20\n4,30\n", r"line 4, column speed_m_s: not above the previous row's \(line 3\); "
                                            "expected strictly increasing speeds"),
    ("", "the file is empty"),
    ("\n# only a comment\n\n", "the file is empty"),
    ("speed_m_s,hours\n3,10\n4,-2\n", r"line 3, column hours: negative; expected a finite number >= 0 \[h\]"),
    ("speed_m_s,hours\n", "0 rows after the header; expected 1 to 100000 rows"),
    ("speed_m_s,hours,frequency\n3,1,1\n", "one of hours, frequency"),
    ("speed,hours\n3,1\n", "speed_m_s"),
    ("speed_m_s,hours,hours\n3,1,1\n", "column hours appears twice"),
    ("speed_m_s,hours\n3\n", "line 2 has 1 fields, no hours"),
    ("speed_m_s,frequency\n-3,1\n", r"line 2, column speed_m_s: negative; expected a finite number >= 0 \[m/s\]"),
    ("speed_m_s,frequency\n3,inf\n", "line 2, column frequency: not finite"),
    ("speed_m_s,hours\n3,0\n4,0\n", "column hours sums to 0; expected a positive, finite sum"),
])
def test_histogram_file_refused_with_file_line_and_column(tmp_path, text, what):
    path = _csv(tmp_path, text)
    with pytest.raises(InputError, match=what) as err:
        read_histogram(path)
    msg = str(err.value)
    assert msg.startswith(f"wind histogram {path}: ") and "\n" not in msg
    assert "secret" not in msg  # the file's text is never quoted


def test_histogram_file_refusals_at_the_edges(tmp_path):
    with pytest.raises(InputError, match="cannot read"):
        read_histogram(tmp_path / "missing.csv")
    big = "speed_m_s,hours\n" + "".join(f"{i},1\n" for i in range(100_001))
    with pytest.raises(InputError, match="100001 rows after the header; expected 1 to 100000 rows"):
        read_histogram(_csv(tmp_path, big))
    with pytest.raises(InputError, match=r"^--histogram w\.csv: "):
        read_histogram(_csv(tmp_path, "", "w.csv"), what="--histogram w.csv")


def test_histogram_file_read(tmp_path):
    """Comments, blank lines, a byte-order mark and extra columns are allowed; weights normalised."""
    path = _csv(tmp_path, "\ufeff# site A\nspeed_m_s, frequency ,note\n\n3,1,x\n5,3,y\n# end\n8,4,z\n")
    h = read_histogram(path)
    np.testing.assert_array_equal(h.speeds_m_s, [3.0, 5.0, 8.0])
    np.testing.assert_allclose(h.frequencies, [0.125, 0.375, 0.5])
    assert str(path) in h.describe()


# --- properties -------------------------------------------------------------------------------------------------

_SPEEDS = np.array([0.0, 2.5, 3.0, 4.5, 6.0, 8.0, 11.0, 15.0, 20.0, 25.0])
_DISTS = [Weibull(2.0, 8.0), Weibull(0.8, 5.0), Weibull(3.5, 12.0), Rayleigh(6.5),
          Histogram([1.0, 3.5, 5.0, 7.0, 9.0, 13.0, 22.0, 28.0], [5, 20, 40, 30, 25, 10, 2, 1])]
_powers = st.lists(st.floats(-1e5, 1e5, allow_nan=False), min_size=_SPEEDS.size, max_size=_SPEEDS.size).map(np.array)


@settings(max_examples=60)
@given(p1=_powers, p2=_powers, a=st.floats(-10, 10), b=st.floats(-10, 10), d=st.sampled_from(_DISTS))
def test_aep_is_linear_in_the_power_curve(p1, p2, a, b, d):
    """AEP(a P1 + b P2) = a AEP(P1) + b AEP(P2), to rounding."""
    e1, e2 = annual_energy(_SPEEDS, p1, d).aep_Wh, annual_energy(_SPEEDS, p2, d).aep_Wh
    combined = annual_energy(_SPEEDS, a * p1 + b * p2, d).aep_Wh
    scale = (abs(a) * annual_energy(_SPEEDS, np.abs(p1), d).aep_Wh
             + abs(b) * annual_energy(_SPEEDS, np.abs(p2), d).aep_Wh)
    assert abs(combined - (a * e1 + b * e2)) <= 1e-12 * scale + 1e-9


@settings(max_examples=60)
@given(p=_powers, extra=st.lists(st.floats(0, 1e5), min_size=_SPEEDS.size, max_size=_SPEEDS.size).map(np.array),
       d=st.sampled_from(_DISTS))
def test_aep_is_monotone_in_the_power_curve(p, extra, d):
    """P1 <= P2 everywhere: AEP(P1) <= AEP(P2) (exactly for the continuous distributions)."""
    low, high = annual_energy(_SPEEDS, p, d).aep_Wh, annual_energy(_SPEEDS, p + extra, d).aep_Wh
    slack = 0.0 if not isinstance(d, Histogram) else 1e-12 * (abs(low) + abs(high))
    assert low <= high + slack


# --- cut-in and rated points ------------------------------------------------------------------------------------

@pytest.mark.parametrize("speeds,power,cut_in", [
    ([2, 4, 6, 8, 10], [-100, -50, 150, 400, 400], 4.5),      # crossing interpolated between 4 and 6
    ([1, 2, 3], [5, 6, 7], 1.0),                               # positive from the first point
    ([1, 2, 3, 4], [10, -5, 0, 20], 3.0),                      # an early blip does not count; a zero is the crossing
    ([0, 1, 2], [0, 0, 5], 1.0),
    ([1, 2, 3, 4, 5], [-10, math.nan, 10, math.nan, 30], 4.0),  # a stalled speed is a zero, never bridged
    ([4, 6, 8], [-177, math.nan, 207], 6.0),                    # issue 20: was 5.85, across the stalled 6 m/s
    ([1, 2, 3, 4], [-10, 10, 20, math.nan], 1.5),              # a trailing infeasible speed does not end production
    ([1, 2, 3], [1, 2, -1], 1.0),                              # positive from the first point up to rated
    ([1, 2, 3], [-1, -2, -1], None),                           # never delivers: no rated point, no cut-in
    ([1, 2], [math.nan, math.nan], None),
])
def test_cut_in_speed(speeds, power, cut_in):
    assert cut_in_speed(speeds, power) == (None if cut_in is None else pytest.approx(cut_in, rel=1e-15))


def test_rated_point():
    """Rated power given: first crossing, interpolated; not given: the first point at the maximum."""
    speeds, power = [2, 4, 6, 8, 10, 12], [-100, -50, 150, 400, 400, 380]
    assert tuple(rated_point(speeds, power)) == (8.0, 400.0)
    assert rated_point(speeds, power, 300.0).speed_m_s == pytest.approx(6.0 + 2.0 * 150.0 / 250.0, rel=1e-15)
    assert rated_point(speeds, power, 400.0).speed_m_s == 8.0
    assert rated_point([3, 4], [10, 20], 5.0).speed_m_s == 3.0
    assert tuple(rated_point(speeds, power, 500.0)) == (None, None)  # reached at no speed: no rated point
    assert rated_point([1, 2, 3], [100, math.nan, 300], 200.0).speed_m_s == pytest.approx(2.0 + 200.0 / 300.0)
    assert rated_point([1, 2], [100, 299.9], 300.0).speed_m_s == 2.0  # within 0.1 % of it: reached there
    assert tuple(rated_point([1, 2], [-5.0, -1.0])) == (None, None)
    with pytest.raises(InputError, match="rated_power_W"):
        rated_point(speeds, power, 0.0)


# --- the awesIO document ----------------------------------------------------------------------------------------

# A minimal transcription of the required fields and types of awesIO's power-curves schema,
# https://github.com/awegroup/awesIO src/awesio/schemas/power_curves_schema.yml at
# 120b7417bf38f97c93857da37537316b5f9bb576 (JSON Schema draft-07; properties left out are optional there).
_NUMBERS = {"type": "array", "items": {"type": "number"}}
AWESIO_POWER_CURVES = {
    "type": "object",
    "required": ["metadata", "altitudes", "reference_wind_speeds", "power_curves"],
    "properties": {
        "metadata": {
            "type": "object",
            "required": ["name", "description", "note", "awesIO_version", "schema", "time_created", "model_config"],
            "properties": {
                "name": {"type": "string"}, "description": {"type": "string"}, "note": {"type": "string"},
                "awesIO_version": {"type": "string"}, "schema": {"type": "string", "const": "power_curves_schema.yml"},
                "time_created": {"type": "string"}, "model_config": {"type": "object"},
                "wind_resource": {"type": "object", "required": ["reference_height"],
                                  "properties": {"reference_height": {"type": "number", "minimum": 0}}},
            },
        },
        "altitudes": _NUMBERS,
        "reference_wind_speeds": _NUMBERS,
        "power_curves": {"type": "array", "items": {
            "type": "object",
            "required": ["profile_id", "wind_profile", "wind_speed_data"],
            "properties": {
                "profile_id": {"type": "integer", "minimum": 1},
                "probability_weight": {"type": "number", "minimum": 0, "maximum": 1},
                "wind_profile": {"type": "object", "required": ["u_normalized", "v_normalized"],
                                 "properties": {"u_normalized": _NUMBERS, "v_normalized": _NUMBERS}},
                "wind_speed_data": {"type": "array", "items": {
                    "type": "object", "required": ["wind_speed", "performance"],
                    "properties": {
                        "wind_speed": {"type": "number", "minimum": 0},
                        "performance": {"type": "object", "properties": {"power": {"type": "object", "properties": {
                            "average_cycle_power": {"type": "number"}, "average_reel_out_power": {"type": "number"},
                            "average_reel_in_power": {"type": "number"}}}}},
                    }}},
            }}},
    },
}

_TYPES = {"object": dict, "array": list, "string": str, "number": (int, float), "integer": int}


def schema_errors(value, schema, where="$"):
    """The JSON-Schema keywords used above (type, required, properties, items, const, minimum, maximum)."""
    kind = schema.get("type")
    if kind and (not isinstance(value, _TYPES[kind]) or isinstance(value, bool)):
        return [f"{where}: not {kind}"]
    errors = [f"{where}: no {key}" for key in schema.get("required", []) if key not in value]
    if "const" in schema and value != schema["const"]:
        errors.append(f"{where}: not {schema['const']}")
    if "minimum" in schema and value < schema["minimum"]:
        errors.append(f"{where}: below {schema['minimum']}")
    if "maximum" in schema and value > schema["maximum"]:
        errors.append(f"{where}: above {schema['maximum']}")
    for key, sub in schema.get("properties", {}).items():
        if key in value:
            errors += schema_errors(value[key], sub, f"{where}.{key}")
    if "items" in schema:
        for i, item in enumerate(value):
            errors += schema_errors(item, schema["items"], f"{where}[{i}]")
    return errors


def _document(**changes):
    speeds = np.arange(3.0, 13.0)
    power = np.array([-400.0, -100.0, 250.0, 900.0, 1800.0, 3000.0, 4200.0, 5000.0, 5000.0, math.nan])
    args = dict(name="rrs power curve", description="tetherwing RRS preset, optimised bridle angles",
                speeds_m_s=speeds, power_W=power,
                controls=[{"beta1_deg": 60.0 + i, "beta2_deg": np.float64(10.0)} for i in range(9)] + [None],
                aep=annual_energy(speeds, power, Rayleigh(6.0)),
                metadata={"time_created": "2026-01-02T03:04:05+00:00", "model_config": {"preset": "rrs", "sets": 3},
                          "wind_resource": {"reference_height": 10.0}})
    args.update(changes)
    return power_curve_document(**args)


def test_awesio_document_carries_the_schema_fields():
    doc = _document()
    assert schema_errors(doc, AWESIO_POWER_CURVES) == []
    meta = doc["metadata"]
    assert meta["schema"] == SCHEMA == "power_curves_schema.yml" and meta["awesIO_version"] == AWESIO_VERSION
    assert doc["reference_wind_speeds"] == [float(v) for v in range(3, 13)]
    data = doc["power_curves"][0]["wind_speed_data"]
    assert data[4] == {"wind_speed": 7.0, "performance": {"power": {"average_cycle_power": 1800.0}}}
    assert data[-1] == {"wind_speed": 12.0, "performance": {}}  # infeasible: the section, no power
    tool = doc["tetherwing"]
    assert tool["infeasible_wind_speeds_m_s"] == [12.0]
    assert tool["cut_in_wind_speed_m_s"] == pytest.approx(4.0 + 100.0 / 350.0)
    assert (tool["rated_wind_speed_m_s"], tool["rated_power_W"]) == (10.0, 5000.0)
    assert tool["annual_energy"]["aep_Wh"] == doc_aep() and tool["controls"][-1] is None
    assert len(tool["controls"]) == len(data)


def doc_aep():
    speeds = np.arange(3.0, 13.0)
    power = [-400.0, -100.0, 250.0, 900.0, 1800.0, 3000.0, 4200.0, 5000.0, 5000.0, math.nan]
    return annual_energy(speeds, power, Rayleigh(6.0)).aep_Wh


def test_schema_transcription_catches_a_broken_document():
    """The checker above is not vacuous: each of these breaks one rule of the schema."""
    doc = _document()
    del doc["metadata"]["note"]
    doc["power_curves"][0]["profile_id"] = 0
    doc["power_curves"][0]["wind_speed_data"][0]["wind_speed"] = -1.0
    doc["altitudes"] = ["high"]
    assert sorted(schema_errors(doc, AWESIO_POWER_CURVES)) == sorted([
        "$.metadata: no note", "$.power_curves[0].profile_id: below 1",
        "$.power_curves[0].wind_speed_data[0].wind_speed: below 0", "$.altitudes[0]: not number"])


def test_awesio_document_round_trips_through_yaml(tmp_path):
    """Written, read back with yaml.safe_load: the same document (floats exact, the time stays text)."""
    doc = _document()
    path = write_power_curve_yaml(tmp_path / "out" / "power_curve.yml", doc)
    text = path.read_text(encoding="utf-8")
    assert text.startswith("# awesIO power_curves_schema.yml")
    back = yaml.safe_load(text)
    assert back == doc
    assert schema_errors(back, AWESIO_POWER_CURVES) == []
    assert isinstance(back["metadata"]["time_created"], str)


def test_awesio_defaults_and_refusals():
    doc = power_curve_document(name="n", description="d", speeds_m_s=[3.0, 8.0], power_W=[100.0, 900.0])
    assert datetime.datetime.fromisoformat(doc["metadata"]["time_created"]).tzinfo is not None
    assert doc["metadata"]["model_config"] == {} and "the wind is uniform" in doc["metadata"]["note"]
    assert doc["metadata"]["wind_resource"] == {"reference_height": 100.0} and doc["altitudes"] == [0.0, 100.0]
    assert "controls" not in doc["tetherwing"] and "annual_energy" not in doc["tetherwing"]
    assert doc["tetherwing"]["cut_in_wind_speed_m_s"] == 3.0
    given = power_curve_document(name="n", description="d", speeds_m_s=[3.0, 8.0], power_W=[100.0, 900.0],
                                 cut_in_m_s=2.5, rated_speed_m_s=7.0, rated_power_W=800.0)
    assert [given["tetherwing"][k] for k in ("cut_in_wind_speed_m_s", "rated_wind_speed_m_s", "rated_power_W")] \
        == [2.5, 7.0, 800.0]
    for bad, what in [(dict(metadata={"schema": "x.yml"}), "metadata.schema"),
                      (dict(metadata={"wind_resource": {"n_clusters": 1}}), "reference_height"),
                      (dict(metadata={"model_config": 3}), "model_config"),
                      (dict(controls=[{}]), "one entry"), (dict(controls=[object()] * 10), "controls"),
                      (dict(aep=3.0), "aep"), (dict(name=""), "name"), (dict(cut_in_m_s=-1.0), "cut_in_m_s")]:
        with pytest.raises(InputError, match=what):
            _document(**bad)
    with pytest.raises(InputError, match="power-curves document"):
        write_power_curve_yaml("-", {"metadata": {"schema": "system_schema.yml"}})
