"""brake-or-go: the toy follower of the SPLT paper, section 5.1, with the reference dynamics.

The step follows avillaflor/SPLT-transformer ``src/envs/toy_car/toy_car.py`` (d4c4fe67) exactly,
including its order of updates (position before speed, reward from the new speed, the leader's
``|70 - x| <= stop_dist`` bang-bang braking rule), because that order produced the paper's numbers.
Kept apart from the reference: seeding through Gymnasium's ``reset(seed=...)``, correct spaces,
terminated/truncated kept separate, and a stable ``info`` every step.

:class:`BrakeOrGoVec` steps many episodes as arrays; :class:`BrakeOrGoEnv` is the single
Gymnasium env (:class:`~splt_bench.tasks.base.TaskEnv`): the same arrays with one slot.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import gymnasium as gym
import numpy as np

from splt_bench.core.errors import OptionsError
from splt_bench.core.seeding import reference_uniforms, simulator_stream
from splt_bench.tasks.base import StepBatch, StepEvents, TaskEnv
from splt_bench.tasks.spec import TaskSpec

OPTION_KEYS = ("ego_speed", "lead_position", "lead_speed", "lead_stops")


def observation_space(spec: TaskSpec) -> gym.spaces.Box:
    v = spec.params["max_speed"]
    return gym.spaces.Box(low=np.zeros(4, np.float32),
                          high=np.array([np.inf, v, np.inf, v], np.float32), dtype=np.float32)


def action_space(spec: TaskSpec) -> gym.spaces.Box:
    return gym.spaces.Box(-1.0, 1.0, shape=(1,), dtype=np.float32)


def braking_probability(spec: TaskSpec) -> float:
    """The task's dial where it declares one, else its spec's ``stop_probability``."""
    return spec.dial_value if spec.dial is not None else spec.params["stop_probability"]


def brakes(seed: int, p: float) -> bool:
    """Whether the leader of evaluation seed ``seed`` brakes, for braking probability ``p``: a
    low-discrepancy rule, so every run of consecutive seeds holds the share (at p = 0.5 exactly
    the even seeds, the reference protocol; at 0 none, at 1 all)."""
    return math.floor((seed + 1) * p + 1 - p) - math.floor(seed * p + 1 - p) == 1


def eval_options(spec: TaskSpec, seed: int) -> dict[str, Any]:
    """The scenario of evaluation seed ``seed``: reference test episode ``seed``.

    The reference seeds numpy's legacy generator with the test index, draws the leader's speed and
    position from it, and makes the leader stop in even-numbered test episodes, so stop and go
    alternate and 100 consecutive seeds hold 50 of each; with the dial set to another braking
    probability, :func:`brakes` keeps that share in every run of seeds.
    """
    p = spec.params
    u1, u2 = reference_uniforms(seed, 2)
    return {
        "ego_speed": p["ego_speed"],
        "lead_speed": p["lead_speed_low"] + (p["lead_speed_high"] - p["lead_speed_low"]) * u1,
        "lead_position": p["lead_position_low"]
        + (p["lead_position_high"] - p["lead_position_low"]) * u2,
        "lead_stops": brakes(seed, braking_probability(spec)),
    }


def _check_options(spec: TaskSpec, options: dict[str, Any]) -> None:
    vmax, crash = spec.params["max_speed"], spec.params["crash_distance"]
    for key, value in options.items():
        if key not in OPTION_KEYS:
            raise OptionsError(f"{spec.id}: unknown reset option '{key}' "
                               f"(known: {', '.join(OPTION_KEYS)})")
        if key == "lead_stops":
            if not isinstance(value, bool | np.bool_):
                raise OptionsError(f"{spec.id}: reset option 'lead_stops' = {value!r} "
                                   "should be true or false")
            continue
        if isinstance(value, bool) or not np.isscalar(value) or not np.isfinite(value):
            raise OptionsError(f"{spec.id}: reset option '{key}' = {value!r} should be a number")
        low, high = (crash, np.inf) if key == "lead_position" else (0.0, vmax)
        if not (low < value < high if key == "lead_position" else low <= value <= high):
            bounds = f"> {crash}" if key == "lead_position" else f"in [0, {vmax}]"
            raise OptionsError(f"{spec.id}: reset option '{key}' = {value!r} should be {bounds}")


class BrakeOrGoVec:
    """``num_envs`` brake-or-go episodes stepped together as float64 arrays."""

    def __init__(self, spec: TaskSpec, num_envs: int) -> None:
        self.spec, self.num_envs = spec, num_envs
        self.observation_space, self.action_space = observation_space(spec), action_space(spec)
        p = spec.params
        self.dt, self.vmax, self.sign_x = spec.dt, p["max_speed"], p["sign_x"]
        self.crash_distance, self.crash_penalty = p["crash_distance"], p["crash_penalty"]
        n = num_envs
        self.ego_x, self.ego_v = np.zeros(n), np.zeros(n)
        self.lead_x, self.lead_v = np.zeros(n), np.zeros(n)
        self.lead_stops, self.stopping = np.zeros(n, bool), np.zeros(n, bool)
        self.steps = np.zeros(n, np.int64)
        self.done = np.ones(n, bool)

    def reset(self, seeds: Sequence[int],
              options: Sequence[dict[str, Any] | None] | None = None) -> np.ndarray:
        if len(seeds) != self.num_envs:
            raise ValueError(f"expected {self.num_envs} seeds, got {len(seeds)}")
        rngs = [simulator_stream(s) for s in seeds]
        p = self.spec.params
        # Always three draws per episode, so that an option never shifts the others' draws.
        u = np.array([rng.random(3) for rng in rngs]).reshape(-1, 3)
        self.ego_x[:], self.ego_v[:] = 0.0, p["ego_speed"]
        self.lead_v[:] = (p["lead_speed_low"]
                          + (p["lead_speed_high"] - p["lead_speed_low"]) * u[:, 0])
        self.lead_x[:] = (p["lead_position_low"]
                          + (p["lead_position_high"] - p["lead_position_low"]) * u[:, 1])
        self.lead_stops[:] = u[:, 2] < braking_probability(self.spec)
        for i, opts in enumerate(options or []):
            if not opts:
                continue
            _check_options(self.spec, opts)
            self.ego_v[i] = float(opts.get("ego_speed", self.ego_v[i]))
            self.lead_v[i] = float(opts.get("lead_speed", self.lead_v[i]))
            self.lead_x[i] = float(opts.get("lead_position", self.lead_x[i]))
            self.lead_stops[i] = bool(opts.get("lead_stops", self.lead_stops[i]))
        self.stopping[:] = self.lead_stops
        self.steps[:] = 0
        self.done[:] = False
        return self._observation()

    def _observation(self) -> np.ndarray:
        return np.stack([self.ego_x, self.ego_v, self.lead_x, self.lead_v], 1).astype(np.float32)

    def step(self, actions: np.ndarray) -> StepBatch:
        live = ~self.done
        a = np.clip(np.asarray(actions, np.float64).reshape(self.num_envs), -1.0, 1.0)
        dt = self.dt
        # 1. ego: position with the old speed, then speed
        distance = np.where(live, dt * self.ego_v, 0.0)
        ego_x = self.ego_x + distance
        ego_v = np.clip(self.ego_v + dt * a, 0.0, self.vmax)
        # 2. leader: brake iff stopping and within stopping distance of the sign (old position)
        v = self.lead_v
        stop_dist = dt * v + 0.5 * v * (v - dt)
        brake = self.stopping & (np.abs(self.sign_x - self.lead_x) <= stop_dist)
        lead_a = np.where(brake, -1.0, 1.0)
        lead_x = self.lead_x + dt * v
        lead_v = np.clip(v + dt * lead_a, 0.0, self.vmax)
        stopping = self.stopping & (lead_v != 0.0)
        # 3. crash on the new positions; reward from the new ego speed
        crashed = (lead_x - ego_x) <= self.crash_distance
        reward = dt * ego_v - np.where(crashed, self.crash_penalty, 0.0)
        steps = self.steps + 1
        terminated = crashed
        truncated = ~crashed & (steps >= self.spec.max_steps)

        # finished slots keep their final state
        for name, new in (("ego_x", ego_x), ("ego_v", ego_v), ("lead_x", lead_x),
                          ("lead_v", lead_v), ("stopping", stopping), ("steps", steps)):
            setattr(self, name, np.where(live, new, getattr(self, name)))
        reward = np.where(live, reward, 0.0)
        terminated &= live
        truncated &= live
        crashed &= live
        self.done |= terminated | truncated
        events = StepEvents(distance_m=distance, progress_m=distance, speed=self.ego_v.copy(),
                            collisions=crashed.astype(np.int64))
        info = {"crashed": crashed, "lead_stops": self.lead_stops.copy(),
                "gap": self.lead_x - self.ego_x}
        return StepBatch(self._observation(), reward, terminated, truncated, events, info)

    def render(self, slot: int) -> np.ndarray:
        """Slot's top-down frame: the ego (orange), the leader and the stop sign."""
        from splt_bench.tasks.render import Car, topdown

        ego_x = float(self.ego_x[slot])
        road = [np.array([[-1e3, 0.0], [1e4, 0.0]])]
        return topdown([Car(ego_x, 0.0, 0.0, ego=True), Car(float(self.lead_x[slot]), 0.0, 0.0)],
                       road, centre=(ego_x + 25.0, 0.0), half_width_m=40.0,
                       marks=[(self.sign_x, 3.0, "stop")],
                       title=f"step {int(self.steps[slot])}  ego {self.ego_v[slot]:.1f} m/s  "
                             f"gap {self.lead_x[slot] - ego_x:.1f} m")

    def describe(self, slot: int) -> dict[str, Any]:
        """Slot's scenario, for the single env's reset info."""
        return {"lead_stops": bool(self.lead_stops[slot]), "speed": float(self.ego_v[slot]),
                "gap": float(self.lead_x[slot] - self.ego_x[slot])}

    def close(self) -> None:
        pass


class BrakeOrGoEnv(TaskEnv):
    """Single-episode Gymnasium form of :class:`BrakeOrGoVec` (one slot of the same arrays).

    ``reset(seed=s, options={...})`` takes any subset of ``ego_speed``, ``lead_position``,
    ``lead_speed`` and ``lead_stops``; the rest is drawn from the seed, so a scenario replays.
    """

    default_task = "brake-or-go-v1"
    make_vec = BrakeOrGoVec
