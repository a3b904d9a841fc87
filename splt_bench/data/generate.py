"""``splt-bench generate``: build a task's dataset from its recipe, resumably and reproducibly.

Episode ``i`` draws all its randomness from ``SeedSequence(seed, spawn_key=(i,))``. Shard ``k``
holds episodes ``[k E, (k + 1) E)`` (E = ``episodes_per_shard``), so a shard's content depends only
on the command, never on the worker count. Episodes are taken in order until they hold at least
``steps`` transitions; the last shard is cut after that episode.

Each finished shard is written atomically and noted in ``progress.json`` (its file and hashes),
its episode rows in a file of its own under ``.progress/`` (written once, so the cost of noting a
shard does not grow with the shards before it); an interrupted run re-run with the same command
verifies and keeps those shards and generates only the rest. The episode table, the statistics
and, last, ``manifest.json`` are written at the end.
"""

from __future__ import annotations

import shutil
from collections import deque
from collections.abc import Iterator
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import numpy as np
from tqdm import tqdm

from splt_bench.core.errors import DatasetError, SpltBenchError
from splt_bench.core.executor import LOCAL, Executor, ordered_map
from splt_bench.core.io import atomic_write, atomic_write_json, read_json, sha256_file
from splt_bench.core.seeding import episode_streams
from splt_bench.core.versions import library_versions
from splt_bench.data import describe, reference, schema
from splt_bench.oracles import oracle_of
from splt_bench.rollout import EpisodeRecord, run_episodes
from splt_bench.tasks.registry import get_spec
from splt_bench.tasks.spec import TaskSpec

GENERATOR_VERSION = "1"


@dataclass(frozen=True)
class GenerateConfig:
    task_id: str
    steps: int
    seed: int
    episodes_per_shard: int
    task_options: tuple[tuple[str, float], ...] = ()   # the dial, where not at its default
    recipe: str = ""       # a [datasets.<name>] recipe of the spec; "": its default [dataset]

    def spec(self) -> TaskSpec:
        spec = get_spec(self.task_id).with_options(dict(self.task_options))
        return spec.with_recipe(self.recipe or None)

    def identity(self) -> dict[str, Any]:
        """Everything that determines the bytes (worker count and progress bars do not). Task
        options appear only when set, so a default-dial dataset is the published one."""
        spec = self.spec()
        fields = asdict(self)
        fields["task_options"] = dict(self.task_options)
        if not self.task_options:
            del fields["task_options"]
        if not self.recipe:
            del fields["recipe"]
        weights = getattr(oracle_of(spec), "identity", None)
        if weights is not None:           # oracles with weight files: their sha256
            fields["oracle_weights"] = weights(spec)
        return {**fields, "task_sha256": spec.sha256, "format_version":
                schema.FORMAT_VERSION, "generator_version": GENERATOR_VERSION,
                "recipe": {"name": spec.dataset.name, "version": spec.dataset.version,
                           "oracle": spec.dataset.oracle, **spec.dataset.params}}



def dataset_id(spec: TaskSpec) -> str:
    """``<task>/<recipe>-v<version>`` of the spec's (selected) dataset recipe."""
    return f"{spec.id}/{spec.dataset.name}-v{spec.dataset.version}"


def episode_reset_seed(task_id: str, reset_word: int) -> int:
    data = get_spec(task_id).data_seeds
    return data.start + reset_word % len(data)


def generate_shard(config: GenerateConfig, index: int, batch_size: int | None = None
                   ) -> tuple[list[EpisodeRecord], list[dict[str, Any]]]:
    """Run the episodes of shard ``index`` (all of them; the caller may cut the last shard).

    A task whose simulations run one per process (SUMO) runs them one at a time in this process:
    shards run in parallel as processes or Ray tasks, so no episode waits on pipes to a
    simulator worker (measured: see ``splt-bench bench generate-nocrash``)."""
    spec = config.spec()
    ids = range(index * config.episodes_per_shard, (index + 1) * config.episodes_per_shard)
    streams = [episode_streams(config.seed, i) for i in ids]
    seeds = [episode_reset_seed(spec.id, word) for word, _, _ in streams]
    oracle = oracle_of(spec)
    policy, params = oracle.dataset_policy(spec, spec.dataset, [s[1] for s in streams],
                                           [s[2] for s in streams])
    records = run_episodes(spec, policy, seeds, record=True,
                           batch_size=batch_size or len(seeds), in_process=True)
    for record in records:
        if record.failure is not None:
            raise DatasetError(f"{spec.id}: data episode with seed {record.seed} failed: "
                               f"{record.failure.reason} at step {record.failure.step}")
    return records, params


