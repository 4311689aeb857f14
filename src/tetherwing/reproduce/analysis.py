"""Why the numbers differ from the thesis: quantified, one cause at a time."""

from __future__ import annotations

import dataclasses

import numpy as np

from ..models import Polar
from ..scenario import load_preset
from ..simulation import simulate
from .common import ENGINE, fmt_w, pct, run


def _with_polar(preset, polar, **updates):
    sc = load_preset(preset).with_updates(updates) if updates else load_preset(preset)
    b = sc.build()
    wing = dataclasses.replace(b.system.wing, polar=polar)
    system = dataclasses.replace(b.system, wing=wing)
    return simulate(system, b.schedule, b.initial, engine=ENGINE, solver=b.solver, record=False)


def shifted_polar(base):
    """Table B.1's 'CL'/'CD' columns: cl/cd one row later, the 360 deg row closed onto the 0 deg row."""
    cl = np.concatenate([base.cl[1:], base.cl[1:2]])
    cd = np.concatenate([base.cd[1:], base.cd[1:2]])
    cl[-1], cd[-1] = cl[0], cd[0]
    return Polar(base.alpha_rad, cl, cd, name="table-b1-CL-CD-columns", source="Table B.1 CL/CD columns")


def retraction_gap(result):
    """(thesis-metric minus exact energy of the last set's retraction [J], its first output interval [s])."""
    retr = [p for p in result.phases if "retraction" in p.name][-1]
    return retr.energy_thesis_J - retr.energy_J, (result.solver["thesis_t_final_s"] - retr.t_start_s) / \
        (result.solver["thesis_samples"] - 1)


def table_variants():
    """Average power of boom-variable with different beta* tables: [(label, W)]."""
    variants = (("preset: 100 m boom, theta' -0.1..0.1 rad/s, 201 nodes", {}),
                ("100 m boom, theta' -0.1..0.1 rad/s, 51 nodes", {"table_theta_dot_points": 51}),
                ("100 m boom, theta' 0..3 rad/s, 31 nodes (the thesis's axes)",
                 {"table_theta_dot_min_rad_s": 0.0, "table_theta_dot_max_rad_s": 3.0, "table_theta_dot_points": 31}),
                ("5 m arm, theta' 0..3 rad/s, 31 nodes (Figs. 2.9-2.11)",
                 {"table_arm_m": 5.0, "table_theta_dot_min_rad_s": 0.0, "table_theta_dot_max_rad_s": 3.0,
                  "table_theta_dot_points": 31}))
    return [(label, run("boom-variable", **upd).average_power_W) for label, upd in variants]


