"""Planted links and special files beside the outputs of the optimal-control commands (the ocp extra).

Truth: the developers' guide, as tests/test_planted_links.py (whose helpers this reuses): for every file and
folder ``optimal-control`` and ``power-curve --method ocp`` write, a link to a canary, a file of the wrong kind
and a FIFO are planted in turn; the command exits 2 with one line naming the planted path before any solve or
simulation (the engines fail the test), and the canary is intact. Here, not in that file, because these
commands need CasADi, which .ci/run installs only for the tests/test_ocp_*.py step.
"""

import pytest

from conftest import require_ocp
from test_planted_links import PLANTS, _check, no_work, sweep_file  # noqa: F401 (fixtures)

OC = ["optimal-control", "rrs", "--reel-speed-max", "12", "--length-min", "50", "--length-max", "400",
      "--tension-min", "free", "--intervals", "10", "--starts", "1", "--quiet"]
CURVE = ["power-curve", "rrs", "--method", "ocp", "--wind", "10:10:1", "--reel-speed-max", "12", "--length-min",
         "50", "--length-max", "400", "--tension-min", "free", "--intervals", "10", "--starts", "1", "--quiet"]
FIGS = [f"figs/optimal_control_{n}.png" for n in ("theta", "beta", "alpha", "reel_speed", "tension", "power")]

TABLE = [
    ("optimal-control-out", OC + ["--out", "o.json"], [("o.json", "stream")]),
    ("optimal-control-replay", OC + ["--replay", "r.yaml"], [("r.yaml", "file")]),
    ("optimal-control-plots", OC + ["--plots", "figs"], [("figs", "dir"), (FIGS[0], "file"), (FIGS[-1], "file")]),
    ("power-curve-ocp", CURVE + ["--out", "c.csv"],
     [("c.csv", "file"), ("c.csv.lock", "file"), ("c.points.jsonl", "file"), ("c.awesio.yaml", "file"),
      ("c.png", "file"), ("c.solutions", "dir"), ("c.solutions/10ms.json", "file")]),
]
CASES = [(name, args, path, kind, plant) for name, args, paths in TABLE for path, kind in paths for plant in PLANTS
         if not (plant == "fifo" and kind in ("dir", "stream"))]
IDS = [f"{c[0]}:{c[2]}:{c[4]}" for c in CASES]


@pytest.fixture(autouse=True)
def _ocp():
    require_ocp()


@pytest.mark.parametrize("case", CASES, ids=IDS)
def test_refused_before_the_work(case, tmp_path, monkeypatch, sweep_file, no_work):  # noqa: F811
    _check(case, tmp_path, monkeypatch, sweep_file)


WRITER_CASES = [c for c in CASES if c[0] != "power-curve-ocp" or c[2] in ("c.solutions", "c.solutions/10ms.json")]


@pytest.mark.slow
@pytest.mark.parametrize("case", WRITER_CASES, ids=[f"{c[0]}:{c[2]}:{c[4]}" for c in WRITER_CASES])
def test_the_writer_refuses_when_the_checks_are_skipped(case, tmp_path, monkeypatch, sweep_file):  # noqa: F811
    """A link planted while the solve ran (the pre-work checks switched off) is refused by the writer."""
    from tetherwing.io import outputs
    monkeypatch.setattr(outputs, "check_side_file", lambda *a, **k: None)
    monkeypatch.setattr(outputs, "check_side_dir", lambda *a, **k: None)
    _check(case, tmp_path, monkeypatch, sweep_file)
