"""Checking output paths before any work: every command asks here first, so that a long run never
ends in an output it cannot write.

A path is refused, with one line naming the option, when it is in ``/proc`` or ``/sys``, lies under
a regular file, is a directory where a file is expected (or the reverse), is a symbolic link (an
output the user named may be a link to a character device or a FIFO, which is written in place),
or is in a directory where no file can be created (tried: a probe file is created and removed). An
existing path that is not a regular file (``/dev/null``, a FIFO) is accepted where a file is
expected: the atomic writer writes it in place. ``-`` means standard output where the option allows
it. Side files (checkpoints, locks, figures, sidecars) and side folders (``OUT.scenarios/``,
``OUT.parts/``) are checked by ``check_outputs`` with the output they belong to: they must be
regular files (folders) or absent, never links, and no two of them may be the same file.
"""

from __future__ import annotations

import os
import stat
import tempfile
from pathlib import Path

from ..errors import InputError

STDOUT = "-"
KERNEL_TREES = ("/proc", "/sys")  # kernel interfaces, not places for results


def _strerror(exc):
    return exc.strerror or type(exc).__name__


def _refuse_kernel_trees(flag, path):
    real = os.path.realpath(path)
    for tree in KERNEL_TREES:
        if real == tree or real.startswith(tree + "/"):
            raise InputError(f"{flag} {path}: is in {tree} (a kernel interface); expected a path in an ordinary "
                             "directory")


def _check_creatable(flag, path):
    """``path`` does not exist: its nearest existing ancestor must be a directory we can create files in."""
    missing = []
    ancestor = Path(os.path.abspath(path))
    while not os.path.lexists(ancestor):
        missing.append(ancestor.name)
        ancestor = ancestor.parent
    if not ancestor.is_dir():
        kind = "a file" if ancestor.is_file() else "not a directory"
        raise InputError(f"{flag} {path}: {ancestor} is {kind}, so nothing can be created under it; expected a "
                         "path in a directory")
    try:
        name_max = os.pathconf(ancestor, "PC_NAME_MAX")
    except (OSError, ValueError):
        name_max = 255
    for name in missing:
        if len(os.fsencode(name)) > name_max:
            raise InputError(f"{flag} {path}: a file name longer than {name_max} bytes; expected shorter names")
    _probe(flag, path, ancestor)


def _probe(flag, path, directory):
    """Create and remove a file in ``directory``: the one test that sees read-only mounts, quotas and root alike."""
    try:
        fd, tmp = tempfile.mkstemp(prefix=".tetherwing-probe-", dir=directory)
    except OSError as exc:
        raise InputError(f"{flag} {path}: cannot create files in {directory}: {_strerror(exc)}") from None
    os.close(fd)
    os.unlink(tmp)


def check_output_file(flag, path, stdout_ok=False, regular_only=False):
    """Refuse, before the work starts, an output file that could not be written.

    Parameters
    ----------
    flag : str
        The option, for the message (``"--csv"``).
    path : str or Path
        The file, or ``-`` for standard output.
    stdout_ok : bool
        Whether ``-`` (standard output) is accepted.
    regular_only : bool
        Refuse an existing device or FIFO: for outputs with files beside them (a sweep's parts, an
        optimisation's history), where writing a device in place makes no sense.

    Raises
    ------
    InputError
        One line naming ``flag`` and the path: what is wrong and what is expected.
    """
    text = os.fspath(path)
    if text == STDOUT:
        if stdout_ok:
            return
        raise InputError(f"{flag} -: this output cannot go to standard output; expected a file name")
    if not text:
        raise InputError(f"{flag}: empty path; expected a file name")
    _refuse_kernel_trees(flag, text)
    _refuse_link(flag, text, streams=not regular_only)
    try:
        st = os.stat(text)
    except FileNotFoundError:
        _check_creatable(flag, text)
        return
    except OSError as exc:
        raise InputError(f"{flag} {text}: {_strerror(exc)}; expected a writable file name") from None
    if stat.S_ISDIR(st.st_mode):
        raise InputError(f"{flag} {text}: is a directory; expected a file name")
    if stat.S_ISSOCK(st.st_mode) or stat.S_ISBLK(st.st_mode):
        raise InputError(f"{flag} {text}: is {_kind(st.st_mode)}; expected a file name")
    if regular_only and not stat.S_ISREG(st.st_mode):
        raise InputError(f"{flag} {text}: not a regular file (a device or FIFO); this output needs a regular file")
    if not os.access(text, os.W_OK):
        raise InputError(f"{flag} {text}: not writable; expected a file you may write")
    if stat.S_ISREG(st.st_mode):  # replaced by a rename: the directory must take a new file
        _probe(flag, text, Path(os.path.realpath(text)).parent)


