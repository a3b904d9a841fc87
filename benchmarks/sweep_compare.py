"""Two runs of one sweep file compared: wall time, the workers' busy share, per-kind cell times,
and whether every results file holds the same episodes (the output must not depend on how the
cells were scheduled), and every checkpoint the same weights file.

    python benchmarks/sweep_compare.py runs/sweep-toy runs/sweep-toy-2 \\
        --labels "cells in order" "free workers take the next cell" \\
        --json benchmarks/sweep-toy-table-2026-12-24.json

A run written before ``sweep.json`` carried ``cell_wall_s`` and ``busy_pct`` (2026-12-24) gets
them estimated from its training and scoring wall times (``estimated`` says so).
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from splt_bench.core.io import atomic_write_json, read_json, sha256_file


def _cell_wall(cell: dict) -> float:
    return cell.get("cell_wall_s") or ((cell.get("train_wall_s") or 0.0) + sum(
        s.get("score_wall_s", 0.0) for s in cell["scores"]))


def summary(folder: Path, label: str) -> dict:
    sweep = read_json(folder / "sweep.json", "sweep.json")
    cells = sweep["cells"]
    cell_s = sum(map(_cell_wall, cells))
    busy = sweep.get("busy_pct")
    estimated = busy is None
    if estimated:
        busy = round(100.0 * cell_s / (min(sweep["workers"], len(cells)) * sweep["wall_s"]), 1)
    kinds: dict[str, list[float]] = {}
    for c in cells:
        kinds.setdefault(c["kind"], []).append(round(_cell_wall(c), 1))
    return {"label": label, "folder": str(folder), "workers": sweep["workers"],
            "wall_s": sweep["wall_s"], "wall_h": round(sweep["wall_s"] / 3600, 3),
            "busy_pct": busy, "busy_estimated": estimated,
            "cell_s_sum": round(cell_s, 1),
            "cell_s_by_kind": kinds, "throughput": sweep["throughput"],
            "machine": sweep.get("machine")}


def _episodes(path: Path) -> list:
    # the per-episode records; a results file's wall time is the only field that may differ
    return json.loads(path.read_text())["episodes"]


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("a", type=Path)
    ap.add_argument("b", type=Path)
    ap.add_argument("--labels", nargs=2, default=["a", "b"])
    ap.add_argument("--json")
    args = ap.parse_args()
    files = sorted(p.relative_to(args.a) for p in (args.a / "results").rglob("*.json"))
    same = [str(f) for f in files if (args.b / f).is_file()
            and _episodes(args.a / f) == _episodes(args.b / f)]
    weights = sorted(p.relative_to(args.a) for p in (args.a / "checkpoints").rglob(
        "model.safetensors"))
    same_weights = [w for w in weights if (args.b / w).is_file()
                    and sha256_file(args.a / w) == sha256_file(args.b / w)]
    runs = [summary(args.a, args.labels[0]), summary(args.b, args.labels[1])]
    report = {"what": __doc__.split("\n\n")[0].replace("\n", " "), "runs": runs,
              "results_files": len(files), "results_files_same_episodes": len(same),
              "different": sorted(set(map(str, files)) - set(same)),
              "checkpoints": len(weights), "checkpoints_same_weights": len(same_weights),
              "wall_ratio": round(runs[0]["wall_s"] / runs[1]["wall_s"], 3)}
    for r in runs:
        print(f"{r['label']:>34}: {r['wall_s']:.0f} s ({r['wall_h']:.2f} h), workers busy "
              f"{r['busy_pct']} %{' (estimated)' if r['busy_estimated'] else ''}")
    print(f"{'results files, same episodes':>34}: {len(same)} of {len(files)}; "
          f"wall {report['wall_ratio']}x")
    print(f"{'checkpoints, same weights':>34}: {len(same_weights)} of {len(weights)}")
    if args.json:
        atomic_write_json(Path(args.json), report)


if __name__ == "__main__":
    main()
