"""The batched highway task (episodes stepped in turn in this process) and its Gymnasium env."""

from __future__ import annotations

import gymnasium as gym
import numpy as np

from splt_bench.tasks.base import SerialVec, TaskEnv
from splt_bench.tasks.highway.env import TaskHighwayEnv
from splt_bench.tasks.spec import TaskSpec

INFRACTIONS = ("off_road", "lane_departure", "speeding")


def eval_options(spec: TaskSpec, seed: int) -> None:
    """An evaluation scenario is its seed: traffic and its random events follow from it."""
    return None


class HighwayVec(SerialVec):
    """``num_envs`` episodes, one highway-env instance each, stepped in turn."""

    INFRACTIONS = INFRACTIONS

    @staticmethod
    def spaces(spec: TaskSpec) -> tuple[gym.spaces.Box, gym.spaces.Box]:
        return (gym.spaces.Box(-np.inf, np.inf, shape=(spec.obs_dim,), dtype=np.float32),
                gym.spaces.Box(-1.0, 1.0, shape=(2,), dtype=np.float32))

    def make_sim(self, spec: TaskSpec) -> TaskHighwayEnv:
        return TaskHighwayEnv(spec)

    def privileged_state(self) -> np.ndarray:
        """(num_envs, len(PRIVILEGED)) the simulator's truth per slot, for the privileged
        autopilots of tasks with hazards (the runner hands it to no other agent)."""
        return np.stack([sim.privileged_state() for sim in self.sims[:self.num_envs]])


class HighwayLeaderboardEnv(TaskEnv):
    """Single-episode Gymnasium form (``reset(seed=s)``; no options)."""

    default_task = "highway-leaderboard-v1"
    make_vec = HighwayVec
