"""The committed towns (``tasks/towns/``): net and route files, ego routes with centrelines."""

from __future__ import annotations

import json
from dataclasses import dataclass
from functools import cache
from pathlib import Path

import numpy as np

from splt_bench.core.errors import SpecError
from splt_bench.core.resources import tasks_dir


@dataclass(frozen=True)
class Route:
    """An ego route and its centreline sampled by odometer ``s`` (m): x, y, heading (rad).

    The centreline is SUMO's path smoothed by a Gaussian of ``SMOOTHING_M``, so junction turns
    have radii a car can drive (SUMO's own corners reach 3 m)."""

    id: str
    edges: tuple[str, ...]
    length_m: float
    s: np.ndarray
    x: np.ndarray
    y: np.ndarray
    heading: np.ndarray             # unwrapped, so it can be interpolated


@dataclass(frozen=True)
class Town:
    name: str
    net_file: Path
    route_file: Path
    routes: tuple[Route, ...]
    background_routes: int


SMOOTHING_M = 4.0    # std of the Gaussian that rounds SUMO's sharp junction corners


def _smooth(values: np.ndarray, step_m: float) -> np.ndarray:
    sigma = SMOOTHING_M / step_m
    offsets = np.arange(-int(3 * sigma), int(3 * sigma) + 1)
    kernel = np.exp(-0.5 * (offsets / sigma) ** 2)
    padded = np.pad(values, len(offsets) // 2, mode="edge")
    return np.convolve(padded, kernel / kernel.sum(), mode="valid")


def _route(raw: dict) -> Route:
    path = np.asarray(raw["path"], np.float64) / 10.0                  # decimetres -> m
    s, x, y = path.T
    step = float(np.median(np.diff(s)))
    x, y = _smooth(x, step), _smooth(y, step)
    heading = np.arctan2(np.diff(y), np.diff(x))
    heading = np.unwrap(np.append(heading, heading[-1]))
    return Route(raw["id"], tuple(raw["edges"]), float(raw["length_m"]), s, x, y, heading)


@cache
def load_town(name: str) -> Town:
    folder = tasks_dir() / "towns"
    files = {ext: folder / f"{name}{ext}" for ext in (".net.xml", ".rou.xml", ".routes.json")}
    for path in files.values():
        if not path.exists():
            raise SpecError(f"town '{name}': missing file {path}")
    doc = json.loads(files[".routes.json"].read_text())
    n_bg = files[".rou.xml"].read_text().count("<route ")
    return Town(name, files[".net.xml"], files[".rou.xml"],
                tuple(_route(r) for r in doc["routes"]), n_bg)
