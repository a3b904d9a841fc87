"""What TT's training update costs on highway v2, with and without attention dropout.

    python benchmarks/tt_attention_dropout.py --json benchmarks/tt-attention-dropout.json

TT puts every dimension of a step in its own token: on highway-leaderboard-v2 (39 observation
dims, 2 action dims, reward, value) a 10-step window is 430 tokens. The ``cpu`` recipe's TT (2
layers x 4 heads x 64, batch 256) is timed on random windows of that shape, on one torch thread:
one forward and backward pass and an AdamW step per update. ``attention_dropout_0.1`` is the
shipped model (the reference's 0.1 on the attention weights, residuals and embeddings);
``attention_dropout_0`` drops only the attention weights' dropout, which lets
``scaled_dot_product_attention`` use its fused CPU kernel instead of materialising the
(B, heads, T, T) weights. Rounds alternate the two, so a drifting machine moves them alike;
figures are medians over rounds. Not shipped: it is a measurement for the decision.
"""

from __future__ import annotations

import argparse
import statistics
import time
from pathlib import Path

import torch

from splt_bench.core.io import atomic_write_json
from splt_bench.models import gpt
from splt_bench.models.tt import TT, TTConfig


def batch(b: int, k: int, obs_dim: int, act_dim: int) -> dict[str, torch.Tensor]:
    g = torch.Generator().manual_seed(0)
    return {"observations": torch.randn(b, k, obs_dim, generator=g),
            "actions": torch.randn(b, k, act_dim, generator=g),
            "rewards": torch.randn(b, k, generator=g), "values": torch.randn(b, k, generator=g),
            "mask": torch.ones(b, k)}


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--batch", type=int, default=256)
    ap.add_argument("--json")
    args = ap.parse_args()
    torch.set_num_threads(1)
    torch.manual_seed(0)
    cfg = TTConfig(obs_dim=39, act_dim=2, n_layer=2, n_head=4, n_embd=64, window=10, history=5)
    model = TT(cfg)
    data = batch(args.batch, cfg.window, cfg.obs_dim, cfg.act_dim)
    model.fit_discretiser({k: v.numpy() for k, v in data.items() if k != "mask"})
    opt = torch.optim.AdamW(model.parameters(), lr=1e-3)
    shipped = gpt.attention

    def no_attention_dropout(q, k, v, causal, dropout=0.0):
        return shipped(q, k, v, causal, 0.0)

    variants = {"attention_dropout_0.1": shipped, "attention_dropout_0": no_attention_dropout}
    times: dict[str, list[float]] = {name: [] for name in variants}
    for _ in range(args.rounds):
        for name, attention in variants.items():
            gpt.attention = attention
            t = time.perf_counter()
            loss, _ = model.loss(data)
            loss.backward()
            opt.step()
            opt.zero_grad()
            times[name].append(time.perf_counter() - t)
    gpt.attention = shipped
    med = {name: statistics.median(v) for name, v in times.items()}
    ratio = med["attention_dropout_0.1"] / med["attention_dropout_0"]
    report = {"what": __doc__.split("\n")[0], "tokens_per_window": cfg.window * cfg.transition_dim,
              "batch": args.batch, "threads": 1, "rounds": args.rounds,
              "s_per_update": med, "all_s": times, "ratio": ratio,
              "hours_for_3000_updates": {k: 3000 * v / 3600 for k, v in med.items()},
              "torch": torch.__version__}
    for name, s in med.items():
        print(f"{name:24s} {s:6.2f} s per update  ({3000 * s / 3600:.1f} h for 3,000 updates)")
    print(f"ratio {ratio:.2f}x")
    if args.json:
        atomic_write_json(Path(args.json), report)


if __name__ == "__main__":
    main()
