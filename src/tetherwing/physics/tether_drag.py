"""Aerodynamic drag of the tether: the distributed cross-flow drag of a straight line, or the lumped quarter rule.

A straight taut tether from the ground station to the wing, rotating at theta' with its material paid
out along it at l', moves across the free stream at v_perp(s) = -V sin(theta - phi) - s theta' at the
distance s from the ground station (the reel speed runs along the line and adds no cross-flow). By the
cross-flow principle an element feels the drag 1/2 rho d C_D,t |v_perp| v_perp ds across the line,
along u_theta: the line's drag has no radial component, and what the wing must carry is its moment
about the ground station,

    M = 1/2 rho d C_D,t int_0^l s |v_perp(s)| v_perp(s) ds,

which ``drag_moment`` integrates exactly: v_perp is linear in s, so the integrand is a polynomial on
each side of the point where v_perp changes sign (docs/realistic.md derives it). The lumped model of
the field (Houska and Diehl 2007; van der Vlugt et al. 2019, QSM; Argatov et al. 2009) instead adds
C_D,t d l / (4 S) to the wing's drag coefficient, along the wing's apparent wind; it gives the same
moment in still air at constant length, and is kept for comparison (``tether.drag_model: lumped``).
"""

from .jit import inlined
from .layout import P_AREA, P_DENSITY, P_TETHER_DIAMETER, P_TETHER_DRAG, P_TETHER_DRAG_MODEL, TETHER_DRAG_LUMPED


@inlined
def tether_drag_coefficient(length, p):
    """The lumped model's share of the wing's drag coefficient, C_D,t d l / (4 S) [-]; 0 for the distributed
    model (whose drag is a moment, ``tether_drag_moment``) and for d = 0."""
    if p[P_TETHER_DRAG_MODEL] != TETHER_DRAG_LUMPED:
        return 0.0
    return 0.25 * p[P_TETHER_DRAG] * p[P_TETHER_DIAMETER] * length / p[P_AREA]


@inlined
def _moment_polynomial(a, b, s):
    """int_0^s x (a - b x)^2 dx = a^2 s^2 / 2 - 2 a b s^3 / 3 + b^2 s^4 / 4."""
    s2 = s * s
    return s2 * (0.5 * a * a - (2.0 / 3.0) * a * b * s + 0.25 * b * b * s2)


@inlined
def drag_moment(a, b, length):
    """int_0^l s |a - b s| (a - b s) ds [m⁴ s⁻²], exactly: piecewise where a - b s changes sign inside (0, l)."""
    full = _moment_polynomial(a, b, length)
    if b != 0.0:
        root = a / b
        if 0.0 < root < length:
            inner = _moment_polynomial(a, b, root)
            sign_in = 1.0 if a > 0.0 else -1.0  # a - b s has a's sign on [0, root), the other beyond
            return sign_in * inner - sign_in * (full - inner)
    end = a - b * length
    sign = 1.0 if (a > 0.0 or (a == 0.0 and end > 0.0)) else -1.0
    return sign * full


@inlined
def tether_drag_moment(sin_theta_wind, wind_speed, theta_dot, length, p):
    """Moment about the ground station of the distributed cross-flow drag of the taut tether [N m], positive
    towards +theta; 0 for the lumped model and for d = 0.

    ``sin_theta_wind`` is sin(theta - phi), the tether's angle from the wind's direction.
    """
    if p[P_TETHER_DRAG_MODEL] == TETHER_DRAG_LUMPED or p[P_TETHER_DIAMETER] == 0.0:
        return 0.0
    k = 0.5 * p[P_DENSITY] * p[P_TETHER_DIAMETER] * p[P_TETHER_DRAG]
    return k * drag_moment(-wind_speed * sin_theta_wind, theta_dot, length)
