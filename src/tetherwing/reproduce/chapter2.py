"""Chapter 2: the rigid boom with fixed and variable bridle angles."""

from __future__ import annotations

import numpy as np
import pandas as pd
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from ..physics import kite_torque
from ..plotting import bridle_table_figure
from ..scenario import load_preset
from .common import Item, axis_label, fmt_w, histories, lines_figure, pct, peak, run, scan


def items(ctx):
    out = []
    fixed = run("boom-fixed")
    var = run("boom-variable")
    sc = load_preset("boom-fixed")
    out.append(Item(
        "table-2.1-2.2", "Tables 2.1 and 2.2: rigid-boom parameters",
        "m = 2.25 kg, m_b = 15 kg, l_b = 100 m, b = 0.375 m, c = 0.13 m, V = 10 m/s, k_gen = 4800 N m s "
        "(fixed) and 4700 N m s (variable), theta_start = -50 deg, theta_end = 50 deg, beta_fixed = 52 deg",
        f"presets boom-fixed and boom-variable use these numbers as published (wing {sc.get('wing.mass_kg')} kg, "
        f"boom {sc.get('boom.length_m')} m); average power {fmt_w(fixed.average_power_W)} and "
        f"{fmt_w(var.average_power_W)}",
        "identical inputs"))

    betas = np.arange(30.0, 90.01, ctx.n(1.0, 3.0))
    f25 = scan("boom-fixed", "beta_deg", betas, {"cycles": ctx.n(4, 2)})
    b, p = peak(f25, "beta_deg")
    failing = f25.loc[~f25["completed"].astype(bool), "beta_deg"]
    ctx.save_csv(f25, "fig-2.5.csv")
    ctx.save_fig(lines_figure(f25, "beta_deg", ["average_power_W", "average_power_thesis_W"],
                              ["accurate", "thesis metric"], None,
                              "Fig. 2.5: average power against β, k_gen = 4800 N m s",
                              thesis=[(52.0, 5.8, "thesis: peak 5.8 W at 52°")]), "fig-2.5.png")
    out.append(Item(
        "fig-2.5", "Fig. 2.5: average power against beta (k_gen = 4800 N m s)",
        "beta 30-90 deg, peak 5.8 W at 52 deg; 'At beta <= 48 the system failed to complete one cycle'",
        f"peak {fmt_w(p)} at {b:g} deg; does not complete a cycle for beta = {_ranges(failing, betas[1] - betas[0])} deg", f"peak power {pct(p, 5.8)}",
        figures=["fig-2.5.png"], data=["fig-2.5.csv"]))

    out.append(_kgen_item(ctx, "boom-fixed", "2.6", np.arange(0.0, 9000.1, ctx.n(100.0, 500.0)), ctx.n(4, 2),
                          "average power against k_gen (beta = 52 deg)",
                          "k_gen 0-9000 N m s, peak at 4800 N m s (5.8 W); flatter above the peak than below", 4800.0, 5.8))

    long_fixed = run("boom-fixed", record=True, cycles=5)
    figs = histories(ctx, long_fixed, "fig-2.7-2.8", ["theta", "theta_dot", "phase_plane"])
    tdot = float(np.max(np.abs(long_fixed.timeseries["theta_dot_rad_s"])))
    ctx.save_csv(long_fixed.to_pandas()[["t_s", "theta_deg", "theta_dot_rad_s"]], "fig-2.7-2.8.csv")
    out.append(Item(
        "fig-2.7-2.8", "Figs. 2.7-2.8: fixed-beta time histories and phase plane",
        "periodic motion after a transient over 0-600 s; theta between -50 and 50 deg; theta' axis +-0.05 rad/s "
        "in Fig. 2.7b but +-3 rad/s in Fig. 2.8",
        f"periodic after the first cycle (cycle powers {_powers(long_fixed)}); max |theta'| = {tdot:.4f} rad/s, "
        "which fits Fig. 2.7b's axis, not Fig. 2.8's", figures=figs, data=["fig-2.7-2.8.csv"],
        animations=[ctx.save_animation(long_fixed, "anim-boom-fixed.html",
                                       "Rigid boom, fixed beta = 52 deg: the start and the first cycle")]))

    long_var = run("boom-variable", record=True, cycles=5)
    out.append(_torque_item(ctx))
    out.append(_table_item(ctx, float(np.max(np.abs(long_var.timeseries["theta_dot_rad_s"])))))

    figs = histories(ctx, long_var, "fig-2.12-2.14", ["theta", "theta_dot", "beta", "phase_plane"])
    bdeg = long_var.timeseries["beta_deg"]
    out.append(Item(
        "fig-2.12-2.14", "Figs. 2.12-2.14: variable-beta time histories, beta(t), phase plane",
        "periodic over 0-500 s; beta between 50 and 350 deg (i.e. -10 to 90 deg on the deploy, wrapped on the "
        "return); theta' within +-0.05 rad/s",
        f"periodic (cycle powers {_powers(long_var)}); beta from {np.min(bdeg):.0f} to {np.max(bdeg):.0f} deg "
        f"(in (-180, 180]), max |theta'| = {np.max(np.abs(long_var.timeseries['theta_dot_rad_s'])):.4f} rad/s",
        figures=figs))

    out.append(_kgen_item(ctx, "boom-variable", "2.15", np.arange(1000.0, 10000.1, ctx.n(250.0, 1500.0)),
                          ctx.n(3, 2), "variable beta, average power against k_gen",
                          "k_gen 0-10000 N m s, optimum 4700 N m s, 7.6 W", 4700.0, 7.6))

    pf, pv = fixed.average_power_W, var.average_power_W
    out.append(Item(
        "boom-comparison", "Fixed against variable bridle angle (section 2.4, chapter 5)",
        "5.8 W fixed, 7.6 W (section 2.4) or 7.7 W (abstract, chapter 5) variable: +30 % (chapter 5) or +31 % "
        "(section 2.4)",
        f"{fmt_w(pf)} fixed, {fmt_w(pv)} variable: {100 * (pv / pf - 1):+.0f} %",
        f"fixed {pct(pf, 5.8)}, variable {pct(pv, 7.6)}",
        notes="See the discrepancy section: the variable-beta result depends on the table (grid, range, arm)."))
    return out


