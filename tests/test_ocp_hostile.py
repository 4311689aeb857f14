"""The hostile command-line table (tests/test_hostile_cli_table.py) for the commands of the ocp extra, with CasADi.

Truth: as that file: a value that can never be valid (empty text, NaN, infinities, a 400-digit integer,
undecodable bytes, 100 000 characters) is refused with exit 2 and one line, never a traceback or the value
echoed; here the refusal must come from the option's own check (with CasADi installed), before any solve.
"""

import pytest

from conftest import require_ocp
from test_hostile_cli_table import FAST, _id, defect, run_case, stubs, sweep_file  # noqa: F401 (fixtures)

OCP_OPTIONS = {"--method", "--intervals", "--starts", "--reel-speed-max", "--reel-accel-max", "--length-min",
               "--length-max", "--tension-min", "--beta-rate-max-deg-s", "--alpha-max-deg"}
CASES = [c for c in FAST if c[0] == "optimal-control" or (c[0] == "power-curve" and c[1] in OCP_OPTIONS)]


@pytest.mark.parametrize("case", CASES, ids=[_id(c) for c in CASES])
def test_values_never_valid_are_refused(case, sweep_file, stubs, tmp_path, monkeypatch):  # noqa: F811
    require_ocp()
    monkeypatch.chdir(tmp_path)
    code, out, err = run_case(case, sweep_file, seconds=120)
    assert not defect(case, code, out, err), (defect(case, code, out, err), code, err)
    assert "CasADi" not in err[0], err  # refused by the option's own check
