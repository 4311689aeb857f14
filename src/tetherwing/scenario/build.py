"""Scenario -> model objects (system, schedule, initial state, solver options)."""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..control import (AlphaTrackingBridle, BridleGrid, FixedBridle, StrokePhase, TorqueMaxBridle, boom_cycles,
                       half_cycle, reeling_sets)
from ..control.replay import ReplayTable, replay_schedule
from ..engines import SolverOptions
from ..io import BUILTIN_POLARS, builtin_polar, read_polar_csv
from ..models import (BridleActuator, ExtremeDirectionChange, ExtremeOperatingGust, InitialState, RigidBoom,
                      TetherLine, TetheredWing, Winch, Wind, WindSeries, Wing)
from ..wind import EDC_DURATION_S, EOG_DURATION_S, read_wind_file, turbulence_series
from .schema import resolved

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


def _limit(value, convert=float):
    """A limit key: null is no limit (inf)."""
    return math.inf if value is None else convert(value)


def _tether(t):
    return TetherLine(t["diameter_m"], t["drag_coefficient"], t["density_kg_m3"], t["slack"], t["drag_model"])


def _winch(w):
    return Winch(drum_radius_m=w["drum_radius_m"], inertia_kg_m2=w["inertia_kg_m2"],
                 max_torque_N_m=_limit(w["max_torque_N_m"]), max_speed_m_s=_limit(w["max_speed_m_s"]),
                 max_power_W=_limit(w["max_power_W"]), speed_time_constant_s=w["speed_time_constant_s"],
                 max_acceleration_m_s2=_limit(w["max_acceleration_m_s2"]),
                 generator_efficiency=w["generator_efficiency"], motor_efficiency=w["motor_efficiency"],
                 viscous_friction_N_s_m=w["viscous_friction_N_s_m"], coulomb_friction_N=w["coulomb_friction_N"],
                 reel_out_control=w["reel_out_control"], generator_constant_N_m_s=w["generator_constant_N_m_s"] or 0.0,
                 tension_setpoint_N=w["tension_setpoint_N"] or 0.0)


def _table_wind(w, hold):
    times, speeds, directions = (np.asarray(w[k], dtype=float) for k in ("times_s", "speeds_m_s", "directions_deg"))
    return WindSeries(times, speeds, np.radians(directions), hold=hold, label=w["model"])


MAX_TILED_SAMPLES = 2_000_000  # a repeated turbulence series holds at most this many samples (about 80 MB of table)


def _turbulent_wind(w, repeats=1):
    """The turbulent wind, its periodic series repeated ``repeats`` times end to end (seamless: the last sample
    of a period is the first of the next), so that it covers a run longer than ``wind.duration_s``."""
    series = turbulence_series(w["speed_m_s"], w["turbulence_intensity"], w["length_scale_m"],
                               spectrum=w["spectrum"], duration_s=w["duration_s"], dt_s=w["dt_s"], seed=w["seed"],
                               lateral=w["lateral"])
    t, u, v = series.t_s, series.u_m_s, series.v_m_s
    label = "turbulence"
    if repeats > 1:
        period = float(t[-1] - t[0])
        n = t.size - 1  # samples per period, without the closing one
        t = np.concatenate([t[:-1] + k * period for k in range(repeats)] + [t[-1:] + (repeats - 1) * period])
        u = np.concatenate([u[:-1]] * repeats + [u[-1:]])
        v = np.concatenate([v[:-1]] * repeats + [v[-1:]])
        label = (f"turbulence, its periodic {period:g} s series repeated {repeats} times to cover the run "
                 f"({n} samples a period)")
    along = w["speed_m_s"] + u
    return WindSeries(t, np.hypot(along, v), np.arctan2(v, along), label=label)


def turbulence_period(scenario):
    """(period [s], samples a period) of the scenario's turbulent series; None where the wind is not turbulent."""
    w = resolved(scenario.data)["wind"]
    if w["model"] != "turbulence":
        return None
    return float(w["duration_s"]), int(round(w["duration_s"] / w["dt_s"]))


def _file_wind(w, base_dir):
    path = Path(w["file"])
    if not path.is_absolute() and base_dir is not None:
        path = base_dir / path
    t, speed, direction = read_wind_file(path)
    return WindSeries(t, speed, direction, label="file")


def _phase_law(sch, k):
    """Phase k's bridle law: its fixed beta, or the alpha-tracking law at its target (phase 5: where given)."""
    alpha = sch.get(f"alpha{k}_deg")
    if sch["bridle_law"] == "alpha-tracking" and alpha is not None:
        return AlphaTrackingBridle(rad(alpha))
    return FixedBridle(rad(sch[f"beta{k}_deg"]))


