"""The reproduction report (quick mode): every item present, headline numbers equal `tetherwing run`,
a self-contained page that opens in a browser without a network.
"""

import re
import shutil
import subprocess

import pytest

import tetherwing as tw
import tetherwing.reproduce
from conftest import require
from tetherwing.cli.main import main
from tetherwing.reproduce import reproduce
from tetherwing.reproduce.common import fmt_w

ITEMS = ["table-2.1-2.2", "fig-2.5", "fig-2.6", "fig-2.7-2.8", "fig-2.9", "fig-2.10-2.11", "fig-2.12-2.14",
         "fig-2.15", "boom-comparison", "fig-3.2-3.4", "fig-3.5-3.6", "half-cycle", "table-4.1-4.2",
         "clrs-search", "fig-4.5-4.13", "fig-4.14", "fig-4.15", "fig-4.16", "fig-4.17", "clrs-power",
         "table-4.3-4.4", "fig-4.20-4.25", "fig-4.26", "fig-4.27", "fig-4.28", "fig-4.29", "fig-4.30", "rrs-power",
         "fig-B.1", "fig-B.2-B.4", "fig-B.5", "fig-B.6-B.8", "fig-B.9-B.10", "fig-B.11-B.13", "fig-B.14-B.15",
         "fig-B.16-B.17", "realistic-rrs", "realistic-clrs-tuned"]


@pytest.fixture(scope="module")
def report(tmp_path_factory):
    """One quick report, made through the command line (exit code 0); the items are those reproduce returned."""
    out = tmp_path_factory.mktemp("report")
    made = []

    def keep(*args, **kw):
        made.append(reproduce(*args, **kw, log=lambda *a: None))
        return made[-1]

    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(tetherwing.reproduce, "reproduce", keep)
        assert main(["reproduce", "--quick", "--out", str(out)]) == 0
    items, headline, elapsed = made[0]
    return out, items, headline


@pytest.mark.slow
def test_every_item_present(report):
    out, items, _ = report
    assert [it.id for it in items] == ITEMS
    md = (out / "report.md").read_text()
    page = (out / "report.html").read_text()
    for it in items:
        assert it.title in md
        assert f'id="{it.id}"' in page
        for f in it.figures + it.data:
            assert (out / f).stat().st_size > 0, f
    assert "## Discrepancies, explained" in md


@pytest.mark.slow
def test_the_readme_counts_the_items_this_report_has(report):
    """The README's count and list of items come from scripts/reproduce_facts.py's artifact (it said 36 when the
    report had 38): they are the report's."""
    from tetherwing.reproduce.pages import artifact

    _, items, _ = report
    facts = artifact("reproduce_report.json")
    assert facts["quick"]["items"] == facts["full"]["items"] == [it.id for it in items] == ITEMS


@pytest.mark.slow
def test_headline_numbers_equal_tetherwing_run(report):
    _, _, headline = report
    rows = {r[0]: r for r in headline}
    for label, preset in (("Rigid boom, fixed beta (Tables 2.1/2.2)", "boom-fixed"),
                          ("Rigid boom, variable beta", "boom-variable"), ("Half cycle (Table 3.1)", "half-cycle"),
                          ("CLRS, nearest completing maximum (clrs-tuned)", "clrs-tuned"),
                          ("RRS (Tables 4.3/4.4)", "rrs")):
        r = tw.run(tw.load_preset(preset), record=False)
        assert rows[label][2] == fmt_w(r.average_power("accurate"))
        assert rows[label][3] == fmt_w(r.average_power("thesis"))
    assert rows["CLRS (Tables 4.1/4.2)"][2] == "does not complete"


@pytest.mark.slow
def test_page_is_self_contained(report):
    out, items, _ = report
    page = (out / "report.html").read_text()
    assert not re.search(r'(src|href)="(https?:)?//', page)
    n_anim = sum(len(it.animations) for it in items)
    assert page.count('src="data:image/png;base64,') == sum(len(it.figures) for it in items) + n_anim
    assert "<link" not in page and "<script src" not in page


