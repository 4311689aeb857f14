"""The pools of the callers that run many independent tasks (an optimiser's evaluations, a power curve's speeds,
optimal-control starts): a local worker pool or a Dask cluster behind one small interface (``map``, ``shutdown``)."""

from __future__ import annotations

import contextlib

from .runner import check_executor, dask_client
from .workers import worker_pool


class DaskPool:
    """A worker pool on a Dask cluster, used as a local one is (``map``, ``shutdown``): ``scheduler`` an address
    or a cluster object (``sweep.runner.dask_client``); ``workers`` its threads."""

    def __init__(self, scheduler):
        self.client = dask_client(scheduler)
        try:
            self.workers = max(1, sum(self.client.nthreads().values()))
        except BaseException:
            self.client.close()
            raise

    def map(self, fn, *iterables):
        return self.client.gather(self.client.map(fn, *iterables, pure=False))

    def shutdown(self):
        self.client.close()


def executor_pool(executor, scheduler, workers):
    """The pool of a many-task caller (its caller shuts it down): a ``DaskPool`` for ``executor="dask"``, a local
    ``worker_pool`` for more than one worker, else None (this process); ``sweep.runner.check_executor`` first."""
    if executor == "dask":
        return DaskPool(scheduler)
    return worker_pool(workers) if workers > 1 else None


@contextlib.contextmanager
def connected(executor, scheduler):
    """A ``DaskPool`` for ``executor="dask"``, connected on entry, so that a command connects before it makes any
    folder, lock or file (a scheduler out of reach leaves none); None for a local executor; closed on exit. A wrong
    combination (``check_executor``) is refused first."""
    check_executor(executor, scheduler)
    pool = DaskPool(scheduler) if executor == "dask" else None
    try:
        yield pool
    finally:
        if pool is not None:
            pool.shutdown()
