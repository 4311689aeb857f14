"""The checkpoint of a power curve: its identity on the first line, then one JSON line per finished speed.

Both power curves (the schedule's, ``optimize.power_curve``, and the optimal-control one, ``ocp.power_curve``) keep
one; they differ only in what a line holds (each checks its own, ``check``) and in their messages. The file is read
back like any file a user names (bounded, regular files only, never through a link, UTF-8) and validated line by
line: a line that is not a point of this curve is one InputError naming the file and the line. A last line without
its newline was cut by an interruption: that speed is computed again.
"""

from __future__ import annotations

import json
import os

from ..errors import InputError
from .atomic import atomic_write_text, open_append
from .reading import MAX_TABLE_BYTES, read_user_text


def json_or_none(line):
    """The JSON value of ``line``, or None where it is not JSON (or nested beyond the parser's depth)."""
    try:
        return json.loads(line)
    except (ValueError, RecursionError):
        return None


def is_number(v):
    """A JSON number (an int or a float, not a bool)."""
    return isinstance(v, (int, float)) and not isinstance(v, bool)


class SpeedPoints:
    """The finished speeds of a power curve, ``done`` {wind speed [m s⁻¹]: record}, read from ``path`` where
    ``resume`` and written back there (none kept where ``path`` is None).

    Parameters
    ----------
    path : pathlib.Path or None
    identity : JSON value
        The curve's identity (scenario, speeds, options): the first line; a file with another is refused.
    resume : bool
        Read the finished speeds back; else the file is started anew.
    check : callable
        ``check(value) -> record or None``: a line's JSON value as a record of this curve, or None where it is not.
    other_curve, not_a_point : str
        What the refusals say after ``--resume: PATH`` (a file of another curve; line N: a line that is not a point).
    allow_nan : bool
        Whether a record may hold NaN (written as JSON's ``NaN``).
    """

    def __init__(self, path, identity, resume, check, other_curve, not_a_point, allow_nan=True):
        self.path, self.allow_nan = path, allow_nan
        self.done = {}
        if path is None:
            return
        if not (os.path.lexists(path) and resume):
            atomic_write_text(path, json.dumps(identity) + "\n")
            return
        what = f"--resume: {path}"
        text = read_user_text(path, what, MAX_TABLE_BYTES, nofollow=True)
        lines = text.splitlines()
        if text and not text.endswith("\n"):
            lines = lines[:-1]  # a line cut by an interruption: computed again
        if not lines or json_or_none(lines[0]) != identity:
            raise InputError(f"{what} {other_curve}")
        for n, line in enumerate(lines[1:], start=2):
            rec = check(json_or_none(line))
            if rec is None:
                raise InputError(f"{what}, line {n}: {not_a_point}")
            self.done[rec["row"]["wind_speed_m_s"]] = rec
        # rewritten whole (without a cut line), so that appending goes on from whole lines
        atomic_write_text(path, "\n".join([json.dumps(identity)] + [json.dumps(r, allow_nan=allow_nan)
                                                                     for r in self.done.values()]) + "\n")

    def put(self, rec):
        """Add a finished speed's record (and its line)."""
        self.done[rec["row"]["wind_speed_m_s"]] = rec
        if self.path is not None:
            with open_append(self.path) as fh:
                fh.write(json.dumps(rec, allow_nan=self.allow_nan) + "\n")
                fh.flush()
