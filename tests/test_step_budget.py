"""Bounded time on both engines: the scipy engine's per-phase budget counts every step attempt and bounds wall time.

Truth: the schema's solver.max_steps ("step attempts (accepted or rejected) a phase may take; beyond, it fails
with step_budget, so every run ends in bounded time") and issue 20: with --engine scipy a half-cycle under
tension control with 1e6 N of Coulomb friction took 50 s (100 044 steps) where the compiled engine takes 3 s.
"""

import time

import numpy as np
import pytest

import tetherwing as tw
from tetherwing.engines import scipy_engine

FRICTION = {"reel_out_control": "tension", "tension_setpoint_N": 100.0, "coulomb_friction_N": 1e6,
            "speed_time_constant_s": 0.1, "inertia_kg_m2": 0.1}


def test_every_attempt_is_charged_rejected_ones_too():
    """A stiff problem from a far too large first step: scipy rejects attempts inside one step() call."""
    from scipy.integrate import DOP853
    budget = scipy_engine._Budget(5)
    cls = scipy_engine._solver_class(DOP853, 1, 1, budget)
    solver = cls(lambda t, y: -1e4 * y, 0.0, np.array([1.0]), 10.0, rtol=1e-10, atol=1e-12, first_step=1.0)
    accepted = 0
    with pytest.raises(scipy_engine._OverBudget):
        for _ in range(10):
            solver.step()
            accepted += 1
    assert budget.used == 6 and accepted < 5  # the sixth attempt is refused; rejected ones were among the five


@pytest.mark.slow
def test_a_phase_that_would_run_for_a_minute_on_scipy_is_cut_by_its_budget():
    sc = tw.load_preset("half-cycle").with_updates(FRICTION)
    compiled = tw.run(sc, record=False)
    assert compiled.failure.reason == "step_budget"
    t0 = time.perf_counter()
    res = tw.run(sc, engine="scipy", record=False)
    wall = time.perf_counter() - t0
    assert res.failure.reason == "step_budget" and "wall-time budget" in res.failure.message
    assert wall < 60.0, wall  # was 50-95 s; now the budget plus the phase's bookkeeping (about 15 s idle)


def test_ordinary_phases_never_meet_the_wall_time_budget(monkeypatch):
    """Below WALL_AFTER_ATTEMPTS attempts the clock is not read: an outcome never depends on the machine's speed."""
    monkeypatch.setattr(scipy_engine, "WALL_S_PER_STEP", 0.0)  # a deadline already past
    res = tw.run(tw.load_preset("rrs"), engine="scipy", record=False)
    assert res.completed and res.average_power_W == pytest.approx(717.7, abs=0.05)
