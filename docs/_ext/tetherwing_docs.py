"""What the documentation build generates from the code and the README (Sphinx extension).

Nothing here is a second copy of a text: every page of the site that shows the README, the
parameter reference, the command-line help, a run's output or a figure reads it from its one
source when the docs build.

- ``docs/_generated/readme/<slug>.md``: each README section's own text (up to its first
  subsection), its heading made a level-1 heading; the pages include them (``:heading-offset:``
  places a section below the page's title). README links to ``docs/X.md`` become site links.
- ``docs/parameters.md`` is read as ``tetherwing parameters`` prints it now (``source-read``), so
  the page cannot go stale; the file itself stays for readers of the repository (a test compares it).
- ``docs/_generated/cli.md``: ``--help`` of every command; ``run-rrs.txt``: ``tetherwing run rrs``.
- ``docs/_generated/systems.md`` and ``figures/``: each thesis preset run, its numbers and its
  overview figure.
- ``docs/_generated/scenario.schema.json``: ``tetherwing schema``.
- ``docs/notebooks/``: the notebooks of ``examples/notebooks/``, copied so that Sphinx reads them.
- For sphinx-gallery: ``figure_scraper`` (tetherwing's figures are pyplot-free
  ``matplotlib.figure.Figure`` objects, which the matplotlib scraper does not see),
  ``example_argv`` (the output folder the examples take) and ``GalleryOrder``.
"""

from __future__ import annotations

import contextlib
import io
import os
import re
import shutil
import weakref
from pathlib import Path

DOCS = Path(__file__).resolve().parents[1]
ROOT = DOCS.parent
GENERATED = DOCS / "_generated"

#: thesis presets on the systems page, in the thesis's order
THESIS_PRESETS = ("boom-fixed", "boom-variable", "half-cycle", "clrs", "clrs-tuned", "rrs")

#: examples in the gallery's order; any other example follows, by name
GALLERY_ORDER = ("quick_api.py", "plot_run_a_preset.py", "plot_compare_metrics.py", "plot_sweep.py",
                 "custom_schedule.py", "bridle_table.py")


