"""``splt-bench leaderboard``: tables, plots and one HTML page from results files.

A row is one thing: one task, one set of task options, one agent configuration (model config,
recipe and agent options, minus the training seed and the settings that do not change the
weights), one dataset sha256 and one evaluation-seed set (:func:`group_key`). Runs that differ only
in training seed form the row, reported as mean ± std (ddof 1) across seeds with a 95 % bootstrap
interval stratified by seed; anything else is another row. Every number is recomputed from the
episodes' raw facts; a file whose summary disagrees is refused (:mod:`splt_bench.harness.results`).

Files are untrusted: output names come from registered task ids only, Markdown and CSV cells are
escaped, and labels reach HTML only through ``html.escape``. The output depends only on the
results (sorted inputs, no timestamps, PNGs without software metadata).
"""

from __future__ import annotations

import base64
import csv
import fnmatch
import functools
import hashlib
import html
import io
import os
import re
import tomllib
from collections import defaultdict
from dataclasses import dataclass, field
from functools import cache
from pathlib import Path
from typing import Any

import numpy as np

from splt_bench.core.errors import ResultsError
from splt_bench.core.io import atomic_write_bytes, dumps_json, sha256_file
from splt_bench.core.resources import data_dir, datasets_dir
from splt_bench.core.versions import SCORING_VERSION
from splt_bench.harness.metrics import across_seeds
from splt_bench.harness.results import load_results
from splt_bench.models.config import RUNTIME_ONLY, SAME_DISTRIBUTION, with_defaults
from splt_bench.models.registry import KINDS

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
EXTRA_COLUMNS = (  # shown for the tasks whose board.toml entry lists them in extra_columns
    ("ego_collisions_per_km", "Ego-caused coll./km", 2),
    ("normalized_score", "Normalised score", 1),
    ("length", "Length", 0),
)
DEFINITIONS = {
    "return": "sum of the task's rewards per episode; an agent failure also pays the task's "
              "event penalty",
    "success_rate": "% of episodes with no failure, no collision and the goal reached (where the "
                    "task has one)",
    "speed": "km driven over simulated time per episode, m/s",
    "route_completion": "% of the route driven (100 at the goal)",
    "driving_score": "route completion x CARLA Leaderboard 1.0 infraction penalty (vehicle "
                     "collision 0.60, red light 0.70, ...); 0 for an agent failure",
    "collisions_per_km": "all collisions (an agent failure counts as one) over all km driven",
    "ego_collisions_per_km": "collisions the ego caused (fault judged on the geometry before "
                             "the step; an agent failure counts as one) over all km driven",
    "infractions_per_km": "all infractions (red light, lane departure, speeding, ...) over all "
                          "km driven",
    "normalized_score": "D4RL's normalised return, 100 (R - R_random) / (R_expert - R_random), "
                        "with D4RL's reference returns (control tasks)",
    "length": "steps per episode (control tasks: 1,000 unless it fell)",
    "optimism_gap": "mean over every decision of (the agent's predicted return - its realised "
                    "counterpart on the agent's declared terms: discount, horizon, bootstrap); "
                    "- for results scored before splt-2, which recorded no per-decision "
                    "predictions",
}


@cache
def board() -> dict[str, Any]:
    """Per-task headline metrics, notes and paper numbers (``leaderboard/board.toml``)."""
    path = data_dir("leaderboard") / "board.toml"
    with open(path, "rb") as f:
        return tomllib.load(f)


CONTROL_BOARD = {"headline": ["normalized_score", "return"], "columns": ["length", "optimism_gap"]}


def task_board(task: str) -> dict[str, Any]:
    """A table's board.toml entry; tables without one get the driving headline, or on control
    tasks (``<task>`` or ``<task>.<dataset>``) board.toml's ``[control]`` entry (by default the
    control columns)."""
    from splt_bench.core.errors import UnknownTaskError
    from splt_bench.tasks.registry import get_spec

    entry = board().get("tasks", {}).get(task)
    if entry is not None:
        return entry
    try:
        control = get_spec(task.partition(".")[0]).is_control
    except UnknownTaskError:
        control = False
    if control:
        return dict(board().get("control", CONTROL_BOARD))
    return {"headline": ["driving_score"]}


