"""Planner variants measured against the shipped planner, interleaved in one process.

    python benchmarks/planner_variants.py --json benchmarks/planner-variants.json

The default SPLT model of the ``cpu`` recipe (2 layers x 4 heads x 64, 32 latent pairs) plans
one episode at h = 5 from a 5-step context, on one torch thread. Each round times 4 decisions of
every variant in turn, so a drifting machine moves them alike; the figures are medians over the
rounds and the median per-round ratio to the shipped planner. Variants (none shipped;
``module_calls`` is the GPT stack shipped until commit "GPT calls its submodules' functions"):

* ``bmm_attention``: the cached decode's 1- and 2-token queries attend by two matmuls and a
  softmax instead of ``scaled_dot_product_attention`` (the causal mask of 2 queries by hand).
* ``compiled_gpt``: ``torch.compile(dynamic=True)`` on both decoders' GPT stacks (the first
  call's compile time is reported too).
* ``module_calls``: the GPT stack as it was before it called its submodules' functions
  directly (each LayerNorm, Linear, GELU and Dropout through ``nn.Module.__call__``); the same
  ops in the same order, so the returns are identical.
* ``naive``: the shipped stack recomputing every token at every step (``cached=False``);
  ``1 / naive_speedup`` is the caching ratio that ``bench planner`` reports.
"""

from __future__ import annotations

import argparse
import json
import statistics
import time

import torch

from splt_bench.agents.splt_search import plan
from splt_bench.models import gpt
from splt_bench.models.registry import recipe
from splt_bench.models.splt import SPLT, SPLTConfig


def bmm_forward(self, x, causal, cache=None, layer=0):
    if cache is None or self.training or x.shape[1] > 2:
        return SHIPPED(self, x, causal, cache, layer)
    B, T, E = x.shape
    q, k, v = self.qkv(x).split(E, dim=2)
    q, k, v = (t.view(B, T, self.n_head, E // self.n_head).transpose(1, 2) for t in (q, k, v))
    k, v = cache.append(layer, k, v)
    s = torch.matmul(q, k.transpose(-1, -2)) * (E // self.n_head) ** -0.5
    if T == 2:
        s[:, :, 0, -1] = float("-inf")
    y = torch.matmul(s.softmax(-1), v).transpose(1, 2).reshape(B, T, E)
    return self.proj(y)


SHIPPED = gpt.SelfAttention.forward
SHIPPED_STACK = {cls: cls.forward for cls in (gpt.SelfAttention, gpt.Block, gpt.GPT)}


def module_attention(self, x, causal, cache=None, layer=0):
    B, T, E = x.shape
    q, k, v = self.qkv(x).split(E, dim=2)
    q, k, v = (t.view(B, T, self.n_head, E // self.n_head).transpose(1, 2) for t in (q, k, v))
    if cache is not None:
        y = cache.attend(layer, q, k, v, causal)
    else:
        y = gpt.attention(q, k, v, causal, self.dropout if self.training else 0.0)
    return self.resid_drop(self.proj(y.transpose(1, 2).reshape(B, T, E)))


def module_block(self, x, causal, cache, layer):
    x = x + self.attn(self.ln1(x), causal, cache, layer)
    return x + self.mlp(self.ln2(x))


def module_gpt(self, x, causal=True, cache=None):
    x = self.drop(x)
    for i, block in enumerate(self.blocks):
        x = block(x, causal, cache, i)
    return self.ln_f(x)


MODULE_STACK = {gpt.SelfAttention: module_attention, gpt.Block: module_block,
                gpt.GPT: module_gpt}


def use_stack(stack) -> None:
    for cls, forward in stack.items():
        cls.forward = forward


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--rounds", type=int, default=25)
    parser.add_argument("--json")
    args = parser.parse_args()
    torch.set_num_threads(1)
    torch.manual_seed(0)
    model = SPLT(SPLTConfig(**recipe("splt", "cpu")[0])).eval()
    obs, act = torch.randn(1, 5, 4) * 10, torch.randn(1, 4, 1)
    reference = plan(model, obs, act, 5)[2]
    compiled = SPLT(SPLTConfig(**recipe("splt", "cpu")[0])).eval()
    compiled.load_state_dict(model.state_dict())
    for dec in (compiled.policy_decoder, compiled.world_decoder):
        dec.gpt = torch.compile(dec.gpt, dynamic=True)
    started = time.perf_counter()
    compiled_returns = plan(compiled, obs, act, 5)[2]
    compile_s = time.perf_counter() - started

    def shipped():
        gpt.SelfAttention.forward = SHIPPED
        return plan(model, obs, act, 5)

    def bmm():
        gpt.SelfAttention.forward = bmm_forward
        out = plan(model, obs, act, 5)
        gpt.SelfAttention.forward = SHIPPED
        return out

    def module_calls():
        use_stack(MODULE_STACK)
        out = plan(model, obs, act, 5)
        use_stack(SHIPPED_STACK)
        return out

    variants = {"shipped": shipped, "bmm_attention": bmm,
                "compiled_gpt": lambda: plan(compiled, obs, act, 5),
                "module_calls": module_calls,
                "naive": lambda: plan(model, obs, act, 5, cached=False)}
    diff = {"bmm_attention": float((bmm()[2] - reference).abs().max()),
            "compiled_gpt": float((compiled_returns - reference).abs().max()),
            "module_calls": float((module_calls()[2] - reference).abs().max()),
            "naive": float((variants["naive"]()[2] - reference).abs().max())}
    times: dict[str, list[float]] = {name: [] for name in variants}
    for fn in variants.values():
        for _ in range(3):
            fn()
    for _ in range(args.rounds):
        for name, fn in variants.items():
            t0 = time.perf_counter()
            for _ in range(4):
                fn()
            times[name].append((time.perf_counter() - t0) / 4 * 1000)
    base = times["shipped"]
    figures = {"torch_threads": 1, "cpu_capability": torch.backends.cpu.get_cpu_capability(),
               "rounds": args.rounds, "horizon": 5, "candidates": 32,
               "compile_first_call_s": round(compile_s, 1)}
    for name, ts in times.items():
        figures[f"{name}_ms"] = round(statistics.median(ts), 2)
        if name != "shipped":
            figures[f"{name}_speedup"] = round(statistics.median(
                [b / t for b, t in zip(base, ts, strict=True)]), 3)
            figures[f"{name}_max_abs_return_diff"] = diff[name]
    text = json.dumps(figures, indent=2, sort_keys=True)
    print(text)
    if args.json:
        with open(args.json, "w") as f:
            f.write(text + "\n")


if __name__ == "__main__":
    main()
