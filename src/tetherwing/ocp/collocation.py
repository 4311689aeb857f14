"""Radau collocation of degree d on [0, 1]: the points, the derivative matrix and the quadrature weights.

On each interval the state is the polynomial of degree d through its value at the interval's start
(tau_0 = 0) and at the d Radau points tau_1 < ... < tau_d = 1, the roots of the Radau polynomial
(Gauss-Radau IIA, so that the last point is the interval's end and the next interval's start). With the
Lagrange basis L_j of the d + 1 points,

    x(tau) = sum_j L_j(tau) x_j,   x'(tau_r) = sum_j C[j, r] x_j,   C[j, r] = L_j'(tau_r),

and the collocation equations are sum_j C[j, r] x_j = h f(x_r, u) for r = 1..d, with h the interval's
length; the quadrature weights B[j] = integral of L_j over [0, 1] integrate an output of the states.
Radau IIA of degree 3 is of order 2d - 1 = 5 at the interval ends and stiffly accurate.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


def radau_points(degree):
    """The d Radau IIA points on (0, 1], the last one 1: the roots of (d/dx)^(d-1) [x^(d-1) (x - 1)^d]."""
    if degree < 1:
        raise ValueError("degree must be >= 1")
    p = np.polynomial.Polynomial.fromroots([0.0] * (degree - 1) + [1.0] * degree)
    roots = p.deriv(degree - 1).roots() if degree > 1 else np.array([1.0])
    roots = np.sort(np.real(roots))
    roots[-1] = 1.0  # exactly
    return roots


@dataclass(frozen=True)
class Collocation:
    """Points ``tau`` (d + 1, the first 0), derivative matrix ``C`` (d + 1, d + 1) and weights ``B`` (d + 1)."""

    degree: int
    tau: np.ndarray
    C: np.ndarray
    B: np.ndarray

    def basis(self, s):
        """Values of the d + 1 Lagrange polynomials at s in [0, 1] (to evaluate the state inside an interval)."""
        out = np.empty(self.degree + 1)
        for j in range(self.degree + 1):
            others = np.delete(self.tau, j)
            out[j] = np.prod((s - others) / (self.tau[j] - others))
        return out


def radau(degree=3):
    """``Collocation`` of Radau IIA points of this degree."""
    tau = np.concatenate([[0.0], radau_points(degree)])
    n = degree + 1
    C = np.zeros((n, n))
    B = np.zeros(n)
    for j in range(n):
        others = np.delete(tau, j)
        poly = np.polynomial.Polynomial.fromroots(others) / np.prod(tau[j] - others)
        d = poly.deriv()
        C[j] = d(tau)
        B[j] = poly.integ()(1.0)
    return Collocation(degree, tau, C, B)
