"""The batched task interface shared by dataset generation and scoring.

A :class:`VecTask` runs ``num_envs`` independent episodes in lockstep. Episodes never auto-reset:
after an episode ends, its slot keeps returning its last values until the next ``reset``. Every
step reports :class:`StepEvents`, the only thing metrics read (never simulator internals).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any, Protocol

import gymnasium as gym
import numpy as np

from splt_bench.tasks.spec import TaskSpec


@dataclass
class StepEvents:
    """Per-slot events of one step; every array has shape (num_envs,)."""

    distance_m: np.ndarray          # metres the ego drove this step
    progress_m: np.ndarray          # metres of route progress this step
    speed: np.ndarray               # ego speed after the step, m/s
    collisions: np.ndarray          # vehicle collisions this step (count)
    infractions: dict[str, np.ndarray] = field(default_factory=dict)  # type -> count this step
    goal_reached: np.ndarray | None = None
    route_length_m: np.ndarray | None = None   # per-slot route length, where routes differ


@dataclass
class StepBatch:
    observation: np.ndarray         # (N, obs_dim) float32
    reward: np.ndarray              # (N,) float64
    terminated: np.ndarray          # (N,) bool
    truncated: np.ndarray           # (N,) bool
    events: StepEvents
    info: dict[str, np.ndarray]     # task-specific per-slot extras, e.g. "lead_stops"
    failures: dict[int, str] = field(default_factory=dict)   # slot -> why its simulator died


class VecTask(Protocol):
    spec: TaskSpec
    num_envs: int
    observation_space: gym.spaces.Box
    action_space: gym.spaces.Box

    def reset(self, seeds: Sequence[int],
              options: Sequence[dict[str, Any] | None] | None = None) -> np.ndarray: ...

    def step(self, actions: np.ndarray) -> StepBatch: ...

    def close(self) -> None: ...
