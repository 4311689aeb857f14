"""``tetherwing animate``: an animation of a run (GIF, MP4 or a self-contained HTML page)."""

from __future__ import annotations

import math
import sys

from ..engines import ENGINES
from ..errors import InputError, require_int_in, shown
from ..io import atomic_write_bytes, check_output_file
from ..simulation import run_scenario
from .common import EXIT_INCOMPLETE, EXIT_OK, add_reeling_factors, load_with_overrides
from .exit_codes import epilog

SPEED_RANGE = (1e-3, 1e6)   # simulated seconds per second of animation
FPS_RANGE = (1, 60)
FRAMES_RANGE = (2, 5000)
DPI_RANGE = (30, 300)
SETS_MAX = 100_000


def _int(flag, text, low, high):
    """``text`` as an integer in [low, high], or an InputError naming ``flag`` and the range."""
    try:
        value = int(text)
    except (TypeError, ValueError):
        value = text
    require_int_in(flag, value, low, high)
    return value


def add_parser(sub):
    from ..plotting.animation import DEFAULT_FPS, MAX_FRAMES

    p = sub.add_parser("animate", help="animate a run: wing, tether, forces, traces (.gif, .mp4, .html)",
                       epilog=epilog("animate"),
                       description="Animate a preset or scenario file: the wing (its chord line), the tether, the "
                                   "lift, drag and apparent-wind vectors, the ground station and a trail, beside "
                                   "theta, tension and power against time with a moving cursor and the phase "
                                   "named. .html is one self-contained page with play/pause and a time slider.")
    p.add_argument("scenario", metavar="PRESET|FILE", help="preset name (see 'tetherwing presets') or YAML file")
    p.add_argument("--out", required=True, metavar="FILE",
                   help='.gif (Pillow), .mp4 (ffmpeg from the extra: pip install "tetherwing[video]") or .html')
    p.add_argument("--speed", metavar="X", help="simulated seconds per second of animation "
                                                f"[{SPEED_RANGE[0]:g}, {SPEED_RANGE[1]:g}]; default: the animated "
                                                "span in 20 s")
    p.add_argument("--sets", metavar="N", help=f"animate the first N sets (cycles for the rigid boom and "
                                                          f"the half cycle) [1, {SETS_MAX}]; default: all")
    p.add_argument("--fps", default=str(DEFAULT_FPS), metavar="N",
                   help=f"frames per second of animation {list(FPS_RANGE)} (default {DEFAULT_FPS})")
    p.add_argument("--max-frames", default=str(MAX_FRAMES), metavar="N",
                   help=f"at most N frames {list(FRAMES_RANGE)} (default {MAX_FRAMES}): a longer animation gets "
                        "fewer frames per second at the same speed")
    p.add_argument("--dpi", default="80", metavar="N",
                   help=f"resolution {list(DPI_RANGE)} (default 80: 800 x 352 pixels)")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                   help="override a scenario key, e.g. --set schedule.beta1_deg=60 (repeatable)")
    add_reeling_factors(p)
    p.add_argument("--engine", default=None, choices=sorted(ENGINES), help="integration engine (overrides "
                                                                          "solver.engine)")
    p.set_defaults(func=main)
    return p


def _speed(text):
    if text is None:
        return None
    try:
        value = float(text)
    except ValueError:
        value = math.nan
    if not (math.isfinite(value) and SPEED_RANGE[0] <= value <= SPEED_RANGE[1]):
        raise InputError(f"--speed: expected simulated seconds per second of animation in [{SPEED_RANGE[0]:g}, "
                         f"{SPEED_RANGE[1]:g}], got {shown(text)}")
    return value


def main(args):
    from ..plotting.animation import FINE, Animator, animation_bytes, animation_format, end_of, ffmpeg_exe, timing

    kind = animation_format("--out", args.out)
    check_output_file("--out", args.out)
    speed = _speed(args.speed)
    fps = _int("--fps", args.fps, *FPS_RANGE)
    max_frames = _int("--max-frames", args.max_frames, *FRAMES_RANGE)
    dpi = _int("--dpi", args.dpi, *DPI_RANGE)
    sets = None if args.sets is None else _int("--sets", args.sets, 1, SETS_MAX)
    if kind == "mp4":
        ffmpeg_exe("--out", args.out)
    scenario = load_with_overrides(args.scenario, args.set, args.engine, reeling_factors=args.reeling_factors)
    traces = run_scenario(scenario, record=True)
    t_end = end_of(traces, sets)
    t0 = traces.phases[0].t_start_s if traces.phases else 0.0
    if not t_end > t0:  # the run ended where it began: there is no motion to draw
        why = traces.failure.reason if traces.failure is not None else "no motion"
        print(f"animate: nothing to animate: the run ends where it starts ({why}); no file written",
              file=sys.stderr)
        return EXIT_INCOMPLETE
    plan = timing(t0, t_end, speed, fps, max_frames)
    notes = []  # said once the file is written: a failed write is then the one line on standard error
    if speed is not None and plan.speed < speed * (1 - 1e-9):
        notes.append(f"animate: --speed {speed:g} would show the {t_end - t0:.4g} s animated in less than a frame: "
                     f"its two ends instead, at {plan.speed:.3g} simulated seconds per second")
    if plan.capped:
        notes.append(f"animate: {plan.n} frames at most (--max-frames): {plan.fps:.3g} frames per second at "
                     f"{plan.speed:.3g} simulated seconds per second")
    motion = run_scenario(scenario, sample_dt=plan.dt_s / FINE)
    animator = Animator(motion, traces, plan, dpi=dpi)
    plan = animator.timing
    data = animation_bytes(animator, kind, "--out", args.out)
    atomic_write_bytes(args.out, data, stream_ok=True)
    for note in notes:
        print(note, file=sys.stderr)
    verdict = "" if traces.completed else f" (the run did not complete: {traces.failure.reason})"
    print(f"animation: {args.out}, {plan.n} frames over {t_end - plan.t0_s:.4g} s at {plan.speed:.3g} simulated "
          f"s per second, {plan.fps:.3g} frames per second, {len(data) / 1e6:.2f} MB{verdict}")
    return EXIT_OK if traces.completed else EXIT_INCOMPLETE
