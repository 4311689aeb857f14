"""The open model's contracts: one right-hand side, laws and engines by registry, named slots, one rule each.

Truth: the contracts of docs/architecture.md: every registered bridle law is dispatched by the
compiled ``bridle_command``; a user's Engine subclass runs wherever a name does; the scipy
engine's Python entry point and the compiled one are the same function (bit for bit); the
plan names every slot it sizes; the torque-max table depends only on what it is computed from.
"""

import math

import numpy as np
import pytest

import tetherwing as tw
from tetherwing.control import BRIDLE_LAWS, TorqueMaxBridle
from tetherwing.control import bridle as bridle_module
from tetherwing.engines import CompiledEngine, Engine, build_plan
from tetherwing.physics import bridle_command, rhs_at, rhs_tuples
from tetherwing.physics.laws import LAW_FUNCTIONS
from tetherwing.physics.layout import AUX_NAMES, N_AUX, N_STATE, STATE_NAMES, Y_THETA, Y_THETA_DOT
from tetherwing.scenario.schema import resolved


def plan_of(name, **updates):
    built = tw.load_preset(name).with_updates(updates).build()
    return build_plan(built.system, built.schedule, built.initial, built.solver), built


def test_every_registered_bridle_law_is_dispatched():
    """Each law of the registry has its code in the compiled dispatch, and the dispatch calls it."""
    assert {law.code for law in BRIDLE_LAWS.values()} == set(LAW_FUNCTIONS)
    plan, _ = plan_of("boom-variable", cycles=1)
    rng = np.random.default_rng(3)
    for i in range(plan.n_phases):
        phase = plan.phase(i)
        for _ in range(20):
            y = np.array([rng.uniform(-1.5, 1.5), rng.uniform(-0.1, 0.1), 100.0, 0.0])
            direct = LAW_FUNCTIONS[phase.law].py_func(0.0, y, plan.model, phase)
            assert bridle_command(0.0, y, plan.model, phase) == pytest.approx(direct, abs=1e-12)


def test_a_users_engine_class_runs_where_a_name_does():
    class Counting(Engine):
        name = "counting"
        runs = 0

        def run(self, plan, record=True):
            Counting.runs += 1
            return CompiledEngine().run(plan, record)

    sc = tw.load_preset("half-cycle")
    ref = tw.run(sc, record=False)
    built = sc.build()
    res = tw.simulate(built.system, built.schedule, built.initial, engine=Counting, solver=built.solver,
                      record=False)
    assert Counting.runs == 1 and res.engine == "counting"
    assert res.average_power_W == ref.average_power_W
    res2 = tw.simulate(built.system, built.schedule, built.initial, engine=Counting(), solver=built.solver,
                       record=False)
    assert Counting.runs == 2 and res2.average_power_W == ref.average_power_W
    with pytest.raises(tw.InputError, match="engine: unknown engine"):
        tw.simulate(built.system, built.schedule, built.initial, engine="warp", record=False)


@pytest.mark.parametrize("name", ["rrs", "boom-variable"])
def test_the_scipy_entry_point_is_the_compiled_right_hand_side(name):
    """rhs_tuples (what the scipy engine calls) and rhs_at (the compiled engine) agree to the bit."""
    plan, _ = plan_of(name)
    rng = np.random.default_rng(11)
    for i in range(min(plan.n_phases, 6)):
        phase = plan.phase(i)
        for piece in (-1, 40):
            y = np.array([rng.uniform(-1.2, 1.2), rng.uniform(-0.3, 0.3), rng.uniform(100, 300), 5.0])
            a, b = np.empty(plan.n_state), np.empty(plan.n_state)
            aux_a, aux_b = np.empty(plan.n_aux), np.empty(plan.n_aux)
            rhs_at(1.5, y, plan.model, phase, piece, a, aux_a)
            rhs_tuples(1.5, y, tuple(plan.model), tuple(phase), piece, b, aux_b)
            assert np.array_equal(a, b) and np.array_equal(aux_a, aux_b)
            assert a[Y_THETA] == y[Y_THETA_DOT]


def test_the_plan_names_every_slot_it_sizes():
    plan, _ = plan_of("rrs", sets=1)
    assert plan.state_names == STATE_NAMES and plan.n_state == N_STATE == plan.y0.size
    assert plan.aux_names == AUX_NAMES and plan.n_aux == N_AUX
    res = tw.run(tw.load_preset("rrs").with_updates({"sets": 1}))
    for name in ("theta_rad", "theta_dot_rad_s", "length_m", "energy_J", "tension_N", "apparent_wind_m_s",
                 "power_W"):
        assert name in res.timeseries
    assert res.timeseries["theta_rad"].shape == res.timeseries["t_s"].shape


def test_torque_max_table_depends_only_on_what_it_is_computed_from():
    """k_gen, the inertia and the boom mass do not enter the quasi-static optimum: one table serves them all."""
    base = tw.load_preset("boom-variable")
    a = base.build().system
    b = base.with_updates({"generator_constant_N_m_s": 1234.0, "boom.mass_kg": 3.0}).build().system
    c = base.with_updates({"wind.speed_m_s": 9.0}).build().system
    law = TorqueMaxBridle(+1)
    assert law.table(a) is law.table(b)
    assert law.table(a) is not law.table(c)
    # bounded: filling the cache past its size drops the least recently used table
    for k in range(bridle_module.TABLE_CACHE_SIZE + 3):
        law.table(base.with_updates({"wind.speed_m_s": 5.0 + 0.01 * k}).build().system)
    assert len(bridle_module._TABLE_CACHE) == bridle_module.TABLE_CACHE_SIZE


def test_derived_defaults_come_from_one_rule():
    sc = tw.load_preset("rrs").with_updates({"beta3_deg": None, "beta4_deg": None, "reel_speed3_m_s": None,
                                             "theta_switch2_deg": None, "retraction_length_m": None})
    d = resolved(sc.data)["schedule"]
    assert (d["beta3_deg"], d["beta4_deg"], d["reel_speed3_m_s"], d["theta_switch2_deg"]) == (-65.0, -96.0, -12.0,
                                                                                              45.0)
    assert d["retraction_length_m"] == sc.data["tether"]["initial_length_m"]
    assert sc.data["schedule"]["beta3_deg"] is None  # the scenario keeps its nulls; only the build resolves them
    phases = sc.build().schedule.phases
    assert phases[2].bridle.beta_rad == math.radians(-65.0) and phases[2].end.value == math.radians(45.0)
    boom = tw.load_preset("boom-fixed")
    assert resolved(boom.data)["start"]["theta_deg"] == -boom.data["schedule"]["theta_end_deg"]
