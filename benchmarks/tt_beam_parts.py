"""Where a TT beam-search decision spends its time, timed by wrapping its pieces (no profiler),
and the page faults of a decision with and without torch's profiler.

    python benchmarks/tt_beam_parts.py --json benchmarks/tt-beam-parts.json

One decision of ``beam_plan`` (TT's default beam) on the untrained ``cpu``-recipe TT of
``tt_beam_cache.py`` at the toy's shape (100 episodes) and highway's (4 episodes), one torch
thread, the command line's malloc settings. Each piece's seconds are summed over the decision
(``feed`` is the model's steps and holds ``attend``, which holds ``append_own``); figures are the
last of three decisions. Then one more decision under ``torch.profiler`` counts its minor page
faults (recording shapes, as a per-shape profile does): the profiler's own allocations make
glibc fault freed memory in again, so a profile overstates every op that writes a large fresh
tensor.
"""

from __future__ import annotations

import argparse
import collections
import resource
import time
from pathlib import Path

import torch
from tt_beam_cache import untrained_tt

from splt_bench.agents import tt_beam
from splt_bench.agents.tt_beam import BeamConfig, beam_plan
from splt_bench.core.io import atomic_write_json
from splt_bench.core.memory import keep_freed_memory
from splt_bench.models import gpt

SHAPES = {"toy": (4, 1, 100), "highway": (39, 2, 4)}
PIECES = [(tt_beam._Decoder, "feed", "feed"), (gpt.PrefixKVCache, "attend", "attend"),
          (gpt.PrefixKVCache, "_append_own", "append_own"),
          (gpt.PrefixKVCache, "select", "select"), (tt_beam, "filter_logits", "filter"),
          (torch, "multinomial", "multinomial")]


def wrap(seconds: collections.Counter) -> None:
    for owner, name, label in PIECES:
        inner = getattr(owner, name)

        def timed(*args, _inner=inner, _label=label, **kwargs):
            started = time.perf_counter()
            try:
                return _inner(*args, **kwargs)
            finally:
                seconds[_label] += time.perf_counter() - started

        setattr(owner, name, timed)


def faults() -> int:
    return resource.getrusage(resource.RUSAGE_SELF).ru_minflt


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--json")
    parser.add_argument("--load", default="", help="what else ran on the machine (recorded)")
    args = parser.parse_args()
    kept = keep_freed_memory()
    torch.set_num_threads(1)
    seconds: collections.Counter = collections.Counter()
    wrap(seconds)
    figures = {"torch_threads": 1, "cpu_capability": torch.backends.cpu.get_cpu_capability(),
               "malloc_kept": kept, "load": args.load}
    for name, (obs_dim, act_dim, episodes) in SHAPES.items():
        model, context = untrained_tt(obs_dim, act_dim, episodes)

        def decide(model=model, context=context):
            return beam_plan(model, context, 5, BeamConfig(), torch.Generator().manual_seed(1))

        for _ in range(3):
            seconds.clear()
            before, started = faults(), time.perf_counter()
            decide()
            total, plain_faults = time.perf_counter() - started, faults() - before
        parts = {k: round(v, 3) for k, v in seconds.most_common()}
        before = faults()
        with torch.profiler.profile(record_shapes=True):
            decide()
        figures[name] = {"episodes": episodes, "decision_s": round(total, 3), "parts_s": parts,
                         "page_faults": plain_faults, "page_faults_profiled": faults() - before}
        print(f"{name}: {total:.2f} s per decision of {episodes} episodes; {parts}; page faults "
              f"{plain_faults}, under the profiler {figures[name]['page_faults_profiled']}")
    if args.json:
        atomic_write_json(Path(args.json), figures)


if __name__ == "__main__":
    main()
