"""Progress bars for long commands (sweeps, optimisations, and whatever loops over many runs next).

tqdm's ``auto`` flavour: a widget in a Jupyter notebook, a text bar on standard error elsewhere (redrawn at
most twice a second on a terminal, every 5 s into a file or pipe, and once more when it closes). Disabled,
it prints nothing at all, which is what ``--quiet`` and ``progress=False`` ask for.

Usage::

    from tetherwing.progress import progress_bar, track

    with progress_bar(total=len(points), desc="power curve", unit="point", enabled=progress) as bar:
        for p in points:
            ...
            bar.update(1)

    for p in track(points, desc="power curve", enabled=progress):
        ...
"""

from __future__ import annotations

import sys


def _interval(stream):
    return 0.5 if getattr(stream, "isatty", lambda: False)() else 5.0


def progress_bar(total=None, desc="", unit="it", enabled=True, initial=0, stream=None):
    """A tqdm bar (``tqdm.auto``) counting ``unit`` up to ``total``, on ``stream`` (standard error by default).

    Parameters
    ----------
    total : int, optional
        The count at the end; None where it is not known.
    desc : str
        What is counted, shown before the bar (``"sweep"``).
    unit : str
        The thing counted (``"point"``, ``"evaluation"``).
    enabled : bool
        False gives a bar that prints nothing.
    initial : int
        Already done before this bar started (a resumed sweep's points on disk).
    """
    from tqdm.auto import tqdm

    stream = sys.stderr if stream is None else stream
    return tqdm(total=total, desc=desc, unit=unit, initial=initial, disable=not enabled, file=stream,
                mininterval=_interval(stream), dynamic_ncols=True, leave=True)


def track(iterable, total=None, desc="", unit="it", enabled=True, stream=None):
    """Iterate over ``iterable`` with a progress bar (``total`` defaults to its length where it has one)."""
    if total is None:
        try:
            total = len(iterable)
        except TypeError:
            total = None
    with progress_bar(total=total, desc=desc, unit=unit, enabled=enabled, stream=stream) as bar:
        for item in iterable:
            yield item
            bar.update(1)
