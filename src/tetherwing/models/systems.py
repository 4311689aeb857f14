"""The two physical systems as thin containers of SI parameters."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Optional

import numpy as np

from ..physics import boom_inertia, loyd_power
from ..physics.added_mass import added_mass
from ..physics.layout import (CONTROL_GENERATOR, CONTROL_SPEED, CONTROL_TENSION, N_PARAMS, P_ADDED_MASS, P_AREA,
                              P_ASPECT_RATIO, P_BOOM_LENGTH, P_BRIDLE_RATE_LIMIT, P_BRIDLE_TIME_CONSTANT, P_DENSITY,
                              P_DRUM_MASS, P_EFFECTS, P_FRICTION_COULOMB, P_FRICTION_VISCOUS, P_GENERATOR_CONSTANT,
                              P_GENERATOR_EFFICIENCY, P_INERTIA, P_LIFT_FACTOR, P_MIN_LENGTH, P_MOTOR_EFFICIENCY,
                              P_REEL_OUT_CONTROL, P_SLACK, P_SPAN_EFFICIENCY, P_TETHER_DIAMETER, P_TETHER_DRAG, P_TETHER_DRAG_MODEL,
                              P_TETHER_LINE_DENSITY, P_WIND_SPEED, P_WINCH_ACCEL_LIMIT, P_WINCH_FORCE_LIMIT,
                              P_WINCH_GENERATOR_GAIN, P_WINCH_POWER_LIMIT, P_WINCH_SPEED_LIMIT,
                              P_WINCH_TENSION_SETPOINT, P_WINCH_TIME_CONSTANT, P_WING_MASS, SYSTEM_BOOM, SYSTEM_TETHER)
from ..errors import InputError
from .effects import DRAG_MODELS, BridleActuator, TetherLine, Winch, added_mass_conflict
from .polar import Polar
from .wind import SteadyWind, WindHistory

CONTROLS = {"speed": CONTROL_SPEED, "generator": CONTROL_GENERATOR, "tension": CONTROL_TENSION}


@dataclass(frozen=True)
class Wind:
    """Free stream, uniform in the plane of motion.

    Parameters
    ----------
    speed_m_s : float
        V_inf [m s⁻¹]: the steady wind, or the reference speed of a varying one (its mean, the hub speed
        of an IEC event; reeling factors scale with it).
    density_kg_m3 : float
        rho [kg m⁻³]; 1.23 for air (Appendix A), about 1000 for water.
    history : WindHistory, optional
        How the wind varies in time (``models.wind``); None: steady at ``speed_m_s``.
    """

    speed_m_s: float
    density_kg_m3: float = 1.23
    history: Optional[WindHistory] = None

    @property
    def steady(self):
        return self.history is None or isinstance(self.history, SteadyWind)

    def table(self):
        """The engines' wind table (``physics.wind``): knots [s] and rows; empty for a steady wind."""
        return (self.history or SteadyWind(self.speed_m_s)).table()

    def mean_speed(self, t0_s, t1_s):
        """Time average of the wind speed over [t0, t1] [m s⁻¹]; V_inf for a steady wind."""
        if self.steady:
            return float(self.speed_m_s)
        return self.history.mean_speed(t0_s, t1_s)

    def describe(self):
        return f"steady {self.speed_m_s:g} m/s" if self.steady else self.history.describe()