def paper_value(task: str, label: str, key: str) -> tuple[str, str] | None:
    """(value as printed, source) of the paper's number for a row label, if it has one. A
    control table ``<task>.<dataset>`` also finds the D4RL entry shared by every version of
    both, ``d4rl.<task>-<dataset>`` without ``-vN`` (``hopper-v2.medium-v1``:
    ``d4rl.hopper-medium``)."""
    paper = board().get("paper", {})
    name, _, dataset = task.partition(".")
    d4rl = f"d4rl.{_unversioned(name)}-{_unversioned(dataset)}" if dataset else ""
    for entry in paper.get(task, paper.get(d4rl, [])):
        if fnmatch.fnmatchcase(label, entry["match"]) and key in entry:
            return str(entry[key]), str(entry.get("source", ""))
    return None


def _unversioned(name: str) -> str:
    return re.sub(r"-v\d+$", "", name)


def group_key(results: dict[str, Any]) -> str:
    """What makes runs one row: all but the training seed, runtime-only settings and those that
    change the weights but not their distribution (the dropout masks' generator, like the CPU a
    run trained on); for a user-labelled agent, the label stands for its parameters and
    config."""
    agent = results["agent"]
    config = dict(agent["config"])
    if config.get("kind") in KINDS and isinstance(config.get("model"), dict):
        # a field a kind gained later, at its default, is the configuration an older run had
        config["model"] = with_defaults(KINDS[config["kind"]].classes()[1], config["model"])
    if isinstance(config.get("train"), dict):
        config["train"] = {k: v for k, v in config["train"].items()
                           if k not in (*RUNTIME_ONLY, *SAME_DISTRIBUTION, "seed")}
    same = {"source": agent["source"], "name": agent["name"], "label": agent["label"]}
    if agent.get("label_source") != "user":
        # a label given with `score --label` names the configuration: its runs (checkpoints of
        # several training seeds, say) may differ in parameters
        same |= {"params": agent["params"], "config": config}
    identity = {"task": results["task"], "task_options": results["task_options"], "agent": same,
                "dataset": (results["dataset"] or {}).get("manifest_sha256"),
                "eval_seeds": results["eval_seeds"], "split": results["seed_split"]}
    return hashlib.sha256(dumps_json(identity, compact=True).encode()).hexdigest()[:8]


@dataclass
class Row:
    label: str
    key: str
    runs: list[dict[str, Any]]
    paths: list[Path] = field(default_factory=list)
    _stats: dict[str, dict[str, float | None]] = field(default_factory=dict, repr=False)

    @property
    def seeds(self) -> list[int | None]:
        return [r["training_seed"] for r in self.runs]

    def stats(self, key: str) -> dict[str, float | None]:
        """One metric across the row's runs, computed once (tables, CSV, plots and the page
        all read it); rows are complete and their runs ordered before the first call."""
        if key not in self._stats:
            self._stats[key] = across_seeds(key, [r["episodes"] for r in self.runs])
        return self._stats[key]

    def value(self, key: str) -> tuple[float | None, float | None]:
        s = self.stats(key)
        return s["mean"], s["std"]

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
            files += sorted(p for p in path.rglob("*.json") if p.is_file())
        elif path.is_file():
            files.append(path)
        else:
            raise ResultsError(f"{path}: no such results file or folder")
    if not files:
        raise ResultsError(f"no results files (*.json) in {', '.join(map(str, paths))}")
    return sorted(set(files))


def headline(task: str) -> list[str]:
    known = {c[0] for c in (*COLUMNS, *EXTRA_COLUMNS)}
    keys = [k for k in task_board(task).get("headline", []) if k in known]
    return keys or ["driving_score"]


