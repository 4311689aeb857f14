"""Chapter 3: the half cycle of the tethered wing (reel in, then reel out)."""

from __future__ import annotations

import numpy as np

from ..scenario import load_preset
from .common import Item, ThetaDotReaches, fmt_w, histories, lines_figure, pct, phase_scan, run, state


def items(ctx):
    out = []
    built = load_preset("half-cycle").build()
    start = state(-70.0, 0.0, 5.0)
    betas = np.arange(0.0, 180.01, ctx.n(2.0, 10.0))
    frame = phase_scan(built.system, start, betas, [-1.0, -2.0, -3.0], ThetaDotReaches(1.5))
    frame["reel_in_m_s"] = -frame["reel_speed_m_s"]
    ctx.save_csv(frame, "fig-3.2-3.4.csv")
    names = []
    for col, ylab, fig_id in (("time_s", None, "3.2"), ("energy_J", None, "3.3"),
                              ("average_power_W", None, "3.4")):
        name = f"fig-{fig_id}.png"
        ctx.save_fig(lines_figure(frame, "beta_deg", [col], ["reel-in {:g} m/s"], ylab,
                                  f"Fig. {fig_id}: reel-in phase to θ̇ = 1.5 rad/s (l = 5 m, V∞ = 5 m/s)",
                                  group="reel_in_m_s"), name)
        names.append(name)
    ok = frame[frame["completed"].astype(bool)]
    small = ok[ok.beta_deg <= 40]
    out.append(Item(
        "fig-3.2-3.4", "Figs. 3.2-3.4: reel-in phase against beta for 1, 2, 3 m/s",
        "time 0.5-5 s, energy -25 to +5 J, average power -18 to +2 W over beta 0-180 deg; 'smaller beta values take "
        "up less time ... and also require less energy'",
        f"{len(ok)} of {len(frame)} points reach 1.5 rad/s; time {ok.time_s.min():.2f}-{ok.time_s.max():.2f} s, "
        f"energy {ok.energy_J.min():.1f} to {ok.energy_J.max():.1f} J, power {ok.average_power_W.min():.1f} to "
        f"{ok.average_power_W.max():.1f} W; for beta <= 40 deg: {small.time_s.min():.2f}-{small.time_s.max():.2f} s",
        notes="Points that do not reach 1.5 rad/s end by tether_length (reeled in to 1 cm) or a stall.",
        figures=names, data=["fig-3.2-3.4.csv"]))

    half = run("half-cycle", record=True)
    figs = histories(ctx, half, "fig-3.5-3.6", ["power", "tension"])
    ph = half.phases
    out.append(Item(
        "fig-3.5-3.6", "Figs. 3.5-3.6: instantaneous power and tension over the half cycle",
        "power consumed while reeling in, generated while reeling out; tension proportional to the power while "
        "reeling out",
        f"reel-in {ph[0].energy_J:.2f} J in {ph[0].duration_s:.2f} s, reel-out {ph[1].energy_J:.2f} J in "
        f"{ph[1].duration_s:.2f} s; tension {half.tension.min_N:.2f} to {half.tension.max_N:.2f} N",
        figures=figs))
    p = half.average_power_W
    out.append(Item(
        "half-cycle", "Section 3.1.3: half-cycle average power",
        "5.29 W (beta1, beta2 and the reel rates not published)",
        f"{fmt_w(p)} (thesis metric {fmt_w(half.average_power('thesis'))}) with beta1 = "
        f"{ph[0].beta_deg:g} deg at {ph[0].reel_speed_m_s:g} m/s and beta2 = {ph[1].beta_deg:g} deg at "
        f"{ph[1].reel_speed_m_s:g} m/s from scripts/search_half_cycle.py", pct(p, 5.29),
        notes="The open parameters come from a documented search (preset notes); with other choices the thesis "
              "says 5-10 W."))
    return out
