"""Result objects: verdict, failure record, phases, cycles or sets, average power, Loyd ratio.

Numbers carry their unit in their name. Every average power says which metric
produced it: ``accurate`` (the energy state, exact up to the integrator's
tolerance) or ``thesis`` (the trapezoidal rule on Appendix A's output times).
"""

from __future__ import annotations

import json
import math
from collections.abc import Sequence
from dataclasses import asdict, dataclass, field, fields
from typing import Dict, List, Optional

import numpy as np

from .records import frozen_record

# The one default objective of optimize, power-curve and robustness: the electrical average power of the last
# complete cycle or set, which is the mechanical one where no winch is modelled (exactly the same number)
DEFAULT_OBJECTIVE = "average_power_electrical_W"
DEFAULT_OBJECTIVE_HELP = (f"default {DEFAULT_OBJECTIVE}: the electrical average power where a winch is modelled, "
                          "the mechanical one otherwise")

METRICS = ("accurate", "thesis")


@dataclass(frozen=True)
class Failure:
    """Why and where a run stopped short.

    ``reason`` is one of time_limit, stalled, tether_length, non_finite, solver_failed,
    unreachable, step_budget, unknown_law (``physics.layout.OUTCOMES``); for ``stalled``, ``stall`` says
    whether theta' reversed against the stroke or the wing came to rest.
    """

    phase_index: int
    phase_name: str
    reason: str
    message: str
    t_s: float
    theta_deg: float
    theta_dot_rad_s: float
    length_m: float
    stall: Optional[str] = None
    cycle: Optional[int] = None
    set: Optional[int] = None

    def to_dict(self):
        return asdict(self)


@dataclass(frozen=True)
class PhaseRecord:
    """One phase as run. Energies in J (positive: harvested), times in s."""

    index: int
    name: str
    cycle: Optional[int]
    set: Optional[int]
    bridle: str
    beta_deg: Optional[float]
    reel_speed_m_s: float
    end_condition: str
    outcome: str
    t_start_s: float
    t_end_s: float
    duration_s: float
    energy_J: float
    energy_thesis_J: float
    tension_min_N: Optional[float]
    tension_max_N: Optional[float]
    negative_tension_s: float
    alpha_max_deg: float
    theta_end_deg: float
    theta_dot_end_rad_s: float
    length_end_m: float
    steps: int
    rhs_evaluations: int
    electrical_energy_J: Optional[float] = None
    winch_loss_J: float = 0.0
    slack_s: float = 0.0
    snaps: int = 0
    snap_loss_J: float = 0.0
    winch_limit_s: float = 0.0
    winch_demand_max: float = 0.0
    line_loss_J: float = 0.0

    def to_dict(self):
        return asdict(self)


PHASE_FIELDS = tuple(f.name for f in fields(PhaseRecord))


class PhaseRecords(Sequence):
    """The phases as run: a sequence of ``PhaseRecord`` kept as columns, one list per field.

    ``column(name)`` reads a field of every phase without making a record (what a sweep's row and an
    optimiser's score read); indexing or iterating makes the records, once. Equal to a list of the same
    records, and to another ``PhaseRecords`` of them.

    Parameters
    ----------
    columns : dict of list or callable
        Every field of ``PhaseRecord``, in its order, one value per phase: a list, or a function of no arguments
        that makes it at the first read (a column that few callers read is made only for them).
    """

    __slots__ = ("_columns", "_records")

    def __init__(self, columns):
        if tuple(columns) != PHASE_FIELDS:
            raise ValueError("PhaseRecords: expected a column for every PhaseRecord field, in field order")
        self._columns = dict(columns)
        self._records = None

    @classmethod
    def of(cls, records):
        """The ``PhaseRecords`` of a list of ``PhaseRecord``."""
        records = list(records)
        table = cls({name: [getattr(r, name) for r in records] for name in PHASE_FIELDS})
        table._records = records
        return table

    def column(self, name):
        """The field ``name`` of every phase, in order (a list: do not change it)."""
        values = self._columns[name]
        if callable(values):
            values = self._columns[name] = values()
        return values

    def _made(self):
        if self._records is None:
            self._records = [frozen_record(PhaseRecord, dict(zip(PHASE_FIELDS, row)))
                             for row in zip(*(self.column(name) for name in PHASE_FIELDS))]
        return self._records

    def __len__(self):
        return len(self.column("outcome"))

    def __getitem__(self, i):
        return self._made()[i]

    def __iter__(self):
        return iter(self._made())

    def __eq__(self, other):
        if isinstance(other, PhaseRecords):
            return all(self.column(k) == other.column(k) for k in PHASE_FIELDS)
        if isinstance(other, list):
            return self._made() == other
        return NotImplemented

    def __repr__(self):
        return repr(self._made())

    def __getstate__(self):
        return {name: self.column(name) for name in PHASE_FIELDS}

    def __setstate__(self, columns):
        self._columns = columns
        self._records = None


