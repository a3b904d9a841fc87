"""The simulator base every task builds on: one step result, the batched interface, the serial
vector form and the single-episode Gymnasium env.

* A *simulator* runs one episode: ``task_reset(seed, options) -> observation`` and
  ``task_step(action) -> StepResult``.
* A :class:`VecTask` runs ``num_envs`` independent episodes in lockstep. Episodes never
  auto-reset: after an episode ends, its slot keeps returning its last values until the next
  ``reset``. Every step reports :class:`StepEvents`, the only thing metrics read (never
  simulator internals). :class:`SerialVec` is the vector form of simulators stepped in turn in
  this process; tasks with their own (array or worker-process) vector form assemble their
  batches with :class:`StepBuilder`.
* :class:`TaskEnv` is the single-episode Gymnasium env of any task: slot 0 of its vector form.

A new task is then a simulator (or a vector form), an oracle and a spec.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any, ClassVar, Protocol

import gymnasium as gym
import numpy as np

from splt_bench.tasks.spec import TaskSpec


@dataclass
class StepResult:
    """One episode's step, as its simulator reports it."""

    observation: np.ndarray
    reward: float
    terminated: bool
    truncated: bool
    distance_m: float               # metres the ego drove this step
    progress_m: float               # metres of route progress this step
    speed: float                    # ego speed after the step, m/s
    collision: bool
    goal: bool
    infractions: dict[str, bool] = field(default_factory=dict)   # kind -> happened this step
    fault: str = ""                 # who caused this step's collision: "ego", "other" or ""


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
    fault: np.ndarray | None = None  # (N,) str: who caused the step's collision ("" unknown)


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

    def render(self, slot: int) -> np.ndarray | None: ...   # slot's RGB frame (H, W, 3) uint8

    def close(self) -> None: ...


class Simulator(Protocol):
    def task_reset(self, seed: int, options: dict[str, Any] | None) -> np.ndarray: ...

    def task_step(self, action: np.ndarray) -> StepResult: ...

    def task_render(self) -> np.ndarray: ...        # (H, W, 3) uint8

    def close(self) -> None: ...


class StepBuilder:
    """Collects the :class:`StepResult` of each stepped slot into one :class:`StepBatch`; slots
    not stepped (finished, failed) report zeros and their last observation."""

    def __init__(self, num_envs: int, infractions: Sequence[str]) -> None:
        n = num_envs
        # one block per dtype, a row per field (a step of one episode pays for 4 allocations)
        self.reward, self.distance, self.progress, self.speed = np.zeros((4, n))
        self.terminated, self.truncated, self.goal = np.zeros((3, n), bool)
        counts = np.zeros((1 + len(infractions), n), np.int64)
        self.collisions = counts[0]
        self.infractions = {k: counts[1 + i] for i, k in enumerate(infractions)}
        self.fault = np.full(n, "", dtype=object)

    def add(self, slot: int, r: StepResult, obs: np.ndarray) -> bool:
        """Record slot's step (its observation into ``obs``); True when its episode ended."""
        obs[slot], self.reward[slot] = r.observation, r.reward
        self.terminated[slot], self.truncated[slot] = r.terminated, r.truncated
        self.distance[slot], self.progress[slot] = r.distance_m, r.progress_m
        self.speed[slot], self.collisions[slot], self.goal[slot] = r.speed, int(r.collision), r.goal
        for kind, column in self.infractions.items():
            column[slot] = int(r.infractions[kind])
        self.fault[slot] = r.fault
        return r.terminated or r.truncated

    def batch(self, obs: np.ndarray, route_length_m: np.ndarray | None = None,
              info: dict[str, np.ndarray] | None = None,
              failures: dict[int, str] | None = None) -> StepBatch:
        events = StepEvents(self.distance, self.progress, self.speed, self.collisions,
                            self.infractions, self.goal, route_length_m,
                            self.fault if any(self.fault) else None)
        return StepBatch(obs.copy(), self.reward, self.terminated, self.truncated, events,
                         info or {}, failures or {})


