"""``splt-bench sweep SWEEP.toml``: a grid of datasets x model kinds x training seeds, each
trained, then scored with each agent option, resumably, in the leaderboard's layout.

A sweep file (every key checked; paths relative to the file)::

    episodes = 100          # evaluation episodes per score (the first N evaluation seeds)
    recipe = "cpu"          # training recipe (see `splt-bench train --help`)
    threads = 1             # torch threads per training run

    [[grid]]
    datasets = ["data/brake-or-go-v1"]
    kinds = ["bc", "iql", "splt"]
    seeds = [0, 1, 2]
    agents = ["", "planner=max"]   # agent options per checkpoint, k=v[:k=v]; "" = defaults
    updates = 3000                 # optional: the recipe's updates otherwise
    kinds_agents = {}              # optional: per-kind agent options instead of `agents`

One *cell* is (dataset, kind, seed): it trains ``OUT/checkpoints/<dataset id>/<kind>-s<seed>``
and scores it into ``OUT/results/<dataset id>/<kind>[-<options>]-s<seed>.json``. A finished
training run is kept (``splt-bench train`` resumes a partial one) and a complete results file is
not scored again, so an interrupted sweep resumes where it stopped. Cells run ``--workers`` at
once, as local processes or Ray tasks (:mod:`splt_bench.core.executor`); every file is written by
the cell's own functions, atomically, and nothing depends on where a cell ran. At the end
``OUT/sweep.json`` holds each cell's training updates/s and scoring episodes/min (figures of
this run: a resumed cell reports only the work it did), its wall time and clock times, the
share of the workers' time spent in cells, and the machine, and the leaderboard tables of the
sweep's results files are written to ``OUT`` (as ``splt-bench leaderboard`` writes them).
"""

from __future__ import annotations

import time
import tomllib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from tqdm import tqdm

from splt_bench.agents.loader import parse_options
from splt_bench.core.errors import SpltBenchError
from splt_bench.core.executor import LOCAL, Executor, ordered_map
from splt_bench.core.io import atomic_write_json
from splt_bench.core.versions import machine_facts
from splt_bench.harness.score import score
from splt_bench.harness.sweep import _done, _slug
from splt_bench.models import registry
from splt_bench.models.registry import KINDS

TOP_KEYS = {"episodes", "recipe", "threads", "grid"}
GRID_KEYS = {"datasets", "kinds", "seeds", "agents", "updates", "kinds_agents"}
MAX_CELLS = 10_000


@dataclass(frozen=True)
class Cell:
    """One training run and the scores of its checkpoint."""

    dataset: str             # dataset folder (absolute)
    dataset_id: str
    task_id: str             # the dataset's task: where the checkpoint is scored
    kind: str
    seed: int
    agents: tuple[str, ...]  # agent options, "" for the defaults
    episodes: int
    recipe: str
    threads: int
    updates: int | None = None

    def checkpoint(self, out: Path) -> Path:
        return out / "checkpoints" / self.dataset_id / f"{self.kind}-s{self.seed}"

    def results(self, out: Path, options: str) -> Path:
        name = self.kind + (f"-{_slug(options)}" if options else "")
        return out / "results" / self.dataset_id / f"{name}-s{self.seed}.json"


@dataclass
class Sweep:
    path: Path
    cells: list[Cell] = field(default_factory=list)


def _fail(path: Path, where: str, message: str) -> SpltBenchError:
    return SpltBenchError(f"{path}: {where}: {message}")


def _list(path: Path, where: str, value: Any, kind: type, what: str) -> list:
    if not isinstance(value, list) or not value or not all(
            isinstance(v, kind) and not isinstance(v, bool) for v in value):
        raise _fail(path, where, f"{value!r} should be a non-empty list of {what}")
    if len(set(value)) < len(value):
        raise _fail(path, where, f"{value!r} lists a value twice")
    return value


def _int(path: Path, where: str, value: Any, low: int, high: int) -> int:
    if isinstance(value, bool) or not isinstance(value, int) or not low <= value <= high:
        raise _fail(path, where, f"{value!r} should be an integer in [{low}, {high}]")
    return value


def _options(path: Path, where: str, text: str) -> str:
    if text:
        try:
            parse_options(text)
        except SpltBenchError as e:
            raise _fail(path, where, str(e)) from None
    return text


