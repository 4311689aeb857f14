"""Single-point turbulent wind series by spectral synthesis (random phases, inverse real FFT).

Why not pyconturb: pyconturb 2.7.4 (read from its wheel) builds fields on a pandas grid of
points with spatial coherence, seeds numpy's legacy global generator (``np.random.seed``, which
changes every other user's random state), ships no spectrum but Kaimal (and one interpolated from
data) and needs h5py. For one point none of its machinery is used: its single-point output is this
same sum of cosines. The few lines below avoid the dependency and the global state; they follow
the method of TurbSim (Veers 1988, random phases) and pyconturb.

Method, for N = duration / dt samples and df = 1 / duration:

- frequencies f_k = k df, k = 1 .. N // 2 (f = 0 carries nothing: the series has zero mean);
- amplitude of bin k: sqrt(2 S(f_k) df), i.e. each bin carries the variance S(f_k) df of the
  one-sided target PSD S over its width (midpoint rule); the Nyquist bin of an even N covers half
  a bin and carries S(f_N) df / 2;
- phases phi_k uniform in [0, 2 pi) from ``numpy.random.Generator(PCG64(seed))``; the Nyquist bin
  is real, so it takes the sign of cos(phi_N);
- u(t_j) = sum_k sqrt(2 S_k df) cos(2 pi f_k t_j + phi_k), evaluated by ``numpy.fft.irfft``.

The amplitudes are fixed and only the phases are random, so the variance of every realisation
over one period is the sum of the bin variances, whatever the seed (Parseval), and the periodogram
of the series on its own grid is the target exactly. That sum misses the variance below df / 2 and
above Nyquist: for the IEC Kaimal spectrum at 10 m s⁻¹ with L_u = 340 m a 600 s series misses about
10 % of sigma². With ``rescale=True`` (the default) the amplitudes are scaled so that the series
has exactly the requested sigma, as TurbSim does with ScaleIEC and pyconturb always does: the
intensity a scenario names is then the intensity of the wind it gets. ``rescale=False`` keeps the
resolved band's variance.

The series is periodic: t runs 0, dt, ..., duration inclusive and the last sample equals the first.
Means and variances are over one period (the first N samples, population variance).
"""

import math
from dataclasses import dataclass

import numpy as np

from ..errors import SEED_MAX, InputError, require_int_in
from ._checks import choice, finite_in
from .spectra import (KAIMAL_LATERAL_SIGMA_RATIO, VON_KARMAN_LATERAL_SCALE_RATIO, VON_KARMAN_LATERAL_SIGMA_RATIO,
                      kaimal, von_karman)

SPECTRA = ("kaimal", "von-karman")
MAX_SAMPLES = 10 ** 6
KAIMAL_LATERAL_SCALE_RATIO = 2.7 / 8.1  # L_v / L_u of IEC ed. 3 Table B.1 [-]


@dataclass(frozen=True)
class TurbulenceSeries:
    """A zero-mean single-point fluctuation series; arrays are read-only.

    Attributes
    ----------
    t_s : ndarray
        Times 0, dt, ..., duration [s] (N + 1 samples; the last repeats the first).
    u_m_s : ndarray
        Longitudinal fluctuation, along the mean wind [m s⁻¹].
    v_m_s : ndarray
        In-plane lateral fluctuation [m s⁻¹]; zeros unless ``lateral`` was asked for.
    sigma_u, sigma_v : float
        Standard deviations of u and v over one period [m s⁻¹] (sigma_v = 0 without lateral).
    spectrum : str
        "kaimal" or "von-karman".
    mean_speed_m_s, length_scale_m, lateral_length_scale_m : float
        The inputs the spectra were evaluated with [m s⁻¹], [m], [m] (lateral NaN without lateral).
    dt_s : float
        Sample interval actually used, duration / N [s].
    seed : int
    """

    t_s: np.ndarray
    u_m_s: np.ndarray
    v_m_s: np.ndarray
    sigma_u: float
    sigma_v: float
    spectrum: str
    mean_speed_m_s: float
    length_scale_m: float
    lateral_length_scale_m: float
    dt_s: float
    seed: int


