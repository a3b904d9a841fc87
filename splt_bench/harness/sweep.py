"""``splt-bench sweep-dial``: score agents across a task's stochasticity dial.

Every agent (typically trained on the default dataset; nothing is regenerated or retuned per
value) is scored on the same evaluation seeds at each dial value. One results file per (agent,
value) goes to ``OUT/results/`` (the leaderboard reads them as they are); a point whose file is
already there, complete, is read instead of scored again, so an interrupted sweep resumes and
agents can be added to a published sweep by re-running it with the longer agent list (delete a
point's file to score it again; its episode count is the one it was scored with). The points are
aggregated as leaderboard rows are, across the training seeds of one configuration (mean,
95 % stratified bootstrap). ``OUT/dial-sweep.json`` holds the points, ``OUT/dial-sweep.md``
the table and ``OUT/dial-sweep.png`` success and collisions/km against the dial, one line per
agent.
"""

from __future__ import annotations

import hashlib
import re
from pathlib import Path
from typing import Any

from tqdm import tqdm

from splt_bench.core.errors import OptionsError
from splt_bench.core.io import atomic_write_bytes, atomic_write_json
from splt_bench.harness.isolation import load_agent
from splt_bench.harness.leaderboard import (
    Row,
    _cell,
    _plot_label,
    _png,
    build_rows,
    error_bars,
    md_escape,
)
from splt_bench.harness.results import load_results
from splt_bench.harness.score import score
from splt_bench.tasks.registry import get_spec

METRICS = ("success_rate", "collisions_per_km", "return", "driving_score")
PLOTTED = (("success_rate", "Success %"), ("collisions_per_km", "Collisions / km"))


def parse_values(text: str) -> list[float]:
    """``0,0.25,0.5`` as dial values in [0, 1], each once."""
    try:
        values = [float(v) for v in text.split(",") if v.strip()]
    except ValueError:
        raise OptionsError(f"--values = {text!r} should be numbers in [0, 1], comma-separated"
                           ) from None
    if not values or any(not 0.0 <= v <= 1.0 for v in values) or len(set(values)) < len(values):
        raise OptionsError(f"--values = {text!r} should be distinct numbers in [0, 1]")
    return sorted(values)


def _slug(agent: str) -> str:
    digest = hashlib.sha256(agent.encode()).hexdigest()[:8]
    return f"{re.sub(r'[^A-Za-z0-9._=-]+', '_', agent).strip('_')[:60]}-{digest}"


def sweep_dial(task_id: str, agents: list[str], values: list[float], out: Path,
               episodes: int = 100, progress: bool = True, workers: int = 1
               ) -> dict[str, Any]:
    """Score each agent at each dial value; returns the aggregated points (also written).
    ``workers`` > 1 fans each point's seeds out as ``score --workers`` does."""
    spec = get_spec(task_id)
    if spec.dial is None:
        raise OptionsError(f"{task_id} declares no stochasticity dial")
    if not agents:
        raise OptionsError("give at least one agent to sweep")
    out = Path(out)
    files = []
    bar = tqdm(total=len(agents) * len(values), unit="run", desc=f"sweep {spec.dial.name}",
               disable=not progress, dynamic_ncols=True)
    try:
        for agent in agents:
            paths = {value: out / "results" / _slug(agent) / f"{spec.dial.name}-{value:g}.json"
                     for value in values}
            todo = [value for value, path in paths.items() if not _done(path)]
            # one agent worker for all its values, unless each point fans out to its own
            loaded = load_agent(agent, spec) if todo and workers == 1 else None
            for value, path in paths.items():
                if value in todo:
                    score(task_id, loaded or agent, episodes, out=path, progress=False,
                          task_options={spec.dial.name: value}, workers=workers)
                files.append(path)
                bar.update(1)
    finally:
        bar.close()
    report = aggregate(task_id, files, agents, values, episodes)
    write(out, report)
    return report


def _done(path: Path) -> bool:
    """A point already scored: its results file exists and holds every episode it was asked."""
    if not path.is_file():
        return False
    return load_results(path).get("complete") is True


def aggregate(task_id: str, files: list[Path], agents: list[str], values: list[float],
              episodes: int) -> dict[str, Any]:
    """The sweep's points from its results files (as leaderboard rows aggregate seeds)."""
    dial = get_spec(task_id).dial
    rows = build_rows(files)[task_id]
    points = sorted((_point(row, dial.name, dial.default) for row in rows),
                    key=lambda p: (p["agent"], p["value"]))
    return {"task": task_id, "dial": {"name": dial.name, "default": dial.default,
                                      "meaning": dial.meaning},
            "episodes": episodes, "values": values, "agents": agents, "points": points}


def write(out: Path, report: dict[str, Any]) -> None:
    atomic_write_json(out / "dial-sweep.json", report)
    atomic_write_bytes(out / "dial-sweep.md", markdown(report).encode())
    atomic_write_bytes(out / "dial-sweep.png", plot(report))


def _point(row: Row, dial: str, default: float) -> dict[str, Any]:
    first = row.runs[0]
    return {"agent": first["agent"]["label"], "value": first["task_options"].get(dial, default),
            "seeds": row.seeds, "episodes": row.episodes, "failures": row.failures,
            **{key: row.stats(key) for key in METRICS}}


def markdown(report: dict[str, Any]) -> str:
    dial = report["dial"]
    lines = [f"# {report['task']}: {dial['name']} sweep", "",
             f"{dial['meaning']} Default {dial['default']:g} (the published task). "
             "Mean ± std across training seeds; episodes are evaluation episodes per seed.", "",
             f"| Agent | {dial['name']} | Seeds | Episodes | Success % | Collisions/km | Return | "
             "Driving score | Failures |", "|---|---|---|---|---|---|---|---|---|"]
    for p in report["points"]:
        cells = [_cell(p[k]["mean"], p[k]["std"], 2) for k in METRICS]
        lines.append(f"| {md_escape(p['agent'])} | {p['value']:g} | {len(p['seeds'])} | "
                     f"{p['episodes'] // len(p['seeds'])} | " + " | ".join(cells)
                     + f" | {p['failures']} |")
    return "\n".join(lines) + "\n"


def plot(report: dict[str, Any]) -> bytes:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, len(PLOTTED), figsize=(5.5 * len(PLOTTED), 4))
    agents = sorted({p["agent"] for p in report["points"]})
    for ax, (key, title) in zip(axes, PLOTTED, strict=True):
        for agent in agents:
            pts = [p for p in report["points"] if p["agent"] == agent and p[key]["mean"]
                   is not None]
            y, low, high = error_bars([p[key] for p in pts])
            ax.errorbar([p["value"] for p in pts], y, yerr=[low, high], marker="o", capsize=3,
                        label=_plot_label(agent))
        ax.axvline(report["dial"]["default"], color="grey", lw=0.8, ls=":")
        ax.set_xlabel(report["dial"]["name"])
        ax.set_title(title)
    axes[0].legend(fontsize=7)
    fig.suptitle(f"{report['task']}: mean and 95 % interval per point (dotted: the published "
                 "task)")
    fig.tight_layout()
    image = _png(fig)
    plt.close(fig)
    return image
