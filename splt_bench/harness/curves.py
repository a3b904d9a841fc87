"""Learning curves: ``splt-bench train ... --eval-every N --eval-episodes M`` scores the model
being trained on the first M of the task's *tuning* seeds every N updates (never on evaluation
seeds) and keeps the curve in the run folder: ``curve.json`` (one point per evaluation: return,
success, driving score, collisions/km, wall time) and ``curve.png``. The evaluation runs the
model kind's own agent (its default options unless ``agent_options`` say otherwise) in this
process, and restores torch's random state afterwards, so a run with a curve trains the same
weights as one without (test). An interrupted run resumes with the points it had.

A run too slow to score while it trains keeps weight snapshots instead (``train --keep-every
N``); ``splt-bench curve RUN`` then scores each snapshot and the final weights the same way
(:func:`curve_of_run`), skipping points the curve already has, so it resumes too.
"""

from __future__ import annotations

import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import torch

from splt_bench.agents.loader import LoadedAgent
from splt_bench.core.errors import SpltBenchError
from splt_bench.core.io import atomic_write_bytes, atomic_write_json, read_json
from splt_bench.core.resolve import resolve
from splt_bench.harness.score import eval_seeds, score
from splt_bench.models import checkpoint, registry
from splt_bench.tasks.registry import get_spec

CURVE_METRICS = ("return", "success_rate", "driving_score", "collisions_per_km")
FILE = "curve.json"


class LearningCurve:
    """The ``evaluate`` callback of :func:`splt_bench.models.train.train`."""

    def __init__(self, out: Path, kind: str, episodes: int, task_id: str | None = None,
                 agent_options: dict[str, Any] | None = None, batch_size: int = 256) -> None:
        self.out, self.kind, self.episodes = Path(out), kind, episodes
        self.options = dict(agent_options or {})
        self.batch_size = batch_size
        self.spec = None if task_id is None else get_spec(task_id)
        self.points: list[dict[str, Any]] = []
        if self.spec is not None:
            self._start()

    def _start(self) -> None:
        self.seeds = eval_seeds(self.spec, self.episodes, split="tune")
        self.points = self._resume()

    def _resume(self) -> list[dict[str, Any]]:
        path = self.out / FILE
        if not path.is_file():
            return []
        old = read_json(path, "learning curve")
        if not isinstance(old, dict) or not isinstance(old.get("points"), list):
            raise SpltBenchError(f"{path}: not a learning curve; remove it or pass another --out")
        same = (old.get("task"), old.get("seeds"), old.get("agent_options"), old.get("kind")) == (
            self.spec.id, self.seeds, self.options, self.kind)
        if not same:
            raise SpltBenchError(f"{path}: a curve of another task, kind, agent or seeds; "
                                 "remove it or pass another --out")
        return [p for p in old["points"] if isinstance(p, dict)]

    def __call__(self, updates: int, model: torch.nn.Module, meta: dict[str, Any]
                 ) -> dict[str, Any]:
        started = time.perf_counter()
        if self.spec is None:                        # the task of the dataset being trained on
            self.spec = get_spec(meta["task_id"])
            self._start()
        build = resolve(registry.kind(self.kind).agent)
        agent, config = build(model, meta, self.spec, **self.options)
        loaded = LoadedAgent(agent, f"{self.kind}@{updates}", "checkpoint", self.kind,
                             self.options, f"{self.kind} after {updates} updates", config)
        results = score(self.spec.id, loaded, len(self.seeds), split="tune", progress=False,
                        batch_size=self.batch_size)
        s = results["summary"]
        point = {"updates": updates, "length": s["length"]["mean"],
                 **{k: s[k]["mean"] for k in CURVE_METRICS},
                 **({"normalized_score": s["normalized_score"]["mean"]}
                    if "normalized_score" in s else {}),
                 "success_ci95": [s["success_rate"]["ci95_low"], s["success_rate"]["ci95_high"]],
                 "eval_wall_s": round(time.perf_counter() - started, 1)}
        self.points = [p for p in self.points if p.get("updates", 0) < updates] + [point]
        self.write()
        return point

    def write(self) -> None:
        curve = {"task": self.spec.id, "kind": self.kind, "split": "tune", "seeds": self.seeds,
                 "agent_options": self.options, "points": self.points}
        atomic_write_json(self.out / FILE, curve)
        atomic_write_bytes(self.out / "curve.png", plot([curve]))


def curve_of_run(run: Path, episodes: int, out: Path | None = None,
                 agent_options: dict[str, Any] | None = None, task_id: str | None = None,
                 batch_size: int = 256) -> Iterator[tuple[int, int, dict[str, Any] | None]]:
    """Score a finished run's snapshots and final weights on the first ``episodes`` tuning seeds
    into ``out/curve.json`` (default: the run folder), in order of updates.

    Yields (points done, points in all, the point or None where the curve already had it).
    """
    run = Path(run)
    final, config, meta = checkpoint.load(run)
    trained = meta.get("updates", 0)
    kept = [(u, w) for u, w in checkpoint.snapshots(run) if u < trained]
    curve = LearningCurve(out or run, config["kind"], episodes,
                          task_id or meta.get("task_id"), agent_options, batch_size)
    todo = [*kept, (trained, None)]
    for i, (updates, weights) in enumerate(todo, 1):
        if any(p.get("updates") == updates for p in curve.points):
            yield i, len(todo), None
            continue
        # a new point drops the curve's later ones (as in training), which are then scored again
        model = final if weights is None else checkpoint.load(run, weights)[0]
        yield i, len(todo), curve(updates, model, meta)


def plot(curves: list[dict[str, Any]], labels: list[str] | None = None) -> bytes:
    """Return, success and driving score against updates, one line per curve."""
    import io

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    control = all("normalized_score" in p for c in curves for p in c["points"])
    keys = [("return", "return"), ("normalized_score", "normalised score"), ("length",
            "episode length")] if control else [("return", "return"),
                                                 ("success_rate", "success %"),
                                                 ("driving_score", "driving score")]
    fig, axes = plt.subplots(1, 3, figsize=(13, 3.8))
    for k, curve in enumerate(curves):
        label = labels[k] if labels else f"{curve['kind']} on {curve['task']}"
        x = [p["updates"] for p in curve["points"]]
        for ax, (key, _) in zip(axes, keys, strict=True):
            ax.plot(x, [p.get(key, float("nan")) for p in curve["points"]], "o-", ms=3,
                    label=label)
    for ax, (_, title) in zip(axes, keys, strict=True):
        ax.set(title=f"{title} on tuning seeds", xlabel="updates")
    axes[0].legend(fontsize=7)
    fig.tight_layout()
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=100, metadata={"Software": None})
    plt.close(fig)
    return buf.getvalue()
