"""Hyperparameter choices made on a task's tuning seeds, never on its evaluation seeds.

``tune_dt_target`` picks DT(t)'s return target, a fraction of the dataset's max return, as the
paper did (toy grid 0.80, 0.81, ..., 0.90, 1.0), by mean return on the first tuning seeds.
``tune_autopilot`` picks a task's best oracle preset ("autopilot(t)") by success, then driving
score, on the first tuning seeds. ``tune_agents`` compares any agents (model variants, planners,
training recipes) the same way, so an ablation is chosen before anything is scored on the
evaluation seeds. On a control task (MuJoCo), which has no success or driving score, it ranks
by mean return instead.
"""

from __future__ import annotations

from typing import Any

from splt_bench.harness.score import score
from splt_bench.tasks.registry import get_spec

PAPER_TOY_FRACTIONS = (*(round(0.80 + 0.01 * i, 2) for i in range(11)), 1.0)


def tune_dt_target(task_id: str, checkpoint: str, fractions: tuple[float, ...] =
                   PAPER_TOY_FRACTIONS, episodes: int = 100) -> dict[str, Any]:
    rows = []
    for fraction in fractions:
        results = score(task_id, f"{checkpoint}:target={fraction}", episodes, split="tune",
                        progress=False)
        s = results["summary"]
        rows.append({"fraction": fraction, "return": s["return"]["mean"],
                     "success_rate": s["success_rate"]["mean"],
                     "target_return": results["agent"]["config"]["agent"]["target_return"]})
    best = max(rows, key=lambda r: (r["return"], -r["fraction"]))
    return {"task": task_id, "checkpoint": checkpoint, "episodes": episodes,
            "seeds": "tune", "rows": rows, "best_fraction": best["fraction"]}


def tune_autopilot(task_id: str, grid: tuple[float, ...] = (0.0, 0.25, 0.5, 0.75, 1.0),
                   episodes: int = 40) -> dict[str, Any]:
    """Score ``autopilot:aggressiveness=g`` for each g of ``grid`` on the first ``episodes``
    tuning seeds; the best is the highest success rate, then driving score, then the lower g."""
    rows = [{"aggressiveness": g, **_driving_row(score(
        task_id, f"autopilot:aggressiveness={g}", episodes, split="tune", progress=False))}
        for g in grid]
    best = max(rows, key=lambda r: (r["success_rate"], r["driving_score"], -r["aggressiveness"]))
    return {"task": task_id, "episodes": episodes, "seeds": "tune", "rows": rows,
            "best_aggressiveness": best["aggressiveness"]}


def tune_agents(task_id: str, agents: list[str], episodes: int = 50, workers: int = 1,
                progress: bool = False) -> dict[str, Any]:
    """Score each agent spec on the first ``episodes`` tuning seeds. The best is the highest
    success rate, then driving score (on a control task: the highest mean return); a tie goes
    to the earlier agent (list the baseline first). Rows carry each agent's full config, so
    the choice can be traced."""
    control = get_spec(task_id).is_control
    ranked_by = "return" if control else "success_rate, driving_score"
    rows = []
    for agent in agents:
        results = score(task_id, agent, episodes, split="tune", workers=workers,
                        progress=progress)
        rows.append({"agent": agent, "label": results["agent"]["label"],
                     "config": results["agent"]["config"],
                     "success_ci95": [results["summary"]["success_rate"]["ci95_low"],
                                      results["summary"]["success_rate"]["ci95_high"]],
                     **(_control_row(results) if control else _driving_row(results))})
    fields = ranked_by.split(", ")
    best = max(range(len(rows)), key=lambda i: (*(rows[i][f] for f in fields), -i))
    return {"task": task_id, "episodes": episodes, "seeds": "tune", "ranked_by": ranked_by,
            "rows": rows, "best_agent": rows[best]["agent"], "best_row": best}


def _control_row(results: dict[str, Any]) -> dict[str, Any]:
    s = results["summary"]
    ret = s["return"]
    return {"return": ret["mean"], "return_ci95": [ret["ci95_low"], ret["ci95_high"]],
            "normalized_score": s["normalized_score"]["mean"], "length": s["length"]["mean"]}


def _driving_row(results: dict[str, Any]) -> dict[str, Any]:
    s, eps = results["summary"], results["episodes"]
    return {"success_rate": s["success_rate"]["mean"], "driving_score": s["driving_score"]["mean"],
            "return": s["return"]["mean"], "collisions_per_km": s["collisions_per_km"]["mean"],
            "collisions_per_km_by_fault": s.get("collisions_per_km_by_fault", {}),
            "crashed_pct": 100.0 * sum(e["collisions"] > 0 for e in eps) / len(eps)}
