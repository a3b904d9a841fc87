"""glibc's defaults against the command line's malloc settings (:mod:`splt_bench.core.memory`),
each in its own process, interleaved; the outputs must be identical.

    python benchmarks/malloc_keep.py --score-episodes 20 --json benchmarks/malloc-keep-quiet.json

Workloads, on one torch thread: one TT beam-search decision (TT's default beam: width 128,
2 expansions, h 5) for 100 toy episodes at once, as ``score`` plans a batch (25,600 beam rows),
on an untrained ``cpu``-recipe TT with a full 5-step context; one SPLT decision (h 5, 32 latent
pairs) for 100 episodes; and, with ``--score-episodes N``, ``splt-bench score`` of a TT
checkpoint on N toy evaluation episodes end to end (the agent in its worker process), whose
per-episode records must match. Each round runs every setting in turn, one process each (a
warm-up decision, then one timed); a figure is the best round's time, with the user and system
CPU seconds and minor page faults of the timed decisions summed over the rounds.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import os
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from splt_bench.core import memory

WORK = """
import hashlib, json, resource, sys, time
import torch
from splt_bench.core.memory import keep_freed_memory
applied = keep_freed_memory()
torch.set_num_threads(1)
kind, rounds = sys.argv[1], int(sys.argv[2])
from splt_bench.models.registry import recipe
torch.manual_seed(0)
if kind == "tt":
    from splt_bench.agents.tt_beam import BeamConfig, beam_plan
    sys.path.insert(0, sys.argv[3])
    from tt_beam_cache import untrained_tt
    model, context = untrained_tt(4, 1, 100)        # the toy's shapes
    run = lambda: beam_plan(model, context, 5, BeamConfig(), torch.Generator().manual_seed(1))
else:
    from splt_bench.agents.splt_search import plan
    from splt_bench.models.splt import SPLT, SPLTConfig
    model = SPLT(SPLTConfig(**recipe("splt", "cpu")[0])).eval()
    obs, act = torch.randn(100, 5, 4) * 10, torch.randn(100, 4, 1)
    run = lambda: plan(model, obs, act, 5)[:3]
run()                                   # warm-up: first touch of every block, untimed
times, digest = [], None
start = resource.getrusage(resource.RUSAGE_SELF)
for _ in range(rounds):
    t = time.perf_counter()
    out = run()
    times.append(time.perf_counter() - t)
    digest = hashlib.sha256(b"".join(o.numpy().tobytes() for o in out)).hexdigest()
end = resource.getrusage(resource.RUSAGE_SELF)
print(json.dumps({"applied": applied, "best_s": min(times), "user_s": end.ru_utime - start.ru_utime,
                  "sys_s": end.ru_stime - start.ru_stime,
                  "minflt": end.ru_minflt - start.ru_minflt, "digest": digest}))
"""

MODES = {"glibc_default": {"SPLT_BENCH_MALLOC": "default"}, "keep": {}}
HERE = Path(__file__).resolve().parent


def _env(mode: str) -> dict[str, str]:
    clean = {k: v for k, v in os.environ.items() if k not in ("SPLT_BENCH_MALLOC", *memory.ENV)}
    return {**clean, **MODES[mode]}


def _work(kind: str, mode: str, rounds: int) -> dict:
    out = subprocess.run([sys.executable, "-c", WORK, kind, str(rounds), str(HERE)], env=_env(mode),
                         capture_output=True, text=True, check=True)
    return json.loads(out.stdout.strip().splitlines()[-1])


def _score(agent: str, episodes: int, mode: str, folder: Path) -> dict:
    out = folder / f"{mode}.json"
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    started = time.perf_counter()
    subprocess.run([sys.executable, "-m", "splt_bench", "score", "--task", "brake-or-go-v1",
                    "--agent", agent, "--episodes", str(episodes), "--no-progress",
                    "--out", str(out)], env=_env(mode), check=True, capture_output=True)
    wall = time.perf_counter() - started
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    episodes_rows = json.loads(out.read_text())["episodes"]
    return {"wall_s": wall, "user_s": after.ru_utime - before.ru_utime,
            "sys_s": after.ru_stime - before.ru_stime,
            "digest": hashlib.sha256(json.dumps(episodes_rows, sort_keys=True).encode()
                                     ).hexdigest()}


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--rounds", type=int, default=2)
    parser.add_argument("--score-episodes", type=int, default=0)
    parser.add_argument("--score-agent", default="leaderboard/checkpoints/brake-or-go-v1/tt-toy-s0")
    parser.add_argument("--machine", default="", help="what else ran on the machine")
    parser.add_argument("--json")
    args = parser.parse_args()
    import torch

    figures: dict = {"cpu_capability": torch.backends.cpu.get_cpu_capability(),
                     "torch_threads": 1, "rounds": args.rounds, "machine": args.machine}
    for kind, label in (("tt", "tt_toy_100_episodes"), ("splt", "splt_100_episodes")):
        rounds = [{mode: _work(kind, mode, 1) for mode in MODES} for _ in range(args.rounds)]
        runs = {mode: {"applied": rounds[0][mode]["applied"],
                       "best_s": min(r[mode]["best_s"] for r in rounds),
                       **{k: sum(r[mode][k] for r in rounds)
                          for k in ("user_s", "sys_s", "minflt")},
                       "digest": {r[mode]["digest"] for r in rounds}} for mode in MODES}
        for mode, r in runs.items():
            figures.update({f"{label}_{mode}_{k}": (round(v, 3) if isinstance(v, float) else v)
                            for k, v in r.items() if k != "digest"})
        a, b = runs["glibc_default"], runs["keep"]
        figures[f"{label}_speedup"] = round(a["best_s"] / b["best_s"], 2)
        figures[f"{label}_identical"] = len(a["digest"] | b["digest"]) == 1
        print(f"{label}: glibc default {a['best_s']:.2f} s (sys {a['sys_s']:.1f} s), "
              f"keep {b['best_s']:.2f} s (sys {b['sys_s']:.1f} s): "
              f"{figures[f'{label}_speedup']}x, identical: {figures[f'{label}_identical']}")
    if args.score_episodes:
        with tempfile.TemporaryDirectory() as tmp:
            runs = {mode: _score(args.score_agent, args.score_episodes, mode, Path(tmp))
                    for mode in MODES}
        label = f"score_tt_toy_{args.score_episodes}_episodes"
        for mode, r in runs.items():
            figures.update({f"{label}_{mode}_{k}": round(v, 2) for k, v in r.items()
                            if k != "digest"})
        a, b = runs["glibc_default"], runs["keep"]
        figures[f"{label}_speedup"] = round(a["wall_s"] / b["wall_s"], 2)
        figures[f"{label}_identical_episodes"] = a["digest"] == b["digest"]
        print(f"{label}: {a['wall_s']:.0f} s -> {b['wall_s']:.0f} s "
              f"({figures[f'{label}_speedup']}x), identical: "
              f"{figures[f'{label}_identical_episodes']}")
    if args.json:
        Path(args.json).write_text(json.dumps(figures, indent=2, sort_keys=True) + "\n")


if __name__ == "__main__":
    main()