def replay_table(sch):
    """The ``ReplayTable`` of a replay schedule section (SI, radians)."""
    return ReplayTable(tuple(float(v) for v in sch["time_s"]), tuple(rad(float(v)) for v in sch["theta_deg"]),
                       tuple(float(v) for v in sch["theta_dot_rad_s"]), tuple(rad(float(v)) for v in sch["beta_deg"]),
                       tuple(float(v) for v in sch["reel_speed_m_s"]),
                       None if sch["alpha_deg"] is None else tuple(rad(float(v)) for v in sch["alpha_deg"]))


WIND_HISTORIES = {  # wind.model -> history (None: steady); the scenario's keys are checked in checks.py
    "steady": lambda w, base: None,
    "steps": lambda w, base: _table_wind(w, hold=True),
    "ramps": lambda w, base: _table_wind(w, hold=False),
    "eog": lambda w, base: ExtremeOperatingGust(w["speed_m_s"], w["event_start_s"], EOG_DURATION_S, w["gust_m_s"]),
    "edc": lambda w, base: ExtremeDirectionChange(w["speed_m_s"], w["event_start_s"], EDC_DURATION_S,
                                                  rad(w["direction_change_deg"])),
    "turbulence": lambda w, base, repeats=1: _turbulent_wind(w, repeats),
    "file": _file_wind,
}


def _wind(w, base_dir, repeats=1):
    make = WIND_HISTORIES[w["model"]]
    history = make(w, base_dir, repeats) if repeats > 1 else make(w, base_dir)
    return Wind(w["speed_m_s"], w["density_kg_m3"], history)


def build(scenario, wind_repeats=1) -> Built:
    """The model objects of a scenario; ``wind_repeats`` repeats a turbulent series (``simulation.run_scenario``)."""
    d = resolved(scenario.data)
    polar = _polar(d, scenario.base_dir)
    w = d["wing"]
    wing = Wing(mass_kg=w["mass_kg"], span_m=w["span_m"], chord_m=w["chord_m"], polar=polar,
                span_efficiency=w["span_efficiency"], lift_slope_correction=d["polar"]["lift_slope_correction"],
                lift_slope_efficiency=d["polar"]["lift_slope_efficiency"], added_mass=w["added_mass"])
    act = d["actuator"]
    actuator = BridleActuator(act["time_constant_s"], _limit(act["max_rate_deg_s"], rad))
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
        system = RigidBoom(wing, wind, b["length_m"], b["mass_kg"], b["generator_constant_N_m_s"], actuator)
        br = d["bridle"]
        if br["law"] == "fixed":
            deploy, back = FixedBridle(rad(br["beta_deg"])), FixedBridle(rad(br["return_beta_deg"]))
        elif br["law"] == "alpha-tracking":
            deploy, back = AlphaTrackingBridle(rad(br["alpha_deg"])), AlphaTrackingBridle(rad(br["return_alpha_deg"]))
        else:
            grid = BridleGrid(rad(br["table_theta_min_deg"]), rad(br["table_theta_max_deg"]), br["table_theta_points"],
                              br["table_theta_dot_min_rad_s"], br["table_theta_dot_max_rad_s"],
                              br["table_theta_dot_points"])
            arm = br["table_arm_m"]
            deploy, back = TorqueMaxBridle(+1, grid, arm), TorqueMaxBridle(-1, grid, arm)
        schedule = boom_cycles(rad(sch["theta_end_deg"]), deploy, back, sch["cycles"], tmax)
        initial = InitialState(rad(d["start"]["theta_deg"]), d["start"]["theta_dot_rad_s"], b["length_m"])
    else:
        t = d["tether"]
        system = TetheredWing(wing, wind, t["min_length_m"], _tether(t), _winch(d["winch"]), actuator)
        initial = InitialState(rad(d["start"]["theta_deg"]), d["start"]["theta_dot_rad_s"], t["initial_length_m"])
        if sch["kind"] == "replay":
            schedule = replay_schedule(replay_table(sch), sch["periods"], tmax,
                                       tracking=sch["bridle"] == "alpha-tracking")
        elif sch["kind"] == "half-cycle":
            schedule = half_cycle(_phase_law(sch, 1), sch["reel_speed1_m_s"], sch["theta_dot_target_rad_s"],
                                  _phase_law(sch, 2), sch["reel_speed2_m_s"], sch["theta_dot_final_rad_s"], tmax)
        else:
            strokes = [StrokePhase(_phase_law(sch, k), sch[f"reel_speed{k}_m_s"], rad(sch[end]))
                       for k, end in enumerate(("theta_switch_deg", "theta_end_deg", "theta_switch2_deg",
                                                "theta_end2_deg"), start=1)]
            schedule = reeling_sets(strokes, _phase_law(sch, 5), sch["reel_speed5_m_s"], sch["retraction_length_m"],
                                    sch["cycles_per_set"], sch["sets"], tmax)
    return Built(system, schedule, initial, solver, s["engine"])
