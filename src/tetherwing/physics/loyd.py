"""Loyd's crosswind power limit, the yardstick every result is divided by."""

import math

from .jit import kernel
from .polar import wing_coefficients

GOLDEN = 0.5 * (math.sqrt(5.0) - 1.0)


@kernel
def loyd_power(density, area, wind_speed, c_lift, c_drag):
    """P_Loyd = (2/27) rho S V_inf^3 C_L (C_L/C_D)^2 [W] (Loyd 1980)."""
    return 2.0 / 27.0 * density * area * wind_speed ** 3 * c_lift * (c_lift / c_drag) ** 2


@kernel
def _merit(alpha, nodes, cl_nodes, cd_nodes, aspect_ratio, span_efficiency, lift_factor, extra_drag):
    c_l, c_d = wing_coefficients(alpha, nodes, cl_nodes, cd_nodes, aspect_ratio, span_efficiency, lift_factor)
    c_d = c_d + extra_drag
    return c_l ** 3 / (c_d * c_d)


@kernel
def best_loyd_alpha(nodes, cl_nodes, cd_nodes, aspect_ratio, span_efficiency, lift_factor, extra_drag=0.0):
    """Angle of attack [rad] that maximises C_L^3 / (C_D + extra_drag)^2 of the 3D-corrected polar (``extra_drag``:
    a drag coefficient added at every angle, such as the tether's C_D,t d l / (4 S)).

    A 0.01 deg scan over the whole turn, then golden-section refinement.
    """
    n = 36000
    period = nodes[nodes.shape[0] - 1] - nodes[0]
    step = period / n
    best = 0
    best_val = -1e300
    for j in range(n):
        v = _merit(nodes[0] + j * step, nodes, cl_nodes, cd_nodes, aspect_ratio, span_efficiency, lift_factor,
                   extra_drag)
        if v > best_val:
            best_val = v
            best = j
    a = nodes[0] + (best - 1) * step
    b = nodes[0] + (best + 1) * step
    for _ in range(80):
        c = b - GOLDEN * (b - a)
        d = a + GOLDEN * (b - a)
        if _merit(c, nodes, cl_nodes, cd_nodes, aspect_ratio, span_efficiency, lift_factor, extra_drag) > \
                _merit(d, nodes, cl_nodes, cd_nodes, aspect_ratio, span_efficiency, lift_factor, extra_drag):
            b = d
        else:
            a = c
    alpha = 0.5 * (a + b)
    if _merit(alpha, nodes, cl_nodes, cd_nodes, aspect_ratio, span_efficiency, lift_factor, extra_drag) < best_val:
        alpha = nodes[0] + best * step
    return alpha
