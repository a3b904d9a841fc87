"""Results files: one JSON per scored run, validated against ``results.schema.json``.

Results files are untrusted input. Loading one checks, beyond the schema: no NaN or Infinity
anywhere, a task id the registry knows with the spec hash it has, evaluation seeds inside the
task's range that match the episodes one for one, and derived fields that agree with what the
current scoring version computes from the episodes' raw facts (:func:`check_consistent`).
"""

from __future__ import annotations

import json
import math
from functools import cache
from pathlib import Path
from typing import Any

import jsonschema

from splt_bench.core.errors import ResultsError
from splt_bench.core.versions import RESULTS_SCHEMA_VERSION, SCORING_VERSION

TOLERANCE = 1e-9


@cache
def results_schema() -> dict[str, Any]:
    return json.loads((Path(__file__).parent / "results.schema.json").read_text())


def validate(results: dict[str, Any], where: str) -> None:
    validator = jsonschema.Draft202012Validator(results_schema())
    error = next(iter(sorted(validator.iter_errors(results), key=lambda e: list(e.path))), None)
    if error is not None:
        field = ".".join(str(p) for p in error.absolute_path) or "(top level)"
        raise ResultsError(f"{where}: invalid results file: field '{field}': "
                           f"{error.message[:200]}")


def non_finite(obj: Any, path: str = "") -> str | None:
    """The dotted path of the first NaN or Infinity in ``obj``, or None."""
    if isinstance(obj, float) and not math.isfinite(obj):
        return path or "(top level)"
    if isinstance(obj, dict):
        items = obj.items()
    elif isinstance(obj, list):
        items = enumerate(obj)
    else:
        return None
    for key, value in items:
        found = non_finite(value, f"{path}.{key}" if path else str(key))
        if found:
            return found
    return None


def read_results(path: Path) -> dict[str, Any]:
    """A results file's JSON, refusing NaN and Infinity with the field named."""
    try:
        text = Path(path).read_text()
    except FileNotFoundError:
        raise ResultsError(f"{path}: results file not found") from None
    except (OSError, UnicodeDecodeError) as e:
        raise ResultsError(f"{path}: unreadable results file ({type(e).__name__})") from None
    try:
        results = json.loads(text)
    except json.JSONDecodeError as e:
        raise ResultsError(f"{path}: not valid JSON ({e.msg} at line {e.lineno})") from None
    except RecursionError:
        raise ResultsError(f"{path}: JSON nested too deeply") from None
    bad = non_finite(results)
    if bad:
        raise ResultsError(f"{path}: field '{bad}' is NaN or Infinity; results hold finite "
                           "numbers only")
    if not isinstance(results, dict):
        raise ResultsError(f"{path}: a results file is a JSON object")
    return results


UPGRADABLE = ("2.0", "splt-1")    # read by upgrading in memory (see :func:`upgrade`)


def load_results(path: Path) -> dict[str, Any]:
    """A validated, consistent results file of the current schema and scoring version (or one
    :func:`upgrade` brings to it in memory)."""

    results = upgrade(read_results(path), str(path))
    validate(results, str(path))
    check_consistent(results, str(path))
    return results