def sections(ctx):
    """[(title, markdown paragraph or table)]"""
    out = []
    base = load_preset("rrs").build().system.wing.polar

    # --- RRS: the two metrics, phase by phase -------------------------------------------------------
    r = run("rrs")
    last = r.segments[-1]
    parts = [p for p in r.phases if p.set == last.index]
    by = {}
    for p in parts:
        kind = p.name.split("(")[1].rstrip(")")
        a, t = by.get(kind, (0.0, 0.0))
        by[kind] = (a + p.energy_J, t + p.energy_thesis_J)
    rows = ["| phases of set 3 | energy, accurate [J] | energy, thesis metric [J] | difference [J] |",
            "| --- | --- | --- | --- |"]
    for kind, (a, t) in by.items():
        rows.append(f"| {kind} | {a:.0f} | {t:.0f} | {t - a:+.0f} |")
    retr = [p for p in parts if "retraction" in p.name][0]
    gap, interval = retraction_gap(r)
    n7 = {n: run("rrs", thesis_samples=n).average_power("thesis") for n in (3500, 7000, 14000, 70000)}
    text = (f"RRS, set 3: accurate {fmt_w(last.average_power_accurate_W)}, thesis metric "
            f"{fmt_w(last.average_power_thesis_W)} over {last.duration_s:.2f} s. Almost all of the difference is the "
            f"retraction ({gap:+.0f} J; the whole set differs by {last.energy_thesis_J - last.energy_J:+.0f} J): it lasts "
            f"{retr.duration_s:.3f} s, but the thesis metric's first output interval in it is {interval:.3f} s long "
            f"and starts on the instant when the tether pushes hardest (T = {retr.tension_min_N:.0f} N at "
            f"l' = -200 m/s, so P = T l' = {-200 * retr.tension_min_N:.0f} W), which the trapezoidal rule weights by "
            f"half that interval (Figs. 4.9 and 4.23 show it as the single spike). The "
            f"thesis metric also depends on where its fixed grid falls: N = "
            + ", ".join(f"{n}: {fmt_w(v)}" for n, v in n7.items())
            + f" (the exact energy does not): the published 1.05 kW is within reach of this metric on a coarser "
              f"grid ({pct(n7[3500], 1050.0)} at N = 3500), not of the exact energy.\n\n" + "\n".join(rows))
    out.append(("RRS: exact energy against the thesis's trapezoidal rule", text))

    # --- negative tension ------------------------------------------------------------------------------
    rows = ["| set | retraction: time with T < 0 [s] | most negative T [N] |", "| --- | --- | --- |"]
    for p in [p for p in r.phases if "retraction" in p.name]:
        rows.append(f"| {p.set} | {p.negative_tension_s:.4f} | {p.tension_min_N:.1f} |")
    out.append(("The tether pushes during the fast retraction",
                "The model has no slack tether: at the start of each -200 m/s retraction the wing, still swinging "
                "across the wind, is pushed back along the tether. tetherwing keeps the model and flags it "
                f"(RRS total {r.tension.negative_duration_s:.4f} s, down to {r.tension.min_N:.1f} N):\n\n" + "\n".join(rows)))

    # --- polar and coefficient variants ----------------------------------------------------------------
    shifted = shifted_polar(base)
    rows = ["| variant | boom-fixed | boom-variable | rrs (accurate) | rrs (thesis metric) |",
            "| --- | --- | --- | --- | --- |"]

    def line(label, fixed, var, rr):
        rows.append(f"| {label} | {fmt_w(fixed.average_power_W)} | {fmt_w(var.average_power_W)} | "
                    f"{fmt_w(rr.average_power_W)} | {fmt_w(rr.average_power('thesis'))} |")
    line("as the Appendix A code: cl, cd + induced drag", run("boom-fixed"), run("boom-variable"), r)
    line("Table B.1's CL/CD columns (cl, cd one row later)", _with_polar("boom-fixed", shifted),
         _with_polar("boom-variable", shifted), _with_polar("rrs", shifted))
    line("lift-slope correction of Eqs. 2.9-2.10 on", run("boom-fixed", lift_slope_correction=True),
         run("boom-variable", lift_slope_correction=True), run("rrs", lift_slope_correction=True))
    line("span efficiency e = 1", run("boom-fixed", span_efficiency=1.0), run("boom-variable", span_efficiency=1.0),
         run("rrs", span_efficiency=1.0))
    out.append(("Ambiguities in the source: which polar columns and corrections",
                "Table B.1 prints 2D and '3D' columns, the code reads columns 5 and 4 of a spreadsheet laid out "
                "differently, and Eqs. 2.9-2.10 give a lift-slope correction the code does not use. None of these "
                "variants reaches the published numbers (5.8 W, 7.6 W, 1.05 kW):\n\n" + "\n".join(rows)))

    # --- the variable-beta table -----------------------------------------------------------------------
    rows = ["| table of beta* | average power |", "| --- | --- |"]
    for label, power in table_variants():
        rows.append(f"| {label} | {fmt_w(power)} |")
    wmax = float(np.max(np.abs(run("boom-variable", record=True).timeseries["theta_dot_rad_s"])))
    out.append(("The variable-beta result depends on its table",
                "The thesis loads its optimum-beta tables from .mat files it does not print; its Figs. 2.9-2.11 span "
                "theta' 0-3 rad/s with torques of +-15 N m, which fits a 5 m arm (A.1.1's comment 'l_init = 100 % 5m'), "
                f"while the 100 m boom never exceeds {wmax:.3f} rad/s. The same law on different tables:\n\n"
                + "\n".join(rows)))

    # --- CLRS ---------------------------------------------------------------------------------------------
    c = run("clrs")
    t = run("clrs-tuned")
    out.append(("CLRS: the published parameters stall",
                f"With Tables 4.1/4.2 the first reel-out phase stalls ({c.failure.message}). Two degrees less on "
                f"beta2 (94 instead of 96) completes and is the nearest local maximum: {fmt_w(t.average_power_W)} "
                f"accurate, {fmt_w(t.average_power('thesis'))} with the thesis metric, against 530 W published "
                f"({pct(t.average_power('thesis'), 530.0)} by the thesis metric). The stroke is sensitive: the thesis "
                "itself says one set completes only for 65 <= beta1 <= 75 deg."))

    # --- rigid boom fixed ------------------------------------------------------------------------------
    f = run("boom-fixed")
    first = f.segments[0]
    wrong = first.energy_J / first.t_end_s
    out.append(("Rigid boom, fixed beta: 5.38 W against 5.8 W",
                f"Both metrics agree ({fmt_w(f.average_power('accurate'))}, {fmt_w(f.average_power('thesis'))}), so "
                "sampling is not the cause at this slow motion (cycles of ~113 s against output steps of 0.22 s). "
                "The polar variants above move it by less than the gap. A.1.1 divides the first cycle's energy by "
                f"the absolute end time instead of the cycle's duration ({fmt_w(wrong)} for cycle 1 against "
                f"{fmt_w(first.average_power_accurate_W)}); the thesis reports steady cycles, where that slip does not "
                "act. The remaining -7 % is unexplained by anything the thesis prints."))

    # --- inconsistencies -------------------------------------------------------------------------------
    out.append(("Inconsistencies inside the thesis", "\n".join([
        "- Table 4.2 prints 'beta1 = -beta4' and 'beta2 = beta4'; Table 4.1 and section 4.2.2 have beta3 = -beta1, "
        "beta4 = -beta2.",
        "- The RRS text of B.2 picks beta1 = 55 deg at -2 m/s and beta2 = 92 deg; Table 4.4 has 65 deg, -12 m/s, 96 deg.",
        "- Table B.5 starts phase 4 at theta = 55 deg (phase 4 starts at theta_switch2 = 10 deg); Table B.7 starts "
        "phase 2 at -10 deg (it starts at theta_switch = -45 deg); Table B.4 is titled 'second phase' for phase 3.",
        "- Fig. 2.7b's theta' axis is +-0.05 rad/s, Fig. 2.8's +-3 rad/s for the same motion.",
        "- Variable beta: 7.6 W and +31 % (section 2.4), 7.7 W and +30 % (abstract, chapter 5).",
        "- Fig. 2.9's torque scale fits a 5 m arm, Table 2.1 a 100 m boom.",
        "- The listing A.3.1 (CLRS main file) is a copy of A.2.1 (variable-beta boom); the CLRS driver is not printed.",
        "- A.1.1 reads spreadsheet columns 4 and 5 as cd and cl; Table B.1's columns 4 and 5 are CL and CD.",
        "- The code's time limit is the absolute time 1999 s (tcheck), not a per-phase duration."])))
    return out