def columns(task: str) -> list[tuple[str, str, int]]:
    """The task's columns, headline metrics first; a task whose board.toml entry lists
    ``columns`` (control tasks: no driving metrics) shows only those."""
    first = headline(task)
    if "columns" in task_board(task):
        by_key = {c[0]: c for c in (*COLUMNS, *EXTRA_COLUMNS)}
        keep = [k for k in task_board(task)["columns"] if k in by_key]
        return [by_key[k] for k in first] + [by_key[k] for k in keep if k not in first]
    extra = [c for c in EXTRA_COLUMNS if c[0] in task_board(task).get("extra_columns", [])]
    cols = []
    for c in COLUMNS:                     # extras follow the collision rate they refine
        cols += [c, *extra] if c[0] == "collisions_per_km" else [c]
    by_key = {c[0]: c for c in cols}
    return [by_key[k] for k in first] + [c for c in cols if c[0] not in first]


_RECIPE = re.compile(r"^[a-z0-9]+(?:-[a-z0-9]+)*-v[0-9]+$")


def table_name(results: dict[str, Any]) -> str:
    """The table a results file belongs in: its task, or on control tasks (one table per
    dataset, as D4RL's) ``<task>.<recipe>-v<version>`` of its dataset."""
    from splt_bench.tasks.registry import get_spec

    task = results["task"]["id"]
    dataset = results["dataset"] or {}
    if not get_spec(task).is_control or not dataset.get("id"):
        return task
    recipe = str(dataset["id"]).rpartition("/")[2]
    if not _RECIPE.match(recipe):
        raise ResultsError(f"field 'dataset.id' = {dataset['id']!r} should be <task>/<name>-vN")
    return f"{task}.{recipe}"


@cache
def published_manifest_sha(dataset_id: str) -> str | None:
    """sha256 of ``datasets/<id>/manifest.json``, the published dataset of that id (None: not
    published, or not an id of the form ``<task>/<name>-vN``)."""
    task, _, recipe = dataset_id.partition("/")
    if not (_RECIPE.match(task) and _RECIPE.match(recipe)):
        return None
    path = datasets_dir() / dataset_id / "manifest.json"
    return sha256_file(path) if path.is_file() else None


def data_tag(results: dict[str, Any]) -> str:
    """' (data <sha8>)' where the runs were trained on a dataset of a published id whose
    manifest is not the published one (a regeneration on another kind of CPU, say), so that
    its row never reads as the published data's; '' otherwise."""
    dataset = results["dataset"] or {}
    sha, published = dataset.get("manifest_sha256"), None
    if isinstance(dataset.get("id"), str) and isinstance(sha, str):
        published = published_manifest_sha(dataset["id"])
    return f" (data {sha[:8]})" if published is not None and sha != published else ""


def restrict(results: dict[str, Any], seed_slice: str, where: str) -> dict[str, Any]:
    """The results on evaluation seeds ``A:B`` only (summary recomputed), so that rows scored
    on different numbers of episodes compare on the same ones; every seed must be there."""
    from splt_bench.harness.metrics import summarize
    from splt_bench.harness.score import eval_seeds
    from splt_bench.tasks.registry import get_spec

    seeds = eval_seeds(get_spec(results["task"]["id"]), seed_slice=seed_slice)
    by_seed = {e["seed"]: e for e in results["episodes"]}
    missing = [s for s in seeds if s not in by_seed]
    if missing:
        raise ResultsError(f"{where}: no episodes for evaluation seeds {_seed_ranges(missing)} "
                           f"of --eval-seeds {seed_slice} (it has {_seed_ranges(sorted(by_seed))})")
    episodes = [by_seed[s] for s in seeds]
    return {**results, "episodes": episodes, "eval_seeds": seeds, "summary": summarize(episodes)}


