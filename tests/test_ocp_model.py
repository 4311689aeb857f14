"""The symbolic right-hand side of tetherwing.ocp against the simulator's compiled one, at random states.

Given the simulator's own (linear) polar, the CasADi model of the tethered wing, the rigid boom and the winch
must give the simulator's theta'', tension, power, angle of attack, forces, electrical power, machine force
and losses to rounding (1e-12 relative), at states away from the polar's nodes.
"""

import math
import subprocess
import sys

import numpy as np
import pytest
from conftest import require_ocp

import tetherwing as tw
from tetherwing.engines.plan import build_plan
from tetherwing.physics.bundles import PhaseSpec
from tetherwing.physics.dynamics import rhs_at
from tetherwing.physics.layout import (A_ALPHA, A_DRAG, A_DRAG_COEFFICIENT, A_LIFT, A_LIFT_COEFFICIENT,
                                       A_LIMIT_DEMAND, A_MACHINE_FORCE, A_SPEED, A_TENSION, LAW_FIXED, N_AUX,
                                       S_ELECTRICAL, S_REEL_SPEED, S_WINCH_LOSS, Y_ENERGY, Y_LENGTH, Y_THETA,
                                       Y_THETA_DOT)

RTOL = 1e-12
SAMPLES = 400
NODE_MARGIN_RAD = 1e-4  # states whose angle of attack is this close to a polar node are drawn again

WINCH = {"winch.inertia_kg_m2": 1.1737, "winch.max_torque_N_m": 500.0, "winch.max_speed_m_s": 20.0,
         "winch.max_power_W": 1e5, "winch.speed_time_constant_s": 0.25, "winch.max_acceleration_m_s2": 50.0,
         "winch.generator_efficiency": 0.9, "winch.motor_efficiency": 0.85, "winch.viscous_friction_N_s_m": 4.59,
         "winch.coulomb_friction_N": 18.3}
LOSSY = {"winch.generator_efficiency": 0.9, "winch.motor_efficiency": 0.85, "winch.viscous_friction_N_s_m": 4.59,
         "winch.coulomb_friction_N": 18.3}


def fold(a):
    return a - 2.0 * math.pi * math.ceil((a - math.pi) / (2.0 * math.pi))


def setup(scenario):
    require_ocp()
    from tetherwing.ocp.model import rhs_function
    from tetherwing.ocp.parameters import physics_of
    from tetherwing.ocp.polars import linear_casadi_section

    built = scenario.build()
    plan = build_plan(built.system, built.schedule, built.initial, built.solver)
    phys = physics_of(built.system)
    return built, plan, phys, rhs_function(phys, linear_casadi_section(built.system.wing.polar))


def random_state(rng, phys, nodes):
    """(theta, theta', l, l') and a bridle angle whose angle of attack keeps NODE_MARGIN_RAD from every node."""
    from tetherwing.ocp.guess import _inflow_angle

    while True:
        theta, theta_dot = rng.uniform(-1.5, 1.5), rng.uniform(-0.6, 0.6)
        length, l_dot = rng.uniform(20.0, 500.0), rng.uniform(-15.0, 15.0)
        alpha = rng.uniform(-math.pi, math.pi)
        folded = np.mod(nodes, 2 * math.pi)
        if np.min(np.abs(np.mod(alpha, 2 * math.pi) - folded)) < NODE_MARGIN_RAD:
            continue
        if phys.boom:
            r, r_dot = phys.boom_length_m, 0.0
        else:
            r, r_dot = length, l_dot
        gamma = float(_inflow_angle(theta, theta_dot, r, r_dot, phys.wind_speed_m_s))
        return theta, theta_dot, length, l_dot, alpha + gamma


def close(got, ref, what):
    assert math.isfinite(got) and abs(got - ref) <= RTOL * abs(ref), f"{what}: {got!r} against {ref!r}"


