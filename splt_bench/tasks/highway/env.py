"""One highway-leaderboard episode: highway-env's ``HighwayEnv`` with the task's config.

The ego is highway-env's continuous-action vehicle (a kinematic bicycle without lane keeping):
the action is ``[acceleration, steering]`` in [-1, 1]^2, scaled to ``acceleration_range`` (m/s^2)
and ``steering_range`` (rad) and held for one simulation frame (simulation frequency = policy
frequency, so every frame's events are seen). Background cars are
:class:`~splt_bench.tasks.highway.traffic.StochasticIDMVehicle`.

``fast=True`` (the task) uses :class:`~splt_bench.tasks.highway.fast_road.FastRoad` and the
8-sector observation; ``fast=False`` is stock highway-env (its ``Road`` and its ``Kinematics``
observation) on the same scenario, for the speed benchmark. Both give the same traffic.

Events per step: a collision (the ego's ``crashed`` flag turning on), leaving the road
(``off_road``, ends the episode), a lane departure (straddling a lane marking, the car's body
more than ``straddle_offset_m`` off its lane centre, for longer than ``straddle_s``; counted once
per stretch) and speeding (forward speed above ``speeding_factor`` x the limit; once per
stretch). Progress is the ego's advance along the road; the goal is the spec's ``route_length_m``.
"""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np
from highway_env.envs.highway_env import HighwayEnv
from highway_env.road.lane import AbstractLane
from highway_env.road.road import Road, RoadNetwork

from splt_bench.core.errors import OptionsError
from splt_bench.tasks.base import StepResult
from splt_bench.tasks.highway.fast_road import FastRoad
from splt_bench.tasks.highway.observation import (
    OBS_DIM,
    collision_fault,
    ego_frame,
    privileged_state,
    sector_observation,
)
from splt_bench.tasks.highway.traffic import Hazards
from splt_bench.tasks.spec import TaskSpec

TRAFFIC = "splt_bench.tasks.highway.traffic.StochasticIDMVehicle"
HAZARD_TRAFFIC = "splt_bench.tasks.highway.traffic.HazardIDMVehicle"   # tasks with hazards
LANE_WIDTH_M = float(AbstractLane.DEFAULT_WIDTH)   # the lanes of straight_road_network


class SectorObservation:
    """highway-env observation type for :func:`sector_observation`."""

    def __init__(self, env: TaskHighwayEnv) -> None:
        self.env = env

    def space(self) -> gym.spaces.Box:
        return gym.spaces.Box(-np.inf, np.inf, shape=(OBS_DIM,), dtype=np.float32)

    def observe(self) -> np.ndarray:
        env = self.env
        return sector_observation(env.road, env.vehicle, env.p["sensing_range_m"])


