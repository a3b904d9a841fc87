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

Only for single-segment roads (``neighbour_vehicles_connected_lanes`` off), which is what the
task builds; anything else falls back to the stock code.
"""

from __future__ import annotations

import numpy as np
from highway_env.road.road import Road
from highway_env.vehicle.objects import Landmark

_SLACK = 1e-6    # metres: vectorised distances may differ from np.linalg.norm in the last bit


class FastRoad(Road):
    frequency: float = 10.0

    def __init__(self, *args, **kwargs) -> None:
        super().__init__(*args, **kwargs)
        self._lanes: dict = {}

    def act(self) -> None:
        self._lanes = {}
        super().act()

    def step(self, dt: float) -> None:
        self._lanes = {}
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
            entries = []
            for v in self.vehicles + self.objects:
                if isinstance(v, Landmark):
                    continue
                s_v, lat_v = lane.local_coordinates(v.position)
                if lane.on_lane(v.position, s_v, lat_v, margin=1):
                    entries.append((s_v, v))
            cached = self._lanes[lane_index] = (lane, entries)
        return cached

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
