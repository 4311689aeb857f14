"""The free stream the wing flies in: uniform in the plane of motion (thesis section 2.1), varying in time.

The wind is V(t) (cos phi(t), sin phi(t)) in the ground frame, phi measured from the i axis (the
downwind direction of the thesis) towards +theta. The aerodynamics are computed in the frame of
the wind: the wing's angle from the wind's downwind direction is theta - phi, and every vector the
force functions form (the apparent wind, lift and drag, their projections on u_r and u_theta) is
the ground-frame vector expressed in that rotated basis, so that the tension and theta'' they give
are the ground frame's. A steady wind (phi = 0) leaves theta as it is, bit for bit.

Between two knots of ``model.wind_knots`` the wind follows one formula (``layout.WIND_*``); the
engines end their steps on the knots, so that the integrator never steps across a kink or a jump
of the wind, as it never steps across a node of the polar.
"""

import math

from .jit import inlined, kernel
from .layout import (P_WIND_SPEED, W_A, W_B, W_C, W_D, W_KIND, W_T_REF, WIND_EDC, WIND_EOG)


@inlined
def wind_formula(t, row):
    """(V [m s⁻¹], phi [rad]) at time t [s] by one row of a wind table (see ``layout.WIND_*``)."""
    tau = t - row[W_T_REF]
    kind = row[W_KIND]
    if kind == WIND_EOG:
        period = row[W_C]
        x = math.pi * tau / period
        return row[W_A] - 0.37 * row[W_B] * math.sin(3.0 * x) * (1.0 - math.cos(2.0 * x)), row[W_D]
    if kind == WIND_EDC:
        return row[W_A], row[W_D] + 0.5 * row[W_B] * (1.0 - math.cos(math.pi * tau / row[W_C]))
    return row[W_A] + row[W_B] * tau, row[W_C] + row[W_D] * tau


@inlined
def wind_formula_rate(t, row):
    """(dV/dt [m s⁻²], dphi/dt [rad s⁻¹]) at time t [s] by one row of a wind table: the derivative of
    ``wind_formula`` inside the row (the added mass of a wing feels the fluid's acceleration)."""
    tau = t - row[W_T_REF]
    kind = row[W_KIND]
    if kind == WIND_EOG:
        period = row[W_C]
        x = math.pi * tau / period
        dx = math.pi / period
        return (-0.37 * row[W_B] * dx * (3.0 * math.cos(3.0 * x) * (1.0 - math.cos(2.0 * x))
                                        + 2.0 * math.sin(3.0 * x) * math.sin(2.0 * x)), 0.0)
    if kind == WIND_EDC:
        return 0.0, 0.5 * row[W_B] * math.pi / row[W_C] * math.sin(math.pi * tau / row[W_C])
    return row[W_B], row[W_D]


@inlined
def free_stream(t, model, phase):
    """(V [m s⁻¹], phi [rad]): speed and direction of the free stream at time t [s].

    ``phase.wind`` is the row of ``model.wind_table`` in force; -1 is the steady wind V_inf along i
    of the parameter vector (the thesis's).
    """
    k = phase.wind
    if k < 0:
        return model.params[P_WIND_SPEED], 0.0
    return wind_of_row(t, model.wind_table, k)


@kernel
def free_stream_rate(t, model, phase):
    """(dV/dt [m s⁻²], dphi/dt [rad s⁻¹]) of the free stream at time t [s]; 0 for the steady wind."""
    k = phase.wind
    if k < 0:
        return 0.0, 0.0
    return wind_formula_rate(t, model.wind_table[k])


@kernel
def wind_of_row(t, table, k):
    """``wind_formula`` on row k of ``table``, compiled once and called (it need not be inlined everywhere)."""
    return wind_formula(t, table[k])


@inlined
def wind_row_at(t, knots):
    """Row of the wind table in force at time t [s]: the number of knots at or before t (right-continuous)."""
    lo = 0
    hi = knots.shape[0]
    while lo < hi:  # bisection: knots are strictly increasing
        mid = (lo + hi) // 2
        if knots[mid] <= t:
            lo = mid + 1
        else:
            hi = mid
    return lo


@inlined
def wind_row(t, table, knots):
    """Row of the wind table ``table`` in force at time t [s], -1 for a steady wind (an empty table): the one
    answer to "which row", read by the engines, the plan and the outputs."""
    if table.shape[0] == 0:
        return -1
    return wind_row_at(t, knots)


@inlined
def next_knot(row, knots):
    """Time [s] where row ``row`` of the wind table ends (inf after the last knot, or for a steady wind)."""
    if row < 0 or row >= knots.shape[0]:
        return math.inf
    return knots[row]


@kernel
def wind_at_times(times, knots, table, speed, direction):
    """V(t) [m s⁻¹] and phi(t) [rad] into ``speed`` and ``direction`` at each of ``times`` [s] (right-continuous
    at the knots): the same formulas the right-hand side reads, for outputs and averages."""
    for i in range(times.shape[0]):
        v, phi = wind_formula(times[i], table[wind_row_at(times[i], knots)])
        speed[i] = v
        direction[i] = phi
