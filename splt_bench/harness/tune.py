"""Hyperparameter choices made on a task's tuning seeds, never on its evaluation seeds.

``tune_dt_target`` picks DT(t)'s return target, a fraction of the dataset's max return, as the
paper did (toy grid 0.80, 0.81, ..., 0.90, 1.0), by mean return on the first tuning seeds.
"""

from __future__ import annotations

from typing import Any

from splt_bench.harness.score import score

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
