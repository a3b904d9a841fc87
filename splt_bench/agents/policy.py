"""Agents for models that map a context straight to an action (BC, DT, IQL)."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
import torch

from splt_bench.agents.history import StepHistory
from splt_bench.core.agents import UNDISCOUNTED, BatchAction
from splt_bench.data.reference import expert_return
from splt_bench.tasks.spec import TaskSpec


class ContextAgent:
    """Keeps each episode's last ``history`` observations and actions (and, with a return
    target, the return-to-go: target minus the rewards received) and asks ``model.act``."""

    batched = True

    def __init__(self, model: torch.nn.Module, history: int | None = None,
                 target: float | None = None) -> None:
        self.model, self.target = model, target
        self.history = history or model.cfg.history
        self.steps = StepHistory(0, 0)
        self.rtg: list[list[float]] = []
        self.prediction_terms = UNDISCOUNTED     # DT's return-to-go: undiscounted, to the end

    def reset_batch(self, task: TaskSpec, seeds: Sequence[int]) -> None:
        from splt_bench.tasks.registry import action_space

        space = action_space(task.id)
        self.low, self.high = space.low, space.high
        self.steps = StepHistory(len(seeds), len(self.low))
        self.rtg = [[self.target] if self.target is not None else [] for _ in seeds]

    def observe_batch(self, rewards: np.ndarray, live: np.ndarray) -> None:
        if self.target is None:
            return
        for slot in np.flatnonzero(live):
            self.rtg[slot].append(self.rtg[slot][-1] - float(rewards[slot]))

    def act_batch(self, observations: np.ndarray, live: np.ndarray) -> BatchAction:
        n = len(self.steps.obs)
        actions = np.zeros((n, len(self.low)), np.float32)
        slots = np.flatnonzero(live)
        self.steps.add_observations(observations, slots)
        for _, group, obs, act in self.steps.contexts(slots, self.history):
            context = {"observations": obs, "actions": act}
            if self.target is not None:
                k = obs.shape[1]
                context["returns"] = torch.as_tensor(
                    np.array([self.rtg[s][-k:] for s in group], np.float32))
            actions[group] = np.clip(self.model.act(context).numpy(), self.low, self.high)
        self.steps.add_actions(actions, slots)
        predicted, trace = None, None
        if self.target is not None:
            predicted = np.array([self.rtg[s][-1] if live[s] else np.nan for s in range(n)])
            trace = {"target": predicted}
        return BatchAction(actions, predicted, trace=trace)


def from_checkpoint(model: torch.nn.Module, meta: dict[str, Any], spec: TaskSpec,
                    **options: Any) -> tuple[ContextAgent, dict[str, Any]]:
    """BC and IQL checkpoints: ``history=`` only."""
    return ContextAgent(model, **options), {}


def dt_target(target: Any, meta: dict[str, Any]) -> tuple[float, str]:
    """(absolute return target, the rule that gave it) for DT's ``target`` option."""
    best = meta.get("dataset_max_return")
    if target == "max":
        return float(best), "max return in the dataset (DT(m))"
    if target == "expert":
        return (expert_return(meta.get("dataset") or {}),
                "expected return of the best data controller (DT(e))")
    if isinstance(target, int | float) and not isinstance(target, bool) and target > 0:
        return float(target) * float(best), f"{target} x max return in the dataset (DT(t))"
    raise ValueError(f"target = {target!r} should be max, expert or a positive fraction of max")


def dt_from_checkpoint(model: torch.nn.Module, meta: dict[str, Any], spec: TaskSpec,
                       target: Any = "max", **options: Any
                       ) -> tuple[ContextAgent, dict[str, Any]]:
    """DT checkpoints: ``target=max|expert|<fraction of max>`` and ``history=``. The expert
    return is the dataset's recorded one (:mod:`splt_bench.data.reference`)."""
    value, rule = dt_target(target, meta)
    return (ContextAgent(model, target=value, **options),
            {"target_return": value, "target_rule": rule})
