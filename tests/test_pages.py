"""Every generated region of the README and the docs pages is what its block writes from today's code.

A page and its block disagree when a number changed in the code but not in the page (or was typed there):
this fails, and ``python scripts/update_pages.py`` mends it.
"""

import re
from pathlib import Path

import pytest

import tetherwing.cli.page_blocks  # noqa: F401  (registers the blocks that show command output)
from tetherwing.reproduce.pages import BLOCKS, pages, regions, render

ROOT = Path(__file__).resolve().parents[1]
USED = sorted({(name, path.name) for path in pages(ROOT) for name, _ in regions(path.read_text(encoding="utf-8"))})


def test_every_region_names_a_block():
    assert USED, "no generated region in any page"
    for name, page in USED:
        assert name in BLOCKS, f"{page}: <!-- generated: {name} --> has no block in tetherwing.reproduce.pages"


@pytest.mark.slow
@pytest.mark.parametrize("name", sorted({name for name, _ in USED}))
def test_each_region_is_what_its_block_writes(name):
    out = BLOCKS[name]()
    for path in pages(ROOT):
        text = path.read_text(encoding="utf-8")
        if any(n == name for n, _ in regions(text)):
            assert render(text, {name: out}) == text, f"{path.name}: region {name} differs from its block " \
                                                      "(python scripts/update_pages.py --only " + name + ")"


def test_render_replaces_only_the_named_region():
    text = "a\n<!-- generated: x -->\nold\n<!-- /generated -->\nb\n<!-- generated: y -->\nkeep\n<!-- /generated -->\n"
    out = render(text, {"x": "new"})
    assert out == "a\n<!-- generated: x -->\nnew\n<!-- /generated -->\nb\n<!-- generated: y -->\nkeep\n<!-- /generated -->\n"
    assert regions(out) == [("x", "new\n"), ("y", "keep\n")]


# a Python replacement field: {name}, {name[...]}, {name.attr}, {name:.2f} (a MyST role such as {math}` is not one)
PLACEHOLDER = re.compile(r"\{[A-Za-z_]\w*(\.\w+|\[[^\]{}]*\])*(![rsa])?(:[^{}`]*)?\}(?!`)")


def test_no_region_holds_an_unformatted_field():
    """A block's string that lost its f prefix writes its own source text, and the region then matches its block."""
    for path in pages(ROOT):
        for name, body in regions(path.read_text(encoding="utf-8")):
            left = PLACEHOLDER.search(body)
            assert left is None, f"{path.name}: region {name} holds {left.group(0)!r}"


def test_the_placeholder_pattern_finds_a_field_and_passes_a_role():
    assert PLACEHOLDER.search("took {m['before']:.2f} s") and PLACEHOLDER.search("x {value} y")
    assert PLACEHOLDER.search("{math}`f(v)` and {doc}`parameters`") is None
