"""Wind inputs (tetherwing.wind): IEC spectra and parameters, turbulence synthesis, extreme events, wind files.

Each test's docstring states where its truth comes from. Reference case: hub height 100 m, so
Lambda_1 = 42 m, Kaimal L_u = 340.2 m and L_v = 113.4 m, von Karman xL_u = 147 m; V = 10 m/s,
I = 0.16 (sigma_u = 1.6 m/s); 600 s at 0.1 s.
"""

import math

import numpy as np
import pytest
from scipy.integrate import quad
from scipy.optimize import brentq
from scipy.signal import welch

from tetherwing.errors import InputError
from tetherwing.wind import (EDC_DURATION_S, EOG_DURATION_S, KAIMAL_LATERAL_SIGMA_RATIO, REFERENCE_INTENSITY,
                             REFERENCE_SPEED, edc_amplitude, edc_direction, eog_amplitude, eog_speed, extreme_speeds,
                             kaimal, kaimal_length_scales, ntm_sigma, read_wind_file, turbulence_scale_parameter,
                             turbulence_series, von_karman, von_karman_length_scale)
from tetherwing.wind import series as wind_series

V, TI, SIGMA = 10.0, 0.16, 1.6
LAMBDA1 = 42.0
L_U, L_V = 340.2, 113.4
VK_L_U = 147.0


