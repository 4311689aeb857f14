"""Chapter 4: the constant-length-reel-out (CLRS) and reel-in-reel-out (RRS) systems."""

from __future__ import annotations

import itertools

import numpy as np
import pandas as pd

from ..scenario import load_preset
from ..sweep.rows import result_row
from ..plotting.labels import symbol, text_label
from .common import Item, fmt_w, histories, lines_figure, pct, peak, run, scan

CLRS_KEYS = ("beta1_deg", "beta2_deg", "theta_switch_deg", "reel_speed2_m_s")
PUBLISHED_CLRS = {"beta1_deg": 69.0, "beta2_deg": 96.0, "theta_switch_deg": -34.0, "reel_speed2_m_s": 5.0}
HISTORY = ["beta", "length", "theta_dot_vs_length", "phase_plane", "power", "apparent_wind", "apparent_wind_vs_theta"]


def clrs_updates(point):
    """The CLRS return stroke mirrors the deploy stroke (section 4.2.2): the scenario derives what is unset."""
    return {**point, "beta3_deg": None, "beta4_deg": None, "reel_speed4_m_s": None}


def _grid_runs(points):
    """Average power of the CLRS at each point (mirrored return stroke); list of dicts."""
    from ..simulation import run_scenario
    base = load_preset("clrs")
    out = []
    for pt in points:
        row = result_row(run_scenario(base.with_updates(clrs_updates(pt)), record=False))
        out.append({**pt, **{c: row[c] for c in ("completed", "average_power_W", "failure_reason", "failure_phase")}})
    return out


def clrs_search(quick=False):
    """Nearest completing local maximum of the CLRS around the published Tables 4.1/4.2.

    A grid over beta1, beta2, theta_switch and the reel-out rate centred on the published
    values; among completed points, the local maxima (no completed grid neighbour higher);
    the one nearest the published point (in grid steps) is refined on a half-step grid.
    Returns (best point dict, coarse DataFrame, refined DataFrame).
    """
    steps = {"beta1_deg": 3.0, "beta2_deg": 2.0, "theta_switch_deg": 4.0, "reel_speed2_m_s": 0.5}
    half = {"beta1_deg": 3, "beta2_deg": 6, "theta_switch_deg": 3, "reel_speed2_m_s": 4}
    if quick:
        steps = {k: 2 * v for k, v in steps.items()}
        half = {"beta1_deg": 2, "beta2_deg": 3, "theta_switch_deg": 2, "reel_speed2_m_s": 2}
    axes = {k: PUBLISHED_CLRS[k] + steps[k] * np.arange(-half[k], half[k] + 1) for k in CLRS_KEYS}
    axes["reel_speed2_m_s"] = axes["reel_speed2_m_s"][axes["reel_speed2_m_s"] > 0]
    pts = [dict(zip(CLRS_KEYS, map(float, v))) for v in itertools.product(*(axes[k] for k in CLRS_KEYS))]
    coarse = pd.DataFrame(_grid_runs(pts))
    ok = coarse[coarse.completed.astype(bool)]
    if ok.empty:
        return None, coarse, pd.DataFrame()
    index = {tuple(r[k] for k in CLRS_KEYS): r.average_power_W for _, r in ok.iterrows()}
    maxima = []
    for key, power in index.items():
        higher = False
        for dim, k in enumerate(CLRS_KEYS):
            for sgn in (-1, 1):
                nb = list(key)
                nb[dim] = round(nb[dim] + sgn * steps[k], 9)
                if index.get(tuple(nb), -np.inf) > power:
                    higher = True
        if not higher:
            maxima.append(key)

    def distance(key):
        return sum(((v - PUBLISHED_CLRS[k]) / steps[k]) ** 2 for v, k in zip(key, CLRS_KEYS))

    near = min(maxima, key=lambda key: (distance(key), -index[key]))
    fine = [dict(zip(CLRS_KEYS, (c + d * steps[k] / 2 for c, d, k in zip(near, delta, CLRS_KEYS))))
            for delta in itertools.product((-1, 0, 1), repeat=4)]
    refined = pd.DataFrame(_grid_runs(fine))
    done = refined[refined.completed.astype(bool)]
    best = done.loc[done.average_power_W.idxmax()]
    return {k: float(best[k]) for k in CLRS_KEYS} | {"average_power_W": float(best.average_power_W)}, coarse, refined