def build_rows(files: list[Path], seed_slice: str | None = None) -> dict[str, list[Row]]:
    """table name (:func:`table_name`) -> rows sorted by the table's headline metric (best
    first), then label. ``seed_slice`` (``A:B``) keeps evaluation seeds A to B - 1 of every
    file (:func:`restrict`); row ids stay those of the whole files."""
    groups: dict[str, dict[str, Row]] = defaultdict(dict)
    for path in files:
        results = load_results(path)
        if results["seed_split"] != "eval":
            raise ResultsError(f"{path}: scored on '{results['seed_split']}' seeds; leaderboard "
                               "tables use evaluation seeds only")
        if not results["complete"]:
            raise ResultsError(f"{path}: an interrupted run (complete: false); re-run its score "
                               "command to finish it")
        try:                                  # task checked against the registry by load_results
            task = table_name(results)
        except ResultsError as e:
            raise ResultsError(f"{path}: {e}") from None
        key = group_key(results)
        if seed_slice is not None:
            results = restrict(results, seed_slice, str(path))
        options = "".join(f" @ {k}={v:g}" for k, v in sorted(results["task_options"].items()))
        label = results["agent"]["label"] + options + data_tag(results)
        row = groups[task].setdefault(key, Row(label, key, []))
        if results["training_seed"] in row.seeds:
            other = row.paths[row.seeds.index(results["training_seed"])]
            raise ResultsError(f"{path}: same run as {other} (agent '{row.label}', training "
                               f"seed {results['training_seed']}); keep one file per seed")
        row.runs.append(results)
        row.paths.append(path)
    tables = {}
    for task, by_key in sorted(groups.items()):
        rows = list(by_key.values())
        for row in rows:
            order = sorted(range(len(row.runs)), key=lambda i: (
                row.seeds[i] is None, row.seeds[i] or 0))
            row.runs, row.paths = [row.runs[i] for i in order], [row.paths[i] for i in order]
        labels = [row.label for row in rows]
        for row in rows:
            if labels.count(row.label) > 1:
                row.label = f"{row.label} #{row.key}"
        rows.sort(key=functools.partial(_order, lead=headline(task)[0]))
        tables[task] = rows
    return tables


def _order(row: Row, lead: str) -> tuple[float, str]:
    """Best headline value first (rows without one last), then label."""
    mean = row.value(lead)[0]
    return (-mean if mean is not None else np.inf, row.label)


# -- escaping -----------------------------------------------------------------------------------

def md_escape(text: str) -> str:
    """A Markdown table cell: one line, pipes escaped, no raw HTML."""
    text = re.sub(r"\s+", " ", str(text))
    text = html.escape(text, quote=False)
    return text.replace("|", "\\|").replace("`", "\\`")


def csv_escape(text: str) -> str:
    """A CSV text cell that spreadsheets will not run as a formula."""
    text = re.sub(r"[\r\n]+", " ", str(text))
    return "'" + text if text[:1] in ("=", "+", "-", "@", "\t") else text


def _cell(mean: float | None, std: float | None, decimals: int) -> str:
    if mean is None:
        return "-"
    text = f"{mean:.{decimals}f}"
    return text if std is None else f"{text} ± {std:.{decimals}f}"


def _with_paper(task: str, row: Row, key: str, decimals: int) -> str:
    text = _cell(*row.value(key), decimals)
    paper = paper_value(task, row.label, key)
    return text if paper is None else f"{text} (paper {paper[0]})"


def _seed_ranges(seeds: list[int]) -> str:
    parts, start = [], None
    for i, s in enumerate(seeds):
        if start is None:
            start = s
        if i + 1 == len(seeds) or seeds[i + 1] != s + 1:
            parts.append(str(start) if start == s else f"{start}-{s}")
            start = None
    return ",".join(parts)


def same_seeds_note(seed_slice: str) -> str:
    """The sentence a table made with ``--eval-seeds A:B`` carries."""
    return (f"Every row is restricted to evaluation seeds {seed_slice} (--eval-seeds "
            f"{seed_slice}): the same episodes for every row, whatever its files hold beyond "
            "them. Row ids are those of the whole-files table.")


