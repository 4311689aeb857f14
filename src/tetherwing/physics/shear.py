"""Wind shear in a vertical plane: the free stream's speed grows with height, V(z, t) = V(t) f(z).

The wind's history (``physics.wind``) gives V(t) at the reference height z_ref; the profile f
(``P_SHEAR``) scales it at the height z (``gravity.height``):

- power law:  f(z) = (z / z_ref)^a                        (0 at and below the ground);
- log law:    f(z) = ln(z / z_0) / ln(z_ref / z_0)         (0 at and below z_0, the roughness length);
- none:       f = 1 (the thesis's uniform stream).

The wing sees V at its own height (``wind_at_wing``). The tether's distributed cross-flow drag
(``physics.tether_drag``) sees V at each element's height, h + s sin theta at the distance s from
the station: the moment int_0^l s |v(s)| v(s) ds, v(s) = -V f(h + s sin theta) sin(theta - phi) -
s theta', has no closed form with a power or log profile, so ``line_drag_moment`` takes it by
Gauss-Legendre quadrature (4 nodes on each of 8 equal panels; docs/realistic.md gives its error);
where f is uniform (no shear, or a power law of exponent 0) it is the exact integral of
``tether_drag``. References: IEC 61400-1 (2019) 6.3 (the normal wind profile, a = 0.2); Stull (1988)
9.7 (the neutral log law).
"""

import math

from .gravity import height
from .jit import inlined
from .layout import (P_DENSITY, P_SHEAR, P_SHEAR_EXPONENT, P_SHEAR_HEIGHT, P_SHEAR_ROUGHNESS, P_TETHER_DIAMETER,
                     P_TETHER_DRAG, P_TETHER_DRAG_MODEL, SHEAR_LOG, SHEAR_NONE, SHEAR_POWER, TETHER_DRAG_LUMPED)
from .tether_drag import tether_drag_moment
from .wind import free_stream

# Gauss-Legendre, 4 nodes on [-1, 1]
_GL_X = (-0.8611363115940526, -0.3399810435848563, 0.3399810435848563, 0.8611363115940526)
_GL_W = (0.3478548451374538, 0.6521451548625461, 0.6521451548625461, 0.3478548451374538)
PANELS = 8


@inlined
def shear_factor(z, p):
    """f(z) = V(z) / V(z_ref) [-] of the model's profile at the height z [m]."""
    kind = p[P_SHEAR]
    if kind == SHEAR_POWER:
        # z <= 0 is held at 0 (the ground); 0^0 = 1, so that an exponent of 0 is the uniform stream everywhere
        return ((z if z > 0.0 else 0.0) / p[P_SHEAR_HEIGHT]) ** p[P_SHEAR_EXPONENT]
    if kind == SHEAR_LOG:
        z0 = p[P_SHEAR_ROUGHNESS]
        if z <= z0:
            return 0.0
        return math.log(z / z0) / math.log(p[P_SHEAR_HEIGHT] / z0)
    return 1.0


@inlined
def uniform(p):
    """Whether the profile is the same at every height (no shear, or a power law of exponent 0)."""
    return p[P_SHEAR] == SHEAR_NONE or (p[P_SHEAR] == SHEAR_POWER and p[P_SHEAR_EXPONENT] == 0.0)


@inlined
def wind_at_wing(t, theta, r, model, phase):
    """(V [m s⁻¹], phi [rad]) of the free stream at the wing, at r [m] along the tether at the elevation theta [rad]
    (the ground frame's): ``free_stream`` scaled by the profile at the wing's height; the free stream itself without
    shear."""
    wind, direction = free_stream(t, model, phase)
    p = model.params
    if p[P_SHEAR] != SHEAR_NONE:
        wind = wind * shear_factor(height(theta, r, p), p)
    return wind, direction


@inlined
def line_drag_moment(t, model, phase, sin_theta_wind, wind_at_wing_speed, theta, theta_dot, length):
    """Moment about the ground station of the taut line's distributed cross-flow drag [N m] (``tether_drag``), with
    the wind at each element's height: exact where the profile is uniform, else by quadrature (module docstring).

    ``sin_theta_wind``: sin(theta - phi); ``wind_at_wing_speed``: V at the wing [m s⁻¹] (``wind_at_wing``);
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
