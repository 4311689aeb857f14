"""How far the lumped quarter rule of the tether's drag is from the distributed cross-flow drag, on the presets.

Along a preset's own trajectory (run with the distributed drag, its default), the moment about the ground
station of the distributed drag (physics.tether_drag) is compared with what the lumped quarter rule would
put there at the same states: a drag 1/2 rho |v_a| v_a C_D,t d l / 4 at the wing along its apparent wind, whose
moment is l times its tangential component, and whose radial component (which a line cannot carry) is set
against the tension. Then the preset is run again with the lumped model, for its power.
"""

from __future__ import annotations

import math

import numpy as np

from ..physics.tether_drag import drag_moment
from ..scenario import load_preset
from ..simulation import run_scenario


def _moments(result, system):
    ts = result.timeseries
    taut = ts["slack"] < 0.5 if "slack" in ts else np.ones(ts["t_s"].size, dtype=bool)
    t = system.tether
    rho, d, cd = system.wind.density_kg_m3, t.diameter_m, t.drag_coefficient
    theta = ts["theta_rad"] - ts["wind_direction_rad"]
    wind, w, length, reel = ts["wind_speed_m_s"], ts["theta_dot_rad_s"], ts["length_m"], ts["reel_speed_m_s"]
    k = 0.5 * rho * d * cd
    distributed = np.array([k * drag_moment.py_func(-v * math.sin(th), om, l) for v, th, om, l in
                            zip(wind, theta, w, length)])
    # the apparent wind in the polar frame: v_a = V - (l' u_r + l theta' u_theta)
    va_r = wind * np.cos(theta) - reel
    va_t = -wind * np.sin(theta) - length * w
    speed = np.hypot(va_r, va_t)
    lumped = k * length * length / 4.0 * speed * va_t
    radial = k * length / 4.0 * speed * va_r
    return taut, distributed, lumped, radial, ts["tension_N"]


def comparison(name, sets=1):
    """{preset, moment error median and p90 [-], radial force over tension median and p90 [-], power distributed
    and lumped [W] (electrical where a winch is modelled)} for preset ``name`` over its first ``sets`` sets."""
    sc = load_preset(name).with_updates({"sets": sets})
    res = run_scenario(sc)
    system = sc.build().system
    taut, dist, lump, radial, tension = _moments(res, system)
    ok = taut & (np.abs(dist) > 1e-9 * np.max(np.abs(dist)))
    error = np.abs(lump[ok] / dist[ok] - 1.0)
    pull = tension > 1e-6 * np.max(tension)
    share = np.abs(radial[taut & pull] / tension[taut & pull])
    lumped = run_scenario(sc.with_updates({"tether.drag_model": "lumped"}), record=False)
    metric = res.net_power_metric
    return {"preset": name, "moment_error_median": float(np.median(error)),
            "moment_error_p90": float(np.percentile(error, 90)),
            "radial_over_tension_median": float(np.median(share)),
            "radial_over_tension_p90": float(np.percentile(share, 90)),
            "power_distributed_W": res.run_average_power(metric), "power_lumped_W": lumped.run_average_power(metric),
            "metric": metric}


def markdown(rows):
    def w(x):
        return "does not complete" if x is None else f"{x:.4g} W"

    lines = ["| preset | lumped moment against distributed, median / 90 % | lumped radial force over the tension, "
             "median / 90 % | power, distributed | power, lumped |", "| --- | --- | --- | --- | --- |"]
    for r in rows:
        lines.append(f"| `{r['preset']}` | {100 * r['moment_error_median']:.3g} % / {100 * r['moment_error_p90']:.3g} % | "
                     f"{100 * r['radial_over_tension_median']:.3g} % / {100 * r['radial_over_tension_p90']:.3g} % | "
                     f"{w(r['power_distributed_W'])} | {w(r['power_lumped_W'])} |")
    return "\n".join(lines)