def _sample_count(duration, dt):
    """N = duration / dt: an integer (>= 2 since dt <= duration / 2), N + 1 <= MAX_SAMPLES samples."""
    ratio = duration / dt
    n = round(ratio) if ratio < 2 * MAX_SAMPLES else 2 * MAX_SAMPLES  # (a tiny dt makes ratio inf)
    if n + 1 > MAX_SAMPLES:
        raise InputError(f"wind.dt_s = {dt:g}: wind.duration_s / wind.dt_s = {ratio:.6g} would give more than "
                         f"{MAX_SAMPLES} samples; expected wind.dt_s >= {duration / (MAX_SAMPLES - 1):.9g} [s]")
    if abs(n - ratio) > 1e-9 * ratio:
        raise InputError(f"wind.dt_s = {dt:g}: expected a divisor of wind.duration_s = {duration:g} "
                         f"(duration / dt = {ratio:.9g} is not an integer)")
    return n


def _psd(spectrum, component, f, sigma, length_scale, mean_speed):
    if spectrum == "kaimal":
        return kaimal(f, sigma, length_scale, mean_speed)
    return von_karman(f, sigma, length_scale, mean_speed, component)


def _synthesise(psd, n, duration, phases, sigma, rescale):
    """The series sum_k sqrt(2 S_k df) cos(2 pi f_k t + phi_k) on N samples, by inverse real FFT."""
    df = 1.0 / duration
    bin_var = psd * df                  # variance carried by bins 1 .. N//2
    if n % 2 == 0:
        bin_var[-1] *= 0.5              # the Nyquist bin is half a bin wide
    total = float(bin_var.sum())
    if rescale and total > 0.0:
        bin_var *= sigma ** 2 / total
    spectrum = np.zeros(n // 2 + 1, dtype=complex)
    # irfft(X)[j] = (1/N) (X_0 + 2 sum Re(X_k e^{2 pi i k j / N}) [+ X_N (-1)^j]); solve for X_k
    spectrum[1:] = 0.5 * n * np.sqrt(2.0 * bin_var) * np.exp(1j * phases)
    if n % 2 == 0:
        spectrum[-1] = n * np.sqrt(bin_var[-1]) * math.copysign(1.0, math.cos(phases[-1]))
    series = np.fft.irfft(spectrum, n)
    return series, math.sqrt(float(bin_var.sum()))


def _periodic(series):
    out = np.append(series, series[0])  # the inclusive end repeats the start
    out.setflags(write=False)
    return out


def turbulence_series(mean_speed_m_s, intensity, length_scale_m, *, spectrum="kaimal", duration_s=600.0,
                      dt_s=0.1, seed=0, lateral=False, lateral_length_scale_m=None, lateral_ratio=None,
                      rescale=True):
    """A seeded single-point longitudinal (and lateral) turbulence series with the target spectrum.

    Parameters
    ----------
    mean_speed_m_s : float
        Mean wind speed V [m s⁻¹], in [0.01, 200] (``wind.speed_m_s``).
    intensity : float
        Longitudinal turbulence intensity sigma_u / V [-], in [0, 1] (``wind.turbulence_intensity``).
    length_scale_m : float
        Longitudinal length scale [m], in [0.001, 100000] (``wind.length_scale_m``): the Kaimal
        L_u (IEC: 8.1 Lambda_1, see ``kaimal_length_scales``) or the von Karman xL_u
        (3.5 Lambda_1, see ``von_karman_length_scale``).
    spectrum : {"kaimal", "von-karman"}
    duration_s : float
        Period of the series [s], in (0, 100000] (``wind.duration_s``).
    dt_s : float
        Sample interval [s] (``wind.dt_s``): divides ``duration_s``, at most half of it, and gives
        at most 10**6 samples.
    seed : int
        Seed of ``numpy.random.Generator(PCG64(seed))``, in [0, 2**32 - 1] (``wind.seed``).
    lateral : bool
        Also make the in-plane lateral component v, from the lateral spectrum and its own phases.
    lateral_length_scale_m : float, optional
        Length scale of v [m]; default 2.7/8.1 of ``length_scale_m`` (Kaimal, IEC Table B.1) or
        1/2 of it (isotropic von Karman).
    lateral_ratio : float, optional
        sigma_v / sigma_u [-], in [0, 2]; default 0.8 (Kaimal, IEC Table B.1) or 1 (isotropic
        von Karman).
    rescale : bool
        Scale to sigma_u exactly (default; see the module notes) or keep the resolved variance.

    Returns
    -------
    TurbulenceSeries
        u (and v) are fluctuations: add the mean speed to u for the wind speed. The u series of a
        seed is the same with or without ``lateral``.

    Raises
    ------
    InputError
        One line naming the ``wind.*`` key and its accepted range.
    """
    speed = finite_in("wind.speed_m_s", mean_speed_m_s, 0.01, 200.0, "m s⁻¹")
    ti = finite_in("wind.turbulence_intensity", intensity, 0.0, 1.0)
    length = finite_in("wind.length_scale_m", length_scale_m, 1e-3, 1e5, "m")
    choice("wind.spectrum", spectrum, SPECTRA)
    duration = finite_in("wind.duration_s", duration_s, 0.0, 1e5, "s", open_low=True)
    # at least two samples a period: the Nyquist bin alone
    dt = finite_in("wind.dt_s", dt_s, 0.0, duration / 2.0, "s", open_low=True)
    require_int_in("wind.seed", seed, 0, SEED_MAX)
    n = _sample_count(duration, dt)
    if lateral_length_scale_m is not None:
        finite_in("wind.lateral_length_scale_m", lateral_length_scale_m, 1e-3, 1e5, "m")
    if lateral_ratio is not None:
        finite_in("wind.lateral_ratio", lateral_ratio, 0.0, 2.0)

    rng = np.random.Generator(np.random.PCG64(seed))
    f = np.arange(1, n // 2 + 1) / duration
    sigma_u = ti * speed
    u_phases = 2.0 * np.pi * rng.random(f.size)  # drawn first: u does not depend on ``lateral``
    u, sigma_u_out = _synthesise(_psd(spectrum, "longitudinal", f, sigma_u, length, speed), n, duration,
                                 u_phases, sigma_u, rescale)
    v = np.zeros(n)
    sigma_v_out, lateral_length = 0.0, math.nan
    if lateral:
        kaimal_model = spectrum == "kaimal"
        default_scale = KAIMAL_LATERAL_SCALE_RATIO if kaimal_model else VON_KARMAN_LATERAL_SCALE_RATIO
        default_ratio = KAIMAL_LATERAL_SIGMA_RATIO if kaimal_model else VON_KARMAN_LATERAL_SIGMA_RATIO
        lateral_length = default_scale * length if lateral_length_scale_m is None else float(lateral_length_scale_m)
        ratio = default_ratio if lateral_ratio is None else float(lateral_ratio)
        sigma_v = ratio * sigma_u
        v_phases = 2.0 * np.pi * rng.random(f.size)
        v, sigma_v_out = _synthesise(_psd(spectrum, "lateral", f, sigma_v, lateral_length, speed), n, duration,
                                     v_phases, sigma_v, rescale)
    t = np.linspace(0.0, duration, n + 1)
    t.setflags(write=False)
    return TurbulenceSeries(t_s=t, u_m_s=_periodic(u), v_m_s=_periodic(v), sigma_u=sigma_u_out, sigma_v=sigma_v_out,
                            spectrum=spectrum, mean_speed_m_s=speed, length_scale_m=length,
                            lateral_length_scale_m=lateral_length, dt_s=duration / n, seed=seed)
