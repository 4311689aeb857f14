"""The realistic presets, sized by rule (tetherwing.models.sizing), and their control re-optimised.

Usage:
    python scripts/size_realistic.py                 # writes rrs-realistic and clrs-tuned-realistic
    python scripts/size_realistic.py --tune [--budget 600] [--workers 2] [--seed 0] [--lengths 30,45,70,100]
                                                     # also optimises the control at each design length and
                                                     # writes the best as the *-realistic-tuned presets

The realistic systems are the thesis's RRS (Tables 4.3/4.4) and the tuned CLRS with every effect beyond the
thesis on: a tether that cannot push, with its distributed drag and its mass, a winch with inertia, limits,
friction and efficiencies, a bridle actuator and the added mass. The tether and the ground station are sized
for the design tether length by the rule of tetherwing.models.sizing (docs/realistic.md, "Sizing the realistic
system"): the *-realistic presets at the thesis's 200 m with the thesis's schedule; the *-realistic-tuned ones
at the design length (a design variable: the system is re-sized at each length tried) whose re-optimised control
makes the most electrical power over 3 sets.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import tetherwing as tw
from tetherwing.models.sizing import DELFT, size

PRESETS = Path(tw.__file__).resolve().parent / "presets"
BASES = {"rrs": "rrs-realistic", "clrs-tuned": "clrs-tuned-realistic"}
THESIS_LENGTH_M = 200.0   # Tables 4.1/4.3
RATED_SPEED_M_S = 12.0    # the thesis's RRS reel-in (Table 4.4), 1.2 V; the -200 m/s retraction is held at it
SAFETY_FACTOR = 1.5
TETHER = {"tether.slack": True, "tether.drag_model": "distributed",
          "tether.drag_coefficient": 0.958,   # KiteModels.jl / WinchModels.jl settings (cd_tether)
          "tether.density_kg_m3": 724.0}      # braided Dyneema line, KiteModels.jl settings (rho_tether)
ASSUMED = {"winch.speed_time_constant_s": 0.25, "winch.generator_efficiency": 0.9, "winch.motor_efficiency": 0.9,
           "winch.reel_out_control": "speed", "actuator.time_constant_s": 0.1, "actuator.max_rate_deg_s": 90.0,
           "wing.added_mass": True}
MIRROR = {"beta3_deg": None, "beta4_deg": None, "reel_speed3_m_s": None, "reel_speed4_m_s": None}


def sizing_at(base, length_m):
    """The sizing of ``base``'s wing (a Scenario) at the design length [m] (tetherwing.models.sizing.size)."""
    built = base.build()
    return size(built.system.wing, base.get("wind.density_kg_m3"), base.get("wind.speed_m_s"), length_m,
                RATED_SPEED_M_S, TETHER["tether.drag_coefficient"], SAFETY_FACTOR)


def realistic(base_name, length_m):
    """``base_name``'s preset with every effect on, its tether and winch sized at ``length_m`` [m]; the sizing."""
    base = tw.load_preset(base_name)
    s = sizing_at(base, length_m)
    updates = {**TETHER, **ASSUMED, **s.scenario_updates(),
               # half the rated force accelerates the drum (an assumption): F_r / (2 M)
               "winch.max_acceleration_m_s2": s.rated_force_N / (2.0 * s.drum_mass_kg),
               "tether.initial_length_m": length_m}
    return base.with_updates(updates), s


