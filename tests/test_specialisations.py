"""Truth: numba compiles each function of the core once per argument type, not once more per constant.

A constant argument is typed as a literal and makes numba compile the callee again (physics.jit): the
right-hand side was compiled twice on the thesis path, some 10 s of the cold start. After runs of the thesis
path and of a realistic preset, no compiled function of tetherwing has two signatures that differ only in
literal types, except the copies kept on purpose because they pay at run time (KEPT).
"""

import sys

from numba.core import types
from numba.core.registry import CPUDispatcher

import tetherwing as tw

KEPT = {"brent_min", "_residual"}  # R_TENSION as a literal: the tension search's own copy (engines.compiled.measures)


def _dispatchers():
    for name, module in list(sys.modules.items()):
        if not name.startswith("tetherwing.") or module is None:
            continue
        for obj in vars(module).values():
            if isinstance(obj, CPUDispatcher) and obj.py_func.__module__ == name:
                yield obj


def _compiled_signatures(d):
    """Every signature ``d`` has: compiled in this process, or stored in numba's cache index by the process that
    compiled it (a caller loaded from the cache never compiles its callees here, so they show none)."""
    sigs = set(d.signatures)
    try:
        sigs |= {key[0] for key in d._cache._cache_file._load_index()}  # numba's private index: {(sig, ...): file}
    except (AttributeError, OSError, EOFError):
        pass
    return sorted(sigs, key=str)


def test_no_function_is_compiled_again_for_a_constant():
    for preset in ("rrs", "boom-fixed", "rrs-realistic-tuned"):
        assert tw.run(preset, record=False).completed
    seen = 0
    for d in _dispatchers():
        sigs = _compiled_signatures(d)
        seen += len(sigs)
        plain = {tuple(types.unliteral(a) for a in sig) for sig in sigs}
        if d.py_func.__name__ not in KEPT:
            assert len(plain) == len(sigs), f"{d.py_func.__qualname__} compiled for literal arguments: {sigs}"
    assert seen > 50  # the runs compiled (or loaded) the core
