"""Fuzz the scenario schema and the command line: random scenarios and hostile command lines, counted by outcome.

Usage: python scripts/fuzz.py [--n 3000] [--seed 0] [--workers 2] [--keys 4] [--scipy 0.05] [--hostile 300]
                              [--method RK45]

Each scenario is a preset with 1 to ``--keys`` keys set to values drawn from the whole schema:
the edges of each key's accepted range (open edges just inside), values inside it, null where a
key may be null; counts of sets and cycles are drawn in 1..3. Every scenario must be refused with
one InputError line, or run and complete with a finite average power, or fail with a named reason;
anything else (another exception, a non-finite completed power, a run over the time limit) is
counted as a defect and printed with the --set line that reproduces it. A fraction ``--scipy`` of
the valid scenarios with rtol and atol at most 1e-6 is also run with the scipy engine, and a
different verdict is a defect too (unless the scipy run ended on its wall-time budget, which depends on the
machine by design).

``--hostile N`` more cases come from ``scripts/hostile.py``: planted links, folders and FIFOs beside every output
of every writing command, tampered checkpoints under ``--resume``, canary strings in every kind of input, and
option values at and beyond the edges of their ranges, drawn at random and combined; each is judged by the
README's contract (see that module).
Prints counts by outcome, the slowest runs and the defects; exit status 1 if there are defects.
"""

from __future__ import annotations

import argparse
import math
import sys
import time
import traceback
from collections import Counter
from concurrent.futures import ProcessPoolExecutor

import numpy as np

import tetherwing as tw
from tetherwing.physics.layout import OUTCOMES
from tetherwing.scenario.schema import sections_for

REASONS = {reason for _, reason, _ in OUTCOMES.values() if reason}
COUNTS = {"sets", "cycles_per_set", "cycles"}
# the engine stays the default (the scipy cross-checks run the other); solver.method is drawn: both engines have both
SKIP = {"name", "description", "source", "notes", "kind", "table", "lift_column", "drag_column", "engine"}
SLOW_S = 60.0  # a run longer than this is a defect (bounded time)


def draw_value(rng, f):
    if f.key in COUNTS:
        return int(rng.integers(1, 4))
    if f.type == "bool":
        return bool(rng.integers(2))
    if f.type == "choice":
        return str(rng.choice(f.choices))
    if f.nullable and rng.random() < 0.15:
        return None
    if f.type == "floats":  # a list of 1-4 values in range; times increasing more often than not
        n = int(rng.integers(1, 5))
        lo, hi = (f.low if f.low is not None else -1e6), (f.high if f.high is not None else 1e6)
        values = [float(lo + (hi - lo) * rng.random()) for _ in range(n)]
        return sorted(values) if rng.random() < 0.8 else values
    if f.type == "str":
        return str(rng.choice(["", "wind.csv", "x" * int(rng.integers(1, 300))]))
    lo = f.low if f.low is not None else -1e6
    hi = f.high if f.high is not None else 1e6
    lo = float(np.nextafter(lo, np.inf)) if f.open_low else lo
    hi = float(np.nextafter(hi, -np.inf)) if f.open_high else hi
    u = rng.random()
    x = lo if u < 0.15 else hi if u < 0.3 else lo + (hi - lo) * rng.random()
    return int(round(x)) if f.type == "int" else float(x)


def draw_case(rng, max_keys):
    preset = str(rng.choice(tw.preset_names()))
    base = tw.load_preset(preset)
    fields = [(f"{sec}.{f.key}", f) for sec, fs in sections_for(base.system, base.schedule_kind).items()
              for f in fs if f.key not in SKIP]
    picks = rng.choice(len(fields), size=int(rng.integers(1, max_keys + 1)), replace=False)
    updates = {fields[k][0]: draw_value(rng, fields[k][1]) for k in picks}
    for key, f in fields:
        if f.key in COUNTS and key not in updates:
            updates[key] = min(base.get(key), 2)
    return preset, updates


def verdict(result):
    return "completed" if result.completed else result.failure.reason