def headline(ctx):
    """Rows of the headline table: (item, thesis, accurate, thesis metric, difference, explanation)."""
    fixed, var, half = run("boom-fixed"), run("boom-variable"), run("half-cycle")
    tuned, rrs = run("clrs-tuned"), run("rrs")
    pf, pv = fixed.average_power_W, var.average_power_W
    tables = [p for _, p in table_variants()]
    gap, _ = retraction_gap(rrs)
    rrs_n3500 = run("rrs", thesis_samples=3500).average_power("thesis")
    return [
        ("Rigid boom, fixed beta (Tables 2.1/2.2)", "5.8 W", fmt_w(pf), fmt_w(fixed.average_power("thesis")),
         pct(pf, 5.8), "metrics agree; no printed cause explains the rest"),
        ("Rigid boom, variable beta", "7.6 W (7.7 W)", fmt_w(pv), fmt_w(var.average_power("thesis")), pct(pv, 7.6),
         f"depends on the unprinted beta* table: {min(tables):.1f}-{max(tables):.1f} W over plausible tables"),
        ("Variable against fixed", "+30 % (+31 %)", f"{100 * (pv / pf - 1):+.0f} %", "", "", "follows from the two above"),
        ("Half cycle (Table 3.1)", "5.29 W", fmt_w(half.average_power_W), fmt_w(half.average_power("thesis")),
         pct(half.average_power_W, 5.29), "beta1, beta2, rates not published; ours from a documented search"),
        ("CLRS (Tables 4.1/4.2)", "530 W", "does not complete", "does not complete", "",
         "phase 2 stalls with the published parameters"),
        ("CLRS, nearest completing maximum (clrs-tuned)", "530 W", fmt_w(tuned.average_power_W),
         fmt_w(tuned.average_power("thesis")), pct(tuned.average_power_W, 530.0),
         "beta2 = 94 deg; the thesis metric adds the retraction spike"),
        ("RRS (Tables 4.3/4.4)", "1.05 kW", fmt_w(rrs.average_power_W), fmt_w(rrs.average_power("thesis")),
         pct(rrs.average_power_W, 1050.0),
         f"the thesis metric counts the retraction's pushing instant ({gap / 1e3:+.1f} kJ per set above the exact "
         f"energy) and moves "
         f"with its grid: {fmt_w(rrs_n3500)} at N = 3500"),
        ("RRS against CLRS", "+98 %", f"{100 * (rrs.average_power_W / tuned.average_power_W - 1):+.0f} %",
         f"{100 * (rrs.average_power('thesis') / tuned.average_power('thesis') - 1):+.0f} %", "",
         "against clrs-tuned (the published CLRS does not complete)"),
    ]
