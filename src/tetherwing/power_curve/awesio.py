"""The power curve in awesIO's power-curves format (IEA Wind Task 48), and its cut-in and rated points.

Schema followed: ``src/awesio/schemas/power_curves_schema.yml`` of https://github.com/awegroup/awesIO
at commit 120b7417bf38f97c93857da37537316b5f9bb576 (JSON Schema draft-07 written in YAML;
the version whose example, ``examples/ground_gen/soft_kite_pumping_ground_gen_power_curves.yml``
at 42db54b87f56793c0c2dbe82bd6152764fb2a7fe, is the newest), with the rules every awesIO file
shares from ``docs/source/conventions.rst`` (SI units, no unit suffixes in the schema's names;
``metadata.awesIO_version`` the version written against; a tool's own data in an extra
top-level block, which readers ignore).

What the schema requires, and what tetherwing writes there:

* ``metadata``: ``name``, ``description``, ``note``, ``awesIO_version`` (``"0.1.0"``),
  ``schema`` (the constant ``power_curves_schema.yml``), ``time_created`` (ISO 8601 text, UTC)
  and ``model_config`` (an open section: what the caller passes, ``{}`` by default).
* ``altitudes`` and ``reference_wind_speeds`` [m s⁻¹]: tetherwing's wind is uniform, so one
  altitude (0 m) with the profile u = 1, v = 0 stands for every height; the reference wind
  speeds are the curve's speeds.
* ``power_curves``: one profile (``profile_id`` 1, ``probability_weight`` 1) whose
  ``wind_speed_data`` holds, per speed, ``wind_speed`` [m s⁻¹] and
  ``performance.power.average_cycle_power`` [W]. A speed without feasible operation (NaN
  power) keeps its entry with an empty ``performance`` (the schema requires the section, not
  the power) and is listed in the tetherwing block.

The ``tetherwing`` top-level block carries what the schema has no place for: cut-in and rated
points, the per-speed controls, the annual energy and the infeasible speeds, with units in the
key names.
"""

from __future__ import annotations

import datetime as _dt
import math
from collections.abc import Mapping, Sequence
from typing import NamedTuple

import numpy as np
import yaml

from ..errors import InputError, shown
from ..io.atomic import atomic_write_text
from .aep import AnnualEnergy, checked_curve

AWESIO_VERSION = "0.1.0"
SCHEMA = "power_curves_schema.yml"
SCHEMA_SOURCE = ("https://github.com/awegroup/awesIO, src/awesio/schemas/power_curves_schema.yml at "
                 "120b7417bf38f97c93857da37537316b5f9bb576")
TOOL_BLOCK = "tetherwing"
_FIXED_METADATA = ("name", "description", "awesIO_version", "schema")  # arguments or constants, never overridden
_MAX_DEPTH = 16


class RatedPoint(NamedTuple):
    """Where a power curve first reaches its rated power."""

    speed_m_s: float | None  # None when the curve never reaches the rated power
    power_W: float


def _feasible(speeds_m_s, power_W):
    """The validated curve without its NaN points."""
    v, p = checked_curve(speeds_m_s, power_W)
    keep = ~np.isnan(p)
    return v[keep], p[keep]


def cut_in_speed(speeds_m_s, power_W):
    """The lowest speed from which the power stays positive [m s⁻¹], or None.

    Only the feasible points count: a NaN point is a speed the system cannot fly (a gap in
    operation, often at storm speeds), not the end of its low-wind losses, so it neither ends
    the positive run nor serves as a zero to interpolate from. The crossing from the last
    non-positive feasible point to the next one is interpolated linearly, as the curve is; a
    curve positive from its first feasible point cuts in there.

    Parameters
    ----------
    speeds_m_s : array_like
        [m s⁻¹].
    power_W : array_like
        [W]; NaN where infeasible.

    Returns
    -------
    float or None
        None when the last feasible point is not positive, or there is none.
    """
    v, p = _feasible(speeds_m_s, power_W)
    if not p.size or p[-1] <= 0:
        return None
    off = np.flatnonzero(p <= 0)
    if not off.size:
        return float(v[0])
    j = off[-1]  # the last non-positive point: p[j] <= 0 < p[j + 1]
    return float(v[j] + (v[j + 1] - v[j]) * (-p[j]) / (p[j + 1] - p[j]))


