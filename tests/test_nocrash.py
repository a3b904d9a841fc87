import json
import os
import signal
import subprocess
import sys

import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

from splt_bench.core.errors import OptionsError
from splt_bench.core.resources import tasks_dir
from splt_bench.harness.score import score
from splt_bench.oracles.nocrash import autopilot
from splt_bench.rollout import run_episodes
from splt_bench.tasks import get_spec
from splt_bench.tasks.nocrash import vec as nocrash_vec
from splt_bench.tasks.nocrash.sim import NoCrashSim
from splt_bench.tasks.nocrash.town import load_town
from splt_bench.tasks.nocrash.vec import NoCrashEnv, NoCrashVec

TRAIN, TEST = "nocrash-train-v1", "nocrash-test-v1"


@pytest.fixture(scope="module")
def train_spec():
    return get_spec(TRAIN)


@pytest.fixture(scope="module")
def sim(train_spec):
    sim = NoCrashSim(train_spec)
    yield sim
    sim.close()


def drive(sim, seed, route, policy, spec, max_steps=None):
    """Run one episode in ``sim``; returns (observations, last StepResult, events seen)."""
    obs = sim.reset(seed, route)
    policy.reset_batch(spec, [seed])
    trace, events = [obs], []
    while True:
        action = policy.act_batch(obs[None], np.ones(1, bool)).actions[0]
        r = sim.step(action)
        trace.append(r.observation)
        events += [k for k in ("collision", "goal") if getattr(r, k)]
        events += [k for k, happened in r.infractions.items() if happened]
        obs = r.observation
        if r.terminated or r.truncated or (max_steps and sim.t >= max_steps):
            return np.array(trace), r, events


def test_towns_rebuild_to_the_committed_bytes():
    script = tasks_dir() / "towns" / "build_towns.py"
    done = subprocess.run([sys.executable, str(script), "--check"], capture_output=True,
                          text=True)
    assert done.returncode == 0, done.stdout + done.stderr


def test_towns_differ_and_hold_25_routes():
    a, b = load_town("town01"), load_town("town02")
    assert len(a.routes) == len(b.routes) == 25
    assert a.net_file.read_bytes() != b.net_file.read_bytes()
    for town in (a, b):
        assert all(500 <= r.length_m <= 1400 for r in town.routes)


def test_seeded_rollout_replays_and_seeds_differ(sim, train_spec):
    policy = autopilot(train_spec)
    first, *_ = drive(sim, 5, 3, policy, train_spec, max_steps=300)
    again, *_ = drive(sim, 5, 3, policy, train_spec, max_steps=300)
    other, *_ = drive(sim, 6, 3, policy, train_spec, max_steps=300)
    np.testing.assert_array_equal(first, again)
    assert first.shape != other.shape or not np.array_equal(first, other)


def test_autopilot_reaches_the_goal(sim, train_spec):
    for route in range(3):
        _, last, events = drive(sim, 100 + route, route, autopilot(train_spec), train_spec)
        assert events == ["goal"] and last.terminated
        assert sim.s == pytest.approx(sim.route.length_m)


class FullSpeedPursuit:
    """Pure-pursuit steering at full speed: ignores leaders and lights."""

    batched = True

    def reset_batch(self, task, seeds):
        self.inner = autopilot(task)
        self.inner.reset_batch(task, seeds)

    def act_batch(self, observations, live):
        out = self.inner.act_batch(observations, live)
        out.actions[:, 0] = 1.0
        return out


def test_reckless_driving_is_caught(sim, train_spec):
    seen = []
    for route in range(8):
        _, last, events = drive(sim, route, route, FullSpeedPursuit(), train_spec)
        assert last.terminated or last.truncated
        assert len([e for e in events if e != "goal"]) <= 1     # an event ends the episode
        seen += events
    assert "red_light" in seen and ("collision" in seen or "lane_invasion" in seen)


def test_not_steering_leaves_the_lane(sim, train_spec):
    class Straight(FullSpeedPursuit):
        def act_batch(self, observations, live):
            out = super().act_batch(observations, live)
            out.actions[:, 0], out.actions[:, 1] = 0.0, 0.0
            return out

    found = [drive(sim, r, r, Straight(), train_spec)[2] for r in range(4)]
    assert any("lane_invasion" in e for e in found)


def test_reset_options_are_checked(train_spec):
    env = NoCrashEnv(train_spec)
    with pytest.raises(OptionsError, match="route"):
        env.reset(seed=0, options={"route": 25})
    with pytest.raises(OptionsError, match="unknown reset option 'town'"):
        env.reset(seed=0, options={"town": 1})
    env.close()