def describe_sizing(s):
    """The sizing's numbers and their rule, for a preset's notes."""
    ref = DELFT
    return (f"Sized at {s.design_length_m:g} m by tetherwing.models.sizing: operating tension {s.operating_tension_N:.4g} N "
            f"(Loyd's crosswind optimum with the tether's drag, (2/9) rho S V^2 C_L^3 / C_D,eff^2), rated force "
            f"{s.rated_force_N:.4g} N (safety factor {s.safety_factor:g}), tether {1e3 * s.tether_diameter_m:.4g} mm "
            f"(the working stress of {ref.name}: {ref.rated_force_N:g} N on {1e3 * ref.tether_diameter_m:g} mm, "
            f"{ref.working_stress_Pa / 1e6:.4g} MPa), rated speed {s.rated_speed_m_s:g} m/s; scaled from {ref.name}: "
            f"Coulomb friction {ref.coulomb_friction_N / ref.rated_force_N:.4g} F_r, viscous friction "
            f"{ref.viscous_friction_N_s_m * ref.rated_speed_m_s / ref.rated_force_N:.4g} F_r / v_r, power "
            f"{ref.rated_power_W / (ref.rated_force_N * ref.rated_speed_m_s):.4g} F_r v_r, drum inertia at the "
            f"tether {ref.time_constant_s:.4g} s x F_r / v_r, drum radius {ref.drum_radius_m / ref.tether_diameter_m:.4g} "
            f"d, torque limit F_r r_d. Assumed: speed loop 0.25 s, acceleration limit F_r / (2 M), efficiencies 0.9, "
            f"actuator 0.1 s and 90 deg/s. Tether drag coefficient 0.958 and braided-Dyneema density 724 kg/m3 from "
            f"KiteModels.jl. Loyd's limit with the tether's drag at this length: {s.loyd_power_W:.4g} W.")


def write(scenario, name, description, source, notes):
    data = dict(scenario.data)
    data.update(name=name, description=description, source=source, notes=notes)
    path = PRESETS / f"{name}.yaml"
    path.write_text(tw.Scenario(data).to_yaml())
    print(f"wrote {path}")


def write_realistic():
    for base_name, name in BASES.items():
        sc, s = realistic(base_name, THESIS_LENGTH_M)
        base = tw.load_preset(base_name)
        write(sc, name, f"{base.data['description']}; every effect beyond the thesis on (slack tether, tether drag "
                        "and mass, winch, actuator, added mass), the system sized by rule",
              f"the thesis's schedule: {base.data['source']}; the system: scripts/size_realistic.py",
              f"The thesis's schedule and control ({base_name}) on a realistic system. " + describe_sizing(s))


BOUNDS = {
    "rrs": {"schedule.beta1_deg": (20.0, 90.0), "schedule.beta2_deg": (60.0, 115.0),
            "schedule.theta_switch_deg": (-54.0, -5.0), "schedule.reel_speed1_m_s": (-12.0, -0.2),
            "schedule.beta5_deg": (-90.0, 90.0), "schedule.reel_speed5_m_s": (-12.0, -0.5)},
    "clrs-tuned": {"schedule.beta1_deg": (20.0, 90.0), "schedule.beta2_deg": (60.0, 115.0),
                   "schedule.theta_switch_deg": (-54.0, -5.0), "schedule.beta5_deg": (-90.0, 90.0),
                   "schedule.reel_speed5_m_s": (-12.0, -0.5)},
}
# the reel-out: speed control at a reel speed, or torque control by the generator law F = G l' (G in N s/m, the key
# is k_w = G r_d^2, so the bound follows the drum at each length)
REEL_OUT_SPEED = (0.2, 8.0)
GENERATOR_GAIN = (1.0, 200.0)
# where the search starts (seeded into the population): the control the earlier tuning found
START = {"rrs": {"schedule.beta1_deg": 33.55, "schedule.beta2_deg": 76.77, "schedule.theta_switch_deg": -13.86,
                 "schedule.reel_speed1_m_s": -1.544, "schedule.beta5_deg": -26.22, "schedule.reel_speed5_m_s": -7.669,
                 "schedule.reel_speed2_m_s": 1.212},
         "clrs-tuned": {"schedule.beta1_deg": 54.26, "schedule.beta2_deg": 76.09, "schedule.theta_switch_deg": -5.19,
                        "schedule.beta5_deg": 81.76, "schedule.reel_speed5_m_s": -0.5,
                        "schedule.reel_speed2_m_s": 1.5}}


