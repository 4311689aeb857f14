"""An effect is declared once: its module in ``components`` registers it, its parameter slots and the mode events
that end a run are numbered into ``physics/layout.py``, and its terms are chained into the hooks of
``physics/terms.py``, from its declaration.

Truth: the declarations (``Effect.slots``, ``Effect.order``, ``Effect.terms``, ``Effect.endings``) and the files'
text written from them; a package of one's own with a declared effect in it; the hooks' source in the right-hand
sides.
"""

import importlib
import re
from pathlib import Path

import numpy as np
import pytest

from tetherwing import components
from tetherwing.components import EFFECTS, Effect, declared
from tetherwing.components.slots import slots_text, with_slots
from tetherwing.components.terms import HOOKS, Ending, events_text, terms_text, with_events
from tetherwing.physics import layout, terms
from tetherwing.scenario import load_preset
from tetherwing.scenario.presets import preset_names

LAYOUT = Path(layout.__file__)
TERMS = Path(terms.__file__)
PHYSICS = LAYOUT.parent


def test_the_layout_holds_the_slots_the_declarations_give():
    text = LAYOUT.read_text(encoding="utf-8")
    assert with_slots(text, EFFECTS) == text, "python scripts/write_effects.py"


def test_the_layout_holds_the_endings_and_the_terms_file_the_chains_the_declarations_give():
    text = LAYOUT.read_text(encoding="utf-8")
    assert with_events(text, EFFECTS, layout.N_RESET_EVENTS, layout.N_BUILT_IN_OUTCOMES) == text, \
        "python scripts/write_effects.py"
    assert TERMS.read_text(encoding="utf-8") == terms_text(EFFECTS), "python scripts/write_effects.py"


def test_each_ending_is_a_mode_event_after_the_tethers_and_an_outcome_with_its_own_reason():
    endings = [end for e in EFFECTS for end in e.endings]
    assert [end.name for end in endings] == ["ground"]
    assert layout.N_MODE_EVENTS == layout.N_RESET_EVENTS + len(endings)
    for k, end in enumerate(endings):
        code = getattr(layout, f"OUTCOME_{end.name.upper()}")
        assert getattr(layout, f"M_{end.name.upper()}") == layout.N_RESET_EVENTS + k
        assert code == layout.N_BUILT_IN_OUTCOMES + k and layout.OUTCOMES[code] == (end.name, end.name, None)
        assert "{goal}" in end.message


PROOF_EFFECTS = ("environment", "shear", "pod")  # built on the hooks: their names live in their own modules only


@pytest.mark.parametrize("name", PROOF_EFFECTS)
def test_a_proof_effects_slots_states_and_endings_are_named_only_in_its_own_modules(name):
    e = next(e for e in EFFECTS if e.name == name)
    names = ({slot for slot, _ in e.slots} | {st.slot for st in e.own_states}
             | {f"{kind}_{end.name.upper()}" for end in e.endings for kind in ("M", "OUTCOME")})
    own = {p.split(".")[0] + ".py" for _, p in e.terms} | {p.split(".")[0] + ".py" for end in e.endings
                                                           for p in (end.residual, end.watches)}
    allowed = {PHYSICS / f for f in own} | {LAYOUT, TERMS, Path(importlib.import_module(type(e).__module__).__file__)}
    src = PHYSICS.parent
    users = sorted(str(path.relative_to(src)) for path in src.rglob("*.py") if path not in allowed
                   and any(re.search(rf"\b{n}\b", path.read_text(encoding="utf-8")) for n in names))
    assert names and not users, f"{name}'s {sorted(names)} named in {users}"


def test_the_terms_file_of_no_effects_imports(tmp_path):
    import importlib.util
    import sys

    path = tmp_path / "neutral_terms.py"
    path.write_text(terms_text(()), encoding="utf-8")
    spec = importlib.util.spec_from_file_location("tetherwing.physics._neutral_terms", path)
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module
    try:
        spec.loader.exec_module(module)  # its relative imports resolve in tetherwing.physics
    finally:
        del sys.modules[spec.name]
    assert all(callable(getattr(module, h.function)) for h in HOOKS)
    assert callable(module.ending_residual) and callable(module.watches_endings)


def test_every_hook_is_called_by_a_right_hand_side_and_no_right_hand_side_names_an_effects_term():
    sources = {p.name: p.read_text(encoding="utf-8") for p in PHYSICS.glob("*.py") if p.name != "terms.py"}
    for hook in HOOKS:
        callers = [name for name, text in sources.items() if re.search(rf"\b{hook.function}\(", text)]
        assert callers, f"no right-hand side calls {hook.function}"
    for e in EFFECTS:
        for _, path in e.terms:
            function = path.split(".")[1]
            users = [name for name, text in sources.items()
                     if re.search(rf"\b{function}\b", text) and name != path.split(".")[0] + ".py"]
            assert not users, f"{path} is named outside its module and physics/terms.py: {users}"


