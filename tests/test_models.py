"""One contract, run over every registered model kind: a few updates train, a checkpoint round
trips, the agent acts inside the action space, and a resumed run equals an uninterrupted one."""

import dataclasses

import numpy as np
import pytest
import torch

from splt_bench.agents.checkpoint import checkpoint_agent
from splt_bench.core.errors import SpltBenchError
from splt_bench.data import load
from splt_bench.data.reference import write
from splt_bench.models import checkpoint, registry
from splt_bench.models.config import TrainConfig
from splt_bench.models.recipes import model_config
from splt_bench.models.train import train
from splt_bench.rollout import run_episodes

TINY = {"bc": dict(n_layer=1, n_head=2, n_embd=32), "dt": dict(n_layer=1, n_head=2, n_embd=32),
        "iql": dict(hidden=32, layers=2), "splt": dict(n_layer=1, n_head=2, n_embd=32),
        "tt": dict(n_layer=1, n_head=2, n_embd=32, n_bins=20)}
CFG = TrainConfig(updates=12, batch_size=32, lr=1e-3, warmup=2, checkpoint_every=4)


class Interrupt(Exception):
    pass


def interrupted_at_update(n, model, kind, windows, cfg, out, meta, monkeypatch):
    """Train until update ``n``'s loss raises (a crash mid-run): out keeps the last state."""
    real_loss, calls = model.loss, []

    def flaky(batch):
        calls.append(1)
        if len(calls) == n:
            raise Interrupt
        return real_loss(batch)

    monkeypatch.setattr(model, "loss", flaky)
    with pytest.raises(Interrupt):
        train(model, kind, windows, cfg, out, meta, progress=False)


def test_every_registered_kind_is_covered():
    assert set(TINY) == set(registry.KINDS)


def tiny(kind, dataset):
    torch.manual_seed(0)
    cfg = model_config(kind, dataset.task_id, 4, 1, TINY[kind])
    model = checkpoint.build(kind, dataclasses.asdict(cfg), kind)
    windows = dataset.windows(cfg.window, cfg.gamma)
    if kind == "tt":
        model.fit_discretiser(windows)
    else:
        model.norm.set(dataset.stats(cfg.gamma))
    return model, windows


def meta_of(dataset, path):
    return {"task_id": dataset.task_id, "training_seed": 0, "dataset_max_return": 90.0,
            "dataset": {"id": dataset.dataset_id, "manifest_sha256": dataset.sha256,
                        "path": str(path)}}


@pytest.mark.parametrize("kind", sorted(TINY))
def test_model_contract(kind, small_dataset, toy_spec, tmp_path, monkeypatch):
    dataset = load(small_dataset)
    write(small_dataset, dataset.dataset_id, dataset.sha256, dataset.task_id)
    meta = meta_of(dataset, small_dataset)
    # a few updates, saved and loaded back
    model, windows = tiny(kind, dataset)
    done = train(model, kind, windows, CFG, tmp_path / "full", meta, progress=False)
    assert all(np.isfinite(h["loss"]) for h in done["loss_history"])
    loaded, config, saved_meta = checkpoint.load(tmp_path / "full")
    assert config["kind"] == kind and config["model"] == dataclasses.asdict(model.cfg)
    assert saved_meta["dataset"] == meta["dataset"]
    for (name, x), (_, y) in zip(model.state_dict().items(), loaded.state_dict().items(),
                                 strict=True):
        torch.testing.assert_close(x, y, msg=name)
    # the registered agent acts inside the action space, on every episode
    agent, _, _ = checkpoint_agent(tmp_path / "full", toy_spec)
    records = run_episodes(toy_spec, agent, [0, 1, 2])
    assert all(r.failure is None and r.clipped_actions == 0 and r.length > 0 for r in records)
    # interrupted after update 9 (last training state: step 8), resumed: the same weights
    model, windows = tiny(kind, dataset)
    interrupted_at_update(10, model, kind, windows, CFG, tmp_path / "resumed", meta, monkeypatch)
    assert checkpoint.latest_training_state(tmp_path / "resumed").name == "step-0000008"
    # a model of another config (same weight shapes) does not resume it
    other, windows = tiny(kind, dataset)
    other.cfg = dataclasses.replace(other.cfg, gamma=other.cfg.gamma / 2)
    with pytest.raises(checkpoint.CheckpointError, match="another config"):
        train(other, kind, windows, CFG, tmp_path / "resumed", meta, progress=False)
    model, windows = tiny(kind, dataset)
    train(model, kind, windows, CFG, tmp_path / "resumed", meta, progress=False)
    resumed, _, _ = checkpoint.load(tmp_path / "resumed")
    for (name, x), (_, y) in zip(loaded.state_dict().items(), resumed.state_dict().items(),
                                 strict=True):
        torch.testing.assert_close(x, y, msg=name)


