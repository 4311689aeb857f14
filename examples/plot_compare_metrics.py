"""
The two metrics of average power
================================

tetherwing counts average power two ways (see the documentation's "The two metrics"):
``accurate``, the energy integrated with the motion, and ``thesis``, Appendix A's trapezoidal rule
on a fixed grid of N output times per phase. On the RRS of Tables 4.3/4.4 they differ, and only
the thesis metric moves with its grid: this example runs the preset with several N.

Run: ``python examples/plot_compare_metrics.py``
"""

import tetherwing as tw
from matplotlib.figure import Figure

base = tw.load_preset("rrs")
grid = [1000, 2000, 3500, 5000, 7000, 10000, 20000]
accurate, thesis = [], []
for n in grid:
    result = tw.run(base.with_updates({"solver.thesis_samples": n}), record=False)
    accurate.append(result.average_power("accurate"))
    thesis.append(result.average_power("thesis"))
    print(f"N = {n:6d}: accurate {accurate[-1]:8.2f} W, thesis metric {thesis[-1]:8.2f} W")

# %%
# Where the difference comes from: the phases of the last set, energy by both metrics. The
# retraction, in which the tether briefly pushes, carries nearly all of it.

result = tw.run(base, record=False)
last = result.segments[-1]
for phase in result.phases:
    if phase.t_start_s >= last.t_start_s:
        print(f"{phase.name:22s} accurate {phase.energy_J:10.1f} J   thesis {phase.energy_thesis_J:10.1f} J")

# %%
# The accurate metric does not depend on the output grid; the thesis metric does.

fig = Figure(figsize=(7, 4))
ax = fig.subplots()
ax.plot(grid, accurate, "o-", label="accurate (energy state)")
ax.plot(grid, thesis, "s-", label="thesis (trapezoidal rule, N points per phase)")
ax.axvline(7000, color="0.6", ls=":", label="N of the thesis's code (7000)")
ax.set_xscale("log")
ax.set_xlabel("N, output times per phase")
ax.set_ylabel("average power, set 3 [W]")
ax.legend()
fig.tight_layout()
