"""Write what the effects' declarations give into the compiled model: their parameter slots, their mode events
that end the run and their own states into src/tetherwing/physics/layout.py (between its ``effect-slots``,
``effect-events`` and ``effect-states`` marks),
and the hooks' chains of terms into src/tetherwing/physics/terms.py (components.terms). Run it after adding or
changing an effect's ``slots``, ``terms``, ``endings`` or ``own_states``; ``tests/test_effect_slots.py`` fails
until it is run."""

import importlib.util
import re
import sys
from pathlib import Path

SRC = Path(__file__).resolve().parents[1] / "src" / "tetherwing"
LAYOUT = SRC / "physics" / "layout.py"
TERMS = SRC / "physics" / "terms.py"


def _write(path, text):
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text(text, encoding="utf-8")
    tmp.replace(path)


def _import_effects():
    for name in [m for m in sys.modules if m == "tetherwing" or m.startswith("tetherwing.")]:
        del sys.modules[name]  # what a failed import left half-made
    from tetherwing.components import EFFECTS

    return EFFECTS


if __name__ == "__main__":
    text = LAYOUT.read_text(encoding="utf-8")
    firsts = r"^(N_RESET_EVENTS|N_BUILT_IN_OUTCOMES|N_BUILT_IN_STATES) = (\d+)"
    numbers = {k: int(v) for k, v in re.findall(firsts, text, re.M)}
    original = TERMS.read_text(encoding="utf-8") if TERMS.exists() else None
    try:
        effects = _import_effects()
    except Exception:
        # a stale physics/terms.py (naming a term or an ending that is gone) stops the package's import: import it
        # again over a terms file without terms (from components/terms.py loaded alone), and put the original back
        # if the import fails for another reason, so that a failed run leaves no file without its terms
        spec = importlib.util.spec_from_file_location("_effect_terms", SRC / "components" / "terms.py")
        alone = sys.modules[spec.name] = importlib.util.module_from_spec(spec)  # dataclasses look their module up
        spec.loader.exec_module(alone)
        _write(TERMS, alone.terms_text(()))
        try:
            effects = _import_effects()
        except Exception:
            if original is None:
                TERMS.unlink()
            else:
                _write(TERMS, original)
            raise
    from tetherwing.components.slots import with_slots
    from tetherwing.components.terms import terms_text, with_events, with_states

    layout = with_events(with_slots(text, effects), effects, numbers["N_RESET_EVENTS"], numbers["N_BUILT_IN_OUTCOMES"])
    layout = with_states(layout, effects, numbers["N_BUILT_IN_STATES"])
    terms = terms_text(effects)  # both texts made before either file is written
    _write(LAYOUT, layout)
    _write(TERMS, terms)
    print(f"wrote {LAYOUT} and {TERMS}")
