"""Sizing a realistic tethered wing's tether and ground station by rules, from a published ground station.

A ground station is sized for the force and speed it must deliver. The rule (docs/realistic.md,
"Sizing the realistic system"; ``scripts/size_realistic.py`` writes the presets from it):

1. **Operating tension.** The wing's tension at its ideal operation: Loyd's crosswind optimum with the
   tether's drag at the design length l_d (reeling out at a third of the wind, the apparent wind
   2/3 V C_L / C_D,eff), T_op = (2/9) rho S V^2 C_L^3 / C_D,eff^2 with C_D,eff = C_D + C_D,t d l_d / (4 S)
   at the angle of attack that maximises C_L^3 / C_D,eff^2.
2. **Rated force.** F_r = SF T_op, SF the design safety factor over the quasi-steady tension (peaks of the
   stroke, gusts).
3. **Tether.** The diameter that carries F_r at the working stress of the reference tether (the TU Delft
   line: 4 mm of Dyneema for its 4 kN rated force, 318 MPa): d = sqrt(4 F_r / (pi sigma_w)). Since d sets
   the tether's drag, steps 1-3 are iterated to their fixed point.
4. **Ground station.** Scaled from the reference with the rated force F_r and the rated speed v_r (the
   fastest reel speed the schedule asks for), keeping its ratios: Coulomb friction F_c / F_r, viscous
   friction c_v v_r / F_r, power P_r / (F_r v_r), the mechanical time constant M v_r / F_r (M = J / r_d^2,
   the inertia at the tether), the drum radius per tether diameter r_d / d, the torque limit F_r r_d.

The reference is the TU Delft 20 kW ground station (Fechner, van der Vlugt, Schreuder, Schmehl 2015,
*Dynamic model of a pumping kite power system*, Renewable Energy 83; WinchModels.jl and KiteModels.jl
settings): rated force 4000 N, 8 m/s, 20 kW nominal, drum 0.1615 m, gearbox 6.2, motor inertia
0.204 kg m^2 (300.7 kg at the tether), Coulomb friction 122 N, viscous friction 30.6 N s/m, a 4 mm tether.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from ..physics import loyd_power


@dataclass(frozen=True)
class GroundStationReference:
    """A published ground station whose ratios a smaller or larger one keeps (SI units)."""

    name: str = "TU Delft 20 kW (Fechner et al. 2015; WinchModels.jl)"
    rated_force_N: float = 4000.0
    rated_speed_m_s: float = 8.0
    rated_power_W: float = 20000.0
    drum_radius_m: float = 0.1615
    drum_mass_kg: float = 0.204 * 6.2 ** 2 / 0.1615 ** 2   # J / r_d^2 at the tether: 300.7 kg
    coulomb_friction_N: float = 122.0
    viscous_friction_N_s_m: float = 30.6
    tether_diameter_m: float = 0.004

    @property
    def working_stress_Pa(self):
        """The tether's stress at the rated force [Pa]: 318 MPa for 4 kN on 4 mm."""
        return self.rated_force_N / (math.pi * self.tether_diameter_m ** 2 / 4.0)

    @property
    def time_constant_s(self):
        """M v_r / F_r: how long the rated force takes to bring the drum to the rated speed [s] (0.60 s)."""
        return self.drum_mass_kg * self.rated_speed_m_s / self.rated_force_N


DELFT = GroundStationReference()


@dataclass(frozen=True)
class Sizing:
    """A tether and ground station sized by the rule of this module (units in the names)."""

    design_length_m: float
    safety_factor: float
    operating_tension_N: float
    rated_force_N: float
    rated_speed_m_s: float
    tether_diameter_m: float
    drum_radius_m: float
    drum_mass_kg: float
    max_power_W: float
    coulomb_friction_N: float
    viscous_friction_N_s_m: float
    loyd_alpha_rad: float
    loyd_power_W: float
    iterations: int

    def scenario_updates(self):
        """The tether and winch keys of a scenario with this sizing (the rest of the winch stays as it is)."""
        return {"tether.diameter_m": self.tether_diameter_m,
                "winch.drum_radius_m": self.drum_radius_m,
                "winch.inertia_kg_m2": self.drum_mass_kg * self.drum_radius_m ** 2,
                "winch.max_torque_N_m": self.rated_force_N * self.drum_radius_m,
                "winch.max_speed_m_s": self.rated_speed_m_s,
                "winch.max_power_W": self.max_power_W,
                "winch.coulomb_friction_N": self.coulomb_friction_N,
                "winch.viscous_friction_N_s_m": self.viscous_friction_N_s_m}


