"""The optimum replayed by the simulator: its controls as a replay schedule (``control.replay``), run and measured.

``replay_table`` cuts one period of a solution (the JSON of ``optimal-control --out``, or the stored results)
into pieces: every collocation interval into ``substeps`` equal parts in time, and an interval in which theta
turns at the turning point as well (the root of the interval's collocation polynomial of theta'). Each piece
holds, as the replay schedule's phases do, one bridle angle and one reel speed command:

- the reel speed: the interval's own control where the reel speed is one (the thesis's speed model, or a speed
  loop's command: both exact), else (l' a state driven by l'') the collocation polynomial of l' at the piece's
  mid-time (its mean to second order);
- the bridle angle: the polynomial of beta at the piece's mid-time (beta is linear in time within an interval
  where its rate is the control, so this is its mean); behind a bridle actuator of time constant tau the
  command leads it by tau beta' (a first-order lag follows a ramp beta_0 + beta' t at beta' tau behind);
- theta at every knot, from the polynomial of theta.

What the replay does not reproduce exactly: beta and a state l' are held constant within each piece instead of
ramping (their error is second order in the piece's length, and shrinks with ``substeps``), and the simulator
flies the scenario's linear polar where the optimum flew the smooth spline. ``run_replay`` runs the replay and
reports its average power beside the optimum's and its drift after one period: how much later (or earlier)
than the optimum's period the replay ends its first period, and by how much its state then differs from the
optimum's periodic state.

No CasADi here: a replay is built from the solution's data alone (``tests/test_ocp_replay.py`` replays the
stored results without the extra).
"""

from __future__ import annotations

import copy
import math

import numpy as np

from ..errors import InputError

DEFAULT_SUBSTEPS = 4   # pieces per collocation interval
DEFAULT_PERIODS = 1    # periods a replay scenario runs (an open-loop replay drifts: docs/optimal-control.md)
# the replay's tracking mode on the ideal system (docs/optimal-control.md, "Replay"): each piece holds its alpha by
# the alpha-tracking law, ends on its stroke (at its knot, or where the stroke turns), and its reel speed holds the
# tether on the optimum's length with a time constant of 1 s (``tracking_mode``: behind an actuator and a winch)
TRACKING_MODE = {"schedule.bridle": "alpha-tracking", "schedule.resync": "strokes", "schedule.length_gain_per_s": 1.0}
WINCH_LENGTH_GAIN_PER_S = 0.1  # the length feedback behind a winch's speed loop (measured: docs/optimal-control.md)


def tracking_mode(scenario):
    """The tracking mode's settings for a replay of ``scenario``: ``TRACKING_MODE``, except that behind a bridle
    actuator each piece holds its bridle angle (the table's, which leads the actuator's lag; an alpha law lags
    it), and behind a winch that follows its command with dynamics the length feedback is ten times slower. The
    rigid boom has no reel: no length feedback."""
    effects = scenario.build().system.effects
    out = dict(TRACKING_MODE)
    if scenario.system == "rigid-boom":
        out.pop("schedule.length_gain_per_s")
    if "actuator" in effects and not effects["actuator"].neutral:
        out["schedule.bridle"] = "beta"
    if "winch" in effects and not effects["winch"].neutral:
        out["schedule.length_gain_per_s"] = WINCH_LENGTH_GAIN_PER_S
    return out


MIRRORED = {"theta_rad": -1.0, "theta_dot_rad_s": -1.0, "beta_rad": -1.0, "beta_rate_rad_s": -1.0,
            "beta_start_rad": -1.0, "alpha_rad": -1.0}  # signs in the half period's mirror; every other signal +1


def _lagrange(nodes, s):
    """Weights of the Lagrange polynomial through ``nodes`` evaluated at ``s`` (arrays: len(s) x len(nodes))."""
    s = np.atleast_1d(np.asarray(s, dtype=float))
    w = np.ones((s.size, len(nodes)))
    for j, xj in enumerate(nodes):
        for m, xm in enumerate(nodes):
            if m != j:
                w[:, j] *= (s - xm) / (xj - xm)
    return w


