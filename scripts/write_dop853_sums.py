"""Write ``engines/compiled/dop853_sums.py``: DOP853's tableau sums with its coefficients written out.

    python scripts/write_dop853_sums.py [--check]

Each sum of the compiled step (a stage's state, the new state, the two error estimates, the dense output's
coefficients) is written as its nonzero terms with the coefficients as literals, in the order of the loop it
replaces: the terms a zero coefficient drops add exactly nothing to a finite sum, so the numbers are the
loop's, bit for bit, with a third fewer multiplications and no coefficient loads. ``--check`` exits 1 where
the file differs from what this writes (``tests/test_dop853_sums.py`` runs it).
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
TABLEAU = ROOT / "src" / "tetherwing" / "data" / "dop853_tableau.json"
N_STAGES, N_STAGES_EXTENDED = 12, 16  # engines.dop853_tableau's
TARGET = ROOT / "src" / "tetherwing" / "engines" / "compiled" / "dop853_sums.py"
DECORATOR = "kernel"  # the stages' sums compiled once and called: inlined, their branches cost a cold start 15 s

HEADER = '''"""DOP853's tableau sums with the coefficients written out (generated: scripts/write_dop853_sums.py; do not edit).

Each function is a sum of ``dop853``'s step written term by term in the order of the loop over the stages it
replaces, zero coefficients left out, the coefficients as literals of ``engines.dop853_tableau``: the same
numbers bit for bit, with fewer multiplications and no loads of the tableau.
"""

from ...physics.jit import inlined, kernel'''


def _acc(terms, index, indent):
    """Lines that sum the nonzero (j, coefficient) ``terms`` into ``acc`` as the loop does: from 0.0, term by term."""
    pad = " " * indent
    return [f"{pad}acc = 0.0"] + [f"{pad}acc += {c!r} * K[{j}, {index}]" for j, c in terms]


def _nonzero(row):
    return [(j, float(c)) for j, c in enumerate(row) if c != 0.0]


def source():
    # the tableau's file itself (importing the package would import the file this writes)
    tab = json.loads(TABLEAU.read_text())
    A, B, D, E3, E5 = (np.asarray(tab[k], dtype=np.float64) for k in ("A", "B", "D", "E3", "E5"))

    lines = [HEADER]
    for name, stages, what in (("step_stage", range(1, N_STAGES), "of a step, s in 1..11"),
                               ("dense_stage", range(N_STAGES + 1, N_STAGES_EXTENDED),
                                "of the dense output, s in 13..15")):
        lines += ["", "", f"@{DECORATOR}", f"def {name}(s, y, h, K, ytmp):",
                  f'    """ytmp = y + h sum_j A[s, j] K[j]: the state at which stage s {what} is evaluated."""',
                  "    n = y.shape[0]"]
        for k, s in enumerate(stages):
            lines += [f"    {'if' if k == 0 else 'elif'} s == {s}:", "        for i in range(n):",
                      *_acc(_nonzero(A[s, :s]), "i", 12), "            ytmp[i] = y[i] + h * acc"]
    lines += ["", "", "@inlined", "def new_state(y, h, K, y_new):",
              '    """y_new = y + h sum_j B[j] K[j] over the 12 stages."""',
              "    for i in range(y.shape[0]):", *_acc(_nonzero(B[:N_STAGES]), "i", 8),
              "        y_new[i] = y[i] + h * acc",
              "", "", "@inlined", "def error_sums(K, i):",
              '    """(sum_j E5[j] K[j, i], sum_j E3[j] K[j, i]) over the 13 stages: the two error estimates."""',
              *_acc(_nonzero(E5[:N_STAGES + 1]), "i", 4), "    s5 = acc", *_acc(_nonzero(E3[:N_STAGES + 1]), "i", 4),
              "    return s5, acc",
              "", "", "@inlined", "def dense_sums(K, i, h, F):",
              '    """F[3 + r, i] = h sum_j D[r, j] K[j, i] for the four rows of the dense output."""']
    for r in range(4):
        lines += [*_acc(_nonzero(D[r, :N_STAGES_EXTENDED]), "i", 4), f"    F[{3 + r}, i] = h * acc"]
    return "\n".join(lines) + "\n"


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--check", action="store_true")
    a = ap.parse_args(argv)
    text = source()
    if a.check:
        same = TARGET.is_file() and TARGET.read_text() == text
        print(f"{TARGET.name}: {'as written' if same else 'differs from scripts/write_dop853_sums.py'}")
        return 0 if same else 1
    TARGET.write_text(text)
    print(f"wrote {TARGET}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
