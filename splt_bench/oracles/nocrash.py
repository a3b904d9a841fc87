"""TTC-based autopilots for the NoCrash task (the paper's data autopilots, in SUMO).

Speed: track a desired speed, slow down in turns (lateral acceleration limit), keep a time
headway to the leader (``v <= (gap - s0) / T``), brake to a stop when the time to collision
drops under a threshold, and stop for a red or yellow light when it can stop comfortably.
Steering: pure pursuit on the observed heading error to the look-ahead point. Each episode
draws an aggressiveness ``g`` in [0, 1] that moves every parameter linearly from the cautious
preset (g = 0) to the aggressive one (g = 1).

Two families, chosen by the spec's ``autopilot`` parameter:

- v1 (no ``autopilot`` key): decides whether it can stop with a 2 m margin before the line, so
  an ego creeping up to a red light finds itself "unable to stop" a couple of metres short and
  drives through (all 36 failures of the v1 data). Kept unchanged: its data is published.
- ``autopilot = "stop-line"`` (v2): brakes for every red or yellow light it can still stop before
  at its braking limit, measured to the stop line itself, so a car that stopped stays stopped;
  its aggressiveness spread comes from the time-to-collision controller (the paper's
  autopilots: "always immediately brake if they are too close to a red light").
"""

from __future__ import annotations

import numpy as np

from splt_bench.core.agents import BatchAction
from splt_bench.oracles.presets import Families, PresetAutopilot
from splt_bench.tasks.spec import TaskSpec

#                    cautious, aggressive
PRESETS = {"desired_speed": (7.0, 11.11),   # m/s
           "headway_s": (2.0, 0.8),
           "min_gap_m": (4.0, 1.5),
           "ttc_brake_s": (4.0, 1.5),
           "stop_decel": (2.0, 3.0),        # m/s^2 it is willing to use to stop for a light
           "lateral_accel": (1.5, 4.0)}     # m/s^2 in turns
LIGHT_MARGIN_M = 2.0
STOP_SPEED = 0.5                            # m/s: below this target the autopilot brakes fully
MAX_DECEL = 4.5                             # the ego vType's braking limit in SUMO


class AutopilotPolicy(PresetAutopilot):
    PRESETS = PRESETS

    def setup(self, spec: TaskSpec) -> None:
        p = spec.params
        self.max_speed, self.max_steer = p["max_speed"], p["max_steer"]
        self.wheelbase, self.lookahead = p["wheelbase_m"], p["lookahead_m"]
        self.range = p["sensing_range_m"]
        self.col = [spec.feature(name) for name in ("heading_error", "speed", "leader_gap",
                                                     "leader_speed", "red_light_distance")]

    def act_batch(self, observations: np.ndarray, live: np.ndarray) -> BatchAction:
        o = observations.astype(np.float64)
        heading, speed, gap, lead_speed, light = (o[:, k] for k in self.col)
        p = self.params
        target = p["desired_speed"].copy()
        has_leader = gap < self.range
        follow = np.maximum(0.0, (gap - p["min_gap_m"]) / p["headway_s"])
        target = np.where(has_leader, np.minimum(target, follow), target)
        closing = speed - lead_speed
        ttc = np.where(closing > 1e-3, gap / np.maximum(closing, 1e-3), np.inf)
        target = np.where(has_leader & (ttc < p["ttc_brake_s"]), 0.0, target)
        target = self.light_rule(target, speed, light)
        curvature = 2 * np.sin(np.abs(heading)) / self.lookahead          # pure pursuit
        target = np.minimum(target, np.sqrt(p["lateral_accel"] / np.maximum(curvature, 1e-6)))
        steer = np.arctan(self.wheelbase * curvature) * np.sign(heading)
        action = np.stack([2 * target / self.max_speed - 1, steer / self.max_steer], axis=1)
        if self.noise > 0:
            action += self.action_noise(2)
            action[target < STOP_SPEED, 0] = -1.0      # a stop is a stop, noise or not
        return BatchAction(np.clip(action, -1.0, 1.0).astype(np.float32))

    def light_rule(self, target: np.ndarray, speed: np.ndarray, light: np.ndarray) -> np.ndarray:
        """v1: stop for a red or yellow light if it can stop 2 m (less 0.5) before the line."""
        room = light - LIGHT_MARGIN_M
        can_stop = speed ** 2 / (2 * MAX_DECEL) <= np.maximum(room, 0.0) + 0.5
        stop_speed = np.sqrt(2 * self.params["stop_decel"] * np.maximum(room, 0.0))
        return np.where((light < self.range) & can_stop, np.minimum(target, stop_speed), target)


#                    cautious, aggressive (v2: the spread is in the TTC controller)
STOP_LINE_PRESETS = {"desired_speed": (7.0, 11.11),
                     "headway_s": (2.0, 0.6),
                     "min_gap_m": (4.0, 0.75),
                     "ttc_brake_s": (4.0, 1.0),
                     "stop_decel": (2.0, 3.0),
                     "lateral_accel": (1.5, 4.0)}


class StopLineAutopilot(AutopilotPolicy):
    """v2: brakes for every red or yellow light it can stop before (see the module notes)."""

    PRESETS = STOP_LINE_PRESETS

    def light_rule(self, target: np.ndarray, speed: np.ndarray, light: np.ndarray) -> np.ndarray:
        stoppable = speed ** 2 / (2 * MAX_DECEL) <= light       # at the braking limit, to the line
        stop_speed = np.sqrt(2 * self.params["stop_decel"] *
                             np.maximum(light - LIGHT_MARGIN_M, 0.0))
        return np.where((light < self.range) & stoppable, np.minimum(target, stop_speed), target)


FAMILIES = Families({None: AutopilotPolicy, "stop-line": StopLineAutopilot})
family, autopilot, dataset_policy = FAMILIES.family, FAMILIES.autopilot, FAMILIES.dataset_policy

# The controller the DT(e) target refers to (the best preset of the data, see the task card).
EXPERT = {"aggressiveness": 0.5}
