"""Appendix B.2: the per-phase parameter searches (Figs. B.1-B.17, initial conditions of Tables B.2-B.7)."""

from __future__ import annotations

import numpy as np

from ..scenario import load_preset
from .common import Item, ThetaReaches, lines_figure, phase_scan, rad, run, state


def _best(frame, column, largest=True):
    ok = frame[frame.completed.astype(bool)]
    if ok.empty:
        return None
    return ok.loc[ok[column].idxmax() if largest else ok[column].idxmin()]


def _scan_item(ctx, fig_id, title, thesis, system, start, betas, speeds, end, x_label=None, ours_fn=None,
               columns=(("average_power_W", None), ("time_s", None), ("theta_dot_end_rad_s", None))):
    frame = phase_scan(system, start, betas, speeds, end)
    name = f"fig-{fig_id}"
    ctx.save_csv(frame, name + ".csv")
    figs = []
    for col, ylabel in columns:
        f = f"{name}-{col}.png"
        ctx.save_fig(lines_figure(frame, "beta_deg", [col], ["reel speed {:g} m/s"], ylabel, f"Fig. {fig_id}: {title}",
                                  x_label, group="reel_speed_m_s"), f)
        figs.append(f)
    return Item(f"fig-{fig_id}", f"Fig. {fig_id}: {title}", thesis, ours_fn(frame), figures=figs, data=[name + ".csv"])


