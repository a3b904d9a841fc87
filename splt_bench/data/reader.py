"""``splt_bench.data.load(DIR)``: verified access to a generated dataset.

Opening a dataset checks the manifest's format version and every shard's sha256 and schema
metadata; any mismatch is a :class:`~splt_bench.core.errors.DatasetError` naming the file.
"""

from __future__ import annotations

import contextlib
import json
import re
from dataclasses import asdict, dataclass
from functools import cached_property
from pathlib import Path
from typing import Any

import numpy as np
import pyarrow as pa
import pyarrow.parquet as pq

from splt_bench.core.errors import DatasetError
from splt_bench.core.io import atomic_write_json, read_json, sha256_file
from splt_bench.data import schema

STD_FLOOR = 1e-6


@dataclass(frozen=True)
class Episode:
    """One episode, Minari-style: T + 1 observations, T actions and rewards."""

    episode_id: int
    seed: int
    observations: np.ndarray   # (T + 1, obs_dim)
    actions: np.ndarray        # (T, action_dim)
    rewards: np.ndarray        # (T,)
    terminated: bool
    truncated: bool


@dataclass(frozen=True)
class DatasetStats:
    """Per-dimension means and stds for normalisation (std floored at 1e-6)."""

    gamma: float
    obs_mean: np.ndarray
    obs_std: np.ndarray
    act_mean: np.ndarray
    act_std: np.ndarray
    reward_mean: float
    reward_std: float
    delta_mean: np.ndarray      # next_obs - obs over non-terminal steps
    delta_std: np.ndarray
    return_mean: float          # discounted return-to-go including r_t (DT)
    return_std: float
    value_mean: float           # discounted return of s_{t+1}, excluding r_t (SPLT, TT)
    value_std: float

    def to_json(self) -> dict[str, Any]:
        return {k: (v.tolist() if isinstance(v, np.ndarray) else v)
                for k, v in asdict(self).items()}

    @classmethod
    def from_json(cls, d: dict[str, Any]) -> DatasetStats:
        return cls(**{k: (np.asarray(v, np.float64) if isinstance(v, list) else v)
                      for k, v in d.items()})


def _major(version: str) -> int:
    return int(str(version).split(".")[0])


def _check_format(path: Path, found: Any) -> None:
    expected = schema.FORMAT_VERSION
    if not isinstance(found, str) or not found[:1].isdigit():
        raise DatasetError(f"{path}: field 'format_version' = {found!r} is not a version")
    if _major(found) > _major(expected):
        raise DatasetError(f"{path}: format_version {found} is newer than this splt-bench reads "
                           f"({expected}); upgrade splt-bench")
    if _major(found) < _major(expected):
        raise DatasetError(f"{path}: format_version {found} is older than this splt-bench reads "
                           f"({expected}); regenerate it with `splt-bench generate`")


