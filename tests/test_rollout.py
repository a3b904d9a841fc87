"""The runner's bookkeeping on its own, on a scripted fake vector task."""

import gymnasium as gym
import numpy as np
import pytest

from splt_bench import rollout
from splt_bench.core.agents import BatchAction
from splt_bench.tasks.base import StepBuilder, StepResult


class FakeVec:
    """Slot k of seed s: the ego drives 2 m per step; reward = the action's first value; a
    collision at step s % 5 when s is odd; the goal after 4 steps when s % 3 == 0; the
    simulator dies at step 2 when s == 7. Routes are 10 m + s long."""

    def __init__(self, spec, num_envs):
        self.spec, self.num_envs = spec, num_envs
        self.observation_space = gym.spaces.Box(-np.inf, np.inf, (spec.obs_dim,), np.float32)
        self.action_space = gym.spaces.Box(-1.0, 1.0, (spec.action_dim,), np.float32)

    def reset(self, seeds, options=None):
        self.seeds, self.t = list(seeds), 0
        self.done = np.zeros(self.num_envs, bool)
        return np.tile(np.array(seeds, np.float32)[:, None], (1, self.spec.obs_dim))

    def step(self, actions):
        out, obs, failures = StepBuilder(self.num_envs, ["red_light"]), np.zeros(
            (self.num_envs, self.spec.obs_dim), np.float32), {}
        for k, s in enumerate(self.seeds):
            if self.done[k]:
                continue
            if s == 7 and self.t == 2:
                failures[k], self.done[k] = "simulator worker died", True
                continue
            crash = s % 2 == 1 and self.t == s % 5
            goal = s % 3 == 0 and self.t == 3
            r = StepResult(np.full(self.spec.obs_dim, s + self.t + 1, np.float32),
                           float(actions[k, 0]), crash or goal, self.t == 5, 2.0, 2.0, 1.0,
                           crash, goal, {"red_light": self.t == 1})
            self.done[k] = out.add(k, r, obs)
        self.t += 1
        return out.batch(obs, np.array([10.0 + s for s in self.seeds]), failures=failures)

    def close(self):
        pass


class Scripted:
    """Acts 0.5 (2.0 out of the action space for seed 4); fails seed 6 at step 1; loses
    seed 8's slot the first time it is run."""

    batched = True

    def __init__(self):
        self.runs = []

    def reset_batch(self, task, seeds):
        self.seeds, self.t = list(seeds), 0
        self.runs.append(list(seeds))
        self.lost_at_reset = set()

    def act_batch(self, observations, live):
        n = len(self.seeds)
        actions = np.full((n, 1), 0.5)
        failures, lost = {}, set()
        for k, s in enumerate(self.seeds):
            if s == 4:
                actions[k] = 2.0
            if s == 6 and self.t == 1:
                failures[k] = "agent raised ValueError: scripted"
            if s == 8 and sum(8 in r for r in self.runs) == 1:
                lost.add(k)
        self.t += 1
        return BatchAction(actions, np.full(n, 3.0), failures, lost)


@pytest.fixture
def fake(monkeypatch, toy_spec):
    monkeypatch.setattr(rollout, "make_vec",
                        lambda task_id, n, in_process=False: FakeVec(toy_spec, n))
    monkeypatch.setattr(rollout, "max_envs", lambda spec: None)
    return toy_spec


