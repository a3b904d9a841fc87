"""``splt-bench score``: run an agent on a task's evaluation seeds and write a results file."""

from __future__ import annotations

import time
from pathlib import Path
from typing import Any

from tqdm import tqdm

from splt_bench import __version__
from splt_bench.data.generate import library_versions
from splt_bench.errors import SpltBenchError
from splt_bench.harness.loader import LoadedAgent, load_agent
from splt_bench.harness.metrics import SCORING_VERSION, episode_metrics, summarize
from splt_bench.harness.results import SCHEMA_VERSION, validate
from splt_bench.io import atomic_write_json
from splt_bench.rollout import run_episodes
from splt_bench.tasks.registry import eval_options, get_spec
from splt_bench.tasks.spec import TaskSpec

DEFAULT_EPISODES = 100


def eval_seeds(spec: TaskSpec, episodes: int | None = None, seed_slice: str | None = None,
               split: str = "eval") -> list[int]:
    """The first ``episodes`` seeds of a split (``eval``, or ``tune`` for choosing
    hyperparameters), or the slice ``A:B`` of that range."""
    if split not in spec.seeds:
        raise SpltBenchError(f"{spec.id} has no '{split}' seed range")
    rng = spec.seeds[split]
    if seed_slice is not None:
        if episodes is not None:
            raise SpltBenchError("give --episodes or --eval-seeds, not both")
        start, sep, stop = seed_slice.partition(":")
        try:
            a, b = int(start), int(stop)
        except ValueError:
            raise SpltBenchError(f"--eval-seeds = {seed_slice!r} should be A:B") from None
        if not sep or not rng.start <= a < b <= rng.stop:
            name = {"eval": "evaluation", "tune": "tuning"}.get(split, split)
            raise SpltBenchError(f"--eval-seeds = {seed_slice!r} is not inside the {name} "
                                 f"seeds {rng} of {spec.id}")
        return list(range(a, b))
    n = DEFAULT_EPISODES if episodes is None else episodes
    if not 1 <= n <= len(rng):
        raise SpltBenchError(f"--episodes = {n} should be in [1, {len(rng)}] for {spec.id}")
    return list(range(rng.start, rng.start + n))


def score(task_id: str, agent: str | LoadedAgent, episodes: int | None = None,
          seed_slice: str | None = None, out: Path | None = None, batch_size: int = 256,
          step_timeout: float | None = 30.0, progress: bool = True,
          split: str = "eval") -> dict[str, Any]:
    """Score an agent; returns the results dict (also written to ``out`` when given)."""
    spec = get_spec(task_id)
    seeds = eval_seeds(spec, episodes, seed_slice, split)
    loaded = agent if isinstance(agent, LoadedAgent) else load_agent(agent, spec, step_timeout)
    started = time.perf_counter()
    with tqdm(total=len(seeds), unit="ep", desc=f"score {loaded.label} on {spec.id}",
              disable=not progress, dynamic_ncols=True) as bar:
        records = run_episodes(spec, loaded.agent, seeds, [eval_options(spec, s) for s in seeds],
                               batch_size=batch_size, on_done=bar.update)
    wall = time.perf_counter() - started
    episodes_out = [episode_metrics(r, spec) for r in records]
    results = {
        "schema_version": SCHEMA_VERSION,
        "splt_bench_version": __version__,
        "task": {"id": spec.id, "version": spec.version, "sha256": spec.sha256},
        "agent": {"spec": loaded.spec, "source": loaded.source, "name": loaded.name,
                  "params": loaded.params, "label": loaded.label, "config": loaded.config},
        "dataset": loaded.dataset,
        "training_seed": loaded.training_seed,
        "eval_seeds": seeds,
        "seed_split": split,
        "scoring_version": SCORING_VERSION,
        "libraries": library_versions(),
        "wall_time_s": round(wall, 3),
        "episodes": episodes_out,
        "summary": summarize(episodes_out),
    }
    validate(results, f"results of {loaded.spec}")
    if out is not None:
        atomic_write_json(Path(out), results)
    return results
