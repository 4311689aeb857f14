"""Sweep results on disk: written incrementally and atomically, resumable after any kill.

Each finished chunk of points is written as its own Parquet part file (temporary file,
fsync, rename) in ``OUT.parts/``; a manifest records the sweep's digest. The output file
(Parquet or CSV by extension) is written, atomically too, from the parts when the sweep
ends, and carries the digest itself (Parquet: schema metadata; CSV: the sidecar
``OUT.sweep.json``, so that the CSV stays a plain table for every reader). The list-valued columns
(``rows.LIST_COLUMNS``) are Arrow lists of float64 in Parquet and JSON arrays in CSV; read back, they are
Python lists of floats either way. ``--resume`` into
an output of another sweep, or into one whose identity is unknown, is refused. A sweep killed
at any moment, SIGKILL included, leaves only whole part files: on ``--resume`` their points
are skipped, and the merge keeps each point once.
"""

from __future__ import annotations

import io
import json
import math
import os
import shutil
from pathlib import Path

from ..errors import InputError
from ..io import MAX_TABLE_BYTES, atomic_write_bytes, atomic_write_text, make_dir, read_user_bytes
from .rows import COLUMN_TYPES, LIST_COLUMNS

FORMATS = (".parquet", ".csv")
IDENTITY_KEY = b"tetherwing.sweep"  # Parquet schema metadata: {"digest": ..., "points": ...}


def _pandas():
    import pandas  # on first use: importing pandas costs 0.4 s, which a plain run does not need

    return pandas


def sidecar(path):
    """The identity file of a CSV sweep output."""
    path = Path(path)
    return path.with_name(path.name + ".sweep.json")


def read_table(path, what=None, nofollow=False):
    """A sweep table (``.csv``, else Parquet) as a DataFrame, read with a size limit.

    The result columns come back with the types they were written with (``rows.COLUMN_TYPES``):
    text columns as text (an empty cell of a CSV file is the empty text, not NaN), counts as
    integers, flags as booleans, lists as lists of floats; a column that does not hold its type is
    refused. ``nofollow`` refuses a symbolic link (for the part files tetherwing wrote itself).

    Raises
    ------
    InputError
        One line naming the file when it cannot be read as that kind of table (never quoting it).
    """
    pd = _pandas()
    path = Path(path)
    what = what or str(path)
    data = read_user_bytes(path, what, MAX_TABLE_BYTES, nofollow=nofollow)
    if not data:
        raise InputError(f"{what}: the file is empty; expected a sweep table")
    kind = "CSV" if path.suffix == ".csv" else "Parquet"
    try:
        if path.suffix == ".csv":
            text_columns = [c for c, t in COLUMN_TYPES.items() if t == "str"]
            frame = pd.read_csv(io.BytesIO(data), keep_default_na=False, na_values=["", "nan", "NaN"],
                                dtype={c: str for c in text_columns})
            for col in _lists(frame):
                frame[col] = [[math.nan if v is None else float(v) for v in json.loads(cell)] for cell in frame[col]]
        else:
            frame = pd.read_parquet(io.BytesIO(data))
            for col in _lists(frame):
                frame[col] = [[float(v) for v in cell] for cell in frame[col]]
    except Exception:  # pandas and pyarrow raise many kinds for malformed bytes; none may quote them
        raise InputError(f"{what}: not a readable {kind} table; expected a sweep written by tetherwing sweep") \
            from None
    return _typed(frame, what)


def _typed(frame, what):
    """``frame`` with every known result column in its type (see ``read_table``)."""
    pd = _pandas()
    for col, kind in COLUMN_TYPES.items():
        if col not in frame.columns or kind == "list":
            continue
        values = frame[col]
        try:
            if kind == "str":
                frame[col] = values.where(values.notna(), "").astype(str)
            elif kind == "bool":
                if values.dtype != bool:
                    text = values.astype(str).str.lower()
                    if not text.isin(["true", "false", "1", "0", "1.0", "0.0"]).all():
                        raise ValueError
                    frame[col] = text.isin(["true", "1", "1.0"])
            elif kind == "int":
                numbers = pd.to_numeric(values, errors="raise").astype(float)
                if not (numbers.notna() & (numbers == numbers.round())).all():
                    raise ValueError
                frame[col] = numbers.astype("int64")
            else:
                frame[col] = pd.to_numeric(values, errors="raise").astype(float)
        except (ValueError, TypeError, OverflowError):
            raise InputError(f"{what}: column {col} does not hold {_TYPE_WORDS[kind]}; expected a sweep written by "
                             "tetherwing sweep") from None
    return frame


_TYPE_WORDS = {"str": "text", "bool": "true/false values", "int": "integers", "float": "numbers"}


def _lists(frame):
    return [c for c in LIST_COLUMNS if c in frame.columns]


def csv_text(frame):
    """The sweep as CSV text: list columns as JSON arrays (null for NaN), so that any reader can parse them."""
    out = frame.copy()
    for col in _lists(out):
        out[col] = [json.dumps([None if isinstance(v, float) and math.isnan(v) else float(v) for v in cell])
                    for cell in out[col]]
    return out.to_csv(index=False)


def arrow_table(frame):
    """The sweep as an Arrow table: list columns typed list<float64> (an all-empty part would be list<null>)."""
    import pyarrow as pa

    table = pa.Table.from_pandas(frame, preserve_index=False)
    for col in _lists(frame):
        k = table.schema.get_field_index(col)
        values = pa.array([[float(v) for v in cell] for cell in frame[col]], type=pa.list_(pa.float64()))
        table = table.set_column(k, pa.field(col, values.type), values)
    return table


