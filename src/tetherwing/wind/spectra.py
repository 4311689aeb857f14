"""IEC 61400-1 turbulence spectra and parameters, as pure numpy functions in SI units.

Every spectrum here is one-sided: its integral over f in [0, inf) is the variance. They are
written as ``f S(f) / sigma^2 = F(n)`` with the reduced frequency ``n = f L / V``.

Sources checked (the standard itself was not reachable; each constant was read in at least two
independent places that quote it):

- Kaimal, IEC 61400-1 ed. 3 (2005) Annex B, B.2 and its Table B.1 (L_1 = 8.1 Lambda_1,
  L_2 = 2.7 Lambda_1, sigma_2 = 0.8 sigma_1): TurbSim ``Spec_IECKAI`` (OpenFAST/openfast,
  modules/turbsim/src/VelocitySpectra.f90, "Kaimal PSD model as specified by IEC 61400-1,
  2nd Ed. & 3rd Ed."); pyTurbSim ``IECKai`` (lkilcher/pyTurbSim, pyts/specModels/iec.py: factors
  8.10, 2.70, 0.66 and variance factors 1, 0.64, 0.25); pyconturb 2.7.4 ``kaimal_spectrum``
  ("Kaimal PSD as specified in IEC 61400-1 Ed. 3"); Burton et al., *Wind Energy Handbook* (2001),
  Eq. 2.23. The equation number inside Annex B could not be confirmed from these sources.
- von Karman, longitudinal ``4n / (1 + 70.8 n^2)^(5/6)`` and lateral
  ``4n (1 + 755.2 n^2) / (1 + 283.2 n^2)^(11/6)``, each with its own integral length scale:
  Burton et al., *Wind Energy Handbook* (2001), section 2.6.4, Eqs. 2.24 and 2.26. The isotropic
  von Karman model of IEC 61400-1 ed. 2 takes xL_u = 3.5 Lambda_1 and xL_v = xL_u / 2 (Burton
  Eq. 2.31: 73.5 m = 3.5 x 21 m with ed. 2's Lambda_1) and sigma_v = sigma_u; TurbSim
  ``Spec_IECVKM`` and pyTurbSim ``IECVKm`` write the same model with rounded constants 71 and 189
  (their lateral form is Eq. 2.26 rewritten with n_u = 2 n_v). TurbSim's comments place von
  Karman in ed. 2 only and Kaimal in eds. 2 and 3; von Karman is offered here for comparison, with
  ed. 3's Lambda_1 as pyTurbSim does for ed. 3.
- Lambda_1 = 0.7 z for z <= 60 m, else 42 m; sigma_1 = I_ref (0.75 V_hub + 5.6) (NTM, section
  6.3.1.3); V_ref 50 / 42.5 / 37.5 m s^-1 for classes I / II / III and I_ref 0.18 / 0.16 / 0.14 /
  0.12 for categories A+ / A / B / C: simis.io "IEC extreme events" (Eqs. 1 and 2),
  pyIECWind docs/theory.rst (SMI-Lab-Inha/pyIECWind), pyTurbSim ``IEC_Sigma``, welib
  (ebranlard/welib, welib/standards/IEC.py: ``fVref``, ``fIref`` with A+ = 0.18, ``sigma1_NTM``).
  A+ is the category added by ed. 4 (2019).

The rounded 70.8 makes the von Karman forms integrate to 0.99986 sigma^2 rather than sigma^2
(checked numerically); ``turbulence_series`` rescales to sigma exactly, so it does not matter there.
"""

import numpy as np

from ._checks import choice

REFERENCE_SPEED = {"I": 50.0, "II": 42.5, "III": 37.5}  # V_ref by turbine class [m s⁻¹]
REFERENCE_INTENSITY = {"A+": 0.18, "A": 0.16, "B": 0.14, "C": 0.12}  # I_ref by turbulence category [-]

KAIMAL_LATERAL_SIGMA_RATIO = 0.8        # sigma_2 / sigma_1, IEC ed. 3 Table B.1 [-]
VON_KARMAN_LATERAL_SIGMA_RATIO = 1.0    # isotropic model: sigma_v = sigma_u [-]
VON_KARMAN_LATERAL_SCALE_RATIO = 0.5    # isotropic model: xL_v = xL_u / 2 (Burton Eq. 2.31) [-]

