"""The human-readable summary of a run."""

from __future__ import annotations


def _w(x):
    if x is None:
        return "-"
    a = abs(x)
    if a >= 1e4:
        return f"{x / 1e3:.3f} kW"
    return f"{x:.4g} W"


def _num(x, fmt="{:.4g}"):
    return "-" if x is None else fmt.format(x)


def summary(result, scenario=None, max_phase_rows=13):
    """Short table: power per cycle or set, energy and duration per phase, tension, Loyd ratio, verdict."""
    lines = []
    title = result.name or "(scenario)"
    desc = scenario.data.get("description") if scenario is not None else ""
    lines.append(f"{title}: {result.system}, {result.schedule} schedule" + (f" - {desc}" if desc else ""))
    verdict = "completed" if result.completed else f"DID NOT COMPLETE - {result.failure.message}"
    if result.net_power == "consumes":
        seg = result.last_complete_segment()
        how = "electrical energy at the machine" if result.net_power_metric == "electrical" else "exact energy"
        verdict += (f", but CONSUMES energy: {_w(result.average_power(result.net_power_metric))} on average over "
                    f"{seg.kind} {seg.index} ({how})")
    elif result.net_power == "neither":
        verdict += ", but produces no net energy (0 W on average)"
    lines.append(f"verdict: {verdict}")
    if result.failure is not None:
        f = result.failure
        lines.append(f"  failure at t = {f.t_s:.6g} s: theta = {f.theta_deg:.6g} deg, theta' = {f.theta_dot_rad_s:.6g} "
                     f"rad/s, l = {f.length_m:.6g} m (reason: {f.reason}{'/' + f.stall if f.stall else ''})")
    if result.effects.get("varying_wind"):
        lines.append(f"wind: {result.wind}; Loyd's limit at the run's mean wind speed, {result.loyd_wind_m_s:.6g} m/s")
    other = "thesis" if result.metric == "accurate" else "accurate"
    seg = result.last_complete_segment()
    kind = result.segment_kind
    if seg is not None:
        lines.append(f"average power ({kind} {seg.index}, metric {result.metric}): {_w(result.average_power())}"
                     f"   [metric {other}: {_w(result.average_power(other))}]")
        if result.winch is not None:
            lines.append(f"electrical average power at the winch's machine: {_w(result.average_power('electrical'))}")
        if len(result.segments) > 1 or not result.completed:
            done = sum(s.completed for s in result.segments)
            run = f"whole run ({done} complete {kind}s): {_w(result.run_average_power('accurate'))}"
            if result.winch is not None:
                run += f", electrical {_w(result.run_average_power('electrical'))}"
            lines.append(run)
        ratio = result.loyd_ratio()
        shown = "–" if ratio is None else f"{ratio:.4f}"
        lines.append(f"Loyd ratio: {shown}  (Loyd limit {_w(result.loyd_limit_W)} at alpha = "
                     f"{result.loyd_alpha_deg:.3g} deg, C_L = {result.loyd_lift_coefficient:.4g}, "
                     f"C_D = {result.loyd_drag_coefficient:.4g})")
    else:
        lines.append(f"average power: no complete {kind} (Loyd limit {_w(result.loyd_limit_W)})")
    if result.upper_bound is not None:
        b = result.upper_bound
        metric = result.net_power_metric
        fraction = result.bound_fraction()
        reach = "" if fraction is None else f"; the whole run reaches {100 * fraction:.3g} % of it ({metric})"
        lines.append(f"upper bound: {_w(b.mechanical_W)}" + (f" ({_w(b.electrical_W)} electrical)" if metric ==
                     "electrical" else "") + f": Loyd's limit with the tether's drag at the run's mean length "
                     f"{b.length_m:.4g} m (C_D,eff = {b.drag_coefficient:.4g} at alpha = {b.alpha_deg:.3g} deg){reach}")
    lines.append("")
    drum = any(s.drum_energy_start_J is not None for s in result.segments)
    electric = result.winch is not None
    head = f"{kind:>10} {'duration [s]':>13} {'energy [J]':>13} {'P accurate [W]':>15} {'P thesis [W]':>13}"
    if electric:
        head += f" {'P electrical [W]':>17}"
    if drum:
        head += f" {'drum KE start/end [J]':>22}"
    lines.append(head)
    for s in result.segments:
        mark = "" if s.completed else "  (incomplete)"
        row = (f"{s.index:>10} {s.duration_s:>13.6g} {s.energy_J:>13.6g} "
               f"{_num(s.average_power_accurate_W, '{:.6g}'):>15} {_num(s.average_power_thesis_W, '{:.6g}'):>13}")
        if electric:
            row += f" {_num(s.average_power_electrical_W, '{:.6g}'):>17}"
        if drum:
            row += f" {_num(s.drum_energy_start_J, '{:.4g}'):>10} / {_num(s.drum_energy_end_J, '{:.4g}'):<9}"
        lines.append(row + mark)
    if drum:
        lines.append(f"  (the drum's kinetic energy at each {kind}'s ends is not in its electrical energy: a {kind} that "
                     "ends with the drum faster than it began has stored the difference)")
    rows = result.phases
    shown = rows[-max_phase_rows:]
    lines.append("")
    which = "all phases" if len(shown) == len(rows) else f"last {len(shown)} of {len(rows)} phases"
    lines.append(f"{which} (energy by metric accurate; thesis in brackets):")
    ldot = "l' [m/s]"
    lines.append(f"{'#':>4} {'phase':<22} {'beta [deg]':>11} {ldot:>9} {'t_start [s]':>12} "
                 f"{'duration [s]':>13} {'energy [J]':>12} {'[thesis]':>12}  outcome")
    for p in shown:
        beta = "law" if p.beta_deg is None else f"{p.beta_deg:.4g}"
        lines.append(f"{p.index:>4} {p.name:<22} {beta:>11} {p.reel_speed_m_s:>9.4g} {p.t_start_s:>12.6g} "
                     f"{p.duration_s:>13.6g} {p.energy_J:>12.6g} {p.energy_thesis_J:>12.6g}  {p.outcome}")
    if result.tension is not None:
        t = result.tension
        lines.append("")
        lines.append(f"tension: {t.min_N:.6g} N to {t.max_N:.6g} N")
        if t.goes_negative:
            lines.append(f"  the tether pushes (T < 0) for {t.negative_duration_s:.4g} s in total, down to "
                         f"{t.most_negative_N:.6g} N; the thesis model allows this, a real tether would go slack")
    if result.slack is not None:
        sl = result.slack
        lines.append(f"slack tether: slack for {sl['slack_s']:.4g} s, {sl['snaps']} snaps destroying "
                     f"{sl['snap_loss_J']:.4g} J" + (f"; the slack line's rotation lost {sl['line_loss_J']:.4g} J"
                                                     if sl["line_loss_J"] else ""))
    if result.winch is not None:
        w = result.winch
        lines.append(f"winch: {w['loss_J']:.6g} J lost to friction and conversion; at a limit for {w['limit_s']:.4g} s "
                     f"(largest demand {w['demand_max']:.3g} of the limit)")
    if result.alpha_tracking is not None:
        a = result.alpha_tracking
        tol = f"{a['tolerance_deg']:g} deg"
        lines.append(f"alpha tracking ({a['phases']} phases): largest error {a['error_max_deg']:.3g} deg, RMS "
                     f"{a['error_rms_deg']:.3g} deg; within {tol} {100 * a['within_fraction']:.3g} % of the time, "
                     f"settled within {tol} after at most {a['settle_max_s']:.3g} s"
                     + (f" ({a['unsettled_phases']} phases end outside it)" if a["unsettled_phases"] else "")
                     + (f"; no law with a continuous bridle angle gets the largest error below "
                        f"{a['error_floor_deg']:.3g} deg at its switches" if a.get("error_floor_deg") else ""))
    on = [name.replace("_", " ") for name, flag in result.effects.items() if flag]
    if on:
        lines.append("effects beyond the thesis: " + ", ".join(on))
    s = result.solver
    lines.append("")
    lines.append(f"engine {s['engine']} ({s['method']}), rtol {s['rtol']:g}, atol {s['atol']:g}: {s['steps']} steps, "
                 f"{s['rhs_evaluations']} right-hand-side evaluations")
    return "\n".join(lines)
