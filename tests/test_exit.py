"""Truth: the ``tetherwing`` command ends without the interpreter's teardown and loses nothing by it.

``cli.main.entry`` flushes the output, runs the exit handlers, flushes what they printed and ends the process
with ``os._exit`` (``exit_now``); where another thread or a child process is alive it exits normally instead.
Each test runs the entry point in a new interpreter, as the console script does, with buffered output (not
``PYTHONUNBUFFERED``, under which a lost flush would go unseen).
"""

import os
import subprocess
import sys

import pytest

ENTRY = "import sys; sys.argv = ['tetherwing'] + sys.argv[1:]\nfrom tetherwing.cli.main import entry\n"
ENV = {k: v for k, v in os.environ.items() if k != "PYTHONUNBUFFERED"}


def _entry(*args, before="", stdout=subprocess.PIPE):
    return subprocess.run([sys.executable, "-c", before + ENTRY + "entry()", *args], stdout=stdout,
                          stderr=subprocess.PIPE, text=True, env=ENV, timeout=600)


def test_the_whole_report_and_the_exit_handlers():
    before = ("import atexit, sys\natexit.register(lambda: (print('handler to stdout'), "
              "print('handler to stderr', file=sys.stderr)))\n")
    proc = _entry("run", "half-cycle", before=before)
    assert proc.returncode == 0
    lines = proc.stdout.splitlines()
    assert "right-hand-side evaluations" in lines[-2]  # the report's last line reached the pipe
    assert lines[-1] == "handler to stdout"  # printed by an exit handler, flushed after it ran
    assert proc.stderr.strip().splitlines()[-1] == "handler to stderr"


@pytest.mark.parametrize("args, code", [(("run", "no-such-preset"), 2), (("run", "half-cycle"), 0)])
def test_the_exit_status_is_the_commands(args, code):
    proc = _entry(*args)
    assert proc.returncode == code
    assert "Traceback" not in proc.stderr


def test_a_reader_that_goes_away_is_no_error():
    # the time series on standard output: far more than a pipe holds, so the writer meets the closed end
    proc = subprocess.Popen([sys.executable, "-c", ENTRY + "entry()", "run", "half-cycle", "--csv", "-"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=ENV)
    proc.stdout.read(10)
    proc.stdout.close()
    err = proc.stderr.read().decode()
    assert proc.wait(timeout=600) == 0
    assert "Traceback" not in err and "Exception ignored" not in err


@pytest.mark.skipif(not os.path.exists("/dev/full"), reason="needs /dev/full (a device that is always full)")
@pytest.mark.parametrize("args", [("presets",), ("run", "half-cycle", "--json")])
def test_output_that_cannot_be_written_is_status_120_and_one_line(args):
    with open("/dev/full", "w") as full:
        proc = _entry(*args, stdout=full)
    assert proc.returncode == 120
    assert proc.stderr.strip().splitlines() == ["tetherwing: error: the output could not be written: "
                                               "No space left on device"]


def test_a_thread_still_running_is_waited_for():
    # it outlives the command (numba's import alone takes longer than the command's work)
    before = ("import threading, time, sys\n"
              "threading.Thread(target=lambda: (time.sleep(3.0), print('thread done', file=sys.stderr))).start()\n")
    proc = _entry("run", "half-cycle", before=before)
    assert proc.returncode == 0
    assert "thread done" in proc.stderr


def test_a_status_that_is_not_a_number_exits_as_python_does():
    proc = subprocess.run([sys.executable, "-c", "from tetherwing.cli.main import exit_now\nexit_now('a message')"],
                          capture_output=True, text=True, env=ENV, timeout=60)
    assert proc.returncode == 1 and proc.stderr.strip() == "a message"
