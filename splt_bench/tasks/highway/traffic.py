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
SETTLED_S = 3.0                # s in its lane before a car ahead may brake hard (v2 hazards)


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


class Hazards:
    """The v2 task's hazards, aimed at the ego (``road.ego``), drawn per frame from the road's
    generator by the car they happen to (so a seed replays them):

    * **hard brake**: the car directly ahead of the ego in its lane (within ``range_m``, and in
      that lane for ``SETTLED_S`` at least: not one that has just cut in) brakes at
      ``brake_decel`` m/s^2 (drawn per event) for ``brake_s`` seconds, whatever its IDM says;
    * **short-gap cut-in**: a car in a lane next to the ego's, ahead of it by a bumper gap in
      ``cut_in_gap_m`` (low, high), steers into the ego's lane at once, without MOBIL's safety
      check. At the same speed the ego only has to brake; passing it fast, it cannot stop.

    Their rates (per second, for the one car eligible) are ``brake_rate`` and ``cut_in_rate``
    times the dial's scale. Neither can be seen coming in the ego's observation: they start at a
    random moment; what the ego chooses is how exposed it is (its gap, its speed against the
    cars beside it, its lane).
    """

    def __init__(self, p: dict, scale: float) -> None:
        self.brake_rate, self.cut_in_rate = p["brake_rate"] * scale, p["cut_in_rate"] * scale
        self.decel, self.duration = tuple(p["brake_decel"]), tuple(p["brake_s"])
        self.cut_in_gap, self.range = tuple(p["cut_in_gap_m"]), p["hazard_range_m"]
        self.started = {"hard_brake": 0, "cut_in": 0}     # this episode's hazards so far

    def draw(self, car: HazardIDMVehicle, dt: float) -> None:
        """Maybe start a hazard on ``car`` (called from its ``act``, every frame)."""
        road = car.road
        ego, rng = road.ego, road.np_random
        here, there = ego.lane_index, car.lane_index
        if (ego.crashed or car.hazard_t > 0 or car.cutting_in or there[:2] != here[:2]
                or abs(there[2] - here[2]) > 1):
            return                                   # only the ego's lane and the two beside
        lane = road.network.get_lane(here)
        ds = lane.local_coordinates(car.position)[0] - lane.local_coordinates(ego.position)[0]
        gap = ds - car.LENGTH
        if there == here:
            if 0 <= gap <= self.range and car.in_lane_s >= SETTLED_S \
                    and road.neighbour_vehicles(ego)[0] is car \
                    and rng.random() < self.brake_rate * dt:
                car.hazard_t = float(rng.uniform(*self.duration))
                car.hazard_decel = float(rng.uniform(*self.decel))
                self.started["hard_brake"] += 1
        elif (there == car.target_lane_index
              and self.cut_in_gap[0] <= gap <= self.cut_in_gap[1]
              and rng.random() < self.cut_in_rate * dt):
            car.target_lane_index = here
            car.cutting_in = True
            self.started["cut_in"] += 1


class HazardIDMVehicle(StochasticIDMVehicle):
    """:class:`StochasticIDMVehicle` that can be the subject of a :class:`Hazards` event."""

    hazard_t, hazard_decel, cutting_in, in_lane_s, last_lane = 0.0, 0.0, False, 0.0, None

    def act(self, action=None) -> None:
        hazards, dt = self.road.hazards, 1.0 / self.road.frequency
        same = self.lane_index == self.last_lane and self.lane_index == self.target_lane_index
        self.in_lane_s, self.last_lane = (self.in_lane_s + dt if same else 0.0), self.lane_index
        if not self.crashed:
            hazards.draw(self, dt)
        if self.cutting_in and self.lane_index == self.target_lane_index:
            self.cutting_in = False                      # arrived: MOBIL again
        self.enable_lane_change = not self.cutting_in    # a cut-in is not aborted
        super().act(action)
        if self.hazard_t > 0 and not self.crashed:
            self.action["acceleration"] = -min(self.hazard_decel, max(0.0, self.speed) / dt)
            self.hazard_t = max(0.0, self.hazard_t - dt)