def check_output_dir(flag, path):
    """Refuse, before the work starts, an output directory that could not be created or written.

    Raises
    ------
    InputError
        One line naming ``flag`` and the path.
    """
    text = os.fspath(path)
    if text == STDOUT or not text:
        raise InputError(f"{flag}{' -' if text else ': empty path'}: expected a directory name")
    _refuse_kernel_trees(flag, text)
    _refuse_link(flag, text, streams=False)
    if not os.path.exists(text):
        _check_creatable(flag, text)
        return
    if not os.path.isdir(text):
        raise InputError(f"{flag} {text}: exists and is not a directory; expected a directory")
    _probe(flag, text, Path(text))


_LINK = "tetherwing never writes through a symbolic link: remove it, or name the file it points to"


def _refuse_link(flag, path, streams):
    """Refuse a symbolic link at ``path`` (``streams``: unless it leads to a character device or a FIFO)."""
    try:
        st = os.lstat(path)
    except OSError:
        return
    if not stat.S_ISLNK(st.st_mode):
        return
    if streams:
        try:
            mode = os.stat(path).st_mode
        except OSError:
            mode = 0
        if stat.S_ISCHR(mode) or stat.S_ISFIFO(mode):
            return
    raise InputError(f"{flag} {path}: is a symbolic link; {_LINK}")


def _kind(mode):
    from .atomic import kind_of
    return kind_of(mode)


def _side_stat(flag, out, path, role):
    """The side file's own ``lstat`` (never its link's target), None where there is none; a link, or a path that
    cannot be examined, is refused."""
    try:
        st = os.lstat(path)
    except FileNotFoundError:
        return None
    except OSError as exc:
        raise InputError(f"{flag} {out}: its {role} {path}: {_strerror(exc)}") from None
    if stat.S_ISLNK(st.st_mode):
        raise InputError(f"{flag} {out}: its {role} {path} is a symbolic link; {_LINK}")
    return st


def check_side_file(flag, out, path, role):
    """Refuse, before the work, a side file of output ``out`` that is anything but a regular file or absent.

    Parameters
    ----------
    flag, out : str
        The option and the output the side file belongs to, for the message.
    path : str or Path
        The side file.
    role : str
        What it is (``"checkpoint"``), for the message.
    """
    st = _side_stat(flag, out, path, role)
    if st is not None and not stat.S_ISREG(st.st_mode):
        raise InputError(f"{flag} {out}: its {role} {path} is {_kind(st.st_mode)}; expected a regular file or no "
                         "file of that name")


def check_side_dir(flag, out, path, role, files=(), contents=None):
    """Refuse, before the work, a side folder of ``out`` that is a link or not a folder, or holds bad files.

    ``files`` are the names tetherwing will write into it (each checked as ``check_side_file``);
    ``contents`` a set of suffixes: every entry already in the folder with one of them is checked too.
    """
    st = _side_stat(flag, out, path, role)
    if st is None:
        return
    if not stat.S_ISDIR(st.st_mode):
        raise InputError(f"{flag} {out}: its {role} {path} is {_kind(st.st_mode)}; expected a folder or no file "
                         "of that name")
    _probe(flag, out, Path(path))
    names = set(files)
    if contents:
        try:
            names.update(n for n in os.listdir(path) if Path(n).suffix in contents)
        except OSError as exc:
            raise InputError(f"{flag} {out}: its {role} {path}: {_strerror(exc)}") from None
    for name in sorted(names):
        check_side_file(flag, out, Path(path) / name, f"{role} file")


def check_outputs(flag, out, files=(), dirs=()):
    """Check an output's side files and folders before the work (the output itself: ``check_output_file``).

    Parameters
    ----------
    flag, out : str
        The option and its output.
    files : sequence of (path, role)
        Side files beside ``out``.
    dirs : sequence of (path, role, names) or (path, role, names, suffixes)
        Side folders, the names tetherwing writes into each, and optionally the suffixes of the
        files already there that it may write or read again (each checked as a side file).

    Raises
    ------
    InputError
        One line: a side file or folder is a link, of the wrong kind, or the same file as another output.
    """
    seen = {os.path.abspath(os.fspath(out)): "the output itself"}
    for path, role in files:
        key = os.path.abspath(os.fspath(path))
        if key in seen:
            raise InputError(f"{flag} {out}: its {role} would be {seen[key]} ({path}); choose another name")
        seen[key] = f"its {role}"
        check_side_file(flag, out, path, role)
    for path, role, names, *suffixes in dirs:
        key = os.path.abspath(os.fspath(path))
        if key in seen:
            raise InputError(f"{flag} {out}: its {role} would be {seen[key]} ({path}); choose another name")
        seen[key] = f"its {role}"
        check_side_dir(flag, out, path, role, names, suffixes[0] if suffixes else None)