def markdown(task: str, rows: list[Row], seed_slice: str | None = None) -> str:
    info = task_board(task)
    cols = columns(task)
    header = ["Agent", "Seeds", "Episodes", *(c[1] for c in cols), "Failures", "Row id"]
    title = f"# {task}" + (" (diagnostic)" if info.get("diagnostic") else "")
    names = ", ".join(h for k, h, _ in cols if k in headline(task))
    lines = [title, "",
             f"Headline: {names}; rows are ordered by {cols[0][1].lower()}. "
             f"Scoring version {SCORING_VERSION}. "
             "Mean over evaluation episodes; with several training seeds, mean ± std across "
             "seeds. Per-km rates are pooled (total count / total km). (paper X) is the SPLT "
             "paper's number for the same method where it has one.", ""]
    if any(data_tag(row.runs[0]) for row in rows):
        lines[-2] += (" A label ending in (data XXXXXXXX) marks runs trained on data of a "
                      "published dataset id whose manifest (sha256 XXXXXXXX...) is not the "
                      "published one: a regeneration that came out different, never pooled "
                      "with runs on the published bytes.")
    if seed_slice is not None:
        lines[-2] += " " + same_seeds_note(seed_slice)
    if info.get("note"):
        lines += [md_escape(info["note"]), ""]
    lines += ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    for row in rows:
        cells = [md_escape(row.label), str(len(row.runs)), str(row.episodes),
                 *(_with_paper(task, row, key, dec) for key, _, dec in cols), str(row.failures),
                 row.key]
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def csv_text(task: str, rows: list[Row]) -> str:
    buf = io.StringIO()
    writer = csv.writer(buf, lineterminator="\n")
    cols = columns(task)
    writer.writerow(["agent", "row_id", "training_seeds", "episodes"]
                    + [f"{key}_{stat}" for key, _, _ in cols
                       for stat in ("mean", "std", "ci95_low", "ci95_high")]
                    + ["failures", "dataset_sha256", "eval_seeds"])
    for row in rows:
        values = []
        for key, _, _ in cols:
            s = row.stats(key)
            values += ["" if s[k] is None else f"{s[k]:.6g}"
                       for k in ("mean", "std", "ci95_low", "ci95_high")]
        seeds = " ".join("-" if s is None else str(s) for s in row.seeds)
        dataset = (row.runs[0]["dataset"] or {}).get("manifest_sha256", "")
        writer.writerow([csv_escape(row.label), row.key, seeds, row.episodes, *values,
                         row.failures, dataset, _seed_ranges(row.runs[0]["eval_seeds"])])
    return buf.getvalue()


def _png(fig) -> bytes:
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=100, metadata={"Software": None})
    return buf.getvalue()


def _plot_label(label: str) -> str:
    return label.replace("$", r"\$")   # no mathtext from labels


def error_bars(stats: list[dict[str, float | None]]
               ) -> tuple[list[float], list[float], list[float]]:
    """(means, lower, upper error-bar lengths) of interval statistics; 0 where one is unknown."""
    means = [s["mean"] if s["mean"] is not None else 0.0 for s in stats]
    lo = [m - s["ci95_low"] if s["ci95_low"] is not None else 0.0
          for m, s in zip(means, stats, strict=True)]
    hi = [s["ci95_high"] - m if s["ci95_high"] is not None else 0.0
          for m, s in zip(means, stats, strict=True)]
    return means, lo, hi


def plots(task: str, rows: list[Row]) -> dict[str, bytes]:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    labels = [_plot_label(row.label) for row in rows]
    shown = [c[0] for c in columns(task)]
    plotted = [k for k in dict.fromkeys([*headline(task), "success_rate", "driving_score",
                                         "optimism_gap"])
               if k in shown and any(row.stats(k)["mean"] is not None for row in rows)][:4]
    fig, axes = plt.subplots(1, len(plotted), figsize=(4 * len(plotted), 0.5 * len(rows) + 2))
    for ax, key in zip(axes, plotted, strict=True):
        header = next(h for k, h, _ in (*COLUMNS, *EXTRA_COLUMNS) if k == key)
        means, lo, hi = error_bars([row.stats(key) for row in rows])
        y = np.arange(len(rows))
        ax.barh(y, means, xerr=[lo, hi], color="#4c72b0", capsize=3)
        ax.set_yticks(y, labels if ax is axes[0] else [""] * len(rows))
        ax.invert_yaxis()
        ax.set_title(header)
    fig.suptitle(f"{task}: mean across training seeds, 95 % stratified bootstrap interval")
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


