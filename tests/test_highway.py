import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

from splt_bench.bench import _world_digest
from splt_bench.core.errors import OptionsError
from splt_bench.oracles.highway import autopilot
from splt_bench.rollout import run_episodes
from splt_bench.tasks import get_spec
from splt_bench.tasks.highway.env import TaskHighwayEnv
from splt_bench.tasks.highway.observation import CAR_LENGTH, SECTORS, sector_observation
from splt_bench.tasks.highway.vec import HighwayLeaderboardEnv

TASK = "highway-leaderboard-v1"


@pytest.fixture(scope="module")
def spec():
    return get_spec(TASK)


def test_fast_road_simulates_exactly_what_stock_highway_env_does(spec):
    fast, stock = TaskHighwayEnv(spec, fast=True), TaskHighwayEnv(spec, fast=False)
    rng = np.random.default_rng(0)
    for seed in (3, 4):
        fast.task_reset(seed)
        stock.task_reset(seed)
        for _ in range(80):
            action = rng.uniform(-0.3, 0.3, 2)
            a, b = fast.task_step(action), stock.task_step(action)
            assert _world_digest(fast) == _world_digest(stock)
            assert (a.reward, a.collision, a.terminated) == (b.reward, b.collision, b.terminated)
            if a.terminated or a.truncated:
                break


def reference_sectors(road, ego, range_m):
    """The sector rule written out vehicle by vehicle (slow, obvious)."""
    lane = road.network.get_lane(ego.lane_index)
    s_e, l_e = lane.local_coordinates(ego.position)
    w = lane.width_at(s_e)
    ego_long = float(np.dot(ego.velocity, lane.direction))
    best = {}
    for v in road.vehicles:
        if v is ego:
            continue
        s, lat = lane.local_coordinates(v.position)
        ds, dl = s - s_e, lat - l_e
        if abs(ds) > range_m:
            continue
        if abs(dl) < w / 2:
            name = "F" if ds >= 0 else "B"
        elif w / 2 <= dl < 1.5 * w or -1.5 * w < dl <= -w / 2:
            side = "R" if dl > 0 else "L"
            name = side if abs(ds) <= CAR_LENGTH else ("F" if ds >= 0 else "B") + side
        else:
            continue
        if name not in best or abs(ds) < best[name][0]:
            gap = 0.0 if name in ("L", "R") else max(0.0, abs(ds) - CAR_LENGTH)
            v_long = float(np.dot(v.velocity, lane.direction))
            best[name] = (abs(ds), [1.0, gap, v_long - ego_long, v_long])
    return np.array([best.get(n, (0, [0.0, range_m, 0.0, 0.0]))[1] for n in SECTORS])


def test_sector_observation_matches_the_rule(spec):
    env = TaskHighwayEnv(spec)
    policy = autopilot(spec)
    checked = 0
    for seed in (0, 1):
        obs = env.task_reset(seed)
        policy.reset_batch(spec, [seed])
        for t in range(120):
            obs = env.task_step(policy.act_batch(obs[None], np.ones(1, bool)).actions[0])
            obs = obs.observation
            if t % 20 == 0:
                got = sector_observation(env.road, env.vehicle, 80.0)[7:].reshape(8, 4)
                np.testing.assert_allclose(got, reference_sectors(env.road, env.vehicle, 80.0),
                                           rtol=1e-5, atol=1e-4)
                checked += 1
    assert checked >= 8


def test_seeded_rollout_replays(spec):
    def trace(seed):
        rec = run_episodes(spec, autopilot(spec), [seed], record=True)[0]
        return rec.trajectory.observations

    a, b, c = trace(7), trace(7), trace(8)
    np.testing.assert_array_equal(a, b)
    assert a.shape != c.shape or not np.array_equal(a, c)


def test_traffic_changes_during_the_episode(spec):
    env = TaskHighwayEnv(spec)
    env.task_reset(11)
    npcs = [v for v in env.road.vehicles if v is not env.vehicle]
    assert len({round(v.TIME_WANTED, 6) for v in npcs}) == len(npcs)      # per-car parameters
    before = {id(v): v.target_speed for v in npcs}
    for _ in range(400):
        result = env.task_step(np.zeros(2))
        if result.terminated or result.truncated:
            break
    assert any(v.target_speed != before[id(v)] for v in npcs)


def test_events_on_hand_built_states(spec):
    env = TaskHighwayEnv(spec)
    env.task_reset(5)
    ego = env.vehicle
    env.road.vehicles = [ego]                              # an empty road
    lane = env.road.network.get_lane(ego.lane_index)
    ego.position = lane.position(lane.local_coordinates(ego.position)[0], 2.2)  # on a marking
    ego.heading, ego.speed = lane.heading_at(0), 20.0
    departures = sum(env.task_step(np.zeros(2)).infractions["lane_departure"] for _ in range(30))
    assert departures == 1                                 # once per stretch, after 2 s
    ego.speed = 36.0
    speeding = [env.task_step(np.array([1.0, 0.0])).infractions["speeding"] for _ in range(5)]
    assert speeding == [True, False, False, False, False]


def test_collision_and_off_road_end_the_episode(spec):
    env = TaskHighwayEnv(spec)
    env.task_reset(6)
    ego = env.vehicle
    blocker = next(v for v in env.road.vehicles if v is not ego)
    blocker.position = ego.position + np.array([6.0, 0.0])
    blocker.speed, blocker.target_speed = 0.0, 0.0
    blocker.heading = ego.heading
    results = [env.task_step(np.array([1.0, 0.0])) for _ in range(3)]
    hit = next(r for r in results if r.collision)
    assert hit.terminated and not hit.goal and hit.reward < -40
    env.task_reset(6)
    for _ in range(200):
        r = env.task_step(np.array([0.0, 1.0]))             # full steering: leaves the road
        if r.terminated:
            break
    assert r.infractions["off_road"] and r.terminated


def test_autopilot_drives_the_route(spec):
    records = run_episodes(spec, autopilot(spec), list(range(4)))
    assert sum(bool(r.goal_reached) for r in records) >= 3
    assert all(r.failure is None for r in records)


def test_rule_baseline_keeps_its_lane_and_speed(spec):
    from splt_bench.agents.loader import load_agent
    from splt_bench.core.errors import AgentSpecError

    lane = spec.feature("lane_id")
    agent = load_agent("rule:speed=20", spec).agent
    records = run_episodes(spec, agent, [0], record=True)
    for r in records:
        lanes = r.trajectory.observations[:, lane]
        assert (lanes == lanes[0]).all()                     # never changes lanes
        speed = r.trajectory.observations[:, spec.feature("forward_speed")]
        assert speed[len(speed) // 2:].max() <= 20.5          # settles at its set speed
    with pytest.raises(AgentSpecError, match="highway baseline"):
        load_agent("rule", get_spec("brake-or-go-v1"))
    with pytest.raises(AgentSpecError, match="speed = 0"):
        load_agent("rule:speed=0", spec)


@pytest.mark.filterwarnings("ignore:.*infinity")
def test_gymnasium_env(spec):
    env = HighwayLeaderboardEnv(spec)
    check_env(env, skip_render_check=True)
    with pytest.raises(OptionsError, match="no options"):
        env.reset(seed=0, options={"lanes": 3})
