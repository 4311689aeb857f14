"""Fill the compile cache once per compiled path when the suite runs on several workers (pytest-xdist).

From an empty cache every worker would compile the same engine functions at once (minutes each: the
thesis path, the general right-hand side, the scipy engine's compiled pieces) and the suite would wait
for the slowest of them twice over. Each worker instead takes the paths in its own order, one lock
file per path: a path another worker is compiling is skipped and taken last, when it only loads what
that worker wrote. Warming runs nothing the tests check; it only decides who compiles what first.
"""

import hashlib
import os
import tempfile
from pathlib import Path


def _paths():
    import tetherwing as tw

    return [("thesis", lambda: tw.run("rrs")),
            ("general", lambda: tw.run("rrs-realistic-tuned")),
            ("scipy", lambda: tw.run(tw.load_preset("rrs").with_updates({"sets": 1}), engine="scipy"))]


def warm(worker_index):
    try:
        import fcntl
    except ImportError:  # no advisory locks here: each worker compiles what it needs as it goes
        return
    from tetherwing.compile_cache import core_digest

    # the cache belongs to this installation of the core: one set of locks per installed copy
    key = hashlib.sha256((core_digest() + str(Path(__file__).resolve())).encode()).hexdigest()[:16]
    folder = Path(tempfile.gettempdir()) / f"tetherwing-warm-{os.getuid()}-{key}"
    folder.mkdir(mode=0o700, exist_ok=True)
    paths = _paths()
    k = worker_index % len(paths)
    order = paths[k:] + paths[:k]
    later = []
    for name, run in order:
        fd = os.open(folder / f"{name}.lock", os.O_RDWR | os.O_CREAT | os.O_NOFOLLOW, 0o600)
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            os.close(fd)
            later.append((name, run))
            continue
        try:
            run()
        finally:
            os.close(fd)
    for name, run in later:  # compiled by another worker meanwhile: wait for it, then load its cache
        fd = os.open(folder / f"{name}.lock", os.O_RDWR | os.O_CREAT | os.O_NOFOLLOW, 0o600)
        try:
            fcntl.flock(fd, fcntl.LOCK_EX)
            run()
        finally:
            os.close(fd)
