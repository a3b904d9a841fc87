"""MuJoCo control tasks: thin specs over Gymnasium's own MuJoCo v5 environments.

No physics of ours: each episode is ``gymnasium.make(spec.params["gym_env"])`` with the spec's
``env_kwargs`` (none: Gymnasium's defaults), reset with the episode's seed. The task is
deterministic given that seed (the only randomness is the reset noise that seed draws), so it
declares no stochasticity dial. A control task has no route, goal or infractions: the harness
judges it by its return and normalised score (:mod:`splt_bench.harness.metrics`).

Events per step: ``distance_m`` is the absolute forward displacement of the torso
(``x_position`` in the env's info) and ``speed`` its forward velocity; there is no route
(``progress_m`` is 0), and no collisions or infractions.
"""

from __future__ import annotations

import logging
from typing import Any

import gymnasium as gym
import mujoco
import numpy as np

from splt_bench.tasks.base import SerialVec, StepResult, TaskEnv
from splt_bench.tasks.spec import TaskSpec

log = logging.getLogger(__name__)


def quiet_mujoco() -> None:
    """Send MuJoCo's warnings to Python logging. Its default handler also appends them to
    ``MUJOCO_LOG.TXT`` in the working directory (the v5 models raise a deprecation warning on
    every load), which would write outside the run's folder."""
    mujoco.set_mju_user_warning(lambda text: log.debug("MuJoCo: %s", text))


quiet_mujoco()


def eval_options(spec: TaskSpec, seed: int) -> None:
    """An evaluation episode is its seed (Gymnasium's reset noise)."""
    return None


def make_gym(spec: TaskSpec, **extra: Any) -> gym.Env:
    """The spec's Gymnasium MuJoCo env, with its time limit (``max_steps``)."""
    kwargs = dict(spec.params.get("env_kwargs", {}))
    return gym.make(spec.params["gym_env"], max_episode_steps=spec.max_steps, **kwargs, **extra)


class MujocoSim:
    """One episode of the spec's Gymnasium env, as a :class:`~splt_bench.tasks.base.Simulator`."""

    def __init__(self, spec: TaskSpec) -> None:
        self.env = make_gym(spec, render_mode="rgb_array")
        self.x = 0.0

    def task_reset(self, seed: int, options: dict[str, Any] | None) -> np.ndarray:
        obs, _ = self.env.reset(seed=seed)
        self.x = float(self.env.unwrapped.data.qpos[0])
        return np.asarray(obs, np.float32)

    def task_step(self, action: np.ndarray) -> StepResult:
        obs, reward, terminated, truncated, info = self.env.step(np.asarray(action, np.float64))
        x = float(info.get("x_position", self.x))
        dx, self.x = x - self.x, x
        return StepResult(observation=np.asarray(obs, np.float32), reward=float(reward),
                          terminated=bool(terminated), truncated=bool(truncated),
                          distance_m=abs(dx), progress_m=0.0,
                          speed=float(info.get("x_velocity", 0.0)), collision=False, goal=False)

    def task_render(self) -> np.ndarray:
        return self.env.render()

    def close(self) -> None:
        self.env.close()


class MujocoVec(SerialVec):
    """``num_envs`` episodes, one Gymnasium MuJoCo env each, stepped in turn."""

    @staticmethod
    def spaces(spec: TaskSpec) -> tuple[gym.spaces.Box, gym.spaces.Box]:
        env = make_gym(spec)
        try:
            act = env.action_space
            return (gym.spaces.Box(-np.inf, np.inf, shape=(spec.obs_dim,), dtype=np.float32),
                    gym.spaces.Box(act.low.astype(np.float32), act.high.astype(np.float32),
                                   dtype=np.float32))
        finally:
            env.close()

    def make_sim(self, spec: TaskSpec) -> MujocoSim:
        return MujocoSim(spec)


class MujocoTaskEnv(TaskEnv):
    """Single-episode Gymnasium form (``reset(seed=s)``; no options)."""

    default_task = "halfcheetah-v1"
    make_vec = MujocoVec