def items(ctx):
    out = []
    system = load_preset("clrs").build().system
    step = ctx.n(2.0, 10.0)

    def b1_ours(frame):
        fast = _best(frame, "time_s", largest=False)
        quick = _best(frame, "theta_dot_end_rad_s")
        at80 = frame[np.isclose(frame.beta_deg, 80.0)]
        s80 = "" if at80.empty else (f"; at 80 deg: {at80.time_s.iloc[0]:.1f} s, "
                                     f"{at80.theta_dot_end_rad_s.iloc[0]:.3f} rad/s")
        return (f"{int(frame.completed.sum())} of {len(frame)} complete; fastest at {fast.beta_deg:g} deg "
                f"({fast.time_s:.1f} s), highest end theta' {quick.theta_dot_end_rad_s:.3f} rad/s at "
                f"{quick.beta_deg:g} deg{s80}")
    out.append(_scan_item(ctx, "B.1", "CLRS phase 1 (constant length) from Table B.2 to theta = -10 deg",
                          "beta 0-180 deg; near 80 deg theta' at the end is high (about 0.2 rad/s) and the phase is "
                          "quickest: beta = 80 deg chosen", system, state(-55.0, 0.0, 200.0),
                          np.arange(0.0, 180.01, step), [0.0], ThetaReaches(rad(-10.0)), ours_fn=b1_ours,
                          columns=(("time_s", None), ("theta_dot_end_rad_s", None))))

    def b2_ours(frame):
        b = _best(frame, "average_power_W")
        return (f"{int(frame.completed.sum())} of {len(frame)} complete; best {b.average_power_W:.0f} W at "
                f"{b.beta_deg:g} deg and {b.reel_speed_m_s:g} m/s" if b is not None else "none completes")
    out.append(_scan_item(ctx, "B.2-B.4", "CLRS phase 2 (reel-out) from Table B.3 to theta = 55 deg",
                          "beta 1-180 deg x reel-out 1-25 m/s: average power highest around 98 deg and 4 m/s; peaks "
                          "between 90 and 98 deg", system, state(-10.0, 0.2, 200.0),
                          np.arange(1.0, 180.01, step), np.arange(1.0, 25.01, ctx.n(1.0, 4.0)),
                          ThetaReaches(rad(55.0)), ours_fn=b2_ours))

    def b5_ours(frame):
        fast = _best(frame, "time_s", largest=False)
        neg = _best(frame, "theta_dot_end_rad_s", largest=False)
        return (f"{int(frame.completed.sum())} of {len(frame)} complete; fastest at {fast.beta_deg:g} deg "
                f"({fast.time_s:.1f} s); most negative end theta' {neg.theta_dot_end_rad_s:.3f} rad/s at "
                f"{neg.beta_deg:g} deg" if fast is not None else "none completes")
    out.append(_scan_item(ctx, "B.5", "CLRS phase 3 (constant length) from Table B.4 to theta = 10 deg",
                          "fastest at -69 deg; theta' = -0.2 rad/s at the end for -81 deg; -80 deg chosen",
                          system, state(55.0, 0.2, 220.0), np.arange(-180.0, 0.01, step), [0.0],
                          ThetaReaches(rad(10.0)), ours_fn=b5_ours,
                          columns=(("time_s", None), ("theta_dot_end_rad_s", None))))
    out.append(_scan_item(ctx, "B.6-B.8", "CLRS phase 4 (reel-out) from Table B.5 to theta = -55 deg",
                          "beta -98 deg and reel-out 4 m/s maximise the average power (Table B.5 gives theta = 55 deg, "
                          "though phase 4 starts at theta_switch2 = 10 deg)", system, state(55.0, -0.2, 220.0),
                          np.arange(-180.0, 0.01, step), np.arange(1.0, 10.01, ctx.n(1.0, 3.0)),
                          ThetaReaches(rad(-55.0)), ours_fn=b2_ours))

    def b9_ours(frame):
        near55 = frame.beta_deg.iloc[(frame.beta_deg.abs() - 55.0).abs().argmin()]
        at = frame[np.isclose(frame.beta_deg, near55) & np.isclose(frame.reel_speed_m_s, -2.0)]
        cheap = _best(frame, "average_power_W")
        s = "" if at.empty else (f"; at {at.beta_deg.iloc[0]:g} deg and -2 m/s: {at.average_power_W.iloc[0]:.1f} W "
                                 f"for {at.time_s.iloc[0]:.2f} s")
        return (f"{int(frame.completed.sum())} of {len(frame)} complete; least power used {cheap.average_power_W:.1f} W at "
                f"{cheap.beta_deg:g} deg, {cheap.reel_speed_m_s:g} m/s{s}")
    out.append(_scan_item(ctx, "B.9-B.10", "RRS phase 1 (reel-in) from Table B.6 to theta = -45 deg",
                          "optimum beta between 50 and 60 deg; beta = 55 deg at -2 m/s uses -18 W for about 3 s",
                          system, state(-55.0, 0.0, 200.0), np.arange(0.0, 180.01, step),
                          -np.arange(1.0, 10.01, ctx.n(1.0, 3.0)), ThetaReaches(rad(-45.0)), ours_fn=b9_ours))
    out.append(_scan_item(ctx, "B.11-B.13", "RRS phase 2 (reel-out) from Table B.7 to theta = 55 deg",
                          "best average power around 94 deg at 5 m/s; 92 deg at 5 m/s chosen (Table B.7 gives "
                          "theta = -10 deg, though phase 2 starts at theta_switch = -45 deg)", system,
                          state(-10.0, 0.09, 200.0), np.arange(0.0, 180.01, step), np.arange(1.0, 10.01, ctx.n(1.0, 3.0)),
                          ThetaReaches(rad(55.0)), ours_fn=b2_ours))
    rrs = run("rrs")
    p2, p3 = rrs.phases[1], rrs.phases[2]
    out.append(_scan_item(ctx, "B.14-B.15", "RRS phase 3 (reel-in) from the end of phase 2 to theta = 45 deg",
                          f"initial state not tabulated ('the final theta' at the end of the second phase was 0.2 "
                          f"rad/s'); here the RRS run's own: theta' = {p2.theta_dot_end_rad_s:.3f} rad/s, "
                          f"l = {p2.length_end_m:.1f} m", system,
                          state(p2.theta_end_deg, p2.theta_dot_end_rad_s, p2.length_end_m),
                          np.arange(-180.0, 0.01, step), -np.arange(1.0, 10.01, ctx.n(1.0, 3.0)),
                          ThetaReaches(rad(45.0)), ours_fn=b9_ours))
    out.append(_scan_item(ctx, "B.16-B.17", "RRS phase 4 (reel-out) from the end of phase 3 to theta = -55 deg",
                          "maximum average power at 5 m/s and 96 deg (beta4 = -96 deg)", system,
                          state(p3.theta_end_deg, p3.theta_dot_end_rad_s, p3.length_end_m),
                          np.arange(-180.0, 0.01, step), np.arange(1.0, 10.01, ctx.n(1.0, 3.0)),
                          ThetaReaches(rad(-55.0)), ours_fn=b2_ours))
    return out
