"""Truth: records.frozen_record makes the same object as the class's __init__, for every class built with it,
and each phase record holds what the engine's per-phase arrays say (the engine's output contract).

The schedules' phases and the phase records of a Result are made without their dataclass __init__ (a sweep point
makes 39 of each); the objects must be the ones __init__ gives: equal, same repr and asdict, same field order
(a new field, or a __post_init__ that frozen_record would skip, fails here); and a value filed under another
field's name fails the comparison with the arrays.
"""

import dataclasses
import math
import pickle

import pytest

import tetherwing as tw
from tetherwing.control.phases import Phase
from tetherwing.engines import build_plan, get_engine
from tetherwing.physics.layout import (A_LIMIT_DEMAND, OUTCOMES, S_ELECTRICAL, S_LIMIT_TIME, S_LINE_LOSS, S_SLACK_TIME,
                                       S_SNAP_LOSS, S_SNAPS, S_WINCH_LOSS, Y_LENGTH, Y_THETA, Y_THETA_DOT)
from tetherwing.records import frozen_record
from tetherwing.results import PhaseRecord
from tetherwing.simulation import assemble


def _via_init(obj):
    cls = type(obj)
    return cls(**{f.name: getattr(obj, f.name) for f in dataclasses.fields(cls)})


@pytest.mark.parametrize("cls", [Phase, PhaseRecord])
def test_classes_made_by_frozen_record_have_no_post_init(cls):
    assert dataclasses.is_dataclass(cls) and cls.__dataclass_params__.frozen
    assert not hasattr(cls, "__post_init__")


@pytest.mark.parametrize("preset", ["rrs", "clrs", "half-cycle", "rrs-realistic-tuned"])
def test_phases_and_records_equal_those_init_makes(preset):
    res = tw.run(preset, record=False)
    sc = tw.load_preset(preset)
    objects = list(sc.build().schedule.phases) + list(res.phases)
    assert len(res.phases) > 1
    for obj in objects:
        ref = _via_init(obj)
        assert obj == ref and repr(obj) == repr(ref)
        assert dataclasses.asdict(obj) == dataclasses.asdict(ref)
        assert list(vars(obj)) == [f.name for f in dataclasses.fields(type(obj))]  # every field, in order
        assert pickle.loads(pickle.dumps(obj)) == ref
        with pytest.raises(dataclasses.FrozenInstanceError):
            obj.name = "changed"


def test_frozen_record_is_its_fields():
    rec = tw.run("rrs", record=False).phases[0]
    values = {f.name: getattr(rec, f.name) for f in dataclasses.fields(PhaseRecord)}
    values["energy_J"] = 1.5
    made = frozen_record(PhaseRecord, dict(values))
    assert made.energy_J == 1.5 and made != rec and made == PhaseRecord(**values)


def _change(out, plan, i, slot):
    """The change of the optional state ``slot`` over phase i, from the engine's end states; None if absent."""
    k = int(plan.model.slots[slot])
    if k < 0:
        return None
    start = plan.y0[k] if i == 0 else out.y_end[i - 1, k]
    return float(out.y_end[i, k] - start)


@pytest.mark.parametrize("preset", ["rrs", "rrs-realistic-tuned", "clrs", "boom-fixed"])
def test_each_phase_record_holds_the_engines_arrays(preset):
    built = tw.load_preset(preset).build()
    plan = build_plan(built.system, built.schedule, built.initial, built.solver)
    out = get_engine("compiled").run(plan, record=False)
    res = assemble(built.system, built.schedule, plan, out, engine="compiled", metric="accurate", record=False)
    assert len(res.phases) >= 2
    tether = built.system.kind == 1
    for i, (rec, ph) in enumerate(zip(res.phases, built.schedule.phases)):
        y = out.y_end[i]
        expected = {
            "index": i, "name": ph.name, "cycle": ph.cycle, "set": ph.set, "outcome": OUTCOMES[int(out.outcome[i])][0],
            "t_start_s": float(out.t_start[i]), "t_end_s": float(out.t_end[i]),
            "duration_s": float(out.t_end[i]) - float(out.t_start[i]),
            "energy_J": float(out.energy[i]), "energy_thesis_J": float(out.energy_thesis[i]),
            "negative_tension_s": float(out.negative_tension_s[i]), "alpha_max_deg": math.degrees(out.alpha_max[i]),
            "theta_end_deg": math.degrees(y[Y_THETA]), "theta_dot_end_rad_s": float(y[Y_THETA_DOT]),
            "length_end_m": float(y[Y_LENGTH]), "steps": int(out.n_steps[i]), "rhs_evaluations": int(out.n_rhs[i]),
            "tension_min_N": float(out.tension_min[i]) if tether else None,
            "tension_max_N": float(out.tension_max[i]) if tether else None,
            "reel_speed_m_s": float(ph.reel_speed_m_s), "bridle": ph.bridle.describe(),
            "end_condition": ph.end.describe(),
        }
        for field, slot in (("slack_s", S_SLACK_TIME), ("snap_loss_J", S_SNAP_LOSS), ("winch_limit_s", S_LIMIT_TIME),
                            ("line_loss_J", S_LINE_LOSS), ("winch_loss_J", S_WINCH_LOSS)):
            change = _change(out, plan, i, slot)
            expected[field] = 0.0 if change is None else change
        electrical = _change(out, plan, i, S_ELECTRICAL)
        expected["electrical_energy_J"] = float(out.energy[i]) if electrical is None else electrical
        snaps = _change(out, plan, i, S_SNAPS)
        expected["snaps"] = 0 if snaps is None else int(round(snaps))
        demand = float(out.aux_max[i, A_LIMIT_DEMAND]) if out.aux_max is not None else 0.0
        expected["winch_demand_max"] = demand if math.isfinite(demand) else 0.0
        got = dataclasses.asdict(rec)
        for field, value in expected.items():
            assert got[field] == value, (preset, i, field)
    if not res.completed:  # the records stop at the phase that failed
        assert res.failure.phase_index == len(res.phases) - 1
