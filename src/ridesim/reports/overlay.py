"""Numbers drawn onto video frames: time, speed, a live strip chart of a seat's acceleration.

``--overlay none|basic|full``: ``basic`` is a box with the car's label, time, speed and road;
``full`` adds a strip chart along the bottom of the driver seat's (or another position's)
acceleration z and x (m/s^2, chassis axes, gravity removed: the saved run's ``acc_<position>``)
up to the frame's time, with RMSI(t) (Eq. 10, dT = 0.04 s) and its running mean from the end
of the settling time to now (at the end of the run: ``simulate``'s mean RMSI). A body
exaggeration other than 1 is stated on every frame, whatever the overlay.

Drawn with Pillow onto an RGBA panel the size of the chart only, then blended into the frame
with numpy (a few ms at 1280 x 720).
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np

OVERLAYS = ("none", "basic", "full")
Z_RGB, X_RGB = (255, 170, 40), (90, 200, 255)
CHART_FRACTION = 0.22  # of the frame height, along the bottom


@dataclass(frozen=True)
class Trace:
    """One run's numbers for the overlay (SI): times, a position's acceleration, RMSI."""

    label: str
    position: str
    t: np.ndarray
    acc_z: np.ndarray
    acc_x: np.ndarray
    rmsi_z: np.ndarray
    rmsi_x: np.ndarray
    mean_z: np.ndarray  # running mean of RMSI over settle..t (NaN before the settling time ends)
    mean_x: np.ndarray
    speed_kph: float
    road: str
    exaggerate: float


def running_mean(t: np.ndarray, r: np.ndarray, t0: float) -> np.ndarray:
    """Mean of r over the samples with t0 <= t <= t_k, at every k (NaN before t0)."""
    inside = t >= t0 - 1e-12
    csum = np.cumsum(np.where(inside, r, 0.0))
    count = np.cumsum(inside)
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(count > 0, csum / np.maximum(count, 1), np.nan)


def trace(result, label: str, road: str, exaggerate: float = 1.0, position: str = "driver") -> Trace:
    """The overlay's numbers from a RunResult (ride.postprocess)."""
    from ridesim.ride import metrics

    t, a = result.t, result.acc[position]
    rz, rx = metrics.rmsi(t, a[:, 2]), metrics.rmsi(t, a[:, 0])
    t0 = result.window[0]
    return Trace(label, position, t, a[:, 2].copy(), a[:, 0].copy(), rz, rx, running_mean(t, rz, t0),
                 running_mean(t, rx, t0), result.spec["speed_kph"], road, exaggerate)


@lru_cache(maxsize=16)
def _font(size: int):
    from matplotlib import font_manager
    from PIL import ImageFont

    return ImageFont.truetype(font_manager.findfont("DejaVu Sans"), size)


def _fit(font, text: str, width: float) -> str:
    """``text``, cut with an ellipsis to fit ``width`` pixels."""
    if font.getlength(text) <= width:
        return text
    while text and font.getlength(text + "...") > width:
        text = text[:-1]
    return text + "..."


def _blend(frame: np.ndarray, rgba: np.ndarray, x0: int, y0: int) -> None:
    """Alpha-blend an RGBA array (h x w x 4 uint8) into frame (H x W x 3 uint8) at (x0, y0), in place
    (Pillow's paste with the alpha as mask: 5x faster than numpy here)."""
    from PIL import Image

    h, w = rgba.shape[:2]
    region = frame[y0:y0 + h, x0:x0 + w]
    img = Image.fromarray(region)
    top = Image.fromarray(rgba, "RGBA")
    img.paste(top, (0, 0), top)
    region[:] = np.asarray(img)


