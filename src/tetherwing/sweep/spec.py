"""What a sweep varies: grids, random and Latin-hypercube samples over scenario keys."""

from __future__ import annotations

import hashlib
import json
import math
from dataclasses import dataclass
from typing import Dict, Iterator, Optional, Sequence, Tuple

import numpy as np

from ..errors import InputError, named


@dataclass(frozen=True)
class Axis:
    """One varied key: ``lo``..``hi`` in ``n`` points (grid), or bounds for sampling (n = None)."""

    key: str
    lo: float
    hi: float
    n: Optional[int] = None

    def values(self):
        return np.linspace(self.lo, self.hi, self.n)


def parse_vary(text, need_count=True):
    """``KEY=START:STOP:N`` (grid) or ``KEY=LO:HI`` (bounds for --random/--lhs) -> Axis.

    Messages name the key where the schema defines it, and never quote the rest of the text.
    """
    key, sep, rng = text.partition("=")
    key = key.strip()
    flag = vary_flag(key)
    if not sep or not key:
        raise InputError(f"{flag}: expected KEY=START:STOP:N, e.g. --vary beta1_deg=50:80:31")
    parts = rng.split(":")
    if len(parts) not in (2, 3):
        raise InputError(f"{flag}: expected KEY=START:STOP:N (grid) or KEY=LO:HI (with --random/--lhs)")
    try:
        lo, hi = float(parts[0]), float(parts[1])
    except ValueError:
        raise InputError(f"{flag}: START and STOP must be numbers") from None
    if not (np.isfinite(lo) and np.isfinite(hi)):
        raise InputError(f"{flag}: START and STOP must be finite")
    n = None
    if len(parts) == 3:
        try:
            n = int(parts[2])
        except ValueError:
            raise InputError(f"{flag}: N must be an integer >= 1") from None
        if n < 1:
            raise InputError(f"{flag}: N must be an integer >= 1, got {n}")
        if n > 1 and lo == hi:
            raise InputError(f"{flag}: START equals STOP with N = {n} > 1")
    elif need_count:
        raise InputError(f"{flag}: a grid needs N (KEY=START:STOP:N); LO:HI bounds need --random or --lhs")
    return Axis(key, lo, hi, n)


def vary_flag(key):
    """``--vary KEY`` as messages show it: the key where the schema defines it, else its length only."""
    from ..scenario.schema import schema_names
    return f"--vary {named(key, schema_names())}"


def check_axes(scenario, axes: Sequence[Axis]):
    """Resolve every key on ``scenario`` (numeric keys only); returns axes with full key names."""
    out = []
    seen = set()
    for ax in axes:
        try:
            full = scenario.resolve_key(ax.key)
        except InputError as exc:
            raise InputError(f"--vary: {exc}") from None
        f = scenario.field(full)
        if f.type not in ("float", "int"):
            raise InputError(f"--vary {ax.key}: {full} is {f.type}, not a number; only numeric keys can be varied")
        if full in seen:
            raise InputError(f"--vary {ax.key}: {full} is varied twice")
        seen.add(full)
        out.append(Axis(full, ax.lo, ax.hi, ax.n))
    return out


MAX_POINTS = 1_000_000  # a sweep's rows are merged in memory at the end: about 2 kB each
BLOCK = 4096            # points drawn per block of random samples


def grid_size(axes: Sequence[Axis]) -> int:
    """Number of grid points (an exact integer, however large the product)."""
    return math.prod(a.n for a in axes)


def grid_points(axes: Sequence[Axis]) -> Iterator[Dict[str, float]]:
    """Cartesian product, the last axis varying fastest, point by point.

    Each point is found from its index (a mixed-radix count over the axes), so nothing the size
    of the grid is ever held; the values are those of ``numpy.linspace`` on each axis.
    """
    values = [a.values() for a in axes]
    sizes = [a.n for a in axes]
    for index in range(grid_size(axes)):
        point, rest = {}, index
        for a, v, n in zip(reversed(axes), reversed(values), reversed(sizes)):
            rest, k = divmod(rest, n)
            point[a.key] = float(v[k])
        yield {a.key: point[a.key] for a in axes}


def random_points(axes: Sequence[Axis], n, seed, latin=False) -> Iterator[Dict[str, float]]:
    """``n`` uniform (or Latin-hypercube) samples within the axes' bounds, reproducible from ``seed``.

    Uniform samples are drawn in blocks (the generator's stream is the same as for one draw of
    all of them); a Latin hypercube needs every sample's rank, so it is drawn whole.
    """
    rng = np.random.default_rng(seed)
    d = len(axes)
    lo = np.array([a.lo for a in axes])
    hi = np.array([a.hi for a in axes])
    if latin:
        blocks = [(np.argsort(rng.random((d, n)), axis=1).T + rng.random((n, d))) / n]
    else:
        blocks = (rng.random((min(BLOCK, n - i), d)) for i in range(0, n, BLOCK))
    for u in blocks:
        x = lo + u * (hi - lo)
        for row in x:
            yield {a.key: float(row[j]) for j, a in enumerate(axes)}


@dataclass(frozen=True)
class SweepSpec:
    """Everything that defines a sweep's points; its digest guards --resume."""

    base: dict
    axes: Tuple[Axis, ...]
    sampling: str = "grid"      # grid | random | lhs
    samples: int = 0
    seed: int = 0
    engine: Optional[str] = None

    def count(self):
        """Number of points."""
        return grid_size(self.axes) if self.sampling == "grid" else self.samples

    def points(self):
        """The points, one ``{key: value}`` at a time, in index order."""
        if self.sampling == "grid":
            return grid_points(self.axes)
        return random_points(self.axes, self.samples, self.seed, latin=self.sampling == "lhs")

    def digest(self):
        text = json.dumps({"base": self.base, "axes": [a.__dict__ for a in self.axes], "sampling": self.sampling,
                           "samples": self.samples, "seed": self.seed, "engine": self.engine},
                          sort_keys=True, default=str)
        return hashlib.sha256(text.encode()).hexdigest()[:16]
