import json
import shutil

import numpy as np
import pyarrow.parquet as pq
import pytest

import splt_bench.data.generate as gen
from splt_bench.core.errors import DatasetError
from splt_bench.core.io import sha256_file
from splt_bench.core.resources import datasets_dir
from splt_bench.data import load
from splt_bench.data.generate import generate

TOY = "brake-or-go-v1"


def shard_hashes(path):
    return [s["sha256"] for s in json.loads((path / "manifest.json").read_text())["shards"]]


def test_same_command_same_bytes(tmp_path, small_dataset):
    again = tmp_path / "again"
    generate(TOY, 2000, 0, again, episodes_per_shard=12, progress=False)
    assert shard_hashes(again) == shard_hashes(small_dataset)
    assert sha256_file(again / "manifest.json") == sha256_file(small_dataset / "manifest.json")
    other = tmp_path / "other"
    generate(TOY, 2000, 1, other, episodes_per_shard=12, progress=False)
    assert shard_hashes(other) != shard_hashes(small_dataset)


def test_workers_do_not_change_the_data(tmp_path, small_dataset):
    two = tmp_path / "two"
    generate(TOY, 2000, 0, two, workers=2, episodes_per_shard=12, progress=False)
    assert sha256_file(two / "manifest.json") == sha256_file(small_dataset / "manifest.json")


def test_interrupted_run_resumes_without_redoing_shards(tmp_path, small_dataset, monkeypatch):
    out = tmp_path / "resumed"
    real = gen._write_shard
    calls = []

    def interrupted(*args):
        if len(calls) == 2:
            raise KeyboardInterrupt
        calls.append(args[2])
        return real(*args)

    monkeypatch.setattr(gen, "_write_shard", interrupted)
    with pytest.raises(KeyboardInterrupt):
        generate(TOY, 2000, 0, out, episodes_per_shard=12, progress=False)
    assert not (out / "manifest.json").exists()
    assert sorted(p.name for p in (out / "data").iterdir()) == [
        "train-00000.parquet", "train-00001.parquet"]            # no partial file is visible
    with pytest.raises(DatasetError, match="interrupted: re-run"):
        load(out)
    kept = {p.name: p.stat().st_mtime_ns for p in (out / "data").iterdir()}
    (out / ".progress" / "shard-00001.json").write_text('[{"episode_id": 1')   # torn rows

    calls.clear()
    monkeypatch.setattr(gen, "_write_shard", lambda *a: calls.append(a[2]) or real(*a))
    generate(TOY, 2000, 0, out, episodes_per_shard=12, progress=False)
    assert 0 not in calls and 1 in calls            # shard 0 kept; shard 1 lost its rows: redone
    del kept["train-00001.parquet"]
    assert {p: (out / "data" / p).stat().st_mtime_ns for p in kept} == kept
    assert sha256_file(out / "manifest.json") == sha256_file(small_dataset / "manifest.json")
    assert not (out / "progress.json").exists() and not (out / ".progress").exists()


def test_folder_holding_another_dataset_is_refused(tmp_path, small_dataset):
    out = tmp_path / "copy"
    shutil.copytree(small_dataset, out)
    before = sha256_file(out / "manifest.json")
    with pytest.raises(DatasetError, match="holds another dataset.*choose another --out"):
        generate(TOY, 3000, 0, out, episodes_per_shard=12, progress=False)
    assert sha256_file(out / "manifest.json") == before


def test_corrupt_shard_is_named(tmp_path, small_dataset):
    out = tmp_path / "corrupt"
    shutil.copytree(small_dataset, out)
    shard = out / "data" / "train-00002.parquet"
    data = bytearray(shard.read_bytes())
    data[100] ^= 0xFF
    shard.write_bytes(bytes(data))
    with pytest.raises(DatasetError, match=r"train-00002\.parquet: sha256 .* does not match"):
        load(out)


def test_wrong_format_version(tmp_path, small_dataset):
    out = tmp_path / "future"
    shutil.copytree(small_dataset, out)
    manifest = json.loads((out / "manifest.json").read_text())
    manifest["format_version"] = "2.0.0"
    (out / "manifest.json").write_text(json.dumps(manifest))
    with pytest.raises(DatasetError, match=r"format_version 2\.0\.0 is newer .*\(1\.0\.0\)"):
        load(out)
    manifest["format_version"] = "0.9.0"
    (out / "manifest.json").write_text(json.dumps(manifest))
    with pytest.raises(DatasetError, match="older .* regenerate"):
        load(out)


