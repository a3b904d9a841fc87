"""Dropout masks: torch's per-element Bernoulli draws ("bernoulli": the paper recipe, and every
run whose config has no such setting), 16-bit lanes of random 64-bit words ("lanes"), or lanes
with long windows attending block by block ("lane-blocks": the cpu recipes). All are inverted
dropout at the configured rate; runs of any are one configuration to the leaderboard and to a
re-run, and an interrupted run continues with the masks it began with."""

import dataclasses
import json

import pytest
import torch
import torch.nn.functional as F
from test_models import interrupted_at_update, meta_of, tiny

from splt_bench.data import load
from splt_bench.models import checkpoint, gpt
from splt_bench.models.config import TrainConfig
from splt_bench.models.gpt import (
    GPT,
    GPTConfig,
    _blocked_attention,
    _lane_attention,
    _lane_keep,
    attention,
    lane_dropout,
    use_dropout_masks,
)
from splt_bench.models.train import train


def test_lane_dropout_drops_at_the_rate_and_scales_the_rest():
    x = torch.ones(400_000, requires_grad=True)
    torch.manual_seed(3)
    y = lane_dropout(x, 0.1)
    dropped = (y == 0).float().mean().item()
    assert dropped == pytest.approx(0.1, abs=0.003)       # 6 standard errors
    kept = y[y != 0]
    assert torch.allclose(kept, torch.full_like(kept, 1 / 0.9))
    y.sum().backward()
    assert torch.equal(x.grad, y.detach())                # d y / d x: the scaled mask
    torch.manual_seed(3)
    assert torch.equal(lane_dropout(x, 0.1), y)           # seeded: the same mask
    assert not torch.equal(lane_dropout(x, 0.1), y)       # the generator moved on
    assert lane_dropout(x, 0.0) is x
    # the lanes of one word are independent: neighbours are dropped together at p squared
    pairs = (y.detach().view(-1, 2) == 0).all(1).float().mean().item()
    assert pairs == pytest.approx(0.01, abs=0.002)


@pytest.mark.parametrize("causal", [True, False])
def test_lane_attention_is_the_models_attention_when_nothing_is_dropped(causal):
    g = torch.Generator().manual_seed(0)
    q, k, v = (torch.randn(3, 2, 7, 8, generator=g) for _ in range(3))
    # a rate below 1 / 65536 rounds to dropping nothing, with a scale of 1 / (1 - 1e-9)
    torch.testing.assert_close(_lane_attention(q, k, v, causal, 1e-9),
                               attention(q, k, v, causal), rtol=1e-5, atol=1e-6)


def test_lane_attention_drops_weights_at_the_rate():
    q = torch.zeros(64, 4, 50, 8)                          # equal scores: uniform weights
    v = torch.ones(64, 4, 50, 1)
    torch.manual_seed(0)
    y = _lane_attention(q, q, v, False, 0.5)               # sum of kept weights / (1 - p)
    assert y.mean().item() == pytest.approx(1.0, abs=0.01)
    assert y.std().item() > 0.1


def test_lane_masks_are_the_comparison_of_each_lane_with_the_threshold():
    # the definition every "lanes" run trained with: keep where the int16 lane >= threshold
    for p in (0.1, 0.5, 1e-4):
        torch.manual_seed(1)
        keep = _lane_keep(torch.Size([3, 1001]), p, torch.float32, torch.device("cpu"))
        torch.manual_seed(1)
        words = torch.empty(751, dtype=torch.int64).random_(torch.iinfo(torch.int64).min, None)
        lanes = words.view(torch.int16)[:3003].view(3, 1001)
        assert torch.equal(keep, (lanes >= -32768 + round(65536 * p)).float())
        generator = torch.Generator().manual_seed(1)
        assert torch.equal(_lane_keep(torch.Size([3, 1001]), p, torch.float32,
                                      torch.device("cpu"), generator), keep)


@pytest.fixture
def small_blocks(monkeypatch):
    """Blocks of 3 queries and about 20 weights, so small windows split into many."""
    monkeypatch.setattr(gpt, "_QUERY_BLOCK", 3)
    monkeypatch.setattr(gpt, "_BLOCK_WEIGHTS", 20)


