"""IEC 61400-1 extreme wind events as pure functions of the time tau = t - t_start since the event began.

Numbering: IEC 61400-1 ed. 3 (2005) section 6.3.2 (6.3.2.1 EWM, 6.3.2.2 EOG, 6.3.2.4 EDC), as the
NREL-derived generators (WEIS/WISDEM ``pyIECWind_extreme``, welib) quote it; ed. 4 (2019), which
simis.io follows, renumbers the section (6.3.3), not checked against a copy. The equation numbers
could not be read from a reachable copy of the standard. Each formula below was
checked against at least two independent sources:

- V_e50 = 1.4 V_ref, V_e1 = 0.8 V_e50 (at hub height): simis.io "IEC extreme events" (Eq. 3),
  pyIECWind docs/theory.rst (EWM), welib welib/standards/IEC.py ``EWM`` ("6.3.2.1").
- EOG, V_gust = min(1.35 (V_e1 - V_hub), 3.3 sigma_1 / (1 + 0.1 D / Lambda_1)) and
  V(tau) = V_hub - 0.37 V_gust sin(3 pi tau / T)(1 - cos(2 pi tau / T)), 0 <= tau <= T = 10.5 s:
  pyIECWind docs/theory.rst (EOG), welib ``EOG`` ("6.3.2.2"), WEIS/WISDEM ``pyIECWind_extreme.EOG``.
- EDC, theta_e = 4 arctan(sigma_1 / (V_hub (1 + 0.1 D / Lambda_1))) limited to 180 deg and
  theta(tau) = theta_e (1 - cos(pi tau / T)) / 2 for 0 <= tau <= T = 6 s, theta_e after:
  simis.io "IEC extreme events" (section 3), pyIECWind docs/theory.rst (EDC). The WEIS/WISDEM
  generators write 0.01 D / Lambda_1 in theta_e; the two sources above and the standard's EOG
  term write 0.1, which is used here.

D is the rotor diameter of the standard. For a tethered wing there is no rotor: D = 0 gives the
single-point event (the gust is then 3.3 sigma_1 unless 1.35 (V_e1 - V_hub) is smaller).
"""

from typing import NamedTuple

import numpy as np

from ._checks import choice, finite_in
from .spectra import REFERENCE_SPEED

EOG_DURATION_S = 10.5   # T of the extreme operating gust [s]
EDC_DURATION_S = 6.0    # T of the extreme direction change [s]


class ExtremeSpeeds(NamedTuple):
    """Steady extreme wind speeds at hub height [m s⁻¹]."""

    v_e50: float  # 50-year recurrence
    v_e1: float   # 1-year recurrence


def extreme_speeds(iec_class):
    """V_e50 = 1.4 V_ref and V_e1 = 0.8 V_e50 of turbine class "I", "II" or "III" [m s⁻¹]."""
    v_ref = REFERENCE_SPEED[choice("wind.iec_class", iec_class, tuple(REFERENCE_SPEED))]
    v_e50 = 1.4 * v_ref
    return ExtremeSpeeds(v_e50=v_e50, v_e1=0.8 * v_e50)


def _size_term(diameter, lambda1):
    """1 + 0.1 D / Lambda_1, common to the EOG and EDC magnitudes [-]."""
    d = finite_in("wind.diameter_m", diameter, 0.0, 1e4, "m")
    lam = finite_in("wind.lambda1_m", lambda1, 0.0, 1e4, "m", open_low=True)
    return 1.0 + 0.1 * d / lam


