"""Initial guesses: a periodic cycle (simulated, or a previous solution's), resampled onto the collocation grid.

A ``Cycle`` is one period of a motion on a fine time grid, starting where theta crosses 0 upwards: the
simulated cycle of the scenario's own schedule (``cycle_of_result``: the last cycle of the run that no
retraction interrupts, its tether length detrended so that it closes), or the full period a previous
``optimal-control`` run wrote (``cycle_of_solution``). ``guess_grid`` samples it at the collocation points
of a horizon of a chosen period (stretched in time: the rates scale with it), derives the controls the
formulation needs from it and clips everything into the bounds. ``variants`` lists the starts: the cycle
itself, the cycle at other periods, and the cycle with seeded smooth perturbations of its controls.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from ..errors import InputError

SAMPLES = 4000            # points of a Cycle over its period
PERIOD_FACTORS = (0.75, 1.333)  # the scaled starts' periods, relative to the guess's
PERTURB_BETA_RAD = math.radians(8.0)  # amplitude of a perturbed start's bridle (or alpha) change
PERTURB_REEL = 0.25       # ... and of its reel speed change, as a fraction of v_max
PERTURB_MODES = 3         # the perturbation's Fourier modes (periodic, smooth)


@dataclass(frozen=True)
class Cycle:
    """One period of a motion, t from 0 to ``period_s``, theta(0) = 0 with theta' > 0.

    Arrays [SI, rad]: ``t``, ``theta``, ``theta_dot``, ``length``, ``reel_speed``, ``beta``, ``alpha``,
    ``energy`` (from 0 at t = 0), ``tension``, ``power``. ``source`` says where it comes from.
    """

    t: np.ndarray
    theta: np.ndarray
    theta_dot: np.ndarray
    length: np.ndarray
    reel_speed: np.ndarray
    beta: np.ndarray
    alpha: np.ndarray
    energy: np.ndarray
    tension: np.ndarray
    power: np.ndarray
    source: str

    @property
    def period_s(self):
        return float(self.t[-1])

    def at(self, name, t):
        """Linear interpolation of a signal at times ``t`` taken modulo the period."""
        tt = np.mod(np.asarray(t, dtype=float), self.period_s)
        return np.interp(tt, self.t, getattr(self, name))

    def rotated(self, t_start):
        """The same periodic cycle starting at ``t_start`` (theta(0) then is theta(t_start))."""
        T = self.period_s
        t = np.linspace(0.0, T, self.t.size)
        fields = {}
        for name in ("theta", "theta_dot", "length", "reel_speed", "beta", "alpha", "tension", "power"):
            fields[name] = self.at(name, t + t_start)
        fields["beta"] = np.unwrap(fields["beta"])
        energy = np.concatenate([[0.0], np.cumsum(0.5 * (fields["power"][1:] + fields["power"][:-1]) * np.diff(t))])
        return Cycle(t=t, energy=energy, source=self.source, **fields)


def _upward_zeros(t, theta, theta_dot):
    """Times where theta crosses 0 upwards, by linear interpolation between samples."""
    i = np.flatnonzero((theta[:-1] < 0.0) & (theta[1:] >= 0.0) & (theta_dot[1:] > 0.0))
    frac = -theta[i] / (theta[i + 1] - theta[i])
    return t[i] + frac * (t[i + 1] - t[i])


def cycle_of_result(result, schedule):
    """The last complete cycle of a simulated run that no retraction interrupts, as a ``Cycle``.

    Raises
    ------
    InputError
        When the run has no such cycle (it did not complete two upward zero crossings of theta).
    """
    ts = result.timeseries
    if ts is None:
        raise InputError("optimal-control: the scenario's run recorded no time series")
    t = np.asarray(ts["t_s"], dtype=float)
    theta = np.asarray(ts["theta_rad"], dtype=float)
    theta_dot = np.asarray(ts["theta_dot_rad_s"], dtype=float)
    phase = np.asarray(ts["phase"], dtype=int)
    keep = np.concatenate([[True], np.diff(t) > 0.0])  # phase boundaries repeat a time
    t, theta, theta_dot, phase = t[keep], theta[keep], theta_dot[keep], phase[keep]
    retraction = np.array(["retraction" in ph.name for ph in schedule.phases])
    zeros = _upward_zeros(t, theta, theta_dot)
    pairs = []
    for a, b in zip(zeros[:-1], zeros[1:]):
        inside = (t >= a) & (t <= b)
        if not retraction[phase[inside]].any():
            pairs.append((a, b))
    if not pairs:
        raise InputError("optimal-control: the scenario's simulated run has no complete cycle to start from "
                         f"({'it did not complete' if not result.completed else 'theta never crossed 0 twice'}); "
                         "give a guess with --init FILE")
    a, b = pairs[-1]
    grid = np.linspace(a, b, SAMPLES)
    sig = {}
    for name, key in (("theta", "theta_rad"), ("theta_dot", "theta_dot_rad_s"), ("length", "length_m"),
                      ("reel_speed", "reel_speed_m_s"), ("tension", "tension_N"), ("power", "power_W"),
                      ("energy", "energy_J")):
        sig[name] = np.interp(grid, t, np.asarray(ts[key], dtype=float)[keep])
    sig["beta"] = np.unwrap(np.interp(grid, t, np.unwrap(np.radians(np.asarray(ts["beta_deg"], dtype=float)[keep]))))
    sig["alpha"] = np.interp(grid, t, np.radians(np.asarray(ts["alpha_deg"], dtype=float)[keep]))
    tau = grid - a
    T = b - a
    sig["length"] = sig["length"] - tau / T * (sig["length"][-1] - sig["length"][0])  # so that it closes
    sig["energy"] = sig["energy"] - sig["energy"][0]
    sig["theta"][0] = 0.0
    return Cycle(t=tau, source=f"simulated cycle of the scenario's schedule (t = {a:.6g} to {b:.6g} s)", **sig)


def cycle_of_solution(data, origin):
    """The full period of a previous solution (the JSON of ``optimal-control --out``) as a ``Cycle``.

    Raises
    ------
    InputError
        One line naming ``origin`` where the file lacks the full period's arrays.
    """
    try:
        fp = data["full_period"]
        t = np.asarray(fp["t_s"], dtype=float)
        arrays = {k: np.asarray(fp[k], dtype=float) for k in ("theta_rad", "theta_dot_rad_s", "length_m",
                                                               "reel_speed_m_s", "beta_rad", "alpha_rad",
                                                               "tension_N", "power_W")}
    except (KeyError, TypeError, ValueError):
        raise InputError(f"{origin}: not a solution of tetherwing optimal-control (no full_period arrays t_s, "
                         "theta_rad, theta_dot_rad_s, length_m, reel_speed_m_s, beta_rad, alpha_rad, tension_N, "
                         "power_W)") from None
    n = t.size
    if n < 8 or any(a.shape != (n,) for a in arrays.values()) or not np.all(np.isfinite(t)) \
            or not np.all(np.diff(t) > 0) or t[0] != 0.0:
        raise InputError(f"{origin}: full_period arrays must be equal-length finite series with t_s increasing "
                         "from 0")
    if not all(np.all(np.isfinite(a)) for a in arrays.values()):
        raise InputError(f"{origin}: full_period arrays must be finite")
    return cycle_of_signals(dict(arrays, t_s=t), f"previous solution {origin}")


def cycle_of_signals(sig, source):
    """A ``Cycle`` of one period's signals (``solution.full_period``: t_s, theta_rad, ... at the grid's points),
    rotated to start where theta crosses 0 upwards if it does not already."""
    t = np.asarray(sig["t_s"], dtype=float)
    power = np.asarray(sig["power_W"], dtype=float)
    energy = np.concatenate([[0.0], np.cumsum(0.5 * (power[1:] + power[:-1]) * np.diff(t))])
    cyc = Cycle(t=t, theta=np.asarray(sig["theta_rad"], dtype=float),
                theta_dot=np.asarray(sig["theta_dot_rad_s"], dtype=float),
                length=np.asarray(sig["length_m"], dtype=float), reel_speed=np.asarray(sig["reel_speed_m_s"], dtype=float),
                beta=np.unwrap(np.asarray(sig["beta_rad"], dtype=float)), alpha=np.asarray(sig["alpha_rad"], dtype=float),
                energy=energy, tension=np.asarray(sig["tension_N"], dtype=float), power=power, source=source)
    zeros = _upward_zeros(np.concatenate([t, t[1:] + t[-1]]), np.concatenate([cyc.theta, cyc.theta[1:]]),
                          np.concatenate([cyc.theta_dot, cyc.theta_dot[1:]]))
    if zeros.size and abs(cyc.theta[0]) > 1e-9:
        cyc = cyc.rotated(float(zeros[0]) % cyc.period_s)
    return cyc


def smooth_perturbation(rng, n_modes, t, period):
    """A periodic perturbation of unit size: sum of ``n_modes`` Fourier modes with random amplitudes and phases."""
    out = np.zeros_like(t)
    for k in range(1, n_modes + 1):
        a, ph = rng.uniform(-1.0, 1.0), rng.uniform(0.0, 2.0 * math.pi)
        out += a * np.sin(2.0 * math.pi * k * t / period + ph) / k
    return out / max(1e-12, np.max(np.abs(out)))


def perturbed(cycle, seed, reel_amplitude):
    """``cycle`` with seeded smooth periodic changes of its bridle angle (and alpha) and reel speed."""
    rng = np.random.default_rng(seed)
    T = cycle.period_s
    d_beta = PERTURB_BETA_RAD * smooth_perturbation(rng, PERTURB_MODES, cycle.t, T)
    d_reel = reel_amplitude * smooth_perturbation(rng, PERTURB_MODES, cycle.t, T)
    return replace(cycle, beta=cycle.beta + d_beta, alpha=cycle.alpha + d_beta,
                   reel_speed=cycle.reel_speed + d_reel, source=cycle.source + f", perturbed (seed {seed})")


@dataclass(frozen=True)
class Start:
    """One initial guess: a cycle flown at a period [s], and how it was made."""

    cycle: Cycle
    period_s: float
    label: str


def variants(cycle, n, seed, period_s, reel_speed_max):
    """The first ``n`` starts: the cycle at ``period_s``, then at other periods, then perturbed (seeded)."""
    starts = [Start(cycle, period_s, "guess")]
    for f in PERIOD_FACTORS:
        starts.append(Start(cycle, period_s * f, f"guess at {f:g} x its period"))
    k = 0
    while len(starts) < n:
        amp = PERTURB_REEL * (reel_speed_max if math.isfinite(reel_speed_max) and reel_speed_max > 0 else 1.0)
        starts.append(Start(perturbed(cycle, seed + k, amp), period_s, f"perturbed guess (seed {seed + k})"))
        k += 1
    return starts[:n]


def _inflow_angle(theta, theta_dot, radius, radius_rate, wind_speed):
    """gamma [rad] (``terms.inflow_angle`` in numpy), for the bridle angle that flies a guess's alpha."""
    c, s = np.cos(theta), np.sin(theta)
    vax = wind_speed - (radius_rate * c - radius * theta_dot * s)
    vay = -(radius_rate * s + radius * theta_dot * c)
    return np.arctan2(vax * s - vay * c, c * vax + s * vay)


