"""Sweep results on disk: written incrementally and atomically, resumable after any kill.

Each finished chunk of points is written as its own Parquet part file (temporary file,
fsync, rename) in ``OUT.parts/``; a manifest records the sweep's digest. The output file
(Parquet or CSV by extension) is written, atomically too, from the parts when the sweep
ends. A sweep killed at any moment, SIGKILL included, leaves only whole part files: on
``--resume`` their points are skipped, and the merge keeps each point once.
"""

from __future__ import annotations

import io
import json
import shutil
from pathlib import Path

from ..errors import InputError
from ..io import atomic_write_bytes, atomic_write_text

FORMATS = (".parquet", ".csv")


def _pandas():
    import pandas  # on first use: importing pandas costs 0.4 s, which a plain run does not need

    return pandas


def read_table(path):
    pd = _pandas()
    path = Path(path)
    if path.suffix == ".csv":
        return pd.read_csv(path, keep_default_na=False, na_values=["", "nan", "NaN"])
    return pd.read_parquet(path)


def write_table(frame, path):
    path = Path(path)
    if path.suffix == ".csv":
        atomic_write_text(path, frame.to_csv(index=False))
    else:
        buf = io.BytesIO()
        frame.to_parquet(buf, index=False)
        atomic_write_bytes(path, buf.getvalue())


class Store:
    """Parts directory next to ``out`` plus the final table."""

    def __init__(self, out, digest, total, resume):
        self.out = Path(out)
        if self.out.suffix not in FORMATS:
            raise InputError(f"--out {out}: the file name must end in .parquet or .csv")
        self.parts = self.out.with_name(self.out.name + ".parts")
        manifest = self.parts / "manifest.json"
        if self.parts.exists():
            if not resume:
                raise InputError(f"--out {out}: an unfinished sweep is in {self.parts}; add --resume to continue it, "
                                 "or delete that folder")
            known = json.loads(manifest.read_text()) if manifest.exists() else {}
            if known.get("digest") != digest:
                raise InputError(f"--resume: {self.parts} belongs to a different sweep (other scenario, keys or "
                                 "samples); delete it or use another --out")
        else:
            if self.out.exists() and not resume:
                raise InputError(f"--out {out}: the file exists; add --resume to keep its points, or delete it")
            self.parts.mkdir(parents=True)
            atomic_write_text(manifest, json.dumps({"digest": digest, "points": total}))
        self._n = len(list(self.parts.glob("part-*.parquet")))

    def _frames(self):
        frames = [_pandas().read_parquet(p) for p in sorted(self.parts.glob("part-*.parquet"))]
        if self.out.exists():
            frames.append(read_table(self.out))
        return frames

    def done(self):
        """Point indices already on disk."""
        out = set()
        for f in self._frames():
            out.update(int(i) for i in f["point"])
        return out

    def write_part(self, rows):
        buf = io.BytesIO()
        _pandas().DataFrame(rows).to_parquet(buf, index=False)
        while (self.parts / f"part-{self._n:06d}.parquet").exists():
            self._n += 1
        atomic_write_bytes(self.parts / f"part-{self._n:06d}.parquet", buf.getvalue())
        self._n += 1

    def finalize(self, columns):
        pd = _pandas()
        frames = self._frames()
        frame = pd.concat(frames, ignore_index=True) if frames else pd.DataFrame(columns=columns)
        frame = frame.drop_duplicates("point", keep="first").sort_values("point").reset_index(drop=True)
        frame = frame[[c for c in columns if c in frame.columns]]
        write_table(frame, self.out)
        shutil.rmtree(self.parts, ignore_errors=True)
        return frame
