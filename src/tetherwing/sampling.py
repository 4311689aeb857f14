"""The time series on a fixed output interval, from the integrator's own dense output.

Both engines record, for every accepted step, ``dense_points`` samples of the dense output at equal
fractions of the step and the state at its end (``engines/compiled/phase.py``,
``engines/scipy_engine.py``). DOP853's dense output is one polynomial of degree 7 in time per step
(RK45's of degree 4), so with ``DENSE_POINTS = 6`` the step's two ends and its six inner samples are
eight equally spaced nodes of that polynomial, and the interpolating polynomial through them *is* the
dense output: evaluating it anywhere in the step gives what the engine's ``dense_eval`` would have
given there, up to rounding (``tests/test_timeseries.py`` checks 1e-12 against samples the engine
evaluated itself). A fixed grid ``t0 + k dt`` is therefore as accurate as the integration, with no
interpolation error of its own and no engine change.

Where the recording restarts at an instant (a phase boundary, a mode event's reset, a smooth piece of
the scipy engine), the rows share a time; a grid instant there takes the state *after* it (the phase
that starts there), except the run's very last instant, which belongs to the last phase.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from .errors import InputError, shown

DENSE_POINTS = 6          # inner samples per step: with the two ends, the 8 nodes of a degree-7 polynomial
MIN_DT_S = 1e-6           # the finest interval accepted [s]
MAX_DT_S = 1e6            # the coarsest [s]
MAX_SAMPLES = 5_000_000   # rows of a resampled time series (about 1.2 GB at 30 columns)


def check_dt(dt, flag="--dt"):
    """``dt`` as a float in [MIN_DT_S, MAX_DT_S], or an InputError naming ``flag`` and the range."""
    try:
        value = float(dt)
    except (TypeError, ValueError):
        raise InputError(f"{flag}: expected a number of seconds in [{MIN_DT_S:g}, {MAX_DT_S:g}], got {shown(dt)}") \
            from None
    if not (math.isfinite(value) and MIN_DT_S <= value <= MAX_DT_S):
        raise InputError(f"{flag}: {value:g} s is out of range; expected a number of seconds in "
                         f"[{MIN_DT_S:g}, {MAX_DT_S:g}]")
    return value


class DenseOutput:
    """The engine's dense output rebuilt from its recorded samples: one polynomial per step.

    Parameters
    ----------
    t, y, phase : ndarray
        The recorded samples (``EngineOutput.samples_t``, ``samples_y``, ``samples_phase``), recorded with
        ``dense_points`` inner samples per step.
    dense_points : int
        Inner samples per step (``SolverOptions.dense_points``); at least the dense output's degree
        minus one (6 for DOP853).
    """

    def __init__(self, t, y, phase, dense_points=DENSE_POINTS):
        t = np.asarray(t, dtype=float)
        y = np.asarray(y, dtype=float)
        phase = np.asarray(phase).astype(np.int64)
        k = int(dense_points)
        m = k + 2  # nodes per step
        starts, ends, first_row, phases = [], [], [], []
        bounds = np.flatnonzero(np.diff(phase)) + 1
        for a, b in zip(np.concatenate([[0], bounds]), np.concatenate([bounds, [t.size]])):
            j = a
            while j < b - 1:
                tt = t[j:j + m]
                h = tt[-1] - tt[0] if tt.size == m else -1.0
                expected = tt[0] + h * np.arange(tt.size) / (m - 1)
                ok = h > 0 and np.all(np.abs(tt - expected) <= 1e-9 * h + 4e-16 * abs(tt[-1]))
                if not ok:
                    if t[j + 1] == t[j]:  # a restart at the same instant: the later row starts the next step
                        j += 1
                        continue
                    raise ValueError(f"the recorded samples of phase {phase[a]} do not come in steps of {k} "
                                     f"equally spaced inner samples (rows {j}..{min(j + m, b) - 1}): recorded "
                                     "with another dense_points?")
                starts.append(tt[0])
                ends.append(tt[-1])
                first_row.append(j)
                phases.append(phase[a])
                j += m - 1
        self.t0 = np.array(starts)
        self.t1 = np.array(ends)
        self.rows = np.array(first_row, dtype=np.int64)
        self.phase = np.array(phases, dtype=np.int64)
        self.nodes = m
        self.y = y
        # the nodes where the engine evaluated its dense output: the recorded (rounded) times, so that the rounding
        # of the sample times does not become an interpolation error (|y'| ulp(t), 1e-13 in a 5e-5 s step at 64 s)
        idx = self.rows[:, None] + np.arange(m)[None, :]
        h = (self.t1 - self.t0)[:, None]
        self.x = (t[idx] - self.t0[:, None]) / h if self.rows.size else np.zeros((0, m))
        # a step of a few ulp (an event just past a step's end) has nodes whose recorded times round onto each
        # other: its interpolant takes them at their exact places, equally spaced (its states agree to rounding)
        flat = ~np.all(np.diff(self.x, axis=1) > 0.0, axis=1)
        self.x[flat] = np.linspace(0.0, 1.0, m)
        diff = self.x[:, :, None] - self.x[:, None, :]
        diff[:, np.arange(m), np.arange(m)] = 1.0
        self.w = 1.0 / diff.prod(axis=2)   # barycentric weights of each step's nodes
        self.t_first = float(t[0]) if t.size else math.nan
        self.t_last = float(t[-1]) if t.size else math.nan

    def step_of(self, times):
        """Index of the step that holds each time (the later step at a shared instant)."""
        s = np.searchsorted(self.t0, times, side="right") - 1
        return np.clip(s, 0, self.t0.size - 1)

    def __call__(self, times):
        """(states (n, n_state), phase index (n,)) at ``times`` inside the recorded span."""
        times = np.asarray(times, dtype=float)
        s = self.step_of(times)
        h = self.t1[s] - self.t0[s]
        x = (times - self.t0[s]) / h
        idx = self.rows[s][:, None] + np.arange(self.nodes)[None, :]
        values = self.y[idx]                                   # (n, nodes, n_state)
        d = x[:, None] - self.x[s]                             # (n, nodes)
        on = d == 0.0
        d[on] = 1.0
        c = self.w[s] / d
        out = np.einsum("nj,njs->ns", c, values) / c.sum(axis=1)[:, None]
        hit = on.any(axis=1)
        if hit.any():  # exactly on a node: its value, not 0/0
            out[hit] = values[hit, np.argmax(on[hit], axis=1)]
        return out, self.phase[s]


def grid(t_first, t_last, dt):
    """t_first + k dt for k = 0, 1, ... up to t_last (t_last itself where it is within 1e-9 dt of the grid)."""
    span = t_last - t_first
    n = int(math.floor(span / dt * (1.0 + 1e-12) + 1e-9)) + 1
    if n > MAX_SAMPLES:
        raise InputError(f"--dt {dt:g}: gives {n} samples over the run's {span:.6g} s, more than the limit of "
                         f"{MAX_SAMPLES}; expected --dt >= {span / (MAX_SAMPLES - 1):.3g} s for this run")
    return t_first + dt * np.arange(n)


def resample(out, dt, dense_points=DENSE_POINTS):
    """A copy of the EngineOutput ``out`` whose samples are the fixed grid ``t0 + k dt`` over the recorded span."""
    dense = DenseOutput(out.samples_t, out.samples_y, out.samples_phase, dense_points)
    times = grid(dense.t_first, dense.t_last, dt)
    y, phase = dense(times)
    if times.size and times[-1] == dense.t_last:  # the run's last instant is its last phase's
        phase[-1] = int(np.asarray(out.samples_phase)[-1])
    return dataclasses.replace(out, samples_t=times, samples_y=y, samples_phase=phase.astype(float))