def _period(data):
    """The whole period at the collocation points and the interval controls: (t, signals, controls, h, tau).

    A half-period solution is unfolded by its mirror symmetry (theta, theta', beta and its rate change sign)."""
    try:
        prob, tr, iv = data["problem"], data["trajectory"], data["intervals"]
        tau = np.asarray(prob["tau"], dtype=float)
        t = np.asarray(tr["t_s"], dtype=float)
        sig = {k: np.asarray(v, dtype=float) for k, v in tr.items() if k != "t_s" and v is not None}
        controls = {k: np.asarray(v, dtype=float) for k, v in iv["controls"].items()}
        n, d, half = int(prob["intervals"]), int(prob["degree"]), prob["horizon"] == "half"
    except (KeyError, TypeError, ValueError):
        raise InputError("replay: not a solution of tetherwing optimal-control with its trajectory and interval "
                         "controls") from None
    if tau.size != d + 1 or t.size != n * d + 1 or any(v.shape != t.shape for v in sig.values()) or \
            any(v.shape != (n,) for v in controls.values()) or \
            not {"theta_rad", "theta_dot_rad_s", "beta_rad", "alpha_rad", "reel_speed_m_s", "length_m"} <= set(sig):
        raise InputError("replay: the solution's trajectory does not match its intervals and degree")
    if half:
        horizon = t[-1]
        t = np.concatenate([t, t[1:] + horizon])
        sig = {k: np.concatenate([v, MIRRORED.get(k, 1.0) * v[1:]]) for k, v in sig.items()}
        controls = {k: np.concatenate([v, MIRRORED.get(k, 1.0) * v]) for k, v in controls.items()}
        n *= 2
    return t, sig, controls, n, d, tau


def replay_table(data, substeps=DEFAULT_SUBSTEPS, actuator_time_constant_s=0.0):
    """The replay schedule's table of a solution: {"time_s", "theta_deg", "theta_dot_rad_s", "beta_deg",
    "reel_speed_m_s", "alpha_deg", "length_m"} (lists).

    Parameters
    ----------
    data : dict
        A solution (``ocp.solution.to_data``, the JSON of ``optimal-control --out``, or a stored result).
    substeps : int
        Pieces per collocation interval (1 to 64).
    actuator_time_constant_s : float
        The bridle actuator's lag tau [s]: each piece commands beta + tau beta' (0: the angle itself).
    """
    if isinstance(substeps, bool) or not isinstance(substeps, int) or not 1 <= substeps <= 64:
        raise InputError(f"replay substeps: expected an integer in [1, 64], got {substeps!r}")
    t, sig, controls, n, d, tau = _period(data)
    h = t[d] - t[0]
    times, thetas, rates, betas, speeds = [0.0], [float(sig["theta_rad"][0])], [float(sig["theta_dot_rad_s"][0])], [], []
    lengths = [float(sig["length_m"][0])]
    alphas = []
    for k in range(n):
        pts = slice(k * d, k * d + d + 1)
        w = sig["theta_dot_rad_s"][pts]
        # the turning points inside the interval: roots of theta's collocation polynomial's derivative
        coef = np.polyfit(tau, w, d)
        cuts = [float(r.real) for r in np.roots(coef) if abs(r.imag) < 1e-12 and 1e-9 < r.real < 1.0 - 1e-9]
        turns = sorted(cuts)
        grid = [j / substeps for j in range(1, substeps)]
        # a sub-knot next to a turn would end a piece almost where it starts: the turn replaces it
        grid = [s for s in grid if all(abs(s - c) > 0.3 / substeps for c in turns)]
        ends = sorted(grid + turns + [1.0])
        start = 0.0
        for s_end in ends:
            mid = 0.5 * (start + s_end)
            lw = _lagrange(tau, [mid, s_end])
            beta = float(lw[0] @ sig["beta_rad"][pts])
            alphas.append(float(lw[0] @ sig["alpha_rad"][pts]))
            if actuator_time_constant_s > 0.0:
                dw = (_lagrange(tau, [mid + 1e-6])[0] - _lagrange(tau, [mid - 1e-6])[0]) / (2e-6 * h)
                beta += actuator_time_constant_s * float(dw @ sig["beta_rad"][pts])
            if "reel_command_m_s" in controls:
                speed = float(controls["reel_command_m_s"][k])
            elif "reel_speed_m_s" in controls:
                speed = float(controls["reel_speed_m_s"][k])
            else:
                speed = float(lw[0] @ sig["reel_speed_m_s"][pts])
            theta_end = float(lw[1] @ sig["theta_rad"][pts]) if s_end < 1.0 else float(sig["theta_rad"][k * d + d])
            rate_end = float(lw[1] @ w) if s_end < 1.0 else float(w[-1])
            lengths.append(float(lw[1] @ sig["length_m"][pts]) if s_end < 1.0 else float(sig["length_m"][k * d + d]))
            if s_end in turns:
                rate_end = 0.0
            times.append(float(t[k * d] + s_end * h) if s_end < 1.0 else float(t[k * d + d]))
            thetas.append(theta_end)
            rates.append(rate_end)
            betas.append(beta)
            speeds.append(speed)
            start = s_end
    thetas[-1], rates[-1], lengths[-1] = thetas[0], rates[0], lengths[0]  # closed: the period ends where it started (to the tolerance)
    return {"time_s": times, "theta_deg": [math.degrees(v) for v in thetas], "theta_dot_rad_s": rates,
            "beta_deg": [math.degrees(v) for v in betas], "reel_speed_m_s": speeds,
            "alpha_deg": [math.degrees(v) for v in alphas], "length_m": lengths}


