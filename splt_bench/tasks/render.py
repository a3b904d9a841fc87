"""Top-down frames for tasks without a renderer of their own (the toy and SUMO tasks).

A frame is an RGB ``uint8`` array (H, W, 3) drawn with matplotlib's Agg canvas: road lines as
polylines, cars as rotated rectangles (the ego in orange), a window centred on the ego.
highway-env tasks use highway-env's own renderer instead.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

FRAME_PX = (480, 320)          # width, height
EGO, OTHER, ROAD = "#f28e2b", "#4e79a7", "#9a9a9a"


@dataclass(frozen=True)
class Car:
    x: float
    y: float
    heading: float              # rad, counter-clockwise from +x
    length: float = 4.5
    width: float = 1.8
    ego: bool = False


def topdown(cars: Sequence[Car], lines: Sequence[np.ndarray] = (), centre: tuple[float, float]
            | None = None, half_width_m: float = 40.0, marks: Sequence[tuple[float, float, str]]
            = (), title: str = "", size: tuple[int, int] = FRAME_PX, lane_width_m: float = 3.2
            ) -> np.ndarray:
    """One frame: ``lines`` are (K, 2) lane centre polylines in metres, drawn ``lane_width_m``
    wide; ``marks`` are (x, y, label) points."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.collections import LineCollection, PolyCollection
    from matplotlib.figure import Figure

    w, h = size
    ego = next((car for car in cars if car.ego), None)
    cx, cy = centre or ((ego.x, ego.y) if ego else (0.0, 0.0))
    half_h = half_width_m * h / w
    reach = max(half_width_m, half_h) + 10.0
    fig = Figure(figsize=(w / 80, h / 80), dpi=80)
    canvas = FigureCanvasAgg(fig)
    fig.set_facecolor("#dfe6d8")
    ax = fig.add_axes((0, 0, 1, 1))
    points_per_m = w / (2 * half_width_m) * 72 / 80
    near = [line for line in lines if _crosses(line, cx, cy, reach)]     # those in view
    ax.add_collection(LineCollection(near, colors=ROAD, linewidths=lane_width_m * points_per_m,
                                     capstyle="butt", joinstyle="round"))
    shown = [car for car in cars if abs(car.x - cx) < reach and abs(car.y - cy) < reach]
    polygons, colours = [], []
    for car in shown:
        c, s = np.cos(car.heading), np.sin(car.heading)
        corners = np.array([[1, 1], [1, -1], [-1, -1], [-1, 1]]) * [car.length / 2, car.width / 2]
        polygons.append(corners @ np.array([[c, s], [-s, c]]) + [car.x, car.y])
        colours.append(EGO if car.ego else OTHER)
    ax.add_collection(PolyCollection(polygons, facecolors=colours, edgecolors="none", zorder=3))
    for x, y, label in marks:
        ax.plot([x], [y], marker="s", color="#e15759", ms=8, zorder=4)
        ax.annotate(label, (x, y), textcoords="offset points", xytext=(4, 6), fontsize=8)
    ax.set_xlim(cx - half_width_m, cx + half_width_m)
    ax.set_ylim(cy - half_h, cy + half_h)
    ax.set_aspect("equal")
    ax.axis("off")
    if title:
        ax.text(0.01, 0.98, title, transform=ax.transAxes, va="top", fontsize=8)
    canvas.draw()
    return np.asarray(canvas.buffer_rgba())[..., :3].copy()


def _crosses(line: np.ndarray, cx: float, cy: float, reach: float) -> bool:
    """Whether a polyline's bounding box overlaps the square of half-side ``reach``."""
    lo, hi = line.min(0), line.max(0)
    return bool(lo[0] < cx + reach and hi[0] > cx - reach and lo[1] < cy + reach
                and hi[1] > cy - reach)
