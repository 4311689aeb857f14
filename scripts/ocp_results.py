"""The optimal-control results the README and docs/optimal-control.md quote: solve each case, write the artifact.

Usage: python scripts/ocp_results.py [--only KEY ...] [--out PATH]

Each case is one ``tetherwing optimal-control`` run (its command is stored with it): the sized realistic systems
with their winch's limits, T >= 0, the actuator's rate and the electrical objective, and the thesis's RRS with
|l'| <= 12 m/s and 50 <= l <= 400 m, with the tension free and with T >= 0 and |l''| <= 10 m/s^2. The artifact
(``src/tetherwing/data/ocp_results.json``, written atomically after every case, so that ``--only`` recomputes
some and keeps the others) holds per case the solution's JSON (``ocp.solution.to_data``) without its scenario
text and the unfolded copies (the full period, its intervals and strokes follow from the half period by the
mirror symmetry): every setting and bound, the starts, the placing, and the trajectory and interval controls
from which a replay is built. ``tetherwing.reproduce.pages`` writes the pages' tables from it (without CasADi);
``tests/test_ocp_results.py`` re-evaluates each stored trajectory's power with the simulator's right-hand side.
Needs the ocp extra; takes some ten minutes on one core.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import tetherwing as tw
from tetherwing.io import atomic_write_text

ROOT = Path(__file__).resolve().parents[1]
ARTIFACT = ROOT / "src" / "tetherwing" / "data" / "ocp_results.json"
FORMAT = "tetherwing-ocp-results/1"
IDEAL = ["--reel-speed-max", "12", "--length-min", "50", "--length-max", "400"]

# key, preset, the command's options (as optimal-control reads them), what the case is
CASES = (
    ("rrs-realistic-tuned", "rrs-realistic-tuned", [], "the sized RRS at 150 m: its winch's limits, T >= 0, the "
     "actuator's rate, electrical; tether lengths as its schedule flies them"),
    ("rrs-realistic-tuned-lengths", "rrs-realistic-tuned", ["--length-min", "75", "--length-max", "300"],
     "the same with the tether between half and twice its design length (the tuning's range)"),
    ("rrs-realistic", "rrs-realistic", [], "the sized RRS at 200 m with the thesis's schedule"),
    ("clrs-tuned-realistic-tuned", "clrs-tuned-realistic-tuned", [], "the sized CLRS at 150 m"),
    ("rrs-free", "rrs", IDEAL + ["--tension-min", "free"], "the thesis's RRS, the tension free"),
    ("rrs-slack", "rrs", IDEAL + ["--reel-accel-max", "10"], "the thesis's RRS, T >= 0 and |l''| <= 10 m/s^2"),
)
DROPPED = ("full_period", "full_period_intervals", "strokes")


def settings_of(options):
    """``OcpSettings`` of optimal-control's options, read by the command's own parser."""
    from tetherwing.cli.main import build_parser
    from tetherwing.cli.optimal_control import settings_of as from_args

    args = build_parser().parse_args(["optimal-control", "PRESET", *options])
    return from_args(args)


def solve(key, preset, options, what):
    from tetherwing.ocp.solution import to_data
    from tetherwing.ocp.solve import solve_periodic

    t0 = time.perf_counter()
    result = solve_periodic(tw.load_preset(preset), settings_of(options),
                            progress=lambda r: print(f"  {key}: {r.label}: {r.verdict}, {r.average_power_W} W, "
                                                     f"{r.seconds:.1f} s", flush=True))
    data = to_data(result)
    for k in DROPPED:
        data.pop(k, None)
    data["scenario"] = {"name": preset, "system": data["scenario"]["system"]}
    data["case"] = {"key": key, "preset": preset, "options": options, "what": what,
                    "command": " ".join(["tetherwing optimal-control", preset, *options]),
                    "seconds": time.perf_counter() - t0}
    return data


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--only", nargs="*", help="the cases to recompute (default: all)")
    ap.add_argument("--out", type=Path, default=ARTIFACT)
    args = ap.parse_args(argv)
    keys = [c[0] for c in CASES]
    unknown = [k for k in (args.only or []) if k not in keys]
    if unknown:
        print(f"unknown cases: {', '.join(unknown)} (known: {', '.join(keys)})", file=sys.stderr)
        return 2
    doc = {"format": FORMAT, "cases": {}}
    if args.out.exists():
        old = json.loads(args.out.read_text(encoding="utf-8"))
        if old.get("format") == FORMAT:
            doc = old
    doc["command"] = "python scripts/ocp_results.py"
    doc["tetherwing_version"] = tw.__version__
    for key, preset, options, what in CASES:
        if args.only and key not in args.only:
            continue
        print(f"{key}: tetherwing optimal-control {preset} {' '.join(options)}", flush=True)
        data = solve(key, preset, options, what)
        doc["cases"][key] = data
        doc["cases"] = {k: doc["cases"][k] for k in keys if k in doc["cases"]}  # the cases' own order
        atomic_write_text(args.out, json.dumps(doc, allow_nan=False, separators=(",", ":")) + "\n")
        p = data["average_power_W"]
        print(f"{key}: {data['verdict']}, {p if p is None else round(p, 4)} W, "
              f"{data['case']['seconds']:.0f} s", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
