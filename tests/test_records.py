"""Truth: records.frozen_record makes the same object as the class's __init__, for every class built with it.

The schedules' phases and the phase records of a Result are made without their dataclass __init__ (a sweep point
makes 39 of each); the objects must be the ones __init__ gives: equal, same repr and asdict, same field order
(a new field, or a __post_init__ that frozen_record would skip, fails here).
"""

import dataclasses
import pickle

import pytest

import tetherwing as tw
from tetherwing.control.phases import Phase
from tetherwing.records import frozen_record
from tetherwing.results import PhaseRecord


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
