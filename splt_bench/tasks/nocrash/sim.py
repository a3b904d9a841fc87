"""One NoCrash episode in a libsumo simulation owned by this process.

libsumo runs one simulation per process, so a process holds at most one :class:`NoCrashSim`;
parallel episodes run in worker processes (:mod:`splt_bench.tasks.nocrash.vec`).

SUMO drives the ego along its route at the commanded speed (``vehicle.setSpeed`` with speed mode
6: accel/decel limits only, so the ego can rear-end and run red lights). The lateral part is
ours: a kinematic bicycle in the route's Frenet frame, with the lateral offset ``d`` (m, left
positive) and heading ``psi`` relative to the centreline. Per step, with ``ds`` the metres
driven: ``psi += ds tan(delta) / wheelbase - (change of the centreline heading) + noise``,
``d += ds sin(psi)``. Junction turns change the centreline heading, so the agent has to steer
through them, and a small heading noise (seeded) makes it correct on straights. Leaving the lane
(``|d| > lane_invasion_m``) is a lane invasion.
"""

from __future__ import annotations

import contextlib
import io
import math
from bisect import bisect_right
from dataclasses import dataclass
from typing import Any

import numpy as np

from splt_bench.core.errors import SpltBenchError
from splt_bench.core.seeding import Stream, stream
from splt_bench.tasks.base import StepResult
from splt_bench.tasks.nocrash.town import Route, Town, load_town
from splt_bench.tasks.spec import TaskSpec

EGO = "ego"
OBS_NAMES = ("heading_error", "lane_offset", "speed", "leader_gap", "leader_speed",
             "red_light_distance")
RED = frozenset("rR")
LIGHT_AHEAD = frozenset("rRyY")    # the observation reports red and yellow lights


class SimulatorError(SpltBenchError):
    """SUMO failed (error, crash or a blocked insertion); the episode cannot go on."""


def libsumo():
    """``import libsumo`` without its pyarrow version banner on stdout."""
    with contextlib.redirect_stdout(io.StringIO()):
        import libsumo as module
    return module


@dataclass(frozen=True)
class NoCrashParams:
    town: str
    background_vehicles: int
    sensing_range_m: float
    max_speed: float          # m/s; target speed = (a0 + 1) / 2 * max_speed
    max_steer: float          # rad; steering angle = a1 * max_steer
    wheelbase_m: float
    lookahead_m: float
    lane_invasion_m: float
    heading_noise: float      # rad per sqrt(m) driven
    speed_reward: float
    lane_penalty: float
    event_penalty: float
    timeout_speed: float      # m/s: the route timeout is length / this + timeout_extra_s
    timeout_extra_s: float
    full_brake_below: float = 0.0   # m/s: a smaller target speed is a full brake (v2: 5 km/h)

    @classmethod
    def from_spec(cls, spec: TaskSpec) -> NoCrashParams:
        optional = {"full_brake_below"}         # v1 specs do not have them
        return cls(**{k: spec.params[k] for k in cls.__dataclass_fields__
                      if k in spec.params or k not in optional})


class _Centreline:
    """Fast scalar interpolation of a route's centreline (Python lists and bisect)."""

    def __init__(self, route: Route) -> None:
        self.s, self.x, self.y = route.s.tolist(), route.x.tolist(), route.y.tolist()
        self.h = route.heading.tolist()
        self.last = len(self.s) - 2

    def pose(self, s: float) -> tuple[float, float, float]:
        """(x, y, heading) at odometer ``s``, clamped to the route's ends."""
        k = min(max(bisect_right(self.s, s) - 1, 0), self.last)
        s0 = self.s[k]
        f = min(max((s - s0) / (self.s[k + 1] - s0), 0.0), 1.0)
        x, y, h = self.x, self.y, self.h
        return (x[k] + f * (x[k + 1] - x[k]), y[k] + f * (y[k + 1] - y[k]),
                h[k] + f * (h[k + 1] - h[k]))