def _kgen_item(ctx, preset, fig_id, ks, cycles, title, thesis, thesis_k, thesis_p=None):
    """A scan of the generator constant (Figs. 2.6 and 2.15)."""
    frame = scan(preset, "generator_constant_N_m_s", ks, {"cycles": cycles})
    k, pk = peak(frame, "generator_constant_N_m_s")
    name = f"fig-{fig_id}"
    ctx.save_csv(frame, name + ".csv")
    quoted = [(thesis_k, thesis_p, f"thesis: peak {thesis_p:g} W at {thesis_k:g} N m s")] if thesis_p else \
        [(thesis_k, None, f"thesis: peak at {thesis_k:g} N m s")]
    ctx.save_fig(lines_figure(frame, "generator_constant_N_m_s", ["average_power_W"], ["accurate"], None,
                              f"Fig. {fig_id}: {title}", thesis=quoted), name + ".png")
    return Item(name, f"Fig. {fig_id}: {title}", thesis, f"peak {fmt_w(pk)} at k_gen = {k:g} N m s",
                f"peak location {k - thesis_k:+g} N m s", figures=[name + ".png"], data=[name + ".csv"])


def _ranges(values, step):
    """'30-48, 86-90' for the failing grid values (contiguous runs)."""
    v = sorted(float(x) for x in values)
    if not v:
        return "none"
    runs = [[v[0], v[0]]]
    for x in v[1:]:
        if x - runs[-1][1] <= step * 1.01:
            runs[-1][1] = x
        else:
            runs.append([x, x])
    return ", ".join(f"{a:g}" if a == b else f"{a:g}-{b:g}" for a, b in runs)


def _powers(result):
    return ", ".join(f"{s.average_power_accurate_W:.4g}" for s in result.segments if s.completed) + " W"


