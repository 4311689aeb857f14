"""
A thesis preset and its figures
===============================

Run the fixed-bridle rigid boom of Tables 2.1/2.2 (``boom-fixed``), read its numbers, and plot
the motion of one cycle from the time series.

Run: ``python examples/plot_run_a_preset.py``
"""

import tetherwing as tw
from matplotlib.figure import Figure

result = tw.run(tw.load_preset("boom-fixed"))
print(result.name, "-", "completed" if result.completed else result.failure.message)
for cycle in result.segments:
    print(f"{cycle.kind} {cycle.index}: {cycle.duration_s:.2f} s, {cycle.energy_J:.1f} J, "
          f"{cycle.average_power_accurate_W:.3f} W")
print(f"last cycle: {result.average_power('accurate'):.3f} W (accurate), "
      f"{result.average_power('thesis'):.3f} W (thesis metric); Loyd ratio {result.loyd_ratio():.4f}")

# %%
# Every run carries its time series, with the unit in each column's name; ``Result.plot()``
# draws the overview of all of them.

overview = result.plot()

# %%
# The last cycle alone: boom angle and generator power against time.

frame = result.to_pandas()
last = result.segments[-1]
window = frame[(frame["t_s"] >= last.t_start_s) & (frame["t_s"] <= last.t_end_s)]
fig = Figure(figsize=(7, 4))
ax1, ax2 = fig.subplots(2, 1, sharex=True)
ax1.plot(window["t_s"], window["theta_deg"])
ax1.set_ylabel("θ [deg]")
ax2.plot(window["t_s"], window["power_W"])
ax2.set_ylabel("P [W]")
ax2.set_xlabel("t [s]")
fig.suptitle(f"boom-fixed, {last.kind} {last.index}")
