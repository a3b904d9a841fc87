"""IDM + MOBIL autopilots for the highway task, driving from the 8-sector observation.

Longitudinal: IDM on the front sector (or the speed limit on an empty lane). Lateral: a lane
change (MOBIL-like) when the left or right lane's front car allows an IDM acceleration higher
by ``min_gain``, nobody is alongside there, and the new follower would not have to brake harder
than ``max_braking_imposed``; then lane keeping towards the target lane's centre (a PD on the
lateral offset and heading error through the bicycle model). After a change, the next one waits
``lane_change_delay``. The aggressiveness ``g`` in [0, 1] moves every parameter linearly from the
cautious preset to the aggressive one (the reference's table: headway 2.0 -> 0.4 s, ...).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from splt_bench.core.agents import BatchAction
from splt_bench.oracles.presets import PresetAutopilot
from splt_bench.tasks.highway.env import LANE_WIDTH_M
from splt_bench.tasks.highway.observation import EGO_FEATURES, SECTORS
from splt_bench.tasks.spec import TaskSpec

#                          cautious, aggressive
PRESETS = {"headway_s": (2.0, 0.4),
           "min_gap_m": (6.0, 1.5),              # bumper gap at standstill
           "comfort_accel": (2.0, 4.0),
           "comfort_decel": (3.0, 5.0),
           "min_gain": (0.6, 0.05),              # m/s^2 of IDM acceleration a change must win
           "max_braking_imposed": (1.0, 5.0),
           "lane_change_delay_s": (1.5, 0.5),
           "desired_speed": (24.0, 33.0)}
DELTA, WHEELBASE = 4.0, 5.0
K_LATERAL, K_HEADING = 0.08, 0.9      # lane keeping: rad per m of offset, rad per rad
MAX_HEADING = 0.12                    # rad relative to the lane while changing lanes


def idm(speed, gap, lead_speed, present, p) -> np.ndarray:
    s_star = p["min_gap_m"] + np.maximum(0.0, speed * p["headway_s"] + speed * (
        speed - lead_speed) / (2 * np.sqrt(p["comfort_accel"] * p["comfort_decel"])))
    free = 1 - (speed / p["desired_speed"]) ** DELTA
    interaction = np.where(present, (s_star / np.maximum(gap, 0.1)) ** 2, 0.0)
    return p["comfort_accel"] * (free - interaction)


class AutopilotPolicy(PresetAutopilot):
    PRESETS = PRESETS

    def setup(self, spec: TaskSpec) -> None:
        p = spec.params
        self.max_accel, self.max_steer = p["max_accel"], p["max_steer"]
        self.limit, self.dt = p["speed_limit"], spec.dt
        names = [*EGO_FEATURES, *(f"{s}.{f}" for s in SECTORS for f in ("present", "gap", "speed"))]
        self.col = {name: spec.feature(name) for name in names}   # observation index by name

    def reset_batch(self, task: TaskSpec, seeds: Sequence[int]) -> None:
        super().reset_batch(task, seeds)
        self.p = self.params
        self.target_lane: np.ndarray | None = None
        self.cooldown = np.zeros(len(seeds))

    def _sector(self, o: np.ndarray, name: str):
        c = self.col
        return o[:, c[f"{name}.present"]] > 0.5, o[:, c[f"{name}.gap"]], o[:, c[f"{name}.speed"]]

    def act_batch(self, observations: np.ndarray, live: np.ndarray) -> BatchAction:
        o, p = observations.astype(np.float64), self.p
        c = self.col
        speed, forward = o[:, c["speed"]], o[:, c["forward_speed"]]
        offset, heading = o[:, c["lateral_offset"]], o[:, c["heading_error"]]
        lane, lanes = o[:, c["lane_id"]], o[:, c["lanes"]]
        if self.target_lane is None:
            self.target_lane = lane.copy()
        present, gap, lead = self._sector(o, "F")
        acc_here = idm(forward, gap, lead, present, p)
        self.cooldown = np.maximum(0.0, self.cooldown - self.dt)
        settled = (self.target_lane == lane) & (np.abs(offset) < 0.5) & (self.cooldown == 0)
        best_gain = np.zeros(len(o))
        for side, step in (("L", -1), ("R", 1)):
            front_p, front_gap, front_v = self._sector(o, "F" + side)
            back_p, back_gap, back_v = self._sector(o, "B" + side)
            along = o[:, c[f"{side}.present"]] > 0.5
            exists = (lane + step >= 0) & (lane + step <= lanes - 1)
            gain = idm(forward, front_gap, front_v, front_p, p) - acc_here
            # the new follower's IDM deceleration behind us (with the cautious preset's s0)
            follower = idm(back_v, back_gap, forward, np.ones(len(o), bool), p)
            safe = ~along & (~back_p | (follower > -p["max_braking_imposed"]))
            go = settled & exists & safe & (gain > p["min_gain"]) & (gain > best_gain)
            self.target_lane = np.where(go, lane + step, self.target_lane)
            self.cooldown = np.where(go, p["lane_change_delay_s"], self.cooldown)
            best_gain = np.where(go, gain, best_gain)
        accel = np.clip(acc_here, -self.max_accel, self.max_accel)
        target_offset = (self.target_lane - lane) * LANE_WIDTH_M
        error = target_offset - offset
        heading_ref = np.clip(K_LATERAL * error, -MAX_HEADING, MAX_HEADING)
        yaw_rate = K_HEADING * (heading_ref - heading) / self.dt * 0.2
        steer = np.arctan(WHEELBASE * yaw_rate / np.maximum(speed, 1.0))
        action = np.stack([accel / self.max_accel, steer / self.max_steer], axis=1)
        if self.noise > 0:
            action += self.action_noise(2)
        return BatchAction(np.clip(action, -1.0, 1.0).astype(np.float32))


class RulePolicy(AutopilotPolicy):
    """The ``rule`` baseline: a lane keeper that never changes lanes and follows the car ahead
    by IDM at ``speed`` m/s with a ``headway_s`` time gap (the cautious preset otherwise). A
    benchmark's oracle should beat it; on highway-leaderboard-v1 it does not (see the v2 issue)."""

    def __init__(self, spec: TaskSpec, speed: float = 24.0, headway_s: float = 2.0) -> None:
        if not (np.isfinite(speed) and 0 < speed <= 60 and np.isfinite(headway_s)
                and 0 < headway_s <= 10):
            raise ValueError(f"speed = {speed!r} should be in (0, 60] m/s and headway_s = "
                             f"{headway_s!r} in (0, 10] s")
        super().__init__(spec, aggressiveness=0.0)
        self.rule = {"desired_speed": float(speed), "headway_s": float(headway_s),
                     "min_gain": np.inf}                 # no lane change is ever worth it

    def reset_batch(self, task: TaskSpec, seeds: Sequence[int]) -> None:
        super().reset_batch(task, seeds)
        self.p = {**self.p, **{k: np.full(len(seeds), v) for k, v in self.rule.items()}}


# the built-in ``autopilot[:aggressiveness=..][:noise=..]`` agent (default 0.5); the data recipe
autopilot = AutopilotPolicy
rule = RulePolicy          # the built-in ``rule[:speed=..][:headway_s=..]`` baseline
dataset_policy = AutopilotPolicy.dataset_policy
# The controller the DT(e) target refers to (the best preset of the data, see the task card).
EXPERT = {"aggressiveness": 0.5}
