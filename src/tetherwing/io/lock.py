"""One writer per output: an exclusive lock on a file next to it, refused at once when held.

``flock`` locks end with the process that holds them, SIGKILL included, so a killed sweep never
leaves a stale lock. The lock file is removed on release; a process that opened it just before
checks, once it holds the lock, that the name still refers to the file it locked, and otherwise
starts again on the new one. The lock file is opened by ``atomic.open_lock``: never through a
symbolic link, regular files only.
"""

from __future__ import annotations

import fcntl
import os
from contextlib import contextmanager
from pathlib import Path

from ..errors import InputError
from .atomic import open_lock


def lock_path(out):
    """The lock file of output ``out``: ``OUT.lock`` beside it."""
    out = Path(out)
    return out.with_name(out.name + ".lock")


@contextmanager
def exclusive(out, flag="--out"):
    """Hold the lock of output ``out`` for the duration of the ``with`` block.

    Raises
    ------
    InputError
        When another process holds it (one line naming ``flag`` and the output).
    """
    path = lock_path(out)
    while True:
        try:
            path.parent.mkdir(parents=True, exist_ok=True)  # an output may go to a folder not made yet
            fd = open_lock(path)  # never through a link planted under its name; regular files only
        except OSError as exc:
            raise InputError(f"{flag} {out}: cannot create the lock file {path}: "
                             f"{exc.strerror or type(exc).__name__}") from None
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            os.close(fd)
            raise InputError(f"{flag} {out}: another tetherwing process is writing this output (it holds {path}); "
                             "wait for it to finish, or choose another output") from None
        try:
            same = os.stat(path, follow_symlinks=False).st_ino == os.fstat(fd).st_ino
        except FileNotFoundError:
            same = False
        if same:
            break
        os.close(fd)  # the holder removed the file we opened as it released it: lock the new one
    try:
        yield path
    finally:
        try:
            os.unlink(path)
        except OSError:
            pass
        os.close(fd)
