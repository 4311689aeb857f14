"""Where many independent tasks run (a sweep's points, an optimiser's evaluations, a power curve's speeds,
optimal-control starts): this process, local worker processes (``local``), threads of this process (``threads``; not
for the optimal-control starts, ``check_executor(..., threads=False)``), the faster of the two for the work
(``auto``, the default: ``local_kind``) or a Dask cluster. The executor options are checked here
(``check_executor``), a cluster is connected here (``dask_client``, ``connected``), and the pools have one small
interface (``map``, ``shutdown``; a local pool's ``submit`` too).

Threads run in parallel because the compiled engine releases the GIL while it integrates
(``physics.jit.released``): they need no process start, import or cache load, and a script needs no
``if __name__ == "__main__":`` guard for them. The scipy engine and the Python around each run hold the GIL,
so there threads add little; every result is the same on any executor."""

from __future__ import annotations

import contextlib
from concurrent.futures import ThreadPoolExecutor

from ..errors import InputError, shown
from .workers import worker_pool

EXECUTORS = ("auto", "local", "threads", "dask")


def local_kind(executor, compiled):
    """The local pool ``executor`` stands for: ``"threads"`` or ``"local"`` (processes). ``auto`` is threads where the
    tasks run on the compiled engine (``compiled``: no start-up, and the runs go side by side while the engine holds
    no GIL; ``tetherwing bench`` times a sweep on both), and processes otherwise (the scipy engine or an engine of
    one's own, which hold the GIL, and the optimal-control starts)."""
    if executor == "auto":
        return "threads" if compiled else "local"
    return executor


def on_compiled(engine, scenario=None):
    """Whether runs on ``engine`` (a registry name, an Engine class or instance; None: ``scenario``'s
    ``solver.engine``, or without one the default) are the compiled engine's, which releases the GIL
    (``local_kind``). A subclass of it is an engine of one's own (its ``run`` may hold the GIL), and an unknown name
    is not: its error is the run's to raise."""
    from ..engines import CompiledEngine, get_engine
    if engine is None and scenario is not None:
        engine = scenario.data["solver"]["engine"]
    try:
        return type(get_engine(engine)) is CompiledEngine
    except InputError:
        return False


def check_executor(executor, scheduler, threads=True):
    """Refuse, before any work, an executor that is not one of ``EXECUTORS`` (without ``threads``: not
    ``"threads"``, for the optimal-control starts), a scheduler without Dask, and Dask without a scheduler or
    without its extra installed."""
    if executor not in EXECUTORS:
        raise InputError(f"--executor: expected one of {', '.join(EXECUTORS)}, got {shown(executor, EXECUTORS)}")
    if executor == "threads" and not threads:
        raise InputError("--executor threads: the optimal-control starts run on local processes (--workers, "
                         "--executor local) or on Dask; CasADi's solvers are not run side by side in one process")
    if scheduler is not None and executor != "dask":
        raise InputError("--scheduler: a scheduler is for --executor dask; add it, or leave out --scheduler")
    if executor != "dask":
        return
    try:
        import distributed  # noqa: F401
    except ImportError:
        raise InputError("--executor dask needs the distributed extra: pip install 'tetherwing[distributed]'") \
            from None
    if not scheduler:
        raise InputError("--executor dask needs --scheduler ADDRESS (e.g. tcp://127.0.0.1:8786)")


def dask_client(scheduler):
    """A ``distributed.Client`` of ``scheduler`` (an address, or a cluster object); a one-line InputError where
    it cannot connect (``check_executor`` first)."""
    from distributed import Client
    address = getattr(scheduler, "scheduler_address", scheduler)
    try:
        return Client(address, timeout=30)
    except (OSError, ValueError, TypeError) as exc:
        raise InputError(f"--scheduler {shown(address)}: cannot connect: {type(exc).__name__}") from None


class DaskPool:
    """A worker pool on a Dask cluster, used as a local one is (``map``, ``shutdown``): ``scheduler`` an address,
    a cluster object, or a client already connected (kept open at ``shutdown``: its owner closes it); ``workers``
    the cluster's threads."""

    def __init__(self, scheduler):
        from distributed import Client

        self.owned = not isinstance(scheduler, Client)
        self.client = dask_client(scheduler) if self.owned else scheduler
        try:
            self.workers = max(1, sum(self.client.nthreads().values()))
        except BaseException:
            self.shutdown()
            raise

    def map(self, fn, *iterables):
        """``fn`` over ``iterables`` on the cluster, every task submitted at once; an iterator of the results in
        order, each as soon as it and those before it are done (as a local pool's ``map``: a caller that reports each
        result reports it then, not after the last); a task's error is raised where its result is reached."""
        futures = self.client.map(fn, *iterables, pure=False)
        return _in_order(futures)

    def shutdown(self):
        if self.owned:
            self.client.close()


def _in_order(futures):
    try:
        for future in futures:
            yield future.result()
    finally:
        for future in futures:  # a caller that stops early (an error) leaves no task running for nothing
            future.cancel()


class ThreadPool(ThreadPoolExecutor):
    """``workers`` threads of this process, used as a process pool is (``map``, ``submit``, ``shutdown``)."""

    def __init__(self, workers):
        super().__init__(max_workers=workers, thread_name_prefix="tetherwing")
        self.workers = workers

    def shutdown(self, wait=True, *, cancel_futures=True):
        # tasks not yet started are dropped, as a process pool's are when its caller stops early
        super().shutdown(wait=wait, cancel_futures=cancel_futures)


def local_pool(executor, workers, compiled=False):
    """A local pool of ``workers`` (more than one): threads of this process where ``executor`` stands for them
    (``local_kind``; ``compiled``: the tasks run on the compiled engine), else worker processes (``worker_pool``)."""
    return ThreadPool(workers) if local_kind(executor, compiled) == "threads" else worker_pool(workers)


def executor_pool(executor, scheduler, workers, compiled=False):
    """The pool of a many-task caller (its caller shuts it down): a ``DaskPool`` for ``executor="dask"``, a local
    pool (``local_pool``: processes, or threads where ``executor`` stands for them) for more than one worker, else
    None (this process); ``check_executor`` first."""
    if executor == "dask":
        return DaskPool(scheduler)
    return local_pool(executor, workers, compiled) if workers > 1 else None


@contextlib.contextmanager
def pool_for(executor, scheduler, workers, pool=None, wanted=True, compiled=False):
    """``pool`` where the caller gives one (left open); else, where ``wanted``, this call's own ``executor_pool``
    (None for one local worker; ``compiled`` as for ``local_pool``), shut down on exit; else None."""
    own = executor_pool(executor, scheduler, workers, compiled) if pool is None and wanted else None
    try:
        yield pool if pool is not None else own
    finally:
        if own is not None:
            own.shutdown()


@contextlib.contextmanager
def connected(executor, scheduler):
    """A ``DaskPool`` for ``executor="dask"``, connected on entry, so that a command connects before it makes any
    folder, lock or file (a scheduler out of reach leaves none); None for a local executor; closed on exit. A wrong
    combination (``check_executor``) is refused first."""
    check_executor(executor, scheduler)
    with pool_for(executor, scheduler, 1, wanted=executor == "dask") as pool:
        yield pool
