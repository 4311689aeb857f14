"""CasADi, imported on first use: ``from .backend import ca`` gives a module that reads as ``casadi``.

The modules that build the problem use ``ca.SX``, ``ca.cos``, ... as usual; the import happens at the first
such attribute, when a problem is built, so that every module of ``tetherwing.ocp`` imports without CasADi
(the documentation build reads them all, and ``import tetherwing`` never needs the extra).
"""

from __future__ import annotations

import importlib


class _LazyCasadi:
    """Attribute access imports CasADi once and forwards to it."""

    _module = None

    def __getattr__(self, name):
        if _LazyCasadi._module is None:
            _LazyCasadi._module = importlib.import_module("casadi")
        return getattr(_LazyCasadi._module, name)


ca = _LazyCasadi()