@pytest.mark.filterwarnings("ignore:.*maximum value is infinity")
@pytest.mark.filterwarnings("ignore:.*minimum value is -infinity")
def test_gymnasium_env_passes_check_env(train_spec):
    env = NoCrashEnv(train_spec)
    check_env(env, skip_render_check=True)
    obs, info = env.reset(seed=1)
    assert env.observation_space.contains(obs) and info["route"] == "town01-r01"
    _, _, _, _, info = env.step(env.action_space.sample())
    assert {"collision", "red_light", "lane_invasion", "distance_m", "goal"} <= set(info)
    env.close()


def test_dead_and_hung_workers_fail_their_episode_only(train_spec, monkeypatch):
    vec = NoCrashVec(train_spec, 2)
    vec.reset([0, 1])
    vec.workers[0].process.kill()
    batch = vec.step(np.zeros((2, 2)))
    assert "died" in batch.failures[0] and 1 not in batch.failures
    monkeypatch.setattr(nocrash_vec, "WORKER_TIMEOUT_S", 1.0)
    os.kill(vec.workers[1].process.pid, signal.SIGSTOP)
    batch = vec.step(np.zeros((2, 2)))
    assert "hung" in batch.failures[1]
    monkeypatch.setattr(nocrash_vec, "WORKER_TIMEOUT_S", 120.0)
    obs = vec.reset([2, 3])                      # fresh workers replace the failed ones
    assert not vec.failed and obs.shape == (2, 6)
    vec.close()


def test_scoring_uses_each_route_length(tmp_path):
    spec = get_spec(TEST)
    records = run_episodes(spec, autopilot(spec), [0, 1], [{"route": 0}, {"route": 1}])
    lengths = load_town("town02").routes
    assert [r.route_length_m for r in records] == [lengths[0].length_m,
                                                            lengths[1].length_m]
    out = tmp_path / "r.json"
    score(TEST, "autopilot", episodes=2, out=out, progress=False)
    result = json.loads(out.read_text())
    assert result["summary"]["route_completion"]["mean"] == pytest.approx(100.0)


def test_in_process_episodes_match_worker_episodes(train_spec):
    """Generation runs the simulation in its own process; the records are the worker's."""
    policy = autopilot(train_spec)
    seeds, options = [5, 6], [{"route": 3}, {"route": 4}]
    workers = run_episodes(train_spec, policy, seeds, options, record=True, batch_size=2)
    local = run_episodes(train_spec, policy, seeds, options, record=True, in_process=True)
    assert nocrash_vec._LOCAL, "the in-process simulation was not used"
    for a, b in zip(workers, local, strict=True):
        assert (a.length, a.ret, a.events) == (b.length, b.ret, b.events) and a.length > 50
        np.testing.assert_array_equal(a.trajectory.observations, b.trajectory.observations)
        np.testing.assert_array_equal(a.trajectory.actions, b.trajectory.actions)


def test_an_in_process_vec_runs_one_simulation(train_spec):
    with pytest.raises(ValueError, match="1 simulation"):
        NoCrashVec(train_spec, 2, in_process=True)


def test_generation_does_not_depend_on_workers(tmp_path):
    from splt_bench.data.generate import generate

    one = generate(TRAIN, 1500, 3, tmp_path / "one", workers=1, episodes_per_shard=2,
                   progress=False)
    two = generate(TRAIN, 1500, 3, tmp_path / "two", workers=2, episodes_per_shard=2,
                   progress=False)
    assert [s["sha256"] for s in one["shards"]] == [s["sha256"] for s in two["shards"]]
    assert one["totals"]["rows"] >= 1500


def test_bench_replays_the_same_scenario_raw(tmp_path):
    """The raw replay of the recorded speed commands reaches the end of the same episode."""
    out = tmp_path / "bench.json"
    subprocess.run([sys.executable, "-m", "splt_bench", "bench", "nocrash", "--episodes", "1",
                    "--repeats", "1", "--json", str(out)], check=True, capture_output=True)
    figures = json.loads(out.read_text())
    assert figures["env_steps"] == figures["raw_steps"] > 100
    assert {"env_steps_per_s", "raw_steps_per_s", "ratio", "raw_bare_steps_per_s"} <= set(figures)
    assert figures["machine"]["logical_cpus"] >= 1       # which machine the figures are from