class OfflineDataset:
    def __init__(self, path: Path, manifest: dict[str, Any]) -> None:
        self.path, self.manifest = path, manifest
        self.sha256 = sha256_file(path / schema.MANIFEST)

    @property
    def dataset_id(self) -> str:
        return self.manifest["dataset_id"]

    @property
    def task_id(self) -> str:
        return self.manifest["task"]["id"]

    @classmethod
    def open(cls, path: Path, verify: bool = True) -> OfflineDataset:
        path = Path(path)
        manifest_path = path / schema.MANIFEST
        if not manifest_path.exists():
            hint = (" (generation was interrupted: re-run the same `splt-bench generate` to "
                    "resume)" if (path / schema.PROGRESS).exists() else "")
            raise DatasetError(f"{path}: no {schema.MANIFEST}, not a finished dataset{hint}")
        manifest = read_json(manifest_path, "dataset manifest")
        if not isinstance(manifest, dict):
            raise DatasetError(f"{manifest_path}: a manifest is a JSON object")
        _check_format(manifest_path, manifest.get("format_version"))
        check_manifest(manifest, manifest_path)
        dataset = cls(path, manifest)
        if verify:
            dataset.verify()
        return dataset

    def verify(self) -> None:
        """Every file's sha256, then each shard's rows, episodes and episode ids, and the
        episode table's ids and seeds, against the manifest."""
        files = [(s["path"], s["sha256"]) for s in self.manifest["shards"]]
        files.append((self.manifest["episodes_table"]["path"],
                      self.manifest["episodes_table"]["sha256"]))
        for rel, expected in files:
            path = self.path / rel
            if not path.exists():
                raise DatasetError(f"{path}: shard listed in the manifest is missing")
            found = sha256_file(path)
            if found != expected:
                raise DatasetError(f"{path}: sha256 {found[:12]}... does not match the manifest "
                                   f"({expected[:12]}...): corrupt or modified file")
        for shard in self.manifest["shards"]:
            path = self.path / shard["path"]
            meta = pq.read_schema(path).metadata or {}
            if schema.METADATA_KEY not in meta:
                raise DatasetError(f"{path}: no '{schema.METADATA_KEY.decode()}' schema metadata")
            _check_format(path, json.loads(meta[schema.METADATA_KEY]).get("format_version"))
            ids = self._read(shard["path"], ["episode_id"]).column("episode_id").to_numpy()
            first, n = shard["first_episode_id"], shard["episodes"]
            starts = np.flatnonzero(np.diff(ids, prepend=first - 1))
            if len(ids) != shard["rows"]:
                raise DatasetError(f"{path}: {len(ids)} rows, the manifest says {shard['rows']}")
            if not np.array_equal(ids[starts], np.arange(first, first + n)) or np.any(
                    np.diff(ids) < 0):
                raise DatasetError(f"{path}: episode ids are not {first}..{first + n - 1} in "
                                   "order (a shard swapped, cut or from another dataset)")
        table = self._read(self.manifest["episodes_table"]["path"], ["episode_id", "seed"])
        total = self.manifest["totals"]["episodes"]
        if not np.array_equal(table.column("episode_id").to_numpy(), np.arange(total)):
            raise DatasetError(f"{self.path / schema.EPISODES}: episode ids are not 0.."
                               f"{total - 1} in order")
        if table.column("seed").to_numpy().tolist() != self.manifest["episode_seeds"]:
            raise DatasetError(f"{self.path / schema.EPISODES}: episode seeds do not match the "
                               "manifest's episode_seeds")

    def _read(self, rel: str, columns: list[str] | None = None) -> pa.Table:
        path = self.path / rel
        try:
            return pq.read_table(path, columns=columns)
        except (OSError, pa.ArrowException) as e:
            raise DatasetError(f"{path}: unreadable parquet ({e})") from None

    @cached_property
    def table(self) -> pa.Table:
        """All transitions, sorted by (episode_id, step)."""
        return pa.concat_tables([self._read(s["path"]) for s in self.manifest["shards"]])

    @cached_property
    def episode_table(self) -> pa.Table:
        return self._read(self.manifest["episodes_table"]["path"])

    def column(self, name: str) -> np.ndarray:
        column = self.table.column(name).combine_chunks()
        if pa.types.is_fixed_size_list(column.type):
            return column.flatten().to_numpy().reshape(len(column), column.type.list_size)
        return column.to_numpy(zero_copy_only=False)

    @cached_property
    def _bounds(self) -> np.ndarray:
        ends = np.flatnonzero(self.column("terminated") | self.column("truncated")) + 1
        return np.concatenate([[0], ends])

    def episodes(self) -> list[Episode]:
        obs, act, rew = self.column("observation"), self.column("action"), self.column("reward")
        nxt, term = self.column("next_observation"), self.column("terminated")
        ids, seeds = self.column("episode_id"), self.episode_table.column("seed").to_numpy()
        out = []
        for k, (a, b) in enumerate(zip(self._bounds[:-1], self._bounds[1:], strict=True)):
            out.append(Episode(int(ids[a]), int(seeds[k]),
                               np.concatenate([obs[a:b], nxt[b - 1:b]]), act[a:b], rew[a:b],
                               bool(term[b - 1]), not bool(term[b - 1])))
        return out

    def discounted(self, gamma: float) -> tuple[np.ndarray, np.ndarray]:
        """(returns-to-go including r_t, values = return of s_{t+1}) per row, within episodes."""
        rew = self.column("reward").astype(np.float64)
        starts, ends = self._bounds[:-1], self._bounds[1:]
        # step backwards through time, all episodes at once
        rtg = np.zeros_like(rew)
        acc = np.zeros(len(starts))
        for k in range(int((ends - starts).max()) if len(starts) else 0):
            rows = ends - 1 - k
            alive = rows >= starts
            acc = np.where(alive, rew[np.where(alive, rows, 0)] + gamma * acc, 0.0)
            rtg[rows[alive]] = acc[alive]
        values = (rtg - rew) / gamma
        return rtg, values

    def windows(self, length: int, gamma: float = 0.99) -> dict[str, np.ndarray]:
        """Every window of ``length`` steps starting at each step of each episode.

        Arrays are (W, length, ...); steps past the episode end are zero with ``mask`` 0.
        """
        obs, act = self.column("observation"), self.column("action")
        nxt, rew = self.column("next_observation"), self.column("reward")
        term = self.column("terminated")
        rtg, values = self.discounted(gamma)
        n = len(rew)
        starts = np.arange(n)
        ends = self._bounds[np.searchsorted(self._bounds, starts, side="right")]
        idx = starts[:, None] + np.arange(length)[None, :]
        mask = idx < ends[:, None]
        idx = np.where(mask, idx, 0)

        def take(x: np.ndarray) -> np.ndarray:
            got = x[idx]
            return np.where(mask.reshape(mask.shape + (1,) * (got.ndim - 2)), got, 0).astype(
                np.float32)

        return {"observations": take(obs), "actions": take(act), "rewards": take(rew),
                "next_observations": take(nxt), "returns": take(rtg), "values": take(values),
                "terminals": take(term.astype(np.float32)), "mask": mask.astype(np.float32)}

    def stats(self, gamma: float = 0.99) -> DatasetStats:
        return compute_stats(self, gamma)


