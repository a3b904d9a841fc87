"""A drop-in ``Road`` that gives highway-env's own results faster (same calls, same order).

Stock highway-env spends most of a frame in ``Road.neighbour_vehicles`` (every call projects
every vehicle on the lane: O(N) per call, O(N^2) per frame) and in the pairwise collision loop.
:class:`FastRoad` keeps highway-env's semantics exactly:

* Neighbours: positions only change in ``step``, so each lane's projections
  (``lane.local_coordinates`` and ``lane.on_lane(margin=1)``, the very calls the stock loop
  makes) are computed once per frame and reused by every query of that frame; the stock loop's
  tie rules are kept (the front vehicle is the last of equal minima, the rear the first).
* Collisions: ``handle_collisions`` is called for exactly the pairs (in the stock order) whose
  centre distance can pass its own spherical pre-check; the others would return at once.
* Lane geometry: on straight lanes along +x (the task's), a lane frame is two subtractions
  (see :class:`StraightLanes`), for ``get_closest_lane_index`` (every vehicle, every frame), the
  per-lane projections (all vehicles at once) and each lane's own ``local_coordinates`` (which
  the vehicles' IDM, MOBIL and steering code calls several times a frame). ``bench highway``
  checks the whole world against stock after every step.

Only for single-segment roads (``neighbour_vehicles_connected_lanes`` off), which is what the
task builds; anything else falls back to the stock code.
"""

from __future__ import annotations

import numpy as np
from highway_env.road.lane import AbstractLane, StraightLane
from highway_env.road.road import Road
from highway_env.vehicle.objects import Landmark

_SLACK = 1e-6    # metres: vectorised distances may differ from np.linalg.norm in the last bit


class StraightLanes:
    """Every lane of a network of straight lanes along +x (``straight_road_network``).

    On such a lane (direction exactly (1, 0), lateral (-0, 1)), ``local_coordinates`` is
    ``(x - start_x, y - start_y)`` to the bit: each dot product adds an exact zero to an exact
    product, with or without fused multiply-add. So the lane frame costs two subtractions.
    """

    def __init__(self, lanes: dict) -> None:
        # lane index -> (start x, start y, length, heading, half width), in the network's order
        self.lanes = {ix: (float(lane.start[0]), float(lane.start[1]), lane.length,
                           lane.heading, lane.width / 2) for ix, lane in lanes.items()}

    @staticmethod
    def of(network) -> StraightLanes | None:
        lanes = {(a, b, i): lane for a, ends in network.graph.items()
                 for b, ls in ends.items() for i, lane in enumerate(ls)}
        along_x = all(type(lane) is StraightLane and lane.direction[0] == 1.0
                      and lane.direction[1] == 0.0 for lane in lanes.values())
        return StraightLanes(lanes) if along_x else None

    def install(self, network) -> None:
        """Answer ``network``'s closest-lane queries and give each of its lanes the
        two-subtraction ``local_coordinates`` (instance attributes: the classes and every other
        network keep highway-env's own)."""
        network.get_closest_lane_index = self.closest
        for index, (sx, sy, *_) in self.lanes.items():
            network.get_lane(index).local_coordinates = _lane_frame(sx, sy)

    def closest(self, position, heading=None):
        """``RoadNetwork.get_closest_lane_index``: the first lane of least
        ``AbstractLane.distance_with_heading``, term by term in the stock order."""
        x, y = float(position[0]), float(position[1])
        best = best_index = None
        for index, (sx, sy, length, lane_heading, _) in self.lanes.items():
            s, r = x - sx, y - sy
            d = abs(r) + max(s - length, 0) + max(0 - s, 0)
            if heading is not None:
                d = d + 1.0 * np.abs(((heading - lane_heading) + np.pi) % (2 * np.pi) - np.pi)
            if best is None or d < best:
                best, best_index = d, index
        return best_index


def _lane_frame(sx: float, sy: float):
    """``StraightLane.local_coordinates`` of a lane along +x that starts at (sx, sy)."""
    def local_coordinates(position) -> tuple[float, float]:
        return float(position[0]) - sx, float(position[1]) - sy
    return local_coordinates


class FastRoad(Road):
    frequency: float = 10.0

    def __init__(self, *args, **kwargs) -> None:
        super().__init__(*args, **kwargs)
        self._lanes: dict = {}
        self._others: tuple | None = None      # this frame's (non-landmark objects, positions)
        self.straight = StraightLanes.of(self.network)
        if self.straight is not None:
            self.straight.install(self.network)

    def act(self) -> None:
        self._lanes, self._others = {}, None
        super().act()

    def step(self, dt: float) -> None:
        self._lanes, self._others = {}, None
        for vehicle in self.vehicles:
            vehicle.step(dt)
        vehicles = self.vehicles
        n = len(vehicles)
        if n > 1:
            pos = np.array([v.position for v in vehicles])
            diag = np.array([v.diagonal for v in vehicles])
            speed = np.array([v.speed for v in vehicles])
            dist = np.sqrt(((pos[None, :, :] - pos[:, None, :]) ** 2).sum(-1))
            reach = (diag[:, None] + diag[None, :]) / 2 + speed[:, None] * dt + _SLACK
            close = np.triu(dist <= reach, k=1)
        for i, vehicle in enumerate(vehicles):      # the stock order: pairs of i, then objects
            if n > 1:
                for j in np.flatnonzero(close[i]):
                    vehicle.handle_collisions(vehicles[j], dt)
            for other in self.objects:
                vehicle.handle_collisions(other, dt)

    def _projections(self, lane_index):
        cached = self._lanes.get(lane_index)
        if cached is None:
            lane = self.network.get_lane(lane_index)
            others, positions = self._frame_objects()
            if self.straight is None:
                entries = []
                for v in others:
                    s_v, lat_v = lane.local_coordinates(v.position)
                    if lane.on_lane(v.position, s_v, lat_v, margin=1):
                        entries.append((s_v, v))
            else:        # AbstractLane.on_lane(position, s, lateral, margin=1), all at once
                sx, sy, length, _, half_width = self.straight.lanes[lane_index]
                s, r = positions[:, 0] - sx, positions[:, 1] - sy
                vl = AbstractLane.VEHICLE_LENGTH
                on = (np.abs(r) <= half_width + 1) & (-vl <= s) & (s < length + vl)
                entries = [(float(s[i]), others[i]) for i in np.flatnonzero(on)]
            cached = self._lanes[lane_index] = (lane, entries)
        return cached

    def _frame_objects(self) -> tuple[list, np.ndarray]:
        """This frame's non-landmark objects, in the stock order, and their (N, 2) positions."""
        if self._others is None:
            others = [v for v in self.vehicles + self.objects if not isinstance(v, Landmark)]
            self._others = (others, np.array([v.position for v in others]).reshape(-1, 2))
        return self._others

    def neighbour_vehicles(self, vehicle, lane_index=None):
        if self.neighbour_vehicles_connected_lanes:
            return super().neighbour_vehicles(vehicle, lane_index)
        lane_index = lane_index or vehicle.lane_index
        if not lane_index:
            return None, None
        lane, entries = self._projections(lane_index)
        s = lane.local_coordinates(vehicle.position)[0]
        s_front = s_rear = None
        v_front = v_rear = None
        for s_v, v in entries:
            if v is vehicle:
                continue
            if s <= s_v and (s_front is None or s_v <= s_front):
                s_front, v_front = s_v, v
            if s_v < s and (s_rear is None or s_v > s_rear):
                s_rear, v_rear = s_v, v
        return v_front, v_rear