_STYLE = ("body{font-family:sans-serif;margin:2em}table{border-collapse:collapse;margin:1em 0}"
          "td,th{border:1px solid #ccc;padding:4px 8px;text-align:right}"
          "td:first-child,th:first-child{text-align:left}th.sortable{cursor:pointer}"
          "th.sortable:after{content:' \\2195';color:#999}.paper{color:#777;font-size:85%}"
          ".diag{color:#a60}.prov{font-size:85%;color:#555}img{max-width:100%}")
_SCRIPT = r"""
document.querySelectorAll('table.board').forEach(function (table) {
  table.querySelectorAll('th.sortable').forEach(function (th, i) {
    th.addEventListener('click', function () {
      var col = th.cellIndex, body = table.tBodies[0];
      var asc = th.getAttribute('data-dir') !== 'asc';
      table.querySelectorAll('th').forEach(function (h) { h.removeAttribute('data-dir'); });
      th.setAttribute('data-dir', asc ? 'asc' : 'desc');
      var rows = Array.prototype.slice.call(body.rows);
      rows.sort(function (a, b) {
        var x = a.cells[col].getAttribute('data-v'), y = b.cells[col].getAttribute('data-v');
        var nx = parseFloat(x), ny = parseFloat(y);
        if (isNaN(nx) || isNaN(ny)) { return asc ? (x < y ? -1 : x > y) : (x > y ? -1 : x < y); }
        return asc ? nx - ny : ny - nx;
      });
      rows.forEach(function (r) { body.appendChild(r); });
    });
  });
});
// #sort=<task>:<column index>[:asc] opens the page sorted (a shareable view)
var want = /^#sort=([^:]+):(\d+)(:asc)?$/.exec(decodeURIComponent(location.hash));
if (want) {
  var t = document.querySelector("table.board[data-task='" + want[1] + "']");
  var th = t && t.tHead.rows[0].cells[parseInt(want[2], 10)];
  if (th && th.classList.contains('sortable')) {
    if (!want[3]) { th.setAttribute('data-dir', 'asc'); }
    th.click();
  }
}
"""


def _rel(path: Path, out: Path) -> str:
    return os.path.relpath(path.resolve(), out.resolve()).replace(os.sep, "/")


