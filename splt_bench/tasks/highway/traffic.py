"""Background traffic whose behaviour is random during the episode (not only at reset).

Every draw comes from the road's generator (``road.np_random``, seeded by ``env.reset``), so a
seed replays the traffic exactly.
"""

from __future__ import annotations

from highway_env.vehicle.behavior import IDMVehicle

#                  per-vehicle range at creation
PARAMETERS = {"TIME_WANTED": (0.8, 2.2),                 # s
              "DISTANCE_WANTED": (7.0, 12.0),            # m, car length included
              "COMFORT_ACC_MAX": (2.0, 4.0),             # m/s^2
              "COMFORT_ACC_MIN": (-6.0, -3.0),           # m/s^2
              "POLITENESS": (0.0, 0.5),
              "LANE_CHANGE_MIN_ACC_GAIN": (0.05, 0.5),   # m/s^2
              "LANE_CHANGE_MAX_BRAKING_IMPOSED": (1.0, 4.0),
              "LANE_CHANGE_DELAY": (0.5, 2.0)}           # s
DESIRED_SPEED = (18.0, 32.0)   # m/s; IDM clips it to the 30 m/s limit
SPEED_CHANGE_RATE = 0.05       # per s: a new desired speed
CUT_IN_RATE = 0.05             # per s: an impulsive lane change
CUT_IN_MIN_GAP = 3.0           # m of bumper gap to the target lane's front and rear cars


class StochasticIDMVehicle(IDMVehicle):
    """IDM + MOBIL with per-vehicle parameters and Poisson speed changes and cut-ins."""

    def randomize_behavior(self) -> None:
        rng = self.road.np_random
        for name, (low, high) in PARAMETERS.items():
            setattr(self, name, float(rng.uniform(low, high)))
        self.DELTA = float(rng.uniform(*self.DELTA_RANGE))
        self.target_speed = float(rng.uniform(*DESIRED_SPEED))

    def act(self, action=None) -> None:
        if not self.crashed:
            self._random_events(1.0 / self.road.frequency)   # set by the env on its road
        super().act(action)

    def _random_events(self, dt: float) -> None:
        rng = self.road.np_random
        scale = self.road.event_scale        # the task's dial (1 for the published task)
        if rng.random() < SPEED_CHANGE_RATE * scale * dt:
            self.target_speed = float(rng.uniform(*DESIRED_SPEED))
        if rng.random() < CUT_IN_RATE * scale * dt and self.lane_index == self.target_lane_index:
            sides = self.road.network.side_lanes(self.lane_index)
            if sides:
                lane = sides[int(rng.integers(len(sides)))]
                target = self.road.network.get_lane(lane)
                clear = CUT_IN_MIN_GAP + self.LENGTH
                if all(other is None or abs(self.lane_distance_to(other, target)) > clear
                       for other in self.road.neighbour_vehicles(self, lane)):
                    self.target_lane_index = lane
