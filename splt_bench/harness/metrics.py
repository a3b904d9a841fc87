"""Metrics: pure functions over per-episode records.

Per episode (``episode_metrics``): return (undiscounted), success, average speed, route completion
(%), km driven, collisions, infractions by type, and the driving score = route completion x
infraction penalty with the CARLA Leaderboard 1.0 coefficients (``lb1``):

    vehicle collision 0.60, pedestrian collision 0.50, static collision 0.65,
    red light 0.70, stop sign 0.80; off-road x (1 - off_road_pct / 100)

Summaries (``summarize``): mean, std (ddof 1) and a normal-approximation 95 % interval of the mean
over episodes, except the per-km rates, which are pooled (total count over total km driven, as in
Leaderboard 2.0; Leaderboard 1.0's sum of per-route rates is a known bug), so they have no std.
The optimism gap is the mean of (predicted return at the first step - realised return) over the
episodes where the agent reported a prediction.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np

from splt_bench.rollout import EpisodeRecord
from splt_bench.tasks.spec import TaskSpec

SCORING_VERSION = "lb1"
LB1_PENALTY = {"collision_vehicle": 0.60, "collision_pedestrian": 0.50, "collision_static": 0.65,
               "red_light": 0.70, "stop_sign": 0.80}
MIN_KM = 0.001   # Leaderboard 2.0's floor on km driven for per-km rates
SUMMARY_KEYS = ("return", "success_rate", "speed", "route_completion", "driving_score",
                "collisions_per_km", "infractions_per_km", "optimism_gap")
POOLED = ("collisions_per_km", "infractions_per_km")


def infraction_penalty(collisions: int, infractions: dict[str, int],
                       off_road_pct: float = 0.0) -> float:
    """LB 1.0 multiplicative penalty; plain ``collisions`` count as vehicle collisions."""
    penalty = LB1_PENALTY["collision_vehicle"] ** collisions
    for kind, count in infractions.items():
        penalty *= LB1_PENALTY.get(kind, 1.0) ** count
    return penalty * (1.0 - off_road_pct / 100.0)


def route_completion(progress_m: float, route_length_m: float, goal_reached: bool | None) -> float:
    if goal_reached:
        return 100.0
    return float(min(100.0, max(0.0, 100.0 * progress_m / route_length_m)))


def episode_metrics(record: EpisodeRecord, spec: TaskSpec) -> dict[str, Any]:
    """The per-episode record of a results file."""
    route_length = float(record.extras.get("route_length_m", spec.route_length_m))
    rc = route_completion(record.progress_m, route_length, record.goal_reached)
    off_road_pct = float(record.extras.get("off_road_pct", 0.0))
    counted = {k: v for k, v in record.infractions.items() if k != "off_road"}
    success = (record.failure is None and record.collisions == 0
               and record.goal_reached in (None, True))
    duration = record.length * spec.dt
    return {
        "seed": record.seed,
        "return": record.ret,
        "success": bool(success),
        "km": record.distance_m / 1000.0,
        "route_completion": rc,
        "collisions": record.collisions,
        "infractions": dict(record.infractions),
        "driving_score": max(0.0, rc * infraction_penalty(record.collisions, counted,
                                                          off_road_pct)),
        "speed": record.distance_m / duration if duration > 0 else 0.0,
        "length": record.length,
        "terminated": record.terminated,
        "truncated": record.truncated,
        "clipped_actions": record.clipped_actions,
        "failure": record.failure,
        "predicted_return": record.predicted_return,
    }


def mean_std_ci(values: Sequence[float]) -> dict[str, float | None]:
    x = np.asarray(values, np.float64)
    if len(x) == 0:
        return {"mean": None, "std": None, "ci95_low": None, "ci95_high": None}
    mean = float(x.mean())
    if len(x) < 2:
        return {"mean": mean, "std": None, "ci95_low": None, "ci95_high": None}
    std = float(x.std(ddof=1))
    half = 1.96 * std / math.sqrt(len(x))
    return {"mean": mean, "std": std, "ci95_low": mean - half, "ci95_high": mean + half}


def pooled_rate(counts: Sequence[float], km: Sequence[float]) -> float:
    """Total count over total km driven (km floored at 1 m)."""
    return float(sum(counts)) / max(float(sum(km)), MIN_KM)


def summarize(episodes: Sequence[dict[str, Any]]) -> dict[str, Any]:
    """Summary metrics of per-episode records (as made by :func:`episode_metrics`)."""
    def col(key: str) -> list[float]:
        return [float(e[key]) for e in episodes]

    km = col("km")
    summary: dict[str, Any] = {
        "return": mean_std_ci(col("return")),
        "success_rate": mean_std_ci([100.0 * e["success"] for e in episodes]),
        "speed": mean_std_ci(col("speed")),
        "route_completion": mean_std_ci(col("route_completion")),
        "driving_score": mean_std_ci(col("driving_score")),
        "collisions_per_km": _pooled(pooled_rate(col("collisions"), km)),
        "infractions_per_km": _pooled(pooled_rate(
            [sum(e["infractions"].values()) for e in episodes], km)),
        "optimism_gap": mean_std_ci([e["predicted_return"] - e["return"] for e in episodes
                                     if e["predicted_return"] is not None]),
    }
    kinds = sorted({k for e in episodes for k in e["infractions"]})
    summary["infractions_per_km_by_type"] = {
        k: pooled_rate([e["infractions"].get(k, 0) for e in episodes], km) for k in kinds}
    summary["length"] = mean_std_ci(col("length"))
    summary["km_total"] = float(sum(km))
    summary["episodes"] = len(episodes)
    failures: dict[str, int] = {}
    for e in episodes:
        if e["failure"] is not None:
            reason = e["failure"].split(" at step ")[0]
            failures[reason] = failures.get(reason, 0) + 1
    summary["failures"] = {"count": sum(failures.values()), "reasons": failures}
    summary["clipped_actions"] = int(sum(e["clipped_actions"] for e in episodes))
    return summary


def _pooled(value: float) -> dict[str, float | None]:
    return {"mean": value, "std": None, "ci95_low": None, "ci95_high": None}
