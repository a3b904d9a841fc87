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
