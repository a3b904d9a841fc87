"""The committed towns (``tasks/towns/``): net and route files, ego routes with centrelines."""

from __future__ import annotations

import json
from dataclasses import dataclass
from functools import cache
from pathlib import Path

import numpy as np

from splt_bench.errors import SpecError
from splt_bench.resources import tasks_dir


@dataclass(frozen=True)
class Route:
    """An ego route and its centreline sampled by odometer ``s`` (m): x, y, heading (rad)."""

    id: str
    edges: tuple[str, ...]
    length_m: float
    s: np.ndarray
    x: np.ndarray
    y: np.ndarray
    heading: np.ndarray             # unwrapped, so it can be interpolated

    def pose(self, s: float) -> tuple[float, float, float]:
        """Centreline point and heading at odometer ``s`` (clamped to the route)."""
        return (float(np.interp(s, self.s, self.x)), float(np.interp(s, self.s, self.y)),
                float(np.interp(s, self.s, self.heading)))


@dataclass(frozen=True)
class Town:
    name: str
    net_file: Path
    route_file: Path
    routes: tuple[Route, ...]
    background_routes: int


def _route(raw: dict) -> Route:
    path = np.asarray(raw["path"], np.float64) / 10.0                  # decimetres -> m
    s, x, y = path.T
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
