"""Writing files without following a link that someone else put there: the one primitive every writer uses.

Every file tetherwing writes, outputs and their side files alike (checkpoints, locks, figures,
sidecars, the folders of scenarios and sweep parts), is written here:

* ``atomic_write_bytes``: a new file is created next to the target with ``O_CREAT | O_EXCL |
  O_NOFOLLOW`` (so that nothing planted under its name is opened), written, fsynced and renamed
  over the target within the same open directory (``renameat``: a rename replaces a name, it
  never writes through a link). A symbolic link, a directory or any other non-regular file at the
  target is refused with one line, except, where the caller says so (``stream_ok``: the output
  the user named), a character device or a FIFO, written in place (``/dev/null``, a pipe to a
  reader): renaming over them would put a regular file where a device node or a pipe was.
* ``make_dir``: a folder tetherwing writes into (``--plots``, ``reproduce --out``,
  ``OUT.scenarios/``, ``OUT.parts/``), created or accepted only as a real directory, never a link;
  files written into it (``own_dir=True``) open it with ``O_NOFOLLOW`` as well, so that a link
  swapped in while the work ran is refused too.
* ``open_append``: a checkpoint that grows line by line, opened with ``O_NOFOLLOW`` and accepted
  only as a regular file with one name (it was created by ``atomic_write_bytes``).
* ``open_lock``: a lock file, created with ``O_NOFOLLOW``, regular files only.

``-`` is standard output. Every failure (``ENOSPC`` on ``/dev/full``, a read-only disk, a link)
is one InputError line naming the path.
"""

from __future__ import annotations

import errno
import fcntl
import io
import os
import secrets
import stat
import sys
from pathlib import Path

from ..errors import InputError
from .outputs import STDOUT

_CLOEXEC = getattr(os, "O_CLOEXEC", 0)
_NOFOLLOW = getattr(os, "O_NOFOLLOW", 0)
_DIRECTORY = getattr(os, "O_DIRECTORY", 0)
_NO_LINKS = ("tetherwing never writes through a symbolic link: remove it, or name the file it points to")


def kind_of(mode):
    """What a file of ``mode`` (``st_mode``) is, for a message: 'a symbolic link', 'a FIFO', ..."""
    for test, what in ((stat.S_ISLNK, "a symbolic link"), (stat.S_ISDIR, "a directory"), (stat.S_ISFIFO, "a FIFO"),
                       (stat.S_ISCHR, "a device"), (stat.S_ISBLK, "a device"), (stat.S_ISSOCK, "a socket")):
        if test(mode):
            return what
    return "a regular file" if stat.S_ISREG(mode) else "not a regular file"


def _cannot(path, exc):
    return InputError(f"{path}: cannot write: {exc.strerror or type(exc).__name__}")


def _write_all(fd, data):
    view = memoryview(data)
    while view:
        view = view[os.write(fd, view):]


def _open_dir(directory, own):
    """A descriptor of ``directory``; ``own``: a folder tetherwing made, opened without following a link."""
    try:
        return os.open(directory, os.O_RDONLY | _DIRECTORY | _CLOEXEC | (_NOFOLLOW if own else 0))
    except OSError as exc:
        if own and exc.errno in (errno.ELOOP, errno.ENOTDIR):
            try:
                what = kind_of(os.lstat(directory).st_mode)
            except OSError:
                what = "not a directory"
            raise InputError(f"{directory}: is {what}, not the folder tetherwing made; {_NO_LINKS}") from None
        raise _cannot(directory, exc) from None


def _lstat_at(name, dfd):
    try:
        return os.stat(name, dir_fd=dfd, follow_symlinks=False)
    except FileNotFoundError:
        return None


