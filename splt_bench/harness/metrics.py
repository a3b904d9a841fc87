"""Metrics: pure functions from an episode's raw facts to the numbers people compare.

Scoring version ``splt-2`` (the only one this splt-bench computes; results files name it,
``splt-bench rescore`` brings older files to it, and ``splt-1`` files are read by upgrading them
in memory: ``splt-2`` changed the optimism gap only). Per episode (:func:`derive_episode`):

* return: the sum of the task's rewards; an episode that ends in an **agent failure** (exception,
  bad action, timeout, exit) gets the task's event penalty on top, as if it had crashed;
* success: no failure, no collision, and the goal reached where the task has one;
* route completion (%): progress along the route over its length (100 at the goal);
* driving score: route completion x the CARLA Leaderboard 1.0 infraction penalty
  (vehicle collision 0.60, pedestrian 0.50, static 0.65, red light 0.70, stop sign 0.80);
  0 for an agent failure;
* collisions: the episode's collision events, plus one for an agent failure. Tasks that record
  who caused a collision (``fault`` on the event: ``"ego"`` or ``"other"``) get
  ``collisions_per_km_by_fault`` in the summary; the score counts every collision, whoever
  caused it, as CARLA does;
* speed: km driven over the episode's simulated time; km as driven.

A simulator failure is not the agent's fault: the episode keeps what it earned, is not a
success, and stays visible under ``failures``.

Per run (:func:`summarize`): mean, std (ddof 1) and a 95 % interval per metric. Intervals are
Wilson for the success rate and percentile bootstrap (episodes resampled, fixed seed) for the
bounded metrics (route completion, driving score) and the per-km rates, so they stay inside the
metric's range; a normal interval for return and speed, and a bootstrap over episodes for the
optimism gap. Per-km rates are pooled (total count over total km driven, as in Leaderboard 2.0;
Leaderboard 1.0's sum of per-route rates is a known bug).

The optimism gap (calibrated, ``splt-2``): at every decision t where the agent reported a
``predicted_return``, the harness computes the realised counterpart on the agent's declared terms
(:class:`~splt_bench.core.agents.PredictionTerms`: discount, horizon, bootstrap) from the
episode's own rewards (:func:`splt_bench.rollout.realised_returns`), and the gap is the mean
of (predicted - realised) over all such decisions of a run, pooled over its episodes. It is in
the units of the agent's prediction (a discounted return for SPLT and TT, the return-to-go for
DT), so its sign means what it says: positive = the agent expected more than it got. Episodes
store the decision count and the two means (``prediction``); ``trace`` holds the per-episode
means of the agent's per-decision facts.

Across training seeds (:func:`across_seeds`): mean +- std (ddof 1) of the runs' values and a
95 % percentile bootstrap interval stratified by seed (each run's episodes resampled within the
run, the runs' values averaged), in the manner of rliable.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np

from splt_bench.core.seeding import BOOTSTRAP_SEED
from splt_bench.rollout import COLLISION, route_completion, success
from splt_bench.tasks.spec import TaskSpec

LB1_PENALTY = {"collision_vehicle": 0.60, "collision_pedestrian": 0.50, "collision_static": 0.65,
               "red_light": 0.70, "stop_sign": 0.80}
MIN_KM = 0.001          # Leaderboard 2.0's floor on km driven for per-km rates
BOOTSTRAP = 2000        # resamples for bootstrap intervals
# summary key -> (episode field, how it aggregates, range)
METRICS: dict[str, tuple[str, str, tuple[float, float] | None]] = {
    "return": ("return", "mean", None),
    "success_rate": ("success", "rate", (0.0, 100.0)),
    "speed": ("speed", "mean", None),
    "route_completion": ("route_completion", "mean", (0.0, 100.0)),
    "driving_score": ("driving_score", "mean", (0.0, 100.0)),
    "collisions_per_km": ("collisions", "pooled", None),
    "infractions_per_km": ("infraction_count", "pooled", None),
    "optimism_gap": ("optimism_gap", "per_decision", None),
}
# metrics only some tasks record (the leaderboard shows them where board.toml asks)
EXTRA_METRICS: dict[str, tuple[str, str, tuple[float, float] | None]] = {
    "ego_collisions_per_km": ("ego_collisions", "pooled", None),
    "normalized_score": ("normalized_score", "mean", None),
    "length": ("length", "mean", None),
}
# derived per episode, and summarised, only on tasks that define them (control tasks)
TASK_KEYS = ("normalized_score",)
RAW_KEYS = ("seed", "length", "reward_sum", "terminated", "truncated", "km", "progress_m",
            "route_length_m", "goal_reached", "events", "clipped_actions", "predicted_return",
            "prediction", "trace", "failure")
DERIVED_KEYS = ("return", "success", "route_completion", "driving_score", "speed",
                "collisions", "infractions")


def event_penalty(spec: TaskSpec) -> float:
    """The reward the task takes away for a crash: what an agent failure costs."""
    for key in ("event_penalty", "crash_penalty"):
        if key in spec.params:
            return float(spec.params[key])
    return 0.0


def infraction_penalty(collisions: int, infractions: dict[str, int]) -> float:
    """LB 1.0 multiplicative penalty; plain ``collisions`` count as vehicle collisions."""
    penalty = LB1_PENALTY["collision_vehicle"] ** collisions
    for kind, count in infractions.items():
        penalty *= LB1_PENALTY.get(kind, 1.0) ** count
    return penalty


def normalized_score(spec: TaskSpec, ret: float) -> float | None:
    """D4RL's normalised score, 100 (R - R_random) / (R_expert - R_random), on tasks whose spec
    gives the reference returns (``ref_min_score``, ``ref_max_score``); else None."""
    p = spec.params
    if "ref_min_score" not in p or "ref_max_score" not in p:
        return None
    low, high = float(p["ref_min_score"]), float(p["ref_max_score"])
    return 100.0 * (ret - low) / (high - low)


def agent_failed(raw: dict[str, Any]) -> bool:
    failure = raw["failure"]
    return failure is not None and failure.get("source", "agent") == "agent"


def derive_episode(raw: dict[str, Any], spec: TaskSpec) -> dict[str, Any]:
    """An episode's derived metrics (``DERIVED_KEYS``) from its raw facts (``RAW_KEYS``)."""
    failed = agent_failed(raw)
    collisions = sum(1 for e in raw["events"] if e["type"] == COLLISION) + int(failed)
    infractions: dict[str, int] = {}
    for e in raw["events"]:
        if e["type"] != COLLISION:
            infractions[e["type"]] = infractions.get(e["type"], 0) + 1
    infractions = dict(sorted(infractions.items()))
    rc = route_completion(raw["progress_m"], raw["route_length_m"], raw["goal_reached"])
    duration = raw["length"] * spec.dt
    ds = 0.0 if failed else max(0.0, rc * infraction_penalty(collisions, infractions))
    ret = raw["reward_sum"] - (event_penalty(spec) if failed else 0.0)
    task_metrics = {}
    if (score := normalized_score(spec, ret)) is not None:
        task_metrics["normalized_score"] = score
    return {
        "return": ret,
        "success": success(raw["failure"] is not None, collisions, raw["goal_reached"]),
        "route_completion": rc,
        "driving_score": ds,
        "speed": 1000.0 * raw["km"] / duration if duration > 0 else 0.0,
        "collisions": collisions,
        "infractions": infractions,
        **task_metrics,
    }