class _Toy(Effect):
    name, order = "toy", 99
    # a module of physics, functions it need not hold: the text is checked here, not compiled
    terms = (("line", "pod.line_term"), ("stream", "pod.gust"))
    endings = (Ending("splash", "pod.depth", "pod.wet", "the wing reaches the water", "it splashed before {goal}"),)


def test_a_declared_term_and_ending_are_written_into_the_hooks_after_the_registrys():
    text = terms_text(EFFECTS + (_Toy(),))
    line = text.split("def line_terms(", 1)[1].split("\n\n\n", 1)[0]
    calls = re.findall(r"= (\w+)\(", line)
    registry = [f"{p.split('.')[0]}__{p.split('.')[1]}" for e in EFFECTS for h, p in e.terms if h == "line"]
    assert registry[:2] == ["tether_drag__line_drag_term", "gravity__line_weight_term"]
    assert calls == registry + ["pod__line_term"]
    assert "from .pod import gust as pod__gust" in text
    assert "or pod__wet(model)" in text and "return gravity__watches_ground(model)" in text
    assert "if k == M_SPLASH:\n        return pod__depth(y, model) if pod__wet(model) else 1.0" in text
    events = events_text(EFFECTS + (_Toy(),), layout.N_RESET_EVENTS, layout.N_BUILT_IN_OUTCOMES)
    assert f"M_SPLASH = {layout.N_MODE_EVENTS}  # the wing reaches the water" in events
    assert f"OUTCOME_SPLASH = {max(layout.OUTCOMES) + 1}" in events
    assert f"N_MODE_EVENTS = {layout.N_MODE_EVENTS + 1}" in events
    assert "OUTCOME_GROUND: 'ground'" in events and events.rstrip().endswith("OUTCOME_SPLASH: 'splash'}")


def test_without_effects_every_hook_passes_on_what_it_carries():
    text = terms_text(())
    assert "    f_extra = -0.0\n    w_line = 0.0\n    return f_extra, w_line" in text
    assert "    c_d = " not in text and "return c_d" in text
    assert "return False" in text and "return OUTCOME_NOT_RUN" in text


@pytest.mark.parametrize("terms_of, match", [
    ((("nowhere", "gravity.wing_weight_term"),), "no hook 'nowhere'"),
    ((("line", "wing_weight_term"),), "'module.function' of a module of physics"),
    ((("line", "nonexistent.f"),), "'module.function' of a module of physics"),
    ((("line", "terms.line_terms"),), "'module.function' of a module of physics"),
    ((("line", "x.y__z"), ("boom", "x__y.z")), None),
])
def test_a_term_of_an_unknown_hook_or_not_a_module_function_is_a_model_error(terms_of, match, monkeypatch,
                                                                               tmp_path_factory):
    class Bad(Effect):
        name, order, terms = "bad", 98, terms_of

    if match is None:  # two paths that would import under one name, in a physics folder that has both modules
        from tetherwing.components import terms as generator

        folder = tmp_path_factory.mktemp("physics")
        for module in ("x", "x__y"):
            (folder / f"{module}.py").write_text("")
        monkeypatch.setattr(generator, "PHYSICS", folder)
        with pytest.raises(RuntimeError, match="two terms import as x__y__z"):
            terms_text(EFFECTS[:0] + (Bad(),))
        return
    with pytest.raises(RuntimeError, match=match):
        terms_text(EFFECTS + (Bad(),))


def test_every_effect_slot_is_declared_once_and_numbered_after_the_thesis():
    declared_names = [name for e in EFFECTS for name, _ in e.slots]
    assert len(set(declared_names)) == len(declared_names)
    numbered = {name: getattr(layout, name) for name in dir(layout) if name.startswith("P_")}
    beyond = sorted((k for k, v in numbered.items() if v >= layout.N_THESIS_PARAMS), key=numbered.get)
    assert beyond == declared_names
    assert [numbered[n] for n in beyond] == list(range(layout.N_THESIS_PARAMS, layout.N_PARAMS))
    assert max(v for k, v in numbered.items() if k not in beyond) == layout.N_THESIS_PARAMS - 1


@pytest.mark.parametrize("name", preset_names())
def test_each_effect_fills_exactly_its_slots(name):
    system = load_preset(name).build().system
    for e in EFFECTS:
        p = np.full(layout.N_PARAMS, np.nan)
        e.pack(system.effects.get(e.name) or e.container(), p, system)
        filled = {k for k in range(layout.N_PARAMS) if not np.isnan(p[k])}
        assert filled == {getattr(layout, s) for s, _ in e.slots}, e.name


def test_a_declaration_with_values_that_miss_a_slot_is_a_model_error():
    class Short(Effect):
        name, slots = "short", (("P_SLACK", "-"), ("P_TETHER_DIAMETER", "m"))

        def values(self, obj, system):
            return (1.0,)

    with pytest.raises(RuntimeError, match="1 values for 2 slots"):
        Short().pack(None, np.zeros(layout.N_PARAMS), None)


def test_the_registry_is_every_effect_the_package_declares_in_its_order():
    names = [e.name for e in EFFECTS]
    built = ["tether", "winch", "actuator", "added_mass", "environment", "shear", "pod"]  # a new one may join
    assert [n for n in names if n in built] == built
    assert [e.order for e in EFFECTS] == sorted(e.order for e in EFFECTS)
    assert [type(e) for e in declared(components)] == [type(e) for e in EFFECTS]


