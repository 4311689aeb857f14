"""tetherwing: simulate 2D tethered wings for airborne wind energy.

Quick use::

    import tetherwing as tw
    sc = tw.load_preset("rrs").with_updates({"beta1_deg": 60})
    res = tw.run(sc)                    # Result; tw.run("rrs") and tw.run("my.yaml") too
    res.average_power_W, res.completed, res.loyd_ratio()
    res.to_pandas(); res.plot("figures/")
"""

import sys
import types
from importlib import import_module

from ._version import __version__

# The public names, each imported from its module at its first use (PEP 562): ``import tetherwing`` and the
# command line's --help load no numba, numpy or scipy; ``from tetherwing import X`` and ``tw.X`` work as before.
_PUBLIC = {
    ".control": ("AlphaTrackingBridle", "BridleGrid", "FixedBridle", "LengthReaches", "Phase", "Schedule",
                 "StrokePhase", "ThetaDotReaches", "ThetaReaches", "TorqueMaxBridle", "boom_cycles", "half_cycle",
                 "reeling_sets"),
    ".engines": ("ENGINES", "SolverOptions"),
    ".errors": ("InputError",),
    ".io": ("builtin_polar", "read_polar_csv"),
    ".models": ("InitialState", "Polar", "RigidBoom", "TetheredWing", "Wind", "Wing"),
    ".results": ("Failure", "PhaseRecord", "Result", "SegmentRecord"),
    ".scenario": ("Scenario", "as_scenario", "load", "load_preset", "load_scenario", "preset_names"),
    ".simulation": ("run_many", "run_scenario", "simulate"),
    ".sweep": ("sweep",),
    ".optimize": ("optimize",),
    ".analysis": ("analyze",),
    ".analysis.robustness": ("robustness",),
    ".optimize.power_curve": ("power_curve",),
}
_WHERE = {name: module for module, names in _PUBLIC.items() for name in names}
_ALIASES = {"run": "run_scenario"}


_SHADOWED = {"sweep", "optimize", "power_curve"}  # subpackages whose name is also an entry point's


class _Package(types.ModuleType):
    def __setattr__(self, name, value):
        # importing the subpackage of an entry point's name sets it as the package's attribute: the attribute
        # stays the function (the API), the subpackage is in sys.modules
        if name in _SHADOWED and isinstance(value, types.ModuleType):
            return
        super().__setattr__(name, value)


sys.modules[__name__].__class__ = _Package


def __getattr__(name):
    target = _ALIASES.get(name, name)
    module = _WHERE.get(target)
    if module is None:
        raise AttributeError(f"module 'tetherwing' has no attribute {name!r}")
    value = getattr(import_module(module, __name__), target)
    globals()[name] = value
    return value


def __dir__():
    return sorted(set(globals()) | set(_WHERE) | set(_ALIASES))


__all__ = [
    "AlphaTrackingBridle", "BridleGrid", "ENGINES", "Failure", "FixedBridle", "InitialState", "InputError",
    "LengthReaches", "Phase", "as_scenario",
    "PhaseRecord", "Polar", "Result", "RigidBoom", "Scenario", "Schedule", "SegmentRecord", "SolverOptions",
    "StrokePhase", "TetheredWing", "ThetaDotReaches", "ThetaReaches", "TorqueMaxBridle", "Wind", "Wing",
    "boom_cycles", "builtin_polar", "half_cycle", "load", "load_preset", "load_scenario", "preset_names",
    "analyze", "optimize", "power_curve", "read_polar_csv", "robustness", "reeling_sets", "run", "run_many",
    "run_scenario", "simulate", "sweep",
    "__version__",
]