def upgrade(results: dict[str, Any], where: str) -> dict[str, Any]:
    """Results of schema 2.0 / scoring ``splt-1`` under the current versions, in memory; the
    file keeps its bytes. ``splt-2`` only redefined the optimism gap (per decision, on the
    agent's terms), which ``splt-1`` files cannot have: they recorded no per-decision
    predictions, so their gap is empty. Everything else is checked as stored."""
    found = (results.get("schema_version"), results.get("scoring_version"))
    if found == (RESULTS_SCHEMA_VERSION, SCORING_VERSION):
        return results
    if found == (None, None):
        raise ResultsError(f"{where}: not a results file (no schema_version or "
                           "scoring_version)")
    if found != UPGRADABLE:
        raise ResultsError(f"{where}: schema {found[0]!r}, scoring version {found[1]!r}; this "
                           f"splt-bench reads {RESULTS_SCHEMA_VERSION} / {SCORING_VERSION} "
                           f"(and {UPGRADABLE[0]} / {UPGRADABLE[1]}): run `splt-bench rescore "
                           f"{where}`")
    from splt_bench.harness.metrics import metric_summary

    episodes, summary = results.get("episodes"), results.get("summary")
    if not (isinstance(episodes, list) and all(isinstance(e, dict) for e in episodes)
            and isinstance(summary, dict)):
        raise ResultsError(f"{where}: fields 'episodes' and 'summary' should be a list of "
                           "objects and an object")
    episodes = [{**e, "prediction": None, "trace": {}} for e in episodes]
    return {**results, "schema_version": RESULTS_SCHEMA_VERSION,
            "scoring_version": SCORING_VERSION, "prediction_terms": None,
            "upgraded_from": {"schema_version": found[0], "scoring_version": found[1]},
            "episodes": episodes,
            "summary": {**summary, "optimism_gap": metric_summary("optimism_gap", episodes),
                        "trace": {}}}


def task_of(results: dict[str, Any], where: str):
    """The registry's spec for a results file's task; refused if unknown or of another hash."""
    from splt_bench.tasks.registry import get_spec, list_tasks

    task_id = results["task"]["id"]
    if task_id not in {s.id for s in list_tasks()}:
        raise ResultsError(f"{where}: field 'task.id' = {task_id[:80]!r} is not a registered "
                           "task")
    spec = get_spec(task_id)
    if results["task"]["sha256"] != spec.sha256:
        raise ResultsError(f"{where}: field 'task.sha256' does not match the registered spec "
                           f"of {spec.id} (scored on another spec)")
    return spec


def _differs(a: Any, b: Any) -> bool:
    if isinstance(a, dict) and isinstance(b, dict):
        return a.keys() != b.keys() or any(_differs(a[k], b[k]) for k in a)
    if isinstance(a, bool) or isinstance(b, bool):
        return a is not b
    if isinstance(a, int | float) and isinstance(b, int | float):
        return abs(a - b) > TOLERANCE * max(1.0, abs(a), abs(b))
    return a != b


def check_consistent(results: dict[str, Any], where: str) -> None:
    """Refuse a file whose seeds, derived episode fields or summary disagree with its raw facts."""
    from splt_bench.harness.metrics import DERIVED_KEYS, TASK_KEYS, derive_episode, summarize

    spec = task_of(results, where)
    split = results.get("seed_split", "eval")
    if split not in spec.seeds:
        raise ResultsError(f"{where}: field 'seed_split' = {split!r} is not a seed range of "
                           f"{spec.id}")
    seeds = results["eval_seeds"]
    if [e["seed"] for e in results["episodes"]] != seeds:
        raise ResultsError(f"{where}: the episodes' seeds do not match field 'eval_seeds'")
    if len(set(seeds)) != len(seeds) or not all(s in spec.seeds[split] for s in seeds):
        raise ResultsError(f"{where}: field 'eval_seeds' repeats seeds or leaves the task's "
                           f"{split} seeds {spec.seeds[split]}")
    for k, episode in enumerate(results["episodes"]):
        derived = derive_episode(episode, spec)
        for key in (*DERIVED_KEYS, *(k for k in TASK_KEYS if k in derived)):
            if _differs(episode.get(key), derived[key]):
                raise ResultsError(f"{where}: field 'episodes.{k}.{key}' = {episode[key]!r} "
                                   f"disagrees with its raw facts ({derived[key]!r})")
    summary = summarize(results["episodes"])
    for key, value in summary.items():
        if _differs(results["summary"].get(key), value):
            raise ResultsError(f"{where}: field 'summary.{key}' disagrees with the episodes; "
                               "the leaderboard recomputes summaries and refuses edited ones")

