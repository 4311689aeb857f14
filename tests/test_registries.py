"""Components declared once: the schema, the checks, the builder and the engines follow the registries.

Truth: issue 21 and docs/architecture.md ("Registries"): each bridle law and wind model is one
declaration that the schema's choices and keys, the checks and the builder loop over; a law code the
compiled dispatch does not know is the named failure ``unknown_law`` on both engines, never another
law's angle; whether a phase is integrated piece by piece is its law's declaration.
"""

import dataclasses
import math

import pytest

import tetherwing as tw
from tetherwing.components import EFFECTS
from tetherwing.control import BRIDLE_LAWS, FixedBridle
from tetherwing.control.bridle import FALLBACK_LAW, laws_for
from tetherwing.engines import build_plan
from tetherwing.scenario.schema import SCHEDULES, SYSTEM_SECTIONS, sections_for
from tetherwing.scenario.wind_models import WIND_MODELS, model_keys


def keys_of(system, kind):
    return {f"{name}.{f.key}" for name, fields in sections_for(system, kind).items() for f in fields}


@pytest.mark.parametrize("system,kind", [("rigid-boom", "boom-cycle"), ("tethered-wing", "set"),
                                         ("tethered-wing", "half-cycle")])
def test_every_law_of_a_system_is_a_choice_with_its_keys(system, kind):
    keys = keys_of(system, kind)
    laws = laws_for(system)
    if system == "rigid-boom":
        choice = next(f for f in SYSTEM_SECTIONS[system]["bridle"] if f.key == "law")
        expected = {f"bridle.{p.key(prefix=pre)}" for law in laws.values() for p in law.params for pre in ("", "return_")}
        expected |= {f"bridle.{f.key}" for law in laws.values() for f in law.section_fields}
    else:
        choice = next(f for f in SCHEDULES[system][kind] if f.key == "bridle_law")
        phases = (1, 2) if kind == "half-cycle" else (1, 2, 3, 4, 5)
        expected = {f"schedule.{p.key(k)}" for law in laws.values() for p in law.params for k in phases}
    assert choice.choices == tuple(laws)
    assert expected <= keys


def test_the_torque_max_law_is_the_booms_only():
    assert "torque-max" in laws_for("rigid-boom") and "torque-max" not in laws_for("tethered-wing")
    with pytest.raises(tw.InputError, match="bridle_law"):
        tw.load_preset("rrs").with_updates({"bridle_law": "torque-max"})


def test_another_laws_value_is_refused_and_the_fallback_laws_kept():
    sc = tw.load_preset("rrs")
    with pytest.raises(tw.InputError, match="schedule.alpha5_deg is read by the alpha-tracking law only"):
        sc.with_updates({"alpha5_deg": 5.0})
    tracking = sc.with_updates({"bridle_law": "alpha-tracking", "alpha1_deg": 10.0, "alpha2_deg": 12.0})
    built = tracking.build()  # the preset's bridle angles stay (the fallback law's), the phases track
    retractions = [ph for ph in built.schedule.phases if "retraction" in ph.name]
    strokes = [ph for ph in built.schedule.phases if "retraction" not in ph.name]
    assert retractions and {type(ph.bridle).__name__ for ph in strokes} == {"AlphaTrackingBridle"}
    for ph in retractions:  # no alpha5_deg: the retraction holds the fixed law's beta5_deg
        assert isinstance(ph.bridle, FALLBACK_LAW) and ph.bridle.beta_rad == math.radians(0.0)


def test_a_phases_split_is_its_laws_declaration():
    for name, updates in [("rrs", {}), ("rrs", {"bridle_law": "alpha-tracking", "alpha1_deg": 10.0,
                                                "alpha2_deg": 12.0}),
                          ("rrs", {"bridle_law": "alpha-tracking", "alpha1_deg": 10.0, "alpha2_deg": 12.0,
                                   "actuator.time_constant_s": 0.1}),
                          ("boom-variable", {"cycles": 1})]:
        built = tw.load_preset(name).with_updates(updates).build()
        plan = build_plan(built.system, built.schedule, built.initial, built.solver)
        assert list(plan.phases.split) == [ph.bridle.splits(built.system) for ph in built.schedule.phases]
        assert all(plan.phase(i).split == plan.phases.split[i] for i in range(plan.n_phases))
    tracking = tw.load_preset("rrs").with_updates({"bridle_law": "alpha-tracking", "alpha1_deg": 10.0,
                                                   "alpha2_deg": 12.0}).build()
    assert not tracking.schedule.phases[0].bridle.splits(tracking.system)  # alpha is its target: no node crossed


@dataclasses.dataclass(frozen=True)
class Unknown(FixedBridle):
    code = 97  # no branch of physics.laws.bridle_command has it


