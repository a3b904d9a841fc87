import pytest

from splt_bench.harness.metrics import (
    LB1_PENALTY,
    episode_metrics,
    infraction_penalty,
    pooled_rate,
    summarize,
)
from splt_bench.rollout import EpisodeRecord


def record(**kw):
    base = dict(seed=0, length=40, ret=50.0, terminated=False, truncated=True, distance_m=50.0,
                progress_m=50.0, collisions=0, infractions={}, goal_reached=None,
                clipped_actions=0, predicted_return=None, failure=None)
    return EpisodeRecord(**{**base, **kw})


def test_crash_episode(toy_spec):
    m = episode_metrics(record(length=12, ret=-70.0, terminated=True, truncated=False,
                               distance_m=30.0, progress_m=30.0, collisions=1), toy_spec)
    assert not m["success"]
    assert m["route_completion"] == pytest.approx(30.0)          # 30 m of a 100 m route
    assert m["driving_score"] == pytest.approx(30.0 * 0.6)       # LB1 vehicle collision
    assert m["speed"] == pytest.approx(30.0 / (12 * 0.25))
    assert m["km"] == pytest.approx(0.03)


def test_half_route_no_infraction_scores_50(toy_spec):
    m = episode_metrics(record(), toy_spec)
    assert m["success"] and m["driving_score"] == pytest.approx(50.0)


def test_infraction_penalties_multiply():
    assert infraction_penalty(1, {"red_light": 1}) == pytest.approx(0.6 * 0.7)
    assert infraction_penalty(0, {"red_light": 2, "stop_sign": 1}) == pytest.approx(
        0.7 ** 2 * LB1_PENALTY["stop_sign"])
    assert infraction_penalty(0, {}, off_road_pct=25.0) == pytest.approx(0.75)


def test_goal_sets_full_completion(toy_spec):
    m = episode_metrics(record(progress_m=98.0, goal_reached=True), toy_spec)
    assert m["route_completion"] == 100.0 and m["success"]
    assert not episode_metrics(record(goal_reached=False), toy_spec)["success"]


def test_zero_km_episode(toy_spec):
    m = episode_metrics(record(length=0, ret=0.0, distance_m=0.0, progress_m=0.0,
                               failure="agent raised ValueError: boom at step 0"), toy_spec)
    assert m["speed"] == 0.0 and m["km"] == 0.0 and not m["success"]
    s = summarize([m])
    assert s["collisions_per_km"]["mean"] == 0.0                 # km floored, no division by 0
    assert s["failures"] == {"count": 1, "reasons": {"agent raised ValueError: boom": 1}}


def test_per_km_rates_are_pooled(toy_spec):
    one_km_crash = episode_metrics(record(distance_m=1000.0, progress_m=100.0, collisions=1),
                                   toy_spec)
    assert summarize([one_km_crash])["collisions_per_km"]["mean"] == pytest.approx(1.0)
    short = episode_metrics(record(distance_m=10.0, progress_m=10.0, collisions=1,
                                   infractions={"red_light": 2}), toy_spec)
    s = summarize([one_km_crash, short])
    assert s["collisions_per_km"]["mean"] == pytest.approx(2 / 1.01)   # not mean of ratios
    assert s["infractions_per_km"]["mean"] == pytest.approx(2 / 1.01)
    assert s["infractions_per_km_by_type"] == {"red_light": pytest.approx(2 / 1.01)}
    assert s["collisions_per_km"]["std"] is None
    assert pooled_rate([1], [0.0]) == pytest.approx(1000.0)


def test_summary_statistics_and_optimism_gap(toy_spec):
    eps = [episode_metrics(record(ret=r, predicted_return=p), toy_spec)
           for r, p in [(10.0, 30.0), (20.0, 20.0), (30.0, None)]]
    s = summarize(eps)
    assert s["return"]["mean"] == pytest.approx(20.0)
    assert s["return"]["std"] == pytest.approx(10.0)                  # ddof 1
    assert s["return"]["ci95_low"] == pytest.approx(20.0 - 1.96 * 10.0 / 3 ** 0.5)
    assert s["optimism_gap"]["mean"] == pytest.approx(10.0)           # (20 + 0) / 2
    assert s["success_rate"]["mean"] == 100.0
