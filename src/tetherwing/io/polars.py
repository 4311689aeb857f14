"""Reading polars from CSV (``alpha_deg`` plus a lift and a drag column)."""

from __future__ import annotations

import csv
import math
from functools import lru_cache
from importlib import resources
from pathlib import Path

from ..errors import InputError, named
from ..models import Polar
from .reading import read_user_text

BUILTIN_POLARS = {
    "naca0015_table_b1": (
        "naca0015_table_b1.csv",
        "Ramesh (2014), Table B.1: NACA 0015 section coefficients through 360 deg, "
        "from Sheldahl and Klimas (1981), SAND80-2114",
    ),
}


DEFAULT_COLUMNS = ("alpha_deg", "cl", "cd")  # names the schema itself gives (its defaults)


def read_polar_csv(path, lift_column="cl", drag_column="cd", name=None, source=""):
    """Load a polar from a CSV file with ``alpha_deg`` and the named lift and drag columns.

    Parameters
    ----------
    path : str or Path
        CSV file with a header row.
    lift_column, drag_column : str
        Column names of the section lift and drag coefficients [-].
    """
    path = Path(path)
    label = name or path.stem
    text = read_user_text(path, f"polar.table {path}")
    return parse_polar_csv(text, lift_column, drag_column, label, source or str(path))


def parse_polar_csv(text, lift_column, drag_column, name, source):
    """Parse CSV text into a Polar; every problem is one InputError line.

    Messages name the polar, the column asked for and line numbers, never the file's text: the
    file may be anything the user pointed ``polar.table`` at (``/etc/passwd``).
    """
    try:
        rows = list(csv.reader(line for line in text.splitlines()
                               if line.strip() and not line.lstrip().startswith("#")))
    except csv.Error:
        raise InputError(f"polar {name!r}: not a CSV table; expected a header row with alpha_deg and the lift and "
                         "drag columns, then numeric rows") from None
    if not rows:
        raise InputError(f"polar {name!r}: the file is empty")
    header = [h.strip() for h in rows[0]]
    # a column name the scenario gives is its own text: shown where it is the schema's default, else by its key
    for col, key in (("alpha_deg", None), (lift_column, "polar.lift_column"), (drag_column, "polar.drag_column")):
        if col not in header:
            what = f"no column {col!r}" if col in DEFAULT_COLUMNS else f"no column of the name {key} gives"
            raise InputError(f"polar {name!r}: {what} in the header (line 1); expected a header row with alpha_deg "
                             "and the columns polar.lift_column and polar.drag_column name")
    ia, il, idr = header.index("alpha_deg"), header.index(lift_column), header.index(drag_column)
    alpha, cl, cd = [], [], []
    for n, row in enumerate(rows[1:], start=2):
        try:
            alpha.append(float(row[ia]))
            cl.append(float(row[il]))
            cd.append(float(row[idr]))
        except (ValueError, IndexError):
            raise InputError(f"polar {name!r}: line {n} is not numeric in alpha_deg, the lift or the drag column; "
                             "expected a number in each") from None
    for n, a in enumerate(alpha, start=2):
        if not math.isfinite(a):
            raise InputError(f"polar {name!r}: line {n} has a non-finite alpha_deg")
    return Polar.from_degrees(alpha, cl, cd, name=name, source=source)


@lru_cache(maxsize=16)
def builtin_polar(name="naca0015_table_b1", lift_column="cl", drag_column="cd"):
    """A polar shipped with the package (see ``BUILTIN_POLARS``); parsed once per process."""
    try:
        filename, source = BUILTIN_POLARS[name]
    except KeyError:
        raise InputError(f"polar.table: unknown built-in polar {named(name, BUILTIN_POLARS)}; built-in: "
                         f"{', '.join(BUILTIN_POLARS)}, "
                         "or give a path to a CSV file") from None
    text = resources.files("tetherwing.data").joinpath(filename).read_text(encoding="utf-8")
    return parse_polar_csv(text, lift_column, drag_column, name, source)
