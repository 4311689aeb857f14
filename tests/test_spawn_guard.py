"""Worker pools from a plain script: without an ``if __name__ == "__main__":`` guard, a one-line error at once.

The process pools (``executor="local"``, and ``"auto"`` for an engine that holds the GIL) spawn their workers, and a
spawned process re-runs the main script; unguarded, the script's call would start workers again and the pool would
break (BrokenProcessPool). Threads (``"auto"`` for the compiled engine) need no guard.
"""

import py_compile
import subprocess
import sys
import textwrap
import time


from tetherwing.errors import MainGuardError
from tetherwing.sweep.workers import check_main_guard

GUARD = 'put the call under if __name__ == "__main__":'
SWEEP = 'tw.sweep("boom-fixed", {"beta_deg": (50, 54, 2)}, workers=2, progress=False, executor="local")'


def _run(tmp_path, body, name="script.py", compiled_from=None):
    script = tmp_path / name
    script.write_text("import tetherwing as tw\n" + textwrap.dedent(body), encoding="utf-8")
    target = script
    if compiled_from is not None:  # a script without source: only its bytecode, naming a file that is not there
        target = tmp_path / "script.pyc"
        py_compile.compile(str(script), cfile=str(target), dfile=compiled_from, doraise=True)
        script.unlink()
    t0 = time.monotonic()
    r = subprocess.run([sys.executable, str(target)], capture_output=True, text=True, timeout=180, cwd=tmp_path)
    return r, time.monotonic() - t0


def test_unguarded_sweep_fails_at_once_with_one_line(tmp_path):
    r, elapsed = _run(tmp_path, f"rows = {SWEEP}\nprint('rows', len(rows))\n")
    assert r.returncode == 1
    last = r.stderr.strip().splitlines()[-1]
    assert last.startswith("tetherwing.errors.MainGuardError: workers=2 at the top level of ")
    assert "script.py (line 2)" in last and GUARD in last
    assert "BrokenProcessPool" not in r.stderr and "rows" not in r.stdout
    assert r.stderr.count("Traceback") == 1  # refused in the main process: no worker was started
    assert elapsed < 60


def test_unguarded_call_through_a_function_fails_too(tmp_path):
    r, _ = _run(tmp_path, """
        def main():
            return tw.optimize("boom-fixed", {"beta_deg": (40, 70)}, workers=2, budget=8, engine="scipy")

        main()
    """)
    assert r.returncode == 1
    assert "(line 6)" in r.stderr and GUARD in r.stderr and "BrokenProcessPool" not in r.stderr


def test_the_default_executor_needs_no_guard_on_the_compiled_engine(tmp_path):
    """``auto`` runs the compiled engine's points on threads: an unguarded script's sweep and optimisation run."""
    r, _ = _run(tmp_path, """
        rows = tw.sweep("boom-fixed", {"beta_deg": (50, 54, 2)}, workers=2)
        best = tw.optimize("boom-fixed", {"beta_deg": (40, 70)}, workers=2, budget=8)
        print("rows", len(rows), sorted(rows["completed"].tolist()), best.best["completed"])
    """)
    assert r.returncode == 0, r.stderr
    assert "rows 2 [True, True] True" in r.stdout


def test_guarded_script_runs(tmp_path):
    r, _ = _run(tmp_path, f"""
        if __name__ == "__main__":
            rows = {SWEEP}
            print("rows", len(rows), sorted(rows["completed"].tolist()))
    """)
    assert r.returncode == 0, r.stderr
    assert "rows 2 [True, True]" in r.stdout


def test_parent_process_is_no_guard(tmp_path):
    # a worker re-runs the script before multiprocessing.parent_process() is set: that test does not guard
    r, _ = _run(tmp_path, f"""
        import multiprocessing

        if multiprocessing.parent_process() is None:
            rows = {SWEEP}
    """)
    assert r.returncode == 1
    assert "(line 6)" in r.stderr and GUARD in r.stderr and r.stderr.count("Traceback") == 1


def test_a_worker_that_reaches_the_call_refuses_it(tmp_path):
    # no source to read in the main process: the worker re-running the script is the one that stops
    r, elapsed = _run(tmp_path, f"rows = {SWEEP}\n", compiled_from=str(tmp_path / "gone" / "script.py"))
    assert r.returncode == 1
    assert "MainGuardError: workers=2 at the top level of " in r.stderr
    assert "reached again by a worker process that re-runs it" in r.stderr and GUARD in r.stderr
    assert elapsed < 60


def test_no_check_outside_a_script():
    # pytest's main module is a package's __main__, which spawned processes do not re-run
    check_main_guard(2)


def test_main_guard_error_is_not_an_input_error():
    # the sweep and the optimiser turn an InputError of one point into a failed row
    from tetherwing.errors import InputError
    assert issubclass(MainGuardError, RuntimeError) and not issubclass(MainGuardError, InputError)
