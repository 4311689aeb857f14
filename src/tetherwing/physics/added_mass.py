"""Added mass of the wing: the fluid a wing accelerating normal to its chord carries with it.

The potential-flow added mass of a flat plate of chord c moving normal to itself is
rho pi c^2 / 4 per unit span (e.g. Newman, Marine Hydrodynamics, 1977, section 4.13; Brennen,
NASA CR-1982); for a wing of span b, m_a = rho pi c^2 b / 4 along the chord normal n, none along
the chord: a few percent of the thesis's 1 kg wing in air, many times it in water (rho = 1000). The chord makes the bridle angle beta with the tether, so
n = sin(beta) u_r + cos(beta) u_theta in the polar frame of the wing's position; the chord lies at
theta - beta in the plane, so n turns at omega = theta' - beta'.

The fluid's impulse is P = m_a n (n . u), u the wing's velocity relative to the fluid, and the force
on the wing is F = -dP/dt (Lamb 1932, section 137; Newman 1977, section 4.12):

    F = -m_a [n (n . a) + n' (n . u) + n (n' . u)] + m_a n (n . V'),   n' = omega k x n,

a the wing's acceleration, V' the free stream's. The first term is the added inertia (moved to the
left of the equations of motion); ``fluid_force`` gives the rest. With n turning, the fluid also
exerts the Munk moment -(u x P) . k on the wing, which the bridle holds (docs/realistic.md).
"""

import math

from .jit import inlined


def added_mass(density, chord, span):
    """m_a = rho pi c^2 b / 4 [kg]."""
    return density * math.pi * chord * chord * span / 4.0


@inlined
def chord_normal(beta):
    """(n_r, n_theta): the unit normal of the chord in the wing's polar frame [-]."""
    return math.sin(beta), math.cos(beta)


@inlined
def fluid_force(m_a, n_r, n_theta, omega, u_r, u_theta, dv_r, dv_theta):
    """The added-mass force beyond the added inertia, in the polar frame [N]:
    m_a [n (n . V') - n' (n . u) - n (n' . u)], with n' = omega k x n = omega (-n_theta, n_r).

    ``omega``: the chord's turning rate theta' - beta' [rad s⁻¹]; (u_r, u_theta): the wing's velocity relative
    to the fluid [m s⁻¹]; (dv_r, dv_theta): the free stream's acceleration [m s⁻²].
    """
    if m_a == 0.0:
        return 0.0, 0.0
    nu = n_r * u_r + n_theta * u_theta
    ndu = omega * (n_r * u_theta - n_theta * u_r)  # n' . u
    nv = n_r * dv_r + n_theta * dv_theta
    return (m_a * (n_r * (nv - ndu) + omega * n_theta * nu),
            m_a * (n_theta * (nv - ndu) - omega * n_r * nu))
