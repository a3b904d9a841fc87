"""A minimal one-episode-at-a-time agent, as a user would write one (and the isolation bench's).

    splt-bench score --agent splt_bench.examples:cautious_follower:gap=20
"""

from __future__ import annotations

import numpy as np


class CautiousFollower:
    """brake-or-go: brake when the gap to the leader is under ``gap`` metres, else accelerate."""

    def __init__(self, gap: float = 20.0) -> None:
        self.gap = gap

    def reset(self, task, seed: int) -> None:
        self.steps = 0

    def act(self, observation: np.ndarray) -> np.ndarray:
        ego_x, _, lead_x, _ = observation
        self.steps += 1
        return np.array([-1.0 if lead_x - ego_x < self.gap else 1.0])


def cautious_follower(gap: float = 20.0) -> CautiousFollower:
    return CautiousFollower(gap)
