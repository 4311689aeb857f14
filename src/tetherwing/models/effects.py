"""Containers of the effects beyond the thesis's idealisations; every default is neutral (the thesis).

``TetherLine`` (a tether with diameter, drag, mass, that can go slack), ``Winch`` (the drum and its
machine), ``BridleActuator`` (how fast the bridle angle can follow its law). Units in the names.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from ..errors import InputError
from ..physics.layout import TETHER_DRAG_DISTRIBUTED, TETHER_DRAG_LUMPED

INF = math.inf
DRAG_MODELS = {"distributed": TETHER_DRAG_DISTRIBUTED, "lumped": TETHER_DRAG_LUMPED}


@dataclass(frozen=True)
class TetherLine:
    """The tether beyond the massless, dragless rod that may push.

    Parameters
    ----------
    diameter_m : float
        d [m]; 0 gives no drag and no mass.
    drag_coefficient : float
        C_D,t of the tether's cross-flow [-] (about 1 for a cylinder; 0.958 in WinchModels/KiteModels).
    density_kg_m3 : float
        Material density [kg m⁻³] (Dyneema: 970 solid; 724 as a braided line in KiteModels).
    slack : bool
        The tether cannot push: it goes slack and snaps taut again (physics.modes).
    drag_model : str
        ``distributed``: the cross-flow drag of the straight line integrated along it, a moment about the ground
        station (physics.tether_drag); ``lumped``: the field's quarter rule, C_D,t d l / (4 S) added to the
        wing's drag coefficient along its apparent wind, kept for comparison.
    """

    diameter_m: float = 0.0
    drag_coefficient: float = 1.0
    density_kg_m3: float = 970.0
    slack: bool = False
    drag_model: str = "distributed"

    def __post_init__(self):
        if self.drag_model not in DRAG_MODELS:
            raise InputError(f"tether.drag_model: must be one of {', '.join(DRAG_MODELS)}")

    @property
    def line_density_kg_m(self):
        """mu = rho_t pi d^2 / 4 [kg m⁻¹]."""
        return self.density_kg_m3 * math.pi * self.diameter_m ** 2 / 4.0

    @property
    def neutral(self):
        return self.diameter_m == 0.0 and not self.slack


@dataclass(frozen=True)
class Winch:
    """Drum and machine of the ground station (physics.winch for the equations).

    Parameters
    ----------
    drum_radius_m : float
        r_d [m].
    inertia_kg_m2 : float
        J of drum, gearbox and machine at the drum [kg m²].
    max_torque_N_m, max_speed_m_s, max_power_W : float
        Limits of the machine (torque at the drum [N m], |reel speed| [m s⁻¹], power [W]); inf for none.
    speed_time_constant_s : float
        Speed control: l'' = (command - l') / this [s]; 0 for the thesis's prescribed reel speed.
    max_acceleration_m_s2 : float
        Speed control: |l''| limit [m s⁻²].
    generator_efficiency, motor_efficiency : float
        Electrical over mechanical power generating, mechanical over electrical motoring [-].
    viscous_friction_N_s_m, coulomb_friction_N : float
        Drum friction at the tether [N s m⁻¹, N].
    reel_out_control : str
        ``speed`` (the reel speed follows the phase's command), ``generator`` (torque control,
        tau = k_w omega) or ``tension`` (torque control, a tension set-point) in reel-out phases.
    generator_constant_N_m_s : float
        k_w of the generator law [N m s] (torque per drum angular velocity).
    tension_setpoint_N : float
        Machine force of the tension control [N].
    """

    drum_radius_m: float = 0.1615
    inertia_kg_m2: float = 0.0
    max_torque_N_m: float = INF
    max_speed_m_s: float = INF
    max_power_W: float = INF
    speed_time_constant_s: float = 0.0
    max_acceleration_m_s2: float = INF
    generator_efficiency: float = 1.0
    motor_efficiency: float = 1.0
    viscous_friction_N_s_m: float = 0.0
    coulomb_friction_N: float = 0.0
    reel_out_control: str = "speed"
    generator_constant_N_m_s: float = 0.0
    tension_setpoint_N: float = 0.0

    @property
    def dynamic(self):
        """The reel speed follows the drum's equation of motion (a state), not its command."""
        return self.speed_time_constant_s > 0.0 or self.reel_out_control != "speed"

    @property
    def lossless(self):
        return (self.generator_efficiency == 1.0 and self.motor_efficiency == 1.0
                and self.viscous_friction_N_s_m == 0.0 and self.coulomb_friction_N == 0.0)

    @property
    def limited(self):
        return not (math.isinf(self.max_torque_N_m) and math.isinf(self.max_speed_m_s)
                    and math.isinf(self.max_power_W))

    @property
    def neutral(self):
        return not self.dynamic and self.lossless and not self.limited

    @property
    def drum_mass_kg(self):
        """J / r_d^2: the drum's inertia as a mass of the reel motion [kg]."""
        return self.inertia_kg_m2 / self.drum_radius_m ** 2

    @property
    def force_limit_N(self):
        return self.max_torque_N_m / self.drum_radius_m

    @property
    def generator_gain_N_s_m(self):
        """k_w / r_d^2: the generator law as force per reel speed [N s m⁻¹]."""
        return self.generator_constant_N_m_s / self.drum_radius_m ** 2


@dataclass(frozen=True)
class BridleActuator:
    """How the bridle angle follows its law: a first-order lag with a rate limit (physics.actuator).

    Parameters
    ----------
    time_constant_s : float
        tau_beta [s]; 0: beta is its law's command at once (the thesis).
    max_rate_rad_s : float
        |d beta / dt| limit [rad s⁻¹]; inf for none.
    """

    time_constant_s: float = 0.0
    max_rate_rad_s: float = INF

    @property
    def neutral(self):
        return self.time_constant_s == 0.0


def added_mass_conflict(added_mass, actuator_time_constant_s, wind_steps):
    """Why a wing with added mass cannot fly this system, or None (the one statement of the rule).

    The added-mass force depends on the rate the chord turns at, theta' - beta' (physics.added_mass), and on the
    fluid's acceleration: a bridle angle that jumps at a phase switch, or a wind that steps, would be an impulse
    from the fluid, which the model does not represent.
    """
    if not added_mass:
        return None
    if actuator_time_constant_s == 0.0:
        return ("wing.added_mass needs the bridle actuator (actuator.time_constant_s > 0): the added-mass force "
                "depends on d beta/dt, and a bridle angle that jumps at a phase switch would be an impulse")
    if wind_steps:
        return ("wing.added_mass cannot fly in wind.model steps: a step of the wind would be an impulse from the "
                "fluid; use ramps")
    return None