def rated_point(speeds_m_s, power_W, rated_power_W=None):
    """Rated power and the lowest speed where the curve reaches it.

    Parameters
    ----------
    speeds_m_s : array_like
        [m s⁻¹].
    power_W : array_like
        [W]; NaN where infeasible (those points are left out, as in ``cut_in_speed``).
    rated_power_W : float, optional
        Rated power [W], > 0; the curve's maximum by default.

    Returns
    -------
    RatedPoint
        ``speed_m_s``: the first point at the maximum when the rated power is the maximum; else
        interpolated linearly between the feasible points either side of the first crossing;
        None when the curve never reaches the rated power. ``power_W`` is NaN for a curve with
        no feasible point and no rated power given.
    """
    v, p = _feasible(speeds_m_s, power_W)
    if rated_power_W is None:
        if not p.size:
            return RatedPoint(None, math.nan)
        return RatedPoint(float(v[np.argmax(p)]), float(p.max()))
    ok = isinstance(rated_power_W, (int, float, np.number)) and not isinstance(rated_power_W, bool)
    rated = float(rated_power_W) if ok else math.nan
    if not (rated > 0 and math.isfinite(rated)):
        raise InputError(f"rated_power_W: expected a finite number > 0 [W], got {shown(rated_power_W)}")
    reached = np.flatnonzero(p >= rated)
    if not reached.size:
        return RatedPoint(None, rated)
    i = reached[0]
    if i == 0:
        return RatedPoint(float(v[0]), rated)
    return RatedPoint(float(v[i - 1] + (v[i] - v[i - 1]) * (rated - p[i - 1]) / (p[i] - p[i - 1])), rated)


def _plain(value, where, depth=0):
    """``value`` as YAML-safe Python: numbers, text, booleans, None, lists and sections of them."""
    if depth > _MAX_DEPTH:
        raise InputError(f"{where}: nested deeper than {_MAX_DEPTH} levels; expected a shallower section")
    if value is None or isinstance(value, (bool, str)):
        return value
    if isinstance(value, np.bool_):
        return bool(value)
    if isinstance(value, (int, np.integer)):
        return int(value)
    if isinstance(value, (float, np.floating)):
        return float(value)
    if isinstance(value, Mapping):
        out = {}
        for key, item in value.items():
            if not isinstance(key, str):
                raise InputError(f"{where}: expected text keys, got {shown(key)}")
            out[key] = _plain(item, f"{where}.{key}", depth + 1)
        return out
    if isinstance(value, (Sequence, np.ndarray)):
        return [_plain(item, f"{where}[{i}]", depth + 1) for i, item in enumerate(value)]
    raise InputError(f"{where}: expected numbers, text, lists or sections, got {shown(value)}")


def _speed_or_given(name, given, computed):
    if given is None:
        return computed
    ok = isinstance(given, (int, float, np.number)) and not isinstance(given, bool)
    x = float(given) if ok else math.nan
    if not (x >= 0 and math.isfinite(x)):
        raise InputError(f"{name}: expected a finite number >= 0, got {shown(given)}")
    return x


def _metadata(name, description, metadata, now):
    meta = {
        "name": name,
        "description": description,
        "note": ("Written by tetherwing: cycle-averaged power of a 2D tethered wing in a uniform wind, "
                 "the same at every altitude."),
        "awesIO_version": AWESIO_VERSION,
        "schema": SCHEMA,
        "time_created": now,
        "model_config": {},
    }
    extra = _plain(metadata or {}, "metadata")
    if not isinstance(extra, dict):
        raise InputError("metadata: expected a section of metadata entries")
    for key in _FIXED_METADATA:
        if key in extra:
            raise InputError(f"metadata.{key}: set by tetherwing (an argument or the schema's constant); "
                             "expected it left out")
    for key in ("note", "time_created"):
        if key in extra and not isinstance(extra[key], str):
            raise InputError(f"metadata.{key}: expected text, got {shown(extra[key])}")
    if "model_config" in extra and not isinstance(extra["model_config"], dict):
        raise InputError(f"metadata.model_config: expected a section, got {shown(extra['model_config'])}")
    if "wind_resource" in extra:
        wr = extra["wind_resource"]
        h = wr.get("reference_height") if isinstance(wr, dict) else None
        if not (isinstance(h, (int, float)) and not isinstance(h, bool) and math.isfinite(h) and h >= 0):
            raise InputError("metadata.wind_resource: expected a section with reference_height >= 0 [m] "
                             "(the schema requires it)")
    meta.update(extra)
    return meta