def write_if_changed(path, text):
    """Write ``text`` to ``path`` unless it holds it already (so that Sphinx rebuilds only what changed)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    if path.exists() and path.read_text(encoding="utf-8") == text:
        return
    path.write_text(text, encoding="utf-8")


# -- README sections ---------------------------------------------------------------------------

def slug(title):
    """A heading as a file name: ``Output of `run --json``` -> ``output-of-run-json``."""
    return re.sub(r"[^a-z0-9]+", "-", title.lower()).strip("-")


def readme_sections(text):
    """[(level, title, own lines)] of a Markdown text; the text before the first ``##`` is ``(1, "", lines)``.

    Headings inside fenced code blocks are code, not headings.
    """
    sections = [(1, "", [])]
    fence = None
    for line in text.splitlines():
        stripped = line.lstrip()
        if fence is None and stripped[:3] in ("```", "~~~"):
            fence = stripped[:3]
        elif fence is not None and stripped.startswith(fence):
            fence = None
        elif fence is None:
            m = re.match(r"(#{2,6}) (.+?)\s*#*\s*$", line)
            if m:
                sections.append((len(m.group(1)), m.group(2), []))
                continue
        sections[-1][2].append(line)
    return sections


RUN_IN = re.compile(r"\*\*([^*\n]{2,80}?)\*\*")


def run_in_headings(text, level=2):
    """A README section for the site: a paragraph that opens with a bold run-in title (``**Turbulence** (...)``)
    gets a heading of that title before it, so that the sidebars list it among the page's sections (the README
    keeps its bold titles; fenced code and lists are left alone)."""
    out, fence, blank = [], None, True
    for line in text.splitlines():
        stripped = line.lstrip()
        if fence is None and stripped[:3] in ("```", "~~~"):
            fence = stripped[:3]
        elif fence is not None and stripped.startswith(fence):
            fence = None
        elif fence is None and blank:
            m = RUN_IN.match(line)
            if m:
                out += ["#" * level + " " + m.group(1).rstrip(" .:"), ""]
                if m.group(1).endswith("."):  # a title that is its own sentence: the heading replaces it
                    line = line[m.end():].lstrip()
        out.append(line)
        blank = not line.strip()
    return "\n".join(out)


def site_links(text):
    """README links to ``docs/X.md`` as links within the site (``/X.md`` is relative to the source folder)."""
    return re.sub(r"\]\(docs/([^)\s]+)\)", r"](/\1)", text)


def generate_readme_sections():
    sections = readme_sections((ROOT / "README.md").read_text(encoding="utf-8"))
    folder = GENERATED / "readme"
    seen = set()
    for level, title, lines in sections:
        name = slug(title) if title else "intro"
        if name in seen:
            raise RuntimeError(f"README.md: two sections make the file name {name!r}; the docs include them by name")
        seen.add(name)
        body = run_in_headings("\n".join(lines).strip("\n"))
        if title:
            body = f"# {title}\n\n{body}"
        write_if_changed(folder / f"{name}.md", site_links(body) + "\n")
    for old in folder.glob("*.md"):  # a section renamed in the README: its old file must not linger
        if old.stem not in seen:
            old.unlink()


# -- generated reference pages -----------------------------------------------------------------

def generate_cli_help():
    from tetherwing.cli.main import build_parser

    old = os.environ.get("COLUMNS")
    os.environ["COLUMNS"] = "100"  # argparse wraps to the terminal: the same width on every machine
    try:
        parser = build_parser()
        sub = next(a for a in parser._actions if a.__class__.__name__ == "_SubParsersAction")
        parts = ["# Every command's help", "", "Generated from the command-line parser when the docs build "
                 "(`tetherwing COMMAND --help`).", "", "```text", parser.format_help().rstrip(), "```"]
        for name, command in sub.choices.items():
            parts += ["", f"## `tetherwing {name}`", "", "```text", command.format_help().rstrip(), "```"]
    finally:
        if old is None:
            del os.environ["COLUMNS"]
        else:
            os.environ["COLUMNS"] = old
    write_if_changed(GENERATED / "cli.md", "\n".join(parts) + "\n")


def generate_run_output():
    from tetherwing.cli.main import main

    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        code = main(["run", "rrs"])
    if code != 0:
        raise RuntimeError(f"tetherwing run rrs exited {code} while the docs were built")
    write_if_changed(GENERATED / "run-rrs.txt", "$ tetherwing run rrs\n" + out.getvalue())


def _power(value):
    return "–" if value is None else (f"{value / 1e3:.4g} kW" if abs(value) >= 1e3 else f"{value:.4g} W")


def generate_systems():
    """Each thesis preset: where its numbers come from, what it gives, its overview figure."""
    import tetherwing as tw
    from tetherwing.io import atomic_save_figure

    lines = []
    for name in THESIS_PRESETS:
        scenario = tw.load_preset(name)
        data = scenario.data
        result = tw.run(scenario)
        figure = GENERATED / "figures" / f"{name}.png"
        figure.parent.mkdir(parents=True, exist_ok=True)
        atomic_save_figure(result.plot(), figure, dpi=72)
        verdict = "completed" if result.completed else f"does not complete: {result.failure.message}"
        lines += [f"## `{name}`", "", data["description"] + ".", "",
                  f"*Numbers from:* {data['source']}", ""]
        if data["notes"]:
            lines += [f"*Notes:* {data['notes']}", ""]
        lines += ["| system | verdict | average power (accurate) | thesis metric | Loyd ratio |",
                  "| --- | --- | --- | --- | --- |"]
        accurate = result.average_power("accurate") if result.segments and result.completed else None
        thesis = result.average_power("thesis") if result.segments and result.completed else None
        loyd = f"{result.loyd_ratio():.3g}" if accurate is not None else "–"
        lines += [f"| {data['system']} | {verdict.replace('|', '/')} | {_power(accurate)} | {_power(thesis)} | "
                  f"{loyd} |", "",
                  f"`tetherwing run {name} --plots DIR` writes each of these panels as its own figure; "
                  f"`tetherwing show {name}` prints the scenario file.", "",
                  f"![Overview of {name}: the time series of one run](/_generated/figures/{name}.png)", ""]
    write_if_changed(GENERATED / "systems.md", "\n".join(lines))


API_GROUPS = (("tetherwing.scenario", "Scenarios"), ("tetherwing.simulation", "Running"),
              ("tetherwing.results", "Results"), ("tetherwing.models", "Systems and the polar"),
              ("tetherwing.io", "Polars"), ("tetherwing.control", "Phases, schedules, bridle laws"),
              ("tetherwing.engines", "Engines"), ("tetherwing.sweep", "Sweeps, optimisation, periodic orbits"),
              ("tetherwing.optimize", None), ("tetherwing.analysis", None), ("tetherwing.errors", "Errors"))


def generate_api_top():
    """The names of ``import tetherwing as tw`` (its ``__all__``), by group, at the modules that define them."""
    import tetherwing as tw

    names = {}
    for name in tw.__all__:
        obj = getattr(tw, name)
        module = getattr(obj, "__module__", None)
        if module is None or not module.startswith("tetherwing"):
            continue  # ENGINES, __version__
        path = f"{module}.{getattr(obj, '__name__', name)}"  # tw.run is run_scenario: listed once
        names[path] = path
    out, group, left = [], None, dict(names)
    for prefix, title in API_GROUPS:
        members = sorted((n, path) for n, path in left.items() if path.startswith(prefix + "."))
        if not members:
            continue
        if title is not None:
            group = title
            out += ["", f".. rubric:: {group}", "", ".. autosummary::", ""]
        out += [f"   ~{path}" for _, path in members]
        for n, _ in members:
            del left[n]
    if left:
        raise RuntimeError(f"docs/_ext/tetherwing_docs.py: no API group for {sorted(left)}: add one to API_GROUPS")
    write_if_changed(GENERATED / "api-top.rst", "\n".join(out).lstrip("\n") + "\n")


def generate_schema():
    from tetherwing.cli.schema import schema_text

    write_if_changed(GENERATED / "scenario.schema.json", schema_text())


def copy_notebooks():
    target = DOCS / "notebooks"
    target.mkdir(exist_ok=True)
    sources = sorted((ROOT / "examples" / "notebooks").glob("*.ipynb"))
    for nb in sources:
        data = nb.read_text(encoding="utf-8")
        copy = target / nb.name
        if not copy.exists() or copy.read_text(encoding="utf-8") != data:
            shutil.copyfile(nb, copy)
    for old in target.glob("*.ipynb"):
        if old.name not in {nb.name for nb in sources}:
            old.unlink()


def generate(app):
    generate_readme_sections()
    generate_cli_help()
    generate_schema()
    generate_api_top()
    copy_notebooks()
    generate_run_output()
    generate_systems()


def parameters_from_code(app, docname, source):
    """Read docs/parameters.md as the code generates it now (``tetherwing parameters``), not as last written."""
    if docname == "parameters":
        from tetherwing.scenario import parameters_markdown

        source[0] = parameters_markdown()


_LITERAL = re.compile(r"(``.+?``)")


def plain_bars(app, what, name, obj, options, lines):
    """Read ``|x|`` in a docstring as the absolute value it means, not as a reST substitution.

    The docstrings write magnitudes as |v_a|, |theta'|, |d beta / dt| (and a lone | where a line
    breaks inside one); reST takes those for substitution references, which this project never
    defines. Every | outside inline literals is escaped, except on the lines of a table.
    """
    for i, line in enumerate(lines):
        stripped = line.strip()
        if "|" not in line or stripped.startswith(("+-", "+=")) or (stripped.startswith("|") and stripped.endswith("|")
                                                                      and stripped.count("|") > 2):
            continue  # a grid table's border or row
        parts = _LITERAL.split(line)
        lines[i] = "".join(part if k % 2 else part.replace("|", "\\|") for k, part in enumerate(parts))


# -- sphinx-gallery ----------------------------------------------------------------------------

_SHOWN = weakref.WeakSet()


def figure_scraper(block, block_vars, gallery_conf, **kwargs):
    """Figures an example holds in a global variable (or a list of them) after a block, each shown once."""
    from matplotlib.figure import Figure
    from sphinx_gallery.scrapers import figure_rst

    found = []
    for value in list(block_vars["example_globals"].values()):
        for item in (value if isinstance(value, (list, tuple)) else (value,)):
            if isinstance(item, Figure) and item not in _SHOWN and item not in found:
                found.append(item)
    paths = []
    for fig, path in zip(found, block_vars["image_path_iterator"]):
        fig.savefig(path, dpi=80)
        _SHOWN.add(fig)
        paths.append(path)
    return figure_rst(paths, gallery_conf["src_dir"])


def example_argv(gallery_conf, script_vars):
    """The examples take an output folder as their first argument: one under docs/_build per example."""
    out = DOCS / "_build" / "gallery-output" / Path(script_vars["src_file"]).stem
    out.mkdir(parents=True, exist_ok=True)
    return [str(out)]


class GalleryOrder:
    """Sort key of the gallery: ``GALLERY_ORDER`` first, then by file name."""

    def __init__(self, src_dir):
        self.src_dir = src_dir

    def __call__(self, filename):
        rank = GALLERY_ORDER.index(filename) if filename in GALLERY_ORDER else len(GALLERY_ORDER)
        return (rank, filename)

    def __repr__(self):
        return f"<{type(self).__name__}>"


def sidebar_gaps(html_text):
    """The section ids of a built page (its h2 and h3) that its left sidebar (``nav.tw-site-nav``) does not link."""
    nav = re.search(r'<nav class="tw-site-nav.*?</nav>', html_text, re.S)
    article = html_text.split("<article", 1)[-1].split("</article>", 1)[0]
    ids = re.findall(r'<section id="([^"]+)">\s*(?:<span[^>]*></span>)?<h[23]>', article)
    if nav is None:  # a page without the sidebar (the gallery's index, by html_sidebars)
        return []
    links = set(re.findall(r'href="#([^"]+)"', nav.group(0)))
    return [i for i in ids if i not in links]


def check_sidebars(app, exception):
    """Every page's sections are listed in its left sidebar (a warning, an error under -W, where one is not)."""
    if exception is not None or app.builder.format != "html":
        return
    from sphinx.util import logging

    log = logging.getLogger(__name__)
    for doc in sorted(app.env.found_docs):
        page = Path(app.outdir) / f"{doc}.html"
        if page.exists():
            gaps = sidebar_gaps(page.read_text(encoding="utf-8"))
            if gaps:
                log.warning(f"{doc}: the sidebar does not list the sections {', '.join(gaps)}")


def setup(app):
    app.connect("builder-inited", generate)
    app.connect("build-finished", check_sidebars)
    app.connect("source-read", parameters_from_code)
    app.connect("autodoc-process-docstring", plain_bars, priority=400)  # before numpydoc reads the sections
    return {"version": "1", "parallel_read_safe": True, "parallel_write_safe": True}
