"""The README's figures for the operating range, computed and stored: alpha-tracking against fixed beta, power
curves and annual energy of the RRS (idealised and realistic), and the turbulence table.

    python scripts/wind_and_control.py [--budget N] [--seeds N] [--workers N] [--out FILE] [--only PART ...]

Writes ``src/tetherwing/data/operating_range.json`` (tetherwing.reproduce.operating_range.compute: every
number a run of this code, every optimised speed checked against the other speeds' optima); then
``python scripts/update_pages.py --only operating-range`` writes the README's section from it, and
tests/test_operating_range.py runs a sample of its rows again.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

from tetherwing.io import atomic_write_text
from tetherwing.reproduce.operating_range import PARTS, compute

ROOT = Path(__file__).resolve().parents[1]
ARTIFACT = ROOT / "src" / "tetherwing" / "data" / "operating_range.json"


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--budget", type=int, default=300, help="evaluations per optimisation (default 300)")
    ap.add_argument("--seeds", type=int, default=200, help="turbulent seeds per row (default 200)")
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--out", type=Path, default=ARTIFACT)
    ap.add_argument("--only", nargs="+", choices=PARTS, help="recompute these parts into the stored artifact")
    a = ap.parse_args(argv)
    if not (1 <= a.budget <= 100000 and 1 <= a.seeds <= 100000 and 1 <= a.workers <= 64):
        print("wind_and_control: --budget and --seeds in [1, 100000], --workers in [1, 64]", file=sys.stderr)
        return 2
    t0 = time.perf_counter()
    previous = json.loads(a.out.read_text(encoding="utf-8")) if a.only else None
    data = compute(a.budget, a.seeds, a.workers, log=lambda m: print(m, file=sys.stderr, flush=True),
                   parts=a.only or PARTS, previous=previous)
    data["elapsed_s"] = round(time.perf_counter() - t0, 1)
    atomic_write_text(a.out, json.dumps(data, indent=1, allow_nan=False) + "\n")
    print(f"wrote {a.out} ({data['elapsed_s']:.0f} s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
