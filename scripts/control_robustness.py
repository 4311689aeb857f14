"""The alpha-tracking controller behind an actuator and in turbulence, computed and stored (docs/control.md).

    python scripts/control_robustness.py [--seeds N] [--workers N] [--out FILE]

Writes ``src/tetherwing/data/control_robustness.json`` (tetherwing.reproduce.control_robustness.compute);
then ``python scripts/update_pages.py --only control-robustness`` writes the pages' tables from it, and
tests/test_control_robustness.py runs a sample of its rows again.
"""

from __future__ import annotations

import sys
import time
from datetime import date
from pathlib import Path

from tetherwing.reproduce import artifacts
from tetherwing.reproduce.control_robustness import compute

ROOT = Path(__file__).resolve().parents[1]
ARTIFACT = ROOT / "src" / "tetherwing" / "data" / "control_robustness.json"


def main(argv=None):
    a = artifacts.parser(__doc__, ARTIFACT).parse_args(argv)
    if artifacts.out_of_range("control_robustness", {"--seeds": (a.seeds, 1, 100000), "--workers": (a.workers, 1, 64)}):
        return 2
    t0 = time.perf_counter()
    data = compute(a.seeds, a.workers, log=artifacts.log)
    data["command"] = f"python scripts/control_robustness.py --seeds {a.seeds} --workers {a.workers}"
    data["date"] = date.today().isoformat()
    artifacts.write(a.out, data, t0)
    return 0


if __name__ == "__main__":
    sys.exit(main())
