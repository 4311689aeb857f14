"""The alpha-tracking controller behind an actuator and in turbulence, computed and stored (docs/control.md).

    python scripts/control_robustness.py [--seeds N] [--workers N] [--out FILE]

Writes ``src/tetherwing/data/control_robustness.json`` (tetherwing.reproduce.control_robustness.compute);
then ``python scripts/update_pages.py --only control-robustness`` writes the pages' tables from it, and
tests/test_control_robustness.py runs a sample of its rows again.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from datetime import date
from pathlib import Path

from tetherwing.io import atomic_write_text
from tetherwing.reproduce.control_robustness import compute

ROOT = Path(__file__).resolve().parents[1]
ARTIFACT = ROOT / "src" / "tetherwing" / "data" / "control_robustness.json"


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=200, help="turbulent seeds per row (default 200)")
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--out", type=Path, default=ARTIFACT)
    a = ap.parse_args(argv)
    if not (1 <= a.seeds <= 100000 and 1 <= a.workers <= 64):
        print("control_robustness: --seeds in [1, 100000], --workers in [1, 64]", file=sys.stderr)
        return 2
    t0 = time.perf_counter()
    data = compute(a.seeds, a.workers, log=lambda m: print(m, file=sys.stderr, flush=True))
    data["command"] = f"python scripts/control_robustness.py --seeds {a.seeds} --workers {a.workers}"
    data["date"] = date.today().isoformat()
    data["elapsed_s"] = round(time.perf_counter() - t0, 1)
    atomic_write_text(a.out, json.dumps(data, indent=1, allow_nan=False) + "\n")
    print(f"wrote {a.out} ({data['elapsed_s']:.0f} s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
