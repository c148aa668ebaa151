"""The heads-up overlay drawn on each video frame with Pillow: time, speed, spin, the call."""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache

import numpy as np
from PIL import Image, ImageDraw, ImageFont

from ..units import M_TO_IN, MPS_TO_KMH, MPS_TO_MPH, RADS_TO_RPM

CALL_COLOURS = {
    "strike": (235, 64, 52), "ball": (66, 135, 245),
    "goal": (60, 200, 90), "saved": (66, 135, 245), "post": (245, 160, 40), "crossbar": (245, 160, 40),
    "wide": (200, 200, 200), "over": (200, 200, 200), "blocked": (235, 64, 52), "short": (200, 200, 200),
}  # fmt: skip


@cache
def font(size: int) -> ImageFont.FreeTypeFont | ImageFont.ImageFont:
    return ImageFont.load_default(size=size)


@dataclass(frozen=True)
class Hud:
    t: float
    speed: float  # m/s
    spin: float  # rad/s
    title: str = ""
    call: str | None = None  # shown once known
    plate: tuple[float, float] | None = None  # plate_x, plate_z (m)
    where: str | None = None  # a judge's own line, once known (the goal-line crossing)


def draw(frame: np.ndarray, hud: Hud) -> np.ndarray:
    """Draw ``hud`` on a copy-free view of ``frame`` (H, W, 3 uint8), in place; returns it.
    Only the panel's region goes through Pillow, so the cost does not grow with the frame."""
    h, w = frame.shape[:2]
    size = max(12, h // 30)
    lines = [
        hud.title,
        f"t = {hud.t:6.3f} s",
        f"{hud.speed * MPS_TO_MPH:5.1f} mph  {hud.speed * MPS_TO_KMH:5.1f} km/h",
        f"spin {hud.spin * RADS_TO_RPM:5.0f} rpm",
    ]
    if hud.plate is not None:
        lines.append(f"plate x {hud.plate[0] * M_TO_IN:+5.1f} in  z {hud.plate[1] * M_TO_IN:5.1f} in")
    if hud.where:
        lines.append(hud.where)
    lines = [s for s in lines if s]
    pad = size // 2
    line_h = int(size * 1.25)
    box_w = min(w, int(size * 0.62 * max(len(s) for s in lines)) + 2 * pad)
    box_h = min(h, line_h * len(lines) + 2 * pad + (int(size * 1.9) if hud.call else 0))
    region = frame[:box_h, :box_w]
    region //= 2  # darken the panel's background (in place: cheaper than an alpha blend)
    img = Image.fromarray(region)
    d = ImageDraw.Draw(img)
    f = font(size)
    for i, text in enumerate(lines):
        d.text((pad, pad + i * line_h), text, font=f, fill=(255, 255, 255))
    if hud.call:
        big = font(int(size * 1.6))
        d.text((pad, pad + len(lines) * line_h), hud.call.upper(), font=big, fill=CALL_COLOURS.get(hud.call, (255, 255, 255)))
    region[...] = np.asarray(img)
    return frame


@dataclass(frozen=True)
class Legend:
    """Several pitches in one video: a colour swatch and a line per pitch, then notes."""

    title: str
    t: float
    entries: tuple[tuple[str, tuple[int, int, int]], ...]  # text, RGB of its ball
    notes: tuple[str, ...] = ()


def _panel(frame: np.ndarray, lines: list[tuple[str, tuple[int, int, int] | None, tuple[int, int, int]]],
           size: int, right: bool = False) -> None:  # fmt: skip
    """A darkened panel in the top-left (or top-right) corner with (text, swatch colour, text
    colour) lines."""
    h, w = frame.shape[:2]
    pad, line_h, swatch = size // 2, int(size * 1.3), int(size * 0.8)
    indent = any(c is not None for _, c, _ in lines)
    box_w = min(w, int(size * 0.6 * max(len(t) for t, _, _ in lines)) + 3 * pad + (swatch if indent else 0))
    box_h = min(h, line_h * len(lines) + 2 * pad)
    region = frame[:box_h, w - box_w :] if right else frame[:box_h, :box_w]
    region //= 2
    img = Image.fromarray(region)
    d = ImageDraw.Draw(img)
    f = font(size)
    for i, (text, rgb, ink) in enumerate(lines):
        y = pad + i * line_h
        x = pad
        if rgb is not None:
            d.rectangle((pad, y + 2, pad + swatch, y + 2 + swatch), fill=rgb)
        if indent:
            x = 2 * pad + swatch
        d.text((x, y), text, font=f, fill=ink)
    region[...] = np.asarray(img)


def draw_legend(frame: np.ndarray, legend: Legend) -> np.ndarray:
    """Draw ``legend`` on ``frame`` in place: the pitches in the top-left corner, the notes
    (tunnel separations) in the top-right one, where the field's cameras see sky."""
    size = max(11, frame.shape[0] // 40)
    white = (255, 255, 255)
    top = [(legend.title, None, white), (f"t = {legend.t:6.3f} s", None, white)]
    _panel(frame, top + [(text, rgb, white) for text, rgb in legend.entries], size)
    if legend.notes:
        _panel(frame, [(n, None, (235, 235, 170)) for n in legend.notes], size, right=True)
    return frame
