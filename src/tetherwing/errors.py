"""The one exception users see for bad input."""


class InputError(ValueError):
    """Bad input: a one-line message that names the parameter and the accepted range."""