@pytest.mark.parametrize("causal", [True, False])
def test_blocked_attention_has_the_gradients_of_what_it_computes(causal, small_blocks):
    g = torch.Generator().manual_seed(0)
    q, k, v = (torch.randn(2, 1, 7, 3, generator=g, dtype=torch.float64, requires_grad=True)
               for _ in range(3))

    def attend(q, k, v):
        torch.manual_seed(5)                 # the same masks at every evaluation
        return _blocked_attention(q, k, v, causal, 0.3)

    assert torch.autograd.gradcheck(attend, (q, k, v))


@pytest.mark.parametrize("causal", [True, False])
def test_blocked_attention_drops_weights_at_the_rate_with_a_mask_per_block(causal, small_blocks):
    T = 12
    q = torch.zeros(40, 1, T, T)             # equal scores: uniform weights over the keys
    v = torch.eye(T).expand(40, 1, T, T)      # value j is the unit vector j: y[i, j] = weight
    torch.manual_seed(0)
    y = _blocked_attention(q, q, v, causal, 0.5)[:, 0]               # (40, T, T)
    seen = torch.ones(T, T).tril() if causal else torch.ones(T, T)
    uniform = 1.0 / seen.sum(-1, keepdim=True)
    kept = y * 0.5 / uniform                                           # 1 kept, 0 dropped
    assert torch.equal(kept * seen, kept)
    assert torch.allclose(kept, (kept > 0.5).float() * seen)
    assert kept.sum().item() / (40 * seen.sum().item()) == pytest.approx(0.5, abs=0.05)
    # blocks hold rows 0-1 and 2-3 of the first query block: their masks differ
    assert not torch.equal(kept[0:2, :3], kept[2:4, :3])
    torch.manual_seed(0)
    assert torch.equal(_blocked_attention(q, q, v, causal, 0.5)[:, 0], y)   # seeded


def test_lane_blocks_train_as_lanes_below_the_block_threshold_and_not_above():
    def run(masks, T, bf16=False):
        torch.manual_seed(0)
        model = GPT(GPTConfig(n_layer=1, n_head=2, n_embd=8, block_size=T)).train()
        use_dropout_masks(model, masks)
        x = torch.randn(2, T, 8, requires_grad=True)
        with torch.autocast("cpu", dtype=torch.bfloat16, enabled=bf16):
            y = model(x)
        y.float().square().sum().backward()
        return y, x.grad, model

    short = gpt.BLOCKED_FROM - 1
    for a, b in zip(run("lanes", short)[:2], run("lane-blocks", short)[:2], strict=True):
        assert torch.equal(a, b)
    long = gpt.BLOCKED_FROM
    (y, grad, _), (y_lanes, _, _) = run("lane-blocks", long), run("lanes", long)
    assert not torch.equal(y, y_lanes) and torch.isfinite(grad).all()
    _, grad, model = run("lane-blocks", long, bf16=True)   # under bf16 autocast
    assert torch.isfinite(grad).all()
    assert all(p.grad.dtype == torch.float32 and torch.isfinite(p.grad).all()
               for p in model.parameters())


def test_the_cpu_recipe_trains_with_lane_masks_and_counts_older_runs(small_dataset, tmp_path):
    from splt_bench.models.recipes import fit

    out = tmp_path / "bc"
    fit("bc", small_dataset, 0, out, updates=2, progress=False)
    config_file = out / "config.json"
    config = json.loads(config_file.read_text())
    assert config["train"]["dropout_masks"] == "lane-blocks"
    # a run of the same settings from before the setting existed (torch's masks) is finished
    del config["train"]["dropout_masks"]
    config_file.write_text(json.dumps(config))
    assert fit("bc", small_dataset, 0, out, updates=2, progress=False)["already_trained"]
    # another setting still is another run
    with pytest.raises(checkpoint.CheckpointError, match="another 'train' setting"):
        fit("bc", small_dataset, 0, out, updates=3, progress=False)


