"""Run a sweep's points in chunks: in this process, on a local process pool, or on Dask."""

from __future__ import annotations

import math
import sys
import time
from concurrent.futures import as_completed

from ..errors import InputError, require_int_at_least
from .rows import RESULT_COLUMNS, evaluate_chunk
from .spec import SweepSpec
from .store import Store, _pandas
from .workers import worker_pool

EXECUTORS = ("local", "dask")


class Progress:
    """Points done, rate and time left, on stderr (at most twice a second)."""

    def __init__(self, total, done, enabled=True, stream=sys.stderr):
        self.total, self.done, self.start_done = total, done, done
        self.enabled = enabled
        self.stream = stream
        self.t0 = self.last = time.monotonic()
        self.tty = getattr(stream, "isatty", lambda: False)()

    def update(self, n, final=False):
        self.done += n
        now = time.monotonic()
        if not self.enabled or (not final and now - self.last < (0.5 if self.tty else 5.0)):
            return
        self.last = now
        rate = (self.done - self.start_done) / max(now - self.t0, 1e-9)
        left = (self.total - self.done) / rate if rate > 0 else math.inf
        eta = "-" if not math.isfinite(left) else f"{left:.0f} s"
        line = (f"sweep: {self.done}/{self.total} points ({100.0 * self.done / max(self.total, 1):.1f} %), "
                f"{rate:.1f} points/s, {eta} left")
        if self.tty:
            self.stream.write("\r" + line + ("\n" if final else ""))
        else:
            self.stream.write(line + "\n")
        self.stream.flush()


def _chunks(items, size):
    for i in range(0, len(items), size):
        yield items[i:i + size]


def run_sweep(scenario, spec: SweepSpec, *, out=None, resume=False, workers=1, executor="local", scheduler=None,
              chunk=16, progress=True):
    """Evaluate every point of ``spec`` on ``scenario``; returns a DataFrame sorted by point.

    With ``out``, finished chunks go to disk as they come (see ``Store``) and ``resume``
    skips the points already there. Rows do not depend on ``workers`` or ``executor``.
    """
    if executor not in EXECUTORS:
        raise InputError(f"--executor: expected one of {', '.join(EXECUTORS)}, got {executor!r}")
    require_int_at_least("--workers", workers, 1)
    require_int_at_least("--chunk", chunk, 1)
    points = list(enumerate(spec.points()))
    columns = ["point"] + [a.key for a in spec.axes] + list(RESULT_COLUMNS)
    store = Store(out, spec.digest(), len(points), resume) if out else None
    done = store.done() if store else set()
    todo = [p for p in points if p[0] not in done]
    bar = Progress(len(points), len(points) - len(todo), progress)
    rows = []

    def take(new_rows):
        if store:
            store.write_part(new_rows)
        else:
            rows.extend(new_rows)
        bar.update(len(new_rows))

    args = (scenario.data, str(scenario.base_dir) if scenario.base_dir else None, spec.engine)
    batches = list(_chunks(todo, chunk))
    if executor == "dask":
        _run_dask(batches, args, scheduler, take)
    elif workers == 1:
        for batch in batches:
            take(evaluate_chunk(*args, batch))
    else:
        with worker_pool(workers) as pool:
            futures = [pool.submit(evaluate_chunk, *args, batch) for batch in batches]
            try:
                for fut in as_completed(futures):
                    take(fut.result())
            except BaseException:
                for fut in futures:
                    fut.cancel()
                raise
    bar.update(0, final=True)
    if store:
        return store.finalize(columns)
    frame = _pandas().DataFrame(rows, columns=columns)
    return frame.sort_values("point").reset_index(drop=True)


def _run_dask(batches, args, scheduler, take):
    try:
        from distributed import Client, as_completed as dask_completed
    except ImportError:
        raise InputError("--executor dask needs the distributed extra: pip install 'tetherwing[distributed]'") \
            from None
    if not scheduler:
        raise InputError("--executor dask needs --scheduler ADDRESS (e.g. tcp://127.0.0.1:8786)")
    address = getattr(scheduler, "scheduler_address", scheduler)  # an address, or a cluster object
    try:
        client = Client(address, timeout=30)
    except OSError as exc:
        raise InputError(f"--scheduler {scheduler}: cannot connect: {exc}") from None
    try:
        futures = [client.submit(evaluate_chunk, *args, batch, pure=False) for batch in batches]
        for fut in dask_completed(futures):
            take(fut.result())
    finally:
        client.close()
