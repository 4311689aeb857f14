"""`tetherwing animate`: what the frames draw (the chord at the wing's angle of attack, the forces, the tether or
boom), the three formats read back, the HTML page in headless Chromium, and the command's one-line errors."""

import math
import re
import shutil
import subprocess
import sys

import numpy as np
import pytest

import tetherwing as tw
from conftest import require
from tetherwing.cli.main import main
from tetherwing.plotting import animation as anim

# small animations keep these tests at a few seconds: 24 frames at 40 dpi (400 x 224 pixels, _pixels)
SMALL = ["--max-frames", "24", "--dpi", "40"]


def _animator(preset, frames=24, dpi=40, sets=1):
    scenario = tw.load_preset(preset)
    traces = tw.run(scenario, record=True)
    plan = anim.timing(traces.phases[0].t_start_s, anim.end_of(traces, sets), None, anim.DEFAULT_FPS, frames)
    motion = tw.run(scenario, sample_dt=plan.dt_s / anim.FINE)
    return anim.Animator(motion, traces, plan, dpi=dpi)


@pytest.fixture(scope="module")
def rrs_animator():
    return _animator("rrs")


def _wrap_deg(a):
    return (a + 180.0) % 360.0 - 180.0


# -- what a frame draws ----------------------------------------------------------------------------------
@pytest.mark.parametrize("preset", ["rrs", "boom-fixed"])
def test_frames_draw_the_wing_at_its_angle_of_attack(preset):
    """The chord (leading edge -> trailing edge) makes the recorded angle of attack with the apparent wind
    (alpha = beta - gamma, README "The model"), lift is perpendicular to the apparent wind and drag along it,
    and the tether (boom) runs from the ground station to the wing."""
    a = _animator(preset)
    ts = a.ts
    checked = 0
    for k in range(a.timing.n):
        a.update(k)
        j = anim.FINE * k
        (x0, x1), (y0, y1) = a.chord.get_data()
        nose = np.ravel(a.nose.get_data())
        assert np.allclose(nose, [x0, y0])  # the dot marks the leading edge
        vax, vay = ts["apparent_wind_x_m_s"][j], ts["apparent_wind_y_m_s"][j]
        if math.hypot(vax, vay) < 1e-9:
            continue
        alpha = math.degrees(math.atan2(vay, vax) - math.atan2(y1 - y0, x1 - x0))
        assert _wrap_deg(alpha - ts["alpha_deg"][j]) == pytest.approx(0.0, abs=1e-6), (k, alpha)
        lift, drag, wind = a.vectors[j]
        u = np.array([vax, vay]) / math.hypot(vax, vay)
        if abs(ts["lift_N"][j]) > 0:
            assert abs(np.dot(lift, u)) <= 1e-9 * np.linalg.norm(lift)
            assert np.sign(u[0] * lift[1] - u[1] * lift[0]) == np.sign(ts["lift_N"][j])  # lambda_L = k x lambda_D
        assert np.dot(drag, u) == pytest.approx(np.linalg.norm(drag) * np.sign(ts["drag_N"][j]))
        assert wind[0] * u[1] - wind[1] * u[0] == pytest.approx(0.0, abs=1e-9 * a.radius) and np.dot(wind, u) > 0
        (gx, wx), (gy, wy) = a.line.get_data()
        assert (gx, gy) == (0.0, 0.0)
        assert math.hypot(wx, wy) == pytest.approx(ts["length_m"][j], rel=1e-9)
        checked += 1
    assert checked >= a.timing.n - 1


def test_trace_cursor_and_phase_name_follow_the_frame(rrs_animator):
    a = rrs_animator
    k = a.timing.n // 2
    a.update(k)
    t = a.time_of(k)
    assert all(c.get_xdata()[0] == t for c in a.cursors)
    assert a.names[a.phase[anim.FINE * k]] in a.clock.get_text()
    assert f"t = {t:7.2f} s" in a.clock.get_text()
    # the dots sit on the traces of theta, tension and power at that instant
    for dot, col in zip(a.dots, ("theta_deg", "tension_N", "power_W")):
        assert np.ravel(dot.get_data())[1] == a.ts[col][anim.FINE * k]


def test_frames_move_and_are_not_blank(rrs_animator):
    first, later = rrs_animator.frame(0), rrs_animator.frame(12)
    assert first.shape == later.shape == (224, 400, 3)  # 10 x 5.6 in at 40 dpi, sides multiples of 16
    assert first.std() > 20  # a white frame has 0
    assert np.abs(first.astype(int) - later).mean() > 0.1


def _display_path(a):
    span = slice(0, a.last + 1)
    return a.motion_ax.transData.transform(np.c_[a.x[span], a.y[span]])