@dataclass(frozen=True)
class SegmentRecord:
    """A cycle or set: its energy and average power by both metrics."""

    kind: str
    index: int
    completed: bool
    t_start_s: float
    t_end_s: float
    duration_s: float
    energy_J: float
    energy_thesis_J: float
    average_power_accurate_W: Optional[float]
    average_power_thesis_W: Optional[float]
    electrical_energy_J: Optional[float] = None
    average_power_electrical_W: Optional[float] = None
    drum_energy_start_J: Optional[float] = None
    drum_energy_end_J: Optional[float] = None

    def average_power(self, metric):
        if metric == "electrical":
            return self.average_power_electrical_W
        return self.average_power_accurate_W if metric == "accurate" else self.average_power_thesis_W

    def energy(self, metric):
        return self.energy_J if metric == "accurate" else self.energy_thesis_J

    def to_dict(self, metric):
        return {"index": self.index, "completed": self.completed, "average_power_W": self.average_power(metric),
                "energy_J": self.energy(metric), "duration_s": self.duration_s, "t_start_s": self.t_start_s,
                "t_end_s": self.t_end_s, "average_power_accurate_W": self.average_power_accurate_W,
                "average_power_thesis_W": self.average_power_thesis_W,
                "electrical_energy_J": self.electrical_energy_J,
                "average_power_electrical_W": self.average_power_electrical_W,
                "drum_energy_start_J": self.drum_energy_start_J, "drum_energy_end_J": self.drum_energy_end_J}


@dataclass(frozen=True)
class TensionSummary:
    """Tether tension over the run. The thesis model lets the tether push (T < 0)."""

    min_N: float
    max_N: float
    negative_duration_s: float
    most_negative_N: Optional[float]

    @property
    def goes_negative(self):
        return self.most_negative_N is not None

    def to_dict(self):
        d = asdict(self)
        d["goes_negative"] = self.goes_negative
        return d


@dataclass(frozen=True)
class UpperBound:
    """What the physics allows a wing on this tether, whatever its control: Loyd's crosswind limit with the tether's
    drag (the lumped quarter rule) at the run's mean tether length and mean wind speed.

    ``electrical_W`` is the mechanical bound times the generator's efficiency where a winch is modelled.
    """

    length_m: float
    wind_speed_m_s: float
    alpha_deg: float
    lift_coefficient: float
    drag_coefficient: float
    mechanical_W: float
    electrical_W: float

    def to_dict(self):
        return asdict(self)