class NoCrashSim:
    def __init__(self, spec: TaskSpec) -> None:
        self.spec, self.p = spec, NoCrashParams.from_spec(spec)
        self.town: Town = load_town(self.p.town)
        self.sumo = libsumo()
        self.started = False
        self.lines = [_Centreline(r) for r in self.town.routes]
        self._lanes: list[np.ndarray] | None = None     # lane shapes for frame(), on first use

    def _args(self, seed: int) -> list[str]:
        return ["-n", str(self.town.net_file), "-r", str(self.town.route_file),
                "--step-length", str(self.spec.dt), "--seed", str(seed % 2**31),
                "--collision.action", "warn", "--collision.check-junctions", "true",
                "--collision.mingap-factor", "0", "--time-to-teleport", "60",
                "--no-step-log", "true", "--no-warnings", "true",
                "--duration-log.disable", "true"]

    def timeout_steps(self, route: int) -> int:
        seconds = self.town.routes[route].length_m / self.p.timeout_speed + self.p.timeout_extra_s
        return min(self.spec.max_steps, math.ceil(seconds / self.spec.dt))

    def reset(self, seed: int, route: int) -> np.ndarray:
        if not 0 <= route < len(self.town.routes):
            raise ValueError(f"route = {route} should be in [0, {len(self.town.routes)})")
        sumo, args = self.sumo, self._args(seed)
        try:
            if self.started:
                sumo.load(args)
            else:
                sumo.start(["sumo", *args])
                self.started = True
            self.rng = stream(seed, Stream.NOCRASH_SUMO)
            if self.spec.options:        # the dial: the background drivers' Krauss sigma
                sumo.vehicletype.setImperfection("background", self.spec.dial_value)
            for i in range(self.p.background_vehicles):
                self._add_background(f"bg{i}")
            self.n_added = self.p.background_vehicles
            sumo.simulationStep()
            self._insert_ego(route)
        except SimulatorError:
            raise
        except Exception as e:   # libsumo.TraCIException and friends
            raise SimulatorError(f"SUMO failed at reset: {e}") from None
        self.route, self.line = self.town.routes[route], self.lines[route]
        self.limit = self.timeout_steps(route)
        self.t, self.d, self.psi, self.speed = 0, 0.0, 0.0, 0.0
        self.s = sumo.vehicle.getDistance(EGO)
        self.min_gap = sumo.vehicle.getMinGap(EGO)
        self.pose = self.line.pose(self.s)
        self.theta = self.pose[2]
        return self._observe()

    def advance(self) -> bool:
        """One SUMO step; arrived background vehicles are replaced. True when the ego arrived."""
        self.sumo.simulationStep()
        arrived = False
        for vid in self.sumo.simulation.getArrivedIDList():
            if vid == EGO:
                arrived = True
            else:
                self._add_background(f"bg{self.n_added}")
                self.n_added += 1
        return arrived

    def _add_background(self, vid: str) -> None:
        k = int(self.rng.integers(self.town.background_routes))
        self.sumo.vehicle.add(vid, f"bg{k}", typeID="background", departPos="random_free",
                              departLane="best", departSpeed="max")

    def _insert_ego(self, route: int) -> None:
        sumo, edges = self.sumo, self.town.routes[route].edges
        sumo.route.add(EGO, list(edges))
        sumo.vehicle.add(EGO, EGO, typeID="ego", departPos="base", departSpeed="0",
                         arrivalPos="max")
        junction = f":{sumo.edge.getFromJunction(edges[0])}_"
        for _ in range(50):     # a free spawn point: clear the first edge and the junction before
            for vid in sumo.vehicle.getIDList():
                road = sumo.vehicle.getRoadID(vid)
                if vid != EGO and (road == edges[0] or road.startswith(junction)):
                    sumo.vehicle.remove(vid)
            sumo.simulationStep()
            if EGO in sumo.vehicle.getIDList():
                sumo.vehicle.setSpeedMode(EGO, 6)
                return
        raise SimulatorError(f"ego could not be inserted on route {route} ({edges[0]})")

    def step(self, action: np.ndarray) -> StepResult:
        try:
            return self._step(float(action[0]), float(action[1]))
        except SimulatorError:
            raise
        except Exception as e:
            raise SimulatorError(f"SUMO failed at step {self.t}: {e}") from None

    def _step(self, a_speed: float, a_steer: float) -> StepResult:
        sumo, p = self.sumo, self.p
        target = (a_speed + 1.0) / 2.0 * p.max_speed
        # the reference's longitudinal controller: under 5 km/h it brakes fully (v2 tasks)
        if target < p.full_brake_below:
            target = 0.0
        sumo.vehicle.setSpeed(EGO, target)
        light = self._light                       # read by the last observation
        red_ahead = light[0][2] if light and light[0][3] in RED else None
        goal = self.advance()
        self.t += 1
        blocked = not goal and EGO in sumo.simulation.getStartingTeleportIDList()
        if goal:
            s = self.route.length_m
        elif blocked:                    # SUMO teleports a jammed ego: the episode ends
            s, self.speed = self.s, 0.0
        else:
            s, self.speed = sumo.vehicle.getDistance(EGO), sumo.vehicle.getSpeed(EGO)
        ds = max(0.0, s - self.s)
        collisions = sumo.simulation.getCollisions()
        collision = bool(collisions) and any(EGO in (c.collider, c.victim) for c in collisions)
        red = red_ahead is not None and ds > red_ahead
        turn = ds * math.tan(max(-1.0, min(1.0, a_steer)) * p.max_steer) / p.wheelbase_m
        theta0, line = self.theta, self.line
        theta_mid = line.pose(self.s + ds / 2)[2]
        self.pose = line.pose(s)
        self.theta = self.pose[2]
        # midpoint rule through the step's curvature
        self.d += ds * math.sin(self.psi + turn / 2 - (theta_mid - theta0))
        self.psi += turn - (self.theta - theta0)
        self.psi += p.heading_noise * math.sqrt(ds) * float(self.rng.standard_normal())
        self.s = s
        invasion = abs(self.d) > p.lane_invasion_m
        event = collision or red or invasion
        reward = (p.speed_reward * (self.speed / p.max_speed) ** 2 - p.lane_penalty * abs(self.d)
                  - p.event_penalty * event)
        obs = self._observe() if not (goal or blocked) else self._last_obs
        return StepResult(obs, reward, bool(event or goal), bool(blocked or self.t >= self.limit),
                          ds, ds, self.speed, collision, goal,
                          {"red_light": red, "lane_invasion": invasion, "blocked": blocked})

    def _observe(self) -> np.ndarray:
        sumo, p = self.sumo, self.p
        rng_m = p.sensing_range_m
        x, y, theta = self.pose
        ex, ey = x - self.d * math.sin(theta), y + self.d * math.cos(theta)
        wx, wy, _ = self.line.pose(self.s + p.lookahead_m)
        heading = math.atan2(wy - ey, wx - ex) - (theta + self.psi)
        heading = (heading + math.pi) % (2 * math.pi) - math.pi
        leader = sumo.vehicle.getLeader(EGO, rng_m)
        # SUMO reports the gap minus the ego's minGap; the observation is the bumper gap
        if leader and leader[0] and leader[1] + self.min_gap < rng_m:
            gap = max(0.0, leader[1] + self.min_gap)
            lead_speed = sumo.vehicle.getSpeed(leader[0])
        else:
            gap, lead_speed = rng_m, p.max_speed
        light = self._light = sumo.vehicle.getNextTLS(EGO)
        red = light[0][2] if light and light[0][3] in LIGHT_AHEAD and light[0][2] < rng_m \
            else rng_m
        self._last_obs = np.array([heading, self.d, self.speed, gap, lead_speed, red],
                                  np.float32)
        return self._last_obs

    def frame(self) -> np.ndarray:
        """A top-down RGB frame around the ego: lanes, background cars, the ego (orange)."""
        from splt_bench.tasks.render import Car, topdown

        sumo = self.sumo
        if self._lanes is None:              # the town's lanes, junctions included, once
            self._lanes = [np.asarray(sumo.lane.getShape(lane), float)
                           for lane in sumo.lane.getIDList()]
        x, y, theta = self.pose                         # the ego's front bumper on the route
        heading, length = theta + self.psi, self.sumo.vehicle.getLength(EGO)
        ego = Car(x - self.d * math.sin(theta) - length / 2 * math.cos(heading),
                  y + self.d * math.cos(theta) - length / 2 * math.sin(heading), heading, length,
                  ego=True)
        cars = [ego]
        for vid in sumo.vehicle.getIDList():
            if vid == EGO:
                continue
            fx, fy = sumo.vehicle.getPosition(vid)          # front bumper
            heading = math.radians(90.0 - sumo.vehicle.getAngle(vid))
            length = sumo.vehicle.getLength(vid)
            cars.append(Car(fx - length / 2 * math.cos(heading),
                            fy - length / 2 * math.sin(heading), heading, length,
                            sumo.vehicle.getWidth(vid)))
        return topdown(cars, self._lanes, half_width_m=30.0,
                       title=f"{self.spec.id}  route {self.route.id}  t {self.t * self.spec.dt:.1f}"
                             f" s  {self.speed:.1f} m/s")

    def info(self) -> dict[str, Any]:
        return {"route": self.route.id, "route_length_m": self.route.length_m, "s": self.s,
                "lane_offset": self.d}

    def close(self) -> None:
        if self.started:
            with contextlib.suppress(Exception):
                self.sumo.close()
            self.started = False
