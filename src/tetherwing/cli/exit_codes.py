"""What each command's exit status means: one table, shown in every ``--help`` and in the README.

Every command: 2 bad input (one line on standard error naming the option or file and what it accepts, before
any work where it can be known then), 130 interrupted (Ctrl-C). What 0 and 1 mean is the command's own.
"""

from __future__ import annotations

import sys

from ..errors import bounded, printable

EXIT_OK = 0
EXIT_INCOMPLETE = 1
EXIT_BAD_INPUT = 2


def fail(message):
    """Print the one line of a refusal (every long word cut, unprintable characters escaped); exit status 2."""
    print(f"tetherwing: error: {printable(bounded(message))}", file=sys.stderr)
    return EXIT_BAD_INPUT

EXIT_WORKER_LOST = 3  # a worker process (local or a Dask worker) died under a task: killed, out of memory
EXIT_NO_OUTPUT = 120  # Python's own status when its output cannot be written

COMMON = ("2 bad input (one stderr line naming the option or file and what it accepts); 3 a worker process died "
          "(killed, out of memory; one stderr line; what was finished is in the checkpoint, for --resume); 120 the "
          "output could not be written (a full disk); 130 interrupted")


def worker_lost(exc):
    """Whether ``exc`` says that a worker process died under a task: a local pool's ``BrokenProcessPool``, a Dask
    cluster's ``KilledWorker`` (told by its type's name and module, so that Dask is not imported to ask)."""
    from concurrent.futures.process import BrokenProcessPool

    kind = type(exc)
    return isinstance(exc, BrokenProcessPool) or (kind.__name__ == "KilledWorker"
                                                   and kind.__module__.startswith("distributed"))

EXIT_CODES = {
    "run": "0 the run completed; 1 it ran but did not complete (the verdict says where and why)",
    "presets": "0 done",
    "show": "0 done",
    "parameters": "0 done",
    "schema": "0 done",
    "bridle-table": "0 done",
    "sweep": "0 done, whatever the points' verdicts (each row says whether it completed, and why not)",
    "plot-sweep": "0 done (points that did not complete are marked, not hidden)",
    "bench": "0 done",
    "reproduce": "0 done (an item that does not reproduce the thesis says so in the report)",
    "optimize": ("0 a feasible optimum; 1 no evaluation completed and met every constraint (the best infeasible "
                 "point is printed, and written as OUT.infeasible.yaml with --out)"),
    "optimal-control": ("0 a start converged (the report places the optimum); 1 no start converged (the verdict "
                        "names IPOPT's failure: infeasible, max_iterations, ...)"),
    "power-curve": ("0 every speed has a feasible operation; 1 some speed has none (its row gives the reason, and "
                    "one stderr line lists those speeds)"),
    "robustness": "0 done, whatever the seeds' verdicts (the completed, stalled and slack fractions say them)",
    "analyze": "0 a verdict, 'not periodic' included",
    "animate": ("0 the run completed; 1 it did not (the animation shows it up to its end, or, where it ends where "
                "it starts, one stderr line says so and no file is written)"),
}


def epilog(command):
    """The ``--help`` epilog of ``command``: its exit statuses."""
    return f"exit status: {EXIT_CODES[command]}; {COMMON}."


def markdown_table():
    """The exit statuses of every command as a Markdown table (the README's), the common ones below it."""
    rows = ["| command | exit status |", "| --- | --- |"]
    rows += [f"| `{name}` | {text} |" for name, text in EXIT_CODES.items()]
    return "\n".join(rows) + f"\n\nEvery command: {COMMON}, never a traceback."
