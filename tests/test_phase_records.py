"""A result's phases are PhaseRecords: columns of the PhaseRecord fields, records made only where read.

Truth: the records made from the columns are the records (every field), equal to a list of them, the same
through pickle and ``to_dict``; a sweep's row and an optimiser's score read columns and make no record.
"""

import pickle
from dataclasses import fields

import pytest

import tetherwing as tw
from tetherwing.optimize.evaluation import score_problem
from tetherwing.results import PHASE_FIELDS, PhaseRecord, PhaseRecords
from tetherwing.sweep.rows import result_row


@pytest.mark.parametrize("preset", ["rrs", "rrs-realistic-tuned", "boom-fixed"])
def test_the_records_are_the_columns(preset):
    res = tw.run(preset, record=False)
    table = res.phases
    assert isinstance(table, PhaseRecords) and len(table) == len(res.to_dict()["phases"])
    records = list(table)
    assert all(type(r) is PhaseRecord for r in records)
    for f in fields(PhaseRecord):
        assert [getattr(r, f.name) for r in records] == table.column(f.name), f.name
    assert table == records and PhaseRecords.of(records) == table
    assert pickle.loads(pickle.dumps(table)) == table
    assert table[-1] == records[-1] and table[1:3] == records[1:3]


def test_a_row_and_a_score_make_no_record():
    res = tw.run("rrs", record=False)
    row = result_row(res)
    assert res.phases._records is None
    assert row["phase_energies_J"] == res.phases.column("energy_J")
    assert row["slack_s"] == 0.0 and row["snaps"] == 0
    base = tw.load_preset("rrs")
    rec, = score_problem((base.data, None, ["schedule.beta1_deg"], "average_power_W", "max", [], None), [[65.0]])
    assert rec["objective"] == res.average_power("accurate")


def test_a_table_needs_every_field_in_order():
    with pytest.raises(ValueError, match="every PhaseRecord field"):
        PhaseRecords({name: [] for name in reversed(PHASE_FIELDS)})
    assert len(PhaseRecords({name: [] for name in PHASE_FIELDS})) == 0