def compute_stats(dataset: OfflineDataset, gamma: float = 0.99) -> DatasetStats:
    """Normalisation statistics, always computed from the (verified) shards.

    They are also written to ``stats.json`` for people to read, but never read back: anyone can
    edit that file together with its key, so training does not trust it.
    """
    cache = dataset.path / schema.STATS
    key = f"{gamma:g}"
    cached: dict[str, Any] = {}
    if cache.exists():
        with contextlib.suppress(Exception):
            found = json.loads(cache.read_text())
            if isinstance(found, dict) and found.get("manifest_sha256") == dataset.sha256:
                cached = {k: v for k, v in found.get("gamma", {}).items() if k != key}
    obs, act = dataset.column("observation"), dataset.column("action")
    nxt, rew = dataset.column("next_observation"), dataset.column("reward")
    keep = ~dataset.column("terminated")
    delta = (nxt - obs)[keep].astype(np.float64)
    rtg, values = dataset.discounted(gamma)

    def ms(x: np.ndarray) -> tuple[Any, Any]:
        x = np.asarray(x, np.float64)
        return x.mean(0), np.maximum(x.std(0), STD_FLOOR)

    stats = DatasetStats(gamma, *ms(obs), *ms(act), *map(float, ms(rew)), *ms(delta),
                         *map(float, ms(rtg)), *map(float, ms(values)))
    cached = {"manifest_sha256": dataset.sha256,
              "gamma": dict(sorted({**cached, key: stats.to_json()}.items()))}
    with contextlib.suppress(OSError):   # a read-only folder: recomputed next time
        atomic_write_json(cache, cached)
    return stats


_HEX64 = re.compile(r"^[0-9a-f]{64}$")