def _tuned_preset_point():
    sc = load_preset("clrs-tuned")
    return {k: sc.get(k) for k in CLRS_KEYS}


def _quoted(key, x, power_W=None):
    """The thesis's quoted maximum of a scan of ``key``, for ``lines_figure(thesis=...)``."""
    unit = text_label(key).rsplit("[", 1)[1].rstrip("]")
    where = f"{x:g} {unit}".replace(" °", "°")
    if power_W is None:
        return (x, None, f"thesis: maximum at {where}")
    return (x, power_W, f"thesis: {fmt_w(power_W)} at {where}")


def clrs_items(ctx):
    out = []
    pub = run("clrs")
    f = pub.failure
    out.append(Item(
        "table-4.1-4.2", "Tables 4.1/4.2: CLRS with the published parameters",
        "beta1 = 69 deg, beta2 = 96 deg, theta_switch = -34 deg, reel-out 5 m/s, L0 = 200 m, V = 10 m/s: 530 W, "
        "steady after the second set",
        f"does not complete: {f.message} (t = {f.t_s:.2f} s, theta = {f.theta_deg:.2f} deg, l = {f.length_m:.1f} m)",
        "no average power", notes="Table 4.2 writes 'beta2 = beta4' and 'beta1 = -beta4'; Table 4.1 and section "
                                  "4.2.2 give beta3 = -beta1, beta4 = -beta2, which the preset uses."))

    best, coarse, refined = clrs_search(ctx.quick)
    ctx.save_csv(coarse, "clrs-search-coarse.csv")
    ctx.save_csv(refined, "clrs-search-refined.csv")
    shipped = _tuned_preset_point()
    tuned = run("clrs-tuned")
    same = best is not None and all(abs(best[k] - shipped[k]) < 1e-9 for k in CLRS_KEYS)
    frac = coarse.completed.mean()
    found = "none completes" if best is None else ", ".join(f"{k} = {best[k]:g}" for k in CLRS_KEYS) + \
        f": {fmt_w(best['average_power_W'])}"
    out.append(Item(
        "clrs-search", "CLRS: nearest completing local maximum around Tables 4.1/4.2",
        "the published point is a local maximum of 530 W",
        f"{100 * frac:.0f} % of {len(coarse)} grid points complete; nearest local maximum, refined: {found}; "
        f"shipped preset clrs-tuned: {fmt_w(tuned.average_power_W)}"
        + ("" if same else f" (this run's search {'differs' if best else 'found none'}: "
                           "the shipped preset comes from the full search)"),
        pct(tuned.average_power_W, 530.0), data=["clrs-search-coarse.csv", "clrs-search-refined.csv"],
        notes="Grid and rules in tetherwing.reproduce.chapter4.clrs_search; --quick uses a coarser grid."))

    hist = run("clrs-tuned", record=True)
    figs = histories(ctx, hist, "fig-4.5-4.13", HISTORY)
    segs = ", ".join(fmt_w(s.average_power_accurate_W) for s in hist.segments)
    out.append(Item(
        "fig-4.5-4.13", "Figs. 4.5-4.13: CLRS time histories, phase planes, power and relative velocity "
                        "(clrs-tuned, since the published parameters stall)",
        "five beta values per set; l between 200 and ~600 m; theta' within +-0.25 rad/s; a single large positive "
        "power spike at the start of the retraction (1.5e5 W); V_r up to ~70 m/s",
        f"set powers {segs}; l up to {np.max(hist.timeseries['length_m']):.0f} m; |theta'| up to "
        f"{np.max(np.abs(hist.timeseries['theta_dot_rad_s'])):.3f} rad/s; power {np.min(hist.timeseries['power_W']):.0f} "
        f"to {np.max(hist.timeseries['power_W']):.0f} W; V_r up to {np.max(hist.timeseries['apparent_wind_m_s']):.1f} m/s",
        figures=figs))

    base = {k: shipped[k] for k in CLRS_KEYS}
    # the thesis's quoted maxima (x, and the power where it quotes one), overlaid on the curves
    scans = (("4.14", "beta1_deg", np.arange(50.0, 90.01, ctx.n(1.0, 4.0)), "69 deg, 530 W; points only for 65-75 deg",
              (69.0, 530.0)),
             ("4.15", "theta_switch_deg", np.arange(-50.0, 50.01, ctx.n(2.0, 10.0)), "-34 deg", (-34.0, None)),
             ("4.16", "beta2_deg", np.arange(85.0, 110.01, ctx.n(0.5, 2.5)), "96 deg", (96.0, None)),
             ("4.17", "reel_speed2_m_s", np.arange(4.5, 6.51, ctx.n(0.1, 0.5)), "5 m/s", (5.0, None)))
    for fig_id, key, values, claim, (qx, qy) in scans:
        rows = _grid_runs([{**base, key: float(v)} for v in values])
        frame = pd.DataFrame(rows)
        name = f"fig-{fig_id}"
        ctx.save_csv(frame, name + ".csv")
        ctx.save_fig(lines_figure(frame, key, ["average_power_W"], ["accurate"], None,
                                  f"Fig. {fig_id}: CLRS, {text_label(key)} (others at clrs-tuned)",
                                  thesis=[_quoted(key, qx, qy)]), name + ".png")
        at, pk = peak(frame, key)
        n_ok = int(frame.completed.sum())
        out.append(Item(
            f"fig-{fig_id}", f"Fig. {fig_id}: CLRS sensitivity to {symbol(key, text=True)}",
            f"local maximum at {claim}",
            f"around clrs-tuned: {n_ok} of {len(frame)} values complete; peak {fmt_w(pk)} at {at}" if pk is not None
            else f"none of {len(frame)} values completes",
            figures=[name + ".png"], data=[name + ".csv"]))

    out.append(Item(
        "clrs-power", "Section 4.2.1: CLRS average power", "530 W at the local maximum of Table 4.2",
        f"published parameters: does not complete; clrs-tuned: {fmt_w(tuned.average_power_W)} (thesis metric "
        f"{fmt_w(tuned.average_power('thesis'))})", pct(tuned.average_power_W, 530.0)))
    return out


