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

With wind shear (``physics.shear``) an element meets V at its own height, h + s sin theta: the moment
int_0^l s |v(s)| v(s) ds, v(s) = -V f(h + s sin theta) sin(theta - phi) - s theta', has no closed form
with a power or log profile, so ``line_drag_moment`` takes it by Gauss-Legendre quadrature (4 nodes on
each of 8 equal panels; docs/realistic.md gives its error); where f is uniform (no shear, or a power
law of exponent 0) it is the exact integral above. The effect's terms (``terms``): the lumped share of
the wing's drag coefficient (``lumped_drag_term``) and the line's moment (``line_drag_term``).
"""

from .gravity import height
from .jit import inlined
from .layout import (P_AREA, P_DENSITY, P_TETHER_DIAMETER, P_TETHER_DRAG, P_TETHER_DRAG_MODEL, TETHER_DRAG_LUMPED,
                     Y_LENGTH, Y_THETA)
from .shear import shear_factor, uniform
from .wind import free_stream

# Gauss-Legendre, 4 nodes on [-1, 1]
_GL_X = (-0.8611363115940526, -0.3399810435848563, 0.3399810435848563, 0.8611363115940526)
_GL_W = (0.3478548451374538, 0.6521451548625461, 0.6521451548625461, 0.3478548451374538)
PANELS = 8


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


@inlined
def line_drag_moment(t, model, phase, sin_theta_wind, wind_at_wing_speed, theta, theta_dot, length):
    """Moment about the ground station of the taut line's distributed cross-flow drag [N m] (``tether_drag_moment``),
    with the wind at each element's height: exact where the profile is uniform, else by quadrature (module
    docstring).

    ``sin_theta_wind``: sin(theta - phi); ``wind_at_wing_speed``: V at the wing [m s⁻¹] (``terms.wind_at_wing``);
    ``theta``: the ground frame's elevation [rad].
    """
    p = model.params
    if uniform(p):
        return tether_drag_moment(sin_theta_wind, wind_at_wing_speed, theta_dot, length, p)
    if p[P_TETHER_DRAG_MODEL] == TETHER_DRAG_LUMPED or p[P_TETHER_DIAMETER] == 0.0:
        return 0.0
    v_ref = free_stream(t, model, phase)[0]
    h = length / PANELS
    total = 0.0
    for k in range(PANELS):
        mid = (k + 0.5) * h
        for j in range(4):
            s = mid + 0.5 * h * _GL_X[j]
            v = -v_ref * shear_factor(height(theta, s, p), p) * sin_theta_wind - s * theta_dot
            total += _GL_W[j] * s * abs(v) * v
    k_drag = 0.5 * p[P_DENSITY] * p[P_TETHER_DIAMETER] * p[P_TETHER_DRAG]
    return k_drag * 0.5 * h * total


@inlined
def lumped_drag_term(y, model, slack, c_d):
    """The term of ``terms.drag_coefficient``: ``c_d`` [-] with the lumped model's share while the tether is taut
    (``tether_drag_coefficient``; the distributed model's is 0)."""
    if not slack:
        c_d += tether_drag_coefficient(y[Y_LENGTH], model.params)
    return c_d


@inlined
def line_drag_term(t, y, model, phase, sin_theta_wind, wind, theta_dot, length, f_extra, w_line):
    """The term of ``terms.line_terms``: the distributed drag's moment over l [N] added to ``f_extra``
    (``line_drag_moment``); it has no component along the line."""
    return f_extra + line_drag_moment(t, model, phase, sin_theta_wind, wind, y[Y_THETA], theta_dot, length) / length, \
        w_line