def check_manifest(m: dict[str, Any], where: Path) -> None:
    """One-line DatasetError for any malformed field; file names must be the canonical ones."""
    def need(ok: bool, field: str, what: str) -> None:
        if not ok:
            raise DatasetError(f"{where}: field '{field}' {what}")

    def is_int(v: Any, low: int = 0) -> bool:
        return isinstance(v, int) and not isinstance(v, bool) and v >= low

    need(isinstance(m.get("dataset_id"), str), "dataset_id", "should be a string")
    need(isinstance(m.get("task"), dict) and isinstance(m["task"].get("id"), str), "task.id",
         "should be a string")
    shards = m.get("shards")
    need(isinstance(shards, list) and len(shards) > 0, "shards", "should be a non-empty list")
    first = 0
    for k, shard in enumerate(shards):
        f = f"shards.{k}"
        need(isinstance(shard, dict), f, "should be an object")
        need(shard.get("index") == k, f"{f}.index", f"should be {k}")
        need(shard.get("path") == schema.shard_name(k), f"{f}.path",
             f"= {str(shard.get('path'))[:80]!r} should be {schema.shard_name(k)!r} (shard "
             "files are plain names inside the dataset folder)")
        for name in ("rows", "episodes"):
            need(is_int(shard.get(name), 1), f"{f}.{name}", "should be a positive integer")
        need(shard.get("first_episode_id") == first, f"{f}.first_episode_id",
             f"should be {first}")
        first += shard["episodes"]
        for name in ("sha256", "content_sha256"):
            need(isinstance(shard.get(name), str) and bool(_HEX64.match(shard[name])),
                 f"{f}.{name}", "should be a sha256 hex digest")
    table = m.get("episodes_table")
    need(isinstance(table, dict) and table.get("path") == schema.EPISODES,
         "episodes_table.path", f"should be {schema.EPISODES!r}")
    need(isinstance(table.get("sha256"), str) and bool(_HEX64.match(table["sha256"])),
         "episodes_table.sha256", "should be a sha256 hex digest")
    totals = m.get("totals")
    need(isinstance(totals, dict), "totals", "should be an object")
    need(totals.get("rows") == sum(s["rows"] for s in shards), "totals.rows",
         "does not match the shards' rows")
    need(totals.get("episodes") == first, "totals.episodes", "does not match the shards' "
         "episodes")
    need(totals.get("shards") == len(shards), "totals.shards", "does not match the shard list")
    seeds = m.get("episode_seeds")
    need(isinstance(seeds, list) and len(seeds) == first and all(is_int(s) for s in seeds),
         "episode_seeds", f"should be {first} non-negative integers")
    for name in ("generator", "libraries"):
        need(isinstance(m.get(name), dict), name, "should be an object")


def compare_manifests(found: dict[str, Any], published: dict[str, Any], where: str) -> str:
    """Check a regenerated dataset against a published manifest; raises on any data change.

    Shard contents must match exactly; file bytes match only with the same pyarrow version.
    """
    if not isinstance(published, dict):
        raise DatasetError(f"{where}: a manifest is a JSON object")
    check_manifest(published, Path(where))
    if found["generator"] != published["generator"]:
        raise DatasetError(f"{where}: made by another command or recipe "
                           f"({published['generator']}) than this dataset ({found['generator']})")
    pairs = list(zip(found["shards"], published["shards"], strict=False))
    if len(found["shards"]) != len(published["shards"]) or any(
            a["content_sha256"] != b["content_sha256"] for a, b in pairs):
        bad = next((b["path"] for a, b in pairs if a["content_sha256"] != b["content_sha256"]),
                   "shard count")
        raise DatasetError(f"{where}: content differs from the published dataset at {bad}"
                           " (NoCrash and MuJoCo data can differ between CPUs: README, 'Same "
                           "bytes on which machines')")
    same_bytes = all(a["sha256"] == b["sha256"] for a, b in pairs)
    versions = (found["libraries"]["pyarrow"], published["libraries"]["pyarrow"])
    if same_bytes:
        return f"ok: identical to {where} ({len(pairs)} shards, same sha256)"
    if versions[0] == versions[1]:
        raise DatasetError(f"{where}: same content but different bytes with the same pyarrow "
                           f"{versions[0]}")
    return (f"ok: same content as {where}; file bytes differ because pyarrow {versions[0]} "
            f"wrote them (published: {versions[1]})")


def load(path: str | Path, verify: bool = True) -> OfflineDataset:
    return OfflineDataset.open(Path(path), verify=verify)
