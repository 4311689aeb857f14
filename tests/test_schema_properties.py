"""Every input the schema accepts ends in a result or a named failure, in bounded time.

Truth: the contract of the README: a scenario is refused with one InputError line naming the key,
or it runs and either completes with a finite average power or fails with one of the named
reasons; never another exception, never a hang. Examples: a preset with one to four keys set to
values drawn from the whole schema, at the edges of each key's range (open edges just inside)
and inside it, nulls where a key is nullable, under a per-example time limit. Counts of sets and
cycles are kept small (at most 3) so that an example costs seconds; their edges are covered by
``test_scenario`` and the phase limit of ``scenario.checks``.
"""

import datetime
import math

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import tetherwing as tw
from tetherwing.physics.layout import OUTCOMES
from tetherwing.scenario.schema import sections_for

REASONS = {reason for _, reason, _ in OUTCOMES.values() if reason}
COUNTS = {"sets", "cycles_per_set", "cycles"}
SKIP = {"name", "description", "source", "notes", "kind", "table", "lift_column", "drag_column", "engine", "method"}


def _edges(f):
    lo = f.low if f.low is not None else -1e6
    hi = f.high if f.high is not None else 1e6
    if f.open_low:
        lo = float(np.nextafter(lo, np.inf))
    if f.open_high:
        hi = float(np.nextafter(hi, -np.inf))
    return lo, hi


def value_strategy(f):
    if f.key in COUNTS:
        return st.integers(1, 3)
    if f.type == "bool":
        return st.booleans()
    if f.type == "choice":
        return st.sampled_from(f.choices)
    lo, hi = _edges(f)
    if f.type == "int":
        inside = st.integers(int(math.ceil(lo)), int(math.floor(hi)))
        edges = st.sampled_from([int(math.ceil(lo)), int(math.floor(hi))])
    else:
        inside = st.floats(lo, hi, allow_nan=False, allow_infinity=False)
        edges = st.sampled_from([lo, hi])
    options = [edges, inside]
    if f.nullable:
        options.append(st.none())
    return st.one_of(*options)


@st.composite
def scenarios(draw):
    preset = draw(st.sampled_from(tw.preset_names()))
    base = tw.load_preset(preset)
    fields = [(f"{sec}.{f.key}", f) for sec, fs in sections_for(base.system, base.schedule_kind).items()
              for f in fs if f.key not in SKIP]
    chosen = draw(st.lists(st.sampled_from(fields), min_size=1, max_size=4, unique_by=lambda kv: kv[0]))
    updates = {key: draw(value_strategy(f)) for key, f in chosen}
    # the presets' counts: a few sets or cycles at most, so that every example is quick
    for key in ("sets", "cycles_per_set", "cycles"):
        if key in {f.key for _, f in fields} and f"schedule.{key}" not in updates:
            updates[f"schedule.{key}"] = min(base.get(key), 2)
    return base, updates


@pytest.mark.slow
@settings(max_examples=150, deadline=datetime.timedelta(seconds=60),
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
@given(scenarios())
def test_every_accepted_input_ends_in_a_result_or_a_named_failure(case):
    base, updates = case
    try:
        scenario = base.with_updates(updates)
    except tw.InputError as exc:
        message = str(exc)
        assert message and "\n" not in message
        assert any(key.split(".")[-1] in message for key in updates) or "schedule" in message, message
        return
    result = tw.run(scenario, record=False)
    if result.completed:
        assert result.average_power_W is not None and math.isfinite(result.average_power_W), updates
        assert result.net_power in ("produces", "consumes", "neither")
    else:
        assert result.failure is not None and result.failure.reason in REASONS, updates
        assert result.failure.message
    assert result.to_json()  # the JSON of any result is standard (no NaN)


def _fully_validated(base, updates):
    """What with_updates gave before its fast path: every value of the updated scenario checked again."""
    import copy
    raw = copy.deepcopy(base.data)
    for key, value in updates.items():
        full = base.resolve_key(key)
        sec, _, leaf = full.partition(".")
        if leaf:
            raw[sec][leaf] = value
        else:
            raw[full] = value
    return tw.Scenario(raw, base_dir=base.base_dir, origin=base.origin)


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(scenarios(), st.sampled_from([None, "x", -1e300, 1e300, float("nan"), [1.0, 2.0], True]))
def test_the_fast_update_is_a_full_validation(case, odd):
    """with_updates that keeps the sections (the sweep's path) checks only what changed, then the whole: the same
    scenario or the same one-line error as a full validation, for accepted values and for odd ones."""
    base, updates = case
    for trial in (updates, {**updates, next(iter(updates)): odd}):
        try:
            expected = _fully_validated(base, trial)
        except tw.InputError as exc:
            with pytest.raises(tw.InputError) as got:
                base.with_updates(trial)
            assert str(got.value) == str(exc)
            continue
        got = base.with_updates(trial)
        assert got.data == expected.data
        assert repr(got.build()) == repr(expected.build())
