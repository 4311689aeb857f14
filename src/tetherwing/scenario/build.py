"""Scenario -> model objects (system, schedule, initial state, solver options)."""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path


from ..control import BRIDLE_LAWS, StrokePhase, boom_cycles, half_cycle, reeling_sets
from ..control.bridle import FALLBACK_LAW
from ..control.replay import ReplayTable, replay_schedule
from ..engines import SolverOptions
from ..io import BUILTIN_POLARS, builtin_polar, read_polar_csv
from ..components import effects_for
from ..models import InitialState, RigidBoom, TetheredWing, Wind, Wing
from .schema import resolved
from .wind_models import WIND_MODELS

rad = math.radians


@dataclass(frozen=True)
class Built:
    """Everything ``simulate`` needs, built from a scenario."""

    system: object
    schedule: object
    initial: InitialState
    solver: SolverOptions
    engine: str


def _polar(d, base_dir):
    p = d["polar"]
    if p["table"] in BUILTIN_POLARS:
        return builtin_polar(p["table"], p["lift_column"], p["drag_column"])
    path = Path(p["table"])
    if not path.is_absolute() and base_dir is not None:
        path = base_dir / path
    return read_polar_csv(path, p["lift_column"], p["drag_column"])


def _effects(d):
    """The system's effects beyond the thesis, each built by its declaration (``components.EFFECTS``)."""
    return {e.name: e.build(d, d[e.section]) for e in effects_for(d["system"])}


def turbulence_period(scenario):
    """(period [s], samples a period) of the scenario's turbulent series; None where the wind is not turbulent."""
    w = scenario.data["wind"]  # model, duration_s and dt_s are never derived: no need to resolve
    if w["model"] != "turbulence":
        return None
    return float(w["duration_s"]), int(round(w["duration_s"] / w["dt_s"]))


def _phase_law(sch, k):
    """Phase k's bridle law from its values (``control.BRIDLE_LAWS``); a phase 5 whose law's values are not given
    holds the fixed law's angle."""
    law = BRIDLE_LAWS[sch["bridle_law"]]
    values = [sch[p.key(k)] for p in law.params]
    if any(v is None for v in values):
        law, values = FALLBACK_LAW, [sch[p.key(k)] for p in FALLBACK_LAW.params]
    return law.from_values(values)


def replay_table(sch):
    """The ``ReplayTable`` of a replay schedule section (SI, radians); the boom's has no reel (speeds 0)."""
    speeds = sch.get("reel_speed_m_s") or (0.0,) * len(sch["beta_deg"])
    return ReplayTable(tuple(float(v) for v in sch["time_s"]), tuple(rad(float(v)) for v in sch["theta_deg"]),
                       tuple(float(v) for v in sch["theta_dot_rad_s"]), tuple(rad(float(v)) for v in sch["beta_deg"]),
                       tuple(float(v) for v in speeds),
                       None if sch["alpha_deg"] is None else tuple(rad(float(v)) for v in sch["alpha_deg"]),
                       None if sch.get("length_m") is None else tuple(float(v) for v in sch["length_m"]))


def _replay(sch, tmax):
    """The replay schedule of a replay section (``control.replay``)."""
    return replay_schedule(replay_table(sch), sch["periods"], tmax, tracking=sch["bridle"] == "alpha-tracking",
                           resync=sch["resync"], length_gain_per_s=sch.get("length_gain_per_s", 0.0))


def _boom_laws(br):
    """The boom's deploy and return laws (``control.BRIDLE_LAWS``)."""
    law = BRIDLE_LAWS[br["law"]]
    return tuple(law.from_values([br[p.key(prefix=prefix)] for p in law.params], br, stroke)
                 for prefix, stroke in (("", 1), ("return_", -1)))


def _wind(w, base_dir, repeats=1):
    return Wind(w["speed_m_s"], w["density_kg_m3"], WIND_MODELS[w["model"]].history(w, base_dir, repeats))


def build(scenario, wind_repeats=1, resolved_data=None) -> Built:
    """The model objects of a scenario; ``wind_repeats`` repeats a turbulent series (``simulation.run_scenario``);
    ``resolved_data``: ``resolved(scenario.data)`` where the caller has it (read, not changed)."""
    d = resolved(scenario.data) if resolved_data is None else resolved_data
    polar = _polar(d, scenario.base_dir)
    w = d["wing"]
    wing = Wing(mass_kg=w["mass_kg"], span_m=w["span_m"], chord_m=w["chord_m"], polar=polar,
                span_efficiency=w["span_efficiency"], lift_slope_correction=d["polar"]["lift_slope_correction"],
                lift_slope_efficiency=d["polar"]["lift_slope_efficiency"])
    wind = _wind(d["wind"], scenario.base_dir, wind_repeats)
    s = d["solver"]
    solver = SolverOptions(method=s["method"], rtol=s["rtol"], atol=s["atol"], rest_theta_dot_rad_s=s["rest_theta_dot_rad_s"],
                           rest_theta_ddot_rad_s2=s["rest_theta_ddot_rad_s2"], thesis_samples=s["thesis_samples"],
                           thesis_t_final_s=s["thesis_t_final_s"], split_kinks=s["split_kinks"],
                           max_steps=s["max_steps"])
    tmax = s["max_phase_duration_s"]
    sch = d["schedule"]
    if d["system"] == "rigid-boom":
        b = d["boom"]
        system = RigidBoom(wing, wind, b["length_m"], b["mass_kg"], b["generator_constant_N_m_s"], _effects(d))
        if sch["kind"] == "replay":
            schedule = _replay(sch, tmax)
        else:
            deploy, back = _boom_laws(d["bridle"])
            schedule = boom_cycles(rad(sch["theta_end_deg"]), deploy, back, sch["cycles"], tmax)
        initial = InitialState(rad(d["start"]["theta_deg"]), d["start"]["theta_dot_rad_s"], b["length_m"])
    else:
        t = d["tether"]
        system = TetheredWing(wing, wind, t["min_length_m"], _effects(d))
        initial = InitialState(rad(d["start"]["theta_deg"]), d["start"]["theta_dot_rad_s"], t["initial_length_m"])
        if sch["kind"] == "replay":
            schedule = _replay(sch, tmax)
        elif sch["kind"] == "half-cycle":
            schedule = half_cycle(_phase_law(sch, 1), sch["reel_speed1_m_s"], sch["theta_dot_target_rad_s"],
                                  _phase_law(sch, 2), sch["reel_speed2_m_s"], sch["theta_dot_final_rad_s"], tmax)
        else:
            strokes = [StrokePhase(_phase_law(sch, k), sch[f"reel_speed{k}_m_s"], rad(sch[end]))
                       for k, end in enumerate(("theta_switch_deg", "theta_end_deg", "theta_switch2_deg",
                                                "theta_end2_deg"), start=1)]
            schedule = reeling_sets(strokes, _phase_law(sch, 5), sch["reel_speed5_m_s"], sch["retraction_length_m"],
                                    sch["cycles_per_set"], sch["sets"], tmax, retraction_end=sch["retraction_end"],
                                    retraction_duration_s=sch["retraction_duration_s"])
    return Built(system, schedule, initial, solver, s["engine"])
