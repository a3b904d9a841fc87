"""TT's beam search with its KV cache's per-row tokens in buffers written in place (shipped
since 2026-12-21) and grown by concatenation at every token (shipped before; the variant),
interleaved in one process; the plans must be identical.

    python benchmarks/tt_beam_cache.py --json benchmarks/tt-beam-cache-buffers.json

One decision of ``beam_plan`` (TT's default beam: width 128, 2 expansions, horizon 5; and TT(a))
on an untrained ``cpu``-recipe TT (2 layers x 4 heads x 64, one torch thread) with a full 5-step
context, at three tasks' shapes: the toy (4 observation dims, 1 action dim, 100 episodes at
once, as a 100-episode score plans them), hopper (11, 3, 10 episodes) and highway (39, 2, 4
episodes). The cost of a decision does not depend on the weights; its discretiser is spread over
[-1, 1] so that decoded values vary. The command line's malloc settings apply
(:func:`splt_bench.core.memory.keep_freed_memory`, as in every scoring process). Each round
times one decision of each variant in turn, after one untimed decision each; figures are the
best round's. (``benchmarks/tt-beam-cache.json`` is the earlier comparison of concatenation,
then shipped, with a preallocated full-size buffer, not shipped.)
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import torch

from splt_bench.agents import tt_beam
from splt_bench.agents.tt_beam import AGGRESSIVE, BeamConfig, beam_plan
from splt_bench.core.io import atomic_write_json
from splt_bench.core.memory import keep_freed_memory
from splt_bench.models import gpt
from splt_bench.models.registry import recipe
from splt_bench.models.tt import TT, TTConfig

SHAPES = {"toy": (4, 1, 100), "hopper": (11, 3, 10), "highway": (39, 2, 4)}


class ConcatCache(gpt.PrefixKVCache):
    """The variant (the cache before 2026-12-21): each row's own keys grow by concatenation,
    one token at a time, and a selection indexes them."""

    def _append_own(self, layer, k, v):
        if self.own[layer] + k.shape[2] + self.pk[layer].shape[2] > self.block_size:
            raise ValueError(f"KV cache holds {self.block_size} tokens")
        own_k, own_v = gpt.KVCache.append(self, layer, k, v)
        self.own[layer] = own_k.shape[2]
        return own_k, own_v

    def select(self, rows):
        self._regroup(rows)
        gpt.KVCache.select(self, rows)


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
    parser.add_argument("--load", default="", help="what else ran on the machine (recorded)")
    args = parser.parse_args()
    kept = keep_freed_memory()          # as in every scoring process
    torch.set_num_threads(1)
    figures = {"torch_threads": 1, "cpu_capability": torch.backends.cpu.get_cpu_capability(),
               "malloc_kept": kept, "load": args.load,
               "rounds": args.rounds, "beam_width": 128, "n_expand": 2, "horizon": 5}
    for name, (obs_dim, act_dim, episodes) in SHAPES.items():
        model, context = untrained_tt(obs_dim, act_dim, episodes)
        for label, cfg in (("tt", BeamConfig()), ("tt_a", BeamConfig(**AGGRESSIVE))):
            plans = {c: decide(model, context, cfg, c)
                     for c in (gpt.PrefixKVCache, ConcatCache)}
            same = all(torch.equal(a, b) for a, b in zip(*plans.values(), strict=True))
            times = {gpt.PrefixKVCache: [], ConcatCache: []}
            for _ in range(args.rounds):
                for cache, ts in times.items():
                    started = time.perf_counter()
                    decide(model, context, cfg, cache)
                    ts.append(time.perf_counter() - started)
            shipped, concat = min(times[gpt.PrefixKVCache]), min(times[ConcatCache])
            key = f"{name}_{label}"
            figures.update({f"{key}_episodes": episodes, f"{key}_shipped_s": round(shipped, 3),
                            f"{key}_concat_s": round(concat, 3),
                            f"{key}_speedup": round(concat / shipped, 2),
                            f"{key}_identical_plans": same})
            print(f"{key}: shipped {shipped:.3f}, concatenation {concat:.3f} s per decision of "
                  f"{episodes} episodes ({concat / shipped:.2f}x), identical plans: {same}")
    if args.json:
        atomic_write_json(Path(args.json), figures)


if __name__ == "__main__":
    main()