def test_episodes_alignment_and_episode_table(small_dataset):
    dataset = load(small_dataset)
    table = dataset.table
    assert table.num_rows >= 2000
    term, trunc = dataset.column("terminated"), dataset.column("truncated")
    assert not np.any(term & trunc)
    episodes = dataset.episodes()
    ids = dataset.column("episode_id")
    for a, b in zip(dataset._bounds[:-1], dataset._bounds[1:]):
        assert (term | trunc)[a:b].sum() == 1 and (term | trunc)[b - 1]
        assert len(set(ids[a:b])) == 1
    info = dataset.episode_table.to_pylist()
    assert len(info) == len(episodes) == dataset.manifest["totals"]["episodes"]
    for ep, row in zip(episodes, info):
        assert ep.observations.shape == (len(ep.rewards) + 1, 4)
        assert row["length"] == len(ep.rewards)
        assert row["return"] == pytest.approx(float(ep.rewards.sum()), abs=1e-3)
        assert row["crashed"] == ep.terminated
        assert 0.0 <= row["z_p"] <= 7.0
        assert row["seed"] in range(1_000_000, 2_000_000_000)   # data seeds, not eval seeds
    # the manifest lists every episode seed; an episode is never split across shards
    assert dataset.manifest["episode_seeds"] == [row["seed"] for row in info]
    for shard in dataset.manifest["shards"]:
        rows = pq.read_table(small_dataset / shard["path"])
        assert rows.column("step")[0].as_py() == 0


def test_windows_mask_past_the_episode_end(small_dataset):
    dataset = load(small_dataset)
    w = dataset.windows(10)
    n = dataset.table.num_rows
    assert w["observations"].shape == (n, 10, 4) and w["mask"].shape == (n, 10)
    end = int(dataset._bounds[1])             # first episode's length
    last = w["mask"][end - 1]                 # window starting at its last step
    assert last[0] == 1 and last[1:].sum() == 0
    assert np.all(w["observations"][end - 1, 1:] == 0)
    np.testing.assert_allclose(w["observations"][0, 1], dataset.column("observation")[1])


def test_stats_are_cached_with_the_dataset(small_dataset):
    dataset = load(small_dataset)
    stats = dataset.stats(0.99)
    obs = dataset.column("observation")
    np.testing.assert_allclose(stats.obs_mean, obs.mean(0), rtol=1e-5)
    cache = json.loads((small_dataset / "stats.json").read_text())
    assert cache["manifest_sha256"] == dataset.sha256 and "0.99" in cache["gamma"]
    rtg, values = dataset.discounted(0.99)
    rew = dataset.column("reward")
    T = int(dataset._bounds[1])
    expected = sum(0.99 ** k * rew[k] for k in range(T))
    assert rtg[0] == pytest.approx(expected, rel=1e-6)
    assert values[0] == pytest.approx(rtg[1], rel=1e-6)
    assert values[T - 1] == 0


def test_committed_default_dataset_manifest_is_reproduced(tmp_path):
    """The default toy dataset regenerates to the shard hashes committed under datasets/."""
    committed = json.loads((datasets_dir() / TOY / "idm-mix-v1" / "manifest.json").read_text())
    generator = committed["generator"]
    out = tmp_path / "default"
    manifest = generate(TOY, generator["steps"], generator["seed"], out, progress=False)
    assert [s["content_sha256"] for s in manifest["shards"]] == [
        s["content_sha256"] for s in committed["shards"]]
    if manifest["libraries"]["pyarrow"] == committed["libraries"]["pyarrow"]:
        assert [s["sha256"] for s in manifest["shards"]] == [
            s["sha256"] for s in committed["shards"]]


def test_a_new_task_version_carries_its_features_and_reference_in_its_data(tmp_path,
                                                                          monkeypatch):
    """A spec that declares its observation itself (v2 on): the manifest and every shard's
    schema metadata carry the features, and the manifest the expert return."""
    import json

    import pyarrow.parquet as pq

    from splt_bench.core.resources import tasks_dir
    from splt_bench.data.generate import generate
    from splt_bench.data.reference import expert_return
    from splt_bench.tasks import registry

    tasks = tmp_path / "tasks"
    tasks.mkdir()
    v1 = (tasks_dir() / "brake-or-go-v1.toml").read_text()
    v2 = v1.replace('id = "brake-or-go-v1"', 'id = "brake-or-go-v2"').replace(
        "version = 1\n", "version = 2\n", 1)
    (tasks / "brake-or-go-v2.toml").write_text(v2 + """
[observation]
features = [{ name = "ego_x", unit = "m", meaning = "ego position" },
            { name = "ego_v", unit = "m/s" }, { name = "lead_x", unit = "m" },
            { name = "lead_v", unit = "m/s" }]
""")
    monkeypatch.setattr(registry, "tasks_dir", lambda: tasks)
    registry._specs.cache_clear()
    try:
        manifest = generate("brake-or-go-v2", 200, 0, tmp_path / "d", progress=False)
        features = [["ego_x", "m", "ego position"], ["ego_v", "m/s"], ["lead_x", "m"],
                    ["lead_v", "m/s"]]
        assert manifest["task"]["observation_features"] == features
        assert manifest["reference"]["seeds"] == [1000, 1100]
        shard = pq.read_schema(tmp_path / "d" / manifest["shards"][0]["path"])
        assert json.loads(shard.metadata[b"splt_bench"])["observation_features"] == features
        described = json.loads(shard.field("observation").metadata[b"features"])
        assert described[0] == {"name": "ego_x", "unit": "m", "meaning": "ego position"}
        assert b"meaning" in shard.field("distance_m").metadata    # every known column
        sha = load(tmp_path / "d").sha256
        dataset = {"id": manifest["dataset_id"], "manifest_sha256": sha,
                   "path": str(tmp_path / "d")}
        assert expert_return(dataset) == manifest["reference"]["expert_return"]
    finally:
        registry._specs.cache_clear()