def identity_of(path):
    """The ``{"digest", "points"}`` an output was written with, or None when it carries none."""
    path = Path(path)
    try:
        if path.suffix == ".csv":
            side = sidecar(path)
            if not os.path.lexists(side):
                return None
            known = json.loads(read_user_bytes(side, str(side), nofollow=True))
        else:
            import pyarrow.parquet as pq

            meta = pq.read_schema(io.BytesIO(read_user_bytes(path, str(path), MAX_TABLE_BYTES,
                                                             nofollow=True))).metadata or {}
            known = json.loads(meta[IDENTITY_KEY]) if IDENTITY_KEY in meta else None
        return known if isinstance(known, dict) else None
    except InputError:
        raise
    except Exception:
        return None


def write_table(frame, path, identity=None):
    """Write ``frame`` atomically as CSV or Parquet by extension, with the sweep's ``identity``."""
    path = Path(path)
    if path.suffix == ".csv":
        if identity is not None:  # first: a kill between the two writes leaves the parts to resume from
            atomic_write_text(sidecar(path), json.dumps(identity))
        atomic_write_text(path, csv_text(frame))
        return
    import pyarrow.parquet as pq

    table = arrow_table(frame)
    if identity is not None:
        table = table.replace_schema_metadata({**(table.schema.metadata or {}),
                                               IDENTITY_KEY: json.dumps(identity).encode()})
    buf = io.BytesIO()
    pq.write_table(table, buf)
    atomic_write_bytes(path, buf.getvalue())


class Store:
    """Parts directory next to ``out`` plus the final table (the caller holds ``out``'s lock)."""

    def __init__(self, out, digest, total, resume):
        self.out = Path(out)
        if self.out.suffix not in FORMATS:
            raise InputError(f"--out {out}: the file name must end in .parquet or .csv")
        self.identity = {"digest": digest, "points": total}
        self.parts = self.out.with_name(self.out.name + ".parts")
        manifest = self.parts / "manifest.json"
        if os.path.lexists(self.out):
            if not resume:
                raise InputError(f"--out {out}: the file exists; add --resume to keep its points, or delete it")
            known = identity_of(self.out)
            if known is None:
                raise InputError(f"--resume: {out} carries no sweep identity (not written by this version of "
                                 "tetherwing sweep, or its .sweep.json is missing); delete it or use another --out")
            if known.get("digest") != digest:
                raise InputError(f"--resume: {out} holds a different sweep (other scenario, keys or samples); "
                                 "delete it or use another --out")
        if os.path.lexists(self.parts):
            if not resume:
                raise InputError(f"--out {out}: an unfinished sweep is in {self.parts}; add --resume to continue it, "
                                 "or delete that folder")
            make_dir(self.parts)  # a folder, never a link
            try:
                known = json.loads(read_user_bytes(manifest, str(manifest), nofollow=True))
            except (InputError, ValueError):
                known = {}
            if not isinstance(known, dict) or known.get("digest") != digest:
                raise InputError(f"--resume: {self.parts} belongs to a different sweep (other scenario, keys or "
                                 "samples); delete it or use another --out")
        else:
            make_dir(self.parts)
            atomic_write_text(manifest, json.dumps(self.identity), own_dir=True)
        self._n = len(list(self.parts.glob("part-*.parquet")))

    def _frames(self):
        frames = [_points(read_table(p, nofollow=True), p, self.identity["points"])
                  for p in sorted(self.parts.glob("part-*.parquet"))]
        if os.path.lexists(self.out):
            frames.append(_points(read_table(self.out, nofollow=True), self.out, self.identity["points"]))
        return frames

    def done(self):
        """Point indices already on disk."""
        out = set()
        for f in self._frames():
            out.update(int(i) for i in f["point"])
        return out

    def write_part(self, rows):
        import pyarrow.parquet as pq

        buf = io.BytesIO()
        pq.write_table(arrow_table(_pandas().DataFrame(rows)), buf)
        while os.path.lexists(self.parts / f"part-{self._n:06d}.parquet"):
            self._n += 1
        atomic_write_bytes(self.parts / f"part-{self._n:06d}.parquet", buf.getvalue(), own_dir=True)
        self._n += 1

    def finalize(self, columns):
        pd = _pandas()
        frames = self._frames()
        frame = pd.concat(frames, ignore_index=True) if frames else pd.DataFrame(columns=columns)
        frame = frame.drop_duplicates("point", keep="first").sort_values("point").reset_index(drop=True)
        frame = frame[[c for c in columns if c in frame.columns]]
        write_table(frame, self.out, self.identity)
        shutil.rmtree(self.parts, ignore_errors=True)
        return frame


def _points(frame, path, total):
    """``frame`` when its ``point`` column holds point indices of this sweep (0 .. total - 1), else one InputError."""
    if "point" not in frame.columns:
        raise InputError(f"--resume: {path} has no point column; expected a part written by tetherwing sweep "
                         "(delete it to compute its points again)")
    points = _pandas().to_numeric(frame["point"], errors="coerce")
    if not (points.notna() & (points == points.round()) & (points >= 0) & (points < total)).all():
        raise InputError(f"--resume: {path}: column point does not hold point indices in [0, {total - 1}]; delete it "
                         "to compute its points again")
    frame["point"] = points.astype("int64")
    return frame