def power_curve_document(*, name, description, speeds_m_s, power_W, controls=None, cut_in_m_s=None,
                         rated_speed_m_s=None, rated_power_W=None, aep=None, metadata=None):
    """The power curve as an awesIO power-curves document (a plain dict, ready for YAML).

    Parameters
    ----------
    name, description : str
        ``metadata.name`` and ``metadata.description``.
    speeds_m_s : array_like
        Reference wind speeds [m s⁻¹]: 2 to 100000, finite, >= 0, strictly increasing.
    power_W : array_like
        Cycle-averaged power at each speed [W]; NaN where no feasible operation exists.
    controls : sequence of mapping or None, optional
        Per speed, the controls that gave the power (e.g. bridle angles); None for a speed
        without. Written to ``tetherwing.controls``, aligned with the speeds.
    cut_in_m_s, rated_speed_m_s : float, optional
        [m s⁻¹]; ``cut_in_speed`` and ``rated_point`` of the curve by default.
    rated_power_W : float, optional
        [W]; the curve's maximum by default.
    aep : AnnualEnergy, optional
        Written to ``tetherwing.annual_energy``.
    metadata : mapping, optional
        Further ``metadata`` entries: ``note``, ``time_created`` (text), ``model_config``
        (a section), ``wind_resource`` (a section with ``reference_height`` [m]) or any other
        (the schema leaves ``metadata`` open). ``name``, ``description``, ``awesIO_version``
        and ``schema`` are refused there.

    Returns
    -------
    dict
    """
    for key, text in (("name", name), ("description", description)):
        if not isinstance(text, str) or not text.strip():
            raise InputError(f"{key}: expected non-empty text, got {shown(text)}")
    v, p = checked_curve(speeds_m_s, power_W)
    rated = rated_point(v, p, rated_power_W)
    cut_in = _speed_or_given("cut_in_m_s", cut_in_m_s, cut_in_speed(v, p))
    rated_speed = _speed_or_given("rated_speed_m_s", rated_speed_m_s, rated.speed_m_s)
    if controls is not None:
        if not isinstance(controls, Sequence) or isinstance(controls, str) or len(controls) != v.size:
            raise InputError(f"controls: expected one entry (a section or None) per speed ({v.size})")
        controls = _plain(list(controls), "controls")
        for i, c in enumerate(controls):
            if c is not None and not isinstance(c, dict):
                raise InputError(f"controls[{i}]: expected a section or None, got {shown(c)}")
    if aep is not None and not isinstance(aep, AnnualEnergy):
        raise InputError(f"aep: expected the result of annual_energy, got {shown(aep)}")
    now = _dt.datetime.now(_dt.timezone.utc).isoformat(timespec="seconds")

    def entry(speed, power):
        perf = {} if math.isnan(power) else {"power": {"average_cycle_power": float(power)}}
        return {"wind_speed": float(speed), "performance": perf}

    from .._version import __version__
    tool = {
        "version": __version__,
        "schema_source": SCHEMA_SOURCE,
        "cut_in_wind_speed_m_s": cut_in,
        "rated_wind_speed_m_s": rated_speed,
        "rated_power_W": rated.power_W,
        "infeasible_wind_speeds_m_s": [float(x) for x in v[np.isnan(p)]],
    }
    if controls is not None:
        tool["controls"] = controls
    if aep is not None:
        tool["annual_energy"] = aep.to_dict()
    return {
        "metadata": _metadata(name, description, metadata, now),
        "altitudes": [0.0],
        "reference_wind_speeds": [float(x) for x in v],
        "power_curves": [{
            "profile_id": 1,
            "probability_weight": 1.0,
            "wind_profile": {"u_normalized": [1.0], "v_normalized": [0.0]},
            "wind_speed_data": [entry(s, w) for s, w in zip(v, p)],
        }],
        TOOL_BLOCK: tool,
    }


def write_power_curve_yaml(path, document):
    """Write an awesIO power-curves document as YAML, atomically (``-`` is standard output).

    Parameters
    ----------
    path : str or Path
    document : mapping
        As ``power_curve_document`` returns it; ``metadata.schema`` must name the power-curves schema.

    Returns
    -------
    str or Path
        ``path``.
    """
    doc = _plain(document, "document")
    schema = doc.get("metadata", {}).get("schema") if isinstance(doc, dict) else None
    if schema != SCHEMA:
        raise InputError(f"document: expected an awesIO power-curves document (metadata.schema {SCHEMA})")
    text = yaml.safe_dump(doc, sort_keys=False, default_flow_style=False, allow_unicode=True)
    return atomic_write_text(path, f"# awesIO {SCHEMA}, written by tetherwing\n{text}")
