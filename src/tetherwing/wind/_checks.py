"""Range checks for the wind inputs: one InputError line naming the scenario key and its range."""

import math
import numbers

from ..errors import InputError, shown


def _shown(value):
    """A number as ``%g`` (numpy scalars too), anything else as the project's ``shown`` does."""
    if isinstance(value, numbers.Real) and not isinstance(value, bool):
        return f"{float(value):g}"
    return shown(value)


def _interval(low, high, open_low):
    return f"{'(' if open_low else '['}{low:g}, {high:g}]"


def finite_in(name, value, low, high, unit="", open_low=False):
    """``value`` as a float if it is a finite number in [low, high] (or (low, high]); else InputError.

    The message reads ``wind.dt_s = -1: expected a finite number in (0, 3600] [s]``.
    """
    suffix = f" [{unit}]" if unit else ""
    # a number only: bool is an int subclass (True is no intensity) and text is not parsed here
    real = isinstance(value, numbers.Real) and not isinstance(value, bool)
    x = float(value) if real else math.nan
    if not math.isfinite(x) or x < low or x > high or (open_low and x == low):
        raise InputError(f"{name} = {_shown(value)}: expected a finite number in "
                         f"{_interval(low, high, open_low)}{suffix}")
    return x


def choice(name, value, choices):
    """``value`` if it is one of ``choices``; else InputError listing them."""
    if not isinstance(value, str) or value not in choices:
        raise InputError(f"{name} = {_shown(value)}: expected one of {', '.join(choices)}")
    return value
