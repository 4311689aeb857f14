"""The written-out tableau sums (engines/compiled/dop853_sums.py) are the loops over the tableau, bit for bit.

Truth: the tableau's own numbers (engines.dop853_tableau, scipy's copy), summed in the loop's order from 0.0;
and the file is what scripts/write_dop853_sums.py writes from them.
"""

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from tetherwing.engines.compiled import dop853_sums as sums
from tetherwing.engines.dop853_tableau import A, B, D, E3, E5, N_STAGES, N_STAGES_EXTENDED

ROOT = Path(__file__).resolve().parents[1]


def _loop(coefficients, K, i):
    acc = 0.0
    for j, c in enumerate(coefficients):
        acc += c * K[j, i]
    return acc


@pytest.mark.parametrize("seed", range(5))
def test_each_sum_is_the_loop_bit_for_bit(seed):
    rng = np.random.default_rng(seed)
    n = int(rng.integers(1, 9))
    K = rng.normal(size=(N_STAGES_EXTENDED, n)) * 10.0 ** rng.integers(-6, 6, size=(N_STAGES_EXTENDED, 1))
    y = rng.normal(size=n)
    h = float(rng.uniform(1e-6, 1.0))
    for s in [*range(1, N_STAGES), *range(N_STAGES + 1, N_STAGES_EXTENDED)]:
        got = np.empty(n)
        (sums.step_stage if s < N_STAGES else sums.dense_stage).py_func(s, y, h, K, got)
        assert got.tolist() == [y[i] + h * _loop(A[s, :s], K, i) for i in range(n)], s
    got = np.empty(n)
    sums.new_state.py_func(y, h, K, got)
    assert got.tolist() == [y[i] + h * _loop(B[:N_STAGES], K, i) for i in range(n)]
    F = np.zeros((7, n))
    for i in range(n):
        assert sums.error_sums.py_func(K, i) == (_loop(E5, K, i), _loop(E3, K, i))
        sums.dense_sums.py_func(K, i, h, F)
        assert F[3:, i].tolist() == [h * _loop(D[r], K, i) for r in range(4)]


def test_the_file_is_what_its_script_writes():
    done = subprocess.run([sys.executable, str(ROOT / "scripts" / "write_dop853_sums.py"), "--check"],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stdout + done.stderr
