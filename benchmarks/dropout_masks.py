"""Training speed with torch's dropout masks against lane masks (``TrainConfig.dropout_masks``).

    python benchmarks/dropout_masks.py --json benchmarks/dropout-masks-blocks.json

Each workload runs the real training loop (``splt_bench.models.train.train``) of a ``cpu``-recipe
model on one torch thread, with the command line's malloc settings
(:func:`splt_bench.core.memory.keep_freed_memory`): BC, DT, TT and SPLT on the toy dataset
(``--dataset``, 256 windows a batch), and TT at the shapes of hopper-v2 (11 observation dims,
3 action dims: 160 tokens a window) and highway-leaderboard-v2 (39 and 2: 430 tokens) on random
windows, where torch's attention dropout keeps ``scaled_dot_product_attention`` off its fused
kernel. ``"bernoulli"`` is torch's per-element draw (``F.dropout`` and SDPA's own attention
dropout), ``"lanes"`` the lane masks (:func:`splt_bench.models.gpt.lane_dropout`) with the
whole-window attention written out, ``"lane-blocks"`` the shipped ``cpu`` recipe's: lanes, with
windows of 96 tokens or more attending block by block (``_BlockedAttention``; the toy models'
windows are shorter, so there it runs the same code as ``lanes``). Rounds alternate the masks,
so a drifting machine moves them alike; a figure is the median over rounds of the seconds per
update (each round: ``--updates`` updates after 2 untimed ones), and a ratio is bernoulli's
time over the other's (``ratio``: over lanes).
"""

from __future__ import annotations

import argparse
import dataclasses
import platform
import statistics
import tempfile
import time
from pathlib import Path

import numpy as np
import torch

from splt_bench.core.io import atomic_write_json
from splt_bench.core.memory import keep_freed_memory
from splt_bench.core.versions import machine_facts
from splt_bench.data import load
from splt_bench.models import checkpoint, registry
from splt_bench.models.recipes import covering_window, model_config
from splt_bench.models.train import train
from splt_bench.tasks.registry import get_spec

MASKS = ("bernoulli", "lanes", "lane-blocks")


def dataset_workload(kind: str, dataset_path: Path):
    """A kind's ``cpu`` recipe on a dataset: (model config, windows, statistics or None for TT,
    train config)."""
    dataset = load(dataset_path)
    spec = get_spec(dataset.task_id)
    overrides, cfg = registry.recipe(kind, "cpu")
    mcfg = covering_window(model_config(kind, spec.id, spec.obs_dim, spec.action_dim, overrides),
                           False)
    windows = dataset.windows(mcfg.window, mcfg.gamma)
    stats = None if kind == "tt" else dataset.stats(mcfg.gamma)
    return mcfg, windows, stats, cfg


def tt_shape_workload(task_id: str, n: int = 2048):
    """TT's ``cpu`` recipe at a task's shape, on random windows (no dataset needed)."""
    overrides, cfg = registry.recipe("tt", "cpu")
    spec = get_spec(task_id)
    mcfg = model_config("tt", spec.id, spec.obs_dim, spec.action_dim, overrides)
    g = np.random.default_rng(0)
    k = mcfg.window
    windows = {"observations": g.normal(size=(n, k, mcfg.obs_dim)).astype(np.float32),
               "actions": g.normal(size=(n, k, mcfg.act_dim)).astype(np.float32),
               "rewards": g.normal(size=(n, k)).astype(np.float32),
               "values": g.normal(size=(n, k)).astype(np.float32),
               "mask": np.ones((n, k), dtype=np.float32)}
    return mcfg, windows, None, cfg


def seconds_per_update(kind, mcfg, windows, stats, cfg, masks: str, updates: int) -> float:
    """Train a fresh model for 2 + ``updates`` updates; the time of the last ``updates``."""
    torch.manual_seed(0)
    model = checkpoint.build(kind, dataclasses.asdict(mcfg), kind)
    if kind == "tt":
        model.fit_discretiser(windows)
    else:
        model.norm.set(stats)
    stamps: list[float] = []
    real_loss = model.loss

    def timed_loss(batch):
        stamps.append(time.perf_counter())
        return real_loss(batch)

    model.loss = timed_loss
    run = dataclasses.replace(cfg, updates=2 + updates, dropout_masks=masks, bf16=False,
                              threads=1, checkpoint_every=10**9)
    with tempfile.TemporaryDirectory() as out:
        train(model, kind, windows, run, Path(out) / "run", {}, progress=False)
        end = time.perf_counter()
    # from the first timed update's loss to the end of the loop (its final save is milliseconds)
    return (end - stamps[2]) / updates


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--dataset", default="data/brake-or-go-v1", type=Path)
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--updates", type=int, default=20, help="timed updates per toy round")
    ap.add_argument("--highway-updates", type=int, default=2,
                    help="timed updates per highway TT round (0: skip it)")
    ap.add_argument("--hopper-updates", type=int, default=5,
                    help="timed updates per hopper TT round (0: skip it)")
    ap.add_argument("--json")
    args = ap.parse_args()
    keep_freed_memory()
    torch.set_num_threads(1)
    workloads = {f"{kind} toy": (kind, dataset_workload(kind, args.dataset), args.updates)
                 for kind in ("bc", "dt", "tt", "splt")}
    if args.hopper_updates:
        workloads["tt hopper-v2 shape"] = ("tt", tt_shape_workload("hopper-v2"),
                                           args.hopper_updates)
    if args.highway_updates:
        workloads["tt highway-v2 shape"] = ("tt", tt_shape_workload("highway-leaderboard-v2"),
                                            args.highway_updates)
    rows = []
    for name, (kind, work, updates) in workloads.items():
        times: dict[str, list[float]] = {m: [] for m in MASKS}
        for _ in range(args.rounds):
            for masks in MASKS:
                times[masks].append(seconds_per_update(kind, *work, masks, updates))
        med = {m: statistics.median(v) for m, v in times.items()}
        recipe_updates = work[3].updates
        row = {"workload": name, "kind": kind, "updates_timed": updates,
               "s_per_update": med, "all_s_per_update": times,
               "updates_per_s": {m: 1 / s for m, s in med.items()},
               "ratio": med["bernoulli"] / med["lanes"],
               "ratios": {m: med["bernoulli"] / med[m] for m in MASKS[1:]},
               "lanes_over_lane_blocks": med["lanes"] / med["lane-blocks"],
               "recipe_updates": recipe_updates,
               "recipe_hours": {m: recipe_updates * s / 3600 for m, s in med.items()}}
        rows.append(row)
        hours = " -> ".join(f"{row['recipe_hours'][m]:.2f}" for m in MASKS)
        print(f"{name:22s} " + "   ".join(f"{m} {med[m]:7.3f}" for m in MASKS)
              + f" s/update   {row['ratios']['lane-blocks']:.2f}x   ({recipe_updates:,} updates:"
              f" {hours} h)", flush=True)
    report = {"what": __doc__.split("\n")[0], "rounds": args.rounds, "threads": 1,
              "dataset": str(args.dataset), "rows": rows, "torch": torch.__version__,
              "machine": platform.machine(), "cpu": machine_facts()["cpu"]}
    if args.json:
        atomic_write_json(Path(args.json), report)


if __name__ == "__main__":
    main()
