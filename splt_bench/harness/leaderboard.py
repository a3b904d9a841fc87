"""``splt-bench leaderboard``: tables, plots and one HTML page from results files.

Results of the same agent label that differ only in training seed form one row, reported as the
mean +- std (ddof 1) across seeds of each run's mean, like the paper's tables; a single run shows
its mean. The output depends only on the results (sorted inputs, no timestamps, PNGs without
software metadata), so the same results give the same files.
"""

from __future__ import annotations

import base64
import csv
import html
import io
from collections import defaultdict
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from splt_bench.errors import ResultsError
from splt_bench.harness.results import load_results
from splt_bench.io import atomic_write_bytes

COLUMNS = (  # (summary key, header, decimals)
    ("return", "Return", 1),
    ("success_rate", "Success %", 1),
    ("speed", "Speed m/s", 2),
    ("route_completion", "Completion %", 1),
    ("driving_score", "Driving score", 1),
    ("collisions_per_km", "Collisions/km", 2),
    ("infractions_per_km", "Infractions/km", 2),
    ("optimism_gap", "Optimism gap", 1),
)
PLOTTED = ("return", "success_rate", "driving_score", "optimism_gap")


@dataclass
class Row:
    label: str
    runs: list[dict[str, Any]]

    @property
    def seeds(self) -> list[int | None]:
        return [r["training_seed"] for r in self.runs]

    def value(self, key: str) -> tuple[float | None, float | None]:
        means = [r["summary"][key]["mean"] for r in self.runs]
        means = [m for m in means if m is not None]
        if not means:
            return None, None
        if len(means) == 1:
            return float(means[0]), None
        return float(np.mean(means)), float(np.std(means, ddof=1))

    @property
    def episodes(self) -> int:
        return sum(len(r["episodes"]) for r in self.runs)

    @property
    def failures(self) -> int:
        return sum(r["summary"]["failures"]["count"] for r in self.runs)


def collect(paths: list[Path]) -> list[Path]:
    files: list[Path] = []
    for path in paths:
        if path.is_dir():
            files += sorted(path.rglob("*.json"))
        elif path.is_file():
            files.append(path)
        else:
            raise ResultsError(f"{path}: no such results file or folder")
    if not files:
        raise ResultsError(f"no results files (*.json) in {', '.join(map(str, paths))}")
    return sorted(set(files))


def build_rows(files: list[Path]) -> dict[str, list[Row]]:
    """task id -> rows sorted by mean return (best first), then label."""
    groups: dict[str, dict[str, list[dict[str, Any]]]] = defaultdict(lambda: defaultdict(list))
    for path in files:
        results = load_results(path)
        if results.get("seed_split", "eval") != "eval":
            raise ResultsError(f"{path}: scored on '{results['seed_split']}' seeds; leaderboard "
                               "tables use evaluation seeds only")
        groups[results["task"]["id"]][results["agent"]["label"]].append(results)
    tables = {}
    for task, by_label in sorted(groups.items()):
        for label, runs in by_label.items():
            seeds = [r["training_seed"] for r in runs]
            if len(seeds) != len(set(seeds)):
                raise ResultsError(f"task {task}: agent '{label}' has several results for "
                                   f"training seed {seeds}; keep one file per seed")
            runs.sort(key=lambda r: (r["training_seed"] is None, r["training_seed"] or 0))
        rows = [Row(label, runs) for label, runs in by_label.items()]
        rows.sort(key=lambda row: (-(row.value("return")[0] or -np.inf), row.label))
        tables[task] = rows
    return tables


def _cell(mean: float | None, std: float | None, decimals: int) -> str:
    if mean is None:
        return "-"
    text = f"{mean:.{decimals}f}"
    return text if std is None else f"{text} ± {std:.{decimals}f}"


