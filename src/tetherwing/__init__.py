"""tetherwing: simulate 2D tethered wings for airborne wind energy.

Quick use::

    import tetherwing as tw
    sc = tw.load_preset("rrs").with_updates({"beta1_deg": 60})
    res = tw.run(sc)                    # Result; tw.run("rrs") and tw.run("my.yaml") too
    res.average_power_W, res.completed, res.loyd_ratio()
    res.to_pandas(); res.plot("figures/")
"""

from ._version import __version__

from .compile_cache import install as _install_compile_cache

_install_compile_cache()  # before any compiled function is decorated (see compile_cache)

from .control import (AlphaTrackingBridle, BridleGrid, FixedBridle, LengthReaches, Phase, Schedule, StrokePhase,
                      ThetaDotReaches, ThetaReaches, TorqueMaxBridle, boom_cycles, half_cycle, reeling_sets)
from .engines import ENGINES, SolverOptions
from .errors import InputError
from .io import builtin_polar, read_polar_csv
from .models import InitialState, Polar, RigidBoom, TetheredWing, Wind, Wing
from .results import Failure, PhaseRecord, Result, SegmentRecord
from .scenario import Scenario, as_scenario, load, load_preset, load_scenario, preset_names
from .simulation import run_scenario, simulate
from .sweep import sweep
from .optimize import optimize
from .analysis import analyze
from .analysis.robustness import robustness
from . import power_curve as _energy_yield  # noqa: F401  the package first: loaded later, it would replace
from .optimize.power_curve import power_curve  # the name tw.power_curve with itself (the function is the API)

run = run_scenario

__all__ = [
    "AlphaTrackingBridle", "BridleGrid", "ENGINES", "Failure", "FixedBridle", "InitialState", "InputError",
    "LengthReaches", "Phase", "as_scenario",
    "PhaseRecord", "Polar", "Result", "RigidBoom", "Scenario", "Schedule", "SegmentRecord", "SolverOptions",
    "StrokePhase", "TetheredWing", "ThetaDotReaches", "ThetaReaches", "TorqueMaxBridle", "Wind", "Wing",
    "boom_cycles", "builtin_polar", "half_cycle", "load", "load_preset", "load_scenario", "preset_names",
    "analyze", "optimize", "power_curve", "read_polar_csv", "robustness", "reeling_sets", "run", "run_scenario",
    "simulate", "sweep",
    "__version__",
]
