"""Versioned offline datasets: parquet shards plus a manifest with checksums."""

from splt_bench.data.reader import DatasetStats, Episode, OfflineDataset, load

__all__ = ["DatasetStats", "Episode", "OfflineDataset", "load"]
