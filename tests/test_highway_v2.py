"""highway-leaderboard-v2: hazards, who caused a collision, the capped reward, the privileged
oracle and what the runner hands it."""

import numpy as np
import pytest
from highway_env.road.lane import StraightLane
from highway_env.road.road import RoadNetwork
from highway_env.vehicle.kinematics import Vehicle

from splt_bench.bench import _world_digest
from splt_bench.core.agents import BatchAction
from splt_bench.harness.leaderboard import Row, columns
from splt_bench.harness.metrics import episode_record, summarize
from splt_bench.oracles.highway import PrivilegedAutopilot, autopilot
from splt_bench.rollout import run_episodes
from splt_bench.tasks import get_spec
from splt_bench.tasks.highway.env import TaskHighwayEnv
from splt_bench.tasks.highway.observation import PRIVILEGED, privileged_state

TASK = "highway-leaderboard-v2"


@pytest.fixture(scope="module")
def spec():
    return get_spec(TASK)


def _drive(env, steps, action=(0.0, 0.0)):
    out = []
    for _ in range(steps):
        r = env.task_step(np.array(action))
        out.append(r)
        if r.terminated or r.truncated:
            break
    return out


def _two_cars(task, seed):
    """A reset env whose road holds only the ego and one other car."""
    env = TaskHighwayEnv(task)
    env.task_reset(seed)
    ego = env.vehicle
    car = next(v for v in env.road.vehicles if v is not ego)
    env.road.vehicles = [ego, car]
    return env, ego, car


def test_decisions_at_5_hz_hold_two_frames(spec):
    env = TaskHighwayEnv(spec)
    env.task_reset(3)
    assert env.config["simulation_frequency"] == 10 and env.config["policy_frequency"] == 5
    frames = env.steps
    _drive(env, 1)
    assert env.steps - frames == 2


def test_fast_road_and_stock_highway_env_give_the_same_hazards(spec):
    task = spec.with_options({"hazard_scale": 1.0})
    fast, stock = TaskHighwayEnv(task, fast=True), TaskHighwayEnv(task, fast=False)
    fast.task_reset(2)
    stock.task_reset(2)
    for _ in range(60):
        a, b = fast.task_step(np.array([0.3, 0.0])), stock.task_step(np.array([0.3, 0.0]))
        assert _world_digest(fast) == _world_digest(stock) and a.fault == b.fault
        if a.terminated or a.truncated:
            break
    assert fast.road.hazards.started == stock.road.hazards.started


def test_hazards_fire_replay_and_follow_the_dial(spec):
    def hazards(task, seed, steps=150):
        env = TaskHighwayEnv(task)
        env.task_reset(seed)
        obs = [r.observation for r in _drive(env, steps, (0.2, 0.0))]
        return dict(env.road.hazards.started), np.array(obs)

    counts = [hazards(spec.with_options({"hazard_scale": 1.0}), s)[0] for s in (1, 2, 3)]
    assert sum(c["hard_brake"] for c in counts) > 0 and sum(c["cut_in"] for c in counts) > 0
    a, obs_a = hazards(spec, 4)
    b, obs_b = hazards(spec, 4)
    assert a == b
    np.testing.assert_array_equal(obs_a, obs_b)
    for s in (1, 2, 3):
        assert hazards(spec.with_options({"hazard_scale": 0.0}), s)[0] == \
            {"hard_brake": 0, "cut_in": 0}


def test_a_hard_brake_overrides_the_cars_idm(spec):
    env, ego, car = _two_cars(spec, 5)
    car.position = ego.position + np.array([30.0, 0.0])
    car.heading, car.speed, car.target_speed = ego.heading, 25.0, 25.0
    car.lane_index = car.target_lane_index = ego.lane_index
    car.hazard_t, car.hazard_decel = 1.0, 7.0
    speed = car.speed
    _drive(env, 1)
    assert car.speed == pytest.approx(speed - 7.0 * 0.2, abs=1e-6)


def _put(env, car, dx, speed):
    ego = env.vehicle
    car.position = ego.position + np.array([dx, 0.0])
    car.heading, car.speed, car.target_speed = ego.heading, speed, speed
    car.lane_index = car.target_lane_index = ego.lane_index


def test_collisions_record_who_caused_them(spec):
    env, ego, car = _two_cars(spec.with_options({"hazard_scale": 0.0}), 6)
    ego.speed = 25.0
    _put(env, car, 8.0, 0.0)                 # a stopped car just ahead: the ego runs into it
    car.hazard_t, car.hazard_decel = 10.0, 8.0
    hit = next(r for r in _drive(env, 10, (1.0, 0.0)) if r.collision)
    assert hit.fault == "ego" and hit.terminated
    env.task_reset(6)
    ego = env.vehicle
    ego.speed = 5.0                          # a fast car that does not brake, just behind
    car = Vehicle(env.road, ego.position - np.array([7.0, 0.0]), ego.heading, 30.0)
    env.road.vehicles = [ego, car]
    hit = next(r for r in _drive(env, 10) if r.collision)
    assert hit.fault == "other"


