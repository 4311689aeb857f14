"""Run a sweep's points in chunks: in this process, on a local pool of processes or threads, or on Dask."""

from __future__ import annotations

import os
from concurrent import futures
from pathlib import Path

from ..errors import InputError, max_workers, require_int_in
from ..io import STDOUT, check_output_file, check_outputs, exclusive, lock_path
from ..progress import progress_bar
from .rows import RESULT_COLUMNS, evaluate_chunk
from .spec import MAX_POINTS, SweepSpec
from .store import FORMATS, Store, _pandas, sidecar
from .pools import check_executor, connected, local_pool, on_compiled


def _chunks(items, size):
    """Lists of up to ``size`` items from the iterator ``items``, drawn as they are needed."""
    batch = []
    for item in items:
        batch.append(item)
        if len(batch) == size:
            yield batch
            batch = []
    if batch:
        yield batch


def _pipeline(submit, wait, batches, take, window):
    """Submit ``batches`` with at most ``window`` of them in flight; ``take`` each result as it comes.

    ``wait`` is ``concurrent.futures.wait`` or Dask's, both ``(futures, return_when) -> (done, not_done)``:
    only a window of tasks exists at a time, so a sweep's size never becomes a pile of futures.
    """
    pending = set()
    try:
        for batch in batches:
            pending.add(submit(batch))
            while len(pending) >= window:
                done, pending = wait(pending, return_when="FIRST_COMPLETED")
                for fut in done:
                    take(fut.result())
        while pending:
            done, pending = wait(pending, return_when="FIRST_COMPLETED")
            for fut in done:
                take(fut.result())
    except BaseException:
        for fut in pending:
            fut.cancel()
        raise


def run_sweep(scenario, spec: SweepSpec, *, out=None, resume=False, workers=1, executor="auto", scheduler=None,
              chunk=16, progress=True):
    """Evaluate every point of ``spec`` on ``scenario``; returns a DataFrame sorted by point.

    With ``out``, finished chunks go to disk as they come (see ``Store``), under a lock that
    refuses a second process writing the same output, and ``resume`` skips the points already
    there. Points are generated as they are submitted. Rows do not depend on ``workers`` or
    ``executor``. The DataFrame's ``attrs["computed"]`` is the number of points computed by this
    call (the rest were on disk).
    """
    check_executor(executor, scheduler)  # with the other options, before the points are counted
    require_int_in("--workers", workers, 1, max_workers(), " (twice the CPUs)")
    require_int_in("--chunk", chunk, 1, MAX_POINTS)
    total = spec.count()
    if total > MAX_POINTS:
        raise InputError(f"sweep: {total} points, more than the limit of {MAX_POINTS} per sweep")
    columns = ["point"] + [a.key for a in spec.axes] + list(RESULT_COLUMNS)
    if out is not None and os.fspath(out) == STDOUT:
        raise InputError("--out -: a sweep's output is resumable and needs a file; leave out --out for CSV on "
                         "standard output")
    if out is not None:
        check_sweep_output("--out", out)
    # the cluster connected before the lock and the store are made: a scheduler out of reach leaves no file
    with connected(executor, scheduler) as pool:
        client = None if pool is None else pool.client
        if out is None:
            return _run(scenario, spec, None, total, columns, workers, executor, client, chunk, progress)
        with exclusive(out):
            store = Store(out, spec.digest(), total, resume)
            return _run(scenario, spec, store, total, columns, workers, executor, client, chunk, progress)


def side_files(out):
    """The files a sweep into ``out`` writes beside it: [(path, role)], and its parts folder [(path, role, names)]."""
    out = Path(out)
    files = [(lock_path(out), "lock file")]
    if out.suffix == ".csv":
        files.append((sidecar(out), "identity sidecar"))
    return files, [(out.with_name(out.name + ".parts"), "parts folder", ["manifest.json"], {".parquet", ".json"})]


def check_sweep_output(flag, out, files=()):
    """Refuse, before any point is computed, a sweep output (or a file beside it) that could not be written.

    ``files``: more side files [(path, role)] of the command that runs the sweep (a figure).
    """
    check_output_file(flag, out, regular_only=True)
    if Path(out).suffix not in FORMATS:
        raise InputError(f"{flag} {out}: the file name must end in .parquet or .csv")
    side, dirs = side_files(out)
    check_outputs(flag, out, side + list(files), dirs)


def _run(scenario, spec, store, total, columns, workers, executor, client, chunk, progress):
    done = store.done() if store else set()
    todo = ((i, p) for i, p in enumerate(spec.points()) if i not in done)
    bar = progress_bar(total=total, desc="sweep", unit="point", enabled=progress, initial=len(done))
    rows = []
    computed = 0

    def take(new_rows):
        nonlocal computed
        if store:
            store.write_part(new_rows)
        else:
            rows.extend(new_rows)
        computed += len(new_rows)
        bar.update(len(new_rows))

    args = (*scenario.for_worker(), spec.engine)
    batches = _chunks(todo, chunk)
    with bar:
        if client is not None:
            _run_dask(batches, args, client, take)
        elif workers == 1:
            for batch in batches:
                take(evaluate_chunk(*args, batch))
        else:
            with local_pool(executor, workers, on_compiled(spec.engine, scenario)) as pool:
                _pipeline(lambda batch: pool.submit(evaluate_chunk, *args, batch), futures.wait, batches, take,
                          2 * workers)
    if store:
        frame = store.finalize(columns)
    else:
        frame = _pandas().DataFrame(rows, columns=columns).sort_values("point").reset_index(drop=True)
    frame.attrs["computed"] = computed
    return frame


def _run_dask(batches, args, client, take):
    from distributed import wait
    threads = max(1, sum(client.nthreads().values()))
    _pipeline(lambda batch: client.submit(evaluate_chunk, *args, batch, pure=False), wait, batches, take, 4 * threads)
