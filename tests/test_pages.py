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


# a Python replacement field: {name}, {name[...]}, {name.attr}, {name:.2f}; a MyST role ({math}`...`), a bare
# name followed by a backtick and not inside code (no backtick before it), is not one
FIELD = re.compile(r"\{[A-Za-z_]\w*(\.\w+|\[[^\]{}]*\])*(![rsa])?(:[^{}`]*)?\}")
ROLE = re.compile(r"\{[A-Za-z_]\w*\}`")


def unformatted(text):
    """The first replacement field in ``text`` that is not a MyST role, or None."""
    for m in FIELD.finditer(text):
        role = ROLE.match(text, m.start()) and (m.start() == 0 or text[m.start() - 1] != "`")
        if not role:
            return m.group(0)
    return None


def test_no_region_holds_an_unformatted_field():
    """A block's string that lost its f prefix writes its own source text, and the region then matches its block."""
    for path in pages(ROOT):
        for name, body in regions(path.read_text(encoding="utf-8")):
            left = unformatted(body)
            assert left is None, f"{path.name}: region {name} holds {left!r}"


def test_the_placeholder_pattern_finds_a_field_and_passes_a_role():
    assert unformatted("took {m['before']:.2f} s") == "{m['before']:.2f}" and unformatted("x {value} y") == "{value}"
    assert unformatted("(`{p['timed']}`, 3x") == "{p['timed']}" and unformatted("`{command}` took") == "{command}"
    assert unformatted("{math}`f(v)` and {doc}`parameters`") is None