def rrs_items(ctx):
    out = []
    r = run("rrs", record=True)
    p, pth = r.average_power("accurate"), r.average_power("thesis")
    out.append(Item(
        "table-4.3-4.4", "Tables 4.3/4.4: RRS with the published parameters",
        "beta1 = 65 deg, beta2 = 96 deg, reel-in -12 m/s, reel-out 5 m/s, theta_switch = -45 deg, retraction "
        "-200 m/s: 1.05 kW after three sets",
        f"completes; set powers {', '.join(fmt_w(s.average_power_accurate_W) for s in r.segments)} (accurate), "
        f"{', '.join(fmt_w(s.average_power_thesis_W) for s in r.segments)} (thesis metric)",
        f"accurate {pct(p, 1050.0)}, thesis metric {pct(pth, 1050.0)}", metric="both"))
    figs = histories(ctx, r, "fig-4.20-4.25", HISTORY)
    out.append(Item(
        "fig-4.20-4.25", "Figs. 4.20-4.25: RRS time histories, phase plane, power",
        "l between ~180 and ~270 m; theta' between -0.4 and 0.3 rad/s; power spikes of ~1.5e5 W at the retractions; "
        "-8 kW to +2 kW otherwise; three cycles per set visible in the phase plane",
        f"l {np.min(r.timeseries['length_m']):.0f}-{np.max(r.timeseries['length_m']):.0f} m; theta' "
        f"{np.min(r.timeseries['theta_dot_rad_s']):.3f} to {np.max(r.timeseries['theta_dot_rad_s']):.3f} rad/s; "
        f"power {np.min(r.timeseries['power_W']):.0f} to {np.max(r.timeseries['power_W']):.0f} W",
        figures=figs, animations=[ctx.save_animation(r, "anim-rrs.html", "RRS (Tables 4.3/4.4): the first set")]))
    scans = (("4.26", "beta1_deg", np.arange(30.0, 90.01, ctx.n(1.0, 5.0)), {"beta3_deg": None}, "65 deg, 1.05 kW",
              (65.0, 1050.0)),
             ("4.27", "beta2_deg", np.arange(75.0, 110.01, ctx.n(0.5, 2.5)), {"beta4_deg": None}, "96 deg",
              (96.0, None)),
             ("4.28", "reel_in_m_s", np.arange(1.0, 20.01, ctx.n(0.5, 2.0)), {}, "12 m/s", (12.0, None)),
             ("4.29", "reel_speed2_m_s", np.arange(4.0, 7.01, ctx.n(0.1, 0.5)), {"reel_speed4_m_s": None}, "5 m/s",
              (5.0, None)),
             ("4.30", "theta_switch_deg", np.arange(-54.0, -40.0 + 1e-9, ctx.n(0.5, 2.0)), {}, "-45 deg",
              (-45.0, None)))
    for fig_id, key, values, mirror, claim, (qx, qy) in scans:
        name = f"fig-{fig_id}"
        if key == "reel_in_m_s":
            rows = []  # the return stroke reels in at the same rate (A.4.1): vary both
            for v in values:
                q = run("rrs", reel_speed1_m_s=-float(v), reel_speed3_m_s=-float(v))
                rows.append({"reel_in_m_s": float(v), "completed": q.completed,
                             "failure_reason": "" if q.failure is None else q.failure.reason,
                             "failure_stall": "" if q.failure is None or q.failure.stall is None else q.failure.stall,
                             "average_power_W": q.average_power("accurate"),
                             "average_power_thesis_W": q.average_power("thesis")})
            frame = pd.DataFrame(rows)
        else:
            frame = scan("rrs", key, values, mirror)
        ctx.save_csv(frame, name + ".csv")
        ctx.save_fig(lines_figure(frame, key, ["average_power_W", "average_power_thesis_W"],
                                  ["accurate", "thesis metric"], None, f"Fig. {fig_id}: RRS, {text_label(key)}",
                                  thesis=[_quoted(key, qx, qy)]), name + ".png")
        at, pk = peak(frame, key)
        at_th, pk_th = peak(frame, key, "average_power_thesis_W")
        out.append(Item(
            f"fig-{fig_id}", f"Fig. {fig_id}: RRS sensitivity to {symbol(key, text=True)}", f"local maximum at {claim}",
            f"{int(frame.completed.sum())} of {len(frame)} complete; accurate peak {fmt_w(pk)} at {at:g}; "
            f"thesis-metric peak {fmt_w(pk_th)} at {at_th:g}" if pk is not None else "none completes",
            figures=[name + ".png"], data=[name + ".csv"], metric="both"))
    clrs = run("clrs-tuned").average_power_W
    out.append(Item(
        "rrs-power", "Section 4.3.1: RRS average power and the comparison with the CLRS",
        "1.05 kW, '98 % more efficient' than the CLRS's 530 W",
        f"{fmt_w(p)} accurate, {fmt_w(pth)} thesis metric; against clrs-tuned ({fmt_w(clrs)}): "
        f"{100 * (p / clrs - 1):+.0f} % (accurate)", f"accurate {pct(p, 1050.0)}, thesis metric {pct(pth, 1050.0)}",
        metric="both"))
    return out
