"""An animation of a run: the wing, its tether, the forces and the apparent wind, beside time traces.

Left, the plane of motion (downwind to the right): the ground station, the tether (or boom), the wing's
chord line (drawn magnified, at theta - beta in the plot's counterclockwise sense: beta is measured from the
tether towards the chord so that alpha = beta - gamma, physics.aerodynamics), the lift, drag and
apparent-wind vectors at the wing, and a trail of the wing's recent path. Right, theta, the tension and the
power against time with the phases shaded, a moving cursor, and the phase named.

Frames are drawn once each at exact instants (the run sampled with ``sample_dt`` from the engine's dense
output): the static parts once, the moving artists per frame (matplotlib's blitting), and the pixels go to
Pillow (GIF), imageio-ffmpeg (MP4, the optional extra ``video``) or one self-contained HTML page (every
frame a PNG in the page, play/pause, a time slider and a speed choice; no external resource).
"""

from __future__ import annotations

import base64
import html
import io
import math
import os
import tempfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Patch

from ..errors import InputError
from .figures import _mean_power, _spans, clip_extremes, phase_colours, shade_phases
from .labels import axis_label

FORMATS = {".gif": "gif", ".mp4": "mp4", ".html": "html"}
VIDEO_EXTRA = 'pip install "tetherwing[video]"'
DEFAULT_FPS = 10
DEFAULT_SECONDS = 16.0   # the animated span lasts this long by default (--speed sets it otherwise)
MAX_FRAMES = 240         # default cap on the frame count (--max-frames): the HTML page holds every frame; about
                         # 20 ms a frame to draw and encode, so a default animation takes 3-5 s
FINE = 4                 # samples per frame interval, for the trail
TRAIL_FRAMES = 20        # the trail covers the last 20 frame intervals (2 s at 10 frames per second)
VECTOR_SHARE = 0.4       # the 95th percentile of |L| (and of |v_a|) is drawn 0.4 R long, R the largest radius
ARROW_WIDTH = 0.011      # quiver shaft width, a fraction of the motion panel's width (heads scale with it)
DRAG_SHARE = 0.25        # drag, some 10-20 times smaller than lift, on its own scale: its 95th percentile 0.25 R
PAD = 0.2                # the motion panel shows the path's bounding box and this share of R around it


def animation_format(flag, path):
    """The format of an animation by its suffix, or an InputError naming ``flag``."""
    text = os.fspath(path)
    suffix = Path(text).suffix.lower()
    if suffix not in FORMATS:
        what = f"{suffix!r} is not an animation format" if suffix else "has no suffix"
        raise InputError(f"{flag} {text}: {what}; expected a file name ending in .gif, .mp4 or .html")
    return FORMATS[suffix]


def ffmpeg_exe(flag="--out", path="x.mp4"):
    """The ffmpeg that imageio-ffmpeg ships, or an InputError saying how to install it."""
    try:
        import imageio_ffmpeg

        return imageio_ffmpeg.get_ffmpeg_exe()
    except (ImportError, RuntimeError, OSError):
        raise InputError(f"{flag} {path}: MP4 needs ffmpeg from the optional extra video: {VIDEO_EXTRA} "
                         "(or write .gif or .html)") from None


@dataclass(frozen=True)
class Timing:
    """When the frames are: ``n`` frames ``dt_s`` apart from ``t0_s``, shown at ``fps`` per second."""

    t0_s: float
    dt_s: float
    n: int
    fps: float
    speed: float
    capped: bool = False


def timing(t0, t1, speed=None, fps=DEFAULT_FPS, max_frames=MAX_FRAMES):
    """Frames over [t0, t1]: ``speed`` simulated seconds per second of animation (default: the span in 20 s), at
    ``fps`` frames per second; at most ``max_frames`` frames (then fewer per second, at the same speed)."""
    span = max(t1 - t0, 1e-9)
    speed = span / DEFAULT_SECONDS if speed is None else float(speed)
    dt = speed / fps
    n = int(math.floor(span / dt * (1 + 1e-12))) + 1
    if n < 2:  # faster than the whole span in one frame: its two ends, at the frame rate asked for
        dt, n = span, 2
        speed = dt * fps
    capped = n > max_frames
    if capped:
        dt = span / (max_frames - 1)
        n = max_frames
    return Timing(float(t0), float(dt), int(n), float(speed / dt), float(speed), capped)


