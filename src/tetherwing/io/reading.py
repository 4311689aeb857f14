"""Reading the files a user names: bounded in size and time, never echoed in an error.

Every user file (scenario, polar CSV, sweep table, optimisation checkpoint) goes through
``read_user_bytes``: it opens without blocking (a FIFO with no writer would hang an ordinary
``open``), accepts regular files only (``/dev/zero`` and FIFOs never end), and reads at most
``limit`` bytes plus one to tell a file that is too large. Error messages name the file and say
what is wrong; they never quote its bytes, which may be a secret (``/etc/shadow``,
``/proc/self/environ``).
"""

from __future__ import annotations

import errno
import os
import stat

from ..errors import InputError

MAX_TEXT_BYTES = 4 * 2**20      # scenario files and polar tables: a few MB is plenty [bytes]
MAX_TABLE_BYTES = 1024 * 2**20  # sweep tables and optimisation checkpoints [bytes]


def _mib(n):
    return f"{n / 2**20:g} MiB"


def read_user_bytes(path, what, limit=MAX_TEXT_BYTES, nofollow=False):
    """The bytes of the regular file ``path``, at most ``limit`` of them.

    Parameters
    ----------
    path : str or Path
        The file the user named.
    what : str
        How errors name it, e.g. ``"polar.table /data/my.csv"``.
    limit : int
        Largest accepted size [bytes].
    nofollow : bool
        Refuse a symbolic link at ``path``: for the side files tetherwing wrote itself (checkpoints,
        manifests, sidecars), which it never reads through a link someone else put there.

    Raises
    ------
    InputError
        One line naming ``what``: missing, not a regular file, unreadable, or larger than ``limit``.
    """
    flags = os.O_RDONLY | os.O_NONBLOCK | getattr(os, "O_CLOEXEC", 0) | (os.O_NOFOLLOW if nofollow else 0)
    try:
        fd = os.open(os.fspath(path), flags)
    except OSError as exc:
        if nofollow and exc.errno == errno.ELOOP:
            raise InputError(f"{what}: is a symbolic link; expected the regular file tetherwing wrote") from None
        raise InputError(f"{what}: cannot read: {exc.strerror or type(exc).__name__}") from None
    try:
        mode = os.fstat(fd).st_mode
        if stat.S_ISDIR(mode):
            raise InputError(f"{what}: is a directory; expected a file")
        if not stat.S_ISREG(mode):
            raise InputError(f"{what}: not a regular file (a device, FIFO or socket); expected a file")
        chunks, size = [], 0
        while size <= limit:  # /proc files say size 0 in stat: count what is read instead
            try:
                block = os.read(fd, min(2**20, limit + 1 - size))
            except OSError as exc:
                raise InputError(f"{what}: cannot read: {exc.strerror or type(exc).__name__}") from None
            if not block:
                break
            chunks.append(block)
            size += len(block)
        if size > limit:
            raise InputError(f"{what}: larger than {_mib(limit)}; expected a file of at most {_mib(limit)}")
        return b"".join(chunks)
    finally:
        os.close(fd)


def read_user_text(path, what, limit=MAX_TEXT_BYTES, nofollow=False):
    """``read_user_bytes`` decoded as UTF-8 (a leading byte-order mark is dropped).

    Raises
    ------
    InputError
        As ``read_user_bytes``, or when the file is not UTF-8 text (the message gives the byte offset only).
    """
    data = read_user_bytes(path, what, limit, nofollow)
    try:
        text = data.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        raise InputError(f"{what}: not UTF-8 text (byte {exc.start}); expected a UTF-8 text file") from None
    if "\x00" in text:
        raise InputError(f"{what}: contains NUL characters; expected a text file")
    return text