def _torque_item(ctx):
    built = load_preset("boom-fixed").build()
    s = built.system
    pol = s.wing.polar
    betas = np.radians(np.arange(0.0, 360.01, 0.5))
    rows = []
    for arm in (100.0, 5.0):
        for b in betas:
            tau = kite_torque(0.0, 0.0, b, arm, s.wind.speed_m_s, s.wind.density_kg_m3, s.wing.area_m2,
                              s.wing.aspect_ratio, s.wing.span_efficiency, s.wing.lift_factor, pol.alpha_rad, pol.cl,
                              pol.cd)
            rows.append({"arm_m": arm, "beta_deg": np.degrees(b), "torque_N_m": tau, "completed": True})
    frame = pd.DataFrame(rows)
    ctx.save_csv(frame, "fig-2.9.csv")
    fig = Figure(figsize=(6.4, 4.2))
    FigureCanvasAgg(fig)
    ax = fig.add_subplot()
    for arm, part in frame.groupby("arm_m"):
        ax.plot(part["beta_deg"], part["torque_N_m"], lw=1, label=f"arm {arm:g} m")
    ax.set_xlabel(axis_label("beta_deg"))
    ax.set_ylabel(r"torque $\tau_{kite}$ [N m]")
    ax.set_title("Fig. 2.9: torque against beta at theta = 0, theta' = 0", fontsize=9)
    ax.legend(fontsize=8)
    ax.grid(True, alpha=0.3)
    fig.tight_layout()
    ctx.save_fig(fig, "fig-2.9.png")
    t100 = frame[frame.arm_m == 100.0]["torque_N_m"]
    t5 = frame[frame.arm_m == 5.0]
    best5 = t5.loc[t5["torque_N_m"].idxmax()]
    return Item(
        "fig-2.9", "Fig. 2.9: torque against beta at theta = 0, theta' = 0",
        "torque between about -15 and +15 N m over beta 0-360 deg; the best beta is stored as the optimum",
        f"with the 100 m boom of Table 2.1: {t100.min():.1f} to {t100.max():.1f} N m; with a 5 m arm: "
        f"{t5['torque_N_m'].min():.2f} to {t5['torque_N_m'].max():.2f} N m, best beta {best5['beta_deg']:g} deg",
        "the thesis's figure matches a 5 m arm (the 'l_init = 100 % 5m' comment of A.1.1), not the 100 m boom",
        figures=["fig-2.9.png"], data=["fig-2.9.csv"])


def _table_item(ctx, max_theta_dot):
    thesis_like = load_preset("boom-variable").with_updates({
        "table_arm_m": 5.0, "table_theta_dot_min_rad_s": 0.0, "table_theta_dot_max_rad_s": 3.0,
        "table_theta_dot_points": ctx.n(61, 16), "table_theta_points": ctx.n(181, 37)}).build()
    law = thesis_like.schedule.phases[0].bridle
    table = law.table(thesis_like.system)
    ctx.save_csv(table.to_frame(), "fig-2.10-2.11-thesis-axes.csv")
    ctx.save_fig(bridle_table_figure(table), "fig-2.10-2.11-thesis-axes.png")
    ours = load_preset("boom-variable").build()
    t2 = ours.schedule.phases[0].bridle.table(ours.system)
    ctx.save_csv(t2.to_frame(), "fig-2.10-2.11-boom.csv")
    ctx.save_fig(bridle_table_figure(t2), "fig-2.10-2.11-boom.png")
    hi = np.degrees(table.beta_rad[:, -1])
    return Item(
        "fig-2.10-2.11", "Figs. 2.10-2.11: torque-maximising beta(theta, theta')",
        "surface and contours over theta -90..90 deg, theta' 0-3 rad/s; 'at slightly larger angular velocities "
        "the optimum beta angle is around 90 deg'",
        f"on the thesis's axes (5 m arm): beta* at theta' = 3 rad/s spans {hi.min():.0f} to {hi.max():.0f} deg "
        f"(median {np.median(hi):.0f}); the 100 m boom's motion only reaches |theta'| = {max_theta_dot:.3f} rad/s, "
        "inside the preset's table (|theta'| <= 0.1 rad/s)",
        figures=["fig-2.10-2.11-thesis-axes.png", "fig-2.10-2.11-boom.png"],
        data=["fig-2.10-2.11-thesis-axes.csv", "fig-2.10-2.11-boom.csv"])
