"""Planner traces: ``score --trace`` writes one row per decision into a Parquet file beside the
results JSON (``<results>.trace.parquet``), and the results name it with its sha256.

Columns: ``episode`` (index into the results' episodes), ``seed``, ``step``, ``predicted`` (the
agent's predicted return, NaN where it gave none), ``realised`` (its counterpart on the agent's
declared terms, see :func:`splt_bench.rollout.realised_returns`), then one float column
per name the agent put in its ``trace`` (NaN where it gave none). What the built-in planners
trace:

* SPLT: ``chosen_min``, ``chosen_max``, ``chosen_mean`` (the chosen policy latent's return over
  world latents), ``world_spread`` (chosen max - min), ``best_min``, ``best_max``, ``best_mean``
  (the best row under each aggregation), ``min_max_disagree`` (1 where the min and max planners
  would take different first actions);
* TT: ``beam_value`` (the chosen beam's value) and ``beam_spread`` (best - worst kept beam);
* DT: ``target`` (the return-to-go it conditions on).

A trace file is untrusted input like any other: reading one checks its hash against the results,
its columns and types, and that its rows belong to the results' episodes.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import pyarrow as pa
import pyarrow.parquet as pq

from splt_bench.core.agents import MAX_TRACE_COLUMNS, PredictionTerms, trace_name
from splt_bench.core.errors import ResultsError
from splt_bench.core.io import atomic_write, sha256_file
from splt_bench.rollout import EpisodeRecord

FIXED = ("episode", "seed", "step", "predicted", "realised")


def trace_path(results_path: Path) -> Path:
    path = Path(results_path)
    return path.with_name(f"{path.stem}.trace.parquet")


def trace_table(records: list[EpisodeRecord], terms: PredictionTerms) -> pa.Table:
    """One row per decision of every episode."""
    names = sorted({name for r in records for name in r.trace})
    parts: dict[str, list[np.ndarray]] = {name: [] for name in (*FIXED, *names)}
    for k, r in enumerate(records):
        T = r.length
        predicted = r.predictions if r.predictions is not None else np.full(T, np.nan)
        parts["episode"].append(np.full(T, k, np.int32))
        parts["seed"].append(np.full(T, r.seed, np.int64))
        parts["step"].append(np.arange(T, dtype=np.int32))
        parts["predicted"].append(np.asarray(predicted, np.float64))
        parts["realised"].append(r.realised(terms))
        for name in names:
            parts[name].append(np.asarray(r.trace.get(name, np.full(T, np.nan)), np.float64))
    return pa.table({name: np.concatenate(cols) if cols else np.zeros(0)
                     for name, cols in parts.items()})


def write_trace(path: Path, records: list[EpisodeRecord], terms: PredictionTerms
                ) -> dict[str, Any]:
    """Write the trace file (atomically); returns the results' ``trace_file`` entry."""
    table = trace_table(records, terms)
    atomic_write(path, lambda tmp: pq.write_table(table, tmp, compression="zstd"))
    return {"name": Path(path).name, "sha256": sha256_file(path), "rows": table.num_rows}


def read_trace(results_path: Path, results: dict[str, Any]) -> dict[str, np.ndarray] | None:
    """The trace of a loaded results file as columns, or None when it has none."""
    entry = results.get("trace_file")
    if entry is None:
        return None
    name = entry.get("name") if isinstance(entry, dict) else None
    if name != trace_path(Path(results_path).name).name:
        raise ResultsError(f"{results_path}: field 'trace_file.name' = {str(name)[:80]!r} should "
                           f"be {trace_path(Path(results_path).name).name!r}")
    path = trace_path(results_path)
    if not path.is_file():
        raise ResultsError(f"{path}: trace file not found (named by {results_path})")
    if sha256_file(path) != entry.get("sha256"):
        raise ResultsError(f"{path}: sha256 does not match field 'trace_file.sha256' of "
                           f"{results_path}")
    try:
        table = pq.read_table(path)
    except (pa.ArrowException, OSError) as e:
        raise ResultsError(f"{path}: not a readable Parquet file ({type(e).__name__})") from None
    columns = table.column_names
    extra = [c for c in columns if c not in FIXED]
    if tuple(columns[:len(FIXED)]) != FIXED or len(extra) > MAX_TRACE_COLUMNS:
        raise ResultsError(f"{path}: columns {columns[:8]} should start with {list(FIXED)}")
    out: dict[str, np.ndarray] = {}
    for name in columns:
        if name in extra:
            try:
                trace_name(name)
            except ValueError as e:
                raise ResultsError(f"{path}: {e}") from None
        kind = table.schema.field(name).type
        if not (pa.types.is_integer(kind) or pa.types.is_floating(kind)):
            raise ResultsError(f"{path}: column {name!r} is {kind}, expected numbers")
        out[name] = table.column(name).to_numpy(zero_copy_only=False)
    episodes = results["episodes"]
    ep = out["episode"]
    if len(ep) and (ep.min() < 0 or ep.max() >= len(episodes)):
        raise ResultsError(f"{path}: column 'episode' leaves [0, {len(episodes)})")
    seeds = np.array([e["seed"] for e in episodes], np.int64)
    lengths = np.array([e["length"] for e in episodes], np.int64)
    if len(ep) and (np.any(seeds[ep] != out["seed"]) or np.any(out["step"] < 0)
                    or np.any(out["step"] >= lengths[ep])):
        raise ResultsError(f"{path}: rows whose seed or step do not match their episode in "
                           f"{results_path}")
    return out