@dataclass
class Result:
    """Outcome of one simulation (see ``tetherwing.simulate``).

    Attributes
    ----------
    completed : bool
        True when every phase reached its end condition.
    failure : Failure or None
    phases : PhaseRecords
        A sequence of ``PhaseRecord`` (``column(name)``: one field of every phase); a list given is made one.
        (``dataclasses.asdict`` leaves it as it is: ``to_dict`` is the JSON-ready form.)
    segments : list of SegmentRecord
        Cycles (rigid boom, half cycle) or sets (CLRS/RRS).
    metric : str
        Metric of ``average_power_W``: ``accurate`` or ``thesis``.
    loyd_limit_W : float
        Loyd's crosswind limit for this wing and wind [W], at the mean wind speed ``loyd_wind_m_s`` [m s⁻¹]
        (the time average over the run; V_inf for a steady wind).
    wind : str
        The wind model, described.
    timeseries : dict of ndarray or None
        Named signals (see ``to_pandas``).
    scenario : Scenario or None
        The scenario it was run from (``run_scenario``), for the metadata of its time series.
    sample_dt_s : float or None
        The fixed output interval of the time series [s], None for the solver's own instants.
    alpha_tracking : dict or None
        How closely the phases under the alpha-tracking law hold their angle of attack, over the recorded
        samples (``control.tracking.tracking_error``: largest and RMS error [deg], the longest settling time
        within 1 deg [s], the fraction of the time within it, and behind an actuator the floor under the largest
        error at the switches [deg]); None without such phases or a time series.
    """

    name: str
    system: str
    schedule: str
    engine: str
    metric: str
    completed: bool
    failure: Optional[Failure]
    phases: Sequence
    segments: List[SegmentRecord]
    loyd_limit_W: float
    loyd_alpha_deg: float
    loyd_lift_coefficient: float
    loyd_drag_coefficient: float
    tension: Optional[TensionSummary]
    solver: Dict[str, float] = field(default_factory=dict)
    timeseries: Optional[Dict[str, np.ndarray]] = None
    effects: Dict[str, bool] = field(default_factory=dict)
    loyd_wind_m_s: Optional[float] = None
    wind: str = ""
    scenario: Optional[object] = None
    sample_dt_s: Optional[float] = None
    upper_bound: Optional[UpperBound] = None
    alpha_tracking: Optional[Dict[str, float]] = None

    def __post_init__(self):
        if not isinstance(self.phases, PhaseRecords):  # a list of PhaseRecord, as a caller may give it
            self.phases = PhaseRecords.of(self.phases)

    # -- headline numbers ----------------------------------------------------
    @property
    def segment_kind(self):
        return self.segments[0].kind if self.segments else "cycle"

    def last_complete_segment(self):
        done = [s for s in self.segments if s.completed]
        return done[-1] if done else None

    def average_power(self, metric=None):
        """Average power of the last complete cycle or set [W] by ``metric``; None if none completed."""
        seg = self.last_complete_segment()
        return None if seg is None else seg.average_power(metric or self.metric)

    @property
    def average_power_W(self):
        """Average power of the last complete cycle or set by this result's metric [W]."""
        return self.average_power()

    def run_average_power(self, metric=None):
        """Average power over every complete cycle or set together [W] (their energy over their duration): for
        a system that is not periodic (a drum that stores kinetic energy from one set to the next), the figure
        that no set's bookkeeping can flatter. None if none completed."""
        done = [s for s in self.segments if s.completed]
        duration = sum(s.duration_s for s in done)
        if not done or not duration > 0:
            return None
        metric = metric or self.metric
        energy = {"accurate": lambda s: s.energy_J, "thesis": lambda s: s.energy_thesis_J,
                  "electrical": lambda s: s.electrical_energy_J}[metric]
        return float(sum(energy(s) for s in done)) / duration

    @property
    def average_power_electrical_W(self):
        """Electrical average power of the last complete cycle or set at the machine [W] (the mechanical power
        at the drum where no winch is modelled)."""
        return self.average_power("electrical")

    @property
    def slack(self):
        """Time slack [s], snaps, the kinetic energy they destroyed [J] and the slack line's lost rotation [J] over the
        run; None without a slack tether."""
        if not self.effects.get("slack"):
            return None
        col = self.phases.column
        return {"slack_s": float(sum(col("slack_s"))), "snaps": int(sum(col("snaps"))),
                "snap_loss_J": float(sum(col("snap_loss_J"))), "line_loss_J": float(sum(col("line_loss_J")))}

    @property
    def winch(self):
        """Time at a limit [s], the largest demand over the limit [-] and the losses [J]; None without a winch model."""
        if not self.effects.get("winch"):
            return None
        col = self.phases.column
        return {"limit_s": float(sum(col("winch_limit_s"))), "demand_max": float(max(col("winch_demand_max"), default=0.0)),
                "loss_J": float(sum(col("winch_loss_J")))}

    @property
    def net_power_metric(self):
        """The metric whose sign ``net_power`` reports: ``"electrical"`` with a winch model, else ``"accurate"``."""
        return "electrical" if self.effects.get("winch") else "accurate"

    @property
    def net_power(self):
        """``"produces"`` or ``"consumes"`` by the sign of the exact average power (``"neither"`` at exactly 0 W).

        None when no cycle or set completed. The exact energy decides, not the headline metric: the
        thesis's trapezoidal rule can count a net gain where the energy integral is a loss. Where a winch
        is modelled, the electrical energy at its machine decides (``net_power_metric``): a drum whose
        losses exceed the mechanical gain consumes.
        """
        p = self.average_power(self.net_power_metric)
        if p is None:
            return None
        return "produces" if p > 0 else ("consumes" if p < 0 else "neither")

    def bound_fraction(self, metric=None):
        """The whole run's average power over the physics' ``upper_bound`` [-] (electrical over electrical where a winch
        is modelled); None without a bound or a complete cycle or set."""
        if self.upper_bound is None:
            return None
        metric = metric or self.net_power_metric
        p = self.run_average_power(metric)
        bound = self.upper_bound.electrical_W if metric == "electrical" else self.upper_bound.mechanical_W
        if p is None or not bound > 0:
            return None
        return p / bound

    def loyd_ratio(self, metric=None):
        """Average power divided by Loyd's limit [-]; None if no cycle or set completed."""
        p = self.average_power(metric)
        if p is None or not self.loyd_limit_W > 0:
            return None
        return p / self.loyd_limit_W

    # -- conversions ---------------------------------------------------------
    def to_dict(self):
        """JSON-ready summary (the ``--json`` output)."""
        key = "sets" if self.segment_kind == "set" else "cycles"
        return {
            "name": self.name,
            "system": self.system,
            "schedule": self.schedule,
            "engine": self.engine,
            "completed": self.completed,
            "failure": None if self.failure is None else self.failure.to_dict(),
            "metric": self.metric,
            "average_power_W": self.average_power(),
            "average_power_accurate_W": self.average_power("accurate"),
            "average_power_thesis_W": self.average_power("thesis"),
            "average_power_electrical_W": self.average_power("electrical"),
            "run_average_power_W": self.run_average_power("accurate"),
            "run_average_power_electrical_W": self.run_average_power("electrical"),
            "net_power": self.net_power,
            "net_power_metric": self.net_power_metric,
            "loyd_ratio": self.loyd_ratio(),
            "loyd_limit_W": self.loyd_limit_W,
            "loyd_wind_m_s": self.loyd_wind_m_s,
            "wind": self.wind,
            "loyd_point": {"alpha_deg": self.loyd_alpha_deg, "lift_coefficient": self.loyd_lift_coefficient,
                           "drag_coefficient": self.loyd_drag_coefficient},
            "segment_kind": self.segment_kind,
            key: [s.to_dict(self.metric) for s in self.segments],
            "phases": [p.to_dict() for p in self.phases],
            "upper_bound": None if self.upper_bound is None else {**self.upper_bound.to_dict(),
                                                                   "fraction": self.bound_fraction()},
            "tension": None if self.tension is None else self.tension.to_dict(),
            "slack": self.slack,
            "winch": self.winch,
            "alpha_tracking": self.alpha_tracking,
            "effects": self.effects,
            "solver": self.solver,
        }

    def to_json(self, **kw):
        return json.dumps(json_ready(self.to_dict()), **kw)

    def metadata(self):
        """What a time series file carries beside its columns: package version, scenario (YAML), metric, engine."""
        from ._version import __version__
        return {"tetherwing_version": __version__, "scenario_name": self.name,
                "scenario_yaml": None if self.scenario is None else _self_contained_yaml(self.scenario),
                "system": self.system,
                "metric": self.metric, "engine": self.engine, "method": self.solver.get("method"),
                "rtol": self.solver.get("rtol"),
                "atol": self.solver.get("atol"), "sample_dt_s": self.sample_dt_s}

    def to_pandas(self):
        """Time series as a DataFrame, one row per sample, columns with units in their names; ``phase_name`` beside
        ``phase``, and ``DataFrame.attrs`` = ``metadata()``."""
        import pandas as pd
        if self.timeseries is None:
            raise ValueError("this result was run with record=False and has no time series")
        frame = pd.DataFrame(self.timeseries)
        names = self.phases.column("name")
        frame.insert(frame.columns.get_loc("phase") + 1, "phase_name",
                     [names[i] if 0 <= i < len(names) else "" for i in frame["phase"]])
        frame.attrs.update(self.metadata())
        return frame

    def phases_frame(self):
        """Phase records as a DataFrame."""
        import pandas as pd
        return pd.DataFrame([p.to_dict() for p in self.phases])

    def plot(self, directory=None, **kw):
        """Figures of the time series (hands off to ``tetherwing.plotting``).

        With ``directory``, writes the PNG set and returns the paths; otherwise
        returns one overview Figure.
        """
        from . import plotting
        if directory is not None:
            return plotting.write_result_figures(self, directory, **kw)
        return plotting.overview(self, **kw)


def _self_contained_yaml(scenario):
    """The scenario as YAML with its file paths absolute, so that the copy in a time series file runs anywhere."""
    from .errors import InputError
    try:
        return scenario.self_contained().to_yaml()
    except InputError:  # a polar or wind file gone since the run: the scenario as it was given
        return scenario.to_yaml()


def json_ready(obj):
    """Replace NaN/inf by None so the JSON is standard."""
    if isinstance(obj, float):
        return obj if math.isfinite(obj) else None
    if isinstance(obj, dict):
        return {k: json_ready(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [json_ready(v) for v in obj]
    if isinstance(obj, (np.floating,)):
        return json_ready(float(obj))
    if isinstance(obj, (np.integer,)):
        return int(obj)
    return obj
