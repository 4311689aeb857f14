"""The symbolic right-hand side of tetherwing.ocp against the simulator's compiled one, at random states.

Given the simulator's own (linear) polar, the CasADi model of the tethered wing, the rigid boom and the winch
must give the simulator's theta'', tension, power, angle of attack, forces, electrical power, machine force
and losses to rounding (1e-12 relative), at states away from the polar's nodes: on the thesis's systems, and
on the sized realistic presets with every effect on (the distributed tether drag on both of its pieces, the
lumped one, the line's mass with the tension at both ends, the added mass in air and in water with the
bridle actuator's rate, the speed-loop winch with friction and efficiencies).
"""

import math
import subprocess
import sys

import numpy as np
import pytest
from conftest import require_ocp

import tetherwing as tw
from tetherwing.engines.plan import build_plan
from tetherwing.ocp.model import RHS_OUTPUTS
from tetherwing.physics.bundles import PhaseSpec
from tetherwing.physics.dynamics import rhs_at
from tetherwing.physics.layout import (A_ALPHA, A_DRAG, A_DRAG_COEFFICIENT, A_LIFT, A_LIFT_COEFFICIENT,
                                       A_LIMIT_DEMAND, A_MACHINE_FORCE, A_SPEED, A_TAUT_TENSION, A_TENSION, LAW_FIXED,
                                       N_AUX, N_REEL_PARAMS, S_BETA, S_ELECTRICAL, S_REEL_SPEED, S_SLACK, S_WINCH_LOSS,
                                       Y_ENERGY, Y_LENGTH, Y_THETA, Y_THETA_DOT)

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
        phase = PhaseSpec(LAW_FIXED, (beta, 0.0), 0.0 if phys.boom else l_dot, -1, False,
                          (0.0,) * N_REEL_PARAMS)
        dydt, aux = np.zeros_like(y), np.zeros(N_AUX)
        rhs_at(0.0, y, plan.model, phase, -1, dydt, aux)
        out = [float(v) for v in f(theta, theta_dot, length, l_dot, 0.0, beta, 0.0)]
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
        phase = PhaseSpec(LAW_FIXED, (beta, 0.0), command, -1, False, (0.0,) * N_REEL_PARAMS)
        dydt, aux = np.zeros_like(y), np.zeros(N_AUX)
        rhs_at(0.0, y, plan.model, phase, -1, dydt, aux)
        if aux[A_LIMIT_DEMAND] >= 1.0:  # the machine at a limit: the simulator's drum then runs free
            continue
        checked += 1
        out = [float(v) for v in f(theta, theta_dot, length, l_dot, l_ddot, beta, 0.0)]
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


WATER = {"wind.density_kg_m3": 1000.0, "wind.speed_m_s": 1.5}


def realistic_state(rng, phys, nodes):
    """(theta, theta', l, l', beta) for a realistic system: speeds of the order of its wind (the sized machine's
    limits reject the rest), a bridle angle whose angle of attack keeps NODE_MARGIN_RAD from every node."""
    from tetherwing.ocp.guess import _inflow_angle

    v = phys.wind_speed_m_s
    while True:
        theta, length = rng.uniform(-1.5, 1.5), rng.uniform(20.0, 400.0)
        theta_dot = rng.uniform(-4.0, 4.0) * v / length
        l_dot = rng.uniform(-1.0, 1.0) * min(phys.winch.speed_limit_m_s, 1.2 * v)
        alpha = rng.uniform(-math.pi, math.pi)
        if np.min(np.abs(np.mod(alpha, 2 * math.pi) - np.mod(nodes, 2 * math.pi))) < NODE_MARGIN_RAD:
            continue
        gamma = float(_inflow_angle(theta, theta_dot, length, l_dot, v))
        return theta, theta_dot, length, l_dot, alpha + gamma


def scaled_close(got, ref, scale, what):
    """Equal to rounding of the terms that make it: |got - ref| <= RTOL max(|ref|, scale)."""
    assert math.isfinite(got) and abs(got - ref) <= RTOL * max(abs(ref), scale), f"{what}: {got!r} against {ref!r}"