@pytest.mark.parametrize("engine", ["compiled", "scipy"])
def test_an_unknown_law_code_is_a_named_failure(engine):
    built = tw.load_preset("rrs").with_updates({"sets": 1}).build()
    phases = list(built.schedule.phases)
    phases[1] = dataclasses.replace(phases[1], bridle=Unknown(phases[1].bridle.beta_rad))
    schedule = dataclasses.replace(built.schedule, phases=tuple(phases))
    result = tw.simulate(built.system, schedule, built.initial, engine=engine, solver=built.solver, record=False)
    assert not result.completed
    assert result.failure.reason == "unknown_law" and result.failure.phase_index == 1
    assert "bridle law (code 97) has no compiled function" in result.failure.message
    assert result.phases[0].outcome == "completed"


def test_every_wind_model_is_a_choice_and_every_key_it_reads_exists():
    wind = {f.key: f for f in sections_for("tethered-wing", "set")["wind"]}
    assert wind["model"].choices == tuple(WIND_MODELS)
    for key in model_keys():
        assert key in wind
    for model in WIND_MODELS.values():
        assert set(model.required) <= set(model.reads)


def test_a_key_of_another_wind_model_is_refused_by_the_registry():
    sc = tw.load_preset("rrs")
    for key, value in [("gust_m_s", 2.0), ("turbulence_intensity", 0.1), ("file", "w.csv"),
                       ("times_s", [0.0, 1.0])]:
        readers = model_keys()[key]
        with pytest.raises(tw.InputError, match=f"wind.{key} is read by wind.model {' and '.join(readers)} only"):
            sc.with_updates({f"wind.{key}": value})


def test_a_stepping_wind_is_the_wind_models_declaration():
    assert [m.name for m in WIND_MODELS.values() if m.steps] == ["steps"]
    with pytest.raises(tw.InputError, match="wind.model steps"):
        tw.load_preset("rrs").with_updates({"wind.model": "steps", "wind.times_s": [0.0, 5.0],
                                            "wind.speeds_m_s": [10.0, 11.0], "wing.added_mass": True,
                                            "actuator.time_constant_s": 0.1})


def test_every_effect_declares_its_keys_in_the_schema():
    for effect in EFFECTS:
        for system in effect.systems:
            kind = "boom-cycle" if system == "rigid-boom" else "set"
            keys = keys_of(system, kind)
            assert {f"{effect.section}.{f.key}" for f in effect.fields} <= keys


def test_loyds_wind_is_the_effect_that_changes_what_the_wing_meets():
    """Loyd's wind is asked of the registered effects (``Effect.run_wind_m_s``): a neutral effect never gives one,
    so the thesis's model keeps the free stream's mean; with shear it is the mean the wing met at its height."""
    for effect in EFFECTS:
        assert effect.run_wind_m_s(effect.container(), [-1] * 32, [0.0] * 32, [1.0] * 32, 1.0) is None, effect.name
    thesis = tw.run("half-cycle", record=False)
    assert thesis.loyd_wind_m_s == tw.load_preset("half-cycle").get("wind.speed_m_s")
    sheared = tw.load_preset("rrs-vertical")
    if sheared.get("wind.shear") == "none":
        sheared = sheared.with_updates({"wind.shear": "power", "wind.shear_exponent": 1 / 7})
    res = tw.run(sheared.with_updates({"sets": 1}), record=False)
    speed = sheared.get("wind.speed_m_s")
    assert res.loyd_wind_m_s != speed and math.isfinite(res.loyd_wind_m_s)
    # Loyd's limit goes as V^3 (2/27 rho S V^3 C_L^3 / C_D^2): the sheared run's is the uniform wind's at that mean
    uniform = tw.run(sheared.with_updates({"sets": 1, "wind.shear": "none", "wind.shear_exponent": None,
                                           "wind.roughness_length_m": None}), record=False)
    assert uniform.loyd_wind_m_s == speed
    assert res.loyd_limit_W == pytest.approx(uniform.loyd_limit_W * (res.loyd_wind_m_s / speed) ** 3, rel=1e-12)


def test_two_effects_that_each_give_loyds_wind_are_a_model_error(monkeypatch):
    sheared = tw.load_preset("rrs-vertical")
    if sheared.get("wind.shear") == "none":
        sheared = sheared.with_updates({"wind.shear": "power", "wind.shear_exponent": 1 / 7})
    other = next(e for e in EFFECTS if e.name != "shear")
    monkeypatch.setattr(type(other), "run_wind_m_s", lambda self, obj, slots, y0, y_end, t_run: 5.0)
    with pytest.raises(RuntimeError, match="more than one effect"):
        tw.run(sheared.with_updates({"sets": 1}), record=False)
