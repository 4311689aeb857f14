"""Truth: the counts the docs' prose states are the lists it gives, and the thresholds it names are the code's.

docs/architecture.md says how many source files each proof effect touched and names them; README "Periodic
orbits" says below which value a multiplier is shown as ~0. A count that is not its list, a file that no longer
exists, or a threshold the page generator does not use fails here.
"""

import re
from pathlib import Path

import pytest

from tetherwing.reproduce.pages import MULTIPLIER_ZERO

ROOT = Path(__file__).resolve().parents[1]


def _bullets(section):
    text = (ROOT / "docs" / "architecture.md").read_text(encoding="utf-8")
    body = text.split(f"## {section}", 1)[1].split("\n## ", 1)[0]
    return [b.split("\n\n")[0] for b in re.split(r"\n- ", body)[1:]]  # a bullet ends at a blank line


@pytest.mark.parametrize("bullet", _bullets("What the proof effects touched (issue 21)"),
                         ids=lambda b: b.split("**")[1] if "**" in b else b[:20])
def test_each_proof_effect_names_as_many_files_as_it_counts(bullet):
    count = int(re.search(r"(\d+) files", bullet).group(1))
    files = {f for f in re.findall(r"`([\w/]+\.py)`", bullet)}
    assert len(files) == count, f"says {count} files, names {sorted(files)}"
    for f in files:
        assert (ROOT / "src" / "tetherwing" / f).is_file(), f


def test_the_proof_effects_section_is_read():
    assert len(_bullets("What the proof effects touched (issue 21)")) >= 3  # else the test above has no cases


def test_the_readme_threshold_of_a_zero_multiplier_is_the_generators():
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    said = re.search(r"the table's ~0: below ([0-9.e-]+)", readme).group(1)
    assert float(said) == MULTIPLIER_ZERO
