"""Parameter sweeps: grids and samples over any scenario keys, in parallel, resumable."""

from __future__ import annotations

from ..scenario import Scenario, load
from .rows import RESULT_COLUMNS
from .runner import EXECUTORS, run_sweep
from .spec import Axis, SweepSpec, check_axes, parse_vary
from .store import read_table


def sweep(scenario, vary, *, random=None, lhs=None, seed=0, workers=1, out=None, resume=False, engine=None,
          executor="local", scheduler=None, chunk=16, progress=False):
    """Run a parameter sweep and return its results as a pandas DataFrame.

    Parameters
    ----------
    scenario : Scenario or str
        A Scenario, a preset name or a scenario file.
    vary : dict
        ``{key: (start, stop, n)}`` for a grid, or ``{key: (lo, hi)}`` with ``random`` or ``lhs``.
        Keys as for ``Scenario.with_updates`` (``beta1_deg`` or ``schedule.beta1_deg``).
    random, lhs : int, optional
        Number of uniform or Latin-hypercube samples within the bounds, from ``seed``.
    workers : int
        Local worker processes.
    out : str or Path, optional
        ``.parquet`` or ``.csv`` file, written incrementally; ``resume`` continues it.
    engine : str, optional
        Engine name (default: the scenario's ``solver.engine``).
    executor, scheduler
        ``"dask"`` and a scheduler address (or cluster) to run on a Dask cluster.

    Returns
    -------
    pandas.DataFrame
        One row per point: ``point``, the varied keys, then ``RESULT_COLUMNS``.
    """
    sc = scenario if isinstance(scenario, Scenario) else load(scenario)
    axes = []
    for key, rng in vary.items():
        rng = tuple(rng)
        axes.append(Axis(key, float(rng[0]), float(rng[1]), int(rng[2]) if len(rng) > 2 else None))
    spec = make_spec(sc, axes, random=random, lhs=lhs, seed=seed, engine=engine)
    return run_sweep(sc, spec, out=out, resume=resume, workers=workers, executor=executor, scheduler=scheduler,
                     chunk=chunk, progress=progress)


def make_spec(scenario, axes, *, random=None, lhs=None, seed=0, engine=None):
    """Validated SweepSpec: keys resolved on the scenario, grid or sampling consistent."""
    from ..errors import InputError
    if random is not None and lhs is not None:
        raise InputError("--random and --lhs: choose one")
    n = random if random is not None else lhs
    if n is not None and n < 1:
        raise InputError(f"--{'random' if random is not None else 'lhs'}: expected an integer >= 1, got {n}")
    if not axes:
        raise InputError("--vary: give at least one KEY=START:STOP:N")
    axes = check_axes(scenario, axes)
    if n is None:
        missing = [a.key for a in axes if a.n is None]
        if missing:
            raise InputError(f"--vary {missing[0]}: a grid needs N (KEY=START:STOP:N)")
        sampling = "grid"
    else:
        sampling = "random" if random is not None else "lhs"
    return SweepSpec(base=scenario.data, axes=tuple(axes), sampling=sampling, samples=int(n or 0), seed=int(seed),
                     engine=engine)


__all__ = ["EXECUTORS", "RESULT_COLUMNS", "Axis", "SweepSpec", "make_spec", "parse_vary", "read_table",
           "run_sweep", "sweep"]
