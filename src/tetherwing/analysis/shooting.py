"""Fixed points of return maps by Newton shooting, and their Floquet multipliers."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass
class FixedPoint:
    x: np.ndarray
    jacobian: np.ndarray
    multipliers: np.ndarray
    residual: float
    iterations: int
    converged: bool


def jacobian(fmap, x, steps):
    """Central finite-difference Jacobian of x -> fmap(x)."""
    x = np.asarray(x, float)
    cols = []
    for k in range(x.size):
        e = np.zeros_like(x)
        e[k] = steps[k]
        cols.append((np.asarray(fmap(x + e)) - np.asarray(fmap(x - e))) / (2 * steps[k]))
    return np.column_stack(cols)


def newton_fixed_point(fmap, x0, scales, tol=1e-10, max_iter=30, fd=1e-6):
    """Solve fmap(x) = x by Newton's method with finite-difference Jacobians and a backtracking step.

    ``scales`` sets the size of each coordinate (finite-difference steps are ``fd * scale``,
    convergence is ``|fmap(x) - x| / scale <= tol``). Returns a FixedPoint; ``converged`` is
    False when the residual stops falling or a map evaluation fails (raises ValueError).
    """
    scales = np.asarray(scales, float)
    x = np.asarray(x0, float)
    steps = fd * scales

    def resid(z):
        return (np.asarray(fmap(z)) - z) / scales

    r = resid(x)
    it = 0
    for it in range(1, max_iter + 1):
        if np.max(np.abs(r)) <= tol:
            break
        jac = jacobian(fmap, x, steps)
        g = (jac - np.eye(x.size)) / scales[:, None]
        try:
            dx = np.linalg.solve(g, -r)
        except np.linalg.LinAlgError:
            break
        lam = 1.0
        while lam > 1e-4:
            try:
                cand = x + lam * dx
                rc = resid(cand)
            except ValueError:
                rc = None
            if rc is not None and np.max(np.abs(rc)) < np.max(np.abs(r)):
                x, r = cand, rc
                break
            lam *= 0.5
        else:
            break
    jac = jacobian(fmap, x, steps)
    res = float(np.max(np.abs(r)))
    return FixedPoint(x, jac, np.linalg.eigvals(jac), res, it, res <= tol)


def verdict(fp, tol=1e-9):
    """'asymptotically stable', 'unstable' or 'not periodic'."""
    if not fp.converged:
        return "not periodic"
    m = float(np.max(np.abs(fp.multipliers)))
    if m < 1.0 - tol:
        return "asymptotically stable"
    if m > 1.0 + tol:
        return "unstable"
    return "marginal"
