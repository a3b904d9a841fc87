"""The uniform-random controller of any task: the built-in ``random`` agent, and the random
reference return of control tasks (as D4RL's random policy, measured by
:mod:`splt_bench.data.reference`)."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from splt_bench.core.agents import BatchAction
from splt_bench.core.seeding import Stream, stream
from splt_bench.tasks.spec import TaskSpec


class RandomAgent:
    """Uniform actions in the action space; episode ``seed`` seeds its generator."""

    batched = True

    def __init__(self, spec: TaskSpec) -> None:
        from splt_bench.tasks.registry import action_space

        space = action_space(spec.id)
        self.low, self.high = space.low.astype(np.float64), space.high.astype(np.float64)
        self.rngs: list[np.random.Generator] = []

    def reset_batch(self, task: TaskSpec, seeds: Sequence[int]) -> None:
        self.rngs = [stream(s, Stream.RANDOM_AGENT) for s in seeds]

    def act_batch(self, observations: np.ndarray, live: np.ndarray) -> BatchAction:
        return BatchAction(np.stack([rng.uniform(self.low, self.high) for rng in self.rngs]))