def _pixels(dpi):
    """Figure size [in] with pixel sides that are multiples of 16 (what H.264 encoders want)."""
    w = 16 * max(1, round(10.0 * dpi / 16))
    h = 16 * max(1, round(5.6 * dpi / 16))
    return w / dpi, h / dpi


def path_box(x, y, radius):
    """(x0, x1, y0, y1) [m]: the wing's path and the ground station, with PAD x R around them."""
    pad = PAD * radius
    return (min(0.0, float(np.min(x))) - pad, max(0.0, float(np.max(x))) + pad,
            min(0.0, float(np.min(y))) - pad, max(0.0, float(np.max(y))) + pad)


def slack_spans(ts, t_end):
    """(start, end) [s] of the periods the tether is slack, up to ``t_end`` (none where slack is not modelled)."""
    if "slack" not in ts:
        return []
    t = np.asarray(ts["t_s"])
    keep = t <= t_end + 1e-9
    return _spans(t[keep], np.asarray(ts["slack"])[keep] > 0.5)


def _scale(values, share, radius):
    v = np.asarray(values, dtype=float)
    ref = float(np.percentile(np.abs(v), 95)) if v.size else 0.0
    return share * radius / ref if ref > 0 else 0.0


class Animator:
    """Draws the frames of ``motion`` (the run sampled every ``timing.dt_s / FINE``) beside the traces of
    ``traces`` (the run at the solver's own instants, which keep the brief peaks)."""

    def __init__(self, motion, traces, timing, dpi=80, title=None):
        self.ts = motion.timeseries
        self.timing = timing
        self.result = traces
        self.title = title or traces.name or traces.system
        t = np.asarray(self.ts["t_s"])
        if t.size < 2:
            raise ValueError("the motion's series has fewer than 2 samples")
        n = min(timing.n, (t.size - 1) // FINE + 1)  # the last frame may fall a rounding error past the run's end
        if n != timing.n:
            timing = Timing(timing.t0_s, timing.dt_s, n, timing.fps, timing.speed, timing.capped)
        self.timing = timing
        self.last = FINE * (timing.n - 1)
        self.t = t
        self.x, self.y = np.asarray(self.ts["x_m"]), np.asarray(self.ts["y_m"])
        theta = np.asarray(self.ts["theta_rad"])
        self.theta = theta
        self.chord_angle = theta - np.radians(self.ts["beta_deg"])
        span = slice(0, self.last + 1)
        self.radius = float(np.max(np.hypot(self.x[span], self.y[span]))) or 1.0
        vax, vay = np.asarray(self.ts["apparent_wind_x_m_s"]), np.asarray(self.ts["apparent_wind_y_m_s"])
        speed = np.hypot(vax, vay)
        with np.errstate(invalid="ignore", divide="ignore"):
            dx, dy = np.where(speed > 0, vax / speed, 0.0), np.where(speed > 0, vay / speed, 0.0)
        lift, drag = np.asarray(self.ts["lift_N"]), np.asarray(self.ts["drag_N"])
        f_scale = _scale(lift[span], VECTOR_SHARE, self.radius)
        d_scale = _scale(drag[span], DRAG_SHARE, self.radius)
        v_scale = _scale(speed[span], VECTOR_SHARE, self.radius)
        # arrows: lift along k x lambda_D, drag along lambda_D, apparent wind as v_a, in metres on the plot
        self.vectors = np.stack([np.stack([-dy * lift, dx * lift], axis=1) * f_scale,
                                 np.stack([dx * drag, dy * drag], axis=1) * d_scale,
                                 np.stack([vax, vay], axis=1) * v_scale], axis=1)
        self.force_ref = 0.0 if f_scale == 0 else VECTOR_SHARE * self.radius / f_scale
        self.drag_ref = 0.0 if d_scale == 0 else DRAG_SHARE * self.radius / d_scale
        self.wind_ref = 0.0 if v_scale == 0 else VECTOR_SHARE * self.radius / v_scale
        self.colours = phase_colours(traces)
        self.names = [p.name for p in traces.phases]
        self.sets = np.asarray(self.ts.get("set", np.zeros(t.size, dtype=int)))
        self.cycles = np.asarray(self.ts.get("cycle", np.zeros(t.size, dtype=int)))
        self.phase = np.asarray(self.ts["phase"], dtype=int)
        self.slack = np.asarray(self.ts["slack"]) > 0.5 if "slack" in self.ts else np.zeros(t.size, bool)
        self._build(dpi)

    # -- the figure --------------------------------------------------------------------------------------
    def _build(self, dpi):
        w, h = _pixels(dpi)
        fig = Figure(figsize=(w, h), dpi=dpi)
        self.canvas = FigureCanvasAgg(fig)
        self.fig = fig
        # the motion panel takes the larger share; its limits are the path's box, its legend sits below it
        grid = fig.add_gridspec(3, 2, width_ratios=[1.15, 1.0], left=0.06, right=0.985, bottom=0.24, top=0.9,
                                wspace=0.16, hspace=0.12)
        ax = fig.add_subplot(grid[:, 0])
        r = self.radius
        span = slice(0, self.last + 1)
        x0, x1, y0, y1 = path_box(self.x[span], self.y[span], r)
        pos = ax.get_position()  # widen the box to the panel's own shape, so that equal axes fill the panel
        shape = (pos.width * fig.get_figwidth()) / (pos.height * fig.get_figheight())
        if (x1 - x0) / (y1 - y0) < shape:
            grow = 0.5 * ((y1 - y0) * shape - (x1 - x0))
            x0, x1 = x0 - grow, x1 + grow
        else:
            grow = 0.5 * ((x1 - x0) / shape - (y1 - y0))
            y0, y1 = y0 - grow, y1 + grow
        ax.set_xlim(x0, x1)
        ax.set_ylim(y0, y1)
        ax.set_aspect("equal", adjustable="box")
        ax.set_xlabel("x [m] (downwind)", fontsize=7)
        ax.set_ylabel("y [m]", fontsize=7)
        ax.tick_params(labelsize=6)
        ax.grid(True, alpha=0.25)
        ax.plot([0], [0], "s", color="0.2", ms=6, zorder=4)
        ax.annotate("ground station", (0, 0), xytext=(4, -10), textcoords="offset points", fontsize=6, color="0.3")
        ax.annotate("wind", xy=(0.2, 0.06), xytext=(0.03, 0.06), xycoords="axes fraction", fontsize=6,
                    color="tab:blue", va="center", arrowprops={"arrowstyle": "->", "color": "tab:blue", "lw": 1.2})
        tether = self.result.system == "tethered-wing"
        self.trail, = ax.plot([], [], "-", color="0.55", lw=0.8, animated=True)
        self.line, = ax.plot([], [], "-", color="0.15", lw=1.0 if tether else 2.5, animated=True)
        self.slack_line, = ax.plot([], [], "--", color="tab:orange", lw=1.2, animated=True)  # a slack tether
        self.chord, = ax.plot([], [], "-", color="tab:purple", lw=2.4, solid_capstyle="round", animated=True)
        self.nose, = ax.plot([], [], "o", color="tab:purple", ms=3, animated=True)
        # the apparent wind, thinner and beneath: drag lies along it and would otherwise be hidden
        self.wind_quiver = ax.quiver([0.0], [0.0], [0.0], [0.0], angles="xy", scale_units="xy", scale=1.0,
                                     color="tab:blue", alpha=0.75, width=0.5 * ARROW_WIDTH, headwidth=4.0,
                                     headlength=5.0, headaxislength=4.5, zorder=4, animated=True)
        self.quiver = ax.quiver(np.zeros(2), np.zeros(2), np.zeros(2), np.zeros(2), angles="xy", scale_units="xy",
                                scale=1.0, color=["tab:green", "tab:red"], width=ARROW_WIDTH,
                                headwidth=3.0, headlength=3.5, headaxislength=3.0, minlength=0.5, zorder=5,
                                animated=True)
        self.chord_len = 0.09 * r
        handles = [Line2D([], [], color="0.15", lw=1.0 if tether else 2.5, label="tether" if tether else "boom"),
                   Line2D([], [], color="tab:purple", lw=2.4, label="chord (magnified), nose dot"),
                   Line2D([], [], color="tab:green", lw=1.5, label=f"lift ({self.force_ref:.3g} N per {VECTOR_SHARE:g} R)"),
                   Line2D([], [], color="tab:red", lw=1.5,
                          label=f"drag ({self.drag_ref:.3g} N per {DRAG_SHARE:g} R, its own scale)"),
                   Line2D([], [], color="tab:blue", lw=1.5,
                          label=f"apparent wind ({self.wind_ref:.3g} m/s per {VECTOR_SHARE:g} R)"),
                   Line2D([], [], color="0.55", lw=0.8, label="trail")]
        if self.slack.any():
            handles.insert(1, Line2D([], [], color="tab:orange", ls="--", lw=1.2, label="slack tether"))
        # below the panel, outside the path (tests/test_animation.py checks the two never overlap)
        ax.legend(handles=handles, fontsize=6, loc="upper center", bbox_to_anchor=(0.5, -0.09), ncol=2,
                  frameon=False, handlelength=1.6, columnspacing=1.2)
        self.clock = ax.text(0.02, 0.98, "", transform=ax.transAxes, fontsize=7, va="top", animated=True,
                             bbox={"boxstyle": "round,pad=0.25", "fc": "white", "ec": "0.7", "alpha": 0.9})
        self.motion_ax = ax
        # the traces, at the solver's own instants over the animated span
        ts = self.result.timeseries
        t = np.asarray(ts["t_s"])
        t_end = self.t[self.last]
        keep = t <= t_end + 1e-9
        kinds = np.array([self.names[i] for i in np.asarray(ts["phase"], dtype=int)])
        self.cursors, self.dots, self.trace_y = [], [], []
        bands = {}
        for row, (col, label) in enumerate((("theta_deg", axis_label("theta_deg")),
                                            ("tension_N", axis_label("tension_N")),
                                            ("power_W", axis_label("power_W")))):
            tax = fig.add_subplot(grid[row, 1])
            tax.plot(t[keep], np.asarray(ts[col])[keep], lw=0.8, color="tab:blue")
            bands.update(shade_phases(tax, self.result, (self.t[0], t_end)))
            for k, (a, b) in enumerate(slack_spans(ts, t_end)):
                span = tax.axvspan(a, b, facecolor="none", edgecolor="tab:orange", hatch="////", lw=0.0, zorder=1.5)
                if k == 0:
                    bands["slack"] = Patch(facecolor="none", edgecolor="tab:orange", hatch="////", label="slack")
            if col == "power_W":
                clip_extremes(tax, t[keep], np.asarray(ts[col])[keep], kinds[keep])
                mean = _mean_power(tax, self.result, (self.t[0], t_end))
                if mean is not None:
                    bands["mean"] = Line2D([], [], color="k", ls="--", lw=1.0, label=f"mean power per "
                                           f"{self.result.segments[0].kind}")
            tax.set_xlim(self.t[0], t_end)
            tax.set_ylabel(label, fontsize=7)
            tax.tick_params(labelsize=6)
            tax.grid(True, alpha=0.25)
            if row < 2:
                tax.tick_params(labelbottom=False)
            else:
                tax.set_xlabel(axis_label("t_s"), fontsize=7)
            self.cursors.append(tax.axvline(self.t[0], color="k", lw=0.9, animated=True))
            self.dots.append(tax.plot([], [], "o", color="k", ms=3, animated=True)[0])
            self.trace_y.append(np.asarray(self.ts[col]))
        fig.legend(handles=list(bands.values()), loc="upper right", bbox_to_anchor=(0.985, 0.995),
                   ncol=min(len(bands), 8), fontsize=6, frameon=False, handlelength=1.2, columnspacing=1.0)
        fig.text(0.05, 0.955, self.title, fontsize=9, weight="bold")
        self.canvas.draw()
        self.background = self.canvas.copy_from_bbox(fig.bbox)
        self.animated = [self.trail, self.line, self.slack_line, self.chord, self.nose, self.wind_quiver, self.quiver,
                         self.clock,
                         *self.cursors, *self.dots]

    # -- one frame ----------------------------------------------------------------------------------------
    def update(self, k):
        """Set the moving artists to frame ``k``."""
        j = FINE * k
        x, y = self.x[j], self.y[j]
        a = max(0, j - FINE * TRAIL_FRAMES)
        self.trail.set_data(self.x[a:j + 1], self.y[a:j + 1])
        slack = bool(self.slack[j])
        self.line.set_data(([], []) if slack else ([0.0, x], [0.0, y]))
        self.slack_line.set_data(([0.0, x], [0.0, y]) if slack else ([], []))
        c = 0.5 * self.chord_len * np.array([math.cos(self.chord_angle[j]), math.sin(self.chord_angle[j])])
        self.chord.set_data([x - c[0], x + c[0]], [y - c[1], y + c[1]])
        self.nose.set_data([x - c[0]], [y - c[1]])  # the leading edge faces the apparent wind
        self.quiver.set_offsets(np.tile([x, y], (2, 1)))
        self.quiver.set_UVC(self.vectors[j, :2, 0], self.vectors[j, :2, 1])
        self.wind_quiver.set_offsets([[x, y]])
        self.wind_quiver.set_UVC(self.vectors[j, 2:, 0], self.vectors[j, 2:, 1])
        i = self.phase[j]
        where = ", ".join(w for w in (f"set {self.sets[j]}" if self.sets[j] else "",
                                      f"cycle {self.cycles[j]}" if self.cycles[j] else "") if w)
        self.clock.set_text(f"t = {self.t[j]:7.2f} s{'   ' + where if where else ''}\n{self.names[i]}"
                            f"{', tether slack' if slack else ''}")
        self.clock.get_bbox_patch().set_edgecolor(self.colours[self.names[i]])
        for cur, dot, yv in zip(self.cursors, self.dots, self.trace_y):
            cur.set_xdata([self.t[j], self.t[j]])
            dot.set_data([self.t[j]], [yv[j]])

    def frame(self, k):
        """RGB pixels (h, w, 3) of frame ``k``."""
        self.update(k)
        self.canvas.restore_region(self.background)
        for artist in self.animated:
            artist.axes.draw_artist(artist) if artist.axes is not None else self.fig.draw_artist(artist)
        return np.asarray(self.canvas.buffer_rgba())[:, :, :3].copy()

    def frames(self):
        for k in range(self.timing.n):
            yield self.frame(k)

    def time_of(self, k):
        return float(self.t[FINE * k])


# -- writers ------------------------------------------------------------------------------------------------
def _image(rgb, colours=96):
    from PIL import Image

    return Image.fromarray(rgb).quantize(colors=colours, method=Image.Quantize.FASTOCTREE, dither=Image.Dither.NONE)


def gif_bytes(animator):
    images = [_image(f) for f in animator.frames()]
    buf = io.BytesIO()
    images[0].save(buf, format="GIF", save_all=True, append_images=images[1:],
                   duration=max(20, int(round(1000.0 / animator.timing.fps))), loop=0)
    return buf.getvalue()


def mp4_bytes(animator, flag="--out", path="x.mp4"):
    import imageio_ffmpeg

    ffmpeg_exe(flag, path)
    first = animator.frame(0)
    h, w = first.shape[:2]
    with tempfile.TemporaryDirectory(prefix="tetherwing-mp4-") as tmp:
        target = os.path.join(tmp, "animation.mp4")
        writer = imageio_ffmpeg.write_frames(target, (w, h), fps=animator.timing.fps, codec="libx264",
                                             pix_fmt_out="yuv420p", quality=6, macro_block_size=16,
                                             ffmpeg_log_level="error")
        writer.send(None)
        writer.send(first)
        for k in range(1, animator.timing.n):
            writer.send(animator.frame(k))
        writer.close()
        return Path(target).read_bytes()


_STYLE = (".tw-anim{display:inline-block;margin:0.5em 0}.tw-anim img{display:block;max-width:100%;"
          "border:1px solid #ccc}.tw-anim-controls{display:flex;align-items:center;gap:0.6em;margin-top:4px;"
          "font:13px sans-serif}.tw-anim-controls input[type=range]{flex:1;min-width:12em}"
          ".tw-anim-controls button{min-width:5.5em}")

_SCRIPT = """(function(){
var root=document.getElementById(%(id)s),frames=%(frames)s,times=%(times)s,names=%(names)s;
var img=root.querySelector("img"),slider=root.querySelector("input[type=range]"),
    button=root.querySelector("button"),label=root.querySelector(".tw-anim-time"),
    speed=root.querySelector("select"),k=0,timer=null,interval=%(interval)s;
function show(i){k=(i+frames.length)%%frames.length;img.src=frames[k];img.setAttribute("data-frame",String(k));
  slider.value=String(k);label.textContent="t = "+times[k].toFixed(2)+" s, "+names[k];}
function tick(){show(k+1);timer=setTimeout(tick,interval/parseFloat(speed.value));}
function play(){if(timer===null){timer=setTimeout(tick,interval/parseFloat(speed.value));}
  button.textContent="pause";button.setAttribute("aria-label","pause");root.setAttribute("data-playing","1");}
function pause(){if(timer!==null){clearTimeout(timer);timer=null;}
  button.textContent="play";button.setAttribute("aria-label","play");root.setAttribute("data-playing","0");}
button.addEventListener("click",function(){if(timer===null){play();}else{pause();}});
slider.addEventListener("input",function(){pause();show(parseInt(slider.value,10));});
show(0);play();
})();"""


def html_fragment(animator, uid="tw-anim", caption=""):
    """The animation as one HTML element (frames as PNG data URLs, controls, script); no external resource."""
    import json

    urls, times, names = [], [], []
    for k in range(animator.timing.n):
        buf = io.BytesIO()
        rgb = animator.frame(k)
        _image(rgb).save(buf, format="PNG", compress_level=1)
        urls.append("data:image/png;base64," + base64.b64encode(buf.getvalue()).decode("ascii"))
        times.append(round(animator.time_of(k), 3))
        names.append(animator.names[animator.phase[FINE * k]])
    h, w = rgb.shape[:2]
    n = len(urls)
    script = _SCRIPT % {"id": json.dumps(uid), "frames": json.dumps(urls), "times": json.dumps(times),
                        "names": json.dumps(names), "interval": f"{1000.0 / animator.timing.fps:.1f}"}
    alt = html.escape(f"animation of {animator.title}: {n} frames")
    options = "".join(f'<option value="{v}"{" selected" if v == "1" else ""}>{t}</option>'
                      for v, t in (("0.25", "¼×"), ("0.5", "½×"), ("1", "1×"), ("2", "2×"), ("4", "4×")))
    cap = f"<figcaption>{caption}</figcaption>" if caption else ""
    return (f'<figure class="tw-anim" id="{html.escape(uid)}" data-frames="{n}"><img src="{urls[0]}" alt="{alt}" '
            f'width="{w}" height="{h}" data-frame="0"><div class="tw-anim-controls">'
            f'<button type="button" aria-label="pause">pause</button>'
            f'<input type="range" min="0" max="{n - 1}" step="1" value="0" aria-label="time">'
            f'<span class="tw-anim-time"></span><label>speed <select aria-label="speed">{options}</select>'
            f"</label></div>{cap}<script>{script}</script></figure>")


def html_page(animator, title=None, caption="", uid="tw-anim"):
    """A whole self-contained HTML page holding ``html_fragment`` between the markers that ``fragment_of`` finds."""
    title = html.escape(title or f"tetherwing: {animator.title}")
    return ("<!DOCTYPE html><html lang=\"en\"><head><meta charset=\"utf-8\"><title>" + title + "</title><style>"
            "body{font-family:sans-serif;margin:1.5em}" + _STYLE + "</style></head><body><h1 style=\"font-size:"
            "1.2em\">" + title + "</h1>" + BEGIN + html_fragment(animator, uid=uid, caption=caption) + END +
            "</body></html>\n")


BEGIN, END = "<!--tw-anim-->", "<!--/tw-anim-->"


def fragment_of(page):
    """The animation element of a page that ``html_page`` wrote (for a report that embeds it)."""
    a, b = page.find(BEGIN), page.find(END)
    if a < 0 or b < a:
        raise ValueError("not an animation page of tetherwing animate")
    return page[a + len(BEGIN):b]


def end_of(result, sets):
    """The end of the first ``sets`` cycles or sets (all of the run where it has fewer, or ``sets`` is None)."""
    t_end = result.phases[-1].t_end_s if result.phases else 0.0
    if sets is None or sets >= len(result.segments):
        return t_end
    return result.segments[sets - 1].t_end_s


STYLE = _STYLE  # for pages that embed fragments (the reproduction report)


def animation_bytes(animator, kind, flag="--out", path=""):
    """The animation's file content in ``kind`` (gif, mp4, html)."""
    if kind == "gif":
        return gif_bytes(animator)
    if kind == "mp4":
        return mp4_bytes(animator, flag, path)
    return html_page(animator).encode("utf-8")