def _raw(**changes):
    """A hand-built episode's raw facts: 10 steps, 100 m, one collision caused by another car."""
    return {"seed": 0, "length": 10, "reward_sum": 5.0, "terminated": True, "truncated": False,
            "km": 0.1, "progress_m": 100.0, "route_length_m": 900.0, "goal_reached": False,
            "events": [{"type": "collision", "step": 9, "fault": "other"}],
            "clipped_actions": 0, "predicted_return": None, "prediction": None, "trace": {},
            "failure": None, **changes}


def test_faults_reach_the_results_summary(spec):
    raw = _raw()
    ok = _raw(seed=1, events=[])
    summary = summarize([episode_record(raw, spec), episode_record(ok, spec)])
    assert summary["collisions_per_km_by_fault"] == {"other": pytest.approx(5.0)}
    assert summary["collisions_per_km"]["mean"] == pytest.approx(5.0)   # every one counts
    assert "collisions_per_km_by_fault" not in summarize([episode_record(ok, spec)])


def test_the_v2_table_shows_ego_caused_collisions_per_km(spec):
    def episode(seed, events, failure=None):
        return episode_record(_raw(seed=seed, terminated=bool(events), km=0.5, progress_m=500.0,
                                   events=events, failure=failure), spec)
    hit = [{"type": "collision", "step": 9, "fault": "ego"}]
    struck = [{"type": "collision", "step": 9, "fault": "other"}]
    failed = {"reason": "exception", "step": 3, "source": "agent"}
    row = Row("x", "k", [{"episodes": [episode(0, hit), episode(1, struck),
                                        episode(2, [], failed), episode(3, [])]}])
    assert row.stats("collisions_per_km")["mean"] == pytest.approx(3 / 2.0)
    assert row.stats("ego_collisions_per_km")["mean"] == pytest.approx(2 / 2.0)
    assert "ego_collisions_per_km" in [c[0] for c in columns(TASK)]
    assert "ego_collisions_per_km" not in [c[0] for c in columns("highway-leaderboard-v1")]


def test_fast_lanes_find_the_closest_lane_and_lane_frames_as_highway_env_does(spec):
    env = TaskHighwayEnv(spec)
    env.task_reset(0)
    network, lanes = env.road.network, env.road.straight
    assert lanes is not None
    rng = np.random.default_rng(0)
    for _ in range(2000):
        position = rng.uniform([-50.0, -6.0], [1200.0, 18.0])
        heading = None if rng.random() < 0.2 else float(rng.normal(0, 1.5))
        assert lanes.closest(position, heading) \
            == RoadNetwork.get_closest_lane_index(network, position, heading)
        for lane in (network.get_lane(ix) for ix in lanes.lanes):   # each lane's own frame
            assert lane.local_coordinates(position) \
                == StraightLane.local_coordinates(lane, position)


def test_the_reward_stops_paying_at_the_speed_limit(spec):
    env = TaskHighwayEnv(spec.with_options({"hazard_scale": 0.0}))
    env.task_reset(7)
    ego = env.vehicle
    env.road.vehicles = [ego]
    ego.speed = 32.0
    r = _drive(env, 1, (0.0, 0.0))[0]
    assert r.reward == pytest.approx(1.0)


def test_privileged_state_sees_a_cut_in_at_once(spec):
    env, ego, car = _two_cars(spec.with_options({"hazard_scale": 0.0}), 8)
    side = env.road.network.side_lanes(ego.lane_index)[0]
    lane = env.road.network.get_lane(side)
    s = lane.local_coordinates(ego.position)[0] + 12.0
    car.position, car.heading = lane.position(s, 0.0), lane.heading_at(s)
    car.lane_index = car.target_lane_index = side
    state = dict(zip(PRIVILEGED, privileged_state(env.road, ego, 80.0), strict=True))
    assert state["C.front_present"] == 0.0
    car.target_lane_index = ego.lane_index            # its cut-in starts
    state = dict(zip(PRIVILEGED, privileged_state(env.road, ego, 80.0), strict=True))
    assert state["C.front_present"] == 1.0 and state["C.front_gap"] == pytest.approx(7.0)


class Peeker:
    """A user agent that claims to be privileged: the runner must not hand it the truth."""

    batched, privileged = True, True

    def __init__(self):
        self.seen = 0

    def see_privileged(self, state):
        self.seen += 1

    def reset_batch(self, task, seeds):
        self.n = len(seeds)

    def act_batch(self, obs, live):
        return BatchAction(np.zeros((self.n, 2), np.float32))


def test_only_the_oracle_gets_the_truth(spec):
    peeker = Peeker()
    run_episodes(spec, peeker, [1000], [None])
    assert peeker.seen == 0
    oracle = autopilot(spec, aggressiveness=0.0)
    assert isinstance(oracle, PrivilegedAutopilot)
    rec = run_episodes(spec, oracle, [1001], [None])[0]
    assert rec.failure is None and rec.progress_m > 300


def test_tune_autopilot_picks_on_tuning_seeds(spec):
    from splt_bench.harness.tune import tune_autopilot

    report = tune_autopilot(TASK, (0.0, 1.0), episodes=1)
    assert report["seeds"] == "tune" and [r["aggressiveness"] for r in report["rows"]] == [0, 1]
    best = max(report["rows"], key=lambda r: (r["success_rate"], r["driving_score"]))
    assert report["best_aggressiveness"] == best["aggressiveness"]
