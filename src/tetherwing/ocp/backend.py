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


def single_threaded_blas():
    """Run the BLAS that CasADi's IPOPT and MUMPS call (the wheel's own OpenBLAS) on one thread; returns whether
    that library was found.

    With more threads its sums are split by the thread count, which rounds differently: a solve would then depend
    on the machine's cores and on the executor (a Dask worker runs with OPENBLAS_NUM_THREADS=1), and a start that
    IPOPT does not converge ends far from where it ends elsewhere. One thread makes the solve the same everywhere
    the wheel is the same; the problems are small and sparse, so one thread is as fast (measured on the RRS).
    numpy's BLAS is a library of its own and is left alone.
    """
    import ctypes
    import glob
    import os

    import casadi

    folder = os.path.dirname(casadi.__file__)
    for path in sorted(glob.glob(os.path.join(folder, "*openblas*"))):
        try:
            lib = ctypes.CDLL(path)
            setter = lib.openblas_set_num_threads
        except (OSError, AttributeError):
            continue
        setter.argtypes = [ctypes.c_int]
        setter(1)
        return True
    return False
