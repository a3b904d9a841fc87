"""Per-episode histories, shared by every agent that acts on a context (policies, SPLT, TT)."""

from __future__ import annotations

from collections.abc import Iterator, Sequence

import numpy as np
import torch


class StepHistory:
    """Each slot's observations, executed actions and per-step extras (e.g. TT's reward and
    value); contexts of the last ``k`` observations, grouped by episode step so that every group
    plans in one batch."""

    def __init__(self, slots: int, act_dim: int, extras: Sequence[str] = ()) -> None:
        self.act_dim = act_dim
        self.obs: list[list[np.ndarray]] = [[] for _ in range(slots)]
        self.act: list[list[np.ndarray]] = [[] for _ in range(slots)]
        self.extra: dict[str, list[list[float]]] = {
            name: [[] for _ in range(slots)] for name in extras}

    def add_observations(self, observations: np.ndarray, slots: np.ndarray) -> None:
        for slot in slots:
            self.obs[slot].append(np.asarray(observations[slot], np.float32))

    def add_actions(self, actions: np.ndarray, slots: np.ndarray) -> None:
        for slot in slots:
            self.act[slot].append(actions[slot])

    def add_extra(self, name: str, values: np.ndarray, slots: np.ndarray) -> None:
        for slot in slots:
            self.extra[name][slot].append(float(values[slot]))

    def contexts(self, slots: np.ndarray, history: int
                 ) -> Iterator[tuple[int, list[int], torch.Tensor, torch.Tensor]]:
        """(steps seen t, slots, obs (G, k, D), actions (G, k - 1, A)), k = min(history, t)."""
        for t, group, k in self._groups(slots, history):
            obs = torch.as_tensor(np.stack([self.obs[s][-k:] for s in group]))
            act = torch.as_tensor(np.stack(
                [np.reshape(self.act[s][t - k:t - 1], (k - 1, self.act_dim)) for s in group]
            ).astype(np.float32))
            yield t, group, obs, act

    def extras(self, group: list[int], t: int, k: int) -> np.ndarray:
        """(G, k - 1, extras) float32: the extras of the ``k`` - 1 steps before step t, aligned
        with the actions :meth:`contexts` gives for the same ``t`` and ``k``."""
        cols = [[self.extra[name][s][t - k:t - 1] for name in self.extra] for s in group]
        return np.asarray(cols, np.float64).reshape(len(group), len(self.extra), k - 1
                                                    ).transpose(0, 2, 1).astype(np.float32)

    def _groups(self, slots: np.ndarray, history: int) -> Iterator[tuple[int, list[int], int]]:
        for t in sorted({len(self.obs[s]) for s in slots}):
            yield t, [int(s) for s in slots if len(self.obs[s]) == t], min(history, t)
