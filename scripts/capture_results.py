"""Capture every preset's result on both engines, to compare two versions of tetherwing bit for bit.

    python scripts/capture_results.py OUT.json            # capture
    python scripts/capture_results.py --compare OLD.json NEW.json   # list every difference (exit 1 if any)
    python scripts/capture_results.py --compare --ignore-new-keys OLD.json NEW.json   # new result fields aside

Each preset is run on the compiled and the scipy engine; the capture holds the result's JSON
(every number at full precision, repr) and a SHA-256 digest of the recorded time series (times,
states and phase indices, as raw bytes), so that "bit-identical" means the same bytes.
"""

import argparse
import hashlib
import json
import sys


def _digest(res):
    """SHA-256 of the time series, column by column: numbers as their raw bytes, text columns as UTF-8 text.

    (The bytes of the whole frame's ``to_numpy()`` are not a digest: a frame with a text column becomes an
    object array, whose bytes are the addresses of its Python objects, different in every process.)
    """
    import numpy as np

    h = hashlib.sha256()
    ts = res.to_pandas()
    for name in ts.columns:  # column by column: an object column's bytes would be its pointers
        col = ts[name].to_numpy()
        h.update(str(name).encode())
        h.update(col.tobytes() if col.dtype != object else "\x00".join(map(str, col)).encode())
    return h.hexdigest()


def capture(presets=None, engines=("compiled", "scipy")):
    import tetherwing as tw

    out = {}
    for name in presets or tw.preset_names():
        for engine in engines:
            sc = tw.load_preset(name)
            res = tw.run_scenario(sc, engine=engine)
            out[f"{name}/{engine}"] = {"result": json.loads(res.to_json()), "timeseries": _digest(res)}
    return out


def _walk(a, b, path, diffs, new_keys=True):
    if isinstance(a, dict) and isinstance(b, dict):
        for k in sorted(set(a) | set(b)):
            if k not in a and not new_keys:
                continue
            if k not in a or k not in b:
                diffs.append(f"{path}/{k}: only in {'new' if k not in a else 'old'}")
            else:
                _walk(a[k], b[k], f"{path}/{k}", diffs, new_keys)
    elif isinstance(a, list) and isinstance(b, list):
        if len(a) != len(b):
            diffs.append(f"{path}: length {len(a)} -> {len(b)}")
        for i, (x, y) in enumerate(zip(a, b)):
            _walk(x, y, f"{path}[{i}]", diffs, new_keys)
    elif a != b and not (a != a and b != b):
        diffs.append(f"{path}: {a!r} -> {b!r}")


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("files", nargs="+")
    p.add_argument("--compare", action="store_true")
    p.add_argument("--presets", nargs="*")
    p.add_argument("--ignore-new-keys", action="store_true",
                   help="with --compare: keys only in the new capture (fields a change added) are not differences")
    args = p.parse_args(argv)
    if args.compare:
        old, new = (json.load(open(f)) for f in args.files[:2])
        diffs = []
        _walk(old, new, "", diffs, new_keys=not args.ignore_new_keys)
        for d in diffs:
            print(d)
        print(f"{len(diffs)} differences")
        return 1 if diffs else 0
    data = capture(args.presets)
    with open(args.files[0], "w") as fh:
        json.dump(data, fh, indent=1, sort_keys=True)
    print(f"captured {len(data)} runs into {args.files[0]}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
