"""The report as Markdown and as one self-contained HTML page (figures embedded)."""

from __future__ import annotations

import base64
import html
import re

from ..io import atomic_write_text
from ..plotting import animation


def _md_table(header, rows):
    lines = ["| " + " | ".join(header) + " |", "| " + " | ".join("---" for _ in header) + " |"]
    lines += ["| " + " | ".join(str(c).replace("|", "\\|") for c in row) + " |" for row in rows]
    return "\n".join(lines)


HEADLINE = ("item", "thesis", "tetherwing, accurate", "tetherwing, thesis metric", "difference (accurate)",
            "explanation")


def markdown(title, preamble, headline, items, sections):
    out = [f"# {title}", "", preamble, "", "## Headline numbers", "", _md_table(HEADLINE, headline), ""]
    out += ["## Items", ""]
    for it in items:
        out += [f"### {it.title}", "", f"- **thesis:** {it.thesis}", f"- **tetherwing:** {it.ours}"]
        if it.difference:
            out.append(f"- **difference:** {it.difference}")
        out.append(f"- **metric:** {it.metric}")
        if it.notes:
            out.append(f"- **note:** {it.notes}")
        if it.data:
            out.append("- **data:** " + ", ".join(f"[{d}]({d})" for d in it.data))
        out.append("")
        out += [f"![{it.id}]({f})" for f in it.figures]
        out += [f"- **animation:** [{a}]({a}) (play/pause, a time slider)" for a in it.animations]
        out.append("")
    out += ["## Discrepancies, explained", ""]
    for heading, text in sections:
        out += [f"### {heading}", "", text, ""]
    return "\n".join(out) + "\n"


_CODE = re.compile(r"`([^`]+)`")


def _inline(text):
    """Escaped text with Markdown's `code` spans as <code> (the page shows no literal backticks)."""
    return _CODE.sub(r"<code>\1</code>", html.escape(str(text)))


def _html_text(text):
    """Minimal Markdown (paragraphs, bullet lists, pipe tables) to HTML."""
    blocks = []
    for block in text.split("\n\n"):
        lines = block.strip().splitlines()
        if not lines:
            continue
        if lines[0].startswith("|"):
            rows = [ln.strip().strip("|").split(" | ") for ln in lines if not set(ln) <= set("|- ")]
            head = "".join(f"<th>{_inline(c.strip())}</th>" for c in rows[0])
            body = "".join("<tr>" + "".join(f"<td>{_inline(c.strip())}</td>" for c in r) + "</tr>" for r in rows[1:])
            blocks.append(f"<table><thead><tr>{head}</tr></thead><tbody>{body}</tbody></table>")
        elif lines[0].startswith("- "):
            blocks.append("<ul>" + "".join(f"<li>{_inline(ln[2:])}</li>" for ln in lines) + "</ul>")
        else:
            blocks.append(f"<p>{_inline(' '.join(lines))}</p>")
    return "\n".join(blocks)


def page(title, preamble, headline, items, sections, folder):
    def img(name):
        data = base64.b64encode((folder / name).read_bytes()).decode("ascii")
        return f'<figure><img alt="{html.escape(name)}" src="data:image/png;base64,{data}"></figure>'
    def anim(name):
        return animation.fragment_of((folder / name).read_text(encoding="utf-8"))
    head = "".join(f"<th>{html.escape(h)}</th>" for h in HEADLINE)
    rows = "".join("<tr>" + "".join(f"<td>{_inline(c)}</td>" for c in r) + "</tr>" for r in headline)
    parts = [f"<h1>{html.escape(title)}</h1>", f"<p>{_inline(preamble)}</p>", "<h2>Headline numbers</h2>",
             f'<table id="headline"><thead><tr>{head}</tr></thead><tbody>{rows}</tbody></table>', "<h2>Items</h2>"]
    for it in items:
        fields = [("thesis", it.thesis), ("tetherwing", it.ours), ("difference", it.difference), ("metric", it.metric),
                  ("note", it.notes)]
        dl = "".join(f"<dt>{k}</dt><dd>{_inline(v)}</dd>" for k, v in fields if v)
        parts.append(f'<section class="item" id="{html.escape(it.id)}"><h3>{_inline(it.title)}</h3><dl>{dl}</dl>'
                     + "".join(img(f) for f in it.figures) + "".join(anim(a) for a in it.animations) + "</section>")
    parts.append("<h2>Discrepancies, explained</h2>")
    for heading, text in sections:
        parts.append(f"<h3>{_inline(heading)}</h3>{_html_text(text)}")
    style = ("body{font-family:sans-serif;max-width:1100px;margin:2em auto;padding:0 1em;line-height:1.4}"
             "table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #bbb;padding:3px 6px;font-size:90%}"
             "figure{display:inline-block;margin:4px}img{max-width:520px}dt{font-weight:bold;float:left;width:7em}"
             "dd{margin-left:8em}section.item{border-top:1px solid #ddd;margin-top:1em}"
             ".tw-anim img{max-width:100%}" + animation.STYLE)
    return ("<!DOCTYPE html><html lang=\"en\"><head><meta charset=\"utf-8\"><title>" + html.escape(title) +
            f"</title><style>{style}</style></head><body>" + "\n".join(parts) + "</body></html>\n")


def write(folder, title, preamble, headline, items, sections):
    atomic_write_text(folder / "report.md", markdown(title, preamble, headline, items, sections), own_dir=True)
    atomic_write_text(folder / "report.html", page(title, preamble, headline, items, sections, folder), own_dir=True)
