"""Truth: the ``tetherwing`` command ends without the interpreter's teardown and loses nothing by it.

``cli.main.entry`` flushes the output, runs the exit handlers and ends the process with ``os._exit``
(``exit_now``); where another thread or a child process is alive it exits normally instead. Each test runs
the entry point in a new interpreter, as the console script does.
"""

import subprocess
import sys

import pytest

ENTRY = "import sys; sys.argv = ['tetherwing'] + sys.argv[1:]\nfrom tetherwing.cli.main import entry\n"


def _entry(*args, before="", stdin=None):
    return subprocess.run([sys.executable, "-c", before + ENTRY + "entry()", *args], capture_output=True, text=True,
                          timeout=600)


def test_the_whole_report_and_the_exit_handlers():
    before = "import atexit, sys\natexit.register(lambda: print('exit handler ran', file=sys.stderr))\n"
    proc = _entry("run", "half-cycle", before=before)
    assert proc.returncode == 0
    assert "right-hand-side evaluations" in proc.stdout.splitlines()[-1]  # the report's last line reached the pipe
    assert proc.stderr.strip().splitlines()[-1] == "exit handler ran"


@pytest.mark.parametrize("args, code", [(("run", "no-such-preset"), 2), (("--version",), 0)])
def test_the_exit_status_is_the_commands(args, code):
    proc = _entry(*args)
    assert proc.returncode == code
    assert "Traceback" not in proc.stderr


def test_a_reader_that_goes_away_is_no_error():
    # the time series on standard output: far more than a pipe holds, so the writer meets the closed end
    proc = subprocess.Popen([sys.executable, "-c", ENTRY + "entry()", "run", "half-cycle", "--csv", "-"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    proc.stdout.read(10)
    proc.stdout.close()
    err = proc.stderr.read().decode()
    assert proc.wait(timeout=600) == 0
    assert "Traceback" not in err and "Exception ignored" not in err


def test_a_thread_still_running_is_waited_for():
    before = ("import threading, time, sys\n"
              "threading.Thread(target=lambda: (time.sleep(3.0), print('thread done', file=sys.stderr))).start()\n")
    proc = _entry("run", "half-cycle", before=before)
    assert proc.returncode == 0
    assert "thread done" in proc.stderr