def _write_in_place(path, name, dfd, data):
    """Write a character device or a FIFO the user named, in place; anything else found there is refused."""
    try:
        target = os.stat(name, dir_fd=dfd)
    except OSError as exc:
        raise _cannot(path, exc) from None
    fifo = stat.S_ISFIFO(target.st_mode)
    # a FIFO with no reader would block an ordinary open forever: open without blocking, then block
    flags = os.O_WRONLY | _CLOEXEC | (os.O_NONBLOCK if fifo else 0)
    try:
        fd = os.open(name, flags, dir_fd=dfd)  # no O_CREAT: this never makes a file
    except OSError as exc:
        if fifo and exc.errno == errno.ENXIO:
            raise InputError(f"{path}: a FIFO that no process reads; expected a reader or a file") from None
        raise _cannot(path, exc) from None
    try:
        mode = os.fstat(fd).st_mode
        if not (stat.S_ISCHR(mode) or stat.S_ISFIFO(mode)):  # swapped since it was looked at
            raise InputError(f"{path}: changed while being opened; expected a device or a FIFO")
        if fifo:
            fcntl.fcntl(fd, fcntl.F_SETFL, fcntl.fcntl(fd, fcntl.F_GETFL) & ~os.O_NONBLOCK)
        _write_all(fd, data)
    except OSError as exc:
        raise _cannot(path, exc) from None
    finally:
        os.close(fd)


def _temporary(dfd, name, mode):
    """A new file beside ``name`` in the directory ``dfd``: (its name, a descriptor open for writing)."""
    stem = name[:100]
    for _ in range(100):
        tmp = f".{stem}.{secrets.token_hex(4)}.tmp"
        try:
            fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL | _NOFOLLOW | _CLOEXEC, 0o666, dir_fd=dfd)
        except FileExistsError:
            continue
        if mode is not None:
            os.fchmod(fd, mode)  # keep the replaced file's permissions (0666 less the umask otherwise)
        return tmp, fd
    raise InputError(f"{name}: cannot create a temporary file beside it")


def _check_target(path, st, stream_ok):
    """Whether the existing ``st`` at ``path`` is written in place (True) or replaced (False); else refused."""
    if st is None or stat.S_ISREG(st.st_mode):
        return False
    if stat.S_ISDIR(st.st_mode):
        raise InputError(f"{path}: is a directory; expected a file")
    if stat.S_ISLNK(st.st_mode):
        if stream_ok:
            try:
                target = os.stat(path).st_mode
            except OSError:
                target = 0
            if stat.S_ISCHR(target) or stat.S_ISFIFO(target):  # /dev/stdout on a terminal: no file is replaced
                return True
        raise InputError(f"{path}: is a symbolic link; {_NO_LINKS}")
    if stream_ok and (stat.S_ISCHR(st.st_mode) or stat.S_ISFIFO(st.st_mode)):
        return True
    raise InputError(f"{path}: is {kind_of(st.st_mode)}, not a regular file; expected a file tetherwing may replace")


def atomic_write_bytes(path, data: bytes, *, stream_ok=False, own_dir=False):
    """Write ``data`` to ``path`` so that readers see the old file or the new one, never a torn one.

    Parameters
    ----------
    path : str or Path
        Target file; ``-`` writes to standard output.
    data : bytes
    stream_ok : bool
        The output the user named: an existing character device or FIFO there (or a link to one)
        is written in place. Side files (False) must be regular files or new.
    own_dir : bool
        ``path`` is in a folder tetherwing made (``make_dir``): a link at that folder is refused.
        Otherwise a missing folder above ``path`` is created.

    Returns
    -------
    Path or str
        ``path``.

    Raises
    ------
    InputError
        One line when the target is a link, a directory or another special file, or the write fails.
    """
    if os.fspath(path) == STDOUT:
        try:
            sys.stdout.flush()
            sys.stdout.buffer.write(data)
            sys.stdout.buffer.flush()
        except BrokenPipeError:  # the reader went away (``| head``): the command ends quietly
            raise
        except OSError as exc:
            raise _cannot("standard output", exc) from None
        return path
    path = Path(path)
    name = path.name
    if not name or name in (".", ".."):
        raise InputError(f"{path}: not a file name; expected a file")
    if not own_dir:
        try:
            path.parent.mkdir(parents=True, exist_ok=True)  # an output may go to a folder not made yet
        except OSError as exc:
            raise _cannot(path, exc) from None
    dfd = _open_dir(path.parent, own_dir)
    try:
        st = _lstat_at(name, dfd)
        if _check_target(path, st, stream_ok):
            _write_in_place(path, name, dfd, data)
            return path
        tmp, fd = _temporary(dfd, name, None if st is None else stat.S_IMODE(st.st_mode) & 0o777)
        try:
            try:
                _write_all(fd, data)
                os.fsync(fd)
            finally:
                os.close(fd)
            os.replace(tmp, name, src_dir_fd=dfd, dst_dir_fd=dfd)
        except BaseException:
            try:
                os.unlink(tmp, dir_fd=dfd)
            except OSError:
                pass
            raise
        try:  # make the rename itself durable
            os.fsync(dfd)
        except OSError:
            pass
    except OSError as exc:
        raise _cannot(path, exc) from None
    finally:
        os.close(dfd)
    return path