def tether_diameter(force_N, reference=DELFT):
    """The tether diameter that carries ``force_N`` [N] at the reference's working stress [m]."""
    return math.sqrt(4.0 * force_N / (math.pi * reference.working_stress_Pa))


def ground_station(force_N, speed_m_s, diameter_m, reference=DELFT):
    """A ground station rated ``force_N`` [N] and ``speed_m_s`` [m s⁻¹] for a tether of ``diameter_m`` [m], with
    the reference's ratios: {drum_radius_m, drum_mass_kg, max_power_W, coulomb_friction_N, viscous_friction_N_s_m}
    (at the reference's own rating, the reference itself)."""
    ref = reference
    return {"drum_radius_m": ref.drum_radius_m / ref.tether_diameter_m * diameter_m,
            "drum_mass_kg": ref.time_constant_s * force_N / speed_m_s,
            "max_power_W": ref.rated_power_W / (ref.rated_force_N * ref.rated_speed_m_s) * force_N * speed_m_s,
            "coulomb_friction_N": ref.coulomb_friction_N / ref.rated_force_N * force_N,
            "viscous_friction_N_s_m": ref.viscous_friction_N_s_m * ref.rated_speed_m_s / ref.rated_force_N
            * force_N / speed_m_s}


def size(wing, density_kg_m3, wind_speed_m_s, design_length_m, rated_speed_m_s, tether_drag_coefficient,
         safety_factor=1.5, reference=DELFT, tol=1e-12, max_iterations=200):
    """Size the tether and ground station of ``wing`` (``models.Wing``) for the design length and wind.

    Parameters
    ----------
    wing : Wing
    density_kg_m3, wind_speed_m_s : float
        The fluid's density [kg m⁻³] and the design wind speed [m s⁻¹].
    design_length_m : float
        The tether length the system operates at [m] (its drag sets the operating tension).
    rated_speed_m_s : float
        The fastest reel speed the system must deliver [m s⁻¹].
    tether_drag_coefficient : float
        C_D,t of the tether's cross-flow [-].
    safety_factor : float
        Rated force over the operating tension [-].

    Returns
    -------
    Sizing
    """
    if not (design_length_m > 0 and rated_speed_m_s > 0 and safety_factor >= 1 and wind_speed_m_s > 0):
        raise ValueError("size: the design length, rated speed and wind must be > 0 and the safety factor >= 1")
    area = wing.area_m2
    d = reference.tether_diameter_m * 0.1  # a first guess; the fixed point does not depend on it
    for it in range(1, max_iterations + 1):
        extra = tether_drag_coefficient * d * design_length_m / (4.0 * area)
        alpha, c_l, c_d = wing.loyd_point(extra)
        tension = 2.0 / 9.0 * density_kg_m3 * area * wind_speed_m_s ** 2 * c_l ** 3 / c_d ** 2
        force = safety_factor * tension
        d_new = tether_diameter(force, reference)
        converged = abs(d_new - d) <= tol * d_new
        d = d_new
        if converged:
            break
    else:
        raise ValueError("size: the tether diameter did not converge")
    station = ground_station(force, rated_speed_m_s, d, reference)
    return Sizing(design_length_m=float(design_length_m), safety_factor=float(safety_factor),
                  operating_tension_N=tension, rated_force_N=force, rated_speed_m_s=float(rated_speed_m_s),
                  tether_diameter_m=d, loyd_alpha_rad=alpha,
                  loyd_power_W=float(loyd_power(density_kg_m3, area, wind_speed_m_s, c_l, c_d)), iterations=it,
                  **station)