@pytest.mark.parametrize("preset, updates", [
    ("rrs-realistic", {}), ("rrs-realistic-tuned", {}), ("clrs-tuned-realistic-tuned", {}),
    ("rrs-realistic-tuned", WATER), ("rrs-realistic-tuned", {"tether.drag_model": "lumped"}),
], ids=["rrs-realistic", "rrs-realistic-tuned", "clrs-tuned-realistic-tuned", "rrs-realistic-tuned in water",
        "rrs-realistic-tuned lumped drag"])
def test_realistic_rhs_matches_simulator(preset, updates):
    """Every effect on: the taut line with its mass and drag moment, the added mass with the actuator's rate, the
    speed-loop winch; the least tension min(T_0, T_l) is the simulator's slack residual."""
    built, plan, phys, f = setup(tw.load_preset(preset).with_updates(updates))
    slots = plan.model.slots
    w = phys.winch
    assert phys.added_mass_kg > 0 and phys.line_density_kg_m > 0 and phys.actuator and w.dynamic
    if updates is WATER:
        assert phys.added_mass_kg > 10.0 * phys.wing_mass_kg  # water: the added mass dominates the inertia
    tau_b = built.system.actuator.time_constant_s
    rate_max = built.system.actuator.max_rate_rad_s
    torque_out = built.system.winch.reel_out_control != "speed"
    rng = np.random.default_rng(18)
    checked, pieces = 0, {"inside": 0, "outside": 0}
    while checked < SAMPLES:
        theta, theta_dot, length, l_dot, beta = realistic_state(rng, phys, built.system.wing.polar.alpha_rad)
        command = l_dot + rng.uniform(-1.0, 1.0) * w.accel_limit_m_s2 * w.time_constant_s
        if abs(command) > w.speed_limit_m_s or (torque_out and command > 0.0):
            continue  # the NLP bounds the command; torque-controlled reel-out phases are not the speed loop
        beta_command = beta + rng.uniform(-0.95, 0.95) * rate_max * tau_b
        beta_rate = (beta_command - beta) / tau_b  # the actuator's rate inside its limit, as it computes it
        l_ddot = (command - l_dot) / w.time_constant_s
        y = plan.y0.copy()
        y[Y_THETA], y[Y_THETA_DOT], y[Y_LENGTH] = theta, theta_dot, length
        y[slots[S_REEL_SPEED]], y[slots[S_BETA]], y[slots[S_SLACK]] = l_dot, beta, 0.0
        phase = PhaseSpec(LAW_FIXED, (beta_command, 0.0), command, -1, False,
                          (0.0,) * N_REEL_PARAMS)
        dydt, aux = np.zeros_like(y), np.zeros(N_AUX)
        rhs_at(0.0, y, plan.model, phase, -1, dydt, aux)
        if aux[A_LIMIT_DEMAND] >= 1.0:  # the machine at a limit: the simulator's drum then runs free
            continue
        checked += 1
        a, b = -phys.wind_speed_m_s * math.sin(theta), theta_dot
        pieces["inside" if b != 0 and 0.0 < a / b < length else "outside"] += 1
        out = dict(zip(RHS_OUTPUTS, (float(v) for v in f(theta, theta_dot, length, l_dot, l_ddot, beta, beta_rate))))
        force = aux[A_LIFT] + aux[A_DRAG]  # the size of the terms every force and tension is made of
        scaled_close(out["theta_ddot"], dydt[Y_THETA_DOT], force / (phys.wing_mass_kg * length) + theta_dot ** 2,
                     "theta''")
        scaled_close(out["power"], dydt[Y_ENERGY], force * abs(l_dot), "mechanical power")
        scaled_close(out["least_tension"], aux[A_TAUT_TENSION], force, "least tension min(T_0, T_l)")
        if out["tension"] >= 0.0:  # a slack tether reports max(T_0, 0)
            scaled_close(out["tension"], aux[A_TENSION], force, "tension at the drum")
        else:
            assert aux[A_TENSION] == 0.0
        scaled_close(out["machine_force"], aux[A_MACHINE_FORCE], force, "machine force")
        scaled_close(out["electrical_power"], dydt[slots[S_ELECTRICAL]], force * abs(l_dot), "electrical power")
        scaled_close(out["winch_loss"], dydt[slots[S_WINCH_LOSS]], force * abs(l_dot), "winch loss")
        close(l_ddot, dydt[slots[S_REEL_SPEED]], "l''")
        close(beta_rate, dydt[slots[S_BETA]], "beta'")
        close(fold(out["alpha"]), aux[A_ALPHA], "alpha")
        for key, slot in (("speed", A_SPEED), ("c_l", A_LIFT_COEFFICIENT), ("c_d", A_DRAG_COEFFICIENT),
                          ("lift", A_LIFT), ("drag", A_DRAG)):
            close(out[key], aux[slot], key)
    if updates.get("tether.drag_model") != "lumped":
        # both pieces of the exact drag integral: the cross-flow changing sign along the line and not
        assert min(pieces.values()) > SAMPLES // 10, pieces


