"""The committed optimal-control results (src/tetherwing/data/ocp_results.json, written by scripts/ocp_results.py)
against a cheap recomputation with the simulator, without CasADi.

Each stored optimum is re-evaluated with the simulator's compiled right-hand side at its collocation points,
each with its interval's control, on the scenario's system with its polar replaced by the NLP's smooth spline
tabulated every 0.002 deg (its linear interpolation is then the spline to about 1e-8): the average power by the
Radau quadrature is the stored one, and the collocation polynomial of theta' has the simulator's theta'' at
every point, so the stored trajectory is a motion of the simulator's model. The scenario's schedule, run again,
gives the stored schedule figure.
"""

import dataclasses
import json
import math
import os
from pathlib import Path

import numpy as np
import pytest

import tetherwing as tw
from tetherwing.engines.plan import build_plan
from tetherwing.models import Polar
from tetherwing.ocp.collocation import radau
from tetherwing.ocp.polars import SmoothPolar, folded_nodes
from tetherwing.physics.bundles import PhaseSpec
from tetherwing.physics.dynamics import rhs_at
from tetherwing.physics.layout import (LAW_FIXED, N_AUX, N_REEL_PARAMS, S_BETA, S_ELECTRICAL, S_REEL_SPEED, S_SLACK,
                                       Y_ENERGY, Y_LENGTH, Y_THETA, Y_THETA_DOT)

# OCP_ARTIFACT: check a freshly written artifact (scripts/ocp_results.py --out) before it replaces the committed one
ARTIFACT = Path(os.environ.get("OCP_ARTIFACT", Path(tw.__file__).parent / "data" / "ocp_results.json"))
DOC = json.loads(ARTIFACT.read_text(encoding="utf-8")) if ARTIFACT.exists() else {"cases": {}}
DENSE_STEP_DEG = 0.002


def test_artifact_has_every_case():
    from importlib.util import module_from_spec, spec_from_file_location

    spec = spec_from_file_location("ocp_results", Path(__file__).resolve().parents[1] / "scripts" / "ocp_results.py")
    script = module_from_spec(spec)
    spec.loader.exec_module(script)
    assert DOC.get("format") == script.FORMAT
    assert list(DOC["cases"]) == [c[0] for c in script.CASES]
    for key, preset, options, _ in script.CASES:
        case = DOC["cases"][key]
        assert case["case"]["command"] == " ".join(["tetherwing optimal-control", preset, *options])
        assert case["verdict"] in ("optimal", "acceptable") and case["average_power_W"] is not None


def dense_spline_polar(polar, alpha_max_rad):
    """The NLP's smooth polar as a linear table every DENSE_STEP_DEG over the spline's nodes, the scenario's table
    beyond them."""
    spline = SmoothPolar(polar, alpha_max_rad)
    lo, hi = float(spline.grid_rad[0]), float(spline.grid_rad[-1])
    n = int(math.ceil(math.degrees(hi - lo) / DENSE_STEP_DEG)) + 1
    inner = np.linspace(lo, hi, n)
    cl_in, cd_in = spline.values(inner)
    nodes, cl, cd = folded_nodes(polar)
    left, right = nodes < lo - 1e-9, nodes > hi + 1e-9
    a = np.concatenate([nodes[left], inner, nodes[right]])
    c_l = np.concatenate([cl[left], cl_in, cl[right]])
    c_d = np.concatenate([cd[left], cd_in, cd[right]])
    return Polar(np.append(a, a[0] + 2 * math.pi), np.append(c_l, c_l[0]), np.append(c_d, c_d[0]),
                 name="smooth spline, tabulated")


