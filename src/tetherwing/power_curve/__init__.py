"""Energy yield of a power curve: annual energy in a wind distribution, cut-in and rated points, and the
curve in awesIO's power-curves format (see docs/energy-yield.md)."""

from .aep import (HOURS_PER_YEAR, AnnualEnergy, Histogram, Rayleigh, Weibull, annual_energy, checked_curve,
                  parse_histogram_csv, parse_rayleigh, parse_weibull, read_histogram)
from .awesio import (AWESIO_VERSION, SCHEMA, SCHEMA_SOURCE, CurveSummary, RatedPoint, curve_summary, cut_in_speed,
                     integrated_curve, power_curve_document, rated_point, write_power_curve_yaml)

__all__ = ["AWESIO_VERSION", "HOURS_PER_YEAR", "SCHEMA", "SCHEMA_SOURCE", "AnnualEnergy", "CurveSummary", "Histogram",
           "RatedPoint", "Rayleigh", "Weibull", "annual_energy", "checked_curve", "curve_summary", "cut_in_speed",
           "integrated_curve", "parse_histogram_csv",
           "parse_rayleigh", "parse_weibull", "power_curve_document", "rated_point", "read_histogram",
           "write_power_curve_yaml"]
