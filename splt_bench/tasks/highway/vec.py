"""The batched highway task (episodes stepped in turn in this process) and its Gymnasium env."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any, ClassVar

import gymnasium as gym
import numpy as np

from splt_bench.errors import OptionsError
from splt_bench.tasks.highway.env import TaskHighwayEnv
from splt_bench.tasks.highway.observation import OBS_DIM
from splt_bench.tasks.spec import TaskSpec
from splt_bench.tasks.vector import StepBatch, StepEvents

INFRACTIONS = ("off_road", "lane_departure", "speeding")


def observation_space(spec: TaskSpec) -> gym.spaces.Box:
    return gym.spaces.Box(-np.inf, np.inf, shape=(OBS_DIM,), dtype=np.float32)


def action_space(spec: TaskSpec) -> gym.spaces.Box:
    return gym.spaces.Box(-1.0, 1.0, shape=(2,), dtype=np.float32)


def eval_options(spec: TaskSpec, seed: int) -> None:
    """An evaluation scenario is its seed: traffic and its random events follow from it."""
    return None


def _check(spec: TaskSpec, options: dict[str, Any] | None) -> None:
    if options:
        raise OptionsError(f"{spec.id}: unknown reset option '{sorted(options)[0]}' "
                           "(the scenario is the seed; there are no options)")


class HighwayVec:
    """``num_envs`` episodes, one highway-env instance each, stepped in turn."""

    def __init__(self, spec: TaskSpec, num_envs: int) -> None:
        self.spec, self.num_envs = spec, num_envs
        self.observation_space, self.action_space = observation_space(spec), action_space(spec)
        self.envs: list[TaskHighwayEnv] = []
        self.done = np.ones(num_envs, bool)
        self.obs = np.zeros((num_envs, OBS_DIM), np.float32)

    def reset(self, seeds: Sequence[int],
              options: Sequence[dict[str, Any] | None] | None = None) -> np.ndarray:
        for o in options or []:
            _check(self.spec, o)
        while len(self.envs) < len(seeds):
            self.envs.append(TaskHighwayEnv(self.spec))
        for slot, seed in enumerate(seeds):
            self.obs[slot] = self.envs[slot].task_reset(int(seed))
        self.done[:] = False
        return self.obs.copy()

    def step(self, actions: np.ndarray) -> StepBatch:
        n = self.num_envs
        reward, terminated, truncated = np.zeros(n), np.zeros(n, bool), np.zeros(n, bool)
        distance, progress, speed = np.zeros(n), np.zeros(n), np.zeros(n)
        collisions, goal = np.zeros(n, np.int64), np.zeros(n, bool)
        infractions = {k: np.zeros(n, np.int64) for k in INFRACTIONS}
        for slot in np.flatnonzero(~self.done):
            r = self.envs[slot].task_step(actions[slot])
            self.obs[slot], reward[slot] = r.observation, r.reward
            terminated[slot], truncated[slot] = r.terminated, r.truncated
            distance[slot], progress[slot], speed[slot] = r.distance_m, r.progress_m, r.speed
            collisions[slot], goal[slot] = int(r.collision), r.goal
            for kind in INFRACTIONS:
                infractions[kind][slot] = int(getattr(r, kind))
            self.done[slot] = r.terminated or r.truncated
        return StepBatch(self.obs.copy(), reward, terminated, truncated,
                         StepEvents(distance, progress, speed, collisions, infractions, goal),
                         {})

    def close(self) -> None:
        for env in self.envs:
            env.close()
        self.envs = []


class HighwayLeaderboardEnv(gym.Env):
    """Single-episode Gymnasium form (``reset(seed=s)``; no options)."""

    metadata: ClassVar[dict[str, Any]] = {"render_modes": []}

    def __init__(self, spec: TaskSpec | None = None) -> None:
        from splt_bench.tasks.registry import get_spec

        self.task = spec or get_spec("highway-leaderboard-v1")
        self.env = TaskHighwayEnv(self.task)
        self.observation_space = observation_space(self.task)
        self.action_space = action_space(self.task)
        self.finished = True

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        super().reset(seed=seed)
        _check(self.task, options)
        if seed is None:
            seed = int(self.np_random.integers(2**31))
        self.finished = False
        return self.env.task_reset(seed), {"seed": seed}

    def step(self, action):
        if self.finished:
            raise RuntimeError("step() called on a finished episode; call reset() first")
        r = self.env.task_step(np.asarray(action, np.float64).reshape(2))
        self.finished = r.terminated or r.truncated
        info = {k: getattr(r, k) for k in ("distance_m", "progress_m", "speed", "collision",
                                           "off_road", "lane_departure", "speeding", "goal")}
        return r.observation, r.reward, r.terminated, r.truncated, info

    def close(self) -> None:
        self.env.close()
