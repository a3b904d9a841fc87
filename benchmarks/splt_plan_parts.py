"""Where a NoCrash SPLT decision's time goes, at the batch sizes scoring plans.

    python benchmarks/splt_plan_parts.py --json benchmarks/splt-plan-parts.json

Loads a committed NoCrash SPLT checkpoint (default ``nocrash-train-v2/splt-9k-s0``: 2 layers x
4 heads x 64, 32 latent pairs, history 2, horizon 5) and plans for N episodes at once from
contexts drawn from the data's statistics (normal in normalised units), on one torch thread,
as one agent worker does inside ``splt-bench score``. For each N (1, 13 and 25: one episode,
the mean live batch of a 25-episode wave in ``benchmarks/score-nocrash-v2-splt-workers.json``,
a full wave) it reports:

* ``ms``: the median time of one ``plan`` call over the rounds;
* ``shares_pct``: torch.profiler's self CPU time per op, grouped (attention is
  ``scaled_dot_product_attention``'s CPU flash kernel; linear is ``addmm``; data movement is
  ``cat``, ``copy_`` and ``index``: the KV caches, the contexts and the candidates' rows;
  pointwise is LayerNorm, GELU and the residual adds; the rest is Python and small ops);
* ``bmm_attention_ms`` / ``_speedup`` / ``_max_abs_return_diff``: the same plan with the cached
  decode's attention written as two matmuls and a softmax (not shipped: its returns differ from
  the shipped kernel's in the last bits, so re-scoring a committed checkpoint would not give
  its committed episodes; it measures what a new scoring version could gain);
* with ``--compile``, ``compiled_ms`` / ``_speedup`` / ``_max_abs_return_diff``: both decoders'
  GPT stacks under ``torch.compile(dynamic=True)`` (not shipped either, for the same reason;
  ``compile_s`` is the first call's compile time).
"""

from __future__ import annotations

import argparse
import json
import statistics
import time
from collections import defaultdict
from pathlib import Path

import torch
from torch.profiler import ProfilerActivity, profile

from splt_bench.agents.splt_search import plan
from splt_bench.models import gpt
from splt_bench.models.checkpoint import load

GROUPS = {"attention": ("aten::_scaled_dot_product_flash_attention_for_cpu", "aten::bmm",
                        "aten::_softmax", "aten::matmul"),
          "linear": ("aten::addmm", "aten::mm"),
          "data_movement": ("aten::cat", "aten::copy_", "aten::index", "aten::index_select"),
          "pointwise": ("aten::native_layer_norm", "aten::gelu", "aten::add", "aten::mul",
                        "aten::sub", "aten::div")}


def bmm_attend(self, layer, q, k, v, causal):
    """The cached decode's attention by matmuls (queries sit at the end of the keys)."""
    k, v = self.append(layer, k, v)
    T, L = q.shape[2], k.shape[2]
    s = (q @ k.transpose(-1, -2)) * q.shape[-1] ** -0.5                  # (B, H, T, L)
    if causal and T > 1:
        s = s + gpt._causal_bias(T, L, s.dtype, s.device)
    return s.softmax(-1) @ v


SHIPPED_ATTEND = gpt.KVCache.attend


def contexts(model, n: int, generator: torch.Generator) -> tuple[torch.Tensor, torch.Tensor]:
    """Raw contexts (n, k, obs_dim), (n, k - 1, act_dim) drawn around the data's statistics."""
    cfg, nm = model.cfg, model.norm
    k = cfg.history
    obs = nm.denorm("obs", torch.randn(n, k, cfg.obs_dim, generator=generator))
    act = nm.denorm("act", torch.randn(n, k - 1, cfg.act_dim, generator=generator))
    return obs, act


def median_ms(fn, rounds: int) -> float:
    for _ in range(3):
        fn()
    times = []
    for _ in range(rounds):
        started = time.perf_counter()
        fn()
        times.append(1e3 * (time.perf_counter() - started))
    return statistics.median(times)


def shares(fn, calls: int) -> dict[str, float]:
    with profile(activities=[ProfilerActivity.CPU]) as prof:
        for _ in range(calls):
            fn()
    total, grouped = 0.0, defaultdict(float)
    for event in prof.key_averages():
        total += event.self_cpu_time_total
        group = next((g for g, names in GROUPS.items() if event.key in names), "rest")
        grouped[group] += event.self_cpu_time_total
    return {g: round(100 * grouped[g] / total, 1) for g in (*GROUPS, "rest")}


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--checkpoint",
                        default="leaderboard/checkpoints/nocrash-train-v2/splt-9k-s0")
    parser.add_argument("--batches", default="1,13,25")
    parser.add_argument("--rounds", type=int, default=30)
    parser.add_argument("--compile", action="store_true")
    parser.add_argument("--json")
    args = parser.parse_args()
    torch.set_num_threads(1)
    model = load(Path(args.checkpoint))[0].eval()
    horizon = model.cfg.horizon
    compiled = None
    if args.compile:
        compiled = load(Path(args.checkpoint))[0].eval()
        for decoder in (compiled.policy_decoder, compiled.world_decoder):
            decoder.gpt = torch.compile(decoder.gpt, dynamic=True)
    figures = {"checkpoint": args.checkpoint, "torch": torch.__version__, "torch_threads": 1,
               "cpu_capability": torch.backends.cpu.get_cpu_capability(),
               "horizon": horizon, "history": model.cfg.history,
               "candidates": model.cfg.c ** (model.cfg.n_w + model.cfg.n_pi),
               "rounds": args.rounds, "batches": {}}
    for n in (int(x) for x in args.batches.split(",")):
        obs, act = contexts(model, n, torch.Generator().manual_seed(n))

        def shipped(obs=obs, act=act):
            return plan(model, obs, act, horizon)

        def bmm(obs=obs, act=act):
            gpt.KVCache.attend = bmm_attend
            try:
                return plan(model, obs, act, horizon)
            finally:
                gpt.KVCache.attend = SHIPPED_ATTEND

        reference = shipped()[2]                          # (n, n_world, n_policy) returns
        row = {"ms": round(median_ms(shipped, args.rounds), 2),
               "shares_pct": shares(shipped, 10)}
        row["bmm_attention_ms"] = round(median_ms(bmm, args.rounds), 2)
        row["bmm_attention_speedup"] = round(row["ms"] / row["bmm_attention_ms"], 2)
        row["bmm_attention_max_abs_return_diff"] = float(
            (bmm()[2] - reference).abs().max())
        if compiled is not None:
            started = time.perf_counter()
            returns = plan(compiled, obs, act, horizon)[2]
            figures.setdefault("compile_s", round(time.perf_counter() - started, 1))
            row["compiled_ms"] = round(median_ms(
                lambda obs=obs, act=act: plan(compiled, obs, act, horizon), args.rounds), 2)
            row["compiled_speedup"] = round(row["ms"] / row["compiled_ms"], 2)
            row["compiled_max_abs_return_diff"] = float((returns - reference).abs().max())
        figures["batches"][str(n)] = row
        print(n, row, flush=True)
    text = json.dumps(figures, indent=2, sort_keys=True)
    print(text)
    if args.json:
        Path(args.json).write_text(text + "\n")


if __name__ == "__main__":
    main()
