"""The README's accuracy table is what ``scripts/accuracy_sample.py`` measured, and its cases are today's code's.

Every tenth stored case is run again with the compiled engine at the default tolerance: its set powers are
the stored ones, so the errors against the stored reference (scipy at 1e-13) are those the table summarises.
"""

import pytest

import tetherwing as tw
from tetherwing.reproduce.pages import artifact

DATA = artifact("accuracy_sample.json")
SAMPLE = [c for c in DATA["cases"] if c["errors"] is not None][::10]


def test_the_artifact_holds_every_case():
    assert len(DATA["cases"]) == 2 * DATA["n"]
    assert SAMPLE


@pytest.mark.parametrize("case", SAMPLE, ids=[f"{c['kind']}-{i}" for i, c in enumerate(SAMPLE)])
def test_a_stored_case_gives_its_powers(case):
    sc = tw.load_preset(case["kind"]).with_updates({**case["updates"], **DATA["tolerance"]})
    res = tw.run(sc, engine="compiled", record=False)
    got = [s.average_power_accurate_W for s in res.segments if s.completed]
    assert got == pytest.approx(case["compiled_W"], rel=1e-12)
    err = max(abs(a / b - 1.0) for a, b in zip(got, case["reference_W"]))
    assert err == pytest.approx(case["errors"]["compiled"], rel=1e-3, abs=1e-15)