@dataclass(frozen=True)
class Wing:
    """Rectangular wing with a section polar and the 3D correction of Eq. 2.8.

    Parameters
    ----------
    mass_kg : float
        Wing (kite) mass m [kg].
    span_m, chord_m : float
        Span b and chord c [m]; S = b c, AR = b / c.
    polar : Polar
        Section coefficients.
    span_efficiency : float
        e [-] of the induced drag c_l^2 / (pi e AR); 0.9 in the thesis.
    lift_slope_correction : bool
        Scale c_l by a/a0 of Eq. 2.9 (off in Appendix A, and by default).
    lift_slope_efficiency : float
        e1 [-] of Eq. 2.9.
    added_mass : bool
        Add the potential-flow added mass of the wing normal to its chord, rho pi c^2 b / 4
        (physics.added_mass): small in air, large in water.
    """

    mass_kg: float
    span_m: float
    chord_m: float
    polar: Polar
    span_efficiency: float = 0.9
    lift_slope_correction: bool = False
    lift_slope_efficiency: float = 0.9
    added_mass: bool = False

    @property
    def area_m2(self):
        """S = span x chord [m²]."""
        return self.span_m * self.chord_m

    @property
    def aspect_ratio(self):
        """AR = span / chord [-]."""
        return self.span_m / self.chord_m

    @property
    def lift_factor(self):
        """Multiplier on c_l: a/a0 of Eq. 2.9 when the correction is on, else 1 [-]."""
        if not self.lift_slope_correction:
            return 1.0
        return Polar.finite_wing_lift_factor(self.polar.lift_slope_2d(), self.aspect_ratio,
                                             self.lift_slope_efficiency)

    def loyd_point(self, extra_drag=0.0):
        """(alpha [rad], C_L, C_D) maximising C_L^3/C_D^2; ``extra_drag`` [-] added to C_D at every angle."""
        return self.polar.loyd_point(self.aspect_ratio, self.span_efficiency, self.lift_factor, extra_drag)


class _System:
    kind: int
    wing: Wing
    wind: Wind
    actuator: BridleActuator

    def _common(self):
        """The parameter vector, every effect beyond the thesis at its neutral value but the actuator's
        and the added mass (the systems fill their own)."""
        p = np.zeros(N_PARAMS)
        p[P_WIND_SPEED] = self.wind.speed_m_s
        p[P_DENSITY] = self.wind.density_kg_m3
        p[P_AREA] = self.wing.area_m2
        p[P_ASPECT_RATIO] = self.wing.aspect_ratio
        p[P_SPAN_EFFICIENCY] = self.wing.span_efficiency
        p[P_LIFT_FACTOR] = self.wing.lift_factor
        p[P_WING_MASS] = self.wing.mass_kg
        p[P_TETHER_DRAG] = 1.0
        for k in (P_WINCH_FORCE_LIMIT, P_WINCH_SPEED_LIMIT, P_WINCH_POWER_LIMIT, P_WINCH_ACCEL_LIMIT):
            p[k] = np.inf
        p[P_GENERATOR_EFFICIENCY] = p[P_MOTOR_EFFICIENCY] = 1.0
        p[P_BRIDLE_TIME_CONSTANT] = self.actuator.time_constant_s
        p[P_BRIDLE_RATE_LIMIT] = self.actuator.max_rate_rad_s
        if self.wing.added_mass:
            p[P_ADDED_MASS] = added_mass(self.wind.density_kg_m3, self.wing.chord_m, self.wing.span_m)
        p[P_EFFECTS] = 0.0 if self.neutral else 1.0
        return p

    def __post_init__(self):
        problem = added_mass_conflict(self.wing.added_mass, self.actuator.time_constant_s,
                                      bool(getattr(self.wind.history, "hold", False)))
        if problem:
            raise InputError(problem)

    @property
    def neutral(self):
        """Every effect beyond the thesis is off: the thesis's equations, bit for bit."""
        return self.actuator.neutral and not self.wing.added_mass

    def loyd_limit_W(self, wind_speed_m_s=None):
        """Loyd's crosswind limit (2/27) rho S V^3 C_L (C_L/C_D)^2 at the best polar point [W], at V_inf or at
        ``wind_speed_m_s`` [m s⁻¹] (the mean of a varying wind)."""
        _, c_l, c_d = self.wing.loyd_point()
        v = self.wind.speed_m_s if wind_speed_m_s is None else wind_speed_m_s
        return loyd_power(self.wind.density_kg_m3, self.wing.area_m2, v, c_l, c_d)


