import numpy as np
import pytest

from splt_bench.core.agents import UNDISCOUNTED, PredictionTerms
from splt_bench.harness.metrics import (
    LB1_PENALTY,
    across_seeds,
    episode_record,
    infraction_penalty,
    summarize,
    wilson,
)
from splt_bench.rollout import EpisodeRecord, Failure, realised_returns


def record(collisions=0, infractions=None, **kw):
    events = [("collision", 3)] * collisions + [
        (k, 5) for k, n in (infractions or {}).items() for _ in range(n)]
    base = dict(seed=0, length=40, ret=50.0, terminated=False, truncated=True, distance_m=50.0,
                progress_m=50.0, route_length_m=100.0, goal_reached=None, events=events,
                clipped_actions=0, predicted_return=None, failure=None)
    return EpisodeRecord(**{**base, **kw})


def metrics(rec, spec):
    return episode_record(rec.raw(), spec)


def test_crash_episode(toy_spec):
    m = metrics(record(length=12, ret=-70.0, terminated=True, truncated=False,
                       distance_m=30.0, progress_m=30.0, collisions=1), toy_spec)
    assert not m["success"]
    assert m["route_completion"] == pytest.approx(30.0)          # 30 m of a 100 m route
    assert m["driving_score"] == pytest.approx(30.0 * 0.6)       # LB1 vehicle collision
    assert m["speed"] == pytest.approx(30.0 / (12 * 0.25))
    assert m["km"] == pytest.approx(0.03)
    assert m["events"] == [{"type": "collision", "step": 3}]


def test_half_route_no_infraction_scores_50(toy_spec):
    m = metrics(record(), toy_spec)
    assert m["success"] and m["driving_score"] == pytest.approx(50.0)


def test_infraction_penalties_multiply():
    assert infraction_penalty(1, {"red_light": 1}) == pytest.approx(0.6 * 0.7)
    assert infraction_penalty(0, {"red_light": 2, "stop_sign": 1}) == pytest.approx(
        0.7 ** 2 * LB1_PENALTY["stop_sign"])


def test_goal_sets_full_completion(toy_spec):
    m = metrics(record(progress_m=98.0, goal_reached=True), toy_spec)
    assert m["route_completion"] == 100.0 and m["success"]
    assert not metrics(record(goal_reached=False), toy_spec)["success"]


def test_agent_failure_counts_as_a_crash(toy_spec):
    """A failure scores like a crash: penalty on the return, a collision, driving score 0."""
    m = metrics(record(ret=40.0, failure=Failure("agent raised ValueError: boom", 20, "agent")),
                toy_spec)
    assert not m["success"]
    assert m["return"] == pytest.approx(40.0 - toy_spec.params["crash_penalty"])
    assert m["collisions"] == 1 and m["driving_score"] == 0.0
    assert m["failure"] == {"reason": "agent raised ValueError: boom", "step": 20,
                            "source": "agent"}


def test_simulator_failure_is_not_the_agents(toy_spec):
    m = metrics(record(ret=40.0, failure=Failure("simulator failed: died", 5, "simulator")),
                toy_spec)
    assert not m["success"] and m["return"] == 40.0 and m["collisions"] == 0
    assert m["driving_score"] == pytest.approx(50.0)


def test_zero_km_and_zero_route_episode(toy_spec):
    m = metrics(record(length=0, ret=0.0, distance_m=0.0, progress_m=0.0, route_length_m=0.0,
                       failure=Failure("agent reset failed: boom", 0, "agent")), toy_spec)
    assert m["speed"] == 0.0 and m["km"] == 0.0 and m["route_completion"] == 0.0
    s = summarize([m])
    assert s["collisions_per_km"]["mean"] == pytest.approx(1000.0)     # km floored at 1 m
    assert s["failures"]["reasons"] == {"agent reset failed: boom": 1}
    assert s["failures"]["by_source"] == {"agent": 1}


def test_per_km_rates_are_pooled(toy_spec):
    one_km_crash = metrics(record(distance_m=1000.0, progress_m=100.0, collisions=1), toy_spec)
    assert summarize([one_km_crash])["collisions_per_km"]["mean"] == pytest.approx(1.0)
    short = metrics(record(distance_m=10.0, progress_m=10.0, collisions=1,
                           infractions={"red_light": 2}), toy_spec)
    s = summarize([one_km_crash, short])
    assert s["collisions_per_km"]["mean"] == pytest.approx(2 / 1.01)   # not mean of ratios
    assert s["infractions_per_km"]["mean"] == pytest.approx(2 / 1.01)
    assert s["infractions_per_km_by_type"] == {"red_light": pytest.approx(2 / 1.01)}
    assert s["collisions_per_km"]["std"] is None


