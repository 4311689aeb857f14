"""
The torque-maximising bridle table
==================================

The torque-maximising bridle law of section 2.4: compute, export and plot its table.

Run: ``python examples/bridle_table.py [output-dir]``
"""

import math
import sys
from pathlib import Path

import tetherwing as tw
from tetherwing.plotting import bridle_table_figure

out = Path(sys.argv[1] if len(sys.argv) > 1 else "example-output")
out.mkdir(parents=True, exist_ok=True)

built = tw.load_preset("boom-variable").build()
law = built.schedule.phases[0].bridle            # the deploy-stroke law
table = law.table(built.system)
frame = table.to_frame()
frame.to_csv(out / "bridle_table_deploy.csv", index=False)
i0 = abs(table.theta_rad).argmin()
j0 = abs(table.theta_dot_rad_s).argmin()
print(f"beta* at theta = 0, theta' = 0: {math.degrees(table.beta_rad[i0, j0]):.2f} deg")
fig = bridle_table_figure(table)                 # a Figure (the gallery shows it)
fig.savefig(out / "bridle_table_deploy.png", dpi=110)
print(f"{len(frame)} nodes written to {out}")
