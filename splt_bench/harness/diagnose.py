"""``splt-bench diagnose RESULTS...``: what the planners predicted and what happened.

Per results file: the agent's prediction terms, decisions with a prediction, mean predicted and
realised return and the calibrated optimism gap (:mod:`splt_bench.harness.metrics`), and the
pooled means of its trace (SPLT: world-latent spread of the chosen plan, min/max disagreement
rate, ...). With ``--out DIR`` it also writes ``diagnose.md`` and ``diagnose.png``: a calibration
plot (predicted vs realised, in deciles of the prediction, from the trace file when there is
one, else one point per episode), the gap against the decision's step, and the distribution of
the planner's spread (``world_spread`` for SPLT, ``beam_spread`` for TT) where traced.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from splt_bench.core.io import atomic_write_bytes
from splt_bench.harness.leaderboard import collect, md_escape
from splt_bench.harness.results import load_results
from splt_bench.harness.trace import read_trace

SPREADS = ("world_spread", "beam_spread")     # the trace columns drawn as distributions
BINS = 10


def _label(results: dict[str, Any]) -> str:
    label = results["agent"]["label"]
    options = results.get("task_options") or {}
    suffix = "".join(f" @ {k}={v:g}" for k, v in sorted(options.items()))
    return f"{label}{suffix}" + (f" s{results['training_seed']}"
                                 if results.get("training_seed") is not None else "")


def load(paths: list[Path]) -> list[dict[str, Any]]:
    """Each results file with its trace columns (``rows``, None without a trace file)."""
    out = []
    for path in paths:
        results = load_results(path)
        out.append({"path": str(path), "label": _label(results), "results": results,
                    "rows": read_trace(path, results)})
    return out


def row(item: dict[str, Any]) -> dict[str, Any]:
    """The table row of one results file."""
    results = item["results"]
    eps = results["episodes"]
    known = [e["prediction"] for e in eps if e["prediction"] is not None]
    n = sum(p["decisions"] for p in known)
    s = results["summary"]
    return {"label": item["label"], "task": results["task"]["id"], "episodes": len(eps),
            "terms": results.get("prediction_terms"), "decisions": n,
            "predicted": sum(p["decisions"] * p["predicted_mean"] for p in known) / n if n
            else None,
            "realised": sum(p["decisions"] * p["realised_mean"] for p in known) / n if n
            else None,
            "gap": s["optimism_gap"], "success": s["success_rate"]["mean"],
            "trace": {k: v["mean"] for k, v in s.get("trace", {}).items()},
            "traced": item["rows"] is not None}


def _terms(terms: dict[str, Any] | None) -> str:
    if terms is None:
        return "-"
    horizon = "end" if terms["horizon"] is None else f"h={terms['horizon']}"
    return f"γ={terms['discount']:g}, {horizon}" + (", +V" if terms["bootstrap"] else "")


def _num(x: float | None, dec: int = 2) -> str:
    return "-" if x is None else f"{x:.{dec}f}"


def markdown(rows: list[dict[str, Any]]) -> str:
    names = sorted({k for r in rows for k in r["trace"]})
    head = ["agent", "task", "episodes", "prediction terms", "decisions", "predicted",
            "realised", "optimism gap [95% CI]", "success %", *names]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for r in rows:
        g = r["gap"]
        gap = "-" if g["mean"] is None else (
            f"{g['mean']:.2f} [{_num(g['ci95_low'])}, {_num(g['ci95_high'])}]")
        cells = [md_escape(r["label"]), r["task"], str(r["episodes"]),
                 _terms(r["terms"]), str(r["decisions"]), _num(r["predicted"]),
                 _num(r["realised"]), gap, _num(r["success"], 1),
                 *[_num(r["trace"].get(k), 3) for k in names]]
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def _calibration(item: dict[str, Any]) -> tuple[np.ndarray, np.ndarray]:
    """(mean predicted, mean realised) per decile of the prediction."""
    rows = item["rows"]
    if rows is not None:
        ok = np.isfinite(rows["predicted"])
        pred, real = rows["predicted"][ok], rows["realised"][ok]
    else:
        known = [e["prediction"] for e in item["results"]["episodes"]
                 if e["prediction"] is not None]
        pred = np.array([p["predicted_mean"] for p in known])
        real = np.array([p["realised_mean"] for p in known])
    if len(pred) == 0:
        return pred, real
    order = np.argsort(pred, kind="stable")
    chunks = np.array_split(order, min(BINS, len(order)))
    return (np.array([pred[c].mean() for c in chunks]),
            np.array([real[c].mean() for c in chunks]))


def plot(items: list[dict[str, Any]]) -> bytes:
    import io

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 3, figsize=(15, 4.5))
    lo, hi = np.inf, -np.inf
    for item in items:
        x, y = _calibration(item)
        if len(x):
            axes[0].plot(x, y, "o-", label=item["label"], ms=4)
            lo, hi = min(lo, x.min(), y.min()), max(hi, x.max(), y.max())
        rows = item["rows"]
        if rows is not None and np.isfinite(rows["predicted"]).any():
            ok = np.isfinite(rows["predicted"])
            steps, gap = rows["step"][ok], (rows["predicted"] - rows["realised"])[ok]
            t = np.unique(steps)
            axes[1].plot(t, [gap[steps == s].mean() for s in t], label=item["label"])
        for name in SPREADS:
            if rows is not None and name in rows:
                v = rows[name][np.isfinite(rows[name])]
                axes[2].hist(v, bins=40, histtype="step", label=f"{item['label']} ({name})")
    if np.isfinite(lo):
        axes[0].plot([lo, hi], [lo, hi], "k--", lw=1, label="calibrated")
    axes[0].set(title="calibration (deciles of the prediction)", xlabel="predicted",
                ylabel="realised on the agent's terms")
    axes[1].axhline(0, color="k", lw=1)
    axes[1].set(title="optimism gap by decision step (traced runs)", xlabel="step",
                ylabel="predicted - realised")
    axes[2].set(title="planner spread per decision (traced runs)", xlabel="return units",
                ylabel="decisions")
    for ax in axes:
        if ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize=7)
    fig.tight_layout()
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=110, metadata={"Software": None})
    plt.close(fig)
    return buf.getvalue()


def diagnose(paths: list[Path], out: Path | None = None) -> list[dict[str, Any]]:
    """The table rows; with ``out``, also diagnose.md and diagnose.png there."""
    items = load(collect(paths))
    rows = [row(item) for item in items]
    if out is not None:
        atomic_write_bytes(Path(out) / "diagnose.md", markdown(rows).encode())
        atomic_write_bytes(Path(out) / "diagnose.png", plot(items))
    return rows