COMPONENTS = ("longitudinal", "lateral")


def _reduced(f, length_scale, mean_speed):
    return np.asarray(f, dtype=float) * (length_scale / mean_speed)


def kaimal(f, sigma, length_scale, mean_speed):
    """Kaimal one-sided PSD, ``f S / sigma^2 = 4 n / (1 + 6 n)^(5/3)``, ``n = f L / V``.

    Parameters
    ----------
    f : float or array_like
        Frequency [Hz], >= 0.
    sigma : float
        Standard deviation of the component [m s⁻¹].
    length_scale : float
        Kaimal length scale L_k of the component (IEC: 8.1 Lambda_1 longitudinal, 2.7 Lambda_1
        lateral) [m].
    mean_speed : float
        Mean wind speed V_hub [m s⁻¹], > 0.

    Returns
    -------
    ndarray
        S(f) [m² s⁻² Hz⁻¹]; S(0) = 4 sigma² L / V.
    """
    n = _reduced(f, length_scale, mean_speed)
    return sigma ** 2 * (4.0 * length_scale / mean_speed) / (1.0 + 6.0 * n) ** (5.0 / 3.0)


def von_karman(f, sigma, length_scale, mean_speed, component="longitudinal"):
    """von Karman one-sided PSD of the longitudinal or lateral component (Burton Eqs. 2.24, 2.26).

    Longitudinal ``f S / sigma^2 = 4 n / (1 + 70.8 n^2)^(5/6)``; lateral
    ``f S / sigma^2 = 4 n (1 + 755.2 n^2) / (1 + 283.2 n^2)^(11/6)``; ``n = f L / V`` with L the
    integral length scale *of that component* (isotropic turbulence: L_v = L_u / 2).

    Parameters
    ----------
    f : float or array_like
        Frequency [Hz], >= 0.
    sigma : float
        Standard deviation of the component [m s⁻¹].
    length_scale : float
        Integral length scale of the component, xL_u or xL_v [m].
    mean_speed : float
        Mean wind speed [m s⁻¹], > 0.
    component : {"longitudinal", "lateral"}

    Returns
    -------
    ndarray
        S(f) [m² s⁻² Hz⁻¹].
    """
    choice("wind.component", component, COMPONENTS)
    n = _reduced(f, length_scale, mean_speed)
    scale = sigma ** 2 * 4.0 * length_scale / mean_speed
    if component == "longitudinal":
        return scale / (1.0 + 70.8 * n * n) ** (5.0 / 6.0)
    return scale * (1.0 + 755.2 * n * n) / (1.0 + 283.2 * n * n) ** (11.0 / 6.0)


def turbulence_scale_parameter(height_m):
    """Longitudinal turbulence scale parameter Lambda_1 = 0.7 z for z <= 60 m, else 42 m [m].

    IEC 61400-1 ed. 3, section 6.3 (continuous at 60 m). ``height_m`` is the hub height z [m].
    """
    z = np.asarray(height_m, dtype=float)
    out = np.where(z <= 60.0, 0.7 * z, 42.0)
    return float(out) if out.ndim == 0 else out


def ntm_sigma(mean_speed, i_ref):
    """Normal turbulence model sigma_1 = I_ref (0.75 V_hub + 5.6 m s⁻¹) [m s⁻¹] (IEC ed. 3, 6.3.1.3).

    ``mean_speed`` is V_hub [m s⁻¹]; ``i_ref`` the category's reference intensity (see
    ``REFERENCE_INTENSITY``) [-].
    """
    return i_ref * (0.75 * np.asarray(mean_speed, dtype=float) + 5.6)


def kaimal_length_scales(lambda1):
    """(L_u, L_v) = (8.1 Lambda_1, 2.7 Lambda_1) [m], IEC ed. 3 Table B.1; pair with sigma_v = 0.8 sigma_u."""
    return 8.1 * lambda1, 2.7 * lambda1


def von_karman_length_scale(lambda1):
    """Longitudinal integral length scale of the isotropic von Karman model, xL_u = 3.5 Lambda_1 [m].

    IEC 61400-1 ed. 2 as quoted by Burton et al. (Eq. 2.31) and used by TurbSim/pyTurbSim IECVKM;
    the lateral scale is ``VON_KARMAN_LATERAL_SCALE_RATIO`` times this.
    """
    return 3.5 * lambda1