def replay_scenario(scenario, data, periods=DEFAULT_PERIODS, substeps=DEFAULT_SUBSTEPS):
    """The scenario with its schedule replaced by the replay of ``data``, started on the optimum's state.

    The winch reels out under its speed loop (the optimum's), the start is the optimum's state at its
    period's start (theta, theta', tether length); every other section is the scenario's. The rigid boom's
    replay has no reel: its table has no reel speeds and lengths.
    """
    boom = scenario.system == "rigid-boom"
    tau_b = float(scenario.get("actuator.time_constant_s"))
    table = replay_table(data, substeps, tau_b)
    if boom:
        for key in ("reel_speed_m_s", "length_m"):
            table.pop(key)
    tr = data["trajectory"]
    raw = copy.deepcopy(scenario.data)
    raw["schedule"] = {"kind": "replay", "periods": int(periods), **table}
    p = data.get("average_power_W")
    raw["name"] = f"{scenario.name or 'scenario'}-ocp-replay"
    raw["description"] = (f"the periodic optimum of tetherwing optimal-control ({p:.6g} W, period "
                          f"{data['period_s']:.6g} s) replayed: {len(table['beta_deg'])} pieces a period "
                          "(schedule.resync says where each ends)" if p is not None else
                          "a replay of tetherwing optimal-control's controls")
    updates = {
        "start.theta_deg": math.degrees(float(tr["theta_rad"][0])),
        "start.theta_dot_rad_s": float(tr["theta_dot_rad_s"][0]),
    }
    if boom:
        return type(scenario)(raw, base_dir=scenario.base_dir, origin=scenario.origin).with_updates(updates)
    updates["tether.initial_length_m"] = float(tr["length_m"][0])
    if scenario.get("winch.reel_out_control") != "speed":
        updates["winch.reel_out_control"] = "speed"
    return type(scenario)(raw, base_dir=scenario.base_dir, origin=scenario.origin).with_updates(updates)


def run_replay(replay, data, engine=None):
    """Run a replay scenario and measure it against the optimum ``data``.

    Returns
    -------
    dict
        ``power_W`` (the replay's average power over its first period, by the optimum's metric: electrical
        where the objective is; None if it did not complete it), ``optimum_W``, ``ratio`` (replay / optimum), ``completed`` and
        ``failure`` (where it failed, or None), ``periods_completed``; the drift after one period: ``drift_time_s`` (the replay's first
        period minus the optimum's), ``drift_theta_dot_rad_s`` and ``drift_length_m`` (its state at the end
        of its first period minus the optimum's at its start); ``pieces`` of the table and ``phases`` (pieces
        merged after a stretch synchronised on theta', ``control.replay``) a period, ``engine``.
    """
    from ..simulation import run_scenario

    if engine is not None:
        replay = replay.with_updates({"solver.engine": engine})
    result = run_scenario(replay, record=False)
    metric = "electrical" if data["problem"]["objective"] == "electrical" else "accurate"
    first = result.segments[0] if result.segments else None
    power = first.average_power(metric) if first is not None and first.completed else None
    pieces = len(replay.get("schedule.beta_deg"))
    periods = [p for p in result.phases if p.cycle == 1]
    phases_a_period = len(replay.build().schedule.phases) // int(replay.get("schedule.periods"))
    out = {"engine": replay.get("solver.engine"), "pieces": pieces, "phases": phases_a_period, "optimum_W": data["average_power_W"],
           "power_W": power, "ratio": None if power is None else power / data["average_power_W"],
           "completed": result.completed,
           "failure": None if result.failure is None else f"{result.failure.reason} in {result.failure.phase_name}",
           "periods_completed": sum(1 for s in result.segments if s.completed),
           "drift_time_s": None, "drift_theta_dot_rad_s": None, "drift_length_m": None}
    if len(periods) == phases_a_period and all(p.outcome == "completed" for p in periods):
        end = periods[-1]
        tr = data["trajectory"]
        out["drift_time_s"] = float(end.t_end_s - periods[0].t_start_s - data["period_s"])
        out["drift_theta_dot_rad_s"] = float(end.theta_dot_end_rad_s - tr["theta_dot_rad_s"][0])
        out["drift_length_m"] = float(end.length_end_m - tr["length_m"][0])
    return out