def test_the_motion_panel_is_large(rrs_animator):
    """The plane of motion fills its panel (limits from the path's box, widened to the panel's shape): at least
    15 square inches whatever the dpi (the fixed 1.8 R x 2.4 R box of before drew 9.5)."""
    a = rrs_animator
    a.canvas.draw()
    pos = a.motion_ax.get_position()
    area = pos.width * a.fig.get_figwidth() * pos.height * a.fig.get_figheight()
    assert area >= 15.0
    (x0, x1), (y0, y1) = a.motion_ax.get_xlim(), a.motion_ax.get_ylim()
    pts = np.r_[np.c_[a.x[:a.last + 1], a.y[:a.last + 1]], [[0.0, 0.0]]]  # the path and the ground station
    assert x0 <= pts[:, 0].min() and pts[:, 0].max() <= x1 and y0 <= pts[:, 1].min() and pts[:, 1].max() <= y1
    assert max(np.ptp(pts[:, 0]) / (x1 - x0), np.ptp(pts[:, 1]) / (y1 - y0)) > 0.6  # it fills one dimension


@pytest.mark.parametrize("preset", ["rrs", "boom-fixed"])
def test_the_legend_is_outside_the_wing_path(preset):
    a = _animator(preset, frames=12)
    a.canvas.draw()
    box = a.motion_ax.get_legend().get_window_extent(a.canvas.get_renderer())
    pts = _display_path(a)
    inside = (pts[:, 0] >= box.x0) & (pts[:, 0] <= box.x1) & (pts[:, 1] >= box.y0) & (pts[:, 1] <= box.y1)
    assert not inside.any()
    assert box.y1 < pts[:, 1].min() or box.x1 < pts[:, 0].min() or box.x0 > pts[:, 0].max() \
        or box.y0 > pts[:, 1].max()  # the legend's box and the path's box do not overlap


def test_force_arrows_can_be_seen(rrs_animator):
    """The 95th percentile of each arrow is at least 8 % of the panel's width: lift and drag each on its own scale
    (drag, 10-20 times smaller, was 3.5 % on the common one), drag drawn above the apparent wind it lies along."""
    a = rrs_animator
    a.canvas.draw()
    width = a.motion_ax.get_window_extent(a.canvas.get_renderer()).width
    pts = _display_path(a)
    span = slice(0, a.last + 1)
    for i in range(3):
        tip = a.motion_ax.transData.transform(np.c_[a.x[span] + a.vectors[span, i, 0],
                                                    a.y[span] + a.vectors[span, i, 1]])
        assert np.percentile(np.hypot(*(tip - pts).T), 95) >= 0.08 * width, i
    assert a.quiver.get_zorder() > a.wind_quiver.get_zorder()


def test_slack_periods_are_shaded_and_the_slack_tether_drawn():
    a = _animator("rrs-realistic-tuned", frames=40)
    spans = anim.slack_spans(a.result.timeseries, a.t[a.last])
    assert spans  # this preset's tether goes slack in its first set
    for tax in a.fig.axes[1:4]:
        hatched = [p for p in tax.patches if p.get_hatch()]
        assert len(hatched) == len(spans)
    labels = [t.get_text() for t in a.motion_ax.get_legend().get_texts()]
    assert "slack tether" in labels
    slack_frames = [k for k in range(a.timing.n) if a.slack[anim.FINE * k]]
    assert slack_frames
    a.update(slack_frames[0])
    assert len(a.slack_line.get_xdata()) == 2 and len(a.line.get_xdata()) == 0
    assert "tether slack" in a.clock.get_text()


def test_no_slack_shading_without_slack(rrs_animator):
    assert not any(p.get_hatch() for tax in rrs_animator.fig.axes[1:4] for p in tax.patches)
    assert "slack tether" not in [t.get_text() for t in rrs_animator.motion_ax.get_legend().get_texts()]


def test_timing_spreads_frames_and_caps_them():
    t = anim.timing(0.0, 64.0, speed=4.0, fps=10, max_frames=1000)
    assert (t.n, t.dt_s, t.fps, t.capped) == (161, 0.4, 10.0, False)  # 64 s at 0.4 s a frame, both ends
    t = anim.timing(0.0, 64.0, speed=4.0, fps=10, max_frames=33)
    assert (t.n, t.dt_s, t.speed, t.capped) == (33, 2.0, 4.0, True) and t.fps == pytest.approx(2.0)


def test_boom_is_drawn_as_an_arm_of_constant_length():
    a = _animator("boom-fixed", frames=12)
    lengths = []
    for k in range(a.timing.n):
        a.update(k)
        (gx, wx), (gy, wy) = a.line.get_data()
        lengths.append(math.hypot(wx, wy))
    assert np.allclose(lengths, tw.load_preset("boom-fixed").data["boom"]["length_m"], rtol=1e-12)  # 100 m
    assert a.line.get_linewidth() > 2  # the arm, thicker than a tether
    assert "boom" in [t.get_text() for t in a.motion_ax.get_legend().get_texts()]


