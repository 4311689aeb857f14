"""A solved problem as data: the trajectory on the collocation grid, the full period, the strokes, the JSON.

The JSON that ``optimal-control --out`` writes (``FORMAT``) holds every setting and bound, the smooth
polar and its deviation, each start's verdict, and the best start's motion three ways, so that a replay
can be built from it:

- ``trajectory``: the horizon (half or full period) at every collocation point (t, states, controls in
  force, tension, power, ...);
- ``intervals`` and ``full_period_intervals``: the piecewise-constant controls of each interval (its start
  time and length), over the horizon and unfolded over the whole period (the second half mirrored);
  with beta a state, beta at each interval's start and its constant rate give beta(t) exactly;
- ``full_period``: the whole period at every point; ``strokes``: the period cut at its turning points
  (theta' = 0) into strokes along which theta is monotone, each with the controls as functions of theta
  (the thesis switches on theta, so that a replay can resynchronise on it).
"""

from __future__ import annotations

import json
import math

import numpy as np

from .._version import __version__

FORMAT = "tetherwing-optimal-control/1"

# output name -> (JSON name, mirror sign in the half period's second half)
SIGNALS = {
    "theta": ("theta_rad", -1.0), "theta_dot": ("theta_dot_rad_s", -1.0), "theta_ddot": ("theta_ddot_rad_s2", -1.0),
    "length": ("length_m", 1.0), "reel_speed": ("reel_speed_m_s", 1.0), "reel_accel": ("reel_accel_m_s2", 1.0),
    "reel_command": ("reel_command_m_s", 1.0), "beta": ("beta_rad", -1.0), "beta_rate": ("beta_rate_rad_s", -1.0),
    "alpha": ("alpha_rad", -1.0), "gamma": ("inflow_angle_rad", -1.0), "speed": ("apparent_wind_m_s", 1.0),
    "c_l": ("lift_coefficient", -1.0), "c_d": ("drag_coefficient", 1.0), "lift": ("lift_N", -1.0),
    "drag": ("drag_N", 1.0), "tension": ("tension_N", 1.0), "tension_wing": ("tension_wing_N", 1.0),
    "least_tension": ("least_tension_N", 1.0), "tether_drag_moment": ("tether_drag_moment_N_m", -1.0),
    "power": ("power_W", 1.0),
    "machine_force": ("machine_force_N", 1.0), "shaft_power": ("shaft_power_W", 1.0),
    "electrical_power": ("electrical_power_W", 1.0), "winch_loss": ("winch_loss_W", 1.0),
}
CONTROL_UNITS = {"beta_rate": "beta_rate_rad_s", "alpha": "alpha_rad", "reel_speed": "reel_speed_m_s",
                 "reel_accel": "reel_accel_m_s2", "reel_command": "reel_command_m_s"}