def test_summary_statistics(toy_spec):
    eps = [metrics(record(ret=r), toy_spec) for r in (10.0, 20.0, 30.0)]
    s = summarize(eps)
    assert s["return"]["mean"] == pytest.approx(20.0)
    assert s["return"]["std"] == pytest.approx(10.0)                  # ddof 1
    assert s["return"]["ci95_low"] == pytest.approx(20.0 - 1.96 * 10.0 / 3 ** 0.5)
    assert s["success_rate"]["mean"] == 100.0
    assert s["optimism_gap"]["mean"] is None                          # nothing was predicted


def decided(rewards, predictions, terms=UNDISCOUNTED, trace=None):
    n = len(rewards)
    return record(length=n, ret=float(sum(rewards)), rewards=np.array(rewards, float),
                  predictions=np.array(predictions, float), prediction_terms=terms,
                  trace={k: np.array(v, float) for k, v in (trace or {}).items()})


def test_optimism_gap_is_pooled_over_every_decision(toy_spec):
    # undiscounted return-to-go: [4, 3, 2, 1] and [4, 2]; the second episode predicts once
    eps = [metrics(decided([1, 1, 1, 1], [5, 5, 5, 5]), toy_spec),
           metrics(decided([2, 2], [np.nan, 10]), toy_spec),
           metrics(record(ret=7.0), toy_spec)]                         # no predictions at all
    assert eps[0]["prediction"] == {"decisions": 4, "predicted_mean": 5.0,
                                    "realised_mean": 2.5}
    assert eps[2]["prediction"] is None
    gap = summarize(eps)["optimism_gap"]
    assert gap["mean"] == pytest.approx((1 + 2 + 3 + 4 + 8) / 5)      # decisions, not episodes
    assert gap["ci95_low"] <= gap["mean"] <= gap["ci95_high"]


def test_realised_return_follows_the_declared_terms():
    rewards = np.array([1.0, 2.0, 4.0])
    assert realised_returns(rewards, UNDISCOUNTED).tolist() == [7.0, 6.0, 4.0]
    two = PredictionTerms(discount=0.5, horizon=2)                     # next two rewards only
    assert realised_returns(rewards, two).tolist() == [2.0, 4.0, 4.0]
    boot = PredictionTerms(discount=0.5, horizon=2, bootstrap=True)    # the whole future
    assert realised_returns(rewards, boot).tolist() == [3.0, 4.0, 4.0]


def test_trace_means_per_episode_and_pooled(toy_spec):
    eps = [metrics(decided([0, 0], [1, 1], trace={"world_spread": [2, 4]}), toy_spec),
           metrics(decided([0, 0, 0, 0], [1, 1, 1, 1],
                           trace={"world_spread": [1, np.nan, 1, 1]}), toy_spec)]
    assert eps[0]["trace"] == {"world_spread": {"decisions": 2, "mean": 3.0}}
    pooled = summarize(eps)["trace"]["world_spread"]
    assert pooled == {"decisions": 5, "mean": pytest.approx(9 / 5)}


def test_wilson_interval_known_values_and_bounds():
    low, high = wilson(5, 10)
    assert low == pytest.approx(23.66, abs=0.01) and high == pytest.approx(76.34, abs=0.01)
    assert wilson(0, 3)[0] == 0.0 and wilson(3, 3)[1] == 100.0
    assert 0.0 < wilson(1, 2)[0] < wilson(1, 2)[1] < 100.0


def test_rate_intervals_stay_inside_their_range(toy_spec):
    """Two episodes, one success: a normal interval would be [-48, 148] %."""
    eps = [metrics(record(), toy_spec), metrics(record(collisions=1, progress_m=100.0), toy_spec)]
    s = summarize(eps)
    for key in ("success_rate", "route_completion", "driving_score"):
        assert 0.0 <= s[key]["ci95_low"] <= s[key]["mean"] <= s[key]["ci95_high"] <= 100.0


def test_across_seeds_bootstrap_is_stratified_and_deterministic(toy_spec):
    rng = np.random.default_rng(0)
    runs = [[metrics(record(ret=float(r)), toy_spec) for r in rng.normal(mu, 5.0, 50)]
            for mu in (10.0, 20.0, 30.0)]
    a, b = across_seeds("return", runs), across_seeds("return", runs)
    assert a == b
    means = [np.mean([e["return"] for e in run]) for run in runs]
    assert a["mean"] == pytest.approx(np.mean(means))
    assert a["std"] == pytest.approx(np.std(means, ddof=1))
    # resampling within seeds: the interval reflects episode noise (~5/sqrt(150)), not the
    # spread between seeds
    assert a["ci95_low"] < a["mean"] < a["ci95_high"]
    assert a["ci95_high"] - a["ci95_low"] < 4.0
    rates = across_seeds("success_rate", runs)
    assert 0.0 <= rates["ci95_low"] <= rates["ci95_high"] <= 100.0