class TaskHighwayEnv(HighwayEnv):
    """highway-env with the task's scenario; :meth:`task_step` adds the task's events."""

    def __init__(self, spec: TaskSpec, fast: bool = True) -> None:
        p = spec.params
        self.task, self.fast, self.p = spec, fast, p
        self.has_hazards = "brake_rate" in p           # the v2 tasks' hazards and faults
        config = {
            "observation": {"type": "Kinematics"},
            "action": {"type": "ContinuousAction",
                       "acceleration_range": [-p["max_accel"], p["max_accel"]],
                       "steering_range": [-p["max_steer"], p["max_steer"]]},
            "lanes_count": p["lanes"], "vehicles_count": p["vehicles"],
            "duration": spec.max_steps * spec.dt,
            "simulation_frequency": p.get("simulation_hz", round(1 / spec.dt)),
            "policy_frequency": round(1 / spec.dt),
            "other_vehicles_type": HAZARD_TRAFFIC if self.has_hazards else TRAFFIC,
            "ego_spacing": p["ego_spacing"],
            "vehicles_density": p["density"], "offroad_terminal": True,
        }
        super().__init__(config=config, render_mode=None)

    def define_spaces(self) -> None:
        super().define_spaces()
        if self.fast:
            self.observation_type = SectorObservation(self)
            self.observation_space = self.observation_type.space()

    def _create_road(self) -> None:
        network = RoadNetwork.straight_road_network(self.config["lanes_count"],
                                                    speed_limit=self.p["speed_limit"])
        road_class = FastRoad if self.fast else Road
        self.road = road_class(network=network, np_random=self.np_random,
                               record_history=False)
        self.road.frequency = self.config["simulation_frequency"]
        dial = self.task.dial                  # scales the traffic's random event rates
        self.road.event_scale = self.task.dial_value / dial.default if dial else 1.0
        self.road.hazards = Hazards(self.p, self.road.event_scale) if self.has_hazards \
            else None

    def _create_vehicles(self) -> None:
        super()._create_vehicles()
        if not self.p.get("background_collisions", True):   # only the ego's collisions exist
            for vehicle in self.road.vehicles:
                if vehicle is not self.vehicle:
                    vehicle.check_collisions = False

    def _info(self, obs, action=None) -> dict:
        return {}                       # the task's events come from task_step

    def task_reset(self, seed: int, options: dict[str, Any] | None = None) -> np.ndarray:
        """Start the episode of ``seed`` (the scenario is the seed: there are no options)."""
        if options:
            raise OptionsError(f"{self.task.id}: unknown reset option '{sorted(options)[0]}' "
                               "(the scenario is the seed; there are no options)")
        obs, _ = self.reset(seed=seed)
        self.road.ego = self.vehicle                   # what the hazards aim at
        self.x0 = self.x = float(self.vehicle.position[0])
        self.was_crashed, self.straddle_t, self.speeding_now = False, 0.0, False
        return obs

    def task_render(self) -> np.ndarray:
        """highway-env's own (offscreen) frame of the current state."""
        self.render_mode = "rgb_array"
        frame = self.render()
        self.enable_auto_render = False      # no extra frames inside the next step
        return frame

    def task_step(self, action: np.ndarray) -> StepResult:
        p, ego, dt = self.p, self.vehicle, self.task.dt
        self.time += dt
        before = ego.position.copy()
        if self.has_hazards:               # the geometry a collision's fault is judged on
            states = {id(v): (v.position.copy(), v.velocity) for v in self.road.vehicles}
        self._simulate(np.asarray(action, np.float64))
        obs = self.observation_type.observe()
        x = float(ego.position[0])
        progress, self.x = max(0.0, x - self.x), x
        distance = float(np.linalg.norm(ego.position - before))
        _, _, lateral, _, forward = ego_frame(self.road, ego)
        collision = ego.crashed and not self.was_crashed
        fault = collision_fault(self.road, ego, states) if collision and self.has_hazards else ""
        self.was_crashed = ego.crashed
        off_road = not ego.on_road
        straddling = abs(lateral) > p["straddle_offset_m"]
        self.straddle_t = self.straddle_t + dt if straddling else 0.0
        lane_departure = straddling and self.straddle_t - dt < p["straddle_s"] <= self.straddle_t
        fast_now = forward > p["speeding_factor"] * p["speed_limit"]
        speeding = fast_now and not self.speeding_now
        self.speeding_now = fast_now
        goal = self.x - self.x0 >= self.task.route_length_m
        paid = forward if p.get("pay_above_limit", True) else min(forward, p["speed_limit"])
        reward = (paid / p["speed_limit"]
                  - p["event_penalty"] * (collision or off_road))
        terminated = bool(ego.crashed or off_road or goal)
        truncated = bool(not terminated and self.time >= self.config["duration"] - 1e-9)
        return StepResult(obs, float(reward), terminated, truncated, distance, progress,
                          float(ego.speed), collision,
                          bool(goal and not ego.crashed and not off_road),
                          {"off_road": off_road, "lane_departure": lane_departure,
                           "speeding": speeding}, fault)

    def privileged_state(self) -> np.ndarray:
        """The simulator's truth for a privileged autopilot (:data:`PRIVILEGED`)."""
        return privileged_state(self.road, self.vehicle, self.p["sensing_range_m"])