def _shard_columns(records: list[EpisodeRecord], first_id: int) -> dict[str, np.ndarray]:
    trajs = [r.trajectory for r in records]
    lengths = [len(t.rewards) for t in trajs]
    cols: dict[str, np.ndarray] = {
        "episode_id": np.repeat(np.arange(first_id, first_id + len(trajs)), lengths),
        "step": np.concatenate([np.arange(n) for n in lengths]),
        "observation": np.concatenate([t.observations[:-1] for t in trajs]),
        "action": np.concatenate([t.actions for t in trajs]),
        "reward": np.concatenate([t.rewards for t in trajs]),
        "terminated": np.concatenate([np.arange(n) == n - 1 if t.terminated else np.zeros(n, bool)
                                      for t, n in zip(trajs, lengths, strict=True)]),
        "truncated": np.concatenate([np.arange(n) == n - 1 if t.truncated else np.zeros(n, bool)
                                     for t, n in zip(trajs, lengths, strict=True)]),
        "next_observation": np.concatenate([t.observations[1:] for t in trajs]),
    }
    for name in trajs[0].events:
        cols[name] = np.concatenate([t.events[name] for t in trajs])
    return cols


def _episode_rows(records: list[EpisodeRecord], params: list[dict[str, Any]], index: int,
                  first_id: int) -> list[dict[str, Any]]:
    rows, offset = [], 0
    for k, (r, p) in enumerate(zip(records, params, strict=True)):
        rows.append({"episode_id": first_id + k, "shard": index, "row_offset": offset,
                     "length": r.length, "seed": r.seed, **p, "return": r.ret,
                     "terminated": r.terminated, "truncated": r.truncated,
                     "crashed": r.collisions > 0,
                     "success": r.success,
                     "km_driven": r.distance_m / 1000.0, "collisions": r.collisions,
                     "rc_pct": r.route_completion})
        offset += r.length
    return rows


def _write_shard(out: Path, config: GenerateConfig, index: int, records: list[EpisodeRecord],
                 params: list[dict[str, Any]]) -> dict[str, Any]:
    spec = config.spec()
    first_id = index * config.episodes_per_shard
    meta = {"format_version": schema.FORMAT_VERSION, "dataset_id": dataset_id(spec),
            "shard": index, "base_seed": config.seed, "generator_version": GENERATOR_VERSION,
            "task_spec_sha256": spec.sha256}
    fields = None
    if spec.declared_inline:            # new task versions: the features travel with the data
        meta["observation_features"] = spec.features_table()
        fields = describe.field_metadata(spec)
    table = schema.transitions_table(_shard_columns(records, first_id), meta, fields)
    path = out / schema.shard_name(index)
    atomic_write(path, lambda tmp: schema.write_table(table, tmp))
    return {"index": index, "path": schema.shard_name(index), "rows": table.num_rows,
            "episodes": len(records), "first_episode_id": first_id,
            "sha256": sha256_file(path), "content_sha256": schema.content_sha256(table),
            "episode_rows": _episode_rows(records, params, index, first_id)}


def _results(config: GenerateConfig, todo: Iterator[int], workers: int,
             executor: Executor = LOCAL):
    """(index, shard) for each index of ``todo``: ``workers`` shards at once, each a process of
    its own (local) or a Ray task; the shard's bytes do not depend on where it ran."""
    indices: deque[int] = deque()

    def items():
        for index in todo:
            indices.append(index)
            yield config, index

    for shard in ordered_map(executor, generate_shard, items(), workers):
        yield indices.popleft(), shard


def _rows_path(out: Path, index: int) -> Path:
    """Where a finished shard's episode rows wait for the manifest."""
    return out / schema.PROGRESS_ROWS / f"shard-{index:05d}.json"


def _note_shard(out: Path, identity: dict[str, Any], task_id: str,
                known: dict[int, dict[str, Any]], index: int) -> None:
    """Record a finished shard: its episode rows once, then the shard list (no rows)."""
    atomic_write_json(_rows_path(out, index), known[index]["episode_rows"], compact=True)
    atomic_write_json(out / schema.PROGRESS, compact=True, obj={
        "generator": identity, "task": {"id": task_id},
        "shards": [{k: v for k, v in known[i].items() if k != "episode_rows"}
                   for i in sorted(known)]})


def _check_folder(out: Path, identity: dict[str, Any]) -> dict[int, dict[str, Any]]:
    """Shards already finished by an earlier run of the same command (verified)."""
    for name in (schema.MANIFEST, schema.PROGRESS):
        path = out / name
        if path.exists():
            found = read_json(path, name)
            if found.get("generator") != identity:
                raise DatasetError(
                    f"{out}: holds another dataset ({name}: task {found.get('task', {}).get('id')}"
                    f", config {found.get('generator')}); choose another --out")
    progress = out / schema.PROGRESS
    if not progress.exists():
        return {}
    done = {}
    for shard in read_json(progress, schema.PROGRESS)["shards"]:
        path, rows = out / shard["path"], _rows_path(out, shard["index"])
        if "episode_rows" not in shard:   # (progress files before .progress/ held them)
            try:
                shard = {**shard, "episode_rows": read_json(rows, "shard episode rows")}
            except SpltBenchError:
                continue                   # its rows are lost or torn: generate it again
        if path.exists() and sha256_file(path) == shard["sha256"]:
            done[shard["index"]] = shard
    return done