def episode_record(raw: dict[str, Any], spec: TaskSpec) -> dict[str, Any]:
    """The per-episode record of a results file: raw facts and derived metrics."""
    return {**{k: raw[k] for k in RAW_KEYS}, **derive_episode(raw, spec)}


def _field(episodes: Sequence[dict[str, Any]], name: str) -> np.ndarray:
    if name == "success":
        return np.array([100.0 * e["success"] for e in episodes])
    if name == "infraction_count":
        return np.array([float(sum(e["infractions"].values())) for e in episodes])
    if name == "ego_collisions":     # collisions the ego caused; its own failure is one
        return np.array([float(sum(ev.get("fault") == "ego" for ev in e["events"])
                               + agent_failed(e)) for e in episodes])
    if name == "optimism_gap":       # per episode: the sum of its decisions' gaps
        return np.array([p["decisions"] * (p["predicted_mean"] - p["realised_mean"])
                         for e in episodes if (p := e["prediction"]) is not None], np.float64)
    if name == "decisions":          # and its weight
        return np.array([e["prediction"]["decisions"] for e in episodes
                         if e["prediction"] is not None], np.float64)
    return np.array([float(e[name]) for e in episodes], np.float64)


def _weights(episodes: Sequence[dict[str, Any]], how: str) -> np.ndarray:
    """What a pooled metric divides by: km driven, or decisions with a prediction."""
    return _field(episodes, "decisions" if how == "per_decision" else "km")


def _stat(values: np.ndarray, km: np.ndarray, how: str) -> float | None:
    if len(values) == 0:
        return None
    if how == "pooled":
        return float(values.sum()) / max(float(km.sum()), MIN_KM)
    if how == "per_decision":
        return float(values.sum()) / float(km.sum())
    return float(values.mean())


def wilson(successes: float, n: int, z: float = 1.96) -> tuple[float, float]:
    """Wilson score interval of a proportion, in percent."""
    if n == 0:
        return 0.0, 100.0
    p = successes / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    return 100.0 * max(0.0, centre - half), 100.0 * min(1.0, centre + half)


def _bootstrap(runs: Sequence[tuple[np.ndarray, np.ndarray]], how: str) -> tuple[float, float]:
    """95 % percentile interval of the mean over runs of each run's statistic, resampling
    each run's episodes within the run (one run: the plain bootstrap)."""
    rng = np.random.default_rng(BOOTSTRAP_SEED)
    total = np.zeros(BOOTSTRAP)
    for values, km in runs:
        idx = rng.integers(0, len(values), size=(BOOTSTRAP, len(values)))
        if how == "pooled":
            total += values[idx].sum(1) / np.maximum(km[idx].sum(1), MIN_KM)
        elif how == "per_decision":
            total += values[idx].sum(1) / km[idx].sum(1)
        else:
            total += values[idx].mean(1)
    total /= len(runs)
    low, high = np.percentile(total, [2.5, 97.5])
    return float(low), float(high)


