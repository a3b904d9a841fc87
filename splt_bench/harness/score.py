"""``splt-bench score``: run an agent on a task's evaluation seeds and write a results file.

The seeds run in chunks of ``chunk_size`` episodes (``--batch-size``, or the equal shares of
``--workers``), recorded in the results: a batched agent's float sums and a sampling agent's
draws (TT seeds its generator from a chunk's first seed) depend on which episodes run together.
With ``--out`` the file is rewritten, ``complete: false``, as each chunk finishes, and a run that
is interrupted (Ctrl-C) or stopped by a fatal error also writes the episodes that finished
before it re-raises, so the command exits non-zero. The same command run again resumes
(:func:`resume_from`): it keeps the finished chunks' episodes and runs the other chunks whole,
so the results equal an uninterrupted run's for any agent whose episodes depend only on the
chunk it is given (every built-in agent; an agent that carries random state from one batch to
the next does not). Only the wall time, summed over the runs, differs.
"""

from __future__ import annotations

import dataclasses
import json
import math
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

from tqdm import tqdm

from splt_bench.agents.loader import LoadedAgent, is_checkpoint_folder
from splt_bench.core.agents import UNDISCOUNTED, PredictionTerms
from splt_bench.core.errors import OptionsError, ResultsError, SpltBenchError
from splt_bench.core.executor import LOCAL, Executor, ordered_map
from splt_bench.core.io import atomic_write_json
from splt_bench.core.versions import RESULTS_SCHEMA_VERSION as SCHEMA_VERSION
from splt_bench.core.versions import SCORING_VERSION, __version__, library_versions
from splt_bench.harness.isolation import load_agent
from splt_bench.harness.metrics import episode_record, summarize
from splt_bench.harness.results import read_results, validate
from splt_bench.harness.trace import trace_path, write_trace
from splt_bench.harness.video import Filmer
from splt_bench.rollout import EpisodeRecord, episodes_at_once, run_episodes
from splt_bench.tasks.registry import eval_options, get_spec
from splt_bench.tasks.spec import TaskSpec

DEFAULT_EPISODES = 100
MAX_STEP_TIMEOUT_S = 3600.0
MAX_BATCH = 4096


def check_run_options(step_timeout: float, batch_size: int) -> None:
    """One-line OptionsError for an out-of-range --step-timeout or --batch-size."""
    if not (isinstance(step_timeout, int | float) and math.isfinite(step_timeout)
            and 0 < step_timeout <= MAX_STEP_TIMEOUT_S):
        raise OptionsError(f"--step-timeout = {step_timeout} should be a number of seconds in "
                           f"(0, {MAX_STEP_TIMEOUT_S:g}]")
    if not 1 <= batch_size <= MAX_BATCH:
        raise OptionsError(f"--batch-size = {batch_size} should be in [1, {MAX_BATCH}]")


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


def provenance(label: str | None, dataset: Path | None, training_seed: int | None
               ) -> dict[str, Any]:
    """Overrides from ``--label/--dataset/--training-seed`` for a third-party agent's results."""
    out: dict[str, Any] = {}
    if label is not None:
        if not label.strip() or len(label) > 100 or any(c in label for c in "\n\r\t"):
            raise OptionsError(f"--label = {label!r} should be 1-100 characters on one line")
        out["label"] = label
    if dataset is not None:
        from splt_bench.data import load

        ds = load(dataset)
        out["dataset"] = {"id": ds.dataset_id, "manifest_sha256": ds.sha256}
    if training_seed is not None:
        if not 0 <= training_seed < 2**31:
            raise OptionsError(f"--training-seed = {training_seed} should be in [0, 2**31)")
        out["training_seed"] = training_seed
    return out


def results_dict(spec: TaskSpec, loaded: LoadedAgent, seeds: list[int], split: str,
                 records: list[EpisodeRecord], complete: bool, wall: float,
                 overrides: dict[str, Any] | None = None, chunk: int | None = None,
                 resumed: dict[int, dict[str, Any]] | None = None,
                 resumed_terms: dict[str, Any] | None = None) -> dict[str, Any]:
    """``resumed``: episodes (seed -> episode entry) of an earlier, interrupted run of this
    command, merged with ``records`` in seed order; ``chunk``: episodes scored together."""
    overrides = overrides or {}
    by_seed = dict(resumed or {})
    by_seed.update({r.seed: episode_record(r.raw(), spec) for r in records})
    episodes = [by_seed[s] for s in seeds if s in by_seed]
    terms = dataclasses.asdict(run_terms(records)) if records or resumed_terms is None \
        else resumed_terms
    results = {
        "schema_version": SCHEMA_VERSION,
        "splt_bench_version": __version__,
        "task": {"id": spec.id, "version": spec.version, "sha256": spec.sha256},
        "task_options": dict(spec.options),
        "agent": {"spec": loaded.spec, "source": loaded.source, "name": loaded.name,
                  "params": loaded.params, "label": overrides.get("label", loaded.label),
                  "label_source": "user" if "label" in overrides else "splt-bench",
                  "config": loaded.config},
        "dataset": overrides.get("dataset", loaded.dataset),
        "training_seed": overrides.get("training_seed", loaded.training_seed),
        "eval_seeds": [e["seed"] for e in episodes],
        "seed_split": split,
        "complete": complete,
        "scoring_version": SCORING_VERSION,
        "libraries": library_versions(),
        "prediction_terms": terms,
        "wall_time_s": round(wall, 3),
        "episodes": episodes,
        "summary": summarize(episodes) if episodes else None,
    }
    if chunk is not None:
        results["chunk_size"] = chunk
        if not complete:
            results["planned_eval_seeds"] = seeds
    return results


