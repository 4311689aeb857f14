"""Write what the effects' declarations give into the compiled model: their parameter slots and their mode events
that end the run into src/tetherwing/physics/layout.py (between its ``effect-slots`` and ``effect-events`` marks),
and the hooks' chains of terms into src/tetherwing/physics/terms.py (components.terms). Run it after adding or
changing an effect's ``slots``, ``terms`` or ``endings``; ``tests/test_effect_slots.py`` fails until it is run."""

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
    print(f"wrote {path}")


if __name__ == "__main__":
    # First a terms file without terms, from components/terms.py loaded alone: the package's physics imports
    # physics/terms.py, and a stale one (naming a term or an ending that is gone) must not stop the import below
    spec = importlib.util.spec_from_file_location("_effect_terms", SRC / "components" / "terms.py")
    alone = sys.modules[spec.name] = importlib.util.module_from_spec(spec)  # dataclasses look their module up
    spec.loader.exec_module(alone)
    text = LAYOUT.read_text(encoding="utf-8")
    numbers = {k: int(v) for k, v in re.findall(r"^(N_RESET_EVENTS|N_BUILT_IN_OUTCOMES) = (\d+)", text, re.M)}
    _write(TERMS, alone.terms_text(()))

    from tetherwing.components import EFFECTS
    from tetherwing.components.slots import with_slots
    from tetherwing.components.terms import terms_text, with_events

    _write(LAYOUT, with_events(with_slots(text, EFFECTS), EFFECTS, numbers["N_RESET_EVENTS"],
                               numbers["N_BUILT_IN_OUTCOMES"]))
    _write(TERMS, terms_text(EFFECTS))
