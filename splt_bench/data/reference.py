"""Dataset reference scores: the expert return (DT(e)'s target), kept with the dataset.

As Minari keeps ``ref_max_score`` with a dataset: the mean return of the best controller of
the data (the task oracle's ``EXPERT`` preset, as the paper defines DT(e)'s target) on the first
``EXPERT_EPISODES`` tuning seeds of the *dataset's* task, measured once. A dataset of a task
version that declares its observation in its spec (v2 on) carries it in its manifest
(``reference``); the v1 datasets keep it in ``reference.json`` beside the manifest (published
manifests never change their bytes). Evaluation seeds are never used.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np
from tqdm import tqdm

from splt_bench.core.errors import DatasetError
from splt_bench.core.executor import LOCAL, Executor, ordered_map
from splt_bench.core.io import atomic_write_json, read_json, sha256_file
from splt_bench.core.resources import datasets_dir
from splt_bench.oracles import expert, expert_label
from splt_bench.oracles.random import RandomAgent
from splt_bench.rollout import run_episodes
from splt_bench.tasks.registry import eval_options, get_spec, max_envs
from splt_bench.tasks.spec import TaskSpec

REFERENCE = "reference.json"
EXPERT_EPISODES = 100
CHUNK = 10      # tuning episodes per work item, where the episodes run one per process (SUMO)


def measure(spec: TaskSpec, episodes: int = EXPERT_EPISODES, executor: Executor = LOCAL,
            workers: int = 1, progress: bool = False) -> dict[str, Any]:
    """The expert's mean return on the first ``episodes`` tuning seeds of ``spec``.

    On a task whose simulations run one per process (SUMO) the episodes run in chunks of
    ``CHUNK``, ``workers`` at once (processes or Ray tasks, each chunk one episode at a time in
    its own process); its records do not depend on that, so neither does the mean. Other tasks
    run every episode in one batch, in this process, as always (a batched torch expert's
    float32 results may depend on the batch).
    """
    if "tune" not in spec.seeds or len(spec.seeds["tune"]) < episodes:
        raise DatasetError(f"{spec.path}: no 'seeds.tune' range of {episodes} seeds to measure "
                           "the expert return on")
    start = spec.seeds["tune"].start
    seeds = list(range(start, start + episodes))
    if max_envs(spec) is None:                      # one batch, in this process
        chunks, executor, workers = [seeds], LOCAL, 1
    else:
        chunks = [seeds[i:i + CHUNK] for i in range(0, len(seeds), CHUNK)]
    results = ordered_map(executor, episode_returns,
                          ((spec, "expert", chunk) for chunk in chunks), workers)
    returns: list[float] = []
    with tqdm(total=episodes, unit="episode", desc=f"expert return {spec.id}",
              disable=not progress, dynamic_ncols=True) as bar:
        for chunk, got in zip(chunks, results, strict=True):
            returns.extend(got)
            bar.update(len(chunk))
    out = {"expert_return": float(np.asarray(returns, np.float64).mean()),
           "expert": expert_label(spec), "task_id": spec.id, "task_sha256": spec.sha256,
           "seeds": [start, start + episodes]}
    if spec.is_control:            # and the suite's own random return (the built-in `random` agent)
        out["random_return"] = float(np.asarray(episode_returns(spec, "random", seeds),
                                                np.float64).mean())
    return out


def episode_returns(spec: TaskSpec, who: str, seeds: list[int]) -> list[float]:
    """The returns of ``who`` (``expert`` or ``random``) on tuning seeds ``seeds``, in order;
    a failed episode is a DatasetError (a work item: it depends on its arguments only)."""
    agent = expert(spec) if who == "expert" else RandomAgent(spec)
    options = [eval_options(spec, s) for s in seeds] if who == "expert" else None
    records = run_episodes(spec, agent, seeds, options, in_process=True)
    failed = [r for r in records if r.failure is not None]
    if failed:
        raise DatasetError(f"{spec.id}: the {who} failed on tuning seed {failed[0].seed} "
                           f"({failed[0].failure.reason})")
    return [r.ret for r in records]


def write(folder: Path, dataset_id: str, manifest_sha256: str, task_id: str) -> dict[str, Any]:
    """Measure the expert return of a dataset's task and write ``folder/reference.json``."""
    reference = {"dataset_id": dataset_id, "manifest_sha256": manifest_sha256,
                 **measure(get_spec(task_id))}
    atomic_write_json(Path(folder) / REFERENCE, reference)
    return reference


def _recorded(folder: Path, manifest_sha256: Any) -> tuple[Path, Any] | None:
    """(file, reference) recorded for the dataset of that manifest in ``folder``, if any."""
    manifest = folder / "manifest.json"
    if manifest.is_file() and sha256_file(manifest) == manifest_sha256:
        m = read_json(manifest, "dataset manifest")
        if isinstance(m, dict) and "reference" in m:
            return manifest, m["reference"]
    sidecar = folder / REFERENCE
    if sidecar.is_file():
        ref = read_json(sidecar, "dataset reference")
        if isinstance(ref, dict) and ref.get("manifest_sha256") == manifest_sha256:
            return sidecar, ref
    return None


def expert_return(dataset: dict[str, Any]) -> float:
    """The recorded expert return of a dataset (``{"id", "manifest_sha256", "path"?}``, as a
    checkpoint's train_meta.json names it): recorded in the published ``datasets/<id>/``, else in
    the dataset's own folder: its manifest's ``reference``, else its ``reference.json``, for
    the manifest of that sha256 only."""
    folders = [datasets_dir() / str(dataset.get("id"))]
    if dataset.get("path"):
        folders.append(Path(dataset["path"]))
    for folder in folders:
        found = _recorded(folder, dataset.get("manifest_sha256"))
        if found is None:
            continue
        path, ref = found
        value = ref.get("expert_return")
        if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(
                value):
            raise DatasetError(f"{path}: field 'expert_return' = {value!r} is not a number")
        return float(value)
    sha = str(dataset.get("manifest_sha256"))[:12]
    raise DatasetError(f"dataset {dataset.get('id')} (manifest {sha}) has no recorded expert "
                       "return; run `splt-bench reference DATASET_FOLDER`")
