"""The 8-sector observation, computed from the road's vehicles (not highway-env's pandas one).

Ego features, in the frame of the ego's current lane: ``[speed, forward speed, lateral offset,
heading error, lane id, lanes, on_road]``. Then, for the sectors F, FR, R, BR, B, BL, L, FL
around the ego, the nearest vehicle within ``range_m`` (by longitudinal distance):
``[present, bumper gap (m, 0 alongside), longitudinal relative speed (other - ego), other
speed]``, or ``[0, range_m, 0, 0]`` when the sector is empty. Same lane: |dl| < w/2 (F ahead, B
behind). The lane to the right (lane ids grow to the right): w/2 <= dl < 3w/2; to the left:
-3w/2 < dl <= -w/2; in a side lane a vehicle within one car length is alongside (R or L), else
it is in a front or back diagonal.
"""

from __future__ import annotations

import numpy as np

SECTORS = ("F", "FR", "R", "BR", "B", "BL", "L", "FL")
EGO_FEATURES = ("speed", "forward_speed", "lateral_offset", "heading_error", "lane_id",
                "lanes", "on_road")
OBS_DIM = len(EGO_FEATURES) + 4 * len(SECTORS)
CAR_LENGTH = 5.0


def _wrap(angle: float) -> float:
    return (angle + np.pi) % (2 * np.pi) - np.pi


def ego_frame(road, ego):
    """(lane, s, lateral offset, heading error, forward speed) of the ego in its lane."""
    lane = road.network.get_lane(ego.lane_index)
    s, lat = lane.local_coordinates(ego.position)
    heading_error = _wrap(ego.heading - lane.heading_at(s))
    return lane, s, lat, heading_error, ego.speed * np.cos(heading_error)


def sector_observation(road, ego, range_m: float) -> np.ndarray:
    lane, s_e, l_e, heading_error, forward = ego_frame(road, ego)
    lanes = len(road.network.all_side_lanes(ego.lane_index))
    obs = np.zeros(OBS_DIM, np.float32)
    obs[:7] = [ego.speed, forward, l_e, heading_error, ego.lane_index[2], lanes,
               float(ego.on_road)]
    sectors = obs[7:].reshape(len(SECTORS), 4)
    sectors[:, 1] = range_m
    others = [v for v in road.vehicles if v is not ego]
    if not others:
        return obs
    pos = np.array([v.position for v in others]) - lane.start
    vel = np.array([v.velocity for v in others])
    ds = pos @ lane.direction - s_e
    dl = pos @ lane.direction_lateral - l_e
    v_long = vel @ lane.direction
    ego_long = float(np.dot(ego.velocity, lane.direction))
    w = lane.width_at(s_e)
    same = np.abs(dl) < w / 2
    right = (dl >= w / 2) & (dl < 1.5 * w)
    left = (dl <= -w / 2) & (dl > -1.5 * w)
    along = np.abs(ds) <= CAR_LENGTH
    ahead, behind = ds >= 0, ds < 0
    masks = (same & ahead, right & ~along & ahead, right & along, right & ~along & behind,
             same & behind, left & ~along & behind, left & along, left & ~along & ahead)
    near = np.abs(ds) <= range_m
    for k, mask in enumerate(masks):
        idx = np.flatnonzero(mask & near)
        if len(idx):
            j = idx[np.argmin(np.abs(ds[idx]))]
            gap = 0.0 if k in (2, 6) else max(0.0, abs(ds[j]) - CAR_LENGTH)
            sectors[k] = (1.0, gap, v_long[j] - ego_long, v_long[j])
    return obs


# The privileged state (tasks with hazards): for the lanes left of, at and right of the ego's,
# the nearest vehicle ahead and behind that *occupies* the lane (is in it, or is changing into it:
# a cut-in counts at once), with its true acceleration, and whether one is alongside.
LANES = ("L", "C", "R")
LANE_FIELDS = ("front_present", "front_gap", "front_speed", "front_accel", "back_present",
               "back_gap", "back_speed", "alongside")
PRIVILEGED = tuple(f"{lane}.{f}" for lane in LANES for f in LANE_FIELDS)


def privileged_state(road, ego, range_m: float) -> np.ndarray:
    """(len(PRIVILEGED),) the simulator's truth around the ego (see :data:`PRIVILEGED`)."""
    lane, s_e, _, _, _ = ego_frame(road, ego)
    out = np.zeros((len(LANES), len(LANE_FIELDS)))
    out[:, 1] = out[:, 5] = range_m
    others = [v for v in road.vehicles if v is not ego]
    if not others:
        return out.ravel()
    pos = np.array([v.position for v in others]) - lane.start
    ds = pos @ lane.direction - s_e
    v_long = np.array([v.velocity for v in others]) @ lane.direction
    accel = np.array([float(getattr(v, "action", {}).get("acceleration", 0.0)) for v in others])
    here = np.array([v.lane_index[2] for v in others])
    going = np.array([getattr(v, "target_lane_index", v.lane_index)[2] for v in others])
    for k, rel in enumerate((-1, 0, 1)):
        target = ego.lane_index[2] + rel
        occupies = (here == target) | (going == target)
        ahead = occupies & (ds > CAR_LENGTH) & (ds <= range_m + CAR_LENGTH)
        behind = occupies & (ds < -CAR_LENGTH) & (ds >= -range_m - CAR_LENGTH)
        out[k, 7] = float(np.any(occupies & (np.abs(ds) <= CAR_LENGTH)))
        if ahead.any():
            j = np.flatnonzero(ahead)[np.argmin(ds[ahead])]
            out[k, :4] = (1.0, ds[j] - CAR_LENGTH, v_long[j], accel[j])
        if behind.any():
            j = np.flatnonzero(behind)[np.argmax(ds[behind])]
            out[k, 4:7] = (1.0, -ds[j] - CAR_LENGTH, v_long[j])
    return out.ravel()


def collision_fault(road, ego, before: dict[int, tuple[np.ndarray, np.ndarray]]) -> str:
    """Who caused the ego's collision: ``"ego"`` when it ran into the car ahead or moved sideways
    into the other car, ``"other"`` when it was hit from behind or the other car moved into it.
    The other car is the nearest crashed one; the geometry is the one at the start of the step
    (``before``: id(vehicle) -> (position, velocity)), before the impact moved the cars. In line
    (less than half a lane apart, neither moving across faster than 0.5 m/s) the follower
    caused it; otherwise the one moving faster towards the other across the lanes."""
    crashed = [v for v in road.vehicles if v is not ego and v.crashed]
    if not crashed:
        return "ego"                                   # off the road or into an object
    other = min(crashed, key=lambda v: float(np.linalg.norm(v.position - ego.position)))
    (p_ego, v_ego), (p_other, v_other) = before[id(ego)], before[id(other)]
    lane = road.network.get_lane(ego.lane_index)
    d = p_other - p_ego
    ds, dl = float(d @ lane.direction), float(d @ lane.direction_lateral)
    side = 1.0 if dl >= 0 else -1.0
    towards_other = side * float(v_ego @ lane.direction_lateral)
    towards_ego = -side * float(v_other @ lane.direction_lateral)
    w = lane.width_at(lane.local_coordinates(p_ego)[0])
    if abs(dl) < w / 2 and max(towards_other, towards_ego) < 0.5:
        return "ego" if ds > 0 else "other"            # in line: the follower's
    return "ego" if towards_other >= towards_ego else "other"
