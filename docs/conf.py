"""Sphinx configuration of the tetherwing documentation site.

Build (README, "Documentation"): ``python -m sphinx -W --keep-going -b html docs docs/_build/html``.
The source folder is ``docs/`` itself, so that every ``docs/*.md`` is a page (the glob toctree of
``index.md`` picks up new ones); the pages of the user guide are in ``docs/site/``; what the build
generates goes to ``docs/_generated/``, ``docs/gallery/``, ``docs/notebooks/`` and
``docs/site/generated/`` (all ignored by git). See ``docs/_ext/tetherwing_docs.py``.
"""

import sys
from pathlib import Path

import tetherwing

DOCS = Path(__file__).resolve().parent
sys.path.insert(0, str(DOCS / "_ext"))

project = "tetherwing"
author = "tetherwing developers"
copyright = "tetherwing developers"
version = release = tetherwing.__version__

extensions = [
    "sphinx.ext.autodoc",
    "sphinx.ext.autosummary",
    "sphinx.ext.mathjax",
    "sphinx-mathjax-offline",        # MathJax copied into the site: the equations render without a network
    "numpydoc",
    "myst_nb",                       # Markdown (MyST) pages and the tutorial notebook
    "sphinx_gallery.gen_gallery",
    "tetherwing_docs",               # the pages generated from the code and the README
]

root_doc = "index"
templates_path = ["_templates"]
exclude_patterns = [
    "_build", "_generated", "_ext", "_templates", "_static", "**.ipynb_checkpoints",
    "gallery/*.ipynb",               # sphinx-gallery's downloadable notebooks, not pages
    "gallery/*.py",
]

# -- Markdown and notebooks (myst-nb, on myst-parser) ------------------------------------------
myst_heading_anchors = 3
nb_execution_mode = "force"          # the tutorial runs when the docs build
nb_execution_raise_on_error = True
nb_execution_timeout = 600
nb_execution_in_temp = True          # the notebook writes its files into a temporary folder

# -- API reference (autodoc, autosummary, numpydoc) --------------------------------------------
autosummary_generate = True
autosummary_imported_members = False
autodoc_default_options = {"members": True, "ignore-module-all": True, "member-order": "bysource"}
autodoc_typehints = "none"           # numpydoc's Parameters sections carry the types
numpydoc_show_class_members = False  # autodoc lists the members; numpydoc's tables would repeat them
numpydoc_class_members_toctree = False
numpydoc_xref_param_type = False

# -- gallery (sphinx-gallery): every example of examples/ runs when the docs build --------------
sphinx_gallery_conf = {
    "examples_dirs": ["../examples"],
    "gallery_dirs": ["gallery"],
    "filename_pattern": r"\.py$",    # execute every example, not only plot_*
    "ignore_pattern": r"__init__\.py",
    "image_scrapers": ("tetherwing_docs.figure_scraper",),
    "reset_argv": "tetherwing_docs.example_argv",
    "within_subsection_order": "tetherwing_docs.GalleryOrder",
    "capture_repr": (),
    "remove_config_comments": True,
    "download_all_examples": False,
    "show_signature": False,
    "backreferences_dir": None,
}

# -- HTML (pydata-sphinx-theme) ----------------------------------------------------------------
html_theme = "pydata_sphinx_theme"
html_title = f"tetherwing {version}"
html_show_sourcelink = False
html_theme_options = {
    "show_toc_level": 2,
    "navigation_with_keys": False,
    "header_links_before_dropdown": 6,
    "secondary_sidebar_items": ["page-toc"],
}
# the left sidebar lists the site's pages and, under the current one, its sections (_templates/sidebar-site-nav.html)
html_sidebars = {"**": ["sidebar-site-nav.html"], "gallery/index": []}
html_static_path = ["_static"]
html_css_files = ["tetherwing.css"]   # wide code blocks scroll, the sidebar's lists (_static/tetherwing.css)
smartquotes_action = "qe"         # quotes and ellipses, but "--" stays "--" (command-line options in the README)
