"""The numbers of a scenario's system that the optimal-control model reads, in SI units (no CasADi here).

The symbolic model (``model``, ``terms``) is written from the same equations as ``tetherwing.physics`` and
reads its parameters from here, taken from the same objects the simulator's parameter vector is filled from
(``models.systems``), so that both see the same wing, wind and winch.

Which effects the model has: the thesis's (ideal) tethered wing and rigid boom, and the ground station's
winch (a speed-controlled drum with inertia, friction, speed, acceleration, torque and power limits and
efficiencies; ``physics.winch``). A tether that cannot push enters as the bound T >= T_min, a bridle actuator
as the bound on the bridle rate (its lag is not modelled). The tether's drag and mass and the wing's added
mass are not in the symbolic model yet: their equations are being corrected in ``physics.realistic``, and a
scenario with them on is refused in one line (``unsupported_effects``) rather than solved with other physics
than the simulator's.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from ..errors import InputError
from ..physics.layout import SYSTEM_BOOM, SYSTEM_TETHER


@dataclass(frozen=True)
class WinchParameters:
    """The drum and its machine (``physics.winch``), forces at the tether.

    Attributes
    ----------
    drum_mass_kg : float
        J / r_d^2 [kg].
    time_constant_s : float
        Speed loop tau_w [s]: l'' = (command - l') / tau_w; 0: the reel speed is the command itself.
    force_limit_N, speed_limit_m_s, power_limit_W, accel_limit_m_s2 : float
        Machine force [N], |l'| [m s⁻¹], machine power [W] and |l''| [m s⁻²] limits (inf: none).
    generator_efficiency, motor_efficiency : float
        eta_g, eta_m [-].
    viscous_N_s_m, coulomb_N : float
        Drum friction F_f = c_v l' + F_c s(l') [N s m⁻¹, N].
    """

    drum_mass_kg: float = 0.0
    time_constant_s: float = 0.0
    force_limit_N: float = math.inf
    speed_limit_m_s: float = math.inf
    power_limit_W: float = math.inf
    accel_limit_m_s2: float = math.inf
    generator_efficiency: float = 1.0
    motor_efficiency: float = 1.0
    viscous_N_s_m: float = 0.0
    coulomb_N: float = 0.0

    @property
    def dynamic(self):
        """The reel speed is a state following the speed loop (tau_w > 0)."""
        return self.time_constant_s > 0.0

    @property
    def lossless(self):
        return (self.generator_efficiency == 1.0 and self.motor_efficiency == 1.0 and self.viscous_N_s_m == 0.0
                and self.coulomb_N == 0.0)

    @property
    def modelled(self):
        """Anything beyond the thesis's prescribed reel speed: the objective is then the electrical power."""
        return self.dynamic or not self.lossless or not math.isinf(self.force_limit_N) \
            or not math.isinf(self.power_limit_W)


@dataclass(frozen=True)
class OcpPhysics:
    """Parameters of the wing, the wind and the system [SI].

    Attributes
    ----------
    kind : int
        ``SYSTEM_TETHER`` or ``SYSTEM_BOOM`` (``physics.layout``).
    wind_speed_m_s, density_kg_m3 : float
        V_inf [m s⁻¹] and rho [kg m⁻³].
    area_m2, aspect_ratio, span_efficiency, lift_factor : float
        S [m²], AR [-], e [-] and the lift-slope factor f of Eq. 2.9 [-] (1 when off).
    wing_mass_kg : float
        m [kg].
    boom_length_m, inertia_kg_m2, generator_constant_N_m_s : float
        The rigid boom's l_b [m], I_boom + I_kite [kg m²] and k_gen [N m s] (0 for the tethered wing).
    winch : WinchParameters
    actuator_rate_rad_s : float
        The bridle actuator's rate limit [rad s⁻¹] (inf: none, or no actuator).
    slack : bool
        The scenario's tether cannot push.
    """

    kind: int
    wind_speed_m_s: float
    density_kg_m3: float
    area_m2: float
    aspect_ratio: float
    span_efficiency: float
    lift_factor: float
    wing_mass_kg: float
    boom_length_m: float = 0.0
    inertia_kg_m2: float = 0.0
    generator_constant_N_m_s: float = 0.0
    winch: WinchParameters = WinchParameters()
    actuator_rate_rad_s: float = math.inf
    slack: bool = False

    @property
    def boom(self):
        return self.kind == SYSTEM_BOOM


def unsupported_effects(system):
    """Names of the scenario's effects that the symbolic model does not have (see the module docstring)."""
    out = []
    tether = getattr(system, "tether", None)
    if tether is not None and tether.diameter_m > 0.0:
        if tether.drag_coefficient > 0.0:
            out.append("tether drag (tether.diameter_m > 0)")
        if tether.line_density_kg_m > 0.0:
            out.append("tether mass (tether.diameter_m > 0)")
    if system.wing.added_mass:
        out.append("added mass (wing.added_mass)")
    if not system.wind.steady:
        out.append("a varying wind (wind.model)")
    winch = getattr(system, "winch", None)
    if winch is not None and winch.reel_out_control != "speed":
        out.append(f"torque-controlled reel-out (winch.reel_out_control = {winch.reel_out_control})")
    return out


def physics_of(system):
    """``OcpPhysics`` of a built system (``Scenario.build().system``).

    Raises
    ------
    InputError
        One line naming the effects the optimal-control model does not have yet.
    """
    missing = unsupported_effects(system)
    if missing:
        raise InputError("optimal-control: the symbolic model does not have " + ", ".join(missing)
                         + " yet; switch them off (e.g. --set tether.diameter_m=0) or use a scenario without them")
    wing, wind = system.wing, system.wind
    common = dict(wind_speed_m_s=float(wind.speed_m_s), density_kg_m3=float(wind.density_kg_m3),
                  area_m2=float(wing.area_m2), aspect_ratio=float(wing.aspect_ratio),
                  span_efficiency=float(wing.span_efficiency), lift_factor=float(wing.lift_factor),
                  wing_mass_kg=float(wing.mass_kg), actuator_rate_rad_s=float(system.actuator.max_rate_rad_s))
    if system.kind == SYSTEM_BOOM:
        return OcpPhysics(kind=SYSTEM_BOOM, boom_length_m=float(system.boom_length_m),
                          inertia_kg_m2=float(system.inertia_kg_m2),
                          generator_constant_N_m_s=float(system.generator_constant_N_m_s), **common)
    w = system.winch
    winch = WinchParameters(drum_mass_kg=float(w.drum_mass_kg), time_constant_s=float(w.speed_time_constant_s),
                            force_limit_N=float(w.force_limit_N), speed_limit_m_s=float(w.max_speed_m_s),
                            power_limit_W=float(w.max_power_W), accel_limit_m_s2=float(w.max_acceleration_m_s2),
                            generator_efficiency=float(w.generator_efficiency),
                            motor_efficiency=float(w.motor_efficiency), viscous_N_s_m=float(w.viscous_friction_N_s_m),
                            coulomb_N=float(w.coulomb_friction_N))
    return OcpPhysics(kind=SYSTEM_TETHER, winch=winch, slack=bool(system.tether.slack), **common)
