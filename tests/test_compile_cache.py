"""numba's cache notices an edit in another file of the compiled core.

Truth: numba alone keys a cached function on its own file, so a caller cached before its callee
(in another file) was edited keeps the old callee's machine code. With tetherwing's core
locators an edit anywhere in the core's folders recompiles the caller.
"""

import os
import subprocess
import sys
import textwrap

from tetherwing import compile_cache

CALLEE = textwrap.dedent("""
    from numba import njit

    @njit(cache=True)
    def g(x):
        return x + 1.0
""")
CALLER = textwrap.dedent("""
    from numba import njit
    from callee import g

    @njit(cache=True)
    def f(x):
        return g(x)
""")
DRIVER = textwrap.dedent("""
    import sys
    from pathlib import Path
    import tetherwing.compile_cache as cc
    cc.CORE_DIRS.append(Path(sys.argv[1]).resolve())  # the test's two files join the core
    sys.path.insert(0, sys.argv[1])
    import caller
    print(caller.f(1.0))
""")


def _call(folder):
    env = {k: v for k, v in os.environ.items() if k != "NUMBA_CACHE_DIR"}  # cache next to the files
    r = subprocess.run([sys.executable, str(folder / "driver.py"), str(folder)], capture_output=True, text=True,
                       timeout=300, env=env, cwd=folder)
    assert r.returncode == 0, r.stderr
    return float(r.stdout.strip())


def test_the_hook_is_in_place():
    assert compile_cache.install() is True


def test_an_edit_in_a_callee_file_recompiles_the_cached_caller(tmp_path):
    (tmp_path / "callee.py").write_text(CALLEE)
    (tmp_path / "caller.py").write_text(CALLER)
    (tmp_path / "driver.py").write_text(DRIVER)
    assert _call(tmp_path) == 2.0
    assert list((tmp_path / "__pycache__").glob("caller.f-*.nbi")), "the caller was not cached"
    (tmp_path / "callee.py").write_text(CALLEE.replace("x + 1.0", "x + 2.0"))
    assert _call(tmp_path) == 3.0
