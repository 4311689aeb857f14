"""A result's phases are PhaseRecords: columns of the PhaseRecord fields, records made only where read.

Truth: each field is the engine's per-phase array or the schedule's phase, read one phase at a time here (the
records as they were made before the columns); the records made from the columns are the same, equal to a list
of them, the same through pickle and ``to_dict``; a sweep's row and an optimiser's score read columns and make
no record.
"""

import math
import pickle
from dataclasses import fields

import pytest

import tetherwing as tw
from tetherwing.engines import build_plan, get_engine
from tetherwing.physics.layout import OUTCOMES, SYSTEM_TETHER, Y_LENGTH, Y_THETA, Y_THETA_DOT
from tetherwing.simulation import assemble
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


@pytest.mark.parametrize("preset, updates", [("rrs", {}), ("rrs-realistic-tuned", {}), ("boom-fixed", {}),
                                             ("rrs", {"sets": 1, "wind.speed_m_s": 6.0})])  # the last stalls
def test_each_field_is_the_engines_phase_by_phase(preset, updates):
    built = tw.load_preset(preset).with_updates(updates).build()
    plan = build_plan(built.system, built.schedule, built.initial, built.solver)
    out = get_engine("compiled").run(plan, record=False)
    res = assemble(built.system, built.schedule, plan, out, engine="compiled", metric="accurate", record=False)
    assert res.completed == (not updates)
    tether = built.system.kind == SYSTEM_TETHER
    for i, r in enumerate(res.phases):
        ph, y = built.schedule.phases[i], out.y_end[i]
        assert (r.index, r.name, r.cycle, r.set) == (i, ph.name, ph.cycle, ph.set)
        assert r.bridle == ph.bridle.describe() and r.end_condition == ph.end.describe()
        assert r.beta_deg == (None if ph.bridle.fixed_beta_rad is None else math.degrees(ph.bridle.fixed_beta_rad))
        assert r.reel_speed_m_s == ph.reel_speed_m_s and r.outcome == OUTCOMES[int(out.outcome[i])][0]
        assert (r.t_start_s, r.t_end_s, r.duration_s) == (out.t_start[i], out.t_end[i], out.t_end[i] - out.t_start[i])
        assert (r.energy_J, r.energy_thesis_J) == (out.energy[i], out.energy_thesis[i])
        assert (r.tension_min_N, r.tension_max_N) == ((out.tension_min[i], out.tension_max[i]) if tether else
                                                      (None, None))
        assert r.negative_tension_s == out.negative_tension_s[i] and r.alpha_max_deg == math.degrees(out.alpha_max[i])
        assert (r.theta_end_deg, r.theta_dot_end_rad_s, r.length_end_m) == (math.degrees(y[Y_THETA]), y[Y_THETA_DOT],
                                                                            y[Y_LENGTH])
        assert (r.steps, r.rhs_evaluations) == (out.n_steps[i], out.n_rhs[i])
    assert len(res.phases) == (len(built.schedule.phases) if not updates else
                               1 + next(i for i, c in enumerate(out.outcome) if OUTCOMES[int(c)][0] != "completed"))


def test_a_result_given_a_list_keeps_phase_records():
    res = tw.run("half-cycle", record=False)
    records = list(res.phases)
    again = type(res)(**{**{f.name: getattr(res, f.name) for f in fields(res)}, "phases": records})
    assert isinstance(again.phases, PhaseRecords) and again.phases == records
    assert again.phases.column("energy_J") == [r.energy_J for r in records]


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
