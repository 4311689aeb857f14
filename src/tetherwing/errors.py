"""The one exception users see for bad input."""

import re

_NAME = re.compile(r"[A-Za-z0-9_.+-]{1,40}")


class InputError(ValueError):
    """Bad input: a one-line message that names the parameter and the accepted range."""


class MainGuardError(RuntimeError):
    """Worker processes asked for at the top level of a script that has no ``if __name__ == "__main__":`` guard.

    The process pools (``executor="local"``, and ``"auto"`` for an engine that holds the GIL; threads need no
    guard) start their workers with ``spawn``, which re-runs the main script in every worker
    before it can work; unguarded, each worker would reach the same call and start workers of its
    own. A RuntimeError, as multiprocessing's own for this mistake, and not an InputError: it is a
    mistake in the calling program, not in a value, and the sweep and the optimiser turn an
    InputError of one point into a failed row, which must not happen to this one.
    """


def named(text, known):
    """``text`` itself where it is one of ``known`` (schema-defined names), else ``(N characters)``.

    For a name in a message, e.g. an unknown key: the user's own text is never echoed.
    """
    if isinstance(text, str) and text in known:
        return text
    n = len(text) if isinstance(text, str) else 0
    return f"({n} character{'s' if n != 1 else ''})"


MAX_QUOTED = 200  # characters of one word of a message (a path) shown at most


def bounded(message):
    """``message`` with every word longer than ``MAX_QUOTED`` characters cut (a path of 100000 characters).

    The last net before a message is printed: a message stays one short line whatever it names.
    """
    words = message.split(" ")
    return " ".join(w if len(w) <= MAX_QUOTED else f"{w[:60]}...({len(w)} characters)" for w in words)


def printable(message):
    """``message`` with characters that are not printable (control characters, undecodable bytes) escaped."""
    return "".join(c if c.isprintable() else f"\\x{ord(c) & 0xff:02x}" if ord(c) < 0x100 or 0xdc80 <= ord(c) <= 0xdcff
                   else f"\\u{ord(c):04x}" for c in message)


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


def shown(value, known=()):
    """A value as an error message may show it: numbers as themselves, text by its length only.

    Scenario values, CSV cells and command-line text can come from any file the user named (a
    secret, ``/etc/shadow``): no message quotes them. Text is shown as itself only where it is
    one of ``known``, words the schema itself defines (a key, a section, a choice).
    """
    if isinstance(value, str):
        if value in known:
            return repr(value)
        return f"text of {len(value)} character{'s' if len(value) != 1 else ''}"
    if isinstance(value, int) and not isinstance(value, bool) and abs(value) >= 10**30:
        return f"an integer of about {int(value.bit_length() * 0.30103) + 1} digits"  # str() of 5000 digits raises
    if value is None or isinstance(value, (bool, int, float)):
        return repr(value)
    if isinstance(value, dict):
        return "a section"
    if isinstance(value, (list, tuple)):
        return "a list"
    return f"a value of type {type(value).__name__}"