def html_page(tables: dict[str, list[Row]], images: dict[str, dict[str, bytes]],
              out: Path, seed_slice: str | None = None) -> str:
    esc = html.escape
    parts = ["<!DOCTYPE html><html><head><meta charset='utf-8'><title>splt-bench leaderboard"
             f"</title><style>{_STYLE}</style></head><body>", "<h1>splt-bench leaderboard</h1>",
             f"<p>Scoring version {esc(SCORING_VERSION)}. Click a column header to sort. Values "
             "are the mean over evaluation episodes (with several training seeds: mean ± std "
             "across seeds); hover a cell for its 95 % interval. <span class='paper'>paper "
             "X</span> is the SPLT paper's number for the same method."
             + (f" {esc(same_seeds_note(seed_slice))}" if seed_slice is not None else "")
             + "</p>",
             "<h2>Metrics</h2><table id='definitions'><tr><th>metric</th><th>definition</th>"
             "</tr>"]
    parts += [f"<tr><td>{esc(h)}</td><td style='text-align:left'>{esc(DEFINITIONS[k])}</td></tr>"
              for k, h, _ in (*COLUMNS, *EXTRA_COLUMNS)]
    parts.append("</table>")
    for task, rows in tables.items():
        info, cols = task_board(task), columns(task)
        diag = " <span class='diag'>(diagnostic)</span>" if info.get("diagnostic") else ""
        parts.append(f"<h2 id='{esc(task)}'>{esc(task)}{diag}</h2>")
        if info.get("note"):
            parts.append(f"<p>{esc(info['note'])}</p>")
        parts.append(f"<table class='board' data-task='{esc(task)}'><thead><tr>"
                     "<th class='sortable'>Agent</th><th class='sortable'>Seeds</th>"
                     "<th class='sortable'>Episodes</th>"
                     + "".join(f"<th class='sortable' data-key='{k}'>{esc(h)}</th>"
                               for k, h, _ in cols)
                     + "<th class='sortable'>Failures</th><th>Provenance</th></tr></thead>"
                     "<tbody>")
        for row in rows:
            cells = []
            for key, _, dec in cols:
                s = row.stats(key)
                value = "" if s["mean"] is None else f"{s['mean']:.6g}"
                tip = ("" if s["ci95_low"] is None else
                       f" title='95 % interval [{s['ci95_low']:.{dec}f}, "
                       f"{s['ci95_high']:.{dec}f}]'")
                paper = paper_value(task, row.label, key)
                note = ("" if paper is None else
                        f"<br><span class='paper'>paper {esc(paper[0])} ({esc(paper[1])})</span>")
                cells.append(f"<td data-v='{value}'{tip}>{esc(_cell(s['mean'], s['std'], dec))}"
                             f"{note}</td>")
            first = row.runs[0]
            dataset = first["dataset"]
            prov = [f"row {row.key}"]
            prov.append("no dataset" if dataset is None else
                        f"{esc(dataset['id'])} sha {esc(dataset['manifest_sha256'][:12])}")
            prov.append(f"eval seeds {_seed_ranges(first['eval_seeds'])}")
            versions = sorted({r["splt_bench_version"] for r in row.runs})
            prov.append("splt-bench " + esc(", ".join(versions)))
            links = " ".join(f"<a href='{esc(_rel(p, out))}'>{esc(p.name)}</a>"
                             for p in row.paths)
            parts.append(f"<tr><td data-v='{esc(row.label)}'>{esc(row.label)}</td>"
                         f"<td data-v='{len(row.runs)}'>{len(row.runs)}</td>"
                         f"<td data-v='{row.episodes}'>{row.episodes}</td>{''.join(cells)}"
                         f"<td data-v='{row.failures}'>{row.failures}</td>"
                         f"<td class='prov'>{'; '.join(prov)}<br>{links}</td></tr>")
        parts.append("</tbody></table>")
        for name, data in images[task].items():
            parts.append(f"<p><img alt='{esc(name)}' src='data:image/png;base64,"
                         f"{base64.b64encode(data).decode()}'></p>")
    parts.append(f"<script>{_SCRIPT}</script></body></html>\n")
    return "\n".join(parts)


def publish(paths: list[Path], out: Path, seed_slice: str | None = None
            ) -> dict[str, list[Row]]:
    """Regenerate ``out/tables``, ``out/plots`` and ``out/index.html`` from results files
    (``seed_slice`` A:B: every file restricted to those evaluation seeds)."""
    from splt_bench.tasks.registry import get_spec

    tables = build_rows(collect([Path(p) for p in paths]), seed_slice)
    images = {}
    for task, rows in tables.items():
        spec_id, _, recipe = task.partition(".")
        # a registered id (and a checked recipe name): never a path from file contents
        name = get_spec(spec_id).id + (f".{recipe}" if _RECIPE.match(recipe) else "")
        atomic_write_bytes(out / "tables" / f"{name}.md",
                           markdown(name, rows, seed_slice).encode())
        atomic_write_bytes(out / "tables" / f"{name}.csv", csv_text(name, rows).encode())
        images[name] = plots(name, rows)
        for file, data in images[name].items():
            atomic_write_bytes(out / "plots" / file, data)
    atomic_write_bytes(out / "index.html", html_page(tables, images, out, seed_slice).encode())
    return tables