def periodogram(x, dt):
    """One-sided periodogram of one period (x without its repeated end) on its FFT grid [m² s⁻² Hz⁻¹]."""
    n = x.size
    p = 2.0 * np.abs(np.fft.rfft(x)) ** 2 * dt / n
    return np.arange(n // 2 + 1) / (n * dt), p


# --- IEC tables and parameters -------------------------------------------------------------


def test_class_tables():
    """IEC 61400-1 V_ref 50 / 42.5 / 37.5 m/s and I_ref 0.18 / 0.16 / 0.14 / 0.12 (pyIECWind theory, welib);
    V_e50 = 1.4 V_ref, V_e1 = 0.8 V_e50 worked by hand: class I 70 and 56, II 59.5 and 47.6, III 52.5 and 42."""
    assert REFERENCE_SPEED == {"I": 50.0, "II": 42.5, "III": 37.5}
    assert REFERENCE_INTENSITY == {"A+": 0.18, "A": 0.16, "B": 0.14, "C": 0.12}
    for cls, (e50, e1) in {"I": (70.0, 56.0), "II": (59.5, 47.6), "III": (52.5, 42.0)}.items():
        got = extreme_speeds(cls)
        assert got.v_e50 == pytest.approx(e50, rel=1e-15) and got.v_e1 == pytest.approx(e1, rel=1e-15)
    with pytest.raises(InputError, match=r"wind\.iec_class.*I, II, III"):
        extreme_speeds("IV")


def test_iec_parameters():
    """Lambda_1 = 0.7 z up to 60 m, then 42 m; sigma_1 = I_ref (0.75 V + 5.6): 0.16 x 16.85 = 2.696 m/s at 15 m/s;
    Kaimal 8.1 and 2.7 Lambda_1; von Karman 3.5 Lambda_1, which is Burton's 73.5 m for ed. 2's Lambda_1 = 21 m."""
    assert turbulence_scale_parameter(30.0) == pytest.approx(21.0)
    assert turbulence_scale_parameter(60.0) == pytest.approx(42.0)
    assert turbulence_scale_parameter(100.0) == 42.0
    assert np.allclose(turbulence_scale_parameter([10.0, 200.0]), [7.0, 42.0])
    assert ntm_sigma(15.0, REFERENCE_INTENSITY["A"]) == pytest.approx(2.696, rel=1e-14)
    assert kaimal_length_scales(LAMBDA1) == pytest.approx((L_U, L_V))
    assert KAIMAL_LATERAL_SIGMA_RATIO == 0.8
    assert von_karman_length_scale(21.0) == pytest.approx(73.5)


# --- spectra ---------------------------------------------------------------------------------


@pytest.mark.parametrize("psd, tol", [
    (lambda f: kaimal(f, SIGMA, L_U, V), 1e-8),
    (lambda f: von_karman(f, SIGMA, VK_L_U, V), 2e-4),
    (lambda f: von_karman(f, SIGMA, VK_L_U / 2, V, "lateral"), 2e-4),
])
def test_spectra_integrate_to_their_variance(psd, tol):
    """A one-sided PSD integrates to sigma² over [0, inf): exactly for Kaimal, to 1.4e-4 for von Karman, whose
    70.8 is 70.78 rounded (Burton Eqs. 2.23, 2.24, 2.26)."""
    total = quad(psd, 0.0, np.inf, limit=400)[0]
    assert total == pytest.approx(SIGMA ** 2, rel=tol)


def test_spectra_low_frequency_limit():
    """At f = 0 each form is 4 sigma² L / V (the n -> 0 limit of 4n / (...) divided by f)."""
    assert kaimal(0.0, SIGMA, L_U, V) == pytest.approx(4.0 * SIGMA ** 2 * L_U / V, rel=1e-15)
    for component in ("longitudinal", "lateral"):
        assert von_karman(0.0, SIGMA, VK_L_U, V, component) == pytest.approx(4.0 * SIGMA ** 2 * VK_L_U / V, rel=1e-15)


def test_spectra_high_frequency_constants():
    """Two checks of the constants against facts stated independently of them.

    Burton (section 2.6.4): Kaimal and von Karman reach the same -5/3 tail when L_1u = (70.8/36)^(5/4) xL_u =
    2.329 xL_u. Kolmogorov isotropy: in the inertial range the lateral spectrum is 4/3 of the longitudinal one,
    which the von Karman pair must give with xL_v = xL_u / 2 and sigma_v = sigma_u: it does to rounding, since
    283.2 = 4 x 70.8 and 755.2 = 8/3 x 283.2 (n_v = n_u / 2); the IEC Kaimal pair gives 0.8^2 3^(2/3) = 1.3313.
    """
    f = 1e4  # n = 1.5e5: deep in the tail
    ratio = kaimal(f, SIGMA, 2.329 * VK_L_U, V) / von_karman(f, SIGMA, VK_L_U, V)
    assert ratio == pytest.approx(1.0, abs=1e-4)
    lateral = von_karman(f, SIGMA, VK_L_U / 2, V, "lateral") / von_karman(f, SIGMA, VK_L_U, V)
    assert lateral == pytest.approx(4.0 / 3.0, rel=1e-9)
    kaimal_lateral = kaimal(f, 0.8 * SIGMA, L_V, V) / kaimal(f, SIGMA, L_U, V)
    assert kaimal_lateral == pytest.approx(4.0 / 3.0, rel=2e-3)


def test_the_spectra_page_figures():
    """docs/wind.md's figures, computed: the von Karman pair (70.8 for 70.78) integrates to 0.99986 sigma²; the
    lateral pair shares its -5/3 tail with Kaimal's at L_1v = (755.2 283.2^(-11/6) 6^(5/3))^(-3/2) xL_v =
    3.0254 xL_v, not Burton's 3.2054; a 600 s grid misses the Kaimal variance below 1/1200 Hz, about 10 % at
    10 m/s with L_u = 340.2 m."""
    for psd in (lambda f: von_karman(f, SIGMA, VK_L_U, V), lambda f: von_karman(f, SIGMA, VK_L_U / 2, V, "lateral")):
        assert round(quad(psd, 0.0, np.inf, limit=400)[0] / SIGMA ** 2, 5) == 0.99986
    closed = (755.2 * 283.2 ** (-11 / 6) * 6.0 ** (5 / 3)) ** -1.5
    assert round(closed, 4) == 3.0254
    f = 1e4  # deep in the tail
    assert kaimal(f, SIGMA, closed * VK_L_U / 2, V) / von_karman(f, SIGMA, VK_L_U / 2, V, "lateral") == pytest.approx(
        1.0, abs=1e-4)
    assert abs(kaimal(f, SIGMA, 3.2054 * VK_L_U / 2, V) / von_karman(f, SIGMA, VK_L_U / 2, V, "lateral") - 1.0) > 0.03
    missed = quad(lambda f: kaimal(f, SIGMA, L_U, V), 0.0, 1.0 / 1200.0)[0] / SIGMA ** 2
    assert round(missed, 2) == 0.10


def test_von_karman_refuses_unknown_component():
    """Only the two components the formulas cover."""
    with pytest.raises(InputError, match=r"wind\.component.*longitudinal, lateral"):
        von_karman(1.0, SIGMA, VK_L_U, V, "vertical")


# --- turbulence synthesis --------------------------------------------------------------------


@pytest.mark.parametrize("spectrum, l_u", [("kaimal", L_U), ("von-karman", VK_L_U)])
def test_periodogram_is_the_target_on_the_fft_grid(spectrum, l_u):
    """Random phases and fixed amplitudes: the periodogram of every seed is c S(f_k) exactly (to rounding), with
    c = 1 unscaled and c = sigma² / (variance of the resolved bins) rescaled. The Nyquist ordinate is S/2, as the
    expected periodogram of a sampled Gaussian process is (its Fourier coefficient is real). c is compared with the
    integral of S over the resolved band [df/2, f_N] by quadrature, within the 1 % of the midpoint rule."""
    psd = kaimal if spectrum == "kaimal" else von_karman
    band = quad(lambda x: psd(x, SIGMA, l_u, V), 0.5 / 600.0, 5.0, limit=500, points=[0.01, 0.1, 1.0])[0]
    for seed in (0, 1, 7):
        for rescale, c in ((False, 1.0), (True, SIGMA ** 2 / band)):
            s = turbulence_series(V, TI, l_u, spectrum=spectrum, seed=seed, rescale=rescale)
            f, p = periodogram(s.u_m_s[:-1], s.dt_s)
            ratio = p[1:-1] / psd(f[1:-1], SIGMA, l_u, V)
            assert np.ptp(ratio) < 1e-9 * ratio.mean()
            assert ratio.mean() == pytest.approx(c, rel=1e-2)
            assert p[-1] / 2.0 == pytest.approx(0.5 * ratio.mean() * psd(f[-1], SIGMA, l_u, V), rel=1e-9)


@pytest.mark.parametrize("spectrum, l_u", [("kaimal", L_U), ("von-karman", VK_L_U)])
def test_welch_average_over_seeds_matches_target(spectrum, l_u):
    """An estimator that does not share the synthesis grid: Welch (60 s Hann segments, half overlap) averaged over
    M = 8 seeds in log-spaced bands from the 8th segment bin (0.133 Hz) to Nyquist, unscaled series. The bound is
    4 standard errors of the seed mean, the error estimated from the seeds' scatter. Below the 8th bin the Hann
    window's leakage from the steep low-frequency peak biases the estimate by +5 % (measured), so those bands are
    left out."""
    psd = kaimal if spectrum == "kaimal" else von_karman
    estimates = []
    for seed in range(8):
        s = turbulence_series(V, TI, l_u, spectrum=spectrum, seed=seed, rescale=False)
        f, p = welch(s.u_m_s[:-1], fs=1.0 / s.dt_s, window="hann", nperseg=600, noverlap=300, detrend=False)
        estimates.append(p)
    estimates = np.array(estimates)
    target = psd(f, SIGMA, l_u, V)
    edges = np.unique(np.round(np.geomspace(8, 301, 8)).astype(int))
    for a, b in zip(edges[:-1], edges[1:]):
        band = estimates[:, a:b].mean(axis=1)
        error = band.std(ddof=1) / math.sqrt(band.size)
        assert abs(band.mean() - target[a:b].mean()) < 4.0 * error, (f[a], f[b - 1])


def test_variance_and_mean():
    """Rescaled, the variance over one period is sigma² to rounding (Parseval: it is the sum of the bin
    variances, whatever the seed); unscaled, it is the resolved band's integral within the midpoint rule's 1 %.
    The mean is zero: the f = 0 bin carries nothing."""
    band = quad(lambda x: kaimal(x, SIGMA, L_U, V), 0.5 / 600.0, 5.0, limit=500, points=[0.01, 0.1, 1.0])[0]
    for seed in (0, 3):
        s = turbulence_series(V, TI, L_U, seed=seed)
        u = s.u_m_s[:-1]
        assert u.var() == pytest.approx(SIGMA ** 2, rel=1e-12)
        assert s.sigma_u == pytest.approx(SIGMA, rel=1e-12)
        assert abs(u.mean()) < 1e-12 * SIGMA
        raw = turbulence_series(V, TI, L_U, seed=seed, rescale=False)
        assert raw.u_m_s[:-1].var() == pytest.approx(band, rel=1e-2)
        assert raw.sigma_u ** 2 == pytest.approx(raw.u_m_s[:-1].var(), rel=1e-12)


def test_odd_sample_count():
    """Odd N has no Nyquist bin: the periodogram is still the rescaled target on every bin and sigma exact."""
    s = turbulence_series(V, TI, L_U, duration_s=60.5, dt_s=0.5, seed=4)
    u = s.u_m_s[:-1]
    assert u.size == 121 and u.var() == pytest.approx(SIGMA ** 2, rel=1e-12)
    f, p = periodogram(u, s.dt_s)
    ratio = p[1:] / kaimal(f[1:], SIGMA, L_U, V)
    assert np.ptp(ratio) < 1e-9 * ratio.mean()


def test_time_grid_is_periodic():
    """t = 0, dt, ..., duration inclusive, and the last sample repeats the first (the series is periodic)."""
    s = turbulence_series(V, TI, L_U, duration_s=60.0, dt_s=0.25, lateral=True)
    assert s.t_s.size == 241 and s.t_s[0] == 0.0 and s.t_s[-1] == 60.0
    assert np.allclose(np.diff(s.t_s), 0.25, rtol=0, atol=1e-12) and s.dt_s == 0.25
    assert s.u_m_s[-1] == s.u_m_s[0] and s.v_m_s[-1] == s.v_m_s[0]
    with pytest.raises(ValueError):
        s.u_m_s[0] = 0.0  # read-only: the dataclass is frozen and so are its arrays


def test_determinism():
    """The same seed gives the same arrays; other seeds differ; u does not depend on ``lateral``. Pinned values
    (seed 0, reference case) guard reproducibility across numpy versions and platforms to FFT rounding."""
    a = turbulence_series(V, TI, L_U, seed=0, lateral=True)
    b = turbulence_series(V, TI, L_U, seed=0, lateral=True)
    assert np.array_equal(a.u_m_s, b.u_m_s) and np.array_equal(a.v_m_s, b.v_m_s)
    assert np.array_equal(a.u_m_s, turbulence_series(V, TI, L_U, seed=0).u_m_s)
    for seed in (1, 2):
        other = turbulence_series(V, TI, L_U, seed=seed, lateral=True)
        assert np.max(np.abs(other.u_m_s - a.u_m_s)) > 0.5 * SIGMA
        assert np.max(np.abs(other.v_m_s - a.v_m_s)) > 0.5 * SIGMA
    assert np.max(np.abs(a.v_m_s / 0.8 - a.u_m_s)) > 0.5 * SIGMA  # v has its own phases
    pinned = {1: 1.3875814167071678, 3000: 1.695650556627515}
    for j, value in pinned.items():
        assert a.u_m_s[j] == pytest.approx(value, rel=1e-9)
    assert a.v_m_s[1] == pytest.approx(-0.9409966589876437, rel=1e-9)
    assert a.v_m_s[3000] == pytest.approx(-0.7663476462259579, rel=1e-9)


def test_lateral_kaimal():
    """IEC Table B.1: sigma_v = 0.8 sigma_u and L_v = 2.7 Lambda_1 = L_u / 3. The v periodogram is proportional to
    the lateral Kaimal spectrum (constant ratio) and not to the longitudinal one (ratio varies by far more)."""
    s = turbulence_series(V, TI, L_U, seed=5, lateral=True)
    v = s.v_m_s[:-1]
    assert s.sigma_v == pytest.approx(0.8 * SIGMA, rel=1e-12) and v.std() == pytest.approx(1.28, rel=1e-12)
    assert s.lateral_length_scale_m == pytest.approx(L_V)
    f, p = periodogram(v, s.dt_s)
    lateral = p[1:-1] / kaimal(f[1:-1], 0.8 * SIGMA, L_V, V)
    longitudinal = p[1:-1] / kaimal(f[1:-1], 0.8 * SIGMA, L_U, V)
    assert np.ptp(lateral) < 1e-9 * lateral.mean()
    assert np.ptp(longitudinal) > 0.5 * longitudinal.mean()
    off = turbulence_series(V, TI, L_U, seed=5)
    assert not off.v_m_s.any() and off.sigma_v == 0.0


def test_lateral_von_karman_is_isotropic():
    """Isotropic von Karman (Burton Eq. 2.31): xL_v = xL_u / 2, sigma_v = sigma_u; v follows the lateral form."""
    s = turbulence_series(V, TI, VK_L_U, spectrum="von-karman", seed=2, lateral=True)
    assert s.sigma_v == pytest.approx(SIGMA, rel=1e-12) and s.lateral_length_scale_m == pytest.approx(VK_L_U / 2)
    f, p = periodogram(s.v_m_s[:-1], s.dt_s)
    ratio = p[1:-1] / von_karman(f[1:-1], SIGMA, VK_L_U / 2, V, "lateral")
    assert np.ptp(ratio) < 1e-9 * ratio.mean()
    chosen = turbulence_series(V, TI, VK_L_U, spectrum="von-karman", seed=2, lateral=True, lateral_ratio=0.5,
                               lateral_length_scale_m=30.0)
    assert chosen.sigma_v == pytest.approx(0.8, rel=1e-12) and chosen.lateral_length_scale_m == 30.0


def test_zero_intensity_is_calm():
    """I = 0: no fluctuation at all (nothing to rescale)."""
    s = turbulence_series(V, 0.0, L_U, lateral=True)
    assert not s.u_m_s.any() and not s.v_m_s.any() and s.sigma_u == 0.0


@pytest.mark.parametrize("kwargs, name", [
    (dict(intensity=-1.0), r"wind\.turbulence_intensity = -1: expected a finite number in \[0, 1\]"),
    (dict(intensity=math.nan), r"wind\.turbulence_intensity = nan"),
    (dict(intensity=True), r"wind\.turbulence_intensity = True"),
    (dict(mean_speed_m_s=0.0), r"wind\.speed_m_s = 0: expected a finite number in \[0\.01, 200\]"),
    (dict(length_scale_m=-5.0), r"wind\.length_scale_m = -5"),
    (dict(duration_s=0.0), r"wind\.duration_s = 0: expected a finite number in \(0, 100000\] \[s\]"),
    (dict(dt_s=600.0), r"wind\.dt_s = 600: expected a finite number in \(0, 300\] \[s\]"),
    (dict(dt_s=1000.0), r"wind\.dt_s = 1000"),
    (dict(dt_s=0.0), r"wind\.dt_s = 0"),
    (dict(dt_s=0.0001), r"wind\.dt_s = 0\.0001: .* more than 1000000 samples"),
    (dict(dt_s=0.7), r"wind\.dt_s = 0\.7: expected a divisor of wind\.duration_s = 600"),
    (dict(spectrum="mann"), r"wind\.spectrum = text of 4 characters: expected one of kaimal, von-karman"),
    (dict(seed=-1), r"wind\.seed"),
    (dict(seed=1.5), r"wind\.seed"),
    (dict(lateral=True, lateral_ratio=3.0), r"wind\.lateral_ratio = 3: expected a finite number in \[0, 2\]"),
    (dict(lateral=True, lateral_length_scale_m=0.0), r"wind\.lateral_length_scale_m = 0"),
])
def test_bad_turbulence_inputs(kwargs, name):
    """Each bad input is one InputError line naming the scenario key and its accepted range."""
    args = dict(mean_speed_m_s=V, intensity=TI, length_scale_m=L_U)
    args.update(kwargs)
    positional = [args.pop(k) for k in ("mean_speed_m_s", "intensity", "length_scale_m")]
    with pytest.raises(InputError, match=name) as info:
        turbulence_series(*positional, **args)
    assert "\n" not in str(info.value)


def test_largest_sample_count_is_accepted():
    """10**6 samples is the limit: duration / dt = 999999 gives exactly 10**6 samples."""
    s = turbulence_series(V, TI, L_U, duration_s=999999.0 * 1e-3, dt_s=1e-3)
    assert s.t_s.size == 10 ** 6


# --- extreme events ---------------------------------------------------------------------------


def test_eog_shape():
    """V(tau) = V_hub - 0.37 V_gust sin(3 pi x)(1 - cos 2 pi x), x = tau / T, by hand: V_hub at x = 0, 1/3, 2/3, 1
    (sin 3 pi x = 0) and outside [0, T]; V_hub + 0.74 V_gust at x = 1/2 (sin(3 pi / 2) = -1, 1 - cos pi = 2), the
    largest excursion; two equal dips where the derivative of the shape vanishes, x* = 0.23406 and 1 - x*
    (symmetry x -> 1 - x), of 0.37 x 0.72449 = 0.26806 V_gust."""
    v_hub, v_gust, big_t = 12.0, 5.0, EOG_DURATION_S
    assert big_t == 10.5
    for x in (0.0, 1.0 / 3.0, 2.0 / 3.0, 1.0):
        assert eog_speed(x * big_t, v_hub, v_gust) == pytest.approx(v_hub, abs=1e-12)
    assert eog_speed(-1.0, v_hub, v_gust) == v_hub and eog_speed(big_t + 1.0, v_hub, v_gust) == v_hub
    assert eog_speed(big_t / 2, v_hub, v_gust) == pytest.approx(v_hub + 0.74 * v_gust, rel=1e-15)

    def shape(x):
        return math.sin(3 * math.pi * x) * (1 - math.cos(2 * math.pi * x))

    def slope(x):
        return (3 * math.pi * math.cos(3 * math.pi * x) * (1 - math.cos(2 * math.pi * x))
                + 2 * math.pi * math.sin(3 * math.pi * x) * math.sin(2 * math.pi * x))

    x_star = brentq(slope, 0.1, 0.3)
    assert x_star == pytest.approx(0.23406, abs=1e-5) and 0.37 * shape(x_star) == pytest.approx(0.26806, abs=1e-5)
    tau = np.linspace(-2.0, big_t + 2.0, 200001)
    v = eog_speed(tau, v_hub, v_gust)
    assert v.max() == pytest.approx(v_hub + 0.74 * v_gust, rel=1e-12)
    first = tau < big_t / 2
    for part, x in ((first, x_star), (~first, 1 - x_star)):
        assert v[part].min() == pytest.approx(v_hub - 0.37 * v_gust * shape(x_star), abs=1e-9)
        assert tau[part][np.argmin(v[part])] == pytest.approx(x * big_t, abs=1e-3)


def test_eog_amplitude():
    """V_gust = min(1.35 (V_e1 - V_hub), 3.3 sigma_1 / (1 + 0.1 D / Lambda_1)), by hand for class I A at 10 m/s:
    sigma_1 = 0.16 x 13.1 = 2.096; with D = 0 the turbulence term 6.9168 is the smaller (1.35 x 46 = 62.1); with
    D = 126 m and Lambda_1 = 42 m it is 6.9168 / 1.3 = 5.3206; near V_e1 the first term wins."""
    sigma1 = ntm_sigma(10.0, 0.16)
    v_e1 = extreme_speeds("I").v_e1
    assert eog_amplitude(10.0, sigma1, v_e1, 0.0, LAMBDA1) == pytest.approx(6.9168, rel=1e-12)
    assert eog_amplitude(10.0, sigma1, v_e1, 126.0, LAMBDA1) == pytest.approx(6.9168 / 1.3, rel=1e-12)
    assert eog_amplitude(55.0, ntm_sigma(55.0, 0.16), v_e1, 0.0, LAMBDA1) == pytest.approx(1.35, rel=1e-12)
    with pytest.raises(InputError, match=r"wind\.speed_m_s = 60: expected a finite number in \[0, 56\]"):
        eog_amplitude(60.0, sigma1, v_e1, 0.0, LAMBDA1)
    with pytest.raises(InputError, match=r"wind\.lambda1_m = 0"):
        eog_amplitude(10.0, sigma1, v_e1, 0.0, 0.0)


def test_edc():
    """theta(tau) = theta_e (1 - cos(pi tau / T)) / 2 on [0, T], T = 6 s: 0 before and at 0, theta_e / 2 at T / 2,
    theta_e at T and after. theta_e = 4 arctan(sigma_1 / (V_hub (1 + 0.1 D / Lambda_1))): 4 arctan(0.2096) at
    10 m/s class A with D = 0; limited to pi where 4 arctan reaches it (sigma_1 >= V_hub (1 + 0.1 D / Lambda_1))."""
    theta_e = -0.7
    assert EDC_DURATION_S == 6.0
    assert edc_direction(-1.0, theta_e) == 0.0 and edc_direction(0.0, theta_e) == 0.0
    assert edc_direction(3.0, theta_e) == pytest.approx(theta_e / 2, rel=1e-15)
    assert edc_direction(6.0, theta_e) == theta_e and edc_direction(60.0, theta_e) == theta_e
    assert np.allclose(edc_direction(np.array([1.5, 4.5]), theta_e),
                       [theta_e * (1 - math.cos(math.pi / 4)) / 2, theta_e * (1 - math.cos(3 * math.pi / 4)) / 2])
    sigma1 = ntm_sigma(10.0, 0.16)
    assert edc_amplitude(10.0, sigma1, 0.0, LAMBDA1) == pytest.approx(4 * math.atan(0.2096), rel=1e-12)
    assert edc_amplitude(10.0, sigma1, 84.0, LAMBDA1) == pytest.approx(4 * math.atan(0.2096 / 1.2), rel=1e-12)
    assert edc_amplitude(1.0, 2.0, 0.0, LAMBDA1) == math.pi


# --- wind files -------------------------------------------------------------------------------


def write(tmp_path, text, name="wind.csv"):
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return path


def test_constant_file_reads_back_exactly(tmp_path):
    """Numbers written in decimal read back as the same floats; directions are converted with np.radians."""
    path = write(tmp_path, "# a calm test\nt_s,speed_m_s,direction_deg\n0,8.5,30\n0.5,8.5,30\n\n1.5,8.5,30\n")
    t, speed, direction = read_wind_file(path)
    assert t.tolist() == [0.0, 0.5, 1.5] and speed.tolist() == [8.5, 8.5, 8.5]
    assert direction.tolist() == [np.radians(30.0)] * 3
    t2, speed2, direction2 = read_wind_file(write(tmp_path, "speed_m_s, t_s\n8.5, 0\n", "swapped.csv"))
    assert t2.tolist() == [0.0] and speed2.tolist() == [8.5] and direction2.tolist() == [0.0]


@pytest.mark.parametrize("text, pattern", [
    ("t_s,speed_m_s\n0,8\n1,8\n1,8\n", r"line 4, column t_s: not after the time on line 3"),
    ("t_s,speed_m_s\n0,8\n2,8\n1,8\n", r"line 4, column t_s: not after"),
    ("t_s,speed_m_s\n0,8\n1,fast\n", r"line 3, column speed_m_s: not a number; expected a finite number in "
                                     r"\[0, 200\] \[m s⁻¹\]"),
    ("t_s\n0\n", r"no column 'speed_m_s' in the header \(line 1\)"),
    ("t_s,speed_m_s\n0,nan\n", r"line 2, column speed_m_s: not finite"),
    ("t_s,speed_m_s\nnan,8\n", r"line 2, column t_s: not finite"),
    ("t_s,speed_m_s\n0,201\n", r"line 2, column speed_m_s: out of range"),
    ("t_s,speed_m_s,direction_deg\n0,8,400\n", r"line 2, column direction_deg: out of range; expected a finite "
                                               r"number in \[-360, 360\] \[deg\]"),
    ("t_s,speed_m_s,gust\n0,8,1\n", r"line 1, column 3 of the header is not one of t_s, speed_m_s, direction_deg"),
    ("t_s,speed_m_s,t_s\n0,8,1\n", r"line 1, column 3 of the header repeats t_s"),
    ("t_s,speed_m_s\n0,8,3\n", r"line 2 has 3 cells; expected 2"),
    ("", r"the file is empty"),
    ("t_s,speed_m_s\n", r"no data rows after the header; expected 1 to 1000000"),
])
def test_bad_wind_files(tmp_path, text, pattern):
    """Each problem is one InputError line naming the file as given, the line and column and the range."""
    path = write(tmp_path, text)
    with pytest.raises(InputError, match=pattern) as info:
        read_wind_file(path)
    message = str(info.value)
    assert message.startswith(f"wind.file {path}: ") and "\n" not in message


def test_wind_file_row_limit(tmp_path, monkeypatch):
    """More rows than the limit are refused (the limit lowered to 3 so that the test stays small)."""
    monkeypatch.setattr(wind_series, "MAX_ROWS", 3)
    path = write(tmp_path, "t_s,speed_m_s\n0,1\n1,1\n2,1\n3,1\n")
    with pytest.raises(InputError, match=r"more than 3 rows; expected 1 to 3 data rows"):
        read_wind_file(path)


def test_wind_file_must_be_a_readable_text_file(tmp_path):
    """The bounded reader refuses directories, missing files and non-UTF-8 bytes, naming the file."""
    with pytest.raises(InputError, match=r"wind\.file .*: is a directory"):
        read_wind_file(tmp_path)
    with pytest.raises(InputError, match=r"wind\.file .*missing\.csv: cannot read"):
        read_wind_file(tmp_path / "missing.csv")
    bad = tmp_path / "latin1.csv"
    bad.write_bytes(b"t_s,speed_m_s\n0,\xe9\n")
    with pytest.raises(InputError, match=r"not UTF-8 text"):
        read_wind_file(bad)
