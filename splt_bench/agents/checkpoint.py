"""Agents from checkpoint folders: the model kind's registered builder (see
:mod:`splt_bench.models.registry`) picks its planner or policy wrapper."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from splt_bench.core.errors import SpltBenchError
from splt_bench.core.resolve import resolve
from splt_bench.models import checkpoint, registry
from splt_bench.tasks.spec import TaskSpec


def checkpoint_agent(folder: Path, spec: TaskSpec, **options: Any):
    """(batched agent, config.json with the resolved agent options, train_meta.json)."""
    model, config, meta = checkpoint.load(folder)
    trained_on = meta.get("task_id")
    if trained_on is not None and spec.obs_dim != model.cfg.obs_dim:
        raise SpltBenchError(f"{folder}: trained on {trained_on} (obs_dim "
                             f"{model.cfg.obs_dim}), cannot act on {spec.id}")
    build = resolve(registry.kind(config["kind"]).agent)
    agent, agent_config = build(model, meta, spec, **options)
    if agent_config:
        config = {**config, "agent": agent_config}
    return agent, config, meta