# -- the files -------------------------------------------------------------------------------------------
def test_gif_reads_back_with_every_frame(tmp_path, capsys):
    from PIL import Image

    out = tmp_path / "rrs.gif"
    assert main(["animate", "rrs", "--out", str(out), "--sets", "1", *SMALL]) == 0
    said = capsys.readouterr().out
    n = int(re.search(r"(\d+) frames", said).group(1))
    assert n == 24
    with Image.open(out) as im:
        assert im.format == "GIF" and im.size == (400, 224)
        assert im.n_frames == n
        im.seek(0)
        a = np.asarray(im.convert("RGB"), dtype=int)
        im.seek(n - 1)
        b = np.asarray(im.convert("RGB"), dtype=int)
        assert im.info["duration"] > 0
    assert np.abs(a - b).mean() > 0.1  # the wing moved


def test_mp4_written_where_imageio_ffmpeg_is_installed(tmp_path):
    try:
        import imageio_ffmpeg
    except ImportError:
        imageio_ffmpeg = None
    require(imageio_ffmpeg is not None, "imageio-ffmpeg (the extra video)")
    out = tmp_path / "boom.mp4"
    assert main(["animate", "boom-fixed", "--out", str(out), *SMALL]) == 0
    data = out.read_bytes()
    assert data[4:8] == b"ftyp"  # an ISO base media file
    frames, _ = imageio_ffmpeg.count_frames_and_secs(str(out))
    assert frames == 24


