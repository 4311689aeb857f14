"""The README's speed table is what ``scripts/bench_pages.py`` measured, and its counts are today's code's.

The wall times are the machine's on the day (they cannot be re-checked); the steps and right-hand-side
evaluations of each compiled case at its stored tolerance are deterministic, and are checked here.
"""

import pytest

from tetherwing.bench import CASES, LADDER, _measure
from tetherwing.engines.methods import METHODS
from tetherwing.reproduce.pages import artifact
from tetherwing.scenario import load_preset

BENCH = artifact("bench.json")
COMPILED = [t for t in BENCH["timings"] if t["engine"] == "compiled"]


def test_every_case_has_both_engines_at_a_ladder_tolerance():
    # the compiled engine with each pair, the scipy reference with DOP853 (a case whose pair meets the accuracy at no
    # tolerance of the ladder has no row for it)
    expected = [(c, e, m) for c, _ in CASES for e, m in [("compiled", m) for m in METHODS] + [("scipy", "DOP853")]]
    got = [(t["case"], t["engine"], t.get("method", "DOP853")) for t in BENCH["timings"]]
    assert got == [k for k in expected if k in got] and all((c, "compiled", "DOP853") in got for c, _ in CASES)
    assert all(t["rtol"] in LADDER and t["error"] <= BENCH["accuracy"] for t in BENCH["timings"])
    assert all(t["wall_min_s"] <= t["wall_s"] <= t["wall_max_s"] for t in BENCH["timings"])


@pytest.mark.parametrize("t", COMPILED, ids=[f"{t['case']}-{t.get('method', 'DOP853')}" for t in COMPILED])
def test_a_compiled_case_takes_the_stored_steps(t):
    built = load_preset(t["case"]).with_updates(dict(CASES)[t["case"]]).build()
    out, _, _ = _measure(built, "compiled", t["rtol"], 1, 0.0, t.get("method", "DOP853"))
    assert (int(out.n_steps.sum()), int(out.n_rhs.sum())) == (t["steps"], t["rhs_evaluations"])


def test_the_stored_tension_maxima_are_todays():
    """The tension-maximum errors are deterministic (compiled runs against the compiled tight reference): rrs's and
    rrs-realistic-tuned's, computed again, are the stored ones; every preset with a tension has one."""
    from tetherwing.bench import tension_maximum_errors
    stored = BENCH["tension_max"]
    assert {k for k, v in stored.items() if v is not None} >= {"rrs", "rrs-realistic-tuned", "clrs"}
    again = tension_maximum_errors(lambda m: None, ("rrs", "rrs-realistic-tuned"))
    assert again == {k: stored[k] for k in again}
    # the error falls with the tolerance and not with five times the samples a step: the trajectory's, not the search's
    for v in (v for v in stored.values() if v is not None and v["error"] > 1e-10):
        assert v["error_rtol_tenth"] < v["error"] and v["error_more_samples"] >= 0.5 * v["error"]


def test_the_python_per_point_is_a_measured_time():
    sweep = BENCH["sweep"]
    assert 0.0 < sweep["python_per_point_s"] < sweep["simulation_per_point_s"] * 10
    # a sweep point runs at the preset's tolerance, tighter than the table's matched one: its run takes longer
    assert sweep["simulation_per_point_s"] > 0.5 * BENCH["timings"][0]["wall_s"]
