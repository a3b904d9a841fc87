"""``splt-bench rescore``: recompute a results file's derived fields under the current scoring
version, from the raw facts it stores; nothing is re-run.

Files of results schema 1.0 (scoring version ``lb1``) stored derived fields only. Their raw facts
are recovered exactly where the old fields determine them: the reward sum is the old return (which
did not yet include a failure's penalty), km as stored, route progress = old route completion x
the episode's route length, one event per counted collision and infraction (their steps were not
recorded: ``step`` is null), and the failure's reason and step parsed from its text. The rewritten
file notes what it was made from in ``rescored_from`` (schema, scoring version, sha256 of the old
bytes); the old bytes stay in version control.
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any

from splt_bench.core.errors import ResultsError
from splt_bench.core.io import atomic_write_json, sha256_file
from splt_bench.core.versions import RESULTS_SCHEMA_VERSION as SCHEMA_VERSION
from splt_bench.core.versions import SCORING_VERSION
from splt_bench.harness.metrics import episode_record, summarize
from splt_bench.harness.results import read_results, task_of, validate
from splt_bench.rollout import COLLISION
from splt_bench.tasks.registry import backend, eval_route_length
from splt_bench.tasks.spec import TaskSpec

_AT_STEP = re.compile(r"^(.*) at step (\d+)$", re.S)


def legacy_raw(e: dict[str, Any], spec: TaskSpec) -> dict[str, Any]:
    """Raw facts of a schema-1.0 episode record."""
    failure = None
    if e["failure"] is not None:
        m = _AT_STEP.match(e["failure"])
        reason, step = (m.group(1), int(m.group(2))) if m else (e["failure"], None)
        failure = {"reason": reason, "step": step,
                   "source": "simulator" if reason.startswith("simulator") else "agent"}
    route_length = eval_route_length(spec, int(e["seed"]))
    # the old success was: no failure, no collision and the goal (where the task has one)
    goal = bool(e["success"]) if backend(spec).has_goal else None
    events = [{"type": COLLISION, "step": None}] * int(e["collisions"])
    for kind, count in sorted(e["infractions"].items()):
        events += [{"type": kind, "step": None}] * int(count)
    return {"seed": int(e["seed"]), "length": int(e["length"]), "reward_sum": float(e["return"]),
            "terminated": bool(e.get("terminated", False)),
            "truncated": bool(e.get("truncated", False)), "km": float(e["km"]),
            "progress_m": float(e["route_completion"]) / 100.0 * route_length,
            "route_length_m": route_length, "goal_reached": goal, "events": events,
            "clipped_actions": int(e.get("clipped_actions", 0)),
            "predicted_return": e["predicted_return"], "prediction": None, "trace": {},
            "failure": failure}


def rescore_results(results: dict[str, Any], where: str) -> dict[str, Any]:
    """The results under the current schema and scoring version."""
    spec = task_of(results, where)
    legacy = results.get("schema_version") == "1.0"
    if not legacy and results.get("schema_version") not in ("2.0", SCHEMA_VERSION):
        raise ResultsError(f"{where}: schema_version {results.get('schema_version')!r} is not "
                           f"one this splt-bench reads (1.0, 2.0, {SCHEMA_VERSION})")
    try:
        raws = [legacy_raw(e, spec) if legacy else {"prediction": None, "trace": {}, **e}
                for e in results["episodes"]]
        episodes = [episode_record(raw, spec) for raw in raws]
    except (KeyError, TypeError, ValueError, AttributeError) as e:
        raise ResultsError(f"{where}: an episode record lacks or mangles a raw fact "
                           f"({type(e).__name__}: {e})") from None
    out = {**results, "schema_version": SCHEMA_VERSION, "scoring_version": SCORING_VERSION,
           "episodes": episodes, "summary": summarize(episodes)}
    out.setdefault("task_options", {})
    out.setdefault("seed_split", "eval")
    out.setdefault("complete", True)
    out.setdefault("prediction_terms", None)
    return out


def rescore(path: Path) -> tuple[dict[str, Any], bool]:
    """Rescore one file in place (atomically). Returns (results, whether the bytes changed)."""
    old = read_results(path)
    new = rescore_results(old, str(path))
    if old.get("scoring_version") != SCORING_VERSION or old.get("schema_version") != (
            SCHEMA_VERSION):
        new["rescored_from"] = {"schema_version": old.get("schema_version"),
                                "scoring_version": old.get("scoring_version"),
                                "sha256": sha256_file(path)}
    validate(new, str(path))
    if new == old:
        return new, False
    atomic_write_json(path, new)
    return new, True