def load_sweep(path: Path) -> Sweep:
    """Read and check a sweep file; every dataset folder is loaded (and so verified)."""
    from splt_bench.data import load

    path = Path(path)
    try:
        raw = tomllib.loads(path.read_text())
    except (OSError, UnicodeDecodeError, tomllib.TOMLDecodeError) as e:
        raise SpltBenchError(f"{path}: not a readable TOML sweep file ({e})") from None
    unknown = set(raw) - TOP_KEYS
    if unknown:
        raise _fail(path, "top level", f"unknown key {sorted(unknown)[0]!r} (known: "
                                       f"{', '.join(sorted(TOP_KEYS))})")
    episodes = _int(path, "episodes", raw.get("episodes", 100), 1, 1000)
    threads = _int(path, "threads", raw.get("threads", 1), 1, 256)
    recipe = raw.get("recipe", "cpu")
    if not isinstance(recipe, str):
        raise _fail(path, "recipe", f"{recipe!r} should be a recipe name")
    grids = raw.get("grid")
    if not isinstance(grids, list) or not grids or not all(isinstance(g, dict) for g in grids):
        raise _fail(path, "grid", "give at least one [[grid]] table")
    sweep, seen = Sweep(path), set()
    for n, grid in enumerate(grids):
        where = f"grid[{n}]"
        unknown = set(grid) - GRID_KEYS
        if unknown:
            raise _fail(path, where, f"unknown key {sorted(unknown)[0]!r} (known: "
                                     f"{', '.join(sorted(GRID_KEYS))})")
        kinds = _list(path, f"{where}.kinds", grid.get("kinds"), str, "model kinds")
        for kind in kinds:
            if kind not in KINDS:
                raise _fail(path, f"{where}.kinds", f"unknown model kind {kind!r} (known: "
                                                    f"{', '.join(KINDS)})")
            try:
                registry.recipe(kind, recipe)
            except SpltBenchError as e:
                raise _fail(path, "recipe", str(e)) from None
        seeds = [_int(path, f"{where}.seeds", s, 0, 2**31 - 1)
                 for s in _list(path, f"{where}.seeds", grid.get("seeds", [0]), int,
                                "training seeds")]
        agents = [_options(path, f"{where}.agents", a)
                  for a in _list(path, f"{where}.agents", grid.get("agents", [""]), str,
                                 "agent option strings")]
        per_kind = grid.get("kinds_agents", {})
        if not isinstance(per_kind, dict) or set(per_kind) - set(kinds):
            raise _fail(path, f"{where}.kinds_agents", "should map kinds of this grid to "
                                                       "lists of agent option strings")
        per_kind = {k: [_options(path, f"{where}.kinds_agents.{k}", a)
                        for a in _list(path, f"{where}.kinds_agents.{k}", v, str,
                                       "agent option strings")] for k, v in per_kind.items()}
        updates = grid.get("updates")
        if updates is not None:
            updates = _int(path, f"{where}.updates", updates, 1, 10_000_000)
        for folder in _list(path, f"{where}.datasets", grid.get("datasets"), str,
                            "dataset folders"):
            dataset_path = (path.parent / folder).resolve()
            try:
                dataset = load(dataset_path)
            except SpltBenchError as e:
                raise _fail(path, f"{where}.datasets", str(e)) from None
            for kind in kinds:
                for seed in seeds:
                    key = (dataset.dataset_id, kind, seed)
                    if key in seen:
                        raise _fail(path, where, f"{kind} seed {seed} on {dataset.dataset_id} "
                                                 "is in the sweep twice")
                    seen.add(key)
                    sweep.cells.append(Cell(str(dataset_path), dataset.dataset_id,
                                            dataset.task_id, kind, seed,
                                            tuple(per_kind.get(kind, agents)), episodes,
                                            recipe, threads, updates))
    if len(sweep.cells) > MAX_CELLS:
        raise _fail(path, "grid", f"{len(sweep.cells)} cells; at most {MAX_CELLS}")
    return sweep


