"""Analytic invariants: motions whose answer is known in closed form.

Truth: mechanics. With no aerodynamic force (rho = 0) a constant-length tether
keeps theta' constant, reeling conserves l^2 theta', and a coasting boom turns
exactly its kinetic energy into generator energy.
"""

import math

import numpy as np
import pytest

import tetherwing as tw
from tetherwing.control import FixedBridle, Phase, Schedule, Segment


def still_air_tether(polar):
    wing = tw.Wing(mass_kg=1.0, span_m=1.0, chord_m=1 / 6, polar=polar)
    return tw.TetheredWing(wing, tw.Wind(10.0, density_kg_m3=0.0))


def one_phase(end, reel=0.0, beta=0.3):
    return Schedule("test", (Phase("only", FixedBridle(beta), end, reel),), (Segment("cycle", 1, 0, 0),))


def test_constant_length_keeps_theta_dot(polar):
    res = tw.simulate(still_air_tether(polar), one_phase(tw.ThetaReaches(1.0)), tw.InitialState(-0.5, 0.05, 80.0))
    assert res.completed
    ph = res.phases[0]
    assert ph.t_end_s == pytest.approx(1.5 / 0.05, rel=1e-12)
    assert ph.theta_dot_end_rad_s == pytest.approx(0.05, rel=1e-12)
    ts = res.to_pandas()
    assert np.allclose(ts.theta_dot_rad_s, 0.05, rtol=1e-12, atol=0)


def test_reeling_conserves_l2_theta_dot(polar):
    res = tw.simulate(still_air_tether(polar), one_phase(tw.LengthReaches(50.0), reel=-3.0),
                      tw.InitialState(0.0, 0.1, 100.0))
    assert res.completed
    ph = res.phases[0]
    assert ph.t_end_s == pytest.approx(50.0 / 3.0, rel=1e-12)
    assert ph.theta_dot_end_rad_s == pytest.approx(0.1 * (100.0 / 50.0) ** 2, rel=1e-9)
    ts = res.to_pandas()
    h = ts.length_m ** 2 * ts.theta_dot_rad_s
    assert np.allclose(h, 1000.0, rtol=1e-9)
    # the drum works against the centripetal pull: E = -integral of m l theta'^2 l' dt = change in kinetic energy
    ke0 = 0.5 * 1.0 * (100 * 0.1) ** 2
    ke1 = 0.5 * 1.0 * (50 * 0.4) ** 2
    assert ph.energy_J == pytest.approx(-(ke1 - ke0), rel=1e-9)


def test_coasting_boom_turns_kinetic_energy_into_generator_energy(polar):
    wing = tw.Wing(mass_kg=2.25, span_m=0.375, chord_m=0.13, polar=polar)
    boom = tw.RigidBoom(wing, tw.Wind(10.0, 0.0), boom_length_m=100.0, boom_mass_kg=15.0,
                        generator_constant_N_m_s=4800.0)
    inertia = 15 * 100 ** 2 / 3 + 2.25 * 100 ** 2
    lam = 4800.0 / inertia
    w0, dtheta = 0.05, 0.5
    res = tw.simulate(boom, one_phase(tw.ThetaReaches(0.0)), tw.InitialState(-dtheta, w0, 100.0))
    ph = res.phases[0]
    # theta' = w0 exp(-lam t); theta = theta0 + w0 (1 - exp(-lam t)) / lam
    t_end = -math.log(1 - lam * dtheta / w0) / lam
    w_end = w0 * math.exp(-lam * t_end)
    assert ph.t_end_s == pytest.approx(t_end, rel=1e-10)
    assert ph.theta_dot_end_rad_s == pytest.approx(w_end, rel=1e-9)
    assert ph.energy_J == pytest.approx(0.5 * inertia * (w0 ** 2 - w_end ** 2), rel=1e-9)
    # the thesis metric on the same motion: trapezoid on linspace(0, 2000, 9000) before t_end, plus t_end
    grid = np.linspace(0.0, 2000.0, 9000)
    grid = np.append(grid[grid < t_end], t_end)
    power = 4800.0 * (w0 * np.exp(-lam * grid)) ** 2
    trap = float(np.sum(0.5 * np.diff(grid) * (power[1:] + power[:-1])))
    assert ph.energy_thesis_J == pytest.approx(trap, rel=1e-9)
