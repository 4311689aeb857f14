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
* ``altitudes`` and ``reference_wind_speeds`` [m s⁻¹]: the speeds are given at a reference height
  (``metadata.wind_resource.reference_height``, as awesIO's example gives its 200 m), the
  scenario's ``wind.height_m``; tetherwing's wind is uniform, so the profile is u = 1, v = 0 at
  both altitudes, 0 m and the reference height; the reference wind speeds are the curve's speeds.
* ``power_curves``: one profile (``profile_id`` 1, ``probability_weight`` 1) whose
  ``wind_speed_data`` holds, per speed, ``wind_speed`` [m s⁻¹] and
  ``performance.power.average_cycle_power`` [W]. A speed without feasible operation (NaN
  power) keeps its entry with an empty ``performance`` (the schema requires the section, not
  the power) and is listed in the tetherwing block.

The ``tetherwing`` top-level block carries what the schema has no place for: cut-in and rated
points (on the curve the annual energy integrates, null where there are none), the per-speed
controls, the annual energy and the infeasible speeds, with units in the key names.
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
    power_W: float | None    # None when there is no rated power: the curve never delivers, none given


REACHED = 1e-3  # a curve reaches a given rated power within this fraction of it (an optimiser stops just below)


def integrated_curve(speeds_m_s, power_W):
    """The curve the annual energy integrates: speeds and power, a NaN (infeasible) point as zero power."""
    v, p = checked_curve(speeds_m_s, power_W)
    return v, np.where(np.isnan(p), 0.0, p)


def _crossing(v, p, i, level):
    """Where the curve, linear between points, reaches ``level`` between points i - 1 and i (i > 0)."""
    return float(v[i - 1] + (v[i] - v[i - 1]) * (level - p[i - 1]) / (p[i] - p[i - 1]))


def rated_point(speeds_m_s, power_W, rated_power_W=None):
    """Rated power and the lowest speed where the curve the annual energy integrates reaches it.

    That curve is the one ``annual_energy`` integrates: linear between the points, an infeasible
    point (NaN) at zero power. So a stalled speed between two others is a dip to zero, never
    bridged.

    Parameters
    ----------
    speeds_m_s : array_like
        [m s⁻¹].
    power_W : array_like
        [W]; NaN where infeasible.
    rated_power_W : float, optional
        The machine's rated power [W], > 0; by default the curve's maximum.

    Returns
    -------
    RatedPoint
        Without ``rated_power_W``: the curve's maximum and the first speed at it, or (None, None)
        when the maximum is not positive (a curve that never delivers has no rated point). With
        it: the given power and the speed where the curve first reaches it (within ``REACHED``
        of it, interpolated linearly), or (None, None) when no speed reaches it.
    """
    v, p = integrated_curve(speeds_m_s, power_W)
    if rated_power_W is None:
        if not p.max() > 0:
            return RatedPoint(None, None)
        return RatedPoint(float(v[np.argmax(p)]), float(p.max()))
    ok = isinstance(rated_power_W, (int, float, np.number)) and not isinstance(rated_power_W, bool)
    rated = float(rated_power_W) if ok else math.nan
    if not (rated > 0 and math.isfinite(rated)):
        raise InputError(f"rated_power_W: expected a finite number > 0 [W], got {shown(rated_power_W)}")
    reached = np.flatnonzero(p >= rated * (1.0 - REACHED))
    if not reached.size:
        return RatedPoint(None, None)
    i = reached[0]
    if i == 0 or p[i] >= rated:
        at = float(v[0]) if i == 0 else _crossing(v, p, i, rated) if p[i] > rated else float(v[i])
    else:  # within REACHED below the rated power: the point itself
        at = float(v[i])
    return RatedPoint(at, rated)


def cut_in_speed(speeds_m_s, power_W, rated_power_W=None):
    """The cut-in speed of the curve the annual energy integrates [m s⁻¹], or None.

    The lowest speed from which that curve (an infeasible point at zero power, as in
    ``rated_point``) stays positive up to its rated point: where the power last crosses zero
    below the rated speed, interpolated linearly, or the first speed when the curve is positive
    from there on. An early positive blip below a loss does not count; a stalled speed below the
    rated point does (the curve dips to zero there). None where there is no rated point (a curve
    that never delivers).

    Parameters
    ----------
    speeds_m_s : array_like
        [m s⁻¹].
    power_W : array_like
        [W]; NaN where infeasible.
    rated_power_W : float, optional
        As for ``rated_point``.

    Returns
    -------
    float or None
    """
    v, p = integrated_curve(speeds_m_s, power_W)
    rated = rated_point(v, p, rated_power_W)
    if rated.speed_m_s is None:
        return None
    anchor = int(np.searchsorted(v, rated.speed_m_s, side="right")) - 1  # the point at or below the rated speed
    anchor = max(anchor, 0)
    if not p[anchor] > 0:
        anchor += 1  # the rated speed lies inside a rising segment: its upper point is positive
    off = np.flatnonzero(p[:anchor] <= 0)
    if not off.size:
        return float(v[0])
    j = off[-1]  # p[j] <= 0 < p[j + 1]
    return float(v[j] + (v[j + 1] - v[j]) * (-p[j]) / (p[j + 1] - p[j]))


class CurveSummary(NamedTuple):
    """What a power curve's summary says, each on the curve the annual energy integrates (None: there is none)."""

    cut_in_m_s: float | None
    rated_speed_m_s: float | None
    rated_power_W: float | None
    infeasible_speeds_m_s: tuple


def curve_summary(speeds_m_s, power_W, rated_power_W=None):
    """Cut-in, rated speed and rated power (``cut_in_speed``, ``rated_point``) and the infeasible speeds."""
    v, p = checked_curve(speeds_m_s, power_W)
    rated = rated_point(v, p, rated_power_W)
    return CurveSummary(cut_in_speed(v, p, rated_power_W), rated.speed_m_s, rated.power_W,
                        tuple(float(x) for x in v[np.isnan(p)]))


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


def _metadata(name, description, metadata, now, height):
    meta = {
        "name": name,
        "description": description,
        "note": (f"Written by tetherwing: cycle-averaged power of a 2D tethered wing. Wind speeds at {height:g} m "
                 "reference height; the wind is uniform, the same at every altitude."),
        "awesIO_version": AWESIO_VERSION,
        "schema": SCHEMA,
        "time_created": now,
        "model_config": {},
        "wind_resource": {"reference_height": height},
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


DEFAULT_REFERENCE_HEIGHT_M = 100.0  # the scenario's default wind.height_m [m]


def power_curve_document(*, name, description, speeds_m_s, power_W, controls=None, cut_in_m_s=None,
                         rated_speed_m_s=None, rated_power_W=None, aep=None, metadata=None,
                         reference_height_m=DEFAULT_REFERENCE_HEIGHT_M):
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
    reference_height_m : float
        The height the wind speeds refer to [m], >= 0: ``metadata.wind_resource.reference_height``
        and the top of ``altitudes`` (the awesIO examples give their speeds at a reference height;
        tetherwing's wind is uniform, so the profile is 1 at every altitude). The command passes
        the scenario's ``wind.height_m``.

    Returns
    -------
    dict
    """
    for key, text in (("name", name), ("description", description)):
        if not isinstance(text, str) or not text.strip():
            raise InputError(f"{key}: expected non-empty text, got {shown(text)}")
    v, p = checked_curve(speeds_m_s, power_W)
    given_resource = (metadata or {}).get("wind_resource") if isinstance(metadata, Mapping) else None
    if isinstance(given_resource, Mapping) and "reference_height" in given_resource:
        reference_height_m = given_resource["reference_height"]  # the caller's wind resource says it
    height = _speed_or_given("reference_height_m", reference_height_m, None)
    if height is None:
        raise InputError("reference_height_m: expected a finite number >= 0 [m], got None")
    if rated_power_W is not None and rated_speed_m_s is not None:
        rated = RatedPoint(None, _speed_or_given("rated_power_W", rated_power_W, None))
    else:
        rated = rated_point(v, p, rated_power_W)
    cut_in = _speed_or_given("cut_in_m_s", cut_in_m_s, cut_in_speed(v, p, rated_power_W))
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
        "metadata": _metadata(name, description, metadata, now, height),
        "altitudes": [0.0, height] if height > 0 else [0.0],
        "reference_wind_speeds": [float(x) for x in v],
        "power_curves": [{
            "profile_id": 1,
            "probability_weight": 1.0,
            "wind_profile": {"u_normalized": [1.0] * (2 if height > 0 else 1),
                             "v_normalized": [0.0] * (2 if height > 0 else 1)},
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
