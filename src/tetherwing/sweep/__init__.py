"""Parameter sweeps: grids and samples over any scenario keys, in parallel, resumable."""

from __future__ import annotations

import numbers

from ..scenario import as_scenario
from .rows import RESULT_COLUMNS
from .pools import EXECUTORS
from .runner import run_sweep
from ..errors import SEED_MAX, InputError, require_int_at_least, require_int_in
from .spec import MAX_POINTS, Axis, SweepSpec, check_axes, grid_size, parse_vary
from .store import read_table


def sweep(scenario, vary, *, random=None, lhs=None, seed=0, workers=1, out=None, resume=False, engine=None,
          executor="auto", scheduler=None, chunk=16, progress=False):
    """Run a parameter sweep and return its results as a pandas DataFrame.

    Parameters
    ----------
    scenario : Scenario, str, os.PathLike or mapping
        A Scenario, a preset name, the path of a scenario file or a mapping of sections
        (``tetherwing.as_scenario``).
    vary : dict
        ``{key: (start, stop, n)}`` for a grid, or ``{key: (lo, hi)}`` with ``random`` or ``lhs``.
        Keys as for ``Scenario.with_updates`` (``beta1_deg`` or ``schedule.beta1_deg``).
    random, lhs : int, optional
        Number of uniform or Latin-hypercube samples within the bounds, from ``seed``.
    workers : int
        Local workers: threads of this process or processes (``executor``).
    out : str or Path, optional
        ``.parquet`` or ``.csv`` file, written incrementally; ``resume`` continues it.
    engine : str, optional
        Engine name (default: the scenario's ``solver.engine``).
    executor, scheduler
        ``"auto"`` (threads for the compiled engine, processes for another: ``sweep.pools.local_kind``),
        ``"local"`` (worker processes), ``"threads"`` (threads of this process: no start-up, and the compiled
        engine runs them in parallel), or ``"dask"`` and a scheduler address (or cluster) to run on a Dask
        cluster. The rows are the same on each.

    Returns
    -------
    pandas.DataFrame
        One row per point: ``point``, the varied keys, then ``RESULT_COLUMNS`` (a point that did not
        complete, or is not a valid scenario, is a row with its reason).

    Examples
    --------
    >>> import tetherwing as tw
    >>> frame = tw.sweep("half-cycle", {"beta1_deg": (0.0, 10.0, 3)})
    >>> list(frame["schedule.beta1_deg"]), int(frame["completed"].sum())
    ([0.0, 5.0, 10.0], 3)
    """
    sc = as_scenario(scenario)
    axes = []
    for key, rng in vary.items():
        rng = tuple(rng)
        n = rng[2] if len(rng) > 2 else None
        axes.append(Axis(key, float(rng[0]), float(rng[1]), int(n) if isinstance(n, numbers.Integral) else n))
    spec = make_spec(sc, axes, random=random, lhs=lhs, seed=seed, engine=engine)
    return run_sweep(sc, spec, out=out, resume=resume, workers=workers, executor=executor, scheduler=scheduler,
                     chunk=chunk, progress=progress)


def make_spec(scenario, axes, *, random=None, lhs=None, seed=0, engine=None):
    """Validated SweepSpec: keys resolved on the scenario, grid or sampling consistent."""
    if random is not None and lhs is not None:
        raise InputError("--random and --lhs: choose one")
    n = random if random is not None else lhs
    flag = "--random" if random is not None else "--lhs"
    if n is not None:
        require_int_in(flag, n, 1, MAX_POINTS, f" (a sweep holds at most {MAX_POINTS} points)")
    require_int_in("--seed", seed, 0, SEED_MAX)
    if not axes:
        raise InputError("--vary: give at least one KEY=START:STOP:N")
    axes = check_axes(scenario, axes)
    if n is None:
        missing = [a.key for a in axes if a.n is None]
        if missing:
            raise InputError(f"--vary {missing[0]}: a grid needs N (KEY=START:STOP:N)")
        for a in axes:
            require_int_at_least(f"--vary {a.key}: N", a.n, 1)
        total = grid_size(axes)
        if total > MAX_POINTS:
            raise InputError(f"--vary: the grid has {total} points, more than the limit of {MAX_POINTS} per sweep; "
                             "use fewer points per key, or split the sweep")
        sampling = "grid"
    else:
        for a in axes:
            if not a.lo < a.hi:
                raise InputError(f"--vary {a.key}: LO must be smaller than HI for {flag}, got {a.lo:g}:{a.hi:g}")
        sampling = "random" if random is not None else "lhs"
    return SweepSpec(base=scenario.data, axes=tuple(axes), sampling=sampling, samples=int(n or 0), seed=int(seed),
                     engine=engine)


__all__ = ["EXECUTORS", "MAX_POINTS", "RESULT_COLUMNS", "Axis", "SweepSpec", "make_spec", "parse_vary", "read_table",
           "run_sweep", "sweep"]
