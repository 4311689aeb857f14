"""
A sweep of the bridle angle
===========================

Sweep the RRS's reel-in bridle angle β1 (one set each, to keep it quick), look at the rows, and
plot average power by both metrics against β1. Points that do not complete are rows too, with
their reason.

Run: ``python examples/plot_sweep.py``
"""

import tetherwing as tw
from tetherwing.plotting import sweep_figure

base = tw.load_preset("rrs").with_updates({"sets": 1})
rows = tw.sweep(base, {"beta1_deg": (55.0, 75.0, 11)})   # workers=2: threads here; processes need if __name__ == "__main__":
print(rows[["schedule.beta1_deg", "completed", "failure_reason", "average_power_W", "average_power_thesis_W"]]
      .to_string(index=False))

# %%
# ``sweep_figure`` is what ``tetherwing plot-sweep`` draws: failed points are marked, not dropped.

figures = [sweep_figure(rows, "beta1_deg"), sweep_figure(rows, "beta1_deg", z="average_power_thesis_W")]
