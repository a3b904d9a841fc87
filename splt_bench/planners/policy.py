"""Agents for models that map a context straight to an action (BC, DT, IQL)."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import torch

from splt_bench.harness.agents import BatchAction
from splt_bench.tasks.spec import TaskSpec


class ContextAgent:
    """Keeps each episode's last ``history`` observations and actions (and, with a return
    target, the return-to-go: target minus the rewards received) and asks ``model.act``."""

    batched = True

    def __init__(self, model: torch.nn.Module, history: int | None = None,
                 target: float | None = None) -> None:
        self.model, self.target = model, target
        self.history = history or model.cfg.history
        self.obs: list[list[np.ndarray]] = []
        self.act: list[list[np.ndarray]] = []
        self.rtg: list[list[float]] = []

    def reset_batch(self, task: TaskSpec, seeds: Sequence[int]) -> None:
        from splt_bench.tasks.registry import action_space

        space = action_space(task.id)
        self.low, self.high = space.low, space.high
        self.obs, self.act = [[] for _ in seeds], [[] for _ in seeds]
        self.rtg = [[self.target] if self.target is not None else [] for _ in seeds]

    def observe_batch(self, rewards: np.ndarray, live: np.ndarray) -> None:
        if self.target is None:
            return
        for slot in np.flatnonzero(live):
            self.rtg[slot].append(self.rtg[slot][-1] - float(rewards[slot]))

    def act_batch(self, observations: np.ndarray, live: np.ndarray) -> BatchAction:
        n, dim = len(self.obs), len(self.low)
        actions = np.zeros((n, dim), np.float32)
        slots = np.flatnonzero(live)
        for slot in slots:
            self.obs[slot].append(np.asarray(observations[slot], np.float32))
        for t in sorted({len(self.obs[s]) for s in slots}):
            group = [s for s in slots if len(self.obs[s]) == t]
            k = min(self.history, t)
            context = {
                "observations": torch.as_tensor(np.stack([self.obs[s][-k:] for s in group])),
                "actions": torch.as_tensor(np.stack(
                    [np.reshape(self.act[s][t - k:t - 1], (k - 1, dim)) for s in group]
                ).astype(np.float32)),
            }
            if self.target is not None:
                context["returns"] = torch.as_tensor(
                    np.array([self.rtg[s][-k:] for s in group], np.float32))
            actions[group] = np.clip(self.model.act(context).numpy(), self.low, self.high)
        for slot in slots:
            self.act[slot].append(actions[slot])
        predicted = None
        if self.target is not None:
            predicted = np.array([self.rtg[s][-1] if live[s] else np.nan for s in range(n)])
        return BatchAction(actions, predicted)