def markdown(task: str, rows: list[Row]) -> str:
    header = ["Agent", "Seeds", "Episodes", *(c[1] for c in COLUMNS), "Failures"]
    lines = [f"# {task}", "",
             "Mean over evaluation episodes; with several training seeds, mean ± std across "
             "seeds. Per-km rates are pooled (total count / total km).", "",
             "| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    for row in rows:
        cells = [row.label, str(len(row.runs)), str(row.episodes),
                 *(_cell(*row.value(key), dec) for key, _, dec in COLUMNS), str(row.failures)]
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def csv_text(rows: list[Row]) -> str:
    buf = io.StringIO()
    writer = csv.writer(buf, lineterminator="\n")
    writer.writerow(["agent", "training_seeds", "episodes"]
                    + [f"{key}_{stat}" for key, _, _ in COLUMNS for stat in ("mean", "std")]
                    + ["failures"])
    for row in rows:
        values = []
        for key, _, _ in COLUMNS:
            mean, std = row.value(key)
            values += ["" if mean is None else f"{mean:.6g}", "" if std is None else f"{std:.6g}"]
        seeds = " ".join("-" if s is None else str(s) for s in row.seeds)
        writer.writerow([row.label, seeds, row.episodes, *values, row.failures])
    return buf.getvalue()


def _png(fig) -> bytes:
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=100, metadata={"Software": None})
    return buf.getvalue()


def plots(task: str, rows: list[Row]) -> dict[str, bytes]:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    labels = [row.label for row in rows]
    fig, axes = plt.subplots(1, len(PLOTTED), figsize=(4 * len(PLOTTED), 0.5 * len(rows) + 2))
    for ax, key in zip(axes, PLOTTED, strict=True):
        header = next(h for k, h, _ in COLUMNS if k == key)
        means = [row.value(key)[0] for row in rows]
        errs = [row.value(key)[1] or 0.0 for row in rows]
        y = np.arange(len(rows))
        ax.barh(y, [m if m is not None else 0.0 for m in means], xerr=errs, color="#4c72b0",
                capsize=3)
        ax.set_yticks(y, labels if ax is axes[0] else [""] * len(rows))
        ax.invert_yaxis()
        ax.set_title(header)
    fig.suptitle(f"{task}: mean ± std across training seeds")
    fig.tight_layout()
    metrics = _png(fig)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(8, 0.5 * len(rows) + 2))
    data = [[e["return"] for r in row.runs for e in r["episodes"]] for row in rows]
    ax.boxplot(data, orientation="horizontal", tick_labels=labels)
    ax.invert_yaxis()
    ax.set_xlabel("episode return")
    ax.set_title(f"{task}: return distribution per agent (all evaluation episodes)")
    fig.tight_layout()
    returns = _png(fig)
    plt.close(fig)
    return {f"{task}-metrics.png": metrics, f"{task}-returns.png": returns}


def html_page(tables: dict[str, list[Row]], images: dict[str, dict[str, bytes]]) -> str:
    parts = ["<!DOCTYPE html><html><head><meta charset='utf-8'><title>splt-bench leaderboard"
             "</title><style>body{font-family:sans-serif;margin:2em}table{border-collapse:"
             "collapse}td,th{border:1px solid #ccc;padding:4px 8px;text-align:right}"
             "td:first-child{text-align:left}img{max-width:100%}</style></head><body>",
             "<h1>splt-bench leaderboard</h1>"]
    for task, rows in tables.items():
        parts.append(f"<h2>{html.escape(task)}</h2><table><tr><th>Agent</th><th>Seeds</th>"
                     "<th>Episodes</th>" + "".join(f"<th>{h}</th>" for _, h, _ in COLUMNS)
                     + "<th>Failures</th></tr>")
        for row in rows:
            cells = "".join(f"<td>{_cell(*row.value(k), d)}</td>" for k, _, d in COLUMNS)
            parts.append(f"<tr><td>{html.escape(row.label)}</td><td>{len(row.runs)}</td>"
                         f"<td>{row.episodes}</td>{cells}<td>{row.failures}</td></tr>")
        parts.append("</table>")
        for name, data in images[task].items():
            parts.append(f"<p><img alt='{html.escape(name)}' src='data:image/png;base64,"
                         f"{base64.b64encode(data).decode()}'></p>")
    parts.append("</body></html>\n")
    return "\n".join(parts)


def publish(paths: list[Path], out: Path) -> dict[str, list[Row]]:
    """Regenerate ``out/tables``, ``out/plots`` and ``out/index.html`` from results files."""
    tables = build_rows(collect([Path(p) for p in paths]))
    images = {}
    for task, rows in tables.items():
        atomic_write_bytes(out / "tables" / f"{task}.md", markdown(task, rows).encode())
        atomic_write_bytes(out / "tables" / f"{task}.csv", csv_text(rows).encode())
        images[task] = plots(task, rows)
        for name, data in images[task].items():
            atomic_write_bytes(out / "plots" / name, data)
    atomic_write_bytes(out / "index.html", html_page(tables, images).encode())
    return tables
