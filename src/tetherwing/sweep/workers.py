"""Local worker pools whose processes end when the process that started them dies.

A pool's workers are orphaned if their parent is killed (SIGKILL, out-of-memory): they hold both
ends of their task pipe, so they never see it close and would live on, each holding a few hundred
MB. A daemon thread in every worker watches the parent's pid and ends the worker when it changes.
"""

from __future__ import annotations

import os
import threading
import time
from concurrent.futures import ProcessPoolExecutor
from multiprocessing import get_context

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


def worker_pool(workers, initializer=None, initargs=()):
    """A spawn-context process pool of ``workers`` processes that do not outlive this process."""
    return ProcessPoolExecutor(max_workers=workers, mp_context=get_context("spawn"), initializer=_start,
                               initargs=(os.getpid(), initializer, tuple(initargs)))
