"""Per-episode observation and action histories, shared by the agents that act on a context."""

from __future__ import annotations

from collections.abc import Iterator

import numpy as np
import torch


class StepHistory:
    """Each slot's observations and executed actions; contexts of the last ``k`` steps, grouped
    by episode step so that every group plans in one batch."""

    def __init__(self, slots: int, act_dim: int) -> None:
        self.act_dim = act_dim
        self.obs: list[list[np.ndarray]] = [[] for _ in range(slots)]
        self.act: list[list[np.ndarray]] = [[] for _ in range(slots)]

    def add_observations(self, observations: np.ndarray, slots: np.ndarray) -> None:
        for slot in slots:
            self.obs[slot].append(np.asarray(observations[slot], np.float32))

    def add_actions(self, actions: np.ndarray, slots: np.ndarray) -> None:
        for slot in slots:
            self.act[slot].append(actions[slot])

    def contexts(self, slots: np.ndarray, history: int
                 ) -> Iterator[tuple[int, list[int], torch.Tensor, torch.Tensor]]:
        """(steps seen t, slots, obs (G, k, D), actions (G, k - 1, A)), k = min(history, t)."""
        for t in sorted({len(self.obs[s]) for s in slots}):
            group = [int(s) for s in slots if len(self.obs[s]) == t]
            k = min(history, t)
            obs = torch.as_tensor(np.stack([self.obs[s][-k:] for s in group]))
            act = torch.as_tensor(np.stack(
                [np.reshape(self.act[s][t - k:t - 1], (k - 1, self.act_dim)) for s in group]
            ).astype(np.float32))
            yield t, group, obs, act
