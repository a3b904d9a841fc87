"""TT's beam search with equal sequences sharing a cache row (``distinct``, shipped since
2026-12-22) against a row per sequence (the search before), on a trained checkpoint's own
decisions: the plans must be identical, bit for bit, and so must the random stream.

    python benchmarks/tt_beam_distinct.py brake-or-go-v1 \\
        leaderboard/checkpoints/brake-or-go-v1/tt-toy-s0 --episodes 100 \\
        --json benchmarks/tt-beam-distinct-toy.json

Scores the checkpoint in this process (one torch thread and the command line's malloc settings,
:func:`splt_bench.core.memory.keep_freed_memory`, as a scoring worker) on the first
``--episodes`` evaluation seeds; at every decision ``beam_plan`` runs both ways from the same
generator state (the shipped way first, whose plan is the one executed), timed apart, and the
two plans (first actions, kept values, first-step values) and generator states are compared
with ``torch.equal``. Also counts the rows the model runs, each way.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import torch

from splt_bench.agents import tt_beam
from splt_bench.core.io import atomic_write_json
from splt_bench.core.memory import keep_freed_memory
from splt_bench.harness.score import score


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("task")
    ap.add_argument("agent", help="a TT checkpoint folder, with options after ':'")
    ap.add_argument("--episodes", type=int, default=10)
    ap.add_argument("--json")
    args = ap.parse_args()
    torch.set_num_threads(1)
    kept = keep_freed_memory()                   # as in every scoring process
    shipped = tt_beam.beam_plan
    rows = {True: 0, False: 0}
    seconds = {True: 0.0, False: 0.0}
    decisions = identical = 0
    counting = [True]
    run_model = tt_beam._Decoder._run

    def counted_run(self, tokens):
        rows[counting[0]] += tokens.shape[0]
        return run_model(self, tokens)

    def both(model, context, horizon, cfg, generator, shared_prefix=True, distinct=True):
        nonlocal decisions, identical
        state = generator.get_state()
        plans = {}
        for way in (True, False):
            gen = generator
            if not way:
                gen = torch.Generator()
                gen.set_state(state)
            counting[0] = way
            started = time.perf_counter()
            plans[way] = shipped(model, context, horizon, cfg, gen, shared_prefix, way)
            seconds[way] += time.perf_counter() - started
            plans[way] += (gen.get_state(),)
        decisions += 1
        identical += all(torch.equal(a, b) for a, b in zip(plans[True], plans[False],
                                                           strict=True))
        return plans[True][:3]

    tt_beam._Decoder._run = counted_run
    tt_beam.beam_plan = both
    started = time.perf_counter()
    results = score(args.task, args.agent, args.episodes, isolate=False, progress=True)
    wall = time.perf_counter() - started
    report = {"what": __doc__.split("\n")[0], "task": args.task, "agent": args.agent,
              "episodes": args.episodes, "torch": torch.__version__, "torch_threads": 1,
              "malloc_kept": kept,
              "cpu_capability": torch.backends.cpu.get_cpu_capability(),
              "decisions": decisions, "identical_plans": identical,
              "distinct_s": round(seconds[True], 1), "row_per_sequence_s": round(seconds[False], 1),
              "speedup": round(seconds[False] / max(seconds[True], 1e-9), 2),
              "model_rows_distinct": rows[True], "model_rows_row_per_sequence": rows[False],
              "rows_ratio": round(rows[True] / max(rows[False], 1), 3),
              "mean_return": results["summary"]["return"]["mean"],
              "wall_s": round(wall, 1)}
    print(f"{identical} of {decisions} decisions identical; {report['distinct_s']} s against "
          f"{report['row_per_sequence_s']} s ({report['speedup']}x); rows "
          f"{report['rows_ratio']}")
    if args.json:
        atomic_write_json(Path(args.json), report)


if __name__ == "__main__":
    main()
