"""The README's figures for the operating range, computed and stored: alpha-tracking against fixed beta, power
curves and annual energy of the RRS (idealised and realistic), and the turbulence table.

    python scripts/wind_and_control.py [--budget N] [--seeds N] [--workers N] [--out FILE] [--only PART ...]

Writes ``src/tetherwing/data/operating_range.json`` (tetherwing.reproduce.operating_range.compute: every
number a run of this code, every optimised speed checked against the other speeds' optima); then
``python scripts/update_pages.py --only operating-range`` writes the README's section from it, and
tests/test_operating_range.py runs a sample of its rows again.
"""

from __future__ import annotations

import json
import sys
import time
from pathlib import Path

from tetherwing.reproduce import artifacts
from tetherwing.reproduce.operating_range import PARTS, compute

ROOT = Path(__file__).resolve().parents[1]
ARTIFACT = ROOT / "src" / "tetherwing" / "data" / "operating_range.json"


def main(argv=None):
    ap = artifacts.parser(__doc__, ARTIFACT)
    ap.add_argument("--budget", type=int, default=300, help="evaluations per optimisation (default 300)")
    ap.add_argument("--only", nargs="+", choices=PARTS, help="recompute these parts into the stored artifact")
    a = ap.parse_args(argv)
    if artifacts.out_of_range("wind_and_control", {"--budget": (a.budget, 1, 100000), "--seeds": (a.seeds, 1, 100000),
                                                   "--workers": (a.workers, 1, 64)}):
        return 2
    t0 = time.perf_counter()
    previous = json.loads(a.out.read_text(encoding="utf-8")) if a.only else None
    data = compute(a.budget, a.seeds, a.workers, log=artifacts.log, parts=a.only or PARTS, previous=previous)
    artifacts.write(a.out, data, t0)
    return 0


if __name__ == "__main__":
    sys.exit(main())