class Overlay:
    """Draws ``kind`` (none, basic, full) for one Trace onto frames of width x height.

    The chart's axes and both whole traces are drawn once; a frame shows the traces up to its
    time (the columns left of the cursor) and its own numbers.
    """

    def __init__(self, kind: str, width: int, height: int, tr: Trace, label: bool = False):
        self.kind, self.w, self.h, self.tr, self.label = kind, width, height, tr, label
        self.fs = max(7, int(round(height / 38)))
        self.chart_h = int(round(CHART_FRACTION * height))
        span = np.nanmax(np.abs(np.concatenate([tr.acc_z, tr.acc_x]))) if len(tr.t) else 1.0
        self.a_max = float(max(span, 1e-3)) * 1.1
        self.t_end = float(tr.t[-1]) if len(tr.t) else 1.0
        fs = self.fs
        self.left, self.right = int(3.2 * fs), width - fs
        self.top, self.bottom = int(1.7 * fs), self.chart_h - int(0.6 * fs)
        if kind == "full":
            self._empty, self._traced = self._chart_images()

    def draw(self, frame: np.ndarray, t: float) -> None:
        """Draw the overlay for time ``t`` (s) onto ``frame`` in place."""
        from PIL import Image, ImageDraw

        tr, fs = self.tr, self.fs
        lines = []
        if self.label or self.kind != "none":
            lines.append(tr.label)
        if self.kind != "none":
            lines += [f"t = {t:6.3f} s    {tr.speed_kph:.1f} km/h", tr.road]
        if tr.exaggerate != 1.0:
            lines.append(f"body deformation x {tr.exaggerate:g} (picture only)")
        if lines:
            font = _font(fs)
            lines = [_fit(font, s, self.w - 2 * fs) for s in lines]
            width = int(max(font.getlength(s) for s in lines)) + 2 * fs
            box = Image.new("RGBA", (min(width, self.w), int(len(lines) * fs * 1.3 + fs)), (15, 18, 24, 170))
            d = ImageDraw.Draw(box)
            for k, s in enumerate(lines):
                d.text((fs, int(0.5 * fs + k * 1.3 * fs)), s, font=font,
                       fill=(255, 210, 90, 255) if s.startswith("body deformation") else (240, 240, 240, 255))
            _blend(frame, np.asarray(box), 0, 0)
        if self.kind == "full":
            _blend(frame, self._chart(t), 0, self.h - self.chart_h)

    def _x(self, t):
        return self.left + (self.right - self.left) * np.asarray(t) / self.t_end

    def _chart_images(self) -> tuple[np.ndarray, np.ndarray]:
        """(axes only, axes and both whole traces) as RGBA arrays of the chart's size."""
        from PIL import Image, ImageDraw

        tr, fs = self.tr, self.fs
        img = Image.new("RGBA", (self.w, self.chart_h), (15, 18, 24, 175))
        d = ImageDraw.Draw(img)
        font = _font(fs)
        mid = 0.5 * (self.top + self.bottom)
        d.line([(self.left, mid), (self.right, mid)], fill=(120, 120, 120, 255))
        d.line([(self.left, self.top), (self.left, self.bottom)], fill=(120, 120, 120, 255))
        d.text((2, self.top - 0.2 * fs), f"{self.a_max:.2g}", font=font, fill=(190, 190, 190, 255))
        d.text((2, self.bottom - fs), f"-{self.a_max:.2g}", font=font, fill=(190, 190, 190, 255))
        empty = np.array(img)
        n = len(tr.t)
        step = max(1, n // max(2 * (self.right - self.left), 1))
        xs = self._x(tr.t[::step])
        for a, rgb in ((tr.acc_x, X_RGB), (tr.acc_z, Z_RGB)):
            ys = mid - (0.5 * (self.bottom - self.top)) * np.clip(a[::step] / self.a_max, -1, 1)
            d.line(list(zip(xs.tolist(), ys.tolist())), fill=rgb + (255,), width=max(1, fs // 9))
        return empty, np.array(img)

    def _chart(self, t: float) -> np.ndarray:
        from PIL import Image, ImageDraw

        tr, fs = self.tr, self.fs
        n = int(np.searchsorted(tr.t, t + 1e-12, side="right"))
        k = max(n - 1, 0)
        xc = int(round(float(self._x(min(t, self.t_end))))) if n else self.left
        panel = self._empty.copy()
        panel[:, self.left:xc + 1] = self._traced[:, self.left:xc + 1]
        panel[self.top:self.bottom, xc, :3] = 235  # the cursor

        def fmt(series):
            v = series[k] if n else np.nan
            return "-" if not np.isfinite(v) else f"{v:.3f}"

        head = ((f"{tr.position} seat, m/s^2:  ", (220, 220, 220, 255)),
                (f"a_z {fmt(tr.acc_z)}  RMSI {fmt(tr.rmsi_z)}  mean {fmt(tr.mean_z)}     ", Z_RGB + (255,)),
                (f"a_x {fmt(tr.acc_x)}  RMSI {fmt(tr.rmsi_x)}  mean {fmt(tr.mean_x)}", X_RGB + (255,)))
        font = _font(fs)
        strip_h = min(self.top, self.chart_h)
        strip = Image.fromarray(panel[:strip_h])
        d = ImageDraw.Draw(strip)
        x = self.left
        for s, rgb in head:
            d.text((x, int(0.25 * fs)), s, font=font, fill=rgb)
            x += font.getlength(s)
        panel[:strip_h] = np.asarray(strip)
        return panel
