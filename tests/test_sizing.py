"""The sizing rule of the realistic system (tetherwing.models.sizing): its reference, its fixed point, the presets.

Truth: (1) at the reference's own rating the scaled ground station is the reference (the TU Delft 20 kW
station's published numbers); (2) the sized tether carries the rated force at the reference's working stress,
and the operating tension is Loyd's crosswind optimum with the tether's drag of that diameter, at the best
angle of attack (a fixed point checked from its definition); (3) the shipped realistic presets are what
scripts/size_realistic.py writes from the rule.
"""

import importlib.util
import math
from pathlib import Path

import pytest

import tetherwing as tw
from tetherwing.models.sizing import DELFT, ground_station, size, tether_diameter

SCRIPT = Path(__file__).resolve().parents[1] / "scripts" / "size_realistic.py"


def test_the_reference_scaled_to_its_own_rating_is_itself():
    assert tether_diameter(4000.0) == pytest.approx(0.004, rel=1e-15)
    assert DELFT.working_stress_Pa == pytest.approx(4000.0 / (math.pi * 0.002 ** 2), rel=1e-15)
    gs = ground_station(4000.0, 8.0, 0.004)
    assert gs["drum_radius_m"] == pytest.approx(0.1615, rel=1e-14)
    assert gs["drum_mass_kg"] == pytest.approx(0.204 * 6.2 ** 2 / 0.1615 ** 2, rel=1e-14)  # 300.7 kg
    assert gs["drum_mass_kg"] == pytest.approx(300.7, abs=0.05)
    assert gs["max_power_W"] == pytest.approx(20000.0, rel=1e-14)
    assert gs["coulomb_friction_N"] == pytest.approx(122.0, rel=1e-14)
    assert gs["viscous_friction_N_s_m"] == pytest.approx(30.6, rel=1e-14)


def _wing():
    return tw.load_preset("rrs").build().system.wing


@pytest.mark.parametrize("length", [30.0, 200.0])
def test_the_sizing_is_the_fixed_point_of_its_rule(length):
    wing = _wing()
    s = size(wing, 1.23, 10.0, length, 12.0, 0.958, safety_factor=1.5)
    assert s.tether_diameter_m == pytest.approx(tether_diameter(s.rated_force_N), rel=1e-15)
    assert s.rated_force_N == pytest.approx(1.5 * s.operating_tension_N, rel=1e-15)
    extra = 0.958 * s.tether_diameter_m * length / (4.0 * wing.area_m2)
    alpha, c_l, c_d = wing.loyd_point(extra)
    assert s.operating_tension_N == pytest.approx(2 / 9 * 1.23 * wing.area_m2 * 100.0 * c_l ** 3 / c_d ** 2, rel=1e-9)
    merit = lambda a: (lambda cl, cd: cl ** 3 / (cd + extra) ** 2)(*wing.polar.wing(wing.aspect_ratio,
                                                                                   wing.span_efficiency)(a))
    for da in (-0.01, 0.01):
        assert merit(alpha) >= merit(alpha + da)
    # a longer tether drags more: less tension, a thinner line, a smaller bound
    longer = size(wing, 1.23, 10.0, 2 * length, 12.0, 0.958)
    assert longer.operating_tension_N < s.operating_tension_N and longer.loyd_power_W < s.loyd_power_W


def test_without_tether_drag_the_operating_tension_is_loyds():
    """C_D,t = 0: the operating tension is (2/9) rho S V^2 C_L^3 / C_D^2 at the wing's own Loyd point, whatever
    the length (the crosswind optimum reels out at V / 3 with the apparent wind 2/3 V C_L / C_D)."""
    wing = _wing()
    _, c_l, c_d = wing.loyd_point()
    for length in (20.0, 500.0):
        s = size(wing, 1.23, 10.0, length, 12.0, 0.0)
        assert s.operating_tension_N == pytest.approx(2 / 9 * 1.23 * wing.area_m2 * 100.0 * c_l ** 3 / c_d ** 2,
                                                      rel=1e-12)


@pytest.mark.parametrize("name", ["rrs-realistic", "clrs-tuned-realistic"])
def test_the_realistic_presets_are_what_the_sizing_script_writes(name):
    spec = importlib.util.spec_from_file_location("size_realistic", SCRIPT)
    script = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(script)
    base = {v: k for k, v in script.BASES.items()}[name]
    expected, _ = script.realistic(base, script.THESIS_LENGTH_M)
    shipped = tw.load_preset(name)
    for section in ("tether", "winch", "actuator", "wing", "schedule", "wind"):
        for key, value in expected.data[section].items():
            assert shipped.data[section][key] == pytest.approx(value, rel=1e-12) if isinstance(value, float) \
                else shipped.data[section][key] == value, f"{section}.{key}"


def _as_written(value, text):
    """``value`` rounded to the significant digits of ``text`` (a number as a page writes it)."""
    digits = len(text.replace(".", "").lstrip("0"))
    return float(f"{value:.{digits}g}")


@pytest.mark.parametrize("pattern, value", [
    (r"at its 4 kN rated force, ([\d.]+) MPa", DELFT.working_stress_Pa / 1e6),
    (r"Coulomb friction ([\d.]+) F_r", DELFT.coulomb_friction_N / DELFT.rated_force_N),
    (r"viscous friction ([\d.]+) F_r / v_r", DELFT.viscous_friction_N_s_m * DELFT.rated_speed_m_s / DELFT.rated_force_N),
    (r"power ([\d.]+) F_r v_r", DELFT.rated_power_W / (DELFT.rated_force_N * DELFT.rated_speed_m_s)),
    (r"M = ([\d.]+) s × F_r / v_r", DELFT.time_constant_s),
    (r"the drum radius ([\d.]+) d", DELFT.drum_radius_m / DELFT.tether_diameter_m),
    (r"that is ([\d.]+) kg at the\s+tether", DELFT.drum_mass_kg),
])
def test_the_reference_ratios_docs_realistic_states_are_the_references(pattern, value):
    """docs/realistic.md's sizing rule states the reference station's working stress and ratios: each is what the
    reference's published numbers give, to the digits written."""
    import re

    page = (Path(__file__).resolve().parents[1] / "docs" / "realistic.md").read_text(encoding="utf-8")
    written = re.search(pattern, page).group(1)
    assert float(written) == _as_written(value, written)