def metric_summary(key: str, episodes: Sequence[dict[str, Any]]) -> dict[str, float | None]:
    """mean, std, ci95_low, ci95_high of one summary metric over one run's episodes."""
    name, how, bounds = METRICS[key] if key in METRICS else EXTRA_METRICS[key]
    values, km = _field(episodes, name), _weights(episodes, how)
    mean = _stat(values, km, how)
    out: dict[str, float | None] = {"mean": mean, "std": None, "ci95_low": None,
                                    "ci95_high": None}
    if mean is None:
        return out
    if how in ("mean", "rate") and len(values) > 1:
        out["std"] = float(values.std(ddof=1))
    if how == "rate":
        out["ci95_low"], out["ci95_high"] = wilson(float(values.sum()) / 100.0, len(values))
    elif how in ("pooled", "per_decision") or (bounds is not None and len(values) > 1):
        out["ci95_low"], out["ci95_high"] = _bootstrap([(values, km)], how)
    elif len(values) > 1:
        half = 1.96 * out["std"] / math.sqrt(len(values))
        out["ci95_low"], out["ci95_high"] = mean - half, mean + half
    return out


def summarize(episodes: Sequence[dict[str, Any]]) -> dict[str, Any]:
    """Summary metrics of per-episode records (as made by :func:`episode_record`)."""
    summary: dict[str, Any] = {key: metric_summary(key, episodes) for key in METRICS}
    for key in TASK_KEYS:          # control tasks: their normalised score
        if episodes and all(key in e for e in episodes):
            summary[key] = metric_summary(key, episodes)
    km = _field(episodes, "km")
    kinds = sorted({k for e in episodes for k in e["infractions"]})
    summary["infractions_per_km_by_type"] = {
        k: _stat(np.array([float(e["infractions"].get(k, 0)) for e in episodes]), km, "pooled")
        for k in kinds}
    faults = sorted({e["fault"] for ep in episodes for e in ep["events"] if "fault" in e})
    if faults:           # tasks that record who caused a collision (the score counts them all)
        summary["collisions_per_km_by_fault"] = {f: _stat(np.array([float(sum(
            e.get("fault") == f for e in ep["events"])) for ep in episodes]), km, "pooled")
            for f in faults}
    lengths = _field(episodes, "length")
    summary["length"] = {"mean": float(lengths.mean()),
                         "std": float(lengths.std(ddof=1)) if len(lengths) > 1 else None}
    summary["km_total"] = float(km.sum())
    summary["episodes"] = len(episodes)
    reasons: dict[str, int] = {}
    by_source: dict[str, int] = {}
    for e in episodes:
        if e["failure"] is not None:
            reason = e["failure"]["reason"]
            reasons[reason] = reasons.get(reason, 0) + 1
            source = e["failure"].get("source", "agent")
            by_source[source] = by_source.get(source, 0) + 1
    summary["failures"] = {"count": sum(reasons.values()), "by_source": dict(sorted(
        by_source.items())), "reasons": dict(sorted(reasons.items()))}
    summary["clipped_actions"] = int(sum(e["clipped_actions"] for e in episodes))
    summary["trace"] = trace_summary(episodes)
    return summary


def trace_summary(episodes: Sequence[dict[str, Any]]) -> dict[str, dict[str, float]]:
    """Per trace name: decisions reported and their mean, pooled over the episodes."""
    out: dict[str, dict[str, float]] = {}
    for name in sorted({k for e in episodes for k in e["trace"]}):
        facts = [e["trace"][name] for e in episodes if name in e["trace"]]
        n = sum(f["decisions"] for f in facts)
        out[name] = {"decisions": n, "mean": sum(f["decisions"] * f["mean"] for f in facts) / n}
    return out


def across_seeds(key: str, runs: Sequence[Sequence[dict[str, Any]]]
                 ) -> dict[str, float | None]:
    """One metric over several runs (training seeds): mean, std of the runs' values, and the
    95 % bootstrap interval stratified by run."""
    name, how, _ = METRICS[key] if key in METRICS else EXTRA_METRICS[key]
    data = [(_field(eps, name), _weights(eps, how)) for eps in runs]
    data = [(v, k) for v, k in data if len(v)]
    values = [_stat(v, k, how) for v, k in data]
    if not values:
        return {"mean": None, "std": None, "ci95_low": None, "ci95_high": None}
    low, high = _bootstrap(data, how)
    return {"mean": float(np.mean(values)),
            "std": float(np.std(values, ddof=1)) if len(values) > 1 else None,
            "ci95_low": low, "ci95_high": high}
