"""TT's beam search with its KV cache growing by concatenation (shipped) and written in place
into preallocated buffers (a variant, not shipped), interleaved in one process; the plans must
be identical.

    python benchmarks/tt_beam_cache.py --json benchmarks/tt-beam-cache.json

One decision of ``beam_plan`` (TT's default beam: width 128, 2 expansions, horizon 5; and TT(a))
on an untrained ``cpu``-recipe TT (2 layers x 4 heads x 64, one torch thread) with a full 5-step
context, at three tasks' shapes: the toy (4 observation dims, 1 action dim, 10 episodes at
once), hopper (11, 3, 4 episodes) and highway (39, 2, 2 episodes). The cost of a decision does
not depend on the weights; its discretiser is spread over [-1, 1] so that decoded values vary.
Each round times one decision of each variant in turn; figures are the best round's.
"""

from __future__ import annotations

import argparse
import json
import time

import torch

from splt_bench.agents import tt_beam
from splt_bench.agents.tt_beam import AGGRESSIVE, BeamConfig, beam_plan
from splt_bench.models import gpt
from splt_bench.models.registry import recipe
from splt_bench.models.tt import TT, TTConfig

SHAPES = {"toy": (4, 1, 10), "hopper": (11, 3, 4), "highway": (39, 2, 2)}


class InPlaceCache(gpt.PrefixKVCache):
    """The variant: each row's own keys are written in place into a buffer with room up to the
    block size (no copy of the row's keys at every token), and attention reads views of it."""

    def __init__(self, n_layer, block_size):
        super().__init__(n_layer, block_size)
        self.own = [0] * n_layer

    @property
    def length(self):
        return (0 if self.pk[0] is None else self.pk[0].shape[2]) + self.own[0]

    def _append_own(self, layer, k, v):
        B, H, T, D = k.shape
        start, room = self.own[layer], self.block_size - self.pk[layer].shape[2]
        if start + T > room:
            raise ValueError(f"KV cache holds {self.block_size} tokens")
        if self.k[layer] is None:
            self.k[layer], self.v[layer] = k.new_empty(B, H, room, D), v.new_empty(B, H, room, D)
        self.k[layer][:, :, start:start + T] = k
        self.v[layer][:, :, start:start + T] = v
        self.own[layer] = start + T
        return self.k[layer][:, :, :start + T], self.v[layer][:, :, :start + T]


def untrained_tt(obs_dim: int, act_dim: int, episodes: int) -> tuple[TT, torch.Tensor]:
    """An untrained ``cpu``-recipe TT (seed 0) whose discretiser spans [-1, 1], and a random full
    5-step context of token ids (episodes, 5 transitions + an observation)."""
    torch.manual_seed(0)
    model = TT(TTConfig(obs_dim=obs_dim, act_dim=act_dim, **recipe("tt", "cpu")[0])).eval()
    mc = model.cfg
    model.discretiser.edges.copy_(
        torch.linspace(-1, 1, mc.n_bins + 1).repeat(mc.transition_dim, 1))
    length = mc.transition_dim * 5 + mc.obs_dim
    context = (torch.randint(0, mc.n_bins, (episodes, length))
               + (torch.arange(length) % mc.transition_dim) * mc.n_bins)
    return model, context


def decide(model, context, cfg, cache):
    tt_beam.PrefixKVCache = cache
    try:
        return beam_plan(model, context, 5, cfg, torch.Generator().manual_seed(1))
    finally:
        tt_beam.PrefixKVCache = gpt.PrefixKVCache


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--json")
    args = parser.parse_args()
    torch.set_num_threads(1)
    figures = {"torch_threads": 1, "cpu_capability": torch.backends.cpu.get_cpu_capability(),
               "rounds": args.rounds, "beam_width": 128, "n_expand": 2, "horizon": 5}
    for name, (obs_dim, act_dim, episodes) in SHAPES.items():
        model, context = untrained_tt(obs_dim, act_dim, episodes)
        for label, cfg in (("tt", BeamConfig()), ("tt_a", BeamConfig(**AGGRESSIVE))):
            plans = {c: decide(model, context, cfg, c)
                     for c in (gpt.PrefixKVCache, InPlaceCache)}
            same = all(torch.equal(a, b) for a, b in zip(*plans.values(), strict=True))
            times = {gpt.PrefixKVCache: [], InPlaceCache: []}
            for _ in range(args.rounds):
                for cache, ts in times.items():
                    started = time.perf_counter()
                    decide(model, context, cfg, cache)
                    ts.append(time.perf_counter() - started)
            before, after = min(times[gpt.PrefixKVCache]), min(times[InPlaceCache])
            key = f"{name}_{label}"
            figures.update({f"{key}_episodes": episodes, f"{key}_shipped_s": round(before, 3),
                            f"{key}_in_place_s": round(after, 3),
                            f"{key}_speedup": round(before / after, 2),
                            f"{key}_identical_plans": same})
            print(f"{key}: shipped {before:.3f}, in place {after:.3f} s per decision of "
                  f"{episodes} episodes ({before / after:.2f}x), identical plans: {same}")
    if args.json:
        with open(args.json, "w") as f:
            f.write(json.dumps(figures, indent=2, sort_keys=True) + "\n")


if __name__ == "__main__":
    main()
