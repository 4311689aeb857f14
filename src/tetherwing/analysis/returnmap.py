"""Return maps of the thesis's schedules: cycle to cycle (rigid boom), set to set (tethered wing)."""

from __future__ import annotations

import dataclasses

import numpy as np

from ..control import Schedule
from ..errors import InputError
from ..models import InitialState
from ..simulation import simulate


class ReturnMap:
    """x -> P(x) on a Poincare section of a repeating schedule.

    Rigid boom: the section is theta = 0 at the start of a cycle, x = (theta',).
    Tethered wing (sets): the section is l = l_0 at the end of a retraction, x = (theta, theta').
    """

    def __init__(self, scenario, engine="compiled", rtol=1e-12):
        built = scenario.build()
        self.scenario = scenario
        self.system = built.system
        self.engine = engine
        self.solver = dataclasses.replace(built.solver, rtol=rtol, atol=rtol, thesis_samples=2)
        sched = built.schedule
        if sched.name == "half-cycle":
            raise InputError("the half-cycle schedule does not repeat: there is no return map (not periodic by "
                             "construction)")
        seg = sched.segments[1] if sched.name == "boom-cycle" and len(sched.segments) > 1 else sched.segments[0]
        self.unit = Schedule(sched.name, sched.phases[seg.first:seg.last + 1],
                             (dataclasses.replace(seg, first=0, last=seg.last - seg.first),))
        self.kind = sched.name
        if self.kind == "boom-cycle":
            self.length = self.system.boom_length_m
            self.names = ["theta_dot_rad_s"]
            self.scales = np.array([0.05])
        else:
            self.length = built.initial.length_m
            self.names = ["theta_rad", "theta_dot_rad_s"]
            self.scales = np.array([1.0, 0.1])
        self.initial = built.initial
        self.evaluations = 0

    def start(self, x, length=None):
        length = self.length if length is None else length
        if self.kind == "boom-cycle":
            return InitialState(0.0, float(x[0]), length)
        return InitialState(float(x[0]), float(x[1]), length)

    def run(self, x, length=None):
        self.evaluations += 1
        return simulate(self.system, self.unit, self.start(x, length), engine=self.engine, solver=self.solver,
                        record=False)

    def section(self, result):
        """Coordinates of the state at the end of one cycle or set."""
        if not result.completed:
            f = result.failure
            raise ValueError(f"the cycle or set from this state does not complete: {f.message}")
        last = result.phases[-1]
        if self.kind == "boom-cycle":
            return np.array([last.theta_dot_end_rad_s])
        return np.array([np.radians(last.theta_end_deg), last.theta_dot_end_rad_s])

    def __call__(self, x):
        return self.section(self.run(x))

    def first_section(self):
        """Where the preset's own run first crosses the section (the start for Newton)."""
        sched = self.scenario.build().schedule
        res = simulate(self.system, Schedule(sched.name, sched.phases[:sched.segments[0].last + 1],
                                             sched.segments[:1]), self.initial, engine=self.engine,
                       solver=self.solver, record=False)
        if self.kind == "boom-cycle":
            # the lead-in ends on the section theta = 0
            return np.array([res.phases[0].theta_dot_end_rad_s])
        return self.section(res)
