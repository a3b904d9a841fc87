import gymnasium
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import splt_bench  # noqa: F401 - registers the envs
from splt_bench.core.errors import OptionsError
from splt_bench.harness.score import score
from splt_bench.tasks.brake_or_go import BrakeOrGoEnv, BrakeOrGoVec, eval_options


def stop_dist(v, dt=0.25):
    return v * v / 2 + v * dt / 2


@pytest.mark.filterwarnings("ignore:.*maximum value is infinity")
def test_gymnasium_make_and_check_env():
    env = gymnasium.make("splt_bench/BrakeOrGo-v1")
    check_env(env.unwrapped, skip_render_check=True)
    obs, info = env.reset(seed=3)
    assert obs.dtype == np.float32 and env.observation_space.contains(obs)
    assert set(info) >= {"seed", "lead_stops", "speed", "gap"} and info["seed"] == 3
    *_, info = env.step(np.zeros(1, np.float32))
    assert set(info) >= {"crashed", "collision", "lead_stops", "distance_m", "speed", "gap"}


def test_first_step_by_hand(toy_spec):
    env = BrakeOrGoEnv(toy_spec)
    env.reset(seed=0, options={"lead_position": 20.0, "lead_speed": 8.0, "lead_stops": False})
    obs, reward, terminated, truncated, info = env.step(np.array([1.0], np.float32))
    # ego moves with its old speed (10 m/s), speed clipped at 10; leader accelerates at +1
    np.testing.assert_allclose(obs, [2.5, 10.0, 22.0, 8.25], rtol=1e-6)
    assert reward == pytest.approx(2.5)
    assert info["distance_m"] == pytest.approx(2.5) and info["speed"] == pytest.approx(10.0)
    assert not (terminated or truncated or info["crashed"])


def test_action_is_clipped_and_reward_uses_new_speed(toy_spec):
    env = BrakeOrGoEnv(toy_spec)
    env.reset(seed=0, options={"ego_speed": 5.0, "lead_position": 50.0, "lead_stops": False})
    _, reward, *_ = env.step(np.array([-7.0]))
    assert reward == pytest.approx(0.25 * (5.0 - 0.25))


def test_leader_brakes_exactly_inside_its_stopping_distance(toy_spec):
    env = BrakeOrGoEnv(toy_spec)
    x = 70.0 - stop_dist(8.0)                       # = 36.0: brakes (|70 - x| <= stop_dist)
    env.reset(seed=0, options={"lead_position": x, "lead_speed": 8.0, "lead_stops": True})
    obs, *_ = env.step(np.array([0.0]))
    assert obs[3] == pytest.approx(7.75)
    env.reset(seed=0, options={"lead_position": x - 0.1, "lead_speed": 8.0, "lead_stops": True})
    obs, *_ = env.step(np.array([0.0]))
    assert obs[3] == pytest.approx(8.25)            # 0.1 m too far: still accelerating


def test_crash_rule_and_penalty(toy_spec):
    env = BrakeOrGoEnv(toy_spec)
    env.reset(seed=0, options={"lead_position": 7.4, "lead_speed": 0.0, "lead_stops": False})
    _, reward, terminated, truncated, info = env.step(np.array([0.0]))
    # gap after the step: 7.4 - 2.5 = 4.9 <= 5
    assert terminated and not truncated and info["crashed"]
    assert reward == pytest.approx(2.5 - 100.0)
    with pytest.raises(RuntimeError, match="finished episode"):
        env.step(np.array([0.0]))


def test_time_limit_truncates_after_40_steps(toy_spec):
    env = BrakeOrGoEnv(toy_spec)
    env.reset(seed=1, options={"lead_stops": False, "lead_position": 20.0})
    for t in range(40):
        _, _, terminated, truncated, _ = env.step(np.array([-1.0]))
        assert not terminated
        assert truncated == (t == 39)


def test_options_subset_keeps_the_other_draws(toy_spec):
    env = BrakeOrGoEnv(toy_spec)
    base, _ = env.reset(seed=42)
    forced, _ = env.reset(seed=42, options={"lead_stops": not env.vec.lead_stops[0]})
    np.testing.assert_array_equal(base, forced)
    again, _ = env.reset(seed=42)
    np.testing.assert_array_equal(base, again)


@pytest.mark.parametrize("options, match", [
    ({"speed": 3.0}, "unknown reset option 'speed'"),
    ({"ego_speed": 11.0}, r"'ego_speed' = 11.0 should be in \[0, 10.0\]"),
    ({"lead_position": 4.0}, "'lead_position' = 4.0 should be > 5.0"),
    ({"lead_stops": "yes"}, "'lead_stops' = 'yes' should be true or false"),
    ({"lead_speed": float("nan")}, "'lead_speed' = nan should be a number"),
])
def test_bad_options(toy_spec, options, match):
    with pytest.raises(OptionsError, match=match):
        BrakeOrGoEnv(toy_spec).reset(seed=0, options=options)


def test_batched_equals_single_step_for_step(toy_spec, rng):
    n = 48
    seeds = [int(s) for s in rng.integers(0, 2**31, n)]
    options = [None if k % 3 else eval_options(toy_spec, k) for k in range(n)]
    vec = BrakeOrGoVec(toy_spec, n)
    singles = [BrakeOrGoEnv(toy_spec) for _ in range(n)]
    obs_v = vec.reset(seeds, options)
    obs_s = [env.reset(seed=s, options=o)[0] for env, s, o in zip(singles, seeds, options)]
    np.testing.assert_array_equal(obs_v, np.stack(obs_s))
    done = np.zeros(n, bool)
    for _ in range(40):
        actions = rng.uniform(-1.5, 1.5, (n, 1))
        batch = vec.step(actions)
        for k, env in enumerate(singles):
            if done[k]:
                continue
            obs, reward, term, trunc, info = env.step(actions[k])
            np.testing.assert_array_equal(batch.observation[k], obs)
            assert batch.reward[k] == reward
            assert (batch.terminated[k], batch.truncated[k]) == (term, trunc)
            assert batch.events.distance_m[k] == info["distance_m"]
            done[k] = term or trunc
    assert done.all()


def test_eval_protocol_matches_reference_test_episodes(toy_spec):
    first = eval_options(toy_spec, 0)
    assert first["lead_speed"] == pytest.approx(8.872, abs=1e-3)
    assert first["lead_position"] == pytest.approx(17.15, abs=1e-2)
    stops = [eval_options(toy_spec, s)["lead_stops"] for s in range(100)]
    assert stops[:4] == [True, False, True, False] and sum(stops) == 50


@pytest.mark.parametrize("agent, ret, success", [
    ("autopilot:z_p=0.4", 78.6, 100.0),     # IDM(t)
    ("autopilot", 62.1, 100.0),             # the behaviour mix
    ("autopilot:z_p=0.6", 76.9, 100.0),
    ("autopilot:z_p=1.0", 73.7, 100.0),
    ("autopilot:z_p=0.0", 30.8, 50.0),
    ("constant:action=1.0", 25.8, 50.0),    # always accelerate
])
def test_reference_figures(agent, ret, success):
    """The reference test protocol (100 episodes) reproduces toy-brake-or-go.md, section 8."""
    summary = score("brake-or-go-v1", agent, 100, progress=False)["summary"]
    assert summary["return"]["mean"] == pytest.approx(ret, abs=0.05)
    assert summary["success_rate"]["mean"] == success