@dataclass(frozen=True)
class RigidBoom(_System):
    """Wing on a rigid boom of length l_b pivoting at a generator (chapter 2).

    Parameters
    ----------
    wing : Wing
    wind : Wind
    boom_length_m : float
        l_b [m].
    boom_mass_kg : float
        m_b [kg]; I_boom = m_b l_b^2 / 3.
    generator_constant_N_m_s : float
        k_gen [N m s]; generator torque -k_gen theta'.
    """

    wing: Wing
    wind: Wind
    boom_length_m: float
    boom_mass_kg: float
    generator_constant_N_m_s: float
    actuator: BridleActuator = BridleActuator()
    kind = SYSTEM_BOOM
    label = "rigid-boom"

    @property
    def inertia_kg_m2(self):
        """I_boom + I_kite [kg m²]."""
        return boom_inertia(self.boom_mass_kg, self.boom_length_m, self.wing.mass_kg)

    def parameter_vector(self):
        """Float64 parameter vector for the compiled physics."""
        p = self._common()
        p[P_BOOM_LENGTH] = self.boom_length_m
        p[P_INERTIA] = self.inertia_kg_m2
        p[P_GENERATOR_CONSTANT] = self.generator_constant_N_m_s
        return p


@dataclass(frozen=True)
class TetheredWing(_System):
    """Point-mass wing on a massless straight tether reeled by a drum (chapters 3-4).

    Parameters
    ----------
    wing : Wing
    wind : Wind
    min_length_m : float
        The run fails when the tether gets this short [m] (the model is singular at l = 0).
    tether : TetherLine
        Diameter, drag, density and slack of the tether (default: the thesis's massless rod).
    winch : Winch
        Drum and machine (default: the reel speed is the phase's command, every joule counted).
    actuator : BridleActuator
        How the bridle angle follows its law (default: at once).
    """

    wing: Wing
    wind: Wind
    min_length_m: float = 0.01
    tether: TetherLine = TetherLine()
    winch: Winch = Winch()
    actuator: BridleActuator = BridleActuator()
    kind = SYSTEM_TETHER
    label = "tethered-wing"

    @property
    def neutral(self):
        return super().neutral and self.tether.neutral and self.winch.neutral

    def tether_drag_share(self, length_m):
        """The tether's lumped share of the wing's drag coefficient at this length, C_D,t d l / (4 S) [-]."""
        t = self.tether
        return t.drag_coefficient * t.diameter_m * length_m / (4.0 * self.wing.area_m2)

    def upper_bound(self, wind_speed_m_s, length_m):
        """(alpha [rad], C_L, C_D,eff, P [W]): Loyd's crosswind limit with the tether's drag at ``length_m`` [m] (the
        lumped quarter rule, the crosswind figure of Houska and Diehl 2007 and the QSM) at ``wind_speed_m_s``: the
        most a wing of this polar on this tether can make, whatever its control."""
        alpha, c_l, c_d = self.wing.loyd_point(self.tether_drag_share(length_m))
        return alpha, c_l, c_d, float(loyd_power(self.wind.density_kg_m3, self.wing.area_m2, wind_speed_m_s, c_l, c_d))

    def parameter_vector(self):
        """Float64 parameter vector for the compiled physics."""
        p = self._common()
        p[P_MIN_LENGTH] = self.min_length_m
        t, w = self.tether, self.winch
        p[P_SLACK] = 1.0 if t.slack else 0.0
        p[P_TETHER_DIAMETER] = t.diameter_m
        p[P_TETHER_DRAG] = t.drag_coefficient
        p[P_TETHER_LINE_DENSITY] = t.line_density_kg_m
        p[P_TETHER_DRAG_MODEL] = DRAG_MODELS[t.drag_model]
        p[P_DRUM_MASS] = w.drum_mass_kg
        p[P_WINCH_FORCE_LIMIT] = w.force_limit_N
        p[P_WINCH_SPEED_LIMIT] = w.max_speed_m_s
        p[P_WINCH_POWER_LIMIT] = w.max_power_W
        p[P_WINCH_TIME_CONSTANT] = w.speed_time_constant_s
        p[P_WINCH_ACCEL_LIMIT] = w.max_acceleration_m_s2
        p[P_GENERATOR_EFFICIENCY] = w.generator_efficiency
        p[P_MOTOR_EFFICIENCY] = w.motor_efficiency
        p[P_FRICTION_VISCOUS] = w.viscous_friction_N_s_m
        p[P_FRICTION_COULOMB] = w.coulomb_friction_N
        p[P_REEL_OUT_CONTROL] = CONTROLS[w.reel_out_control]
        p[P_WINCH_GENERATOR_GAIN] = w.generator_gain_N_s_m
        p[P_WINCH_TENSION_SETPOINT] = w.tension_setpoint_N
        return p