def tune(base_name, lengths, args):
    """The best control at each design length (the system re-sized there) and reel-out control; returns the best
    (value, length, scenario, sizing, optimum, constraints) or None."""
    from tetherwing.optimize.driver import optimize_scenario
    from tetherwing.optimize.quantities import parse_constraint

    best = None
    for length in lengths:
        sc0, s = realistic(base_name, length)
        for control in ("speed", "generator"):
            bounds = dict(BOUNDS[base_name])
            start = {k: v for k, v in START[base_name].items() if k in bounds}
            fixed = {**MIRROR, "sets": 3, "winch.reel_out_control": control}
            if control == "speed":
                bounds["schedule.reel_speed2_m_s"] = REEL_OUT_SPEED
                start["schedule.reel_speed2_m_s"] = START[base_name]["schedule.reel_speed2_m_s"]
            else:
                r2 = s.drum_radius_m ** 2
                bounds["winch.generator_constant_N_m_s"] = (GENERATOR_GAIN[0] * r2, GENERATOR_GAIN[1] * r2)
                start["winch.generator_constant_N_m_s"] = 20.0 * r2
            sc = sc0.with_updates({**fixed, **start})
            constraints = [f"tension_max_N<={s.rated_force_N:.6g}", f"length_min_m>={0.5 * length:.6g}",
                           f"length_max_m<={2.0 * length:.6g}"]
            keys = list(bounds)
            t0 = time.perf_counter()
            res = optimize_scenario(sc, keys, [bounds[k][0] for k in keys], [bounds[k][1] for k in keys],
                                    objective="run_average_power_electrical_W",
                                    constraints=[parse_constraint(c) for c in constraints], method="de",
                                    budget=args.budget, seed=args.seed, workers=args.workers, polish=True, de_x0=True)
            print(f"  {base_name} at {length:g} m, reel-out {control} (rated {s.rated_force_N:.4g} N, Loyd with drag "
                  f"{s.loyd_power_W:.4g} W): {res.value!r} W ({'feasible' if res.feasible else 'INFEASIBLE'}) after "
                  f"{res.evaluations} evaluations, {time.perf_counter() - t0:.0f} s", flush=True)
            if res.feasible and (best is None or res.value > best[0]):
                best = (res.value, length, sc, s, res, constraints)
    return best


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--tune", action="store_true")
    parser.add_argument("--budget", type=int, default=1500)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--lengths", default="30,45,70,100")
    args = parser.parse_args(argv)
    write_realistic()
    if not args.tune:
        return 0
    lengths = [float(x) for x in args.lengths.split(",")]
    for base_name, name in BASES.items():
        print(f"# {base_name}: the control re-optimised at each design length", flush=True)
        best = tune(base_name, lengths, args)
        if best is None:
            print(f"  no feasible control for {base_name}")
            continue
        value, length, sc, s, res, constraints = best
        tuned = sc.with_updates({k: (int(round(v)) if sc.field(k).type == "int" else v)
                                 for k, v in res.parameters.items()})
        write(tuned, f"{name}-tuned",
              f"{name} with its tether length and control re-optimised for electrical power (the system re-sized at "
              "each length)",
              f"scripts/size_realistic.py --tune (--budget {args.budget} --seed {args.seed} --lengths {args.lengths}): "
              f"differential evolution and a Nelder-Mead polish over {', '.join(res.keys)} at each design length, "
              f"3 sets, constraints {', '.join(constraints)}; the thesis's numbers: "
              f"{tw.load_preset(base_name).data['source']}",
              f"Optimum {value:.6g} W of electrical average power over its 3 sets ({res.evaluations} evaluations) at "
              f"the design length {length:g} m, the best of {args.lengths} m. The return stroke mirrors the deploy "
              "stroke. " + describe_sizing(s))
    return 0


if __name__ == "__main__":
    sys.exit(main())