@pytest.mark.parametrize("preset", ["rrs", "clrs", "boom-fixed"])
def test_thesis_rhs_matches_simulator(preset):
    built, plan, phys, f = setup(tw.load_preset(preset))
    rng = np.random.default_rng(19)
    for _ in range(SAMPLES):
        theta, theta_dot, length, l_dot, beta = random_state(rng, phys, built.system.wing.polar.alpha_rad)
        y = plan.y0.copy()
        y[Y_THETA], y[Y_THETA_DOT], y[Y_LENGTH] = theta, theta_dot, length
        phase = PhaseSpec(LAW_FIXED, np.array([beta, 0.0]), 0.0 if phys.boom else l_dot, -1)
        dydt, aux = np.zeros_like(y), np.zeros(N_AUX)
        rhs_at(0.0, y, plan.model, phase, -1, dydt, aux)
        out = [float(v) for v in f(theta, theta_dot, length, l_dot, 0.0, beta)]
        close(out[0], dydt[Y_THETA_DOT], "theta''")
        close(out[1], dydt[Y_ENERGY], "power")
        close(out[2], aux[A_TENSION], "tension")
        close(fold(out[3]), aux[A_ALPHA], "alpha")
        for k, slot, name in ((4, A_SPEED, "|v_a|"), (5, A_LIFT_COEFFICIENT, "C_L"), (6, A_DRAG_COEFFICIENT, "C_D"),
                              (7, A_LIFT, "L"), (8, A_DRAG, "D")):
            close(out[k], aux[slot], name)
        close(out[9], dydt[Y_ENERGY], "electrical = mechanical without a winch")


@pytest.mark.parametrize("updates", [WINCH, LOSSY], ids=["speed-loop winch", "lossy drum"])
def test_winch_rhs_matches_simulator(updates):
    require_ocp()
    from tetherwing.ocp import terms

    built, plan, phys, f = setup(tw.load_preset("rrs").with_updates(updates))
    slots = plan.model.slots
    w = phys.winch
    rng = np.random.default_rng(7)
    checked = 0
    while checked < SAMPLES:
        theta, theta_dot, length, l_dot, beta = random_state(rng, phys, built.system.wing.polar.alpha_rad)
        y = plan.y0.copy()
        y[Y_THETA], y[Y_THETA_DOT], y[Y_LENGTH] = theta, theta_dot, length
        if w.dynamic:
            y[slots[S_REEL_SPEED]] = l_dot
            command = l_dot + rng.uniform(-1.0, 1.0) * w.accel_limit_m_s2 * w.time_constant_s
            if abs(command) > w.speed_limit_m_s:
                continue
            l_ddot = float(terms.speed_loop_acceleration(command, l_dot, w.time_constant_s))
        else:
            command, l_ddot = l_dot, 0.0
        phase = PhaseSpec(LAW_FIXED, np.array([beta, 0.0]), command, -1)
        dydt, aux = np.zeros_like(y), np.zeros(N_AUX)
        rhs_at(0.0, y, plan.model, phase, -1, dydt, aux)
        if aux[A_LIMIT_DEMAND] >= 1.0:  # the machine at a limit: the simulator's drum then runs free
            continue
        checked += 1
        out = [float(v) for v in f(theta, theta_dot, length, l_dot, l_ddot, beta)]
        close(out[0], dydt[Y_THETA_DOT], "theta''")
        close(out[1], dydt[Y_ENERGY], "mechanical power")
        close(out[2], aux[A_TENSION], "tension")
        close(out[9], dydt[slots[S_ELECTRICAL]], "electrical power")
        close(out[10], aux[A_MACHINE_FORCE], "machine force")
        close(out[11], dydt[slots[S_WINCH_LOSS]], "winch loss")
        if w.dynamic:
            close(l_ddot, dydt[slots[S_REEL_SPEED]], "l''")


def test_constants_are_the_simulators():
    require_ocp()
    from tetherwing.ocp import terms
    from tetherwing.physics import winch

    assert terms.SIGN_EPS == winch.SIGN_EPS


def test_refuses_effects_it_does_not_model():
    from tetherwing.errors import InputError
    from tetherwing.ocp.parameters import physics_of

    with pytest.raises(InputError) as exc:
        physics_of(tw.load_preset("rrs-realistic").build().system)
    text = str(exc.value)
    assert "\n" not in text and "tether drag" in text and "tether mass" in text


def test_import_tetherwing_never_needs_casadi():
    """With CasADi blocked, tetherwing, every module of tetherwing.ocp (the documentation build reads them all) and
    the CLI import; CasADi is imported when a problem is built."""
    code = ("import sys, importlib, pkgutil; sys.modules['casadi'] = None\n"
            "import tetherwing, tetherwing.ocp, tetherwing.cli.main\n"
            "for m in pkgutil.iter_modules(tetherwing.ocp.__path__):\n"
            "    importlib.import_module('tetherwing.ocp.' + m.name)\n"
            "assert not tetherwing.ocp.casadi_available()\n"
            "print('ok')")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert r.returncode == 0 and r.stdout.strip() == "ok", r.stderr