def stroke_start(cycle, theta_end):
    """Time where the cycle crosses -theta_end downwards (where one beta per stroke flips), else its minimum."""
    th, w = cycle.theta, cycle.theta_dot
    i = np.flatnonzero((th[:-1] > -theta_end) & (th[1:] <= -theta_end) & (w[1:] < 0.0))
    if i.size == 0:
        return float(cycle.t[int(np.argmin(th))])
    j = int(i[-1])
    frac = (th[j] + theta_end) / (th[j] - th[j + 1])
    return float(cycle.t[j] + frac * (cycle.t[j + 1] - cycle.t[j]))


def guess_grid(trans, start, phys, stroke_theta=None):
    """The ``transcription.Grid`` of a ``Start`` on the collocation grid of ``trans`` (clipped by ``pack``)."""
    from .transcription import Grid

    form = trans.form
    cycle = start.cycle
    if stroke_theta is not None:
        cycle = cycle.rotated(stroke_start(cycle, stroke_theta))
    horizon = start.period_s / 2.0 if trans.half else start.period_s
    ratio = cycle.period_s / start.period_s
    times = trans.times(horizon)
    tc = times * ratio
    h = horizon / trans.N
    v_max = trans.form.bounds.reel_speed_max_m_s

    def sample(name, t):
        return cycle.at(name, t)

    theta = sample("theta", tc)
    theta_dot = ratio * sample("theta_dot", tc)
    if phys.boom:
        radius, radius_rate = np.full_like(tc, phys.boom_length_m), np.zeros_like(tc)
    else:
        radius = sample("length", tc)
        radius_rate = np.clip(ratio * sample("reel_speed", tc), -v_max, v_max)
    alpha = sample("alpha", tc)
    beta = np.unwrap(alpha + _inflow_angle(theta, theta_dot, radius, radius_rate, phys.wind_speed_m_s))
    energy = sample("energy", tc)
    values = {"theta": theta, "theta_dot": theta_dot, "length": radius, "reel_speed": radius_rate, "beta": beta,
              "energy": energy - energy[0], "mechanical_energy": energy - energy[0]}
    x = np.array([values[v.name] for v in form.states])
    starts = times[: -1: trans.d]
    ends = times[trans.d:: trans.d]
    mids = (starts + ends) / 2.0
    beta_at = lambda t: np.interp(t, times, beta)  # noqa: E731
    reel_at = lambda t: np.interp(t, times, radius_rate)  # noqa: E731
    controls = {
        "beta_rate": (beta_at(ends) - beta_at(starts)) / h,
        "alpha": sample("alpha", mids * ratio),
        "reel_speed": np.clip(ratio * sample("reel_speed", mids * ratio), -v_max, v_max),
        "reel_accel": (reel_at(ends) - reel_at(starts)) / h,
    }
    if any(v.name == "reel_command" for v in form.controls):
        controls["reel_command"] = reel_at(starts) + phys.winch.time_constant_s * controls["reel_accel"]
    u = np.array([np.clip(controls[v.name], v.lower, v.upper) for v in form.controls]) if form.nu \
        else np.zeros((0, trans.N))
    p = np.zeros(form.n_p)
    if form.n_p:
        b = np.median(beta[: trans.n_points - 1])
        p[0] = b - 2.0 * math.pi * math.ceil((b - math.pi) / (2.0 * math.pi))
    grid = Grid(horizon_s=horizon, p=p, x=x, u=u, z=np.zeros((form.nz, trans.d * trans.N)))
    if form.nz:
        shaft = trans.outputs(grid)["shaft_power"]
        colloc = [k * trans.d + r for k in range(trans.N) for r in range(1, trans.d + 1)]
        grid.z = np.maximum(shaft[colloc], 0.0)[None, :]
    return grid
