"""Time-varying wind inputs: IEC turbulence spectra and series, IEC extreme events, wind files.

Everything here is SI with angles in radians (degrees only in names ending ``_deg``). See
docs/wind.md for the equations, their sources and what the tests check.
"""

from .iec import (EDC_DURATION_S, EOG_DURATION_S, ExtremeSpeeds, edc_amplitude, edc_direction, eog_amplitude,
                  eog_speed, extreme_speeds)
from .series import parse_wind_csv, read_wind_file
from .spectra import (KAIMAL_LATERAL_SIGMA_RATIO, REFERENCE_INTENSITY, REFERENCE_SPEED, kaimal, kaimal_length_scales,
                      ntm_sigma, turbulence_scale_parameter, von_karman, von_karman_length_scale)
from .turbulence import TurbulenceSeries, turbulence_series

__all__ = [
    "EDC_DURATION_S", "EOG_DURATION_S", "ExtremeSpeeds", "KAIMAL_LATERAL_SIGMA_RATIO", "REFERENCE_INTENSITY",
    "REFERENCE_SPEED", "TurbulenceSeries", "edc_amplitude", "edc_direction", "eog_amplitude", "eog_speed",
    "extreme_speeds", "kaimal", "kaimal_length_scales", "ntm_sigma", "parse_wind_csv", "read_wind_file",
    "turbulence_scale_parameter", "turbulence_series", "von_karman", "von_karman_length_scale",
]
