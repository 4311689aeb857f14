"""Local worker pools whose processes end when the process that started them dies.

A pool's workers are orphaned if their parent is killed (SIGKILL, out-of-memory): they hold both
ends of their task pipe, so they never see it close and would live on, each holding a few hundred
MB. A daemon thread in every worker watches the parent's pid and ends the worker when it changes.

The workers are spawned, and a spawned process re-runs the main script (as ``__mp_main__``) before
it works. A script that asks for workers at its top level without an ``if __name__ == "__main__":``
guard would have every worker ask again and end in a BrokenProcessPool; ``worker_pool`` refuses that
at once with a ``MainGuardError`` that says what to add (``check_main_guard``).
"""

from __future__ import annotations

import ast
import linecache
import multiprocessing
import os
import sys
import threading
import time
from concurrent.futures import ProcessPoolExecutor
from multiprocessing import get_context

from ..errors import MainGuardError

POLL_S = 0.5  # how often a worker checks that its parent is alive [s]


def _watch(parent_pid):
    while True:
        time.sleep(POLL_S)
        if os.getppid() != parent_pid:
            os._exit(1)  # no clean-up to do: results reach the parent only through the pipe


def _start(parent_pid, initializer, initargs):
    threading.Thread(target=_watch, args=(parent_pid,), daemon=True, name="parent-watch").start()
    if initializer is not None:
        initializer(*initargs)


def main_rerun_by_spawn():
    """The script (path or module name) that a spawned process re-runs before it works, or None.

    Mirrors ``multiprocessing.spawn``: the main module is re-run from its module name (``python -m
    mod``) or its file, except a package's ``__main__``, an IPython shell and a main module
    without a file (``python -c``, standard input, the interactive prompt, a notebook kernel).
    """
    main = sys.modules.get("__main__")
    if main is None:
        return None
    name = getattr(getattr(main, "__spec__", None), "name", None)
    if name is not None:
        return None if name == "__main__" or name.endswith(".__main__") else (getattr(main, "__file__", None) or name)
    path = getattr(main, "__file__", None)
    if path is None or os.path.splitext(os.path.basename(path))[0] == "ipython":
        return None
    return path


def _is_guard_test(test):
    """Whether an ``if`` test reads ``__name__``, which a spawned process re-running the script sees as
    ``__mp_main__``. (``multiprocessing.parent_process()`` and ``current_process()`` do not tell: a worker
    re-runs the script before they are set.)"""
    return any(isinstance(node, ast.Name) and node.id == "__name__" for node in ast.walk(test))


def _unguarded_top_level_line():
    """Line of the running top-level statement of ``__main__`` when no guard encloses it, else None.

    None also where that cannot be told: ``__main__`` is not running its top level (the call comes
    from a thread, an atexit handler, a prompt), or its source is not to be had.
    """
    main = sys.modules.get("__main__")
    frame = sys._getframe(1)
    while frame is not None and not (frame.f_code.co_name == "<module>" and frame.f_globals is vars(main)):
        frame = frame.f_back
    if frame is None:
        return None
    line = frame.f_lineno
    try:
        tree = ast.parse("".join(linecache.getlines(frame.f_code.co_filename, frame.f_globals)))
    except (SyntaxError, ValueError):
        return None
    statement = next((s for s in tree.body if s.lineno <= line <= (s.end_lineno or s.lineno)), None)
    if statement is None:
        return None
    for node in ast.walk(statement):
        if (isinstance(node, (ast.If, ast.IfExp)) and node.lineno <= line <= (node.end_lineno or node.lineno)
                and _is_guard_test(node.test)):
            return None
    return line


def check_main_guard(workers):
    """Raise MainGuardError where ``workers`` spawned processes would re-run the call that starts them.

    In the main process: the call comes from a top-level statement of a script that a spawned
    process re-runs, and no ``if __name__ ...`` test encloses it. In a spawned process that is
    re-running the main script (it reached a pool while multiprocessing prepares it): always.
    """
    if getattr(multiprocessing.current_process(), "_inheriting", False):
        # a worker preparing itself: the script it re-runs is __mp_main__ until it is done
        script = getattr(sys.modules.get("__mp_main__"), "__file__", None) or "the main script"
        where = "reached again by a worker process that re-runs it"
    else:
        script = main_rerun_by_spawn()
        if script is None:
            return
        line = _unguarded_top_level_line()
        if line is None:
            return
        where = f"line {line}"
    raise MainGuardError(
        f"workers={workers} at the top level of {script} ({where}): every worker process re-runs the script when it "
        f"starts and would start workers of its own; put the call under if __name__ == \"__main__\": (or use "
        f"workers=1)")


def worker_pool(workers, initializer=None, initargs=()):
    """A spawn-context process pool of ``workers`` processes that do not outlive this process.

    Raises MainGuardError, before any process starts, where the call comes from the unguarded top
    level of a script (``check_main_guard``).
    """
    check_main_guard(workers)
    return ProcessPoolExecutor(max_workers=workers, mp_context=get_context("spawn"), initializer=_start,
                               initargs=(os.getpid(), initializer, tuple(initargs)))