def test_mp4_without_imageio_ffmpeg_says_what_to_install(tmp_path, capsys, monkeypatch):
    monkeypatch.setitem(sys.modules, "imageio_ffmpeg", None)  # import imageio_ffmpeg raises ImportError
    out = tmp_path / "rrs.mp4"
    assert main(["animate", "rrs", "--out", str(out)]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1
    assert 'pip install "tetherwing[video]"' in err and "--out" in err
    assert not out.exists()


def test_html_page_is_self_contained(tmp_path, capsys):
    out = tmp_path / "rrs.html"
    assert main(["animate", "rrs", "--out", str(out), *SMALL]) == 0
    page = out.read_text()
    assert page.startswith("<!DOCTYPE html>")
    assert not re.search(r'(src|href)\s*=\s*["\']?(https?:)?//', page)
    assert "<link" not in page and "<script src" not in page and "@import" not in page
    assert page.count("data:image/png;base64,") == 24 + 1  # every frame, and the first in the img element
    assert re.search(r'<input type="range" min="0" max="23"', page)


def test_write_is_atomic_and_failed_writes_leave_the_old_file(tmp_path, capsys, monkeypatch):
    out = tmp_path / "a.gif"
    out.write_bytes(b"old")
    assert main(["animate", "rrs", "--out", str(out), "--speed", "0", *SMALL]) == 2
    assert out.read_bytes() == b"old"
    monkeypatch.setattr(anim, "gif_bytes", lambda animator: (_ for _ in ()).throw(InterruptedError("stop")))
    with pytest.raises(InterruptedError):
        main(["animate", "rrs", "--out", str(out), *SMALL])
    assert out.read_bytes() == b"old"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.gif"]  # no temporary file left


@pytest.mark.parametrize("args, names", [
    (["--out", "x.avi"], ["--out", ".gif, .mp4 or .html"]),
    (["--out", "x"], ["--out", "no suffix"]),
    (["--out", "x.gif", "--speed", "0"], ["--speed", "[0.001, 1e+06]"]),
    (["--out", "x.gif", "--speed", "-3"], ["--speed", "[0.001, 1e+06]"]),
    (["--out", "x.gif", "--speed", "nan"], ["--speed", "[0.001, 1e+06]"]),
    (["--out", "x.gif", "--speed", "fast"], ["--speed", "[0.001, 1e+06]"]),
    (["--out", "x.gif", "--speed", "2e6"], ["--speed", "[0.001, 1e+06]"]),
    (["--out", "x.gif", "--sets", "0"], ["--sets", "[1, 100000]"]),
    (["--out", "x.gif", "--sets", "two"], ["--sets", "[1, 100000]"]),
    (["--out", "x.gif", "--sets", "1.5"], ["--sets", "[1, 100000]"]),
    (["--out", "x.gif", "--fps", "0"], ["--fps", "[1, 60]"]),
    (["--out", "x.gif", "--max-frames", "1"], ["--max-frames", "[2, 5000]"]),
    (["--out", "x.gif", "--dpi", "1000"], ["--dpi", "[30, 300]"]),
    (["--out", "/proc/x.gif"], ["--out", "/proc"]),
])
def test_bad_options_are_one_line_and_exit_2(args, names, tmp_path, capsys, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert main(["animate", "rrs", *args]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "Traceback" not in err
    for name in names:
        assert name in err
    assert list(tmp_path.iterdir()) == []


# -- in a browser ----------------------------------------------------------------------------------------
# Appended to a copy of the page: what a user does (pause, drag the slider to frame 15), then the page's state
# written into the DOM for --dump-dom to read.
PROBE = """<script>
(function(){
var root=document.querySelector(".tw-anim"),img=root.querySelector("img"),
    slider=root.querySelector("input[type=range]"),button=root.querySelector("button");
var out={playing0:root.getAttribute("data-playing"),src0:img.src};
button.click();
out.playing1=root.getAttribute("data-playing");
slider.value="15";slider.dispatchEvent(new Event("input"));
out.frame=img.getAttribute("data-frame");out.moved=img.src!==out.src0;
out.label=root.querySelector(".tw-anim-time").textContent;
img.decode().then(function(){out.width=img.naturalWidth;out.height=img.naturalHeight;},
                  function(){out.width=-1;}).then(function(){
  var p=document.createElement("pre");p.id="probe";p.textContent=JSON.stringify(out);document.body.appendChild(p);});
})();
</script>"""

STILL = """<script>(function(){var root=document.querySelector(".tw-anim");root.querySelector("button").click();
var s=root.querySelector("input[type=range]");s.value="%d";s.dispatchEvent(new Event("input"));})();</script>"""


def _chromium(tmp_path, *args):
    exe = shutil.which("chromium") or shutil.which("chromium-browser")
    require(exe is not None, "headless Chromium (Debian package chromium)")
    r = subprocess.run([exe, "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                        "--disable-background-networking", "--disable-component-update", "--disable-sync",
                        "--hide-scrollbars", f"--user-data-dir={tmp_path / 'profile'}",
                        "--virtual-time-budget=3000", *args], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr[-2000:]
    return r.stdout


@pytest.fixture(scope="module")
def page(tmp_path_factory):
    out = tmp_path_factory.mktemp("anim") / "rrs.html"
    assert main(["animate", "rrs", "--out", str(out), *SMALL]) == 0
    return out


def _with(page, tmp_path, script, name):
    path = tmp_path / name
    path.write_text(page.read_text().replace("</body>", script + "</body>"))
    return path


@pytest.mark.browser
def test_page_plays_and_its_slider_moves_the_frame_in_headless_chromium(page, tmp_path):
    import json

    dom = _chromium(tmp_path, "--dump-dom", _with(page, tmp_path, PROBE, "probe.html").as_uri())
    got = json.loads(re.search(r'<pre id="probe">(.*?)</pre>', dom, re.S).group(1).replace("&quot;", '"'))
    assert got["playing0"] == "1" and got["playing1"] == "0"  # it starts playing; the button pauses it
    assert got["frame"] == "15" and got["moved"]
    assert (got["width"], got["height"]) == (400, 224)  # the frame decoded at its size
    assert re.fullmatch(r"t = \d+\.\d\d s, phase \d \(.+\)", got["label"])


@pytest.mark.browser
def test_screenshots_are_not_blank_and_differ_between_frames(page, tmp_path):
    from PIL import Image

    shots = {}
    for k in (0, 15):
        shot = tmp_path / f"shot{k}.png"
        _chromium(tmp_path, "--window-size=520,320", f"--screenshot={shot}",
                  _with(page, tmp_path, STILL % k, f"still{k}.html").as_uri())
        shots[k] = np.asarray(Image.open(shot).convert("L"), dtype=float)
    # the same page with the frame hidden: heading and controls only, the threshold's reference
    bare = _with(page, tmp_path, "<style>.tw-anim img{visibility:hidden}</style>" + STILL % 0, "bare.html")
    ref = tmp_path / "bare.png"
    _chromium(tmp_path, "--window-size=520,320", f"--screenshot={ref}", bare.as_uri())
    blank = np.asarray(Image.open(ref).convert("L"), dtype=float)
    # where the frame is: the pixels that differ from the page without it (the frame's box, 400 x 224)
    rows, cols = np.nonzero(np.abs(shots[0] - blank) > 0)
    box = (slice(rows.min(), rows.max() + 1), slice(cols.min(), cols.max() + 1))
    h, w = box[0].stop - box[0].start, box[1].stop - box[1].start
    assert 0.8 * 224 <= h <= 228 and 0.8 * 400 <= w <= 404
    assert shots[0][box].std() > 20  # curves, bands, text: a blank frame has 0
    assert blank[box].std() < 5
    assert np.abs(shots[0][box] - shots[15][box]).mean() > 0.5  # the slider changed the frame shown