@pytest.mark.slow
def test_page_embeds_the_animations_of_the_rrs_and_the_boom(report):
    out, items, _ = report
    page = (out / "report.html").read_text()
    by_id = {it.id: it for it in items}
    assert by_id["fig-4.20-4.25"].animations == ["anim-rrs.html"]
    assert by_id["fig-2.7-2.8"].animations == ["anim-boom-fixed.html"]
    ids = re.findall(r'<figure class="tw-anim" id="([^"]+)"', page)
    assert sorted(ids) == ["anim-anim-boom-fixed", "anim-anim-rrs"]  # one player each, distinct ids for the script
    assert page.count('input type="range"') == 2
    for name in ("anim-rrs.html", "anim-boom-fixed.html"):  # also as pages of their own, linked from the Markdown
        assert (out / name).read_text().startswith("<!DOCTYPE html>")
        assert f"]({name})" in (out / "report.md").read_text()


@pytest.mark.slow
def test_page_shows_no_literal_backticks_nor_key_names_on_axes(report):
    out, items, _ = report
    page = (out / "report.html").read_text()
    text = re.sub(r"<script>.*?</script>", "", page, flags=re.S)
    assert "`" not in text
    assert "<code>tetherwing reproduce --quick</code>" in page
    for it in items:  # titles name symbols, not scenario keys
        assert not re.search(r"\b\w+_(deg|m_s|s)\b", it.title), it.title


def test_scan_figures_mark_failures_by_reason_and_overlay_the_thesis():
    import pandas as pd

    from tetherwing.reproduce.common import lines_figure

    frame = pd.DataFrame({"beta1_deg": [30.0, 40.0, 50.0, 60.0, 70.0],
                          "completed": [False, False, True, True, False],
                          "failure_reason": ["stalled", "time_limit", "", "", "stalled"],
                          "failure_stall": ["reversed", "", "", "", "reversed"],
                          "average_power_W": [None, None, 600.0, 700.0, None],
                          "average_power_thesis_W": [None, None, None, None, None]})
    fig = lines_figure(frame, "beta1_deg", ["average_power_W", "average_power_thesis_W"],
                       ["accurate", "thesis metric"], None, "t", thesis=[(65.0, 1050.0, "thesis: 1.05 kW at 65°")])
    ax, strip = fig.axes
    labels = [t.get_text() for t in ax.get_legend().get_texts()]
    # no empty series (the thesis metric has no value), one entry per reason with its count, the thesis's point
    assert labels == ["accurate", "thesis: 1.05 kW at 65°", "stalled (reversed) (2)", "time_limit (1)"]
    assert ax.get_xlabel() == "" and strip.get_xlabel() == "$\\beta_1$ [°]"
    assert ax.get_ylabel() == "average power $\\bar P$ [W]"
    # the failed points are in the strip, none on the power axes' floor
    assert [len(line.get_xdata()) for line in ax.get_lines()] == [2, 1]
    markers = {line.get_label(): line.get_marker() for line in strip.get_lines()}
    assert markers["stalled (reversed) (2)"] != markers["time_limit (1)"]


@pytest.mark.slow
@pytest.mark.browser
def test_page_opens_in_headless_chromium(report, tmp_path):
    exe = shutil.which("chromium") or shutil.which("chromium-browser")
    require(exe is not None, "headless Chromium (Debian package chromium)")
    out, items, _ = report
    r = subprocess.run([exe, "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                        "--disable-background-networking", "--disable-component-update", "--disable-sync",
                        f"--user-data-dir={tmp_path / 'profile'}", "--virtual-time-budget=5000",
                        "--dump-dom", (out / "report.html").as_uri()], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr[-2000:]
    dom = r.stdout
    assert 'id="headline"' in dom
    assert dom.count("<img") == sum(len(it.figures) + len(it.animations) for it in items)
    assert dom.count('data-playing="1"') == 2  # both animations started
    assert "RRS (Tables 4.3/4.4)" in dom
