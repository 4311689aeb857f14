"""Periodic optimal control of the tethered wing and the rigid boom (CasADi and IPOPT, an optional extra).

``tetherwing optimal-control PRESET|FILE`` finds the periodic motion and controls that maximise the
average power of a scenario's system under bounds (reel speed, tether length, tension, angle of attack,
bridle rate, winch limits), by direct collocation (Radau, degree 3) and IPOPT (docs/optimal-control.md).

CasADi is imported lazily, when a problem is built (``backend.ca`` imports it at its first attribute), so
that ``import tetherwing`` and every module of ``tetherwing.ocp`` import without it; ``casadi_available``
says whether it is installed, and the command says how to install it in one line.
"""

from __future__ import annotations

import importlib.util

INSTALL_HINT = 'pip install "tetherwing[ocp]"'


def casadi_available():
    """Whether CasADi can be imported (without importing it)."""
    try:
        return importlib.util.find_spec("casadi") is not None
    except (ImportError, ValueError):  # a blocked module (sys.modules["casadi"] = None) has no spec
        return False


def solve_periodic(scenario, settings=None, **kw):
    """Solve the periodic optimal-control problem of ``scenario`` (``solve.solve_periodic``; needs CasADi)."""
    from .solve import solve_periodic as _solve

    return _solve(scenario, settings, **kw)


__all__ = ["INSTALL_HINT", "casadi_available", "solve_periodic"]
