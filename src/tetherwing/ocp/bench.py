"""The optimal-control figure of ``tetherwing bench``: one solve of the ideal RRS, timed (problem size, iterations,
seconds). Self-contained: the command calls ``ocp_timing`` beside the engines' figures, where CasADi is installed.
"""

from __future__ import annotations

import time

# the thesis's RRS with the bounds docs/optimal-control.md uses: |l'| <= 12 m/s, 50 <= l <= 400 m, T >= 0 with
# |l''| <= 10 m/s^2; 100 intervals, one start (the scenario's simulated cycle)
CASE = dict(reel_speed_max_m_s=12.0, length_min_m=50.0, length_max_m=400.0, reel_accel_max_m_s2=10.0,
            tension_min_N=0.0, intervals=100, starts=1)
COMMAND = ("tetherwing optimal-control rrs --reel-speed-max 12 --length-min 50 --length-max 400 --reel-accel-max 10 "
           "--starts 1")


def ocp_timing(log=print):
    """Time one optimal-control solve of the ideal RRS (``CASE``); None (and a line saying so) without CasADi.

    Returns
    -------
    dict or None
        ``variables``, ``constraints``, ``intervals``, ``iterations``, ``verdict``, ``average_power_W``, and the
        seconds of the problem's build (the schedule simulated, the bounds, the transcription), of IPOPT's setup
        and of the solve, and their total (``wall_s``).
    """
    from . import casadi_available

    if not casadi_available():
        log("optimal control: not timed (the ocp extra is not installed: pip install \"tetherwing[ocp]\")")
        return None
    from ..scenario import load_preset
    from .settings import OcpSettings
    from .solve import Solver, prepare
    from .verdicts import verdict_of_status
    from .guess import Start, guess_grid

    t0 = time.perf_counter()
    problem = prepare(load_preset("rrs"), OcpSettings(**CASE))
    solver = Solver(problem)
    trans = problem.trans
    w0 = trans.pack(guess_grid(trans, Start(problem.cycle, problem.period_guess_s, "guess"), problem.phys))
    w, status, iterations, seconds, _ = solver.run(w0)
    wall = time.perf_counter() - t0

    power = None if w is None else float(_power(problem, w))
    out = {"command": COMMAND, "variables": int(trans.n_w), "constraints": int(trans.g.shape[0]),
           "intervals": int(trans.N), "iterations": int(iterations), "verdict": verdict_of_status(status),
           "average_power_W": power, "build_s": float(problem.build_seconds), "setup_s": float(solver.setup_seconds),
           "solve_s": float(seconds), "wall_s": float(wall)}
    log(f"optimal control, ideal RRS ({COMMAND}): {out['variables']} variables, {out['constraints']} constraints "
        f"(N = {out['intervals']}); {out['verdict']} in {out['iterations']} IPOPT iterations, {out['solve_s']:.2f} s "
        f"solving, {out['wall_s']:.2f} s in all (build {out['build_s']:.2f} s, IPOPT setup {out['setup_s']:.2f} s)"
        + (f"; {power:.6g} W" if power is not None else ""))
    return out


def _power(problem, w):
    grid = problem.trans.unpack(w)
    xi = {v.name: k for k, v in enumerate(problem.form.states)}
    return grid.x[xi["energy"], -1] / grid.horizon_s