def test_learning_curve_scores_tuning_seeds_and_leaves_the_weights_alone(small_dataset,
                                                                          tmp_path):
    import json

    from safetensors.torch import load_file

    from splt_bench.harness.curves import LearningCurve
    from splt_bench.models.recipes import fit

    plain, curved = tmp_path / "plain", tmp_path / "curved"
    fit("dt", small_dataset, 0, plain, updates=6, progress=False)
    curve = LearningCurve(curved, "dt", 4, agent_options={"target": 0.9})
    fit("dt", small_dataset, 0, curved, updates=6, progress=False, evaluate=curve, eval_every=4)
    a, b = (load_file(str(p / "model.safetensors")) for p in (plain, curved))
    assert a.keys() == b.keys() and all(torch.equal(a[k], b[k]) for k in a)
    saved = json.loads((curved / "curve.json").read_text())
    assert [p["updates"] for p in saved["points"]] == [4, 6]           # every 4 and the end
    assert saved["split"] == "tune" and saved["agent_options"] == {"target": 0.9}
    from splt_bench.tasks.registry import get_spec
    assert all(s in get_spec(saved["task"]).seeds["tune"] for s in saved["seeds"])
    assert (curved / "curve.png").read_bytes()[:4] == b"\x89PNG"


def test_a_curve_scored_afterwards_from_snapshots_equals_the_one_scored_while_training(
        small_dataset, tmp_path):
    import json

    from splt_bench.harness.curves import LearningCurve, curve_of_run
    from splt_bench.models.recipes import fit

    run, later = tmp_path / "run", tmp_path / "later"
    curve = LearningCurve(run, "dt", 4, agent_options={"target": 0.9})
    fit("dt", small_dataset, 0, run, updates=6, progress=False, evaluate=curve, eval_every=4,
        keep_every=4)
    assert [u for u, _ in checkpoint.snapshots(run)] == [4]      # not the final weights
    scored = list(curve_of_run(run, 4, later, {"target": 0.9}))
    assert [(i, n, p["updates"]) for i, n, p in scored] == [(1, 2, 4), (2, 2, 6)]

    def points(folder):
        curve = json.loads((folder / "curve.json").read_text())
        return [{k: v for k, v in p.items() if k != "eval_wall_s"} for p in curve["points"]]

    assert points(later) == points(run)
    assert [p for *_, p in curve_of_run(run, 4, later, {"target": 0.9})] == [None, None]


def test_the_nocrash_recipe_trains_the_papers_nocrash_iql(small_dataset, tmp_path):
    import json

    from splt_bench.models.recipes import fit

    fit("iql", small_dataset, 0, tmp_path / "iql", recipe="nocrash", updates=2, progress=False)
    model = json.loads((tmp_path / "iql" / "config.json").read_text())["model"]
    assert (model["hidden"], model["layers"]) == (256, 2)
    assert model["temperature"] == pytest.approx(1 / 3)       # inverse temperature 3
    with pytest.raises(SpltBenchError, match="unknown recipe 'nocrsh'"):
        fit("iql", small_dataset, 0, tmp_path / "bad", recipe="nocrsh", progress=False)