def _package(tmp_path, monkeypatch, modules, package):
    root = tmp_path / package
    root.mkdir()
    (root / "__init__.py").write_text("")
    for name, order in modules.items():
        (root / f"{name}.py").write_text(
            "from tetherwing.components import Effect\n\n\n"
            f"class {name.title()}Effect(Effect):\n    name = {name!r}\n    order = {order}\n"
            f"    slots = (('P_{name.upper()}', 'a toy [-]'),)\n")
    monkeypatch.syspath_prepend(str(tmp_path))
    return importlib.import_module(package)


def test_a_module_dropped_into_a_package_is_registered_and_its_slots_numbered(tmp_path, monkeypatch):
    package = _package(tmp_path, monkeypatch, {"drag": 70, "pod": 65}, "toy_registered")
    found = declared(package)
    assert [e.name for e in found] == ["pod", "drag"]
    text = slots_text(EFFECTS + found)
    last = layout.N_PARAMS
    assert re.search(rf"^P_POD = {last}  # a toy \[-\]$", text, re.M)
    assert re.search(rf"^P_DRAG = {last + 1}  # a toy \[-\]$", text, re.M)
    assert text.rstrip().endswith(f"N_PARAMS = {last + 2}")


def test_two_effects_at_one_order_are_a_model_error(tmp_path, monkeypatch):
    package = _package(tmp_path, monkeypatch, {"drag": 70, "pod": 70}, "toy_clash")
    with pytest.raises(RuntimeError, match="two effects declare one order"):
        declared(package)


def _effect(**attrs):
    return type("Declared", (Effect,), {"name": "declared", "order": 97, **attrs})()


@pytest.mark.parametrize("slots, match", [((("P_AREA", "a thesis slot's name [m2]"),), "P_AREA"),
                                          ((("P_TWICE", "-"), ("P_TWICE", "-")), "P_TWICE")])
def test_a_slot_named_as_another_value_or_twice_is_a_model_error(slots, match):
    text = LAYOUT.read_text(encoding="utf-8")
    with pytest.raises(RuntimeError, match=f"slots named twice.*{match}"):
        with_slots(text, EFFECTS + (_effect(slots=slots),))


@pytest.mark.parametrize("name, match", [("time_limit", "already names OUTCOME_TIME_LIMIT"),
                                         ("snap", "already names M_SNAP"),
                                         ("stalled", "already names stalled"),
                                         ("ground", "two endings declare one name")])
def test_an_ending_named_as_a_built_in_event_or_outcome_or_twice_is_a_model_error(name, match):
    text = LAYOUT.read_text(encoding="utf-8")
    end = Ending(name, "toy.depth", "toy.wet", "a toy", "before {goal}")
    with pytest.raises(RuntimeError, match=match):
        with_events(text, EFFECTS + (_effect(endings=(end,)),), layout.N_RESET_EVENTS, layout.N_BUILT_IN_OUTCOMES)


def test_a_hook_that_carries_values_only_partly_among_its_arguments_is_a_model_error():
    from tetherwing.components.terms import Hook

    with pytest.raises(RuntimeError, match="only some are among its arguments"):
        Hook("mixed", "mixed_terms", ("t", "a"), ("a", "b"), ("", ""), "", "(a, b)", "a toy")


@pytest.mark.parametrize("name", ["hit ground", "Ground", "", "2nd"])
def test_an_endings_name_that_cannot_name_an_event_is_a_model_error(name):
    with pytest.raises(RuntimeError, match="an ending's name is lower-case"):
        Ending(name, "gravity.ground_residual", "gravity.watches_ground", "a toy", "before {goal}")


def test_an_effects_own_states_are_numbered_after_the_built_in_ones_and_refused_twice():
    from tetherwing.components.terms import State, states_text, with_states

    extra = _effect(own_states=(State("S_TOY", "toy_m", "a toy [m]", quadrature=False),))
    text = states_text(EFFECTS + (extra,), layout.N_BUILT_IN_STATES)
    assert f"S_TOY = {layout.N_OPTIONAL}  # a toy [m]" in text and "'toy_m')\n" in text
    assert layout.OPTIONAL_STATES[layout.S_WIND_SEEN] == "wind_seen_m" and layout.S_WIND_SEEN in layout.QUADRATURES
    layout_text = LAYOUT.read_text(encoding="utf-8")
    assert with_states(layout_text, EFFECTS, layout.N_BUILT_IN_STATES) == layout_text
    for clash in (State("S_LEAD", "x", "-", False), State("S_NEW", "beta_lead_rad", "-", False)):
        with pytest.raises(RuntimeError, match="effect states named twice"):
            with_states(layout_text, EFFECTS + (_effect(own_states=(clash,)),), layout.N_BUILT_IN_STATES)
    with pytest.raises(RuntimeError, match="a state's slot is named S_"):
        State("wind", "w", "-", True)