def run_terms(records: list[EpisodeRecord]) -> PredictionTerms:
    """The prediction terms the agent declared (checked by the runner at reset)."""
    return next((r.prediction_terms for r in records if r.prediction_terms is not None),
                UNDISCOUNTED)


def score(task_id: str, agent: str | LoadedAgent, episodes: int | None = None,
          seed_slice: str | None = None, out: Path | None = None, batch_size: int = 256,
          step_timeout: float = 30.0, progress: bool = True, split: str = "eval",
          isolate: bool = True, overrides: dict[str, Any] | None = None,
          memory_gb: float | None = None, task_options: dict[str, Any] | None = None,
          trace: bool = False, video: int = 0, executor: Executor = LOCAL,
          workers: int = 1) -> dict[str, Any]:
    """Score an agent; returns the results dict (also written to ``out`` when given).
    ``task_options`` set the task's dial (recorded in the results; default values are not).
    ``trace`` also writes the per-decision trace beside ``out`` (:mod:`.trace`); ``video`` the
    first that many episodes as GIFs beside it (:mod:`.video`). With ``workers > 1`` or a Ray
    ``executor`` the seeds are split into ``workers`` equal chunks (at most ``batch_size``
    each), each scored by its own copy of the agent (:func:`score_chunk`) in a process of its
    own or a Ray task, ``workers`` at once; the records do not depend on the executor."""
    check_run_options(step_timeout, batch_size)
    fan_out = workers > 1 or not executor.is_local
    if workers < 1:
        raise OptionsError(f"--workers = {workers} should be >= 1")
    if fan_out and not isinstance(agent, str):
        raise OptionsError("an agent loaded in this process cannot be sent to other workers; "
                           "pass its spec string")
    if fan_out and video:
        raise OptionsError("--video films in this process: use it with --workers 1 and the "
                           "local executor")
    if trace and out is None:
        raise OptionsError("--trace needs --out (the trace file goes beside the results)")
    if video and out is None:
        raise OptionsError("--video needs --out (the videos go beside the results)")
    if video < 0:
        raise OptionsError(f"--video = {video} should be >= 0")
    spec = get_spec(task_id).with_options(task_options)
    seeds = eval_seeds(spec, episodes, seed_slice, split)
    together = (chunk_size(len(seeds), batch_size, workers) if fan_out
                else episodes_at_once(spec, batch_size))
    chunks = [seeds[i:i + together] for i in range(0, len(seeds), together)]
    loaded = agent if isinstance(agent, LoadedAgent) else load_agent(
        agent, spec, step_timeout, isolate, memory_gb)
    started = time.perf_counter()
    finished: dict[int, EpisodeRecord] = {}           # seed -> record, this run's
    filmer = Filmer(Path(out), seeds, 1.0 / spec.dt) if video else None

    def write(complete: bool) -> dict[str, Any]:
        records = [finished[s] for s in seeds if s in finished]
        results = results_dict(spec, loaded, seeds, split, records, complete,
                               earlier_wall + time.perf_counter() - started, overrides,
                               together, resumed, resumed_terms)
        if records and trace and complete:
            results["trace_file"] = write_trace(trace_path(Path(out)), records,
                                                run_terms(records))
        if results["episodes"]:
            validate(results, f"results of {loaded.spec}")
            if out is not None:
                atomic_write_json(Path(out), results)
        return results

    try:
        resumed, resumed_terms, earlier_wall = {}, None, 0.0
        if out is not None:
            resumed, resumed_terms, earlier_wall = resume_from(
                Path(out), results_dict(spec, loaded, seeds, split, [], False, 0.0, overrides,
                                        together), chunks, trace or video > 0)
        todo = [c for c in chunks if not all(s in resumed for s in c)]

        def chunk_done(got: list[EpisodeRecord]) -> None:
            finished.update({r.seed: r for r in got})
            if out is not None:
                write(complete=False)

        with tqdm(total=len(seeds), initial=len(seeds) - sum(map(len, todo)), unit="ep",
                  desc=f"score {loaded.label} on {spec.id}" + (" (resumed)" if resumed else ""),
                  disable=not progress, dynamic_ncols=True) as bar:
            if fan_out:
                for got in _fan_out(spec, str(agent), todo, batch_size, step_timeout, isolate,
                                    memory_gb, executor, workers):
                    bar.update(len(got))
                    chunk_done(got)
            else:
                for got in _local(spec, loaded, seeds, todo, video, filmer, bar.update,
                                  finished.__setitem__):
                    chunk_done(got)
    except BaseException:
        if finished and out is not None:
            write(complete=False)
        raise
    finally:
        _close(loaded)
    return write(complete=True)