class SerialVec:
    """``num_envs`` episodes of one simulator each, stepped in turn in this process.

    Subclasses set ``INFRACTIONS`` (the task's infraction kinds), ``make_sim(spec)`` and the
    spaces (``spaces(spec) -> (observation_space, action_space)``).
    """

    INFRACTIONS: ClassVar[tuple[str, ...]] = ()

    def __init__(self, spec: TaskSpec, num_envs: int) -> None:
        self.spec, self.num_envs = spec, num_envs
        self.observation_space, self.action_space = self.spaces(spec)
        self.sims: list[Simulator] = []
        self.done = np.ones(num_envs, bool)
        self.obs = np.zeros((num_envs, spec.obs_dim), np.float32)

    @staticmethod
    def spaces(spec: TaskSpec) -> tuple[gym.spaces.Box, gym.spaces.Box]:
        raise NotImplementedError

    def make_sim(self, spec: TaskSpec) -> Simulator:
        raise NotImplementedError

    def reset(self, seeds: Sequence[int],
              options: Sequence[dict[str, Any] | None] | None = None) -> np.ndarray:
        options = list(options) if options is not None else [None] * len(seeds)
        while len(self.sims) < len(seeds):
            self.sims.append(self.make_sim(self.spec))
        for slot, (seed, option) in enumerate(zip(seeds, options, strict=True)):
            self.obs[slot] = self.sims[slot].task_reset(int(seed), option)
        self.done[:] = False
        return self.obs.copy()

    def step(self, actions: np.ndarray) -> StepBatch:
        out = StepBuilder(self.num_envs, self.INFRACTIONS)
        for slot in np.flatnonzero(~self.done):
            self.done[slot] = out.add(slot, self.sims[slot].task_step(actions[slot]), self.obs)
        return out.batch(self.obs)

    def render(self, slot: int) -> np.ndarray | None:
        """Slot's RGB frame (the simulator's ``task_render``)."""
        return self.sims[slot].task_render() if slot < len(self.sims) else None

    def close(self) -> None:
        for sim in self.sims:
            sim.close()
        self.sims = []


class TaskEnv(gym.Env):
    """The single-episode Gymnasium form of a task: slot 0 of its vector form.

    ``task`` is a task id (what the Gymnasium registry passes: its kwargs stay JSON-safe, so
    Minari and ``EnvSpec.to_json`` can store them) or a spec; ``task_options`` sets the task's
    options (its dial). ``render_mode="rgb_array"`` makes ``render()`` return an RGB frame.
    ``reset(seed=s, options=...)`` takes the task's reset options; ``step`` returns the step's
    events and the task's per-slot extras as ``info``. A simulator failure raises RuntimeError.
    """

    metadata: ClassVar[dict[str, Any]] = {"render_modes": ["rgb_array"]}
    default_task: ClassVar[str] = ""
    make_vec: ClassVar[Callable[[TaskSpec, int], VecTask]]

    def __init__(self, task: str | TaskSpec | None = None,
                 task_options: dict[str, Any] | None = None, render_mode: str | None = None
                 ) -> None:
        from splt_bench.tasks.registry import get_spec

        if render_mode not in (None, "rgb_array"):
            raise ValueError(f"render_mode = {render_mode!r} should be None or 'rgb_array'")
        spec = get_spec(task or self.default_task) if not isinstance(task, TaskSpec) else task
        self.task = spec.with_options(task_options)
        self.render_mode = render_mode
        self.metadata = {**self.metadata, "render_fps": round(1.0 / self.task.dt)}
        self.vec = type(self).make_vec(self.task, 1)
        self.observation_space = self.vec.observation_space
        self.action_space = self.vec.action_space
        self.finished = True

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        super().reset(seed=seed)
        if seed is None:
            seed = int(self.np_random.integers(2**31))
        obs = self.vec.reset([seed], [options])
        self.finished = False
        describe = getattr(self.vec, "describe", None)
        return obs[0], {"seed": seed, **(describe(0) if describe else {})}

    def step(self, action):
        if self.finished:
            raise RuntimeError("step() called on a finished episode; call reset() first")
        batch = self.vec.step(np.asarray(action, np.float64).reshape(1, self.task.action_dim))
        if batch.failures:
            self.finished = True
            raise RuntimeError(batch.failures[0])
        ev = batch.events
        self.finished = bool(batch.terminated[0] or batch.truncated[0])
        info = {"distance_m": float(ev.distance_m[0]), "progress_m": float(ev.progress_m[0]),
                "speed": float(ev.speed[0]), "collision": bool(ev.collisions[0]),
                **{kind: bool(count[0]) for kind, count in ev.infractions.items()},
                **{k: v[0].item() if isinstance(v, np.ndarray) else v
                   for k, v in batch.info.items()}}
        if ev.goal_reached is not None:
            info["goal"] = bool(ev.goal_reached[0])
        return (batch.observation[0], float(batch.reward[0]), bool(batch.terminated[0]),
                bool(batch.truncated[0]), info)

    def render(self) -> np.ndarray | None:
        if self.render_mode is None:
            return None
        return self.vec.render(0)

    def close(self) -> None:
        self.vec.close()
