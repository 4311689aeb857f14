"""numba's on-disk cache, made to notice an edit anywhere in the compiled core.

numba keys a cached function on its own source file: a cached engine function would keep the
machine code of a physics function that has since been edited in another file, and give the
old numbers without a word. The functions of the compiled core (the files of ``CORE_DIRS``)
are stamped instead with one digest of every source file of the core, so that an edit anywhere
in it recompiles all of it. Installed when this module is imported (``physics.jit`` imports it before it
decorates anything, and every compiled function is decorated through ``physics.jit``).
Where numba lacks the hook this uses (its list of locator classes), numba's own behaviour stays.
"""

from __future__ import annotations

import hashlib
from pathlib import Path

from numba.core import caching, config

_ROOT = Path(__file__).resolve().parent
CORE_DIRS = [_ROOT / "physics", _ROOT / "engines", _ROOT / "engines" / "compiled"]  # every module with compiled functions
CORE_DATA = [_ROOT / "data" / "dop853_tableau.json"]  # numbers compiled into the engine
_digests = {}


def core_digest():
    """SHA-256 of the names and contents of the core's source and data files (computed once per process)."""
    key = tuple(CORE_DIRS) + tuple(CORE_DATA)
    if key not in _digests:
        h = hashlib.sha256()
        files = [p for folder in CORE_DIRS for p in sorted(folder.glob("*.py"))] + list(CORE_DATA)
        for path in files:
            h.update(path.name.encode())
            h.update(path.read_bytes())
        _digests[key] = h.hexdigest()
    return _digests[key]


def _in_core(py_file):
    try:
        folder = Path(py_file).resolve().parent
    except (OSError, TypeError):
        return False
    return any(folder == d.resolve() for d in CORE_DIRS)


def _core_locator(base):
    """``base`` (a numba locator) for the core's files only, stamped with the core's digest."""

    class CoreLocator(base):
        tetherwing_core = True

        def get_source_stamp(self):
            return ("tetherwing core", core_digest())

        @classmethod
        def from_function(cls, py_func, py_file):
            if not _in_core(py_file):
                return None
            return super().from_function(py_func, py_file)

    CoreLocator.__name__ = CoreLocator.__qualname__ = f"Core{base.__name__}"
    return CoreLocator


def _numba(name):
    """A name of numba's caching module, public since numba 0.60, underscored before."""
    return getattr(caching, name, None) or getattr(caching, "_" + name, None)


def install():
    """Put the core locators ahead of numba's own (same cache folders, same order); idempotent.

    Returns False, changing nothing, where numba has no locator list to extend or the user chose
    the locators (``NUMBA_CACHE_LOCATOR_CLASSES``, which numba then uses instead of the list).
    """
    if getattr(config, "CACHE_LOCATOR_CLASSES", ""):
        return False
    classes = getattr(_numba("CacheImpl"), "_locator_classes", None)
    bases = [_numba(n) for n in ("UserProvidedCacheLocator", "InTreeCacheLocator", "UserWideCacheLocator")]
    if not isinstance(classes, list) or None in bases:
        return False
    if not any(getattr(c, "tetherwing_core", False) for c in classes):
        classes[:0] = [_core_locator(b) for b in bases]
    return True


install()  # importing the module installs the locators (idempotent)
