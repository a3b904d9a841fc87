"""Would ``torch.compile`` make the SPLT planner fast enough? One decision of ``plan`` (32
latent pairs, h 5, history 5; the ``cpu`` recipe's untrained model, as ``bench planner``)
eager against the same function compiled by inductor (``dynamic=False``: one episode, fixed
shapes), in one process, rounds alternating.

    python benchmarks/planner_compile.py --json benchmarks/planner-compile.json

Records the compile time (the first call, with inductor's caches in a fresh temporary folder,
so cold, as a new scoring process on a new machine would pay it), the median decision time of
each, and whether the compiled plan's returns equal the eager ones (to 1e-5). Not shipped: the
figures say why.
"""

from __future__ import annotations

import argparse
import os
import platform
import statistics
import tempfile
import time
from pathlib import Path

os.environ["TORCHINDUCTOR_CACHE_DIR"] = tempfile.mkdtemp(prefix="inductor-")   # a cold compile
import torch

from splt_bench.agents import splt_search
from splt_bench.core.io import atomic_write_json
from splt_bench.models.registry import recipe
from splt_bench.models.splt import SPLT, SPLTConfig


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--rounds", type=int, default=5)
    ap.add_argument("--repeats", type=int, default=30)
    ap.add_argument("--json")
    args = ap.parse_args()
    torch.set_num_threads(args.threads)
    torch.manual_seed(0)
    obs, act = torch.randn(1, 5, 4) * 10, torch.randn(1, 4, 1)
    model = SPLT(SPLTConfig(**recipe("splt", "cpu")[0])).eval()
    eager_plan = splt_search.plan.__wrapped__          # plan without its inference_mode wrapper

    def core(o, a):
        return eager_plan(model, o, a, 5)[:3]

    compiled = torch.compile(core, dynamic=False)

    def run(fn):
        with torch.inference_mode():
            return fn(obs, act)

    started = time.perf_counter()
    out = run(compiled)
    compile_s = time.perf_counter() - started
    ref = run(core)
    same = bool(torch.allclose(out[2], ref[2], atol=1e-5))
    times: dict[str, list[float]] = {"eager": [], "compiled": []}
    for _ in range(args.rounds):
        for name, fn in (("eager", core), ("compiled", compiled)):
            for _ in range(3):
                run(fn)
            t0 = time.perf_counter()
            for _ in range(args.repeats):
                run(fn)
            times[name].append((time.perf_counter() - t0) / args.repeats * 1000)
    med = {k: statistics.median(v) for k, v in times.items()}
    report = {"what": __doc__.split("\n")[0], "torch": torch.__version__,
              "threads": args.threads, "cpu_capability": torch.backends.cpu.get_cpu_capability(),
              "machine": platform.machine(), "compile_s": round(compile_s, 1),
              "eager_ms": round(med["eager"], 2), "compiled_ms": round(med["compiled"], 2),
              "speedup": round(med["eager"] / med["compiled"], 2), "rounds_ms": times,
              "returns_match": same}
    print(f"compile {compile_s:.0f} s; eager {med['eager']:.2f} ms, compiled "
          f"{med['compiled']:.2f} ms per decision ({report['speedup']:.2f}x); returns match: "
          f"{same}")
    if args.json:
        atomic_write_json(Path(args.json), report)


if __name__ == "__main__":
    main()
