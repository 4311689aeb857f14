"""Time series files: CSV, Parquet and Arrow/Feather by suffix, with their metadata.

Parquet and Arrow IPC (Feather V2) carry the metadata in the schema, one key per field
(``tetherwing.version``, ``tetherwing.scenario_yaml``, ``tetherwing.metric``, ...; each value JSON). A CSV
file stays a plain table that every CSV reader takes (a ``#`` header line breaks many of them): its metadata
goes to the sidecar ``FILE.meta.json``, written before the table, with the SHA-256 of the table it
describes, so that a reader can tell a sidecar that belongs to another write of the same name. Standard
output (``-``) and devices get the table alone.
"""

from __future__ import annotations

import hashlib
import io
import json
import os
import stat
from pathlib import Path

from ..errors import InputError
from .atomic import atomic_write_bytes
from .outputs import STDOUT, check_output_file, check_outputs
from .reading import MAX_TABLE_BYTES, read_user_bytes

FORMATS = {".csv": "csv", ".parquet": "parquet", ".arrow": "arrow", ".feather": "feather"}
META_PREFIX = "tetherwing."


def timeseries_format(flag, path):
    """The format of a time series file by its suffix (``-``, a device or a FIFO: CSV), or an InputError."""
    text = os.fspath(path)
    if text == STDOUT:
        return "csv"
    suffix = Path(text).suffix.lower()
    if suffix not in FORMATS and _stream(text):
        return "csv"  # a device or a FIFO (/dev/full, a pipe to a reader) takes CSV, as standard output does
    if suffix not in FORMATS:
        shown = repr(suffix) if suffix else "no suffix"
        raise InputError(f"{flag} {text}: {shown} is not a time series format; expected a file name ending in "
                         ".csv, .parquet, .arrow or .feather (or - for CSV on standard output)")
    return FORMATS[suffix]


def _stream(path):
    """Whether ``path`` is a character device or a FIFO (written in place, never renamed over)."""
    try:
        mode = os.stat(path).st_mode
    except OSError:
        return False
    return stat.S_ISCHR(mode) or stat.S_ISFIFO(mode)


def sidecar(path):
    """The metadata file beside a CSV time series."""
    path = Path(path)
    return path.with_name(path.name + ".meta.json")


def _regular_or_new(path):
    try:
        return stat.S_ISREG(os.lstat(path).st_mode)
    except FileNotFoundError:
        return True
    except OSError:
        return False


def check_timeseries_output(flag, path):
    """Refuse, before any work, a time series output that could not be written (format, path, its sidecar)."""
    kind = timeseries_format(flag, path)
    check_output_file(flag, path, stdout_ok=True)
    if kind == "csv" and os.fspath(path) != STDOUT and _regular_or_new(path):
        check_outputs(flag, path, files=[(sidecar(path), "metadata sidecar")])
    return kind


def _arrow_table(frame, metadata):
    import pyarrow as pa

    bare = frame.copy(deep=False)
    bare.attrs = {}  # the metadata goes into keys of its own, not twice (pandas keeps attrs in its own key)
    table = pa.Table.from_pandas(bare, preserve_index=False)
    extra = {(META_PREFIX + k).encode(): json.dumps(v).encode() for k, v in (metadata or {}).items()}
    return table.replace_schema_metadata({**(table.schema.metadata or {}), **extra})


def timeseries_bytes(frame, kind, metadata=None):
    """The file's content: CSV text (UTF-8) or a Parquet/Arrow file with ``metadata`` in its schema."""
    if kind == "csv":
        return frame.to_csv(index=False).encode("utf-8")
    buf = io.BytesIO()
    table = _arrow_table(frame, metadata)
    if kind == "parquet":
        import pyarrow.parquet as pq

        pq.write_table(table, buf)
    else:
        import pyarrow.feather as feather

        # .arrow: the plain Arrow IPC file; .feather: the same format, LZ4-compressed as Feather V2 is by default
        feather.write_feather(table, buf, compression="uncompressed" if kind == "arrow" else "lz4")
    return buf.getvalue()


def write_timeseries(frame, path, metadata=None, flag="--timeseries"):
    """Write the DataFrame ``frame`` to ``path`` in the format its suffix names, atomically, with ``metadata``.

    Returns the paths written (the table, and for a CSV file its sidecar).
    """
    kind = timeseries_format(flag, path)
    data = timeseries_bytes(frame, kind, metadata)
    written = []
    if kind == "csv" and os.fspath(path) != STDOUT and _regular_or_new(path):
        meta = {"format": "csv", "file": Path(path).name, "sha256": hashlib.sha256(data).hexdigest(),
                "rows": int(len(frame)), "columns": [str(c) for c in frame.columns], **(metadata or {})}
        # first: a kill between the two writes leaves a sidecar whose digest does not match the old table
        atomic_write_bytes(sidecar(path), (json.dumps(meta, indent=1) + "\n").encode("utf-8"))
        written.append(sidecar(path))
    atomic_write_bytes(path, data, stream_ok=True)
    return [path] + written


def read_timeseries(path):
    """A time series file written by ``write_timeseries`` as a DataFrame, its metadata in ``DataFrame.attrs``.

    A CSV file's sidecar is read when present and its digest matches the table; otherwise ``attrs`` is empty.
    """
    import pandas as pd

    kind = timeseries_format("read_timeseries", path)
    data = read_user_bytes(Path(path), str(path), MAX_TABLE_BYTES)
    try:
        if kind == "csv":
            frame = pd.read_csv(io.BytesIO(data))
            side = sidecar(path)
            if os.path.lexists(side):
                meta = json.loads(read_user_bytes(side, str(side), nofollow=True))
                if meta.get("sha256") == hashlib.sha256(data).hexdigest():
                    frame.attrs.update({k: v for k, v in meta.items()
                                        if k not in ("format", "file", "sha256", "rows", "columns")})
            return frame
        import pyarrow as pa

        if kind == "parquet":
            import pyarrow.parquet as pq

            table = pq.read_table(pa.BufferReader(data))
        else:
            import pyarrow.feather as feather

            table = feather.read_table(pa.BufferReader(data))
    except (InputError, MemoryError):
        raise
    except Exception:  # the readers raise many kinds for malformed bytes; none may quote them
        raise InputError(f"{path}: not a readable {kind} time series") from None
    meta = table.schema.metadata or {}
    frame = table.to_pandas()
    frame.attrs.clear()
    for key, value in meta.items():
        name = key.decode("utf-8", "replace")
        if name.startswith(META_PREFIX):
            frame.attrs[name[len(META_PREFIX):]] = json.loads(value)
    return frame
