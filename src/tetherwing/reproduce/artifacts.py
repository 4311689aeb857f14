"""What the measurement scripts share (``scripts/control_robustness.py``, ``scripts/wind_and_control.py``): their
common options, the one-line check of their ranges, the progress log and writing the artifact atomically."""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path


def parser(doc, default_out):
    """The script's options: --seeds, --workers and --out (its artifact); ``doc``'s first line describes it."""
    ap = argparse.ArgumentParser(description=doc.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=200, help="turbulent seeds per row (default 200)")
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--out", type=Path, default=default_out)
    return ap


def out_of_range(script, limits):
    """Print one line naming every option outside its range ({option: (value, low, high)}) and return True, or
    return False where all are within."""
    bad = [f"{opt} in [{lo}, {hi}]" for opt, (value, lo, hi) in limits.items() if not lo <= value <= hi]
    if bad:
        print(f"{script}: {', '.join(bad)}", file=sys.stderr)
    return bool(bad)


def log(message):
    """A progress line on standard error."""
    print(message, file=sys.stderr, flush=True)


def write(out, data, t0):
    """Stamp ``data`` with the seconds since ``t0`` (``time.perf_counter``) and write it to ``out`` as JSON,
    atomically."""
    from ..io import atomic_write_text

    data["elapsed_s"] = round(time.perf_counter() - t0, 1)
    atomic_write_text(Path(out), json.dumps(data, indent=1, allow_nan=False) + "\n")
    print(f"wrote {out} ({data['elapsed_s']:.0f} s)")
