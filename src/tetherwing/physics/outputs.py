"""The auxiliary outputs of the right-hand side, written in one place for every system and path."""

from .jit import inlined
from .layout import (A_ALPHA, A_BETA, A_BETA_COMMAND, A_DRAG, A_DRAG_COEFFICIENT, A_ELECTRICAL_POWER, A_LIFT,
                     A_LIFT_COEFFICIENT, A_LIMIT_DEMAND, A_MACHINE_FORCE, A_POWER, A_REEL_SPEED, A_SPEED,
                     A_TAUT_TENSION, A_TENSION, A_WIND_DIRECTION, A_WIND_SPEED)


@inlined
def write_outputs(aux, tension, alpha, speed, beta, power, c_l, c_d, lift, drag, electrical, machine, reel_speed,
                  beta_command, least_tension, demand, wind, direction):
    """Every auxiliary output slot (``layout.A_*``) of a state: tension [N], alpha [rad], |v_a| [m s⁻¹], beta [rad],
    power [W], C_L, C_D [-], lift, drag [N], electrical power [W], machine force [N], reel speed [m s⁻¹], beta command
    [rad], least tension along the line [N], winch demand [-], wind speed [m s⁻¹] and direction [rad]."""
    aux[A_TENSION] = tension
    aux[A_ALPHA] = alpha
    aux[A_SPEED] = speed
    aux[A_BETA] = beta
    aux[A_POWER] = power
    aux[A_LIFT_COEFFICIENT] = c_l
    aux[A_DRAG_COEFFICIENT] = c_d
    aux[A_LIFT] = lift
    aux[A_DRAG] = drag
    aux[A_ELECTRICAL_POWER] = electrical
    aux[A_MACHINE_FORCE] = machine
    aux[A_REEL_SPEED] = reel_speed
    aux[A_BETA_COMMAND] = beta_command
    aux[A_TAUT_TENSION] = least_tension
    aux[A_LIMIT_DEMAND] = demand
    aux[A_WIND_SPEED] = wind
    aux[A_WIND_DIRECTION] = direction
