"""States, controls, bounds and constraints of one periodic problem, as CasADi Functions of (x, u, z, p).

The states are theta, theta' and, for the tethered wing, l; then l' where it is a state (a bound on l''
or a speed-loop winch), beta where its rate is the control, and the energy E (the electrical energy
where a winch is modelled, with the mechanical energy E_m beside it). The controls are the bridle rate
beta' (or alpha) and the reel speed l' (or l'', or the speed loop's command). The algebraic variable
P_gen (generated shaft power) exists where the electrical power's two efficiencies need it
(``terms.electrical_power``). Every variable has a scale (the NLP sees x / scale, of order 1) and, in the
half period, a mirror sign (theta, theta', beta, the bridle rate and alpha change sign, the rest not).

Path constraints hold at every collocation point and at every interval's start (with that interval's
control): the tension (at the drum T_0 and, on a massive line, at the wing T_l: the tension along the line
is concave, so that its least value is min(T_0, T_l) and both ends bound it), the angle of attack, the speed
loop's acceleration and the machine's force and power; P_gen >= P_shaft at the collocation points.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .backend import ca
from .model import boom_motion, tether_motion, winch_power, wing_flow

INF = math.inf


@dataclass(frozen=True)
class Variable:
    """One state, control, algebraic variable or parameter: name, scale, bounds (SI) and mirror sign."""

    name: str
    scale: float
    lower: float = -INF
    upper: float = INF
    mirror: float = 1.0


@dataclass(frozen=True)
class Constraint:
    """One path constraint: name, bounds (SI) and scale."""

    name: str
    lower: float
    upper: float
    scale: float


class Formulation:
    """The continuous problem (see the module docstring).

    Parameters
    ----------
    phys : OcpPhysics
    bounds : Bounds
    settings : OcpSettings
    section : callable
        alpha [rad] -> (c_l, c_d) as CasADi expressions (the smooth polar).
    scales : dict
        Nominal magnitudes: ``theta_dot`` [rad s⁻¹], ``length`` [m], ``power`` [W], ``force`` [N], ``period`` [s].
    """

    def __init__(self, phys, bounds, settings, section, scales):
        self.phys = phys
        self.bounds = bounds
        self.settings = settings
        b = bounds
        tether = not phys.boom
        winch = phys.winch
        self.tether = tether
        self.electrical = tether and winch.modelled
        if tether:
            if winch.dynamic:
                self.reel = "command"
            elif settings.reel_control == "acceleration" or (settings.reel_control == "auto" and (
                    not math.isinf(b.reel_accel_max_m_s2) or not math.isinf(b.tension_min_N))):
                # a jump of l' between intervals takes an impulse m dl' of tension that no bound on T sees (a jump
                # up needs the tether to push): where T is bounded below, l' is a state and T carries its -m l''
                self.reel = "acceleration"
            else:
                self.reel = "speed"
        else:
            self.reel = None
        self.beta_control = settings.beta_control
        w_scale = scales["theta_dot"]
        v_scale = b.reel_speed_max_m_s if tether and not math.isinf(b.reel_speed_max_m_s) else 10.0
        a_scale = b.reel_accel_max_m_s2 if tether and not math.isinf(b.reel_accel_max_m_s2) else 10.0
        e_scale = scales["power"] * scales["period"]
        th = b.theta_max_rad
        states = [Variable("theta", 1.0, -th, th, -1.0), Variable("theta_dot", w_scale, mirror=-1.0)]
        if tether:
            states.append(Variable("length", scales["length"], b.length_min_m, b.length_max_m))
            if self.reel in ("acceleration", "command"):
                states.append(Variable("reel_speed", v_scale, -b.reel_speed_max_m_s, b.reel_speed_max_m_s))
        if self.beta_control == "rate":
            states.append(Variable("beta", 1.0, -4.0 * math.pi, 4.0 * math.pi, -1.0))
        states.append(Variable("energy", e_scale))
        if self.electrical:
            states.append(Variable("mechanical_energy", e_scale))
        controls = []
        if self.beta_control == "rate":
            r = b.beta_rate_max_rad_s
            controls.append(Variable("beta_rate", r if not math.isinf(r) else 1.0, -r, r, -1.0))
        elif self.beta_control == "alpha":
            controls.append(Variable("alpha", b.alpha_max_rad, -b.alpha_max_rad, b.alpha_max_rad, -1.0))
        if self.reel == "speed":
            controls.append(Variable("reel_speed", v_scale, -b.reel_speed_max_m_s, b.reel_speed_max_m_s))
        elif self.reel == "acceleration":
            controls.append(Variable("reel_accel", a_scale, -b.reel_accel_max_m_s2, b.reel_accel_max_m_s2))
        elif self.reel == "command":
            controls.append(Variable("reel_command", v_scale, -b.reel_speed_max_m_s, b.reel_speed_max_m_s))
        algebraics = [Variable("generated_power", scales["power"], 0.0, INF)] if self.electrical else []
        parameters = [Variable("beta_stroke", 1.0, -math.pi, math.pi, -1.0)] if self.beta_control == "stroke" else []
        self.states, self.controls, self.algebraics, self.parameters = states, controls, algebraics, parameters
        self.section = section
        self._build(scales)

    # -- names ---------------------------------------------------------------------------------------------------
    @staticmethod
    def _index(variables):
        return {v.name: k for k, v in enumerate(variables)}

    @property
    def nx(self):
        return len(self.states)

    @property
    def nu(self):
        return len(self.controls)

    @property
    def nz(self):
        return len(self.algebraics)

    @property
    def n_p(self):
        return len(self.parameters)

    def periodic_states(self):
        """States that the periodicity constrains (all but the energies), with their mirror signs."""
        return [(k, v.mirror) for k, v in enumerate(self.states) if "energy" not in v.name]

    # -- the model -----------------------------------------------------------------------------------------------
    def _quantities(self, x, u, z, p, exact_generated=False):
        """Every physical quantity at (x, u, z, p) as a dict of expressions."""
        phys = self.phys
        xi, ui = self._index(self.states), self._index(self.controls)
        theta, theta_dot = x[xi["theta"]], x[xi["theta_dot"]]
        out = {"theta": theta, "theta_dot": theta_dot}
        beta = alpha = None
        beta_rate = 0.0
        if self.beta_control == "rate":
            beta = x[xi["beta"]]
            beta_rate = u[ui["beta_rate"]]
            out["beta_rate"] = beta_rate
        elif self.beta_control == "alpha":
            alpha = u[ui["alpha"]]
        else:
            beta = p[0]
        if not self.tether:
            flow = wing_flow(phys, self.section, theta, theta_dot, phys.boom_length_m, 0.0, beta=beta, alpha=alpha)
            motion = boom_motion(phys, flow, theta, theta_dot, flow["beta"], beta_rate)
            out.update(length=ca.SX(phys.boom_length_m), reel_speed=ca.SX(0.0), reel_accel=ca.SX(0.0))
            out.update(flow)
            out.update(theta_ddot=motion["theta_ddot"], tension=motion["tension"], power=motion["power"])
            out["objective_power"] = motion["power"]
            return out
        length = x[xi["length"]]
        if self.reel == "speed":
            l_dot, l_ddot = u[ui["reel_speed"]], ca.SX(0.0)
        elif self.reel == "acceleration":
            l_dot, l_ddot = x[xi["reel_speed"]], u[ui["reel_accel"]]
        else:
            l_dot = x[xi["reel_speed"]]
            command = u[ui["reel_command"]]
            l_ddot = (command - l_dot) / phys.winch.time_constant_s
            out["reel_command"] = command
        flow = wing_flow(phys, self.section, theta, theta_dot, length, l_dot, beta=beta, alpha=alpha)
        motion = tether_motion(phys, flow, theta, theta_dot, length, l_dot, l_ddot, flow["beta"], beta_rate)
        out.update(flow)
        out.update(length=length, reel_speed=l_dot, reel_accel=l_ddot, theta_ddot=motion["theta_ddot"],
                   tension=motion["tension"], power=motion["power"], tension_wing=motion["tension_wing"],
                   least_tension=ca.fmin(motion["tension"], motion["tension_wing"]),
                   tether_drag_moment=motion["drag_moment"])
        if self.electrical:
            shaft = winch_power(phys.winch, motion["tension"], l_dot, l_ddot, ca.SX(0.0))["shaft_power"]
            generated = ca.fmax(shaft, 0.0) if exact_generated else z[0]
            w = winch_power(phys.winch, motion["tension"], l_dot, l_ddot, generated)
            out.update(machine_force=w["machine_force"], shaft_power=w["shaft_power"],
                       electrical_power=w["electrical_power"], winch_loss=w["loss"], generated_power=generated)
            out["objective_power"] = w["electrical_power"]
        else:
            out["objective_power"] = motion["power"]
        return out

    def _build(self, scales):
        x = ca.SX.sym("x", self.nx)
        u = ca.SX.sym("u", self.nu)
        z = ca.SX.sym("z", self.nz)
        p = ca.SX.sym("p", self.n_p)
        q = self._quantities(x, u, z, p)
        xi = self._index(self.states)
        rates = [None] * self.nx
        rates[xi["theta"]] = q["theta_dot"]
        rates[xi["theta_dot"]] = q["theta_ddot"]
        if self.tether:
            rates[xi["length"]] = q["reel_speed"]
            if "reel_speed" in xi:
                rates[xi["reel_speed"]] = q["reel_accel"]
        if "beta" in xi:
            rates[xi["beta"]] = q["beta_rate"]
        rates[xi["energy"]] = q["objective_power"]
        if self.electrical:
            rates[xi["mechanical_energy"]] = q["power"]
        self.f = ca.Function("f", [x, u, z, p], [ca.vertcat(*rates)], ["x", "u", "z", "p"], ["xdot"])
        b = self.bounds
        cons, exprs = [], []
        if self.tether and not (math.isinf(b.tension_min_N) and math.isinf(b.tension_max_N)):
            cons.append(Constraint("tension", b.tension_min_N, b.tension_max_N, scales["force"]))
            exprs.append(q["tension"])
            if self.phys.line_density_kg_m > 0.0:  # T(s) is concave along a massive line: both ends bound it
                cons.append(Constraint("tension_wing", b.tension_min_N, b.tension_max_N, scales["force"]))
                exprs.append(q["tension_wing"])
        if self.beta_control != "alpha":
            cons.append(Constraint("alpha", -b.alpha_max_rad, b.alpha_max_rad, b.alpha_max_rad))
            exprs.append(q["alpha"])
        if self.reel == "command" and not math.isinf(b.reel_accel_max_m_s2):
            cons.append(Constraint("reel_accel", -b.reel_accel_max_m_s2, b.reel_accel_max_m_s2,
                                   b.reel_accel_max_m_s2))
            exprs.append(q["reel_accel"])
        if self.electrical and not math.isinf(b.force_limit_N):
            cons.append(Constraint("machine_force", -b.force_limit_N, b.force_limit_N, b.force_limit_N))
            exprs.append(q["machine_force"])
        if self.electrical and not math.isinf(b.power_limit_W):
            cons.append(Constraint("machine_power", -b.power_limit_W, b.power_limit_W, b.power_limit_W))
            exprs.append(q["shaft_power"])
        self.path_constraints = cons
        self.path = ca.Function("path", [x, u, p], [ca.vertcat(*[e / c.scale for e, c in zip(exprs, cons)])])
        if self.electrical:
            self.algebraic_constraints = [Constraint("generated_above_shaft", 0.0, INF, scales["power"])]
            self.path_z = ca.Function("path_z", [x, u, z, p], [(q["generated_power"] - q["shaft_power"])
                                                              / scales["power"]])
        else:
            self.algebraic_constraints = []
            self.path_z = None
        exact = self._quantities(x, u, z, p, exact_generated=True)
        self.output_names = [k for k in OUTPUTS if k in exact]
        self.outputs = ca.Function("outputs", [x, u, z, p], [ca.vertcat(*[exact[k] for k in self.output_names])])


# quantities reported on the grid (those a configuration has)
OUTPUTS = ("theta", "theta_dot", "theta_ddot", "length", "reel_speed", "reel_accel", "reel_command", "beta",
           "beta_rate", "alpha", "gamma", "speed", "c_l", "c_d", "lift", "drag", "tension", "tension_wing",
           "least_tension", "tether_drag_moment", "power", "machine_force", "shaft_power", "electrical_power",
           "winch_loss", "objective_power")


def scale_vector(variables):
    return np.array([v.scale for v in variables], dtype=float)