def generate(task_id: str, steps: int, seed: int, out: Path, workers: int = 1,
             episodes_per_shard: int | None = None, progress: bool = True,
             task_options: dict[str, float] | None = None, recipe: str | None = None,
             executor: Executor = LOCAL) -> dict[str, Any]:
    """Generate (or resume, or verify) a dataset; returns its manifest. ``recipe`` names one
    of the spec's ``[datasets.<name>]`` recipes (default: its ``[dataset]``); ``executor``
    where the shards run (``workers`` at once), which changes no byte."""
    from splt_bench.data.reader import load

    spec = get_spec(task_id).with_options(task_options)
    recipe = "" if recipe in (None, spec.dataset.name) else recipe
    spec = spec.with_recipe(recipe or None)
    if steps < 1:
        raise DatasetError(f"--steps = {steps} should be >= 1")
    config = GenerateConfig(task_id, steps, seed,
                            episodes_per_shard or spec.dataset.episodes_per_shard,
                            tuple(sorted(spec.options.items())), recipe)
    identity = config.identity()
    out = Path(out)
    if (out / schema.MANIFEST).exists():
        _check_folder(out, identity)
        return load(out).manifest
    out.mkdir(parents=True, exist_ok=True)
    known = _check_folder(out, identity)   # index -> shard info, verified on disk
    reused = set(known)
    finished: list[dict[str, Any]] = []
    total = 0

    def todo() -> Iterator[int]:
        index = 0
        while True:
            if index not in reused:
                yield index
            index += 1

    bar = tqdm(total=steps, unit="step", desc=f"generate {task_id}", disable=not progress,
               dynamic_ncols=True)
    results = _results(config, todo(), workers, executor)
    try:
        index = 0
        while total < steps:
            if index not in reused:
                got, (records, params) = next(results)
                assert got == index
                records, params = _cut(records, params, steps - total)
                known[index] = _write_shard(out, config, index, records, params)
                _note_shard(out, identity, spec.id, known, index)
            finished.append(known[index])
            total += known[index]["rows"]
            bar.update(min(known[index]["rows"], steps - bar.n))
            index += 1
    finally:
        results.close()
        bar.close()
    return _finish(out, config, identity, finished, workers, executor, progress)


def _cut(records: list[EpisodeRecord], params: list[dict[str, Any]], needed: int):
    total = 0
    for k, r in enumerate(records):
        total += r.length
        if total >= needed:
            return records[:k + 1], params[:k + 1]
    return records, params


def _finish(out: Path, config: GenerateConfig, identity: dict[str, Any],
            shards: list[dict[str, Any]], workers: int = 1, executor: Executor = LOCAL,
            progress: bool = False) -> dict[str, Any]:
    from splt_bench.data.reader import compute_stats, load

    spec = config.spec()
    rows = [row for shard in shards for row in shard["episode_rows"]]
    episodes = schema.rows_table(rows)
    atomic_write(out / schema.EPISODES, lambda tmp: schema.write_table(episodes, tmp))
    manifest = {
        "format_version": schema.FORMAT_VERSION,
        "dataset_id": dataset_id(spec),
        "dataset_name": spec.dataset.name,
        "dataset_version": spec.dataset.version,
        "task": {"id": spec.id, "version": spec.version, "sha256": spec.sha256,
                 "obs_dim": spec.obs_dim, "action_dim": spec.action_dim},
        "generator": identity,
        "totals": {"rows": sum(s["rows"] for s in shards), "episodes": len(rows),
                   "shards": len(shards)},
        "shards": [{k: v for k, v in s.items() if k != "episode_rows"} for s in shards],
        "episodes_table": {"path": schema.EPISODES, "sha256": sha256_file(out / schema.EPISODES)},
        "episode_seeds": [row["seed"] for row in rows],
        "libraries": library_versions(),
        "command": " ".join(["splt-bench", "generate", spec.id, "--steps", str(config.steps),
                             "--seed", str(config.seed),
                             *(["--recipe", config.recipe] if config.recipe else []), *(
                                 f"--task-option {k}={v:g}" for k, v in config.task_options)]),
    }
    if spec.declared_inline:            # new task versions: the manifest carries them
        manifest["task"]["observation_features"] = spec.features_table()
        manifest["reference"] = reference.measure(spec, executor=executor, workers=workers,
                                                  progress=progress)
    atomic_write_json(out / schema.MANIFEST, manifest)
    (out / schema.PROGRESS).unlink(missing_ok=True)
    shutil.rmtree(out / schema.PROGRESS_ROWS, ignore_errors=True)
    dataset = load(out)
    compute_stats(dataset)
    write_card(out, dataset)
    return manifest


def write_card(out: Path, dataset) -> None:
    """The dataset's README.md card (:mod:`splt_bench.data.describe`); not in the manifest."""
    columns = dataset.table.column_names          # read once already, by compute_stats
    text = describe.card(get_spec(dataset.task_id), dataset.manifest, columns,
                         dataset.episode_table.column_names)
    atomic_write(out / describe.CARD, lambda tmp: tmp.write_text(text))
