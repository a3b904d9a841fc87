"""Datasets and checkpoints are untrusted input: one-line errors naming the culprit."""

import json
import shutil

import pytest

from splt_bench.core.errors import DatasetError, SpltBenchError
from splt_bench.data import load


@pytest.fixture
def dataset(small_dataset, tmp_path):
    path = tmp_path / "ds"
    shutil.copytree(small_dataset, path)
    return path


def edit_manifest(path, edit):
    manifest = json.loads((path / "manifest.json").read_text())
    edit(manifest)
    (path / "manifest.json").write_text(json.dumps(manifest))


@pytest.mark.parametrize("edit, match", [
    (lambda m: m["shards"][0].__setitem__("path", "../outside/x.parquet"),
     "field 'shards.0.path' = '../outside/x.parquet' should be"),
    (lambda m: m["shards"][0].__setitem__("path", "/etc/passwd"), "field 'shards.0.path'"),
    (lambda m: m["shards"].pop(1), "field 'shards.1.index' should be 1"),
    (lambda m: m["shards"].pop(), "field 'totals.rows' does not match"),
    (lambda m: m["shards"][0].__setitem__("rows", "many"), "field 'shards.0.rows'"),
    (lambda m: m.__setitem__("shards", {}), "field 'shards' should be a non-empty list"),
    (lambda m: m.pop("episodes_table"), "field 'episodes_table.path'"),
    (lambda m: m["shards"][0].pop("sha256"), "field 'shards.0.sha256'"),
    (lambda m: m.__setitem__("episode_seeds", m["episode_seeds"][:-1]), "field 'episode_seeds'"),
    (lambda m: m.pop("totals"), "field 'totals' should be an object"),
    (lambda m: m.__setitem__("task", None), "field 'task.id'"),
])
def test_malformed_manifests_are_refused(dataset, edit, match):
    edit_manifest(dataset, edit)
    with pytest.raises(DatasetError, match=match):
        load(dataset)


def test_manifest_that_is_not_an_object(dataset):
    (dataset / "manifest.json").write_text("[1, 2]")
    with pytest.raises(DatasetError, match="a manifest is a JSON object"):
        load(dataset)


def test_swapped_shards_are_refused(dataset):
    manifest = json.loads((dataset / "manifest.json").read_text())
    a, b = manifest["shards"][0], manifest["shards"][1]
    (dataset / a["path"]).rename(dataset / "tmp")
    (dataset / b["path"]).rename(dataset / a["path"])
    (dataset / "tmp").rename(dataset / b["path"])
    a["sha256"], b["sha256"] = b["sha256"], a["sha256"]   # a forger who swaps the hashes too
    (dataset / "manifest.json").write_text(json.dumps(manifest))
    with pytest.raises(DatasetError, match="rows|episode ids"):
        load(dataset)


def test_stats_cache_is_not_trusted(dataset):
    ds = load(dataset)
    honest = ds.stats()
    cache = json.loads((dataset / "stats.json").read_text())
    for entry in cache["gamma"].values():
        entry["obs_mean"] = [1e6] * len(entry["obs_mean"])
    (dataset / "stats.json").write_text(json.dumps(cache))
    again = load(dataset).stats()
    assert (again.obs_mean == honest.obs_mean).all()


def test_verify_cli_gives_one_line_and_exit_2(dataset):
    from typer.testing import CliRunner

    from splt_bench.cli import app

    edit_manifest(dataset, lambda m: m["shards"][0].__setitem__("path", "../x.parquet"))
    result = CliRunner().invoke(app, ["verify", str(dataset)])
    assert result.exit_code == 2
    assert "field 'shards.0.path'" in result.output and "Traceback" not in result.output


@pytest.mark.parametrize("change, match", [
    ({"n_embd": 65536}, "parameters, more than"),
    ({"n_layer": 10**9}, "field 'n_layer' = 1000000000 should be in"),
    ({"c": 16}, "latent pairs, more than 4096"),
    ({"n_layer": 3}, "tensor '.*' is missing"),
    ({"n_embd": 32}, "has shape"),
])
def test_hostile_checkpoint_configs_allocate_nothing(tmp_path, change, match):
    from splt_bench.agents.loader import reference_checkpoint
    from splt_bench.models import checkpoint

    folder = tmp_path / "ck"
    shutil.copytree(reference_checkpoint("splt-toy-reference"), folder)
    config = json.loads((folder / "config.json").read_text())
    config["model"].update(change)
    (folder / "config.json").write_text(json.dumps(config))
    with pytest.raises(SpltBenchError, match=match):
        checkpoint.load(folder)