def atomic_save_figure(fig, path, dpi=100, **kw):
    """Save a matplotlib figure atomically, in the format its file name ends with (PNG by default).

    The figure is rendered into memory and written by ``atomic_write_bytes`` (``kw``: its options).
    """
    buf = io.BytesIO()
    suffix = Path(os.fspath(path)).suffix[1:].lower() if os.fspath(path) != STDOUT else ""
    fig.savefig(buf, dpi=dpi, format=suffix if suffix in fig.canvas.get_supported_filetypes() else "png")
    return atomic_write_bytes(path, buf.getvalue(), **kw)


def atomic_write_text(path, text: str, **kw):
    """Text version of ``atomic_write_bytes`` (UTF-8)."""
    return atomic_write_bytes(path, text.encode("utf-8"), **kw)


def make_dir(path):
    """Create the folder ``path`` (and missing folders above it), or accept it where it is a directory already.

    A symbolic link, a file or anything else at ``path`` is refused: files written into it then
    go through ``atomic_write_bytes(..., own_dir=True)``.

    Raises
    ------
    InputError
        One line naming the folder.
    """
    path = Path(path)
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        try:
            os.mkdir(path)
        except FileExistsError:
            pass
        st = os.lstat(path)
    except OSError as exc:
        raise InputError(f"{path}: cannot create the folder: {exc.strerror or type(exc).__name__}") from None
    if stat.S_ISLNK(st.st_mode):
        raise InputError(f"{path}: is a symbolic link; {_NO_LINKS}")
    if not stat.S_ISDIR(st.st_mode):
        raise InputError(f"{path}: is {kind_of(st.st_mode)}; expected a folder (or no file of that name)")
    return path


def _checked_fd(fd, path, one_name):
    st = os.fstat(fd)
    if not stat.S_ISREG(st.st_mode) or (one_name and st.st_nlink != 1):
        os.close(fd)
        what = kind_of(st.st_mode) if not stat.S_ISREG(st.st_mode) else "a file with other names (hard links)"
        raise InputError(f"{path}: is {what}; expected the regular file tetherwing wrote")
    return fd


def open_append(path):
    """The checkpoint ``path`` (written first by ``atomic_write_bytes``) open for appending text lines.

    Opened with ``O_NOFOLLOW`` and without blocking; only a regular file with a single name is accepted.
    """
    try:
        fd = os.open(path, os.O_WRONLY | os.O_APPEND | _NOFOLLOW | os.O_NONBLOCK | _CLOEXEC)
    except OSError as exc:
        if exc.errno == errno.ELOOP:
            raise InputError(f"{path}: is a symbolic link; {_NO_LINKS}") from None
        raise _cannot(path, exc) from None
    fd = _checked_fd(fd, path, one_name=True)
    fcntl.fcntl(fd, fcntl.F_SETFL, fcntl.fcntl(fd, fcntl.F_GETFL) & ~os.O_NONBLOCK)
    return os.fdopen(fd, "a", encoding="utf-8")


def open_lock(path):
    """A descriptor of the lock file ``path``, created if missing, never through a link; regular files only."""
    try:
        fd = os.open(path, os.O_RDWR | os.O_CREAT | _NOFOLLOW | os.O_NONBLOCK | _CLOEXEC, 0o666)
    except OSError as exc:
        if exc.errno == errno.ELOOP:
            raise InputError(f"{path}: is a symbolic link; {_NO_LINKS}") from None
        raise
    return _checked_fd(fd, path, one_name=False)
