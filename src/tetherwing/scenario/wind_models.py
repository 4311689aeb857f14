"""The wind models a scenario can name (``wind.model``), each declared once, and their registry.

A ``WindModel`` says which of the ``wind`` keys it reads (``reads``; a key no model in use reads
is an error), which of them it needs (``required``), the rules its keys must satisfy (``check``),
whether its wind steps (``steps``: an impulse from the fluid for an effect that feels the fluid's
acceleration) and how its history is built (``history``: None for the steady wind). The schema's
choices, the checks and the builder loop over ``WIND_MODELS``; docs/wind.md has the models'
equations, docs/architecture.md the recipe for a new one.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from ..errors import InputError
from ..models import ExtremeDirectionChange, ExtremeOperatingGust, WindSeries
from ..wind import EDC_DURATION_S, EOG_DURATION_S, read_wind_file, turbulence_series

MAX_TILED_SAMPLES = 2_000_000  # a repeated turbulence series holds at most this many samples (about 80 MB of table)


class WindModel:
    """The declaration of a wind model (see the module docstring)."""

    name = ""
    reads = ()       # the wind keys it reads beyond speed_m_s and density_kg_m3 (and those every model may read)
    required = ()    # those of them it cannot run without
    steps = False    # its wind jumps (held table values)

    def check(self, w):
        """Raise ``InputError`` for keys (resolved ``wind`` section ``w``) no run of this model can use."""
        for key in self.required:
            if w[key] in (None, ""):
                raise InputError(f"wind.{key}: required for wind.model: {self.name} ({REQUIRED_TEXT[key]})")

    def history(self, w, base_dir, repeats=1):
        """Its history (``models.wind``), None for a steady wind; ``repeats`` covers a run longer than a series."""
        return None


REQUIRED_TEXT = {"times_s": "a list of numbers, one per time", "speeds_m_s": "a list of numbers, one per time",
                 "file": "a CSV path with columns t_s, speed_m_s and optionally direction_deg"}


class Steady(WindModel):
    name = "steady"


class Table(WindModel):
    """A table of (t, V, phi): held from each time to the next (steps) or linear between (ramps)."""

    reads = ("times_s", "speeds_m_s", "directions_deg")
    required = ("times_s", "speeds_m_s")

    def __init__(self, name, hold):
        self.name, self.hold, self.steps = name, hold, hold

    def check(self, w):
        super().check(w)
        n = len(w["times_s"])
        for key in ("speeds_m_s", "directions_deg"):
            if w[key] is not None and len(w[key]) != n:
                raise InputError(f"wind.{key} has {len(w[key])} entries; expected {n}, one per entry of "
                                 "wind.times_s")
        times = w["times_s"]
        for k in range(1, n):
            if not times[k] > times[k - 1]:
                raise InputError(f"wind.times_s[{k}] = {times[k]:g} is not after wind.times_s[{k - 1}] = "
                                 f"{times[k - 1]:g}; the times must increase")

    def history(self, w, base_dir, repeats=1):
        times, speeds, directions = (np.asarray(w[k], dtype=float) for k in ("times_s", "speeds_m_s", "directions_deg"))
        return WindSeries(times, speeds, np.radians(directions), hold=self.hold, label=self.name)


class OperatingGust(WindModel):
    name = "eog"
    reads = ("gust_m_s",)

    def history(self, w, base_dir, repeats=1):
        return ExtremeOperatingGust(w["speed_m_s"], w["event_start_s"], EOG_DURATION_S, w["gust_m_s"])


class DirectionChange(WindModel):
    name = "edc"
    reads = ("direction_change_deg",)

    def history(self, w, base_dir, repeats=1):
        return ExtremeDirectionChange(w["speed_m_s"], w["event_start_s"], EDC_DURATION_S,
                                      math.radians(w["direction_change_deg"]))


class Turbulence(WindModel):
    """A seeded IEC series, periodic; repeated end to end (seamless: the last sample of a period is the first of
    the next) where a run is longer than it."""

    name = "turbulence"
    reads = ("turbulence_intensity", "length_scale_m")

    def history(self, w, base_dir, repeats=1):
        series = turbulence_series(w["speed_m_s"], w["turbulence_intensity"], w["length_scale_m"],
                                   spectrum=w["spectrum"], duration_s=w["duration_s"], dt_s=w["dt_s"],
                                   seed=w["seed"], lateral=w["lateral"])
        t, u, v = series.t_s, series.u_m_s, series.v_m_s
        label = "turbulence"
        if repeats > 1:
            period = float(t[-1] - t[0])
            n = t.size - 1  # samples per period, without the closing one
            t = np.concatenate([t[:-1] + k * period for k in range(repeats)] + [t[-1:] + (repeats - 1) * period])
            u = np.concatenate([u[:-1]] * repeats + [u[-1:]])
            v = np.concatenate([v[:-1]] * repeats + [v[-1:]])
            label = (f"turbulence, its periodic {period:g} s series repeated {repeats} times to cover the run "
                     f"({n} samples a period)")
        along = w["speed_m_s"] + u
        return WindSeries(t, np.hypot(along, v), np.arctan2(v, along), label=label)


class File(WindModel):
    name = "file"
    reads = ("file",)
    required = ("file",)

    def history(self, w, base_dir, repeats=1):
        path = Path(w["file"])
        if not path.is_absolute() and base_dir is not None:
            path = base_dir / path
        t, speed, direction = read_wind_file(path)
        return WindSeries(t, speed, direction, label="file")


WIND_MODELS = {m.name: m for m in (Steady(), Table("steps", hold=True), Table("ramps", hold=False),
                                   OperatingGust(), DirectionChange(), Turbulence(), File())}


def model_keys():
    """{wind key: the models that read it} for every key some model reads."""
    out = {}
    for model in WIND_MODELS.values():
        for key in model.reads:
            out.setdefault(key, []).append(model.name)
    return out


def check_wind(w):
    """The keys of the wind section ``w`` (resolved) are those its model reads, and satisfy its rules."""
    model = WIND_MODELS[w["model"]]
    for key, models in model_keys().items():
        if w[key] not in (None, "") and model.name not in models:
            raise InputError(f"wind.{key} is read by wind.model {' and '.join(models)} only (wind.model is "
                             f"{model.name}); remove it or change the model")
    model.check(w)