RESUME_KEYS = ("schema_version", "splt_bench_version", "task", "task_options", "agent",
               "dataset", "training_seed", "seed_split", "scoring_version", "libraries",
               "chunk_size", "planned_eval_seeds")


def resume_from(out: Path, fresh: dict[str, Any], chunks: list[list[int]], no_resume: bool
                ) -> tuple[dict[int, dict[str, Any]], dict[str, Any] | None, float]:
    """The episodes (seed -> entry) of the chunks an interrupted run of the same command
    finished and left in ``out``, its prediction terms and wall time; nothing for a missing or
    complete file (scored again and replaced). A partial run of anything else (another agent,
    task option, library version, chunking...) is a one-line error: it is not overwritten."""
    if not out.exists():
        return {}, None, 0.0
    old = read_results(out)
    if old.get("complete") is not False:
        return {}, None, 0.0
    where = f"{out} holds an unfinished run"
    if "planned_eval_seeds" not in old:
        raise ResultsError(f"{where} from an older splt-bench that cannot be resumed; move it "
                           "away to score from the start")
    if no_resume:
        raise OptionsError(f"{where}; --trace and --video runs do not resume: move it away to "
                           "score from the start")
    fresh = json.loads(json.dumps(fresh))            # tuples as lists, as the file has them
    differ = next((k for k in RESUME_KEYS if old.get(k) != fresh[k]), None)
    if differ is not None:
        raise ResultsError(f"{where} with another {differ}; re-run its own command to resume "
                           "it, or move it away")
    validate(old, str(out))
    episodes = {e["seed"]: e for e in old["episodes"]}
    if len(episodes) != len(old["episodes"]) or not set(episodes) <= set(old["planned_eval_seeds"]):
        raise ResultsError(f"{where} with repeated or unplanned seeds; move it away")
    done = [s for c in chunks if all(s in episodes for s in c) for s in c]
    return {s: episodes[s] for s in done}, old["prediction_terms"], float(old["wall_time_s"])


def _local(spec: TaskSpec, loaded: LoadedAgent, seeds: list[int], chunks: list[list[int]],
           video: int, filmer: Filmer | None, on_done, on_record) -> Iterator[list[EpisodeRecord]]:
    """Each chunk's records, scored in this process by ``loaded``; ``on_record(seed, record)``
    as each episode ends (an interrupted chunk keeps them), the first ``video`` of ``seeds``
    filmed."""
    for chunk in chunks:
        start = seeds.index(chunk[0])

        def episode_done(k: int, record: EpisodeRecord, start: int = start) -> None:
            on_record(record.seed, record)
            if filmer is not None:
                filmer.episode_done(start + k)

        def frame(k: int, t: int, image: Any, start: int = start) -> None:
            filmer.frame(start + k, t, image)

        yield run_episodes(spec, loaded.agent, chunk, [eval_options(spec, s) for s in chunk],
                           batch_size=len(chunk), on_done=on_done, on_record=episode_done,
                           film=[k - start for k in range(start, start + len(chunk))
                                 if k < video],
                           on_frame=frame if filmer else None)


def _close(loaded: LoadedAgent) -> None:
    close = getattr(loaded.agent, "close", None)
    if callable(close):
        close()


def score_chunk(task_id: str, task_options: dict[str, Any], agent: str, seeds: list[int],
                batch_size: int, step_timeout: float, isolate: bool, memory_gb: float | None
                ) -> list[EpisodeRecord]:
    """One worker's share of a fanned-out score: its own copy of the agent on ``seeds``."""
    spec = get_spec(task_id).with_options(task_options)
    loaded = load_agent(agent, spec, step_timeout, isolate, memory_gb)
    try:
        return run_episodes(spec, loaded.agent, seeds, [eval_options(spec, s) for s in seeds],
                            batch_size=batch_size)
    finally:
        _close(loaded)


def chunk_size(seeds: int, batch_size: int, workers: int) -> int:
    """Seeds per chunk when ``score`` fans ``seeds`` out to ``workers``: equal chunks of at
    most ``batch_size``."""
    return min(batch_size, math.ceil(seeds / workers))


def _fan_out(spec: TaskSpec, agent: str, chunks: list[list[int]], batch_size: int,
             step_timeout: float, isolate: bool, memory_gb: float | None, executor: Executor,
             workers: int) -> Iterator[list[EpisodeRecord]]:
    """Each chunk's records, in chunk order, scored ``workers`` chunks at a time."""
    head, sep, rest = agent.partition(":")
    if is_checkpoint_folder(head):    # the same folder from any worker's working directory
        agent = str(Path(head).resolve()) + sep + rest
    items = ((spec.id, dict(spec.options), agent, chunk, batch_size, step_timeout, isolate,
              memory_gb) for chunk in chunks)
    return ordered_map(executor, score_chunk, items, workers)