@pytest.mark.parametrize("kind", ["splt", "tt"])
def test_an_interrupted_run_continues_with_the_masks_it_began_with(kind, small_dataset, tmp_path,
                                                                  monkeypatch):
    dataset = load(small_dataset)
    meta = meta_of(dataset, small_dataset)
    old = TrainConfig(updates=12, batch_size=32, lr=1e-3, warmup=2, checkpoint_every=4)
    lanes = dataclasses.replace(old, dropout_masks="lanes")
    model, windows = tiny(kind, dataset)
    train(model, kind, windows, old, tmp_path / "whole", meta, progress=False)
    whole = model.state_dict()
    model, windows = tiny(kind, dataset)
    train(model, kind, windows, lanes, tmp_path / "lanes", meta, progress=False)
    assert any(not torch.equal(whole[n], p) for n, p in model.state_dict().items())
    # a run with torch's masks, saved by an older version (no such setting in its state) and
    # interrupted after update 9, resumed under the lanes recipe: torch's masks throughout
    model, windows = tiny(kind, dataset)
    interrupted_at_update(10, model, kind, windows, old, tmp_path / "resumed", meta, monkeypatch)
    state_file = checkpoint.latest_training_state(tmp_path / "resumed") / "state.json"
    state = json.loads(state_file.read_text())
    del state["identity"]["dropout_masks"]
    state_file.write_text(json.dumps(state))
    model, windows = tiny(kind, dataset)
    done = train(model, kind, windows, lanes, tmp_path / "resumed", meta, progress=False)
    resumed, config, _ = checkpoint.load(tmp_path / "resumed")
    assert config["train"]["dropout_masks"] == "bernoulli" and done["updates"] == 12
    for name, p in resumed.state_dict().items():
        torch.testing.assert_close(p, whole[name], msg=name)


def test_the_leaderboard_puts_runs_of_either_mask_in_one_row():
    from splt_bench.harness.leaderboard import group_key

    def results(train):
        return {"task": "brake-or-go-v1", "task_options": {}, "eval_seeds": [0, 1],
                "seed_split": "eval", "dataset": {"manifest_sha256": "ab" * 32},
                "agent": {"source": "checkpoint", "name": "bc", "label": "bc",
                          "params": {"n": 1},
                          "config": {"kind": "bc", "model": {}, "train": train}}}

    before = {"updates": 3000, "lr": 1e-3, "seed": 0}
    keys = {group_key(results(t)) for t in (before, {**before, "dropout_masks": "lanes"},
                                            {**before, "dropout_masks": "lane-blocks"},
                                            {**before, "dropout_masks": "bernoulli", "seed": 1})}
    assert len(keys) == 1
    assert group_key(results({**before, "lr": 2e-3})) not in keys


def test_gradients_flow_through_lane_attention_like_through_sdpa():
    g = torch.Generator().manual_seed(1)
    q, k, v = (torch.randn(2, 2, 5, 4, generator=g, requires_grad=True) for _ in range(3))
    _lane_attention(q, k, v, True, 1e-9).square().sum().backward()
    mine = [t.grad.clone() for t in (q, k, v)]
    for t in (q, k, v):
        t.grad = None
    F.scaled_dot_product_attention(q, k, v, is_causal=True).square().sum().backward()
    for a, t in zip(mine, (q, k, v), strict=True):
        torch.testing.assert_close(a, t.grad, rtol=1e-4, atol=1e-5)


def test_train_takes_the_masks_from_the_command_line(small_dataset, tmp_path):
    from splt_bench.core.errors import SpltBenchError
    from splt_bench.models.recipes import fit

    fit("dt", small_dataset, 0, tmp_path / "dt", updates=2, progress=False,
        dropout_masks="bernoulli")
    config = json.loads((tmp_path / "dt" / "config.json").read_text())
    assert config["train"]["dropout_masks"] == "bernoulli"
    with pytest.raises(SpltBenchError, match="--dropout-masks 'coin' should be one of"):
        fit("dt", small_dataset, 0, tmp_path / "bad", updates=2, progress=False,
            dropout_masks="coin")
    from splt_bench.models.gpt import use_dropout_masks
    from splt_bench.models.tt import TT, TTConfig

    with pytest.raises(SpltBenchError, match="dropout_masks = 'coin' should be one of"):
        use_dropout_masks(TT(TTConfig(n_layer=1, n_head=1, n_embd=8)), "coin")   # a bad state
