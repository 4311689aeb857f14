"""Issue 22's fixed power-curve command timed on this tree and on an earlier one, in turn, and stored.

    python scripts/bench_power_curve.py --before SRC [--runs N]

SRC is the ``src`` directory of the earlier version (a git worktree: ``git worktree add /tmp/before 5257eda``,
then ``--before /tmp/before/src``), run with its own numba cache. Each version is run once first (its cache
filled, not timed), then the two are run in turn, ``--runs`` times each, every run a new process in a new
directory, from launch to exit; the ratio is taken pair by pair. One more run of this tree, in this process,
says where its time goes (the phases of ``power_curve``). Writes ``src/tetherwing/data/power_curve_timing.json``;
``python scripts/update_pages.py --only bench`` puts its line under the bench's targets.
"""

from __future__ import annotations

import argparse
import contextlib
import datetime
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
ARTIFACT = ROOT / "src" / "tetherwing" / "data" / "power_curve_timing.json"
ARGS = ["power-curve", "rrs", "--wind", "4:16:7", "--vary", "schedule.beta1_deg=40:80",
        "--vary", "schedule.beta2_deg=80:110", "--vary", "schedule.reel_speed1_m_s=-15:-5",
        "--vary", "schedule.reel_speed2_m_s=2:8", "--budget", "60", "--seed", "1", "--workers", "2",
        "--out", "curve.csv", "--quiet"]
# the command line of either version (the console script's name changed between them)
LAUNCH = "import sys; from tetherwing.cli.main import main; sys.exit(main(sys.argv[1:]))"


def _commit(src):
    out = subprocess.run(["git", "-C", str(src), "rev-parse", "--short", "HEAD"], capture_output=True, text=True)
    return out.stdout.strip() or "unknown"


def _run(src, cache):
    """Seconds from launch to exit of the command on ``src`` with the numba cache ``cache``."""
    env = {**os.environ, "PYTHONPATH": str(src), "NUMBA_CACHE_DIR": str(cache)}
    with tempfile.TemporaryDirectory() as where:
        t0 = time.perf_counter()
        done = subprocess.run([sys.executable, "-c", LAUNCH, *ARGS], cwd=where, env=env, capture_output=True)
        seconds = time.perf_counter() - t0
    if done.returncode not in (0, 1):  # 1: a speed with no feasible operation, still a curve
        raise SystemExit(f"bench_power_curve: the command failed on {src}: {done.stderr.decode()[-400:]}")
    return seconds


def _phases():
    """Seconds of each phase of one run of this tree's command, in this process (the workers are real)."""
    from tetherwing.bench import Timers
    from tetherwing.cli.main import main

    phases = (("polish", "optimize.driver", "_nelder_mead"), ("optimisation", "optimize.power_curve",
                                                              "optimize_scenario"),
              ("outputs", "cli.power_curve", "_outputs"))
    with Timers(phases) as timers, tempfile.TemporaryDirectory() as where, contextlib.chdir(where), \
            open(os.devnull, "w") as quiet, contextlib.redirect_stdout(quiet):
        t0 = time.perf_counter()
        main(ARGS)
        total = time.perf_counter() - t0
    spent = timers.spent
    return {"total_s": total, "polish_s": spent["polish"], "search_s": spent["optimisation"] - spent["polish"],
            "outputs_s": spent["outputs"], "rest_s": total - spent["optimisation"] - spent["outputs"]}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--before", required=True, type=Path, help="the earlier version's src directory")
    ap.add_argument("--runs", type=int, default=5)
    a = ap.parse_args(argv)
    if not 1 <= a.runs <= 100:
        print("bench_power_curve: --runs: expected an integer in [1, 100]", file=sys.stderr)
        return 2
    if not (a.before / "tetherwing" / "__init__.py").is_file():
        print("bench_power_curve: --before: expected a src directory that holds tetherwing/", file=sys.stderr)
        return 2
    here = ROOT / "src"
    with tempfile.TemporaryDirectory() as caches:
        trees = {"before": (a.before, Path(caches) / "before"), "after": (here, Path(caches) / "after")}
        for src, cache in trees.values():
            _run(src, cache)  # the cache filled
        walls = {"before": [], "after": []}
        for _ in range(a.runs):
            for name, (src, cache) in trees.items():
                walls[name].append(_run(src, cache))
                print(f"{name}: {walls[name][-1]:.2f} s", file=sys.stderr, flush=True)
    ratios = [b / f for b, f in zip(walls["before"], walls["after"])]
    data = {"command": f"python scripts/bench_power_curve.py --before SRC --runs {a.runs}",
            "timed": "tetherwing " + " ".join(ARGS), "date": datetime.date.today().isoformat(),
            "before": _commit(a.before), "after": _commit(here), "cpus": os.cpu_count(), "wall_s": walls,
            "median_s": {k: statistics.median(v) for k, v in walls.items()},
            "speedup": {"median": statistics.median(ratios), "min": min(ratios), "max": max(ratios)},
            "phases": _phases()}
    from tetherwing.io import atomic_write_text
    atomic_write_text(ARTIFACT, json.dumps(data, indent=1) + "\n")
    print(f"wrote {ARTIFACT}: {data['speedup']['median']:.2f}x")
    return 0


if __name__ == "__main__":
    sys.exit(main())