def test_iql_return_range_scales_rewards_as_iqls_d4rl_rule(small_dataset, tmp_path):
    import json

    from splt_bench.models.iql import IQL, IQLConfig
    from splt_bench.models.recipes import fit

    fit("iql", small_dataset, 0, tmp_path / "iql", updates=2, progress=False,
        model_fields={"return_range": 1000})
    model = json.loads((tmp_path / "iql" / "config.json").read_text())["model"]
    returns = np.asarray(load(small_dataset).episode_table.column("return"))
    assert model["reward_scale"] == pytest.approx(1000 / (returns.max() - returns.min()))

    # the scale acts as rewards multiplied by it: the same loss as the raw model on scaled data
    torch.manual_seed(0)
    scaled = IQL(IQLConfig(hidden=8, layers=1, reward_scale=3.0))
    raw = IQL(IQLConfig(hidden=8, layers=1))
    raw.load_state_dict(scaled.state_dict())
    g = torch.Generator().manual_seed(1)
    batch = {"observations": torch.randn(5, 1, 4, generator=g),
             "actions": torch.randn(5, 1, 1, generator=g),
             "next_observations": torch.randn(5, 1, 4, generator=g),
             "rewards": torch.randn(5, 1, generator=g), "terminals": torch.zeros(5, 1)}
    torch.manual_seed(2)
    a = scaled.loss(batch)[0]
    torch.manual_seed(2)
    b = raw.loss({**batch, "rewards": batch["rewards"] * 3.0})[0]
    assert torch.allclose(a, b)
    assert not torch.allclose(a, raw.loss(batch)[0])


def test_the_nocrash_recipe_trains_bc_and_splt_for_their_curves_budget():
    from splt_bench.models.registry import recipe

    budgets = {k: recipe(k, "nocrash")[1].updates for k in ("bc", "splt", "dt", "tt")}
    assert budgets == {"bc": 9000, "splt": 9000, "dt": 3000, "tt": 3000}
    assert recipe("splt", "cpu")[1].updates == 3000       # the default recipe is unchanged


@pytest.mark.parametrize("native, forced, expected", [(False, None, False), (True, None, True),
                                                     (False, True, True), (True, False, False)])
def test_the_cpu_recipes_bf16_holds_where_the_cpu_computes_bf16(small_dataset, tmp_path,
                                                                monkeypatch, native, forced,
                                                                expected):
    import json

    from splt_bench.models import recipes

    monkeypatch.setattr(recipes, "native_bf16", lambda: native)
    recipes.fit("bc", small_dataset, 0, tmp_path / "bc", updates=2, bf16=forced, progress=False)
    assert json.loads((tmp_path / "bc" / "config.json").read_text())["train"]["bf16"] is expected


def test_a_second_training_into_a_folder_in_use_is_refused_in_one_line(small_dataset, tmp_path):
    """Two processes training into one --out would mix their checkpoints: the second is refused
    while the first holds the folder, and the folder works again once it is released."""
    import subprocess
    import sys

    from splt_bench.models.recipes import fit

    out = tmp_path / "bc"
    holder = subprocess.Popen(
        [sys.executable, "-c", "import sys, time\nfrom splt_bench.core.io import exclusive\n"
         f"with exclusive({str(out)!r}, 'training run'):\n"
         "    print('held', flush=True)\n    time.sleep(60)\n"],
        stdout=subprocess.PIPE, text=True)
    try:
        assert holder.stdout.readline().strip() == "held"
        with pytest.raises(SpltBenchError, match="another process is writing") as e:
            fit("bc", small_dataset, 0, out, updates=2, progress=False)
        assert "\n" not in str(e.value) and not (out / "model.safetensors").exists()
    finally:
        holder.kill()
        holder.wait()
    fit("bc", small_dataset, 0, out, updates=2, progress=False)
    assert (out / "model.safetensors").exists()
