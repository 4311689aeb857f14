"""
Load a preset, change it, run it
================================

Load the RRS preset, change a parameter in code, run it, and look at the result.
The engine is the scenario's ``solver.engine``: the compiled DOP853 engine unless
the scenario says ``scipy`` (``tw.run(scenario, engine="scipy")`` overrides it).

Run: ``python examples/quick_api.py [output-dir]``
"""

import sys

import tetherwing as tw

out = sys.argv[1] if len(sys.argv) > 1 else "example-output"

scenario = tw.load_preset("rrs").with_updates({"sets": 2, "schedule.beta1_deg": 60.0})
result = tw.run(scenario)                      # engine from solver.engine (compiled), exact energy metric

print("completed:", result.completed, "- engine:", result.engine)
print(f"average power, last set: {result.average_power('accurate'):.1f} W (accurate), "
      f"{result.average_power('thesis'):.1f} W (thesis metric)")
print(f"Loyd ratio: {result.loyd_ratio():.3f} of {result.loyd_limit_W:.0f} W")
print(f"tension range: {result.tension.min_N:.1f} N to {result.tension.max_N:.1f} N")

frame = result.to_pandas()                     # time series with units in the column names
print(frame[["t_s", "theta_deg", "length_m", "tension_N", "power_W"]].describe().loc[["min", "max"]])
paths = result.plot(out)                       # PNG figures
print(f"{len(paths)} figures in {out}")
overview = result.plot()                       # one overview Figure (shown in the documentation's gallery)