def test_drag_moment_is_the_simulators_on_both_pieces_and_smooth():
    """terms.drag_moment against physics.tether_drag.drag_moment (pure Python) at random (a, b, l), and its first
    and second derivatives continuous across the ends of the inner piece (s* = a / b reaching 0 or l)."""
    require_ocp()
    import casadi as ca

    from tetherwing.ocp import terms
    from tetherwing.physics.tether_drag import drag_moment

    a, b, length = ca.SX.sym("a"), ca.SX.sym("b"), ca.SX.sym("l")
    m = terms.drag_moment(a, b, length)
    grad = ca.gradient(m, ca.vertcat(a, b))
    hess = ca.hessian(m, ca.vertcat(a, b))[0]
    fun = ca.Function("m", [a, b, length], [m, grad, hess])
    py = drag_moment.py_func if hasattr(drag_moment, "py_func") else drag_moment
    rng = np.random.default_rng(21)
    for _ in range(2000):
        aa, bb, ll = rng.uniform(-15, 15), rng.uniform(-0.5, 0.5), rng.uniform(10, 400)
        ref = py(aa, bb, ll)
        got = float(fun(aa, bb, ll)[0])
        assert abs(got - ref) <= 1e-12 * max(abs(ref), 1.0), (aa, bb, ll, got, ref)
    # across s* = l (a = b l) and s* = 0 (a = 0): value, gradient and Hessian continuous
    for aa, bb, ll in ((6.0, 0.05, 120.0), (0.0, 0.2, 80.0), (0.0, -0.2, 80.0)):
        for da, db in ((1.0, 0.0), (0.0, 1.0)):
            lo = [np.array(v, dtype=float) for v in fun(aa - 1e-7 * da, bb - 1e-9 * db, ll)]
            hi = [np.array(v, dtype=float) for v in fun(aa + 1e-7 * da, bb + 1e-9 * db, ll)]
            for k, (x, y) in enumerate(zip(lo, hi)):
                size = max(1.0, float(np.max(np.abs(x))))
                assert np.max(np.abs(x - y)) <= 1e-5 * size, (k, aa, bb, x, y)
    # b = 0 exactly (theta' = 0 at a stroke's turn): finite value and derivatives
    vals = [np.array(v, dtype=float) for v in fun(3.0, 0.0, 100.0)]
    assert all(np.all(np.isfinite(v)) for v in vals) and abs(vals[0].item() - 3.0 * 3.0 * 100.0 ** 2 / 2) < 1e-9


def test_refuses_only_a_varying_wind_and_alpha_control_with_added_mass():
    from tetherwing.errors import InputError
    from tetherwing.ocp.parameters import physics_of

    phys = physics_of(tw.load_preset("rrs-realistic").build().system)
    assert phys.tether_drag_model == "distributed" and phys.reel_out_control == "speed"
    with pytest.raises(InputError) as exc:
        physics_of(tw.load_preset("rrs").with_updates({"wind.model": "eog"}).build().system)
    text = str(exc.value)
    assert "\n" not in text and "varying wind" in text
    require_ocp()
    from tetherwing.ocp.settings import OcpSettings
    from tetherwing.ocp.solve import prepare

    for control in ("alpha", "stroke"):
        with pytest.raises(InputError) as exc:
            prepare(tw.load_preset("rrs-realistic-tuned"), OcpSettings(beta_control=control))
        text = str(exc.value)
        assert "\n" not in text and "added-mass" in text and "--beta-control rate" in text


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