def run_case(case, with_scipy):
    preset, updates = case
    t0 = time.perf_counter()
    try:
        try:
            scenario = tw.load_preset(preset).with_updates(updates)
        except tw.InputError as exc:
            bad = "\n" in str(exc) or not str(exc)
            return case, "invalid", time.perf_counter() - t0, "multi-line error" if bad else "", False
        result = tw.run(scenario, record=False)
        wall = time.perf_counter() - t0
        outcome = verdict(result)
        defect = ""
        checked = False
        if result.completed and not (result.average_power_W is not None and math.isfinite(result.average_power_W)):
            defect = f"completed with average power {result.average_power_W!r}"
        elif not result.completed and result.failure.reason not in REASONS:
            defect = f"unknown reason {result.failure.reason!r}"
        elif wall > SLOW_S:
            defect = f"took {wall:.0f} s"
        elif with_scipy and max(scenario.get("rtol"), scenario.get("atol")) <= 1e-6:
            # the engines agree on verdicts to their tolerance; at looser tolerances their errors differ by design
            other = tw.run(scenario, engine="scipy", record=False)
            on_the_clock = other.failure is not None and "wall-time budget" in other.failure.message
            checked = not on_the_clock
            if verdict(other) != outcome and not on_the_clock:
                defect = f"scipy engine: {verdict(other)}"
        return case, outcome, wall, defect, checked
    except Exception:  # the point of fuzzing: any other exception is a defect, reported with its traceback
        return case, "exception", time.perf_counter() - t0, traceback.format_exc().strip().splitlines()[-1], False


def set_line(case):
    preset, updates = case
    sets = " ".join(f"--set {k}={'null' if v is None else v!r}" for k, v in updates.items())
    return f"tetherwing run {preset} {sets}"


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=int, default=3000, help="scenarios (default 3000)")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--keys", type=int, default=4, help="most keys changed per scenario (default 4)")
    parser.add_argument("--scipy", type=float, default=0.05, help="fraction also run with the scipy engine")
    parser.add_argument("--hostile", type=int, default=300, help="hostile command lines (default 300)")
    parser.add_argument("--method", default=None, help="solver.method of every scenario that does not draw one "
                        "(default: the preset's)")
    args = parser.parse_args(argv)
    rng = np.random.default_rng(args.seed)
    cases = [draw_case(rng, args.keys) for _ in range(args.n)]
    if args.method is not None:
        cases = [(preset, {"solver.method": args.method, **updates}) for preset, updates in cases]
    scipy_too = list(rng.random(args.n) < args.scipy)
    t0 = time.perf_counter()
    with ProcessPoolExecutor(args.workers) as pool:
        rows = list(pool.map(run_case, cases, scipy_too, chunksize=8))
    counts = Counter(row[1] for row in rows)
    print(f"{args.n} scenarios (seed {args.seed}, up to {args.keys} keys each) in {time.perf_counter() - t0:.0f} s:")
    for outcome, n in counts.most_common():
        print(f"  {outcome:<16} {n:>6}")
    print(f"  scipy cross-checks: {sum(row[4] for row in rows)}")
    walls = sorted(rows, key=lambda r: -r[2])[:3]
    for case, outcome, wall, _, _ in walls:
        print(f"slowest: {wall:.2f} s ({outcome}): {set_line(case)}")
    defects = [r for r in rows if r[3] or r[1] == "exception"]
    for case, outcome, _, what, _ in defects:
        print(f"DEFECT ({outcome}: {what}): {set_line(case)}")
    hostile_defects = run_hostile(args) if args.hostile else []
    print(f"defects: {len(defects) + len(hostile_defects)}")
    return 1 if defects or hostile_defects else 0


def run_hostile(args):
    """The hostile command lines (scripts/hostile.py): counts by class and outcome; returns the defects."""
    import hostile

    rng = np.random.default_rng([args.seed, 1])
    cases = [hostile.draw(rng) for _ in range(args.hostile)]
    t0 = time.perf_counter()
    with ProcessPoolExecutor(args.workers) as pool:
        rows = list(pool.map(hostile.run, cases, chunksize=4))
    print(f"{args.hostile} hostile command lines (seed {args.seed}) in {time.perf_counter() - t0:.0f} s:")
    counts = Counter((row[0]["class"], row[1]) for row in rows)
    for (klass, outcome), n in sorted(counts.items()):
        print(f"  {klass:<20} {outcome:<14} {n:>6}")
    for case, outcome, wall, _ in sorted(rows, key=lambda r: -r[2])[:3]:
        print(f"slowest: {wall:.2f} s ({outcome}): {hostile.line(case)}")
    defects = [r for r in rows if r[3]]
    for case, outcome, _, what in defects:
        print(f"DEFECT ({outcome}: {what}): {hostile.line(case)}")
    return defects


if __name__ == "__main__":
    sys.exit(main())
