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
    """Run the BLAS that CasADi's IPOPT and MUMPS call (the wheel's own OpenBLAS) on one thread; returns how many
    copies of it were set (call it once an IPOPT solver exists: its plugin has then loaded the library).

    With more threads its sums are split by the thread count, which rounds differently: a solve would then depend
    on the machine's cores and on the executor (a Dask worker runs with OPENBLAS_NUM_THREADS=1), and a start that
    IPOPT does not converge ends far from where it ends elsewhere (``tests/test_ocp_workers.py``). The wheel holds
    the library under several names, each a copy of its own: the copies the process has loaded are the ones set
    (on Linux, read from ``/proc/self/maps``); where that cannot be read, the one of the library's versioned name,
    which the plugin loads. One thread is as fast on these small sparse problems (measured on the RRS). numpy's
    BLAS is a library of its own and is left alone.
    """
    import ctypes
    import glob
    import os
    import re

    import casadi

    folder = os.path.dirname(os.path.realpath(casadi.__file__))
    candidates = sorted(os.path.realpath(p) for p in glob.glob(os.path.join(folder, "*openblas*")))
    try:
        with open("/proc/self/maps", encoding="utf-8", errors="replace") as fh:
            mapped = {line.split(maxsplit=5)[5].strip() for line in fh if len(line.split(maxsplit=5)) == 6}
        paths = [p for p in candidates if p in mapped]
    except OSError:
        paths = [p for p in candidates if re.search(r"\.so\.\d+$|\.\d+\.dylib$", p)] or candidates[:1]
    done = 0
    for path in paths:
        try:
            setter = ctypes.CDLL(path).openblas_set_num_threads
        except (OSError, AttributeError):
            continue
        setter.argtypes = [ctypes.c_int]
        setter(1)
        done += 1
    return done