def test_runner_records_every_episode_fact(fake):
    agent, done, recorded = Scripted(), [], {}
    seeds = list(range(10))
    records = rollout.run_episodes(fake, agent, seeds, batch_size=4, on_done=done.append,
                                   on_record=recorded.__setitem__)
    assert [r.seed for r in records] == seeds and sum(done) == 10
    assert {k: r.seed for k, r in recorded.items()} == {k: k for k in seeds}
    by_seed = {r.seed: r for r in records}
    r0 = by_seed[0]       # goal at step 3: 4 steps of 0.5 reward, 8 m, a red light at step 1
    assert (r0.length, r0.ret, r0.distance_m, r0.terminated, r0.goal_reached) == (
        4, 2.0, 8.0, True, True)
    assert r0.events == [("red_light", 1)] and r0.route_length_m == 10.0
    assert r0.predicted_return == 3.0 and r0.success and r0.route_completion == 100.0
    r1 = by_seed[1]       # collision at step 1
    assert r1.events == [("collision", 1), ("red_light", 1)] and r1.length == 2
    assert r1.collisions == 1 and not r1.success and not r1.goal_reached
    r2 = by_seed[2]       # no goal: truncated after 6 steps, progress 12 m of 12
    assert (r2.length, r2.truncated, r2.terminated) == (6, True, False)
    assert r2.route_completion == 100.0 and r2.goal_reached is False and not r2.success
    r4 = by_seed[4]       # 2.0 applied as 1.0 at every step
    assert r4.clipped_actions == r4.length == 6 and r4.ret == 6.0
    f6 = by_seed[6].failure                      # the agent failed seed 6 only, at step 1
    assert (f6.source, f6.step, by_seed[6].length) == ("agent", 1, 1)
    assert "scripted" in f6.reason and not by_seed[6].success
    f7 = by_seed[7].failure                      # the simulator died at step 2
    assert (f7.source, f7.step, f7.reason, by_seed[7].length) == (
        "simulator", 2, "simulator worker died", 2)
    assert by_seed[8].failure is None and by_seed[8].length == 6   # lost once, run again
    assert sum(8 in run for run in agent.runs) == 2
    assert all(by_seed[s].failure is None for s in (0, 1, 2, 3, 4, 5, 8, 9))


def test_runner_fails_every_live_episode_when_the_agent_raises(fake):
    class Raises(Scripted):
        def act_batch(self, observations, live):
            raise RuntimeError("boom")

    records = rollout.run_episodes(fake, Raises(), [0, 1])
    assert all(r.failure.reason == "agent raised RuntimeError: boom" and r.failure.step == 0
               for r in records)


def test_runner_records_trajectories_as_applied(fake):
    records = rollout.run_episodes(fake, Scripted(), [4], record=True)
    traj = records[0].trajectory
    assert traj.observations.shape == (7, fake.obs_dim) and traj.actions.shape == (6, 1)
    assert np.all(traj.actions == 1.0)          # clipped to the action space, as applied
    assert traj.events["infraction_red_light"].tolist() == [0, 1, 0, 0, 0, 0]


def test_bench_score_splits_the_wall_time_between_the_agent_and_the_rest():
    from splt_bench.bench import bench_score
    from splt_bench.harness.score import score

    figures = bench_score("brake-or-go-v1", "autopilot", episodes=4)
    plain = score("brake-or-go-v1", "autopilot", 4, progress=False)
    lengths = [e["length"] for e in plain["episodes"]]
    assert figures["decisions"] == sum(lengths)
    assert figures["agent_calls"] == max(lengths)          # the 4 episodes run in one batch
    assert 0 < figures["agent_s"] <= figures["wall_s"]
    assert figures["episodes_per_min"] > 0


def test_bench_score_fans_out_and_counts_the_episodes_a_reference_file_shares(tmp_path):
    from splt_bench.bench import bench_score
    from splt_bench.core.errors import OptionsError
    from splt_bench.harness.score import score

    ref = tmp_path / "autopilot.json"
    score("brake-or-go-v1", "autopilot", 5, out=ref, progress=False)
    fanned = bench_score("brake-or-go-v1", "autopilot", episodes=4, workers=2, compare=ref)
    assert fanned["workers"] == 2 and "agent_s" not in fanned    # no agent split across workers
    assert fanned["episodes_identical"] == 4
    other = bench_score("brake-or-go-v1", "constant:action=1.0", episodes=4, compare=ref)
    assert other["episodes_identical"] < 4
    with pytest.raises(OptionsError, match="fewer than"):
        bench_score("brake-or-go-v1", "autopilot", episodes=6, compare=ref)
