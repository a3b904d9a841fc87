"""Agents from checkpoint folders: the model kind picks its planner."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from splt_bench.errors import SpltBenchError
from splt_bench.models import checkpoint
from splt_bench.tasks.spec import TaskSpec


def checkpoint_agent(folder: Path, spec: TaskSpec, **options: Any):
    """(batched agent, config.json, train_meta.json) for a checkpoint folder and agent options."""
    model, config, meta = checkpoint.load(folder)
    trained_on = meta.get("task_id")
    if trained_on is not None and trained_on != spec.id and spec.obs_dim != model.cfg.obs_dim:
        raise SpltBenchError(f"{folder}: trained on {trained_on} (obs_dim "
                             f"{model.cfg.obs_dim}), cannot act on {spec.id}")
    if config["kind"] == "splt":
        from splt_bench.planners.splt_search import SPLTAgent

        return SPLTAgent(model, **options), config, meta
    raise SpltBenchError(f"{folder}: no agent for model kind {config['kind']!r}")