@pytest.mark.parametrize("key", list(DOC["cases"]))
def test_stored_optimum_is_a_motion_of_the_simulators_model(key):
    case = DOC["cases"][key]
    sc = tw.load_preset(case["scenario"]["name"])
    if sc.system == "tethered-wing" and sc.get("winch.reel_out_control") != "speed":
        sc = sc.with_updates({"winch.reel_out_control": "speed"})  # the optimum drives its speed loop throughout
    built = sc.build()
    system = built.system
    system = dataclasses.replace(system, wing=dataclasses.replace(
        system.wing, polar=dense_spline_polar(system.wing.polar, math.radians(case["polar"]["alpha_max_deg"]))))
    plan = build_plan(system, built.schedule, built.initial, built.solver)
    slots = plan.model.slots
    prob, tr, controls = case["problem"], case["trajectory"], case["intervals"]["controls"]
    assert prob["states"][:2] == ["theta", "theta_dot"] and "beta" in prob["states"]
    n, d = prob["intervals"], prob["degree"]
    col = radau(d)
    np.testing.assert_allclose(col.tau, prob["tau"], rtol=0, atol=1e-15)
    t = np.asarray(tr["t_s"])
    h = t[-1] / n
    tau_b = system.actuator.time_constant_s
    mass = system.wing.mass_kg
    electrical = case["problem"]["objective"] == "electrical"
    power = np.zeros((n, d))
    theta_ddot = np.zeros((n, d))
    for k in range(n):
        for r in range(1, d + 1):
            i = k * d + r
            theta, w, length, beta = tr["theta_rad"][i], tr["theta_dot_rad_s"][i], tr["length_m"][i], tr["beta_rad"][i]
            y = plan.y0.copy()
            y[Y_THETA], y[Y_THETA_DOT], y[Y_LENGTH] = theta, w, length
            correction = 0.0
            if "reel_command_m_s" in controls:  # the speed loop: l' a state, its command the control
                l_dot, command = tr["reel_speed_m_s"][i], controls["reel_command_m_s"][k]
                y[slots[S_REEL_SPEED]] = l_dot
            elif "reel_accel_m_s2" in controls:  # l'' the control: the thesis's tension lacks its -m l''
                l_dot = command = tr["reel_speed_m_s"][i]
                correction = -mass * controls["reel_accel_m_s2"][k] * l_dot
            else:
                l_dot = command = controls["reel_speed_m_s"][k]
            command_beta = beta
            if slots[S_BETA] >= 0:
                y[slots[S_BETA]] = beta
                command_beta = beta + controls["beta_rate_rad_s"][k] * tau_b
            if slots[S_SLACK] >= 0:
                y[slots[S_SLACK]] = 0.0
            dydt, aux = np.zeros_like(y), np.zeros(N_AUX)
            rhs_at(0.0, y, plan.model, PhaseSpec(LAW_FIXED, (command_beta, 0.0), command, -1, False,
                                                     (0.0,) * N_REEL_PARAMS), -1, dydt, aux)
            power[k, r - 1] = (dydt[slots[S_ELECTRICAL]] if electrical else dydt[Y_ENERGY]) + correction
            theta_ddot[k, r - 1] = dydt[Y_THETA_DOT]
    average = float(np.sum(power @ col.B[1:]) / n)
    assert average == pytest.approx(case["average_power_W"], rel=1e-5)
    # theta'' of the simulator is the slope of the collocation polynomial of theta' at every point
    w_points = np.asarray(tr["theta_dot_rad_s"])
    slope = np.array([[sum(col.C[j, r] * w_points[k * d + j] for j in range(d + 1)) / h for r in range(1, d + 1)]
                      for k in range(n)])
    np.testing.assert_allclose(slope, theta_ddot, rtol=0, atol=1e-5 * float(np.max(np.abs(theta_ddot))))


@pytest.mark.parametrize("key", list(DOC["cases"]))
def test_stored_schedule_figure_is_the_scenarios_run(key):
    case = DOC["cases"][key]
    place = case["placing"]
    res = tw.run(tw.load_preset(case["scenario"]["name"]))
    metric = "electrical" if place["objective"] == "electrical" else "accurate"
    p = res.average_power(metric)
    if place["schedule_W"] is None:
        assert p is None
    else:
        assert p == pytest.approx(place["schedule_W"], rel=1e-9)
    assert place["schedules"][0]["label"] == "scenario's schedule, as given"
    assert place["schedules"][0]["power_W"] == place["schedule_W"]
