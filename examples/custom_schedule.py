"""
A system and a schedule built in Python
=======================================

Build a system and a schedule in Python, without a scenario file.

A tethered wing that reels out at a constant bridle angle from theta = -45 deg
until theta = 40 deg, then reels in until the tether is back at 180 m.

Run: ``python examples/custom_schedule.py``
"""

import math

import tetherwing as tw
from tetherwing.control import Segment

polar = tw.builtin_polar()                      # Table B.1, NACA 0015
wing = tw.Wing(mass_kg=1.0, span_m=1.0, chord_m=1 / 6, polar=polar)
system = tw.TetheredWing(wing, tw.Wind(speed_m_s=10.0))

phases = (
    tw.Phase("reel-out", tw.FixedBridle(math.radians(96)), tw.ThetaReaches(math.radians(40)), reel_speed_m_s=5.0),
    tw.Phase("reel-in", tw.FixedBridle(0.0), tw.LengthReaches(180.0), reel_speed_m_s=-20.0),
)
schedule = tw.Schedule("custom", phases, (Segment("cycle", 1, 0, 1),))
start = tw.InitialState(theta_rad=math.radians(-45), theta_dot_rad_s=0.22, length_m=180.0)

result = tw.simulate(system, schedule, start, solver=tw.SolverOptions(rtol=1e-9, atol=1e-9))
print("completed:", result.completed, "-", result.failure.message if result.failure else "ok")
for ph in result.phases:
    print(f"{ph.name:9s} {ph.duration_s:8.3f} s {ph.energy_J:10.1f} J  ends at theta = {ph.theta_end_deg:.2f} deg, "
          f"l = {ph.length_end_m:.2f} m")
if result.completed:
    print(f"average power: {result.average_power_W:.1f} W")
overview = result.plot()                        # one overview Figure (shown in the documentation's gallery)
