"""The one exception users see for bad input."""

import re

_NAME = re.compile(r"[A-Za-z0-9_.+-]{1,40}")


class InputError(ValueError):
    """Bad input: a one-line message that names the parameter and the accepted range."""


class MainGuardError(RuntimeError):
    """Worker processes asked for at the top level of a script that has no ``if __name__ == "__main__":`` guard.

    The pools start their workers with ``spawn``, which re-runs the main script in every worker
    before it can work; unguarded, each worker would reach the same call and start workers of its
    own. A RuntimeError, as multiprocessing's own for this mistake, and not an InputError: it is a
    mistake in the calling program, not in a value, and the sweep and the optimiser turn an
    InputError of one point into a failed row, which must not happen to this one.
    """


def require_int_at_least(name, value, low):
    """Raise InputError unless ``value`` is an integer >= ``low``."""
    if not isinstance(value, int) or isinstance(value, bool) or value < low:
        raise InputError(f"{name}: expected an integer >= {low}, got {shown(value)}")


def require_int_in(name, value, low, high, why=""):
    """Raise InputError unless ``value`` is an integer in [``low``, ``high``]; ``why`` explains the upper bound."""
    if not isinstance(value, int) or isinstance(value, bool) or not low <= value <= high:
        raise InputError(f"{name}: expected an integer in [{low}, {high}]{why}, got {shown(value)}")


SEED_MAX = 2**32 - 1  # numpy's legacy generator, which scipy's differential evolution seeds, takes 32 bits


def max_workers():
    """Most worker processes a command may start: twice the CPUs (each holds a compiled engine, ~200 MB)."""
    import os

    return 2 * max(1, os.cpu_count() or 1)


def shown(value):
    """A value as an error message may show it: numbers and short names as themselves, other text by its length.

    Scenario values can come from any file the user named; a long or odd string is shown by
    its length only, so that no message quotes more than a short word of a file.
    """
    if isinstance(value, str):
        return repr(value) if _NAME.fullmatch(value) else f"text of {len(value)} characters"
    if value is None or isinstance(value, (bool, int, float)):
        return repr(value)
    if isinstance(value, dict):
        return "a section"
    if isinstance(value, (list, tuple)):
        return "a list"
    return f"a value of type {type(value).__name__}"
