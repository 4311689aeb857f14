"""How closely a law that holds an angle of attack holds it: the tracking error over a run's samples.

The alpha-tracking law commands beta = alpha* + gamma; behind an actuator (lag, rate limit) the
angle of attack departs from alpha*, most at a phase's start, where alpha* or the reel speed steps.
Measured on the recorded samples of each phase under the law (the solver's steps and their dense
points), as ``Result.alpha_tracking``. docs/control.md, "Behind the actuator".
"""

from __future__ import annotations

import math

import numpy as np

TOLERANCE_DEG = 1.0  # the error a phase is settled within


def _fold(x):
    return (x + math.pi) % (2.0 * math.pi) - math.pi


def tracking_error(t, phase, alpha_rad, targets, tolerance_deg=TOLERANCE_DEG, continuous_beta=False):
    """The angle-of-attack tracking error over the phases that hold a target.

    Parameters
    ----------
    t : ndarray
        Sample times [s].
    phase : ndarray of int
        Phase index of each sample.
    alpha_rad : ndarray
        Angle of attack at each sample [rad].
    targets : dict
        {phase index: target angle of attack [rad]} of the phases under an alpha-tracking law.
    tolerance_deg : float
        The error a phase counts as settled within [deg].
    continuous_beta : bool
        Whether the bridle angle is continuous in time (a state behind an actuator): then ``error_floor_deg``.

    Returns
    -------
    dict or None
        ``error_max_deg``: the largest |alpha - alpha*| [deg]; ``error_rms_deg``: its root mean square over
        time [deg]; ``settle_max_s``: the longest time from a phase's start after which its error stays
        within the tolerance [s] (the phase's duration where it ends outside it); ``within_fraction``: the
        fraction of the time within it [-]; ``unsettled_phases``: phases that end outside it; ``phases``, and
        ``tolerance_deg``; ``error_floor_deg``: with ``continuous_beta``, half the largest jump of the error at a
        switch between two tracked phases [deg], a floor under ``error_max_deg`` that no law with a continuous
        bridle angle goes below on this trajectory (None without such a switch, or without ``continuous_beta``).
        None where no sample lies in such a phase.

    Notes
    -----
    The floor: alpha = beta - gamma, gamma the inflow angle. At a switch the reel speed and the target may step;
    gamma then jumps with the state's reel speed, whatever the law, while a continuous beta does not jump. The
    errors e- = alpha(t-) - alpha*_i and e+ = alpha(t+) - alpha*_i+1 then differ by the jump J = [alpha] - [alpha*]
    of the samples at the switch, so max(|e-|, |e+|) >= |J| / 2 (docs/control.md, "The tracking error").
    """
    err_max = 0.0
    sq = 0.0
    inside = 0.0
    total = 0.0
    settle = 0.0
    unsettled = 0
    counted = 0
    tol = math.radians(tolerance_deg)
    # each phase's samples as one slice of the samples sorted by phase (stable: in time within a phase), so that a
    # run of thousands of tracked phases (a replay in its tracking mode) is not searched once per phase
    order = np.argsort(phase, kind="stable")
    ids, starts, counts = np.unique(np.asarray(phase)[order], return_index=True, return_counts=True)
    where = {int(k): (int(a), int(a + n)) for k, a, n in zip(ids, starts, counts)}
    for i, target in targets.items():
        if i not in where:
            continue
        sel = order[where[i][0]:where[i][1]]
        ts = t[sel]
        e = np.abs(_fold(alpha_rad[sel] - target))
        counted += 1
        err_max = max(err_max, float(e.max()))
        if ts.size > 1:
            dt = np.diff(ts)
            sq += float(np.sum(0.5 * (e[1:] ** 2 + e[:-1] ** 2) * dt))
            inside += float(np.sum(dt[(e[1:] <= tol) & (e[:-1] <= tol)]))
            total += float(ts[-1] - ts[0])
        out = np.nonzero(e > tol)[0]
        if out.size:
            last = out[-1]
            if last == e.size - 1:
                unsettled += 1
                settle = max(settle, float(ts[-1] - ts[0]))
            else:
                settle = max(settle, float(ts[last + 1] - ts[0]))
    if counted == 0:
        return None
    floor = None
    if continuous_beta:
        for i, target in targets.items():
            after = targets.get(i + 1)
            if after is None or i not in where or i + 1 not in where:
                continue
            last, first = order[where[i][1] - 1], order[where[i + 1][0]]
            if t[first] != t[last]:  # the two phases' samples do not meet at one switch time
                continue
            jump = abs(_fold((alpha_rad[first] - alpha_rad[last]) - (after - target)))
            floor = max(floor or 0.0, 0.5 * math.degrees(jump))
    return {"tolerance_deg": float(tolerance_deg), "phases": counted, "error_max_deg": math.degrees(err_max),
            "error_floor_deg": floor,
            "error_rms_deg": math.degrees(math.sqrt(sq / total)) if total > 0 else math.degrees(err_max),
            "settle_max_s": settle, "within_fraction": inside / total if total > 0 else float(err_max <= tol),
            "unsettled_phases": unsettled}


def rate_deficit(t, beta_rad, rate_limit):
    """How far a bridle held to ``rate_limit`` must fall behind a commanded angle that turns faster.

    Parameters
    ----------
    t : ndarray
        Strictly increasing sample times of one phase [s] (the command continuous between them).
    beta_rad : ndarray
        The commanded bridle angle at each sample [rad] (unwrapped, or small steps).
    rate_limit : float
        The actuator's largest rate omega_max [rad s⁻¹], > 0.

    Returns
    -------
    (float, float, float)
        The command's largest |d beta / dt| [rad s⁻¹] between samples; the deficit D [rad], the largest
        integral of (s d beta / dt - omega_max) over an interval of the samples, for either sense s = +-1; the
        time the command turns faster than omega_max [s].

    Notes
    -----
    A bridle b with |b'| <= omega_max that follows a command c has an error e = b - c with
    e' = b' - c' <= omega_max - c', so e(a) - e(z) >= integral of (c' - omega_max) over any [a, z] (and
    e(z) - e(a) >= integral of (-c' - omega_max)). Over the interval where that integral is largest (the
    largest sum of a subarray: Kadane's scan, for each sense), |e(a) - e(z)| >= D, and
    max(|e(a)|, |e(z)|) >= D / 2, whatever the law: D / 2 is a floor under the largest error of any
    rate-limited bridle on this command's trajectory (docs/control.md, "Behind the actuator").
    """
    t = np.asarray(t, float)
    dt = np.diff(t)
    if not np.all(dt > 0.0):  # a repeated time would hide a step of the command between its two samples
        raise ValueError("rate_deficit: the sample times must increase strictly")
    rate = np.diff(np.asarray(beta_rad, float)) / dt
    if rate.size == 0:
        return 0.0, 0.0, 0.0
    best = 0.0
    for sense in (1.0, -1.0):
        run = 0.0
        for g in (sense * rate - rate_limit) * dt:
            run = max(0.0, run + g)
            best = max(best, run)
    return float(np.max(np.abs(rate))), float(best), float(np.sum(dt[np.abs(rate) > rate_limit]))
