"""Reading a measured or prescribed wind time series from CSV (``t_s``, ``speed_m_s``, ``direction_deg``).

The file goes through the package's bounded reader (``io.reading``: regular UTF-8 files only, a size
limit, never echoed), and is parsed as ``io.polars`` parses polars: a header row, blank lines and
``#`` comment lines skipped, every problem one InputError line that names the file as the user gave
it, the line and the column, and the accepted range. No message quotes the file's cells.
"""

import csv
import math

import numpy as np

from ..errors import InputError
from ..io.reading import read_user_text

REQUIRED = ("t_s", "speed_m_s")
OPTIONAL = ("direction_deg",)
MAX_ROWS = 10 ** 6
MAX_WIND_FILE_BYTES = 64 * 2 ** 20  # 10**6 rows of three 20-character cells fit [bytes]
SPEED_RANGE = (0.0, 200.0)          # [m s⁻¹], as wind.speed_m_s
DIRECTION_RANGE = (-360.0, 360.0)   # [deg], as the scenario's angles

_RANGES = {"speed_m_s": (SPEED_RANGE, "m s⁻¹"), "direction_deg": (DIRECTION_RANGE, "deg")}


def _numbered_rows(text):
    """(line number, cells) of every line that is not blank or a ``#`` comment."""
    for number, line in enumerate(text.splitlines(), start=1):
        if line.strip() and not line.lstrip().startswith("#"):
            yield number, [cell.strip() for cell in next(csv.reader([line]))]


def _header(what, number, cells):
    """Column index of each known column; unknown, repeated or missing columns are refused."""
    allowed = REQUIRED + OPTIONAL
    index = {}
    for k, name in enumerate(cells, start=1):
        if name not in allowed or name in index:  # the cell itself is never quoted: it may be anything
            why = f"repeats {name}" if name in index else f"is not one of {', '.join(allowed)}"
            raise InputError(f"{what}: line {number}, column {k} of the header {why}; expected a header t_s, "
                             "speed_m_s and optionally direction_deg")
        index[name] = k - 1
    for name in REQUIRED:
        if name not in index:
            raise InputError(f"{what}: no column {name!r} in the header (line {number}); expected a header "
                             f"t_s, speed_m_s and optionally direction_deg")
    return index


def _cell(what, number, cells, column, name):
    try:
        return float(cells[column])
    except (ValueError, IndexError):
        raise InputError(f"{what}: line {number}, column {name}: not a number; expected "
                         f"{_expected(name)}") from None


def _expected(name):
    if name == "t_s":
        return "a finite time [s], strictly increasing down the file"
    (low, high), unit = _RANGES[name]
    return f"a finite number in [{low:g}, {high:g}] [{unit}]"


def _check(what, number, name, value):
    if name in _RANGES:
        (low, high), _ = _RANGES[name]
        if not (math.isfinite(value) and low <= value <= high):
            why = "out of range" if math.isfinite(value) else "not finite"
            raise InputError(f"{what}: line {number}, column {name}: {why}; expected {_expected(name)}")
    elif not math.isfinite(value):
        raise InputError(f"{what}: line {number}, column t_s: not finite; expected {_expected(name)}")


def parse_wind_csv(text, what):
    """Parse CSV text into (t_s, speed_m_s, direction_rad) float arrays; ``what`` names the file in errors."""
    try:
        rows = _numbered_rows(text)
        first = next(rows, None)
        if first is None:
            raise InputError(f"{what}: the file is empty; expected a header t_s, speed_m_s and optionally "
                             f"direction_deg, then 1 to {MAX_ROWS} data rows")
        index = _header(what, *first)
        columns = {name: [] for name in index}
        last = (None, -math.inf)
        for number, cells in rows:
            if len(cells) != len(index):
                raise InputError(f"{what}: line {number} has {len(cells)} cells; expected {len(index)}, as the header")
            for name, column in index.items():
                value = _cell(what, number, cells, column, name)
                _check(what, number, name, value)
                columns[name].append(value)
            t = columns["t_s"][-1]
            if t <= last[1]:
                raise InputError(f"{what}: line {number}, column t_s: not after the time on line {last[0]}; "
                                 f"expected {_expected('t_s')}")
            last = (number, t)
            if len(columns["t_s"]) > MAX_ROWS:
                raise InputError(f"{what}: more than {MAX_ROWS} rows; expected 1 to {MAX_ROWS} data rows")
    except csv.Error:
        raise InputError(f"{what}: not a CSV table; expected a header t_s, speed_m_s and optionally "
                         f"direction_deg, then numeric rows") from None
    if not columns["t_s"]:
        raise InputError(f"{what}: no data rows after the header; expected 1 to {MAX_ROWS} data rows")
    t_s = np.array(columns["t_s"], dtype=float)
    speed = np.array(columns["speed_m_s"], dtype=float)
    direction = np.radians(np.array(columns.get("direction_deg", np.zeros(t_s.size)), dtype=float))
    return t_s, speed, direction


def read_wind_file(path):
    """Read a wind time series from the CSV file ``path``.

    The header row names ``t_s`` [s] and ``speed_m_s`` [m s⁻¹], and optionally ``direction_deg``
    [deg] (the direction of the wind in the plane of motion, 0 if absent); no other column is
    accepted. Each data row has one finite number per column: times strictly increasing, speeds in
    [0, 200] m s⁻¹, directions in [-360, 360] deg; 1 to 10**6 rows.

    Parameters
    ----------
    path : str or Path
        The file the user named; errors name it so.

    Returns
    -------
    t_s, speed_m_s, direction_rad : ndarray
        Times [s], speeds [m s⁻¹] and directions [rad], as floats.

    Raises
    ------
    InputError
        One line naming the file, the line and column, and the accepted range.
    """
    what = f"wind.file {path}"
    return parse_wind_csv(read_user_text(path, what, MAX_WIND_FILE_BYTES), what)
