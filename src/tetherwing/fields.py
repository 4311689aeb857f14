"""The declaration of one scenario key (``Field``): its unit, its range, its default, how it is derived.

Low in the package, so that every component that declares keys (``components``, the bridle laws of
``control``, the wind models of ``scenario``) and the schema that collects them (``scenario.schema``)
share one class.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Callable, Optional, Tuple

REQUIRED = object()
MAX_LIST = 100_000  # entries of a list-valued key (a wind table)


@dataclass(frozen=True)
class Field:
    """One scenario key.

    ``low``/``high`` bound numbers; ``open_low``/``open_high`` make the bound strict.
    ``nullable`` keys accept null, meaning "derived": ``derived`` says from what, and
    ``derive`` (a function of the whole scenario data) computes it (see ``resolved``).
    """

    key: str
    type: str                 # float | int | bool | str | choice | floats (a list of numbers, each in the range)
    unit: str
    doc: str
    default: Any = REQUIRED
    low: Optional[float] = None
    high: Optional[float] = None
    open_low: bool = False
    open_high: bool = False
    choices: Tuple[str, ...] = ()
    nullable: bool = False
    derived: str = ""
    derive: Optional[Callable[[dict], Any]] = None

    def range_text(self):
        if self.type == "choice":
            return "one of " + ", ".join(self.choices)
        if self.type == "bool":
            return "true or false"
        if self.type == "str":
            return "text"
        lo = "-inf" if self.low is None else f"{self.low:g}"
        hi = "inf" if self.high is None else f"{self.high:g}"
        left = "(" if (self.open_low or self.low is None) else "["
        right = ")" if (self.open_high or self.high is None) else "]"
        kind = "an integer" if self.type == "int" else "a finite number"
        if self.type == "floats":
            return f"a list of 1 to {MAX_LIST} finite numbers, each in {left}{lo}, {hi}{right}"
        return f"{kind} in {left}{lo}, {hi}{right}"


def _f(key, unit, doc, default=REQUIRED, low=None, high=None, open_low=False, open_high=False, nullable=False,
       derived="", derive=None):
    return Field(key, "float", unit, doc, default, low, high, open_low, open_high, (), nullable, derived, derive)


def _fs(key, unit, doc, low=None, high=None, derived="", derive=None):
    return Field(key, "floats", unit, doc, None, low, high, nullable=True, derived=derived, derive=derive)


def _i(key, doc, default=REQUIRED, low=None, high=None, nullable=False, derived=""):
    return Field(key, "int", "-", doc, default, low, high, nullable=nullable, derived=derived)


ANGLE = dict(low=-360.0, high=360.0)