def run_cell(cell: Cell, out: str) -> dict[str, Any]:
    """Train the cell's model (or keep the finished run), then score each agent option not
    yet scored; returns this run's figures."""
    from splt_bench.models.recipes import fit

    out_path = Path(out)
    ckpt = cell.checkpoint(out_path)
    started, started_at = time.perf_counter(), time.time()
    meta = fit(cell.kind, Path(cell.dataset), cell.seed, ckpt, cell.recipe, cell.updates,
               None, cell.threads, progress=False)
    trained = not meta.get("already_trained")
    report: dict[str, Any] = {
        "dataset_id": cell.dataset_id, "kind": cell.kind, "seed": cell.seed,
        "checkpoint": str(ckpt.relative_to(out_path)), "updates": meta["updates"],
        "trained_this_run": trained,
        "train_wall_s": round(time.perf_counter() - started, 3) if trained else None,
        "scores": []}
    if trained:
        report["updates_per_s"] = round(meta["updates"] / max(report["train_wall_s"], 1e-9), 3)
    for options in cell.agents:
        target = cell.results(out_path, options)
        agent = str(ckpt) + (f":{options}" if options else "")
        entry: dict[str, Any] = {"agent_options": options,
                                 "results": str(target.relative_to(out_path)),
                                 "scored_this_run": not _done(target)}
        if entry["scored_this_run"]:
            resumed = target.exists()        # an unfinished run of this cell: score resumes it
            t0 = time.perf_counter()
            results = score(cell.task_id, agent, cell.episodes, out=target,
                            progress=False)
            wall = time.perf_counter() - t0
            # a resumed run's rate over the wall time of all its runs (the results' own sum)
            rate_wall = results["wall_time_s"] if resumed else wall
            entry.update(score_wall_s=round(wall, 3), resumed=resumed,
                         episodes=len(results["episodes"]),
                         episodes_per_min=round(60.0 * len(results["episodes"])
                                                / max(rate_wall, 1e-9), 3))
        report["scores"].append(entry)
    report.update(cell_wall_s=round(time.perf_counter() - started, 3),
                  started_at=round(started_at, 3), finished_at=round(time.time(), 3))
    return report


def run_sweep(path: Path, out: Path, workers: int = 1, executor: Executor = LOCAL,
              progress: bool = True) -> dict[str, Any]:
    """Run (or resume) every cell of a sweep file; writes ``OUT/sweep.json`` and the tables."""
    from splt_bench.harness.leaderboard import publish

    sweep = load_sweep(path)
    out = Path(out).resolve()
    out.mkdir(parents=True, exist_ok=True)
    started = time.perf_counter()
    cells = []
    with tqdm(total=len(sweep.cells), unit="cell", desc=f"sweep {Path(path).name}",
              disable=not progress, dynamic_ncols=True) as bar:
        for report in ordered_map(executor, run_cell, ((c, str(out)) for c in sweep.cells),
                                  workers):
            cells.append(report)
            bar.update(1)
    wall = time.perf_counter() - started
    summary = {"sweep": str(Path(path).resolve()), "executor": str(executor),
               "workers": workers, "wall_s": round(wall, 3),
               # the share of the workers' time spent in cells (100 %: no worker ever idle)
               "busy_pct": round(100.0 * sum(c["cell_wall_s"] for c in cells)
                                 / max(min(workers, len(cells)) * wall, 1e-9), 1),
               "machine": machine_facts(),
               "cells": cells, "throughput": throughput(cells)}
    atomic_write_json(out / "sweep.json", summary)
    publish([out / s["results"] for c in cells for s in c["scores"]], out)
    return summary


def throughput(cells: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """Per (dataset, kind): mean training updates/s and scoring episodes/min of this run."""
    groups: dict[tuple[str, str], dict[str, list[float]]] = {}
    for c in cells:
        g = groups.setdefault((c["dataset_id"], c["kind"]), {"ups": [], "epm": []})
        if c.get("updates_per_s") is not None:
            g["ups"].append(c["updates_per_s"])
        g["epm"].extend(s["episodes_per_min"] for s in c["scores"] if s["scored_this_run"])
    return [{"dataset_id": d, "kind": k,
             "train_updates_per_s": round(sum(g["ups"]) / len(g["ups"]), 3) if g["ups"] else None,
             "score_episodes_per_min": round(sum(g["epm"]) / len(g["epm"]), 3) if g["epm"]
             else None} for (d, k), g in groups.items()]
