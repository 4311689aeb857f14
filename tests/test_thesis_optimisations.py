"""The README's documented optimisation runs are what today's code gives at their stored optima.

``scripts/optimize_thesis_systems.py`` stores each optimum in ``tetherwing/data/thesis_optimisations.json``;
the table is rendered from it (tests/test_pages.py). Each optimum is run again here: its power, its Loyd
ratio, its constraints, and the run at the thesis's parameters.
"""

import pytest

import tetherwing as tw
from tetherwing.optimize.evaluation import rounded_updates
from tetherwing.optimize.quantities import QUANTITIES, parse_constraint
from tetherwing.reproduce.pages import artifact

CASES = artifact("thesis_optimisations.json")["cases"]


@pytest.mark.parametrize("rec", CASES, ids=[r["case"] for r in CASES])
def test_each_optimum_runs_to_its_stored_power(rec):
    base = tw.load_preset(rec["preset"]).with_updates(rec["fixed"])
    at = tw.run(base, record=False)
    if rec["at_thesis_W"] is None:  # the published CLRS stalls
        assert not at.completed
    else:
        assert at.average_power_W == pytest.approx(rec["at_thesis_W"], rel=1e-9)
    keys = list(rec["parameters"])
    sc = base.with_updates(rounded_updates(base, keys, [rec["parameters"][k] for k in keys]))  # as optimize does
    res = tw.run(sc, record=False)
    assert rec["feasible"] and res.completed
    assert res.average_power_W == pytest.approx(rec["optimum_W"], rel=1e-9)
    assert res.loyd_ratio() == pytest.approx(rec["loyd_ratio"], rel=1e-9)
    for text in rec["constraints"]:
        c = parse_constraint(text)
        assert c.margin(QUANTITIES[c.name][1](res, sc)) >= 0, text
    for key, value in rec["parameters"].items():
        lo, hi = rec["bounds"][key.split(".")[-1]]
        assert lo <= value <= hi
