"""Write src/tetherwing/data/dop853_tableau.json: the DOP853 tableau of scipy's reference engine.

The compiled engine reads the tableau from this file, so that importing it does not import
scipy.integrate (0.4 s at every start); tests/test_engines.py checks that the file still equals
scipy's copy. Run:  python scripts/export_dop853_tableau.py
"""

import json
from pathlib import Path

import scipy
from scipy.integrate._ivp import dop853_coefficients as tableau

OUT = Path(__file__).resolve().parent.parent / "src" / "tetherwing" / "data" / "dop853_tableau.json"


def main():
    data = {
        "source": f"scipy {scipy.__version__}, scipy.integrate._ivp.dop853_coefficients (Dormand and Prince's "
                  "8(5,3) pair with 7th-order dense output; Hairer, Norsett and Wanner, Solving Ordinary "
                  "Differential Equations I, 2nd ed., section II.5)",
        **{name: getattr(tableau, name).tolist() for name in ("A", "B", "C", "E3", "E5", "D")},
    }
    OUT.write_text(json.dumps(data, indent=1) + "\n")
    print(f"wrote {OUT}")


if __name__ == "__main__":
    main()
