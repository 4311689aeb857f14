"""The one exception users see for bad input."""


class InputError(ValueError):
    """Bad input: a one-line message that names the parameter and the accepted range."""


def require_int_at_least(name, value, low):
    """Raise InputError unless ``value`` is an integer >= ``low``."""
    if not isinstance(value, int) or isinstance(value, bool) or value < low:
        raise InputError(f"{name}: expected an integer >= {low}, got {value!r}")
