"""The README's speed figures, measured and stored: ``tetherwing bench`` (every case, the cold start included).

    python scripts/bench_pages.py [--repeats N]

Writes ``src/tetherwing/data/bench.json`` (``tetherwing.bench.run_bench``'s figures, the date and the machine);
``python scripts/update_pages.py --only bench`` writes the README's speed table and targets from it, and
tests/test_bench_figures.py runs every compiled case again at its stored tolerance and checks its steps and
right-hand-side evaluations (the wall times are this machine's, on the day; they cannot be re-checked).
"""

from __future__ import annotations

import argparse
import datetime
import json
import os
import platform
import sys
from pathlib import Path

import tetherwing as tw
from tetherwing.bench import run_bench
from tetherwing.io import atomic_write_text

ROOT = Path(__file__).resolve().parents[1]
ARTIFACT = ROOT / "src" / "tetherwing" / "data" / "bench.json"


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=5)
    a = ap.parse_args(argv)
    if not 1 <= a.repeats <= 1000:
        print("bench_pages: --repeats: expected an integer in [1, 1000]", file=sys.stderr)
        return 2
    load = os.getloadavg()[0]
    figures = run_bench(repeats=a.repeats, log=lambda m: print(m, file=sys.stderr, flush=True))
    figures.update(load_average=[round(load, 2), round(os.getloadavg()[0], 2)],  # the machine is shared
                   command=f"python scripts/bench_pages.py --repeats {a.repeats}",
                   date=datetime.date.today().isoformat(), version=tw.__version__,
                   machine=f"{os.cpu_count()} CPUs, {platform.machine()}")
    atomic_write_text(ARTIFACT, json.dumps(figures, indent=1) + "\n")
    print(f"wrote {ARTIFACT}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
