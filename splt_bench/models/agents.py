"""Agents from checkpoint folders: the model kind picks its planner or policy wrapper."""

from __future__ import annotations

from functools import cache
from pathlib import Path
from typing import Any

from splt_bench.errors import SpltBenchError
from splt_bench.models import checkpoint
from splt_bench.tasks.spec import TaskSpec


@cache
def expert_return(task_id: str) -> float:
    """Mean return of the best data controller (the oracle's ``EXPERT`` parameters) on the
    first 100 tuning seeds: DT(e)'s target. Never uses evaluation seeds."""
    from splt_bench.harness.score import score
    from splt_bench.tasks.registry import backend, get_spec, resolve

    spec = get_spec(task_id)
    expert = resolve(backend(spec).oracle).EXPERT
    agent = "autopilot" + "".join(f":{k}={v}" for k, v in expert.items())
    results = score(task_id, agent, seed_slice=None, episodes=100, split="tune", progress=False)
    return float(results["summary"]["return"]["mean"])


def dt_target(target: Any, meta: dict[str, Any], spec: TaskSpec) -> tuple[float, str]:
    """(absolute return target, the rule that gave it) for DT's ``target`` option."""
    best = meta.get("dataset_max_return")
    if target == "max":
        return float(best), "max return in the dataset (DT(m))"
    if target == "expert":
        return expert_return(spec.id), "expected return of the best data controller (DT(e))"
    if isinstance(target, int | float) and not isinstance(target, bool) and target > 0:
        return float(target) * float(best), f"{target} x max return in the dataset (DT(t))"
    raise ValueError(f"target = {target!r} should be max, expert or a positive fraction of max")


def checkpoint_agent(folder: Path, spec: TaskSpec, **options: Any):
    """(batched agent, config.json with the resolved agent options, train_meta.json)."""
    model, config, meta = checkpoint.load(folder)
    trained_on = meta.get("task_id")
    if trained_on is not None and spec.obs_dim != model.cfg.obs_dim:
        raise SpltBenchError(f"{folder}: trained on {trained_on} (obs_dim "
                             f"{model.cfg.obs_dim}), cannot act on {spec.id}")
    kind = config["kind"]
    if kind == "splt":
        from splt_bench.planners.splt_search import SPLTAgent

        return SPLTAgent(model, **options), config, meta
    if kind == "tt":
        from splt_bench.planners.tt_beam import TTAgent

        return TTAgent(model, **options), config, meta
    from splt_bench.planners.policy import ContextAgent

    if kind == "dt":
        target, rule = dt_target(options.pop("target", "max"), meta, spec)
        config = {**config, "agent": {"target_return": target, "target_rule": rule}}
        return ContextAgent(model, target=target, **options), config, meta
    if kind in ("bc", "iql"):
        return ContextAgent(model, **options), config, meta
    raise SpltBenchError(f"{folder}: no agent for model kind {kind!r}")
