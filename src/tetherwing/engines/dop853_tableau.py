"""The Butcher tableau of DOP853 (Dormand and Prince's 8(5,3) pair with a 7th-order dense output).

Hairer, Norsett and Wanner, *Solving Ordinary Differential Equations I*, 2nd ed., section II.5.
The numbers are scipy's copy of the tableau (exported to ``data/dop853_tableau.json`` by
``scripts/export_dop853_tableau.py``; a test checks they still equal it), so that the compiled
engine integrates with exactly the method of the scipy reference engine without importing
scipy.integrate at every start.
"""

import json
from pathlib import Path

import numpy as np

TABLEAU_FILE = Path(__file__).resolve().parent.parent / "data" / "dop853_tableau.json"
_tableau = json.loads(TABLEAU_FILE.read_text())

N_STAGES = 12            # stages of one step (the 13th is the FSAL evaluation at the new point)
N_STAGES_EXTENDED = 16   # with the three extra stages of the dense output
A = np.ascontiguousarray(_tableau["A"], dtype=np.float64)     # (16, 16)
B = np.ascontiguousarray(_tableau["B"], dtype=np.float64)     # (12,)
C = np.ascontiguousarray(_tableau["C"], dtype=np.float64)     # (16,)
E3 = np.ascontiguousarray(_tableau["E3"], dtype=np.float64)   # (13,) 3rd-order error estimate
E5 = np.ascontiguousarray(_tableau["E5"], dtype=np.float64)   # (13,) 5th-order error estimate
D = np.ascontiguousarray(_tableau["D"], dtype=np.float64)     # (4, 16) dense-output coefficients
ERROR_EXPONENT = -1.0 / 8.0   # the error estimator is of order 7
SAFETY = 0.9
MIN_FACTOR = 0.2
MAX_FACTOR = 10.0
