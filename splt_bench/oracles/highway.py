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
from splt_bench.oracles.presets import Families, PresetAutopilot
from splt_bench.tasks.highway.env import LANE_WIDTH_M
from splt_bench.tasks.highway.observation import EGO_FEATURES, LANES, SECTORS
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

    def _ego(self, o: np.ndarray) -> tuple[np.ndarray, ...]:
        """(speed, forward speed, lateral offset, heading error, lane, lanes) per episode; the
        first call of an episode batch keeps each one's lane as its target."""
        c = self.col
        ego = tuple(o[:, c[name]] for name in ("speed", "forward_speed", "lateral_offset",
                                               "heading_error", "lane_id", "lanes"))
        if self.target_lane is None:
            self.target_lane = ego[4].copy()
        return ego

    def act_batch(self, observations: np.ndarray, live: np.ndarray) -> BatchAction:
        o, p = observations.astype(np.float64), self.p
        c = self.col
        speed, forward, offset, heading, lane, lanes = self._ego(o)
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


#                                     cautious, aggressive
PRIVILEGED_PRESETS = {"headway_s": (1.8, 1.0),
                      "min_gap_m": (5.0, 2.5),
                      "comfort_accel": (2.0, 4.0),
                      "comfort_decel": (3.0, 5.0),
                      "min_gain": (0.2, 0.05),
                      "max_braking_imposed": (1.0, 3.5),
                      "lane_change_delay_s": (2.0, 0.7),
                      "desired_speed": (30.0, 33.0),
                      "anticipation_s": (1.0, 0.4),     # s of the leader's braking foreseen
                      "pass_speed_gain": (4.0, 9.0),    # m/s faster than a car just ahead beside
                      "side_gap_m": (6.0, 4.0)}         # bumper gap kept in a lane changed into
PASS_GAP_M = 15.0          # a car beside and this close ahead could cut in
K_YAW = 1.8                # 1/s: yaw rate per rad of heading error (v1's gain at 10 Hz)


class PrivilegedAutopilot(AutopilotPolicy):
    """The autopilot of tasks with hazards. It reads the simulator's truth (the runner's
    privileged state, :data:`~splt_bench.tasks.highway.observation.PRIVILEGED`), as the paper's
    CARLA autopilots did: who occupies each lane, a cut-in from the moment it starts, and the
    true acceleration of the car ahead (its brake lights). Longitudinal: IDM on the true leader,
    whose speed is taken ``anticipation_s`` ahead when it brakes, and no faster than
    ``pass_speed_gain`` above a car just ahead in a lane beside (which could cut in).
    Lateral: MOBIL on the true neighbours. The onset of a hazard stays unknown to it.

    Aggressiveness moves every parameter of :data:`PRIVILEGED_PRESETS` from cautious to
    aggressive; an aggressive preset foresees nothing, tailgates and passes fast, and crashes
    now and then, so the data hold both outcomes of a hazard."""

    PRESETS = PRIVILEGED_PRESETS
    privileged = True

    def setup(self, spec: TaskSpec) -> None:
        super().setup(spec)
        self.truth: np.ndarray | None = None

    def see_privileged(self, state: np.ndarray) -> None:
        """(N, len(PRIVILEGED)) this decision's truth, from the runner."""
        self.truth = np.asarray(state, np.float64).reshape(len(state), len(LANES), -1)

    def act_batch(self, observations: np.ndarray, live: np.ndarray) -> BatchAction:
        if self.truth is None:
            raise RuntimeError("the privileged autopilot runs on tasks with hazards only "
                               "(it needs the simulator's privileged state)")
        o, p, t = observations.astype(np.float64), self.p, self.truth
        speed, forward, offset, heading, lane, lanes = self._ego(o)

        def leader(k: int, v: np.ndarray) -> np.ndarray:
            present, gap, lead, accel = t[:, k, 0] > 0.5, t[:, k, 1], t[:, k, 2], t[:, k, 3]
            foreseen = lead + p["anticipation_s"] * np.minimum(accel, 0.0)
            return idm(v, gap, np.maximum(foreseen, 0.0), present, p)

        acc_here = leader(1, forward)
        # a car just ahead in a lane beside may cut in: do not pass it much faster
        for k in (0, 2):
            near = (t[:, k, 0] > 0.5) & (t[:, k, 1] < PASS_GAP_M)
            cap = t[:, k, 2] + p["pass_speed_gain"]
            acc_here = np.where(near, np.minimum(acc_here, 2.0 * (cap - forward)), acc_here)
        self.cooldown = np.maximum(0.0, self.cooldown - self.dt)
        settled = (self.target_lane == lane) & (np.abs(offset) < 0.5) & (self.cooldown == 0)
        best_gain = np.zeros(len(o))
        for k, step in ((0, -1), (2, 1)):
            exists = (lane + step >= 0) & (lane + step <= lanes - 1)
            gain = leader(k, forward) - acc_here
            back, back_gap, back_v = t[:, k, 4] > 0.5, t[:, k, 5], t[:, k, 6]
            follower = idm(back_v, back_gap, forward, np.ones(len(o), bool), p)
            safe = ((t[:, k, 7] < 0.5) & ((t[:, k, 0] < 0.5) | (t[:, k, 1] > p["side_gap_m"]))
                    & (~back | ((follower > -p["max_braking_imposed"])
                                & (back_gap > p["side_gap_m"]))))
            go = settled & exists & safe & (gain > p["min_gain"]) & (gain > best_gain)
            self.target_lane = np.where(go, lane + step, self.target_lane)
            self.cooldown = np.where(go, p["lane_change_delay_s"], self.cooldown)
            best_gain = np.where(go, gain, best_gain)
            # a change under way into a lane that is no longer safe goes back
            back_out = ~go & (self.target_lane == lane + step) & ~safe
            self.target_lane = np.where(back_out, lane, self.target_lane)
        accel = np.clip(np.maximum(acc_here, -forward / self.dt), -self.max_accel,
                        self.max_accel)                   # brake to a stop, never reverse
        error = (self.target_lane - lane) * LANE_WIDTH_M - offset
        heading_ref = np.clip(K_LATERAL * error, -MAX_HEADING, MAX_HEADING)
        steer = np.arctan(WHEELBASE * K_YAW * (heading_ref - heading) / np.maximum(speed, 1.0))
        action = np.stack([accel / self.max_accel, steer / self.max_steer], axis=1)
        if self.noise > 0:
            action += self.action_noise(2)
        self.truth = None
        return BatchAction(np.clip(action, -1.0, 1.0).astype(np.float32))


FAMILIES = Families({None: AutopilotPolicy, "privileged": PrivilegedAutopilot})
family, autopilot, dataset_policy = FAMILIES.family, FAMILIES.autopilot, FAMILIES.dataset_policy

rule = RulePolicy          # the built-in ``rule[:speed=..][:headway_s=..]`` baseline
# The controller the DT(e) target refers to (the best preset of the data, see the task card);
# per task where the data's autopilots differ (chosen on tuning seeds, see the task's card).
EXPERT = {"aggressiveness": 0.5}
EXPERTS = {"highway-leaderboard-v2": {"aggressiveness": 0.0}}