def eog_amplitude(v_hub, sigma1, v_e1, diameter, lambda1):
    """Extreme operating gust magnitude V_gust [m s⁻¹].

    ``V_gust = min(1.35 (V_e1 - V_hub), 3.3 sigma_1 / (1 + 0.1 D / Lambda_1))``.

    Parameters
    ----------
    v_hub : float
        Hub-height mean speed [m s⁻¹], below ``v_e1``.
    sigma1 : float
        NTM standard deviation sigma_1 (``ntm_sigma``) [m s⁻¹].
    v_e1 : float
        One-year extreme speed (``extreme_speeds``) [m s⁻¹].
    diameter : float
        Rotor diameter D [m] (0 for a single point).
    lambda1 : float
        Turbulence scale parameter Lambda_1 (``turbulence_scale_parameter``) [m].
    """
    e1 = finite_in("wind.v_e1_m_s", v_e1, 0.0, 300.0, "m s⁻¹", open_low=True)
    hub = finite_in("wind.speed_m_s", v_hub, 0.0, e1, "m s⁻¹")
    s1 = finite_in("wind.sigma1_m_s", sigma1, 0.0, 100.0, "m s⁻¹")
    return min(1.35 * (e1 - hub), 3.3 * s1 / _size_term(diameter, lambda1))


def eog_speed(tau, v_hub, v_gust, duration=EOG_DURATION_S):
    """Wind speed during the extreme operating gust [m s⁻¹].

    ``V(tau) = V_hub - 0.37 V_gust sin(3 pi tau / T) (1 - cos(2 pi tau / T))`` for 0 <= tau <= T,
    V_hub outside. The shape dips by 0.268 V_gust near tau = 0.234 T and 0.766 T and rises by
    0.74 V_gust at tau = T / 2; it is back at V_hub at T / 3 and 2 T / 3.

    Parameters
    ----------
    tau : float or array_like
        Time since the gust began [s].
    v_hub : float
        Mean speed before and after [m s⁻¹].
    v_gust : float
        Gust magnitude (``eog_amplitude``) [m s⁻¹].
    duration : float
        T [s], 10.5 in the standard.
    """
    tau = np.asarray(tau, dtype=float)
    x = tau / duration
    shape = np.sin(3.0 * np.pi * x) * (1.0 - np.cos(2.0 * np.pi * x))
    inside = (tau >= 0.0) & (tau <= duration)
    out = np.where(inside, v_hub - 0.37 * v_gust * shape, v_hub)
    return float(out) if out.ndim == 0 else out


def edc_amplitude(v_hub, sigma1, diameter, lambda1):
    """Extreme direction change magnitude theta_e [rad], positive; apply either sign.

    ``theta_e = 4 arctan(sigma_1 / (V_hub (1 + 0.1 D / Lambda_1)))``, limited to pi (180 deg).

    Parameters
    ----------
    v_hub : float
        Hub-height mean speed [m s⁻¹], > 0.
    sigma1 : float
        NTM standard deviation sigma_1 [m s⁻¹].
    diameter : float
        Rotor diameter D [m] (0 for a single point).
    lambda1 : float
        Turbulence scale parameter Lambda_1 [m].
    """
    hub = finite_in("wind.speed_m_s", v_hub, 0.0, 300.0, "m s⁻¹", open_low=True)
    s1 = finite_in("wind.sigma1_m_s", sigma1, 0.0, 100.0, "m s⁻¹")
    return min(4.0 * float(np.arctan(s1 / (hub * _size_term(diameter, lambda1)))), float(np.pi))


def edc_direction(tau, theta_e, duration=EDC_DURATION_S):
    """Wind direction change during the extreme direction change [rad].

    0 before the event, ``theta_e (1 - cos(pi tau / T)) / 2`` for 0 <= tau <= T, theta_e after.

    Parameters
    ----------
    tau : float or array_like
        Time since the change began [s].
    theta_e : float
        Signed magnitude (``edc_amplitude`` or its negative) [rad].
    duration : float
        T [s], 6 in the standard.
    """
    tau = np.asarray(tau, dtype=float)
    ramp = 0.5 * theta_e * (1.0 - np.cos(np.pi * np.clip(tau, 0.0, duration) / duration))
    return float(ramp) if ramp.ndim == 0 else ramp