def _clean(x):
    """JSON-ready: arrays to lists, non-finite floats to None."""
    if isinstance(x, dict):
        return {k: _clean(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_clean(v) for v in x]
    if isinstance(x, np.ndarray):
        return _clean(x.tolist())
    if isinstance(x, (np.floating, float)):
        return float(x) if math.isfinite(x) else None
    if isinstance(x, np.integer):
        return int(x)
    return x


def horizon_signals(result):
    """The best start's signals at every point of the horizon: {JSON name: array}, with ``t_s``."""
    trans = result.problem.trans
    grid = result.grid()
    out = trans.outputs(grid)
    sig = {"t_s": trans.times(grid.horizon_s)}
    for name, values in out.items():
        if name in SIGNALS:
            sig[SIGNALS[name][0]] = np.asarray(values, dtype=float)
    if result.problem.settings.beta_control == "stroke":
        sig["beta_rad"] = np.full(sig["t_s"].size, float(grid.p[0]))
    return sig


def full_period(result):
    """The horizon unfolded over the whole period (the half period's second half mirrored)."""
    sig = horizon_signals(result)
    if not result.problem.settings.half:
        return sig
    T = sig["t_s"][-1]
    out = {"t_s": np.concatenate([sig["t_s"], sig["t_s"][1:] + T])}
    signs = {json_name: sign for json_name, sign in SIGNALS.values()}
    for k, v in sig.items():
        if k != "t_s":
            out[k] = np.concatenate([v, signs[k] * v[1:]])
    return out


def interval_controls(result, unfold):
    """The piecewise-constant controls: each interval's start [s] and length [s], and each control's value."""
    problem = result.problem
    trans, form = problem.trans, problem.form
    grid = result.grid()
    h = grid.horizon_s / trans.N
    starts = np.arange(trans.N) * h
    controls = {CONTROL_UNITS[v.name]: grid.u[k] for k, v in enumerate(form.controls)}
    xi = {v.name: k for k, v in enumerate(form.states)}
    if "beta" in xi:
        controls["beta_start_rad"] = grid.x[xi["beta"], 0:trans.n_points - 1:trans.d]
    if problem.settings.beta_control == "stroke":
        controls["beta_rad"] = np.full(trans.N, float(grid.p[0]))
    if unfold and problem.settings.half:
        signs = {CONTROL_UNITS[v.name]: v.mirror for v in form.controls}
        signs.update(beta_start_rad=-1.0, beta_rad=-1.0)
        starts = np.concatenate([starts, starts + grid.horizon_s])
        controls = {k: np.concatenate([v, signs[k] * v]) for k, v in controls.items()}
    return {"t_start_s": starts, "duration_s": np.full(starts.size, h), "controls": controls}


def strokes(period):
    """The full period cut at its turning points into strokes of monotone theta, the controls as functions of theta.

    Returns a list of dicts: ``direction`` (``up``: theta increasing), ``t_start_s``, ``t_end_s`` and, at every
    point of the stroke in time order, ``t_s`` (from the stroke's start), ``theta_rad``, ``beta_rad``,
    ``alpha_rad``, ``reel_speed_m_s``.
    """
    t, w = period["t_s"], period["theta_dot_rad_s"]
    T = t[-1]
    n = t.size - 1  # the last point is the first one a period on
    sign = np.sign(w[:n])
    sign[sign == 0] = 1.0
    changes = [k for k in range(n) if sign[k] != sign[k - 1]]  # k - 1 = -1 wraps round: the period is closed
    if not changes:
        return []
    out = []
    keys = [k for k in ("theta_rad", "beta_rad", "alpha_rad", "reel_speed_m_s") if k in period]
    for a, b in zip(changes, changes[1:] + [changes[0] + n]):
        idx = np.arange(a, b + 1)
        wrap = idx >= n
        ii = np.where(wrap, idx - n, idx)
        times = t[ii] + np.where(wrap, T, 0.0)
        stroke = {"direction": "up" if sign[a] > 0 else "down", "t_start_s": float(times[0]),
                  "t_end_s": float(times[-1]), "t_s": times - times[0]}
        for k in keys:
            stroke[k] = period[k][ii]
        out.append(stroke)
    return out


def thesis_bounds_check(result):
    """Where the scenario's own schedule (its last complete cycle or set, simulated) leaves the problem's bounds, and
    by how much (``placing.outside_bounds``)."""
    from .placing import outside_bounds

    problem = result.problem
    return outside_bounds(problem.thesis, problem.bounds, not problem.phys.boom,
                          problem.settings.beta_control == "rate",
                          problem.phys.actuator_rate_rad_s if problem.phys.actuator else math.inf)


def mean_length_m(result):
    """The optimum's time-averaged tether length over its period [m] (the collocation polynomial's integral)."""
    problem = result.problem
    trans, form = problem.trans, problem.form
    grid = result.grid()
    xi = {v.name: k for k, v in enumerate(form.states)}
    if "length" not in xi:
        return float(problem.phys.boom_length_m)
    length = grid.x[xi["length"]]
    d, B = trans.d, trans.col.B
    total = sum(float(np.dot(B, length[k * d:k * d + d + 1])) for k in range(trans.N))
    return total / trans.N


def crosswind_bound_W(result):
    """(2/27) rho S V^3 max (C_L^2 + C_D^2)^(3/2) / C_D^2 over |alpha| <= alpha_max, of the smooth polar [W].

    No periodic motion of the ideal model averages more (docs/optimal-control.md derives it): the average
    power is the average of F . v_k, and at any state F . v_k <= this bound.
    """
    problem = result.problem
    phys = problem.phys
    a = np.linspace(-problem.bounds.alpha_max_rad, problem.bounds.alpha_max_rad, 200001)
    cl2, cd2 = problem.polar.values(a)
    c_l = phys.lift_factor * cl2
    c_d = cd2 + c_l * c_l / (math.pi * phys.span_efficiency * phys.aspect_ratio)
    merit = (c_l * c_l + c_d * c_d) ** 1.5 / (c_d * c_d)
    return 2.0 / 27.0 * phys.density_kg_m3 * phys.area_m2 * phys.wind_speed_m_s ** 3 * float(np.max(merit))


def notes(result):
    """What the reader of a solution should know about its problem (one line each)."""
    problem = result.problem
    form = problem.form
    out = []
    if form.tether and problem.phys.reel_out_control != "speed":
        out.append(f"the scenario reels out under torque control (winch.reel_out_control = "
                   f"{problem.phys.reel_out_control}): the optimum drives the drum by its speed loop throughout, "
                   "within the same machine's limits")
    if form.beta_control == "alpha":
        out.append("alpha is the control: the bridle rate is unbounded (beta = alpha + gamma follows the inflow "
                   "at once)")
    return out


def ideal_model(problem):
    """The problem's model is the thesis's (no effect on the line, no winch): the crosswind bound holds."""
    phys = problem.phys
    return phys.thesis_line and phys.tether_drag_model == "none" and not phys.winch.modelled


def placing(result):
    """The optimum against the schedules (``placing.compare_schedules``, run by the solve), Loyd's limit and the upper
    bound: a dict. Every power is by the optimum's metric (electrical where a winch is modelled)."""
    problem = result.problem
    thesis = problem.thesis
    p = result.average_power_W
    metric = "electrical" if problem.form.electrical else "accurate"
    p_th = thesis.average_power(metric)
    loyd = thesis.loyd_limit_W
    runs = []
    for run in result.comparisons:
        d = run.to_dict()
        d["ratio_to_optimum"] = (d["power_W"] / p) if (p and d["power_W"] is not None) else None
        runs.append(d)
    bound = None
    if p is not None:
        from .placing import optimum_upper_bound

        bound = optimum_upper_bound(problem, mean_length_m(result))
        if bound is not None:
            ref = bound["electrical_W" if metric == "electrical" else "mechanical_W"]
            bound["fraction"] = p / ref if ref > 0 else None
    sb = thesis.upper_bound
    return {
        "optimum_W": p,
        "objective": "electrical" if problem.form.electrical else "mechanical",
        "schedule_W": p_th,
        "schedule_completed": bool(thesis.completed),
        "schedule_outside_bounds": thesis_bounds_check(result),
        "ratio_to_schedule": (p / p_th) if (p is not None and p_th) else None,
        "schedules": runs,
        "loyd_limit_W": loyd,
        "loyd_ratio": (p / loyd) if (p is not None and loyd) else None,
        "schedule_loyd_ratio": thesis.loyd_ratio(metric),
        "upper_bound": bound,
        "schedule_upper_bound": None if sb is None else {**sb.to_dict(), "fraction": thesis.bound_fraction()},
        "crosswind_bound_W": crosswind_bound_W(result) if ideal_model(problem) else None,
    }


def to_data(result):
    """Everything about a solved problem as a JSON-ready dict (``FORMAT``)."""
    problem = result.problem
    s, trans, form = problem.settings, problem.trans, problem.form
    lo, hi, n_conv = result.spread()
    data = {
        "format": FORMAT,
        "tetherwing_version": __version__,
        "scenario": {"name": problem.scenario.name, "system": problem.built.system.label,
                     "yaml": problem.scenario.to_yaml()},
        "settings": s.to_dict(),
        "bounds": problem.bounds.to_dict(),
        "polar": {"kind": problem.polar.kind, "table": problem.built.system.wing.polar.name,
                  "alpha_max_deg": math.degrees(problem.bounds.alpha_max_rad),
                  "nodes_deg": np.degrees(problem.polar.grid_rad), "deviation": problem.deviation.to_dict()},
        "problem": {"horizon": s.horizon, "intervals": trans.N, "collocation": "radau", "degree": trans.d,
                    "tau": trans.col.tau, "variables": trans.n_w, "constraints": int(trans.g.shape[0]),
                    "states": [v.name for v in form.states], "controls": [v.name for v in form.controls],
                    "algebraic": [v.name for v in form.algebraics], "parameters": [v.name for v in form.parameters],
                    "theta0_rad": trans.theta0, "objective": "electrical" if form.electrical else "mechanical",
                    "build_seconds": problem.build_seconds, "setup_seconds": result.setup_seconds},
        "verdict": result.verdict,
        "average_power_W": result.average_power_W,
        "period_s": result.period_s,
        "starts": [st.to_dict() for st in result.starts],
        "best_start": result.best,
        "spread": {"converged": n_conv, "min_W": lo, "max_W": hi,
                   "relative": (hi - lo) / hi if n_conv and hi else None},
        "guess": {"source": problem.cycle.source, "period_s": problem.cycle.period_s,
                  "period_guess_s": problem.period_guess_s},
        "placing": placing(result),
        "notes": notes(result),
    }
    if result.best is not None:
        grid = result.grid()
        xi = {v.name: k for k, v in enumerate(form.states)}
        if "mechanical_energy" in xi:
            data["average_mechanical_power_W"] = float(grid.x[xi["mechanical_energy"], -1] / grid.horizon_s)
        else:
            data["average_mechanical_power_W"] = result.average_power_W
        period = full_period(result)
        data["trajectory"] = horizon_signals(result)
        data["intervals"] = interval_controls(result, unfold=False)
        data["full_period"] = period
        data["full_period_intervals"] = interval_controls(result, unfold=True)
        data["strokes"] = strokes(period)
        if form.n_p:
            data["parameters"] = {v.name + "_rad": float(grid.p[k]) for k, v in enumerate(form.parameters)}
    return _clean(data)


def to_json(result, indent=1):
    return json.dumps(to_data(result), indent=indent, allow_nan=False)
