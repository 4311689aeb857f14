"""The documentation site's layout: wide code blocks scroll, every page's sections are in its sidebar, formulas
are typeset. (The build itself, ``python -m sphinx -W``, runs in CI; its extension fails it where a page's
sections are missing from the sidebar. These are the cheap checks of the same rules.)"""

import importlib.util
import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
DOCS = ROOT / "docs"


def _ext():
    spec = importlib.util.spec_from_file_location("tetherwing_docs", DOCS / "_ext" / "tetherwing_docs.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def _conf():
    text = (DOCS / "conf.py").read_text(encoding="utf-8")
    return text


def test_wide_code_blocks_scroll_inside_the_article():
    conf = _conf()
    assert re.search(r'html_static_path = \["_static"\]', conf) and '"tetherwing.css"' in conf
    css = (DOCS / "_static" / "tetherwing.css").read_text(encoding="utf-8")
    rule = re.search(r"\.bd-article pre \{([^}]*)\}", css)
    assert rule and "overflow-x: auto" in rule.group(1) and "white-space: pre" in rule.group(1)
    assert re.search(r"div\.highlight pre \{[^}]*max-height:[^}]*overflow-y: auto", css)  # its scroll bar in view


def test_the_sidebar_lists_the_pages_and_the_page_sections():
    assert '"**": ["sidebar-site-nav.html"]' in _conf()
    template = (DOCS / "_templates" / "sidebar-site-nav.html").read_text(encoding="utf-8")
    assert "tw-site-nav" in template and "collapse=True" in template and "maxdepth=3" in template
    ext = _ext()
    page = ('<nav class="tw-site-nav bd-links"><a href="#a">A</a></nav><article><section id="a">\n<h2>A</h2>'
            '<section id="b">\n<h3>B</h3></section></section></article>')
    assert ext.sidebar_gaps(page) == ["b"]
    assert ext.sidebar_gaps(page.replace('<a href="#a">A</a>', '<a href="#a">A</a><a href="#b">B</a>')) == []


def test_bold_run_in_titles_become_sections_of_the_site_page():
    """The README's sections mark their parts with bold run-in titles; the site's page makes them headings, so
    that the sidebar has something to list (engines: smooth pieces, accuracy, agreement, speed)."""
    ext = _ext()
    text = "**Smooth pieces.** The polar is linear.\n\n```\n**not a title**\n```\n\n**Speed** (`bench`): 4 ms.\n"
    out = ext.run_in_headings(text)
    assert out.splitlines()[:3] == ["## Smooth pieces", "", "The polar is linear."]
    assert "**not a title**" in out and "## not a title" not in out
    assert "## Speed\n\n**Speed** (`bench`): 4 ms." in out
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    sections = {title: "\n".join(lines) for _, title, lines in ext.readme_sections(readme)}
    headings = re.findall(r"^## (.+)$", ext.run_in_headings(sections["Engines, accuracy and speed"]), re.M)
    assert len(headings) >= 3, headings


def test_the_energy_yield_formulas_are_typeset():
    text = (DOCS / "energy-yield.md").read_text(encoding="utf-8")
    block = re.search(r"```\{math\}\n(.*?)```", text, re.S)
    assert block and r"\mathrm{AEP} = H \int" in block.group(1) and r"\sum_j" in block.group(1)
    assert "AEP = H ∫" not in text  # the formula as plain code text, as before
    assert "{math}`f(v) = " in text  # the densities of the distributions' table
