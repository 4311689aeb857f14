"""Wind shear in a vertical plane: the free stream's speed grows with height, V(z, t) = V(t) f(z).

The wind's history (``physics.wind``) gives V(t) at the reference height z_ref; the profile f
(``P_SHEAR``) scales it at the height z (``gravity.height``):

- power law:  f(z) = (z / z_ref)^a                        (0 at and below the ground);
- log law:    f(z) = ln(z / z_0) / ln(z_ref / z_0)         (0 at and below z_0, the roughness length);
- none:       f = 1 (the thesis's uniform stream).

The wing sees V at its own height (``stream_term``, its term in ``terms.wind_at_wing``). The tether's
distributed cross-flow drag sees V at each element's height (``tether_drag.line_drag_moment``, which
reads ``shear_factor`` and ``uniform``). References: IEC 61400-1 (2019) 6.3 (the normal wind profile, a = 0.2); Stull (1988)
9.7 (the neutral log law).
"""

import math

from .gravity import height
from .jit import inlined
from .layout import (P_SHEAR, P_SHEAR_EXPONENT, P_SHEAR_HEIGHT, P_SHEAR_ROUGHNESS, S_WIND_SEEN, SHEAR_LOG, SHEAR_NONE,
                     SHEAR_POWER)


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
def stream_term(t, theta, r, model, phase, wind, direction):
    """The term of ``terms.wind_at_wing``: (V [m s⁻¹], phi [rad]) of the stream at the wing, at r [m] along the tether
    at the elevation theta [rad] (the ground frame's), from the free stream's ``wind`` [m s⁻¹] at the reference
    height: scaled by the profile at the wing's height; unchanged without shear."""
    p = model.params
    if p[P_SHEAR] != SHEAR_NONE:
        wind = wind * shear_factor(height(theta, r, p), p)
    return wind, direction


@inlined
def wind_seen_rate(t, y, model, phase, wind, dydt):
    """The term of ``terms.state_rates``: d/dt of ``S_WIND_SEEN``, the wind speed at the wing ``wind`` [m s⁻¹]."""
    k = model.slots[S_WIND_SEEN]
    if k >= 0:
        dydt[k] = wind
