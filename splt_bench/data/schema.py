"""The on-disk format: row schema, writer settings and format version.

One row per transition, sorted by (episode_id, step); an episode never spans two shards. Every
shard carries a ``splt_bench`` key in its Arrow schema metadata (format version, dataset id,
shard index, base seed, task spec sha256), so a lone shard still says what it is.
"""

from __future__ import annotations

import hashlib
import json
from pathlib import Path
from typing import Any

import numpy as np
import pyarrow as pa
import pyarrow.parquet as pq

FORMAT_VERSION = "1.0.0"
METADATA_KEY = b"splt_bench"
MANIFEST = "manifest.json"
EPISODES = "episodes.parquet"
STATS = "stats.json"
PROGRESS = "progress.json"
PROGRESS_ROWS = ".progress"      # finished shards' episode rows, until the manifest

# Fixed writer settings: with the same pyarrow version, the same table gives the same bytes.
WRITE_OPTIONS: dict[str, Any] = dict(compression="zstd", compression_level=3, use_dictionary=False,
                                     write_statistics=True, row_group_size=1 << 16,
                                     data_page_version="2.0", store_schema=True)


def shard_name(index: int) -> str:
    return f"data/train-{index:05d}.parquet"


def _vectors(values: np.ndarray) -> pa.FixedSizeListArray:
    values = np.ascontiguousarray(values, np.float32)
    return pa.FixedSizeListArray.from_arrays(pa.array(values.reshape(-1)), values.shape[1])


def transitions_table(columns: dict[str, np.ndarray], metadata: dict[str, Any],
                      field_metadata: dict[str, dict[str, str]] | None = None) -> pa.Table:
    """Build a shard table from flat per-row arrays (observation etc. are 2-D);
    ``field_metadata`` is per-column Arrow field metadata (new task versions: names, units and
    meanings)."""
    fields = {
        "episode_id": pa.array(columns["episode_id"], pa.int64()),
        "step": pa.array(columns["step"], pa.int32()),
        "observation": _vectors(columns["observation"]),
        "action": _vectors(columns["action"]),
        "reward": pa.array(columns["reward"], pa.float32()),
        "terminated": pa.array(columns["terminated"], pa.bool_()),
        "truncated": pa.array(columns["truncated"], pa.bool_()),
        "next_observation": _vectors(columns["next_observation"]),
    }
    for name in sorted(k for k in columns if k not in fields):
        fields[name] = pa.array(columns[name])
    table = pa.Table.from_arrays(list(fields.values()), names=list(fields))
    if field_metadata:
        table = pa.Table.from_arrays(table.columns, schema=pa.schema(
            [f.with_metadata(field_metadata[f.name]) if f.name in field_metadata else f
             for f in table.schema]))
    return table.replace_schema_metadata({METADATA_KEY: json.dumps(metadata, sort_keys=True)})


def rows_table(rows: list[dict[str, Any]]) -> pa.Table:
    """A table from equal-keyed dicts (the episode table), columns in sorted order."""
    names = sorted(rows[0])
    return pa.Table.from_arrays([pa.array([row[n] for row in rows]) for n in names], names=names)


def write_table(table: pa.Table, path: Path) -> None:
    pq.write_table(table, path, **WRITE_OPTIONS)


def content_sha256(table: pa.Table) -> str:
    """A hash of the decoded values in row order: unchanged by a pyarrow upgrade."""
    h = hashlib.sha256()
    for name in table.column_names:
        h.update(name.encode())
        column = table.column(name).combine_chunks()
        if pa.types.is_fixed_size_list(column.type):
            column = column.flatten()
        h.update(np.ascontiguousarray(column.to_numpy(zero_copy_only=False)).tobytes())
    return h.hexdigest()
