"""What the README says of the reproduction report, measured: its items and how long it takes.

    python scripts/reproduce_facts.py

Runs ``tetherwing reproduce --quick`` and ``tetherwing reproduce`` into temporary folders (the engine compiled
beforehand by a first run) and writes ``src/tetherwing/data/reproduce_report.json``: the items of each, in
order, and the wall time of each on this machine. ``python scripts/update_pages.py --only reproduce-report``
writes the README's paragraph from it and the headline table from the presets; tests/test_reproduce.py checks
that the quick report's items are the ones stored.
"""

from __future__ import annotations

import datetime
import json
import os
import platform
import sys
import tempfile
from pathlib import Path

import tetherwing as tw
from tetherwing.io import atomic_write_text
from tetherwing.reproduce import reproduce

ROOT = Path(__file__).resolve().parents[1]
ARTIFACT = ROOT / "src" / "tetherwing" / "data" / "reproduce_report.json"


def main():
    tw.run("rrs", record=False)  # the engine compiled before any clock starts
    out = {"command": "python scripts/reproduce_facts.py", "date": datetime.date.today().isoformat(),
           "version": tw.__version__, "machine": f"{os.cpu_count()} CPUs, {platform.machine()}"}
    for key, quick in (("quick", True), ("full", False)):
        load = os.getloadavg()[0]
        with tempfile.TemporaryDirectory(prefix="tetherwing-report-") as tmp:
            items, _, elapsed = reproduce(Path(tmp) / "report", quick=quick, log=lambda *a: None)
        # the machine is shared: its load (1-minute average, before and after) says what the time means
        out[key] = {"items": [it.id for it in items], "elapsed_s": round(elapsed, 1),
                    "load_average": [round(load, 2), round(os.getloadavg()[0], 2)]}
        print(f"{key}: {len(items)} items in {elapsed:.1f} s", file=sys.stderr)
    atomic_write_text(ARTIFACT, json.dumps(out, indent=1) + "\n")
    print(f"wrote {ARTIFACT}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
