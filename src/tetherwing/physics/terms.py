"""Where the effects act: the hooks the right-hand sides call, each the chain of the effects' terms.

Written by scripts/write_effects.py from each effect's ``terms`` and ``endings`` (components.terms); do not
edit. docs/architecture.md, "Add a physical effect"."""

from .gravity import boom_weight_term as gravity__boom_weight_term
from .gravity import ground_residual as gravity__ground_residual
from .gravity import line_weight_term as gravity__line_weight_term
from .gravity import watches_ground as gravity__watches_ground
from .gravity import wing_weight_term as gravity__wing_weight_term
from .jit import inlined
from .layout import M_GROUND, OUTCOME_GROUND, OUTCOME_NOT_RUN
from .pod import pod_drag_term as pod__pod_drag_term
from .shear import stream_term as shear__stream_term
from .shear import wind_seen_rate as shear__wind_seen_rate
from .tether_drag import line_drag_term as tether_drag__line_drag_term
from .tether_drag import lumped_drag_term as tether_drag__lumped_drag_term
from .wind import free_stream


@inlined
def wind_at_wing(t, theta, r, model, phase):
    """The stream the wing meets, at r [m] along the tether (boom) at the elevation theta [rad] (the ground frame's):
    the free stream (``wind.free_stream``) as the terms change it (a profile over height). Its forces, the angle
    of attack the engines split the polar on and the laws that measure the flow all read it.

    Returns
    -------
    tuple
        (V [m s⁻¹], phi [rad]) of the free stream at the wing; the terms: ``shear``.
    """
    wind, direction = free_stream(t, model, phase)
    wind, direction = shear__stream_term(t, theta, r, model, phase, wind, direction)
    return wind, direction


@inlined
def drag_coefficient(y, model, slack, c_d):
    """The wing's drag coefficient with the drag the terms lump into it (a lumped tether while taut, a pod), from
    the polar's ``c_d`` [-]; ``slack``: whether the tether is slack.

    Returns
    -------
    float
        C_D [-]; the terms: ``tether``, ``pod``.
    """
    c_d = tether_drag__lumped_drag_term(y, model, slack, c_d)
    c_d = pod__pod_drag_term(y, model, slack, c_d)
    return c_d


@inlined
def wing_force_terms(t, y, model, phase, direction, fx, fy):
    """The force on the wing in the wind's frame, (``fx``, ``fy``) [N] the aerodynamic one, with what the terms add
    (a weight); ``direction``: the wind's phi [rad] from the ground's x axis.

    Returns
    -------
    tuple
        (F_x, F_y) [N]; the terms: ``environment``.
    """
    fx, fy = gravity__wing_weight_term(t, y, model, phase, direction, fx, fy)
    return fx, fy


@inlined
def line_terms(t, y, model, phase, sin_theta_wind, wind, theta_dot, length):
    """The taut line's own loads, beyond the wing's pull (its distributed drag, its weight): their moment about the
    ground station over l (``f_extra``, added to F_theta in the angular-momentum equation) and their component
    along the line towards the station (``w_line``, which the drum end carries less). ``sin_theta_wind``:
    sin(theta - phi); ``wind``: V at the wing [m s⁻¹]; ``length``: l [m].

    Returns
    -------
    tuple
        (f_extra [N], w_line [N]); the terms: ``tether``, ``environment``.
    """
    f_extra = -0.0
    w_line = 0.0
    f_extra, w_line = tether_drag__line_drag_term(
        t, y, model, phase, sin_theta_wind, wind, theta_dot, length, f_extra, w_line)
    f_extra, w_line = gravity__line_weight_term(
        t, y, model, phase, sin_theta_wind, wind, theta_dot, length, f_extra, w_line)
    return f_extra, w_line


@inlined
def boom_terms(t, y, model, phase, torque):
    """The torque on the rigid boom about its pivot [N m] with the moments the terms add (its weight).

    Returns
    -------
    float
        torque [N m]; the terms: ``environment``.
    """
    torque = gravity__boom_weight_term(t, y, model, phase, torque)
    return torque


@inlined
def state_rates(t, y, model, phase, wind, dydt):
    """Write the rates of the effects' own states (``Effect.own_states``) into ``dydt`` at (t, y), each where
    its slot is present (``model.slots``); ``wind``: V at the wing [m s⁻¹].

    The terms: ``shear``.
    """
    shear__wind_seen_rate(t, y, model, phase, wind, dydt)
    return


@inlined
def watches_endings(model):
    """Whether the model watches a mode event that ends the run (the effects' ``endings``)."""
    return gravity__watches_ground(model)


@inlined
def ending_residual(k, y, model):
    """The residual of the ending mode event k at state y (it ends the run where it falls through 0)."""
    if k == M_GROUND:
        return gravity__ground_residual(y, model) if gravity__watches_ground(model) else 1.0
    return 1.0


@inlined
def ending_outcome(k):
    """The outcome mode event k ends the run with, or ``OUTCOME_NOT_RUN`` for one after which it goes on."""
    if k == M_GROUND:
        return OUTCOME_GROUND
    return OUTCOME_NOT_RUN
